#include "escapade/statistics/record.hpp"

#include "escapade/io/json.hpp"

#include <cmath>
#include <string>

namespace escapade {

nlohmann::json to_json(const QuantileEstimate& q) {
  return {{"probability", q.probability}, {"reached", q.reached}, {"value", number(q.value)},
          {"lower", number(q.lower)}, {"upper", number(q.upper)}};
}

nlohmann::json to_json(const RateEstimate& r) {
  nlohmann::json j = {{"rate_per_period", number(r.rate)}, {"lower", number(r.lower)}, {"upper", number(r.upper)},
                      {"confidence", r.confidence}, {"tail_start", r.tail_start}, {"events", r.events},
                      {"exposure", r.exposure}};
  if (!(r.exposure > 0.0))
    j["undefined"] = "no trial at risk after period " + std::to_string(std::llround(r.tail_start));
  return j;
}

nlohmann::json to_json(const EscapeStatistics& s) {
  const SurvivalCurve& km = s.survival;
  const ResampledSurvival& rs = s.resampled;
  nlohmann::json resampled_std = nlohmann::json::array();
  for (double d : rs.std_dev) resampled_std.push_back(number(d));
  return {{"trials", s.trials},
          {"escaped", s.escaped},
          {"censored", s.censored},
          {"diverged", s.diverged},
          {"median_escape_period", to_json(s.median)},
          {"lower_quartile", to_json(s.lower_quartile)},
          {"upper_quartile", to_json(s.upper_quartile)},
          {"escape_rate", to_json(s.rate)},
          {"survival_kaplan_meier",
           {{"time", km.time}, {"survival", km.survival}, {"std_error", km.std_error}, {"at_risk", km.at_risk},
            {"events", km.events}}},
          {"survival_resampled",
           {{"time", rs.time}, {"mean", rs.mean}, {"std_dev", resampled_std}, {"bin_size", rs.bin_size},
            {"draws", rs.draws}}}};
}

nlohmann::json to_json(const BarrierFit& f) {
  return {{"barrier", f.barrier}, {"lower", f.lower}, {"upper", f.upper}, {"standard_error", f.standard_error},
          {"confidence", f.confidence}, {"log_prefactor", f.log_prefactor}, {"chi_square", f.chi_square},
          {"dof", f.dof}, {"sigma_window", {f.sigma_min, f.sigma_max}},
          {"difficulty_window", {number(f.difficulty_min), number(f.difficulty_max)}},
          {"warning", f.warning.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.warning)},
          {"fit", "weighted least squares of log lambda = log C - U / sigma^2, se(log lambda) = 1 / sqrt(events)"}};
}

nlohmann::json to_json(const DestinationStatistics& d) {
  return {{"name", d.name},
          {"escaped", d.escaped},
          {"share", number(d.share)},
          {"share_lower", number(d.share_lower)},
          {"share_upper", number(d.share_upper)},
          {"escape_rate", to_json(d.rate)},
          {"cumulative_incidence", {{"time", d.time}, {"incidence", d.incidence}}}};
}

}  // namespace escapade
