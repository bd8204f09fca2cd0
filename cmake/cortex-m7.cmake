# Toolchain: Cortex-M7 with its double-precision FPU (QEMU's mps2-an500).
set(CMAKE_SYSTEM_PROCESSOR cortex-m7)
set(ANMPC_MCU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
