cmake_minimum_required(VERSION 3.25)
# SUNDIALS' exported targets need the C language as well.
project(Escapade VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Noise-induced transitions in periodically forced nonlinear oscillators")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(ESCAPADE_NATIVE "Compile for this machine's instruction set (the noise generator vectorises with it)" ON)
# Tests, benchmarks and the Python module are on by default only when escapade is the project
# being built (not a subproject), and each is skipped with a message naming what it needs when that
# is missing, unless it was asked for explicitly.
option(ESCAPADE_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(ESCAPADE_BUILD_PYTHON "Build the pybind11 module escapade._core" ${PROJECT_IS_TOP_LEVEL})
option(ESCAPADE_BUILD_BENCH "Build the benchmarks in bench/" ${PROJECT_IS_TOP_LEVEL})

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 flags the undefined pass-through operand of its own AVX-512 intrinsics (GCC bug 105593).
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Random123 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(NLopt 2.7 REQUIRED)

# --- escapade::core: header-only model, noise, steppers, orbits, detector ---------------------
configure_file(include/escapade/version.hpp.in "${PROJECT_BINARY_DIR}/include/escapade/version.hpp" @ONLY)
add_library(escapade_core INTERFACE)
add_library(escapade::core ALIAS escapade_core)
set_target_properties(escapade_core PROPERTIES EXPORT_NAME core)
target_include_directories(escapade_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(escapade_core INTERFACE cxx_std_17)
target_link_libraries(escapade_core INTERFACE Eigen3::Eigen Random123::Random123)
# The noise kernels vectorise only when sqrt need not set errno; simd loops are marked for OpenMP.
# No fused multiply-adds the source did not write: a contraction depends on the instruction set and
# on how the compiler inlines, so results would differ between builds of the same source.
target_compile_options(escapade_core INTERFACE "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno;-fopenmp-simd;-ffp-contract=off>")
# The instruction set is part of the interface: Eigen's alignment, hence the layout of every
# struct holding a fixed-size matrix, depends on it, so users compile with the library's flags.
if(ESCAPADE_NATIVE)
  target_compile_options(escapade_core INTERFACE -march=native)
endif()

# --- escapade::escapade: ensemble runner, statistics, output ----------------------------------
add_library(escapade STATIC
  src/basins/basins.cpp
  src/continuation/frequency_response.cpp
  src/mc/ensemble.cpp
  src/mc/escape_problem.cpp
  src/mc/statistics.cpp
  src/orbit/cvodes_period_map.cpp
  src/quasipotential/action_plot.cpp
  src/quasipotential/system.cpp
  src/quasipotential/minimum_action.cpp
  src/quasipotential/orbit_frame.cpp
  src/sysid/fit.cpp
  src/sysid/simulated_sweep.cpp
  src/sysid/sweep_data.cpp
  src/sysid/trial_protocol.cpp
  src/io/atomic_file.cpp
  src/io/npy.cpp
  src/io/records.cpp)
add_library(escapade::escapade ALIAS escapade)
target_link_libraries(escapade PUBLIC escapade::core OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRIVATE NLopt::nlopt SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared)

# --- command line ---------------------------------------------------------------------------------
add_executable(escape_mc src/cli/escape_mc.cpp)
target_link_libraries(escape_mc PRIVATE escapade::escapade CLI11::CLI11)
add_executable(frequency_response src/cli/frequency_response.cpp)
target_link_libraries(frequency_response PRIVATE escapade::escapade CLI11::CLI11)
add_executable(sysid src/cli/sysid.cpp)
target_link_libraries(sysid PRIVATE escapade::escapade CLI11::CLI11)
add_executable(quasipotential src/cli/quasipotential.cpp)
target_link_libraries(quasipotential PRIVATE escapade::escapade CLI11::CLI11)
add_executable(basins src/cli/basins.cpp)
target_link_libraries(basins PRIVATE escapade::escapade CLI11::CLI11)

if(ESCAPADE_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
if(ESCAPADE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ESCAPADE_BUILD_TESTS)
  find_package(Catch2 2.13 QUIET)
  if(Catch2_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(WARNING "escapade: the tests need Catch2 2.13 (Debian: catch2, conda-forge: catch2=2, Homebrew: catch2@2); "
                    "they are not built. Set -DESCAPADE_BUILD_TESTS=OFF to silence this.")
  endif()
endif()

# --- install and export: find_package(Escapade CONFIG) gives escapade::core and escapade::escapade
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(ESCAPADE_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Escapade")
install(TARGETS escapade_core escapade EXPORT EscapadeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS escape_mc frequency_response basins sysid quasipotential RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/escapade DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${PROJECT_BINARY_DIR}/include/escapade/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/escapade)
install(EXPORT EscapadeTargets NAMESPACE escapade:: DESTINATION ${ESCAPADE_CMAKE_DIR})
configure_package_config_file(cmake/EscapadeConfig.cmake.in
  "${PROJECT_BINARY_DIR}/EscapadeConfig.cmake" INSTALL_DESTINATION ${ESCAPADE_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/EscapadeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/EscapadeConfig.cmake" "${PROJECT_BINARY_DIR}/EscapadeConfigVersion.cmake"
              cmake/FindRandom123.cmake DESTINATION ${ESCAPADE_CMAKE_DIR})
