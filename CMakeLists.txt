# 3.21: PROJECT_IS_TOP_LEVEL.
cmake_minimum_required(VERSION 3.21)
# One version: pyproject.toml's, passed by scikit-build-core; a plain CMake
# build reads it from there too.
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(ANMPC_VERSION "${SKBUILD_PROJECT_VERSION}")
else()
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" ANMPC_PYPROJECT)
  string(REGEX MATCH "\nversion = \"([0-9.]+)\"" _ "${ANMPC_PYPROJECT}")
  set(ANMPC_VERSION "${CMAKE_MATCH_1}")
endif()
project(anmpc VERSION ${ANMPC_VERSION} LANGUAGES CXX)

option(ANMPC_BUILD_PYTHON "Build the pybind11 module anmpc._core" OFF)
option(ANMPC_BUILD_TESTS "Build the C++ test executables" ${PROJECT_IS_TOP_LEVEL})
option(ANMPC_BUILD_BENCH "Build the C++ latency benchmarks" OFF)
option(ANMPC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ANMPC_BUILD_FUZZ "Build the libFuzzer harness (needs clang)" OFF)
option(ANMPC_NATIVE "Compile for the build machine's CPU (-march=native); wheels must not" OFF)
option(ANMPC_LTO "Link-time optimization of optimized GCC builds (the core, its module, tests and benchmarks)" ON)
option(ANMPC_MCU "The real-time core alone and the bare-metal paper loop (preset cortex-m7)" OFF)
option(ANMPC_BUILD_STATIC_TEST "With the tests: the real-time core built without exceptions, static storage" ON)
option(ANMPC_BUILD_SINGLE_TEST "With the tests (GCC): the real-time core in single precision, against double" ON)

# A subproject never changes its parent's build type.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Eigen: from the cmeel-eigen wheel when building under pip (its prefix is found
# through the build's own Python), else from the system.
find_package(Python COMPONENTS Interpreter QUIET)
if(Python_Interpreter_FOUND)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c "import cmeel, os; print(os.path.join(os.path.dirname(cmeel.__path__[0]), 'cmeel.prefix'))"
    OUTPUT_VARIABLE ANMPC_CMEEL_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(ANMPC_CMEEL_PREFIX AND EXISTS "${ANMPC_CMEEL_PREFIX}")
    list(APPEND CMAKE_PREFIX_PATH "${ANMPC_CMEEL_PREFIX}")
  endif()
endif()
find_package(Eigen3 3.4 CONFIG REQUIRED)

function(anmpc_set_warnings target)
  if(MSVC)
    target_compile_options(${target} PRIVATE /W4 $<$<BOOL:${ANMPC_WARNINGS_AS_ERRORS}>:/WX>)
  else()
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic $<$<BOOL:${ANMPC_WARNINGS_AS_ERRORS}>:-Werror>)
  endif()
endfunction()

# How every build of the core computes, whatever the consumer's flags: no
# fused multiply-add contraction, so that results do not depend on the CPU
# flags, and no errno from the math functions, which the core never reads (a
# square root is then one instruction, with no check and library call behind
# it). Neither changes a result. MSVC's /fp:precise (its default) never
# contracts; /fp:contract would.
if(MSVC)
  set(ANMPC_FLOAT_OPTIONS /fp:precise)
else()
  set(ANMPC_FLOAT_OPTIONS -ffp-contract=off -fno-math-errno)
endif()

# Link-time optimization: a controller step crosses a dozen small functions
# in separate files, and inlining them takes ~10 % of its instructions off
# without changing a result (docs/design.md §10). GCC only, where the core's
# archive can keep machine code beside its LTO bytecode (fat objects), so
# that a consumer building without LTO, or with another compiler, links the
# installed package as before. The microcontroller toolchain files set their own.
if(ANMPC_LTO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT ANMPC_MCU)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT ANMPC_LTO_SUPPORTED LANGUAGES CXX)
  if(ANMPC_LTO_SUPPORTED)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELEASE ON)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION_RELWITHDEBINFO ON)
  endif()
endif()

# The real-time core: no exceptions, strings or heap needed (a microcontroller
# build compiles these alone); the host part adds messages, the encoder model,
# the knotted trajectories and the simulator.
set(ANMPC_REALTIME_SOURCES
  cpp/src/arm_model.cpp
  cpp/src/plant.cpp
  cpp/src/mode_filter.cpp
  cpp/src/controller_config.cpp
  cpp/src/stop_path.cpp
  cpp/src/supervisor.cpp
  cpp/src/paper_chain.cpp
  cpp/src/delivered_torque.cpp
  cpp/src/momentum_chain.cpp
  cpp/src/controller.cpp
  cpp/src/controller_stop.cpp
  cpp/src/cosine_trajectory.cpp
  cpp/src/momentum_estimator.cpp
  cpp/src/residual_detector.cpp
  cpp/src/validation.cpp)
if(ANMPC_MCU)
  include(cmake/mcu.cmake)
  return()
endif()
add_library(anmpc_core STATIC
  ${ANMPC_REALTIME_SOURCES}
  cpp/src/validation_messages.cpp
  cpp/src/trajectory.cpp
  cpp/src/encoder.cpp
  cpp/src/physical_plant.cpp
  cpp/src/log_storage.cpp
  cpp/src/serial_chain.cpp
  cpp/src/simulator.cpp)
