# Toolchain: Cortex-M4 with its single-precision FPU (QEMU's mps2-an386); the
# preset builds the core in single precision (ANMPC_MCU_SINGLE_PRECISION).
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)
set(ANMPC_MCU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
