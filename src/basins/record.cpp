#include "escapade/basins/record.hpp"

#include "escapade/io/json.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/models/registry.hpp"
#include "escapade/orbit/record.hpp"
#include "escapade/version.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace escapade {

namespace {

// The slice in words: "(x, v), every other component 0", "(x2, v2) through LH's section point".
template <class S>
std::string slice_words(const BasinResult<S>& r) {
  const std::string words = "(" + state_name(r.model, r.x_index) + ", " + state_name(r.model, r.v_index) + ")";
  if (!r.through.empty())
    return words + " through " + r.through + "'s section point" + (r.settings.at.empty() ? "" : ", some set by hand (base_point)");
  bool zero = true;
  for (int i = 0; i < S::dim; ++i)
    if (i != r.x_index && i != r.v_index && r.base[i] != 0.0) zero = false;
  return words + (zero ? ", every other component 0" : ", the others at base_point");
}

}  // namespace

template <class S>
nlohmann::json to_json(const BasinResult<S>& r, const std::vector<PeriodicOrbit<S>>& orbits) {
  const BasinSettings& s = r.settings;
  nlohmann::json attractors = nlohmann::json::array(), legend = nlohmann::json::array(), fractions, counts;
  for (std::size_t a = 0; a < r.attractors.size(); ++a) {
    const BasinAttractor<S>& b = r.attractors[a];
    attractors.push_back({{"label", a},
                          {"name", b.name},
                          {"phase0_point", vector_json(b.phase0_point)},
                          {"section_point", vector_json(b.section_point)},
                          {"capture_radius", b.capture_radius},
                          {"capture_check", to_json(b.capture_check)}});
    legend.push_back(b.name);
  }
  legend.push_back("diverged");
  legend.push_back("undetermined");
  for (std::size_t l = 0; l < r.fractions.size() && l < legend.size(); ++l) {
    fractions[legend[l].get<std::string>()] = r.fractions[l];
    counts[legend[l].get<std::string>()] = r.counts[l];
  }
  nlohmann::json all = nlohmann::json::array();
  for (const PeriodicOrbit<S>& o : orbits) all.push_back(to_json(o));
  auto axis = [](double lo, double hi, int n) {
    return nlohmann::json{{"min", lo}, {"max", hi}, {"n", n}, {"step", (hi - lo) / (n - 1)}};
  };
  return {{"version", version},
          {"model", to_json(r.model)},
          {"settings",
           {{"x_min", s.x_min}, {"x_max", s.x_max}, {"v_min", s.v_min}, {"v_max", s.v_max}, {"nx", s.nx}, {"nv", s.nv},
            {"phase", s.phase}, {"section_phase", r.section_phase}, {"section_time", r.section_phase / r.model.Omega},
            {"max_periods", s.max_periods}, {"steps_per_period", s.steps_per_period},
            {"divergence_bound", s.divergence_bound}, {"threads", s.threads}, {"threads_used", r.threads},
            {"slice", slice_words(r)},
            {"x_axis", state_name(r.model, r.x_index)},
            {"v_axis", state_name(r.model, r.v_index)},
            {"through", r.through.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.through)},
            {"base_point", vector_json(r.base)},
            {"integrator", "classical RK4, fixed step, forcing tabulated per stage"}}},
          {"labels", {{"dtype", "uint8"}, {"shape", {s.nv, s.nx}}, {"layout", "C order: row i is v[i], column j is x[j]"}}},
          {"axes", {{"x", axis(s.x_min, s.x_max, s.nx)}, {"v", axis(s.v_min, s.v_max, s.nv)},
                    {"formula", "x[j] = ((nx-1-j) x_min + j x_max) / (nx-1), likewise v[i]"}}},
          {"attractors", attractors},
          {"period_one_orbits", all},
          {"legend", legend},
          {"fractions", fractions},
          {"counts", counts},
          {"undetermined", r.undetermined()},
          {"interrupted", r.cancelled},
          {"seconds", r.seconds}};
}

#define ESCAPADE_INSTANTIATE(M) \
  template nlohmann::json to_json<M>(const BasinResult<M>&, const std::vector<PeriodicOrbit<M>>&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
