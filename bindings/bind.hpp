#pragma once
// The binding files' shared declarations: one bind_<domain> per area of the library, each
// defining the functions of that area for every shipped model (pybind11 picks the overload by the
// model's type).
#include "convert.hpp"
#include "watch.hpp"

#include "escapade/models/registry.hpp"

#include <pybind11/pybind11.h>

namespace escapade::bindings {

void bind_models(py::module_& m);
void bind_mc(py::module_& m);
void bind_orbits(py::module_& m);
void bind_basins(py::module_& m);
void bind_sysid(py::module_& m);
void bind_quasipotential(py::module_& m);
void bind_rare(py::module_& m);

// f(ModelTag<S>{}) for every shipped model.
template <class F>
void for_models(F&& f) {
  for_each_model(f);
}

}  // namespace escapade::bindings
