// Reset for a bare Cortex-M7: the FPU on, .data copied, .bss zeroed, the
// stack painted, static constructors run, then the program; at its end, the
// deepest stack use is reported. No heap, no stdio, no exceptions.
#include <cstddef>
#include <cstdint>
#include <new>

#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_load, __data_start, __data_end, __bss_start, __bss_end, __stack_top;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int application();  // the program (main may not be called in C++)
void reset_handler();

// Static objects' destructors never run on bare metal.
void* __dso_handle = nullptr;
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }
}

// The deleting destructors of classes with a virtual destructor (the
// trajectories) name operator delete; nothing is ever deleted here, and
// defining it keeps the library's, and with it malloc, out of the image.
void operator delete(void*) noexcept { mcu::exit(1); }
void operator delete(void*, std::size_t) noexcept { mcu::exit(1); }
void operator delete(void*, std::align_val_t) noexcept { mcu::exit(1); }
void operator delete(void*, std::size_t, std::align_val_t) noexcept { mcu::exit(1); }

namespace {

[[noreturn]] void fault_handler() {
  mcu::write("hard fault\n");
  mcu::exit(1);
}

}  // namespace

// Initial stack pointer, reset, NMI, hard fault, memory, bus and usage faults.
__attribute__((section(".vectors"), used)) void (*const vector_table[])() = {
    reinterpret_cast<void (*)()>(&__stack_top), reset_handler, fault_handler, fault_handler,
    fault_handler, fault_handler, fault_handler};

extern "C" void reset_handler() {
  // CPACR: full access to the coprocessors CP10 and CP11 (the FPU).
  volatile std::uint32_t* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  *cpacr |= 0xFu << 20;
  asm volatile("dsb\n isb" ::: "memory");
  for (std::uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  // The stack block lies above .bss (mps2_an500.ld); paint it below the frame in use.
  constexpr std::uint32_t paint = 0xA5A5A5A5u;
  std::uint32_t* const stack_bottom = &__bss_end;
  std::uint32_t* const in_use = reinterpret_cast<std::uint32_t*>(__builtin_frame_address(0)) - 16;
  for (std::uint32_t* word = stack_bottom; word < in_use; ++word) *word = paint;
  for (auto* init = __init_array_start; init < __init_array_end; ++init) (*init)();
  const int status = application();
  const std::uint32_t* deepest = stack_bottom;
  while (deepest < &__stack_top && *deepest == paint) ++deepest;
  mcu::write("stack used: ");
  mcu::write_int(reinterpret_cast<const char*>(&__stack_top) - reinterpret_cast<const char*>(deepest));
  mcu::write(" bytes\n");
  mcu::exit(status);
}
