// The host's console and exit through Arm semihosting (QEMU -semihosting):
// no stdio, so no heap.
#pragma once

namespace mcu {

void write(const char* text) noexcept;
void write_int(long value) noexcept;
[[noreturn]] void exit(int code) noexcept;

}  // namespace mcu
