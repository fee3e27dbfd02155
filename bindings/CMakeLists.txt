set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)
# NO_EXTRAS: no link-time optimisation, which doubles the build for no measurable gain here.
pybind11_add_module(_core NO_EXTRAS module.cpp)
target_link_libraries(_core PRIVATE escapade::escapade)
# Built into the package folder, so that `python/` on the path is the package, as installed.
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${PROJECT_SOURCE_DIR}/python/escapade")
