#include "escapade/continuation/record.hpp"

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
template <class S>
nlohmann::json special(const SpecialPoint<S>& p, const ContinuationSettings& s) {
  nlohmann::json j = to_json(p.orbit);
  j["name"] = p.name;
  j[s.parameter] = p.value;
  if (s.parameter == "Omega") j["f_hz"] = p.value * s.f_n;
  return j;
}
}  // namespace

template <class S>
nlohmann::json to_json(const FrequencyResponse<S>& r) {
  const ContinuationSettings& s = r.settings;
  nlohmann::json folds = nlohmann::json::array(), doublings = nlohmann::json::array(), branches = nlohmann::json::array();
  for (const SpecialPoint<S>& p : r.folds) folds.push_back(special(p, s));
  for (const SpecialPoint<S>& p : r.period_doublings) doublings.push_back(special(p, s));
  for (const SpecialPoint<S>& p : r.branch_points) branches.push_back(special(p, s));
  nlohmann::json followed = nlohmann::json::array();
  for (const Branch<S>& b : r.branches) {
    double lo = b.points.front().value, hi = lo;
    for (const ResponsePoint<S>& p : b.points) {
      lo = std::min(lo, p.value);
      hi = std::max(hi, p.value);
    }
    followed.push_back({{"name", b.name}, {"branch_point", b.branch_point}, {"direction", b.direction},
                        {"points", b.points.size()}, {"complete", b.complete}, {"covered", {lo, hi}}});
  }
  nlohmann::json j = {{"version", version},
                      {"model", to_json(r.model)},
                      {"method", "pseudo-arclength continuation of the phase-0 period map (RK4 with variational equations)"},
                      {"settings", {{"parameter", s.parameter}, {"lower", s.lower}, {"upper", s.upper},
                                    {"initial_step", s.initial_step}, {"min_step", s.min_step}, {"max_step", s.max_step},
                                    {"steps_per_period", s.steps_per_period}, {"tolerance", s.tolerance},
                                    {"special_tolerance", s.special_tolerance}, {"f_n", s.f_n},
                                    {"follow_branches", s.follow_branches},
                                    {"start", s.start.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.start)}}},
                      {"points", r.points.size()},
                      {"complete", r.complete},
                      {"cut_off", r.cut_off},
                      {"covered", {r.covered[0], r.covered[1]}},
                      {"period_map_evaluations", r.period_map_evaluations},
                      {"folds", folds},
                      {"period_doublings", doublings},
                      {"branch_points", branches},
                      {"branches", followed}};
  if (r.folds.size() == 2) {
    const double lo = std::min(r.folds[0].value, r.folds[1].value), hi = std::max(r.folds[0].value, r.folds[1].value);
    j["bistable_range"] = {{s.parameter, {lo, hi}}};
    if (s.parameter == "Omega") j["bistable_range"]["f_hz"] = {lo * s.f_n, hi * s.f_n};
  }
  return j;
}

template <class S>
Table response_table(const FrequencyResponse<S>& r) {
  const bool omega = r.settings.parameter == "Omega";
  Table t;
  auto add = [&](const std::string& name) {
    t.columns.push_back({name, {}, {}, false});
    return t.columns.size() - 1;
  };
  const std::size_t value = add(r.settings.parameter), hz = omega ? add("f_hz") : 0;
  std::vector<std::size_t> point, mu_re, mu_im;
  for (const std::string& name : state_names(r.model)) point.push_back(add(name + "0"));
  const std::size_t amplitude = add("amplitude"), max_abs_x = add("max_abs_x");
  for (int i = 0; i < S::dim; ++i) {
    mu_re.push_back(add("mu" + std::to_string(i + 1) + "_re"));
    mu_im.push_back(add("mu" + std::to_string(i + 1) + "_im"));
  }
  const std::size_t stability = add("stability"), type = add("floquet_type"), branch = add("branch");
  std::vector<const ResponsePoint<S>*> rows;  // the curve, then each branch
  for (const ResponsePoint<S>& p : r.points) rows.push_back(&p);
  for (const Branch<S>& b : r.branches)
    for (const ResponsePoint<S>& p : b.points) rows.push_back(&p);
  for (const ResponsePoint<S>* row : rows) {
    const ResponsePoint<S>& p = *row;
    const PeriodicOrbit<S>& o = p.orbit;
    t.columns[value].numbers.push_back(p.value);
    if (omega) t.columns[hz].numbers.push_back(p.value * r.settings.f_n);
    for (int i = 0; i < S::dim; ++i) {
      t.columns[point[std::size_t(i)]].numbers.push_back(o.y0[i]);
      t.columns[mu_re[std::size_t(i)]].numbers.push_back(o.multipliers[i].real());
      t.columns[mu_im[std::size_t(i)]].numbers.push_back(o.multipliers[i].imag());
    }
    t.columns[amplitude].numbers.push_back(o.amplitude);
    t.columns[max_abs_x].numbers.push_back(o.max_abs_x);
    t.columns[stability].strings.push_back(to_string(o.stability));
    t.columns[type].strings.push_back(to_string(o.type));
    t.columns[branch].strings.push_back(p.branch);
  }
  return t;
}

nlohmann::json to_json(const AnalyticCurve& c) {
  return {{"Omega", vector_json(c.omega)}, {"amplitude", vector_json(c.amplitude)}, {"sign", c.sign}};
}

nlohmann::json to_json(const AnalyticFolds& f) {
  return {{"Omega", vector_json(f.omega)}, {"amplitude", vector_json(f.amplitude)}};
}

#define ESCAPADE_INSTANTIATE(M)                                  \
  template nlohmann::json to_json<M>(const FrequencyResponse<M>&); \
  template Table response_table<M>(const FrequencyResponse<M>&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
