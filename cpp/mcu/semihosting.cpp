#include "semihosting.hpp"

namespace mcu {

namespace {

constexpr int sys_write0 = 0x04;
constexpr int sys_exit = 0x18;
constexpr int application_exit = 0x20026;  // ADP_Stopped_ApplicationExit

int call(int operation, const void* argument) noexcept {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write(const char* text) noexcept { call(sys_write0, text); }

void write_int(long value) noexcept {
  char digits[24];
  char* p = digits + sizeof digits;
  *--p = '\0';
  const bool negative = value < 0;
  unsigned long magnitude = negative ? 0ul - static_cast<unsigned long>(value) : static_cast<unsigned long>(value);
  do {
    *--p = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude != 0);
  if (negative) *--p = '-';
  write(p);
}

void exit(int code) noexcept {
  // A 32-bit core passes the reason alone; the exit code is 0 for this reason.
  call(sys_exit, reinterpret_cast<const void*>(code == 0 ? application_exit : 0x20023 /* RunTimeErrorUnknown */));
  for (;;) {
  }
}

}  // namespace mcu
