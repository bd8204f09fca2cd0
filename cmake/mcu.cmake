# The microcontroller build (included by CMakeLists.txt when ANMPC_MCU is on):
# the real-time core alone, with static window storage, and the bare-metal
# paper loop for QEMU's mps2 boards, one image per chain: Cortex-M7 in double
# (preset cortex-m7), Cortex-M4F in single precision (preset cortex-m4f).
set(ANMPC_MCU_WINDOW 200 CACHE STRING "Mode-filter window capacity of the paper-chain image")
set(ANMPC_MCU_CHAINS "paper;momentum" CACHE STRING "The chains to build an image of")
option(ANMPC_MCU_SINGLE_PRECISION "The core in single precision (Real = float, float literals)" OFF)
foreach(chain IN LISTS ANMPC_MCU_CHAINS)
  add_library(anmpc_rt_${chain} STATIC ${ANMPC_REALTIME_SOURCES})
  target_include_directories(anmpc_rt_${chain} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp/include)
  target_link_libraries(anmpc_rt_${chain} PUBLIC Eigen3::Eigen)
  target_compile_features(anmpc_rt_${chain} PUBLIC cxx_std_17)
  target_compile_options(anmpc_rt_${chain} PRIVATE ${ANMPC_FLOAT_OPTIONS})
  if(ANMPC_MCU_SINGLE_PRECISION)
    # PUBLIC: the loop program must see the same Real as the core.
    target_compile_definitions(anmpc_rt_${chain} PUBLIC ANMPC_SINGLE_PRECISION)
    target_compile_options(anmpc_rt_${chain} PUBLIC -fsingle-precision-constant -Wdouble-promotion)
  endif()
  anmpc_set_warnings(anmpc_rt_${chain})
  add_executable(paper_loop_${chain} cpp/mcu/paper_loop.cpp cpp/mcu/startup.cpp cpp/mcu/semihosting.cpp)
  target_link_libraries(paper_loop_${chain} PRIVATE anmpc_rt_${chain} m)
  target_link_options(paper_loop_${chain} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/cpp/mcu/mps2.ld
                      -Wl,-Map=paper_loop_${chain}.map)
  anmpc_set_warnings(paper_loop_${chain})
endforeach()
# The paper chain keeps 7 windows of N samples and the grid's counts (and no
# momentum ring, and no law through the actuator: 808 B of flash its 48 KB
# budget has not); the momentum chain needs no mode filter, and its ring holds
# the 20 blocks of its default 0.2 s interval (0.01 s blocks). Neither holds
# the real arm's gravity and Coulomb friction (ANMPC_ARM_TERMS): their ring
# sums and larger fits take more RAM than the 8 KB budget has.
if(TARGET anmpc_rt_paper)
  target_compile_definitions(anmpc_rt_paper PUBLIC ANMPC_STATIC_WINDOW=${ANMPC_MCU_WINDOW} ANMPC_STATIC_GRID=1
                             ANMPC_STATIC_MOMENTUM_BLOCKS=1 ANMPC_LAW_PREDICTION=0 ANMPC_ARM_TERMS=0)
  target_compile_definitions(paper_loop_paper PRIVATE ANMPC_MCU_CHAIN_PAPER=1)
endif()
if(TARGET anmpc_rt_momentum)
  target_compile_definitions(anmpc_rt_momentum PUBLIC ANMPC_STATIC_WINDOW=0 ANMPC_STATIC_GRID=1
                             ANMPC_STATIC_MOMENTUM_BLOCKS=20 ANMPC_ARM_TERMS=0)
endif()
# The cold code, at -Os: the config's rules (checked once, at construction),
# the safe stop (a step in a stop runs no estimator), and the actuator's
# model beyond its inline ideal case (only an arm whose model holds a lag or
# a delay runs it).
set_source_files_properties(cpp/src/controller_config.cpp cpp/src/controller_stop.cpp cpp/src/stop_path.cpp
                            cpp/src/delivered_torque.cpp
                            PROPERTIES COMPILE_OPTIONS -Os)
