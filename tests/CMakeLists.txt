find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(escapade_test_main OBJECT main.cpp)
target_link_libraries(escapade_test_main PUBLIC Catch2::Catch2)

# Fast checks of single pieces.
add_executable(unit_tests unit/test_philox.cpp unit/test_model.cpp unit/test_atomic_file.cpp unit/test_inputs.cpp)
target_link_libraries(unit_tests PRIVATE escapade_test_main escapade::escapade)
# Random123's known-answer vectors, kept in the repository (tests/data/philox-kat-vectors.txt names its source).
target_compile_definitions(unit_tests PRIVATE ESCAPADE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
catch_discover_tests(unit_tests PROPERTIES LABELS unit)

# Numbers against analytic results and second methods.
add_executable(numeric_tests numeric/test_normals.cpp numeric/test_euler_maruyama.cpp numeric/test_shooting.cpp
               numeric/test_escape.cpp numeric/test_statistics.cpp
               numeric/test_continuation.cpp numeric/test_analytic.cpp
               numeric/test_cvodes.cpp numeric/test_basins.cpp numeric/test_sysid.cpp
               numeric/test_sysid_simulation.cpp numeric/test_quasipotential.cpp
               numeric/test_models.cpp numeric/test_schemes.cpp numeric/test_strong_order.cpp numeric/test_ams.cpp
               numeric/test_duffing_array.cpp numeric/test_prefactor.cpp numeric/test_polynomial.cpp
               numeric/test_function_model.cpp)
target_link_libraries(numeric_tests PRIVATE escapade_test_main escapade::escapade)
# The compiled model of examples/own_model, checked against the same equations at run time.
target_include_directories(numeric_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/own_model)
# Catch's [slow] tag is CTest's label slow too (ctest -LE slow leaves them out).
catch_discover_tests(numeric_tests TEST_SPEC "~[slow]" PROPERTIES LABELS numeric)
catch_discover_tests(numeric_tests TEST_SPEC "[slow]" PROPERTIES LABELS slow)

# find_package(Escapade CONFIG) from a separate project, against a fresh install of this one.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS unit)

# The unit tests and the parser fuzz test again under AddressSanitizer and UndefinedBehaviorSanitizer
# (the parsers' sources compiled in with them; the rest comes from the library). The whole build
# sanitized is the "sanitize" preset.
option(ESCAPADE_SANITIZED_TESTS "Build and run the unit and parser tests under ASan and UBSan" ON)
if(ESCAPADE_SANITIZED_TESTS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(escapade_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_executable(sanitized_tests main.cpp unit/test_philox.cpp unit/test_model.cpp unit/test_atomic_file.cpp unit/test_inputs.cpp
                 fuzz/test_fuzz_parsers.cpp ${PROJECT_SOURCE_DIR}/src/sysid/sweep_data.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/atomic_file.cpp ${PROJECT_SOURCE_DIR}/src/io/checkpoint.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/input_file.cpp ${PROJECT_SOURCE_DIR}/src/io/json.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/model_json.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/text.cpp)
  target_compile_options(sanitized_tests PRIVATE ${escapade_sanitizers} -O1)
  target_link_options(sanitized_tests PRIVATE ${escapade_sanitizers})
  target_include_directories(sanitized_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(sanitized_tests PRIVATE Catch2::Catch2 escapade::escapade)
  target_compile_definitions(sanitized_tests PRIVATE ESCAPADE_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
  catch_discover_tests(sanitized_tests TEST_PREFIX "sanitized: " PROPERTIES LABELS sanitized
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=print_stacktrace=1")
endif()

# libFuzzer (clang only) for long runs by hand: README "Fuzzing".
option(ESCAPADE_FUZZ "Build the libFuzzer target fuzz_parsers (clang)" OFF)
if(ESCAPADE_FUZZ)
  add_executable(fuzz_parsers fuzz/libfuzzer_parsers.cpp ${PROJECT_SOURCE_DIR}/src/sysid/sweep_data.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/json.cpp ${PROJECT_SOURCE_DIR}/src/io/model_json.cpp
                 ${PROJECT_SOURCE_DIR}/src/io/text.cpp)
  target_compile_options(fuzz_parsers PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_parsers PRIVATE -fsanitize=fuzzer,address,undefined)
  target_include_directories(fuzz_parsers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_parsers PRIVATE escapade::escapade)
endif()
