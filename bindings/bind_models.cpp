// The models as Python classes: keyword construction from their parameters (checked: finite, and
// no unknown names), attribute access, to_dict() (the "model" object of every output, its kind
// included, so Model(**record["model"]) and Model(record["model"]) round-trip), equality and
// pickling (on every protocol).
#include "bind.hpp"

#include "escapade/io/model_json.hpp"

#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace escapade::bindings {

namespace {

// The keyword arguments of a model, or a dict of its parameters (a record's "model").
template <class S>
S model_from_kwargs(const py::dict& kwargs) {
  S model = model_from_json<S>(to_json_value(kwargs), std::string(S::kind) + " model");
  validate_model(model);
  return model;
}

template <class S>
std::string model_repr(const char* name, const S& model) {
  std::string out = std::string(name) + "(";
  for (std::size_t i = 0; i < parameter_count(model); ++i)
    out += std::string(i ? ", " : "") + parameter_info(model, i).name + "=" +
           py::repr(py::float_(parameter_value(model, i))).cast<std::string>();
  return out + ")";
}

// What every model class has: dim, its period, drift, record, copy with changes, equality, pickling.
template <class S>
void bind_model_common(py::class_<S>& c, const char* name) {
  c.def_property_readonly_static("dim", [](const py::object&) { return S::dim; }, "state dimension");
  c.def_property_readonly("period", [](const S& s) { return period(s); }, "forcing period 2 pi / Omega");
  c.def(
      "drift",
      [](const S& s, double t, const std::vector<double>& state) {
        if (int(state.size()) != S::dim)
          throw std::invalid_argument("state must hold the " + std::to_string(S::dim) + " components of the state");
        typename S::State y;
        for (int i = 0; i < S::dim; ++i) y[i] = state[std::size_t(i)];
        const typename S::State dy = escapade::drift(s, t, y);
        py::array_t<double> out(S::dim);
        for (int i = 0; i < S::dim; ++i) out.mutable_at(i) = dy[i];
        return out;
      },
      py::arg("t"), py::arg("state"),
      "f(t, X), the noise-free vector field: the model's one force law, as the library evaluates it\n"
      "(for an integrator of one's own: scipy's solve_ivp(model.drift, ...)).");
  c.def("to_dict", [](const S& s) { return to_python(to_json(s)); }, "{'kind': ..., every parameter}");
  c.def(
      "replace", [](const S& s, const py::kwargs& kwargs) {
        S changed = model_from_json<S>(to_json_value(kwargs), std::string(S::kind) + " model", s);
        validate_model(changed);
        return changed;
      },
      "A copy with the given parameters changed.");
  c.def("__repr__", [name](const S& s) { return model_repr(name, s); });
  // Equal models: the same kind and parameters; another type is not ours to compare (NotImplemented).
  c.def(
      "__eq__",
      [](const S& a, const py::object& other) -> py::object {
        if (!py::isinstance<S>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        return py::bool_(to_json(a) == to_json(other.cast<const S&>()));
      },
      py::arg("other"));
  // Pickled as (the class, (its dict,)): every protocol, 0 and 1 included, rebuilds it by calling
  // the class on the dict (pybind11's own pickle support needs protocol 2). A function model does
  // not pickle (its function is not data): python_model(f, **record["model"]) rebuilds it.
  if constexpr (!is_function_model<S>::value)
    c.def("__reduce__", [](const py::object& self) {
      return py::make_tuple(py::type::of(self), py::make_tuple(to_python(to_json(self.cast<const S&>()))));
    });
}

// A function model's spec from what escapade.python_model() checked and compiled: the record (its
// names, noise, guesses and what made it), the parameters in the order the function reads them, the
// function's address and the Python object that keeps it alive.
template <class S>
S function_model(const py::dict& record, const std::vector<std::string>& parameters, const std::vector<double>& values,
                 const std::vector<std::string>& help, const std::vector<double>& noise,
                 const std::vector<std::vector<double>>& guesses, const std::vector<double>& response_range,
                 std::uintptr_t address, const py::object& owner) {
  auto spec = std::make_shared<FunctionModelSpec>();
  const nlohmann::json j = to_json_value(record);
  spec->dof = S::dof;
  for (const char* key : {"coordinates", "velocities"})
    for (const auto& n : j.at(key)) spec->states.push_back(n.get<std::string>());
  if (int(spec->states.size()) != S::dim) throw std::invalid_argument(std::string(S::kind) + ": wrong number of state names");
  if (parameters.size() != values.size() || help.size() != values.size())
    throw std::invalid_argument(std::string(S::kind) + ": one value and one help line per parameter");
  spec->parameters = parameters;
  spec->defaults = values;
  spec->help = help;
  spec->omega = -1;
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i] == "Omega") spec->omega = int(i);
  if (spec->omega < 0) throw std::invalid_argument(std::string(S::kind) + ": the parameters need Omega, the forcing frequency");
  if (int(noise.size()) != S::dof * S::dof) throw std::invalid_argument(std::string(S::kind) + ": the noise is a dof x dof matrix");
  spec->noise = noise;
  for (const auto& g : guesses)
    if (int(g.size()) != S::dim) throw std::invalid_argument(std::string(S::kind) + ": a guess holds every state component");
  spec->guesses = guesses;
  if (response_range.size() == 2) spec->response_range = {response_range[0], response_range[1]};
  spec->acceleration = reinterpret_cast<AccelerationFunction>(address);
  // The owner is released with the GIL held, from whichever thread drops the last copy.
  spec->owner = std::shared_ptr<const void>(new py::object(owner), [](const void* p) {
    if (!Py_IsInitialized()) return;  // the interpreter is gone: nothing left to release
    py::gil_scoped_acquire gil;
    delete static_cast<const py::object*>(p);
  });
  spec->record = j.dump();
  S model(spec);
  validate_model(model);
  return model;
}

