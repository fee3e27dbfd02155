#include "escapade/orbit/record.hpp"

#include "escapade/io/json.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/models/registry.hpp"

namespace escapade {

template <class S>
nlohmann::json to_json(const PeriodicOrbit<S>& o) {
  nlohmann::json mu = nlohmann::json::array();
  for (int i = 0; i < S::dim; ++i) mu.push_back({o.multipliers[i].real(), o.multipliers[i].imag()});
  return {{"section_point", vector_json(o.y0)},
          {"monodromy", matrix_json(o.monodromy)},
          {"stability", to_string(o.stability)},
          {"floquet_type", to_string(o.type)},
          {"floquet_multipliers", mu},
          {"first_harmonic_amplitude", o.amplitude},
          {"max_abs_x", o.max_abs_x},
          {"residual", o.residual}};
}

template <class S>
nlohmann::json to_json(const Landscape<S>& l) {
  nlohmann::json orbits = nlohmann::json::array();
  for (const LandscapeOrbit<S>& o : l.orbits) {
    nlohmann::json j = to_json(o.orbit);
    nlohmann::json amplitudes = nlohmann::json::object();
    for (int i = 0; i < S::dof; ++i) amplitudes[state_name(l.model, i)] = o.amplitudes[std::size_t(i)];
    j["name"] = o.name;
    j["unstable_dimension"] = o.unstable_dimension;
    j["index"] = o.index;
    j["amplitudes"] = amplitudes;
    orbits.push_back(j);
  }
  return {{"model", to_json(l.model)},   {"Omega", l.model.Omega},     {"orbits", orbits},
          {"stable", l.stable_names()},  {"index_sum", l.index_sum}, {"complete", l.complete},
          {"completeness", l.completeness}};
}

nlohmann::json to_json(const CaptureCheck& c) {
  return {{"safe", c.safe}, {"samples", c.samples}, {"periods", c.periods}, {"worst_distance", number(c.worst_distance)}};
}

#define ESCAPADE_INSTANTIATE(M)                                  \
  template nlohmann::json to_json<M>(const PeriodicOrbit<M>&); \
  template nlohmann::json to_json<M>(const Landscape<M>&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
