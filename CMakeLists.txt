cmake_minimum_required(VERSION 3.25)
# SUNDIALS' exported targets need the C language as well.
project(Escapade VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Noise-induced transitions in periodically forced nonlinear oscillators")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# Portable by default: the Monte Carlo kernel is compiled for the x86-64 baseline, AVX2 and AVX-512
# and picks the best the CPU runs when the library loads. ON compiles everything for this machine
# (scripts/setup.sh does, for the tests and benchmarks here).
option(ESCAPADE_NATIVE "Compile escapade's own targets for this machine's instruction set" OFF)
# Tests, benchmarks and the Python module are on by default only when escapade is the project
# being built (not a subproject), and each is skipped with a message naming what it needs when that
# is missing, unless it was asked for explicitly.
option(ESCAPADE_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(ESCAPADE_BUILD_PYTHON "Build the pybind11 module escapade._core" ${PROJECT_IS_TOP_LEVEL})
option(ESCAPADE_BUILD_BENCH "Build the benchmarks in bench/" ${PROJECT_IS_TOP_LEVEL})
# escape_mc_mpi, basins_mpi and escape_rate_mpi, over MPI processes: AUTO builds them when MPI is found, ON requires it.
set(ESCAPADE_MPI AUTO CACHE STRING "Build escape_mc_mpi, basins_mpi and escape_rate_mpi (AUTO, ON, OFF)")
set_property(CACHE ESCAPADE_MPI PROPERTY STRINGS AUTO ON OFF)

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)
# The "sanitize" preset: every target under AddressSanitizer and UndefinedBehaviorSanitizer.
option(ESCAPADE_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(ESCAPADE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 flags the undefined pass-through operand of its own AVX-512 intrinsics (GCC bug 105593).
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-maybe-uninitialized>)
endif()

# Every prerequisite is looked for first, and what is missing is said in one message with the
# package names that provide it (README: "Prerequisites").
message(STATUS "escapade: looking for Eigen 3.4, Random123, OpenMP, nlohmann_json, CLI11, SUNDIALS 6, NLopt, Boost.Math")
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_package(Random123 QUIET)
find_package(OpenMP QUIET COMPONENTS CXX)
find_package(nlohmann_json 3 QUIET)
find_package(CLI11 2 QUIET)
find_package(SUNDIALS 6 QUIET)
find_package(NLopt 2.7 QUIET)
find_package(Boost 1.74 QUIET)
set(escapade_missing "")
foreach(dep IN ITEMS
        "Eigen3|Eigen 3.4|libeigen3-dev|eigen|eigen"
        "Random123|Random123|librandom123-dev|random123|random123"
        "OpenMP|OpenMP for C++|libgomp (gcc)|openmp (llvm-openmp)|libomp"
        "nlohmann_json|nlohmann_json 3|nlohmann-json3-dev|nlohmann_json|nlohmann-json"
        "CLI11|CLI11 2|libcli11-dev|cli11|cli11"
        "SUNDIALS|SUNDIALS 6 (CVODES)|libsundials-dev|sundials=6|sundials"
        "NLopt|NLopt 2.7|libnlopt-cxx-dev|nlopt|nlopt"
        "Boost|Boost.Math 1.74|libboost-math-dev|boost-cpp|boost")
  string(REPLACE "|" ";" fields "${dep}")
  list(GET fields 0 pkg)
  list(GET fields 1 what)
  list(GET fields 2 debian)
  list(GET fields 3 conda)
  list(GET fields 4 brew)
  if(NOT ${pkg}_FOUND)
    string(APPEND escapade_missing "\n  ${what}: Debian ${debian}, conda-forge ${conda}, Homebrew ${brew}")
  endif()
endforeach()
if(escapade_missing)
  message(FATAL_ERROR "escapade needs, and this machine lacks:${escapade_missing}\n"
                      "Install them (scripts/setup.sh does on Debian) and configure again.")
endif()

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
# The layout of every struct holding a fixed-size Eigen matrix is the same whatever the instruction
# set (Eigen aligns to 16 bytes, not to AVX-512's 64), so the kernels compiled for different ones,
# and a user's code compiled with other flags, share the library's structs.
target_compile_definitions(escapade_core INTERFACE EIGEN_MAX_STATIC_ALIGN_BYTES=16)
if(ESCAPADE_NATIVE)
  add_compile_options(-march=native)
endif()
# A build for one model of your own (docs/howto/new_model.md, examples/own_model): the library and
# the commands instantiated for that model and the paper's Duffing only, a few minutes instead of
# every shipped model's half hour. The tests, benchmarks and Python module need every model: off.
set(ESCAPADE_USER_MODEL "" CACHE STRING "The C++ type (in namespace escapade) of a model of your own to build for alone")
set(ESCAPADE_USER_MODEL_HEADER "" CACHE FILEPATH "The header defining ESCAPADE_USER_MODEL")
if(ESCAPADE_USER_MODEL)
  if(NOT IS_ABSOLUTE "${ESCAPADE_USER_MODEL_HEADER}" OR NOT EXISTS "${ESCAPADE_USER_MODEL_HEADER}")
    message(FATAL_ERROR "escapade: ESCAPADE_USER_MODEL=${ESCAPADE_USER_MODEL} needs ESCAPADE_USER_MODEL_HEADER, the "
                        "absolute path of the header defining it (given: '${ESCAPADE_USER_MODEL_HEADER}')")
  endif()
  target_compile_definitions(escapade_core INTERFACE "ESCAPADE_USER_MODEL=${ESCAPADE_USER_MODEL}"
                             "ESCAPADE_USER_MODEL_HEADER=\"${ESCAPADE_USER_MODEL_HEADER}\"")
  set(ESCAPADE_BUILD_TESTS OFF)
  set(ESCAPADE_BUILD_BENCH OFF)
  set(ESCAPADE_BUILD_PYTHON OFF)
  message(STATUS "escapade: built for ${ESCAPADE_USER_MODEL} (and duffing) alone; no tests, benchmarks or Python module")
endif()

# --- escapade::escapade: ensemble runner, statistics, output ----------------------------------
# The library in two parts: escapade_mc, what escape_mc needs (the Monte Carlo, the landscape and
# continuation, basins for the capture checks, the records and statistics), which the README's
# first command builds alone; and escapade, the rest (splitting, the quasipotential, system
# identification, the CVODES period map) on top of it. Users link escapade::escapade for both.
add_library(escapade_mc STATIC
  src/basins/basins.cpp
  src/basins/record.cpp
  src/continuation/frequency_response.cpp
  src/continuation/record.cpp
  src/io/atomic_file.cpp
  src/io/checkpoint.cpp
  src/io/input_file.cpp
  src/io/json.cpp
  src/io/model_json.cpp
  src/io/polynomial_json.cpp
  src/io/npy.cpp
  src/io/table.cpp
  src/io/text.cpp
  src/mc/ensemble.cpp
  src/mc/escape_problem.cpp
  src/mc/record.cpp
  src/orbit/record.cpp
  src/statistics/barrier_fit.cpp
  src/statistics/destinations.cpp
  src/statistics/distributions.cpp
  src/statistics/rate.cpp
  src/statistics/record.cpp
  src/statistics/summary.cpp
  src/statistics/survival.cpp)
add_library(escapade::mc ALIAS escapade_mc)
set_target_properties(escapade_mc PROPERTIES EXPORT_NAME mc)
target_link_libraries(escapade_mc PUBLIC escapade::core OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json
  PRIVATE Boost::headers)
add_library(escapade STATIC
  src/orbit/cvodes_period_map.cpp
  src/quasipotential/action_plot.cpp
  src/quasipotential/quasipotential.cpp
  src/quasipotential/minimum_action.cpp
  src/quasipotential/orbit_frame.cpp
  src/quasipotential/prefactor.cpp
  src/quasipotential/record.cpp
  src/rare/rare_event.cpp
  src/rare/record.cpp
  src/sysid/fit.cpp
  src/sysid/record.cpp
  src/sysid/simulated_sweep.cpp
  src/sysid/sweep_data.cpp
  src/sysid/trial_protocol.cpp)
add_library(escapade::escapade ALIAS escapade)
target_link_libraries(escapade PUBLIC escapade::mc
  PRIVATE NLopt::nlopt Boost::headers SUNDIALS::cvodes_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunmatrixdense_shared)

add_library(escapade_cli STATIC src/cli/checkpoint.cpp src/cli/options.cpp src/cli/run.cpp)
target_link_libraries(escapade_cli PUBLIC escapade::mc CLI11::CLI11)
foreach(command escape_mc escape_rate frequency_response sysid quasipotential basins)
  add_executable(${command} src/cli/${command}.cpp)
  target_link_libraries(${command} PRIVATE escapade_cli)
  if(NOT command STREQUAL "escape_mc")  # escape_mc needs escapade_mc alone
    target_link_libraries(${command} PRIVATE escapade::escapade)
  endif()
endforeach()
set(escapade_commands escape_mc escape_rate frequency_response basins sysid quasipotential)
# The MPI builds are executables of their own, so the serial commands need no MPI runtime.
if(NOT ESCAPADE_MPI STREQUAL "OFF")
  if(ESCAPADE_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS CXX)
  else()
    find_package(MPI QUIET COMPONENTS CXX)
  endif()
  if(MPI_CXX_FOUND)
    foreach(command escape_mc basins escape_rate)
      add_executable(${command}_mpi src/cli/${command}.cpp)
      target_compile_definitions(${command}_mpi PRIVATE ESCAPADE_WITH_MPI)
      target_link_libraries(${command}_mpi PRIVATE escapade_cli escapade::escapade MPI::MPI_CXX)
    endforeach()
    list(APPEND escapade_commands escape_mc_mpi basins_mpi escape_rate_mpi)
    message(STATUS "escapade: MPI ${MPI_CXX_VERSION} found: building escape_mc_mpi, basins_mpi and escape_rate_mpi")
  else()
    message(STATUS "escapade: no MPI (Debian libopenmpi-dev; scripts/setup.sh --mpi): the *_mpi commands are not built")
  endif()
endif()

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
install(TARGETS escapade_core escapade_mc escapade EXPORT EscapadeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ${escapade_commands} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# A pip install carries the commands inside the package, where its console scripts find them.
if(SKBUILD AND NOT SKBUILD_STATE STREQUAL "editable")
  install(TARGETS escape_mc escape_rate frequency_response basins sysid quasipotential RUNTIME DESTINATION escapade/bin
          COMPONENT python)
endif()
install(DIRECTORY include/escapade DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES "${PROJECT_BINARY_DIR}/include/escapade/version.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/escapade)
install(EXPORT EscapadeTargets NAMESPACE escapade:: DESTINATION ${ESCAPADE_CMAKE_DIR})
configure_package_config_file(cmake/EscapadeConfig.cmake.in
  "${PROJECT_BINARY_DIR}/EscapadeConfig.cmake" INSTALL_DESTINATION ${ESCAPADE_CMAKE_DIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/EscapadeConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/EscapadeConfig.cmake" "${PROJECT_BINARY_DIR}/EscapadeConfigVersion.cmake"
              cmake/FindRandom123.cmake DESTINATION ${ESCAPADE_CMAKE_DIR})
