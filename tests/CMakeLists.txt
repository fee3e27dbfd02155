find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(escapade_test_main OBJECT main.cpp)
target_link_libraries(escapade_test_main PUBLIC Catch2::Catch2)

# Fast checks of single pieces.
add_executable(unit_tests unit/test_philox.cpp unit/test_model.cpp unit/test_atomic_file.cpp)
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
               numeric/test_models.cpp numeric/test_schemes.cpp numeric/test_ams.cpp)
target_link_libraries(numeric_tests PRIVATE escapade_test_main escapade::escapade)
catch_discover_tests(numeric_tests PROPERTIES LABELS numeric)

# find_package(Escapade CONFIG) from a separate project, against a fresh install of this one.
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS unit)
