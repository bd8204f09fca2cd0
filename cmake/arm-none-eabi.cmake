# What every microcontroller toolchain file shares: Debian's arm-none-eabi-gcc
# (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi), bare metal.
# The including file sets CMAKE_SYSTEM_PROCESSOR and ANMPC_MCU_FLAGS first.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_CXX_FLAGS_INIT "${ANMPC_MCU_FLAGS} -ffp-contract=off -fno-exceptions -fno-rtti -fno-threadsafe-statics -ffunction-sections -fdata-sections -flto=auto")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${ANMPC_MCU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections -flto=auto")
# Eigen is header-only: the build machine's copy serves the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
