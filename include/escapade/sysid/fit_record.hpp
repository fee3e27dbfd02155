#pragma once
// The records of system identification, as sysid writes them and Python receives them: a fit with
// what it identifies and how precise its residual is, the amplitude scale a_p, and the model for
// the physical amplitude x = a_p x_model (header-only: the command and the binding share it).
#include "escapade/io/records.hpp"
#include "escapade/sysid/fit.hpp"
#include "escapade/sysid/sweep_data.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <limits>
#include <string>

namespace escapade {

// "the residual (rms 7.7e-09) is at the numerical precision of the step: ..." for a fit whose
// at_precision is set.
inline std::string precision_note(const FitResult& f) {
  char rms[32];
  std::snprintf(rms, sizeof rms, "%.2g", f.rms);
  return std::string("the residual (rms ") + rms + ") is at the numerical precision of the " + f.step +
         " step: the data lie on the model's own curve, and the standard errors reflect only numerical precision";
}

// to_json(fit) (a parameter not identified has a null standard error) with "identified" {name:
// bool}, "not_identified" [names], "identification" (why, or null), "condition_number" (of the
// scaled J^T J; null when singular), "residual_at_precision" and its "note", and for the
// numerical step its "starts" [{start, rms}] and "best_start".
inline nlohmann::json fit_record(const FitResult& f) {
  nlohmann::json j = to_json(f);
  nlohmann::json identified = nlohmann::json::object();
  for (std::size_t k = 0; k < f.names.size() && k < f.identified.size(); ++k) identified[f.names[k]] = bool(f.identified[k]);
  j["identified"] = identified;
  j["not_identified"] = f.not_identified();
  j["identification"] = f.identification.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.identification);
  j["condition_number"] = number(f.condition);
  j["residual_at_precision"] = f.at_precision;
  if (f.at_precision) j["note"] = precision_note(f);
  if (!f.starts.empty()) {
    nlohmann::json starts = nlohmann::json::array();
    for (std::size_t k = 0; k < f.starts.size(); ++k)
      starts.push_back({{"start", f.starts[k]}, {"rms", number(k < f.start_rms.size() ? f.start_rms[k] : std::numeric_limits<double>::quiet_NaN())}});
    j["starts"] = starts;
    j["best_start"] = f.best_start;
  }
  return j;
}

// {"a_p", "unit" (the amplitude's unit, or null), "from" ("the largest amplitude" or "given"),
// "note"}: what the model's amplitude is.
inline nlohmann::json amplitude_scale_record(const SweepData& d) {
  char fn[32];
  std::snprintf(fn, sizeof fn, "%g", d.f_n);
  return {{"a_p", d.a_p},
          {"unit", d.amplitude_unit.empty() ? nlohmann::json(nullptr) : nlohmann::json(d.amplitude_unit)},
          {"from", d.a_p_from_data ? "the largest amplitude" : "given"},
          {"note", std::string("the model is fitted in units of a_p: x_model = a / a_p, against the nondimensional time "
                               "tau = 2 pi f_n t (f_n = ") + fn + " Hz, Omega = f / f_n); \"physical\" is the same model for x = a_p x_model"}};
}

// The fitted model for the physical amplitude x = a_p x_model (in the amplitude's unit), time
// still tau = 2 pi f_n t: beta / a_p^2, F a_p, eta and alpha unchanged; a noise intensity sigma of
// the model is a_p sigma for x.
inline nlohmann::json physical_record(const SweepData& d, const Duffing& model) {
  nlohmann::json m = to_json(rescale_amplitude(model, d.a_p));
  m.erase("Omega");
  return {{"unit", d.amplitude_unit.empty() ? nlohmann::json(nullptr) : nlohmann::json(d.amplitude_unit)},
          {"model", m},
          {"rules", {{"x", "a_p x_model"}, {"beta", "beta_model / a_p^2"}, {"F", "F_model a_p"}, {"eta", "unchanged"},
                     {"alpha", "unchanged"}, {"sigma", "a_p sigma_model"}}},
          {"sigma_rule", "sigma_physical = a_p sigma_model"},
          {"note", "the model of x = a_p x_model in the amplitude's own unit (time still tau = 2 pi f_n t); escapade's "
                   "commands read \"model\", in units of a_p, whose sigma is sigma_physical / a_p"}};
}

}  // namespace escapade
