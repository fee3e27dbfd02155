# pybind11 from the Python environment (PyPI): Debian's 2.10 predates numpy 2, whose dtype
# layout it misreads (every element of a returned array read as the first). Without it the module
# is skipped with a message, except in a pip build, which exists to make it.
find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
set(rc 1)
if(Python_FOUND)
  execute_process(COMMAND "${Python_EXECUTABLE}" -m pybind11 --cmakedir
                  OUTPUT_VARIABLE pybind11_cmake_dir OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE rc ERROR_QUIET)
endif()
if(NOT rc EQUAL 0)
  set(why "the Python module escapade._core needs Python >= 3.9 with its headers and pybind11 >= 2.12 "
          "(pip install pybind11, or scripts/setup.sh); found Python: '${Python_EXECUTABLE}'")
  if(SKBUILD)
    message(FATAL_ERROR "${why}")
  endif()
  message(WARNING "escapade: ${why}; the module is not built (-DESCAPADE_BUILD_PYTHON=OFF silences this)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.12 REQUIRED CONFIG PATHS "${pybind11_cmake_dir}" NO_DEFAULT_PATH)
# NO_EXTRAS: no link-time optimisation, which doubles the build for no measurable gain here.
pybind11_add_module(_core NO_EXTRAS module.cpp bind_models.cpp bind_mc.cpp bind_orbits.cpp bind_basins.cpp
                    bind_sysid.cpp bind_quasipotential.cpp bind_rare.cpp)
target_link_libraries(_core PRIVATE escapade::escapade)
# Built into the package folder, so that `python/` on the path is the package, as installed.
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_SOURCE_DIR}/python/escapade")
# pip install . (scikit-build-core): the module goes into the package, nothing else. An editable
# install (scripts/setup.sh) imports the package from python/, where the module is built: a copy
# installed beside it would go stale at the next build.
if(SKBUILD AND NOT SKBUILD_STATE STREQUAL "editable")
  install(TARGETS _core LIBRARY DESTINATION escapade COMPONENT python)
endif()
