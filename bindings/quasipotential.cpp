// escapade._core, the quasipotential part: minimum-action barriers and paths both ways.
#include <pybind11/pybind11.h>

namespace py = pybind11;

void bind_quasipotential(py::module_& m) { (void)m; }