add_library(anmpc::core ALIAS anmpc_core)
set_target_properties(anmpc_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_include_directories(anmpc_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
                                             $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)  # the log storage's lock (simulate runs on several threads in a sweep)
target_link_libraries(anmpc_core PUBLIC Eigen3::Eigen PRIVATE Threads::Threads)
target_compile_features(anmpc_core PUBLIC cxx_std_17)
# PRIVATE: the float options govern the core's own arithmetic; the inline
# code a consumer compiles from the headers follows the consumer's flags.
target_compile_options(anmpc_core PRIVATE ${ANMPC_FLOAT_OPTIONS} $<IF:$<BOOL:${MSVC}>,/bigobj,$<$<CONFIG:Release>:-O3>>)
if(ANMPC_LTO_SUPPORTED)
  target_compile_options(anmpc_core PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-ffat-lto-objects>)
endif()
if(ANMPC_NATIVE)
  target_compile_options(anmpc_core PRIVATE $<IF:$<BOOL:${MSVC}>,/arch:AVX2,-march=native>)
endif()
anmpc_set_warnings(anmpc_core)

# The installed CMake package: find_package(anmpc CONFIG) then anmpc::core.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS anmpc_core EXPORT anmpcTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY cpp/include/anmpc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT anmpcTargets NAMESPACE anmpc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/anmpc)
configure_package_config_file(cmake/anmpcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/anmpcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/anmpc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/anmpcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/anmpcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/anmpcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/anmpc)

if(ANMPC_BUILD_PYTHON)
  find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core
    cpp/bindings/module.cpp
    cpp/bindings/expose_arm.cpp
    cpp/bindings/expose_controller.cpp
    cpp/bindings/expose_simulator.cpp
    cpp/bindings/expose_serial_arm.cpp
    cpp/bindings/expose_serial_chain.cpp
    cpp/bindings/construction_guard.cpp
    cpp/bindings/conversions.cpp)
  target_link_libraries(_core PRIVATE anmpc_core)
  target_compile_definitions(_core PRIVATE ANMPC_VERSION="${PROJECT_VERSION}")
  anmpc_set_warnings(_core)
  install(TARGETS _core LIBRARY DESTINATION anmpc)
endif()

if(ANMPC_BUILD_TESTS)
  enable_testing()
  # A ctest `name` from cpp/tests/test_<name>.cpp, linked to the host core.
  function(anmpc_add_core_test name)
    add_executable(test_${name} cpp/tests/test_${name}.cpp)
    target_link_libraries(test_${name} PRIVATE anmpc_core)
    anmpc_set_warnings(test_${name})
    add_test(NAME ${name} COMMAND test_${name})
  endfunction()
  anmpc_add_core_test(no_allocation)
  anmpc_add_core_test(bad_input)
  anmpc_add_core_test(small_lu)
  anmpc_add_core_test(physical_fits)
  anmpc_add_core_test(prior_fit)
  anmpc_add_core_test(delivered_torque)
  anmpc_add_core_test(residual_static)
  # Both factorizations compiled alike: no fused multiply-adds in either.
  target_compile_options(test_small_lu PRIVATE ${ANMPC_FLOAT_OPTIONS})
  anmpc_add_core_test(elbow_shift)
  anmpc_add_core_test(all_finite)
  anmpc_add_core_test(simulator_log)
  if(ANMPC_BUILD_STATIC_TEST AND NOT MSVC)
    # The real-time core compiled as a microcontroller build compiles it, on the host.
    add_executable(test_static_core cpp/tests/test_static_core.cpp ${ANMPC_REALTIME_SOURCES})
    target_include_directories(test_static_core PRIVATE cpp/include)
    target_link_libraries(test_static_core PRIVATE Eigen3::Eigen)
    target_compile_features(test_static_core PRIVATE cxx_std_17)
    target_compile_definitions(test_static_core PRIVATE ANMPC_STATIC_WINDOW=200 ANMPC_STATIC_GRID=1)
    target_compile_options(test_static_core PRIVATE -fno-exceptions -fno-rtti ${ANMPC_FLOAT_OPTIONS})
    anmpc_set_warnings(test_static_core)
    add_test(NAME static_core COMMAND test_static_core)
  endif()
  if(ANMPC_BUILD_SINGLE_TEST AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # The real-time core in single precision (Real = float, every literal a
    # float: GCC's -fsingle-precision-constant), closed loop against the double
    # core in one program; the inline namespaces keep the two apart.
    add_library(anmpc_rt_single STATIC ${ANMPC_REALTIME_SOURCES} cpp/src/validation_messages.cpp
                cpp/tests/single_precision_controller.cpp)
    target_include_directories(anmpc_rt_single PRIVATE cpp/include)
    target_link_libraries(anmpc_rt_single PRIVATE Eigen3::Eigen)
    target_compile_features(anmpc_rt_single PRIVATE cxx_std_17)
    target_compile_definitions(anmpc_rt_single PRIVATE ANMPC_SINGLE_PRECISION)
    target_compile_options(anmpc_rt_single PRIVATE -fsingle-precision-constant -Wdouble-promotion ${ANMPC_FLOAT_OPTIONS})
    anmpc_set_warnings(anmpc_rt_single)
    add_executable(test_single_precision cpp/tests/test_single_precision.cpp)
    target_link_libraries(test_single_precision PRIVATE anmpc_core anmpc_rt_single)
    anmpc_set_warnings(test_single_precision)
    add_test(NAME single_precision COMMAND test_single_precision)
  endif()
endif()

if(ANMPC_BUILD_FUZZ)
  add_executable(fuzz_controller cpp/fuzz/fuzz_controller.cpp)
  target_link_libraries(fuzz_controller PRIVATE anmpc_core)
  target_compile_options(fuzz_controller PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_controller PRIVATE -fsanitize=fuzzer)
  anmpc_set_warnings(fuzz_controller)
endif()

if(ANMPC_BUILD_BENCH)
  add_executable(bench_latency bench/bench_latency.cpp)
  target_link_libraries(bench_latency PRIVATE anmpc_core)
  anmpc_set_warnings(bench_latency)
endif()