// A run-time model (models/polynomial.hpp): built from its equations' dict; its parameters are
// the dict's, read as attributes and changed by replace().
template <class S>
void bind_runtime_model(py::module_& m, const char* name) {
  const std::string doc =
      is_function_model<S>::value
          ? std::string("A model from a Python function (") + std::to_string(S::dof) +
                " coordinate(s)): its accelerations a(q, v, theta, parameters); build it with escapade.python_model()"
          : std::string("A run-time polynomial model (") + std::to_string(S::dof) + " coordinate(s), " +
                std::to_string(S::dim - 2 * S::dof) + " auxiliary state(s)); build it with escapade.polynomial()"
                " or model_from_dict() from its dict:\n"
                "{'kind': 'polynomial', 'coordinates': [...], 'parameters': {...}, 'equations': {...}, ...}";
  py::class_<S> c(m, name, doc.c_str());
  if constexpr (is_function_model<S>::value) {
    c.def(py::init(&function_model<S>), py::arg("record"), py::arg("parameters"), py::arg("values"), py::arg("help"),
          py::arg("noise"), py::arg("guesses"), py::arg("response_range"), py::arg("address"), py::arg("owner"),
          "Built by escapade.python_model(), which checks and compiles the function.");
    c.def_property_readonly("function_owner", [](const S& s) { return *static_cast<const py::object*>(s.spec().owner.get()); },
                            "the Python object holding the function (escapade._python_model's)");
  } else {
    c.def(py::init([](const py::dict& spec) {
            S model = model_from_json<S>(to_json_value(spec), "polynomial model");
            validate_model(model);
            return model;
          }),
          py::arg("spec"), "The model from its dict (a record's 'model').");
  }
  c.def_property_readonly_static("kind", [](const py::object&) { return S::kind; }, "the model's name in the registry");
  c.def_property_readonly("state_names", [](const S& s) { return state_names(s); }, "the state's components, in order");
  c.def_property_readonly("parameters", [](const S& s) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < parameter_count(s); ++i) names.push_back(parameter_info(s, i).name);
    return names;
  }, "the parameters' names");
  c.def_property_readonly("Omega", [](const S& s) { return s.Omega; }, "forcing frequency");
  c.def("__getattr__", [](const S& s, const std::string& attr) {
    const int i = find_parameter(s, attr);
    if (i < 0) throw py::attribute_error("'" + std::string(S::kind) + "' model has no parameter '" + attr + "'");
    return parameter_value(s, std::size_t(i));
  });
  bind_model_common(c, name);
}

template <class S>
void bind_model(py::module_& m, const char* name) {
  if constexpr (is_runtime_model<S>) {
    bind_runtime_model<S>(m, name);
  } else {
  std::string doc = std::string(S::equation) + "\n\nParameters (keywords):";
  for (const Parameter<S>& p : S::parameters) doc += std::string("\n  ") + p.name + ": " + p.help;
  py::class_<S> c(m, name, doc.c_str());
  c.def(py::init([](const py::dict& parameters) { return model_from_kwargs<S>(parameters); }), py::arg("parameters"),
        "The model from a dict of its parameters (a record's 'model', its 'kind' included; how a pickle\n"
        "rebuilds it); the rest keep their defaults.");
  c.def(py::init([](const py::kwargs& kwargs) { return model_from_kwargs<S>(kwargs); }),
        "The model with the given parameters (keywords; the rest keep their defaults).");
  for (const Parameter<S>& p : S::parameters) {
    double S::*member = p.member;
    const std::string pname = p.name;
    c.def_property(
        p.name, [member](const S& s) { return s.*member; },
        [member, pname](S& s, double value) {
          S changed = s;
          changed.*member = value;
          validate_model(changed);
          s = changed;
        },
        p.help);
  }
  c.def_property_readonly_static("kind", [](const py::object&) { return S::kind; }, "the model's name in every output");
  c.def_property_readonly_static(
      "state_names", [](const py::object&) { return std::vector<std::string>(S::state_names.begin(), S::state_names.end()); },
      "the state's components, in order");
  c.def_property_readonly_static("parameters", [](const py::object&) {
    std::vector<std::string> names;
    for (const Parameter<S>& p : S::parameters) names.push_back(p.name);
    return names;
  }, "the parameters' names");
  bind_model_common(c, name);
  }
}

}  // namespace

void bind_models(py::module_& m) {
#define ESCAPADE_BIND_MODEL(M) bind_model<M>(m, #M);
  ESCAPADE_MODELS(ESCAPADE_BIND_MODEL)
#undef ESCAPADE_BIND_MODEL
  m.def(
      "model_from_dict",
      [](const py::dict& record) {
        // The model object first: a record's other contents (arrays) are not the model's business.
        py::dict d = record;
        if (record.contains("model") && py::isinstance<py::dict>(record["model"])) {
          d = record["model"];
        } else if (record.contains("settings") && py::isinstance<py::dict>(record["settings"]) &&
                   record["settings"].cast<py::dict>().contains("model")) {
          d = record["settings"]["model"];
        }
        const nlohmann::json j = to_json_value(d);
        return with_model_kind<py::object>(model_kind(j), [&](auto tag) {
          using S = typename decltype(tag)::type;
          S model = model_from_json<S>(j, "model");
          validate_model(model);
          return py::cast(model);
        });
      },
      py::arg("record"),
      "The model of a record: a dict of its parameters with its 'kind', or any output holding one under\n"
      "'model' or 'settings.model'.");
}

}  // namespace escapade::bindings
