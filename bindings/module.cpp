// escapade._core: the library to Python. Results are the records the commands write (the same
// keys), numeric arrays as numpy; the long runs release the GIL and heed Ctrl-C.
#include "bind.hpp"

#include "escapade/version.hpp"

PYBIND11_MODULE(_core, m) {
  using namespace escapade::bindings;
  m.doc() = "escapade: noise-induced transitions in periodically forced nonlinear oscillators";
  m.attr("__version__") = escapade::version;
  bind_models(m);
  bind_orbits(m);
  bind_mc(m);
  bind_basins(m);
  bind_sysid(m);
  bind_quasipotential(m);
  bind_rare(m);
}
