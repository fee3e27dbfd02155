# pybind11 from the virtual environment (PyPI): Debian's 2.10 predates numpy 2, whose dtype
# layout it misreads (every element of a returned array read as the first).
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                OUTPUT_VARIABLE pybind11_cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "pybind11 is not installed for ${Python_EXECUTABLE}: run scripts/setup.sh")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.12 REQUIRED CONFIG PATHS "${pybind11_cmake_dir}" NO_DEFAULT_PATH)
# NO_EXTRAS: no link-time optimisation, which doubles the build for no measurable gain here.
pybind11_add_module(_core NO_EXTRAS module.cpp quasipotential.cpp)
target_link_libraries(_core PRIVATE escapade::escapade)
# Built into the package folder, so that `python/` on the path is the package, as installed.
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_SOURCE_DIR}/python/escapade")
# pip install . (scikit-build-core): the module goes into the package, nothing else. An editable
# install (scripts/setup.sh) imports the package from python/, where the module is built: a copy
# installed beside it would go stale at the next build.
if(SKBUILD AND NOT SKBUILD_STATE STREQUAL "editable")
  install(TARGETS _core LIBRARY DESTINATION escapade COMPONENT python)
endif()
