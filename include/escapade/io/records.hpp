#pragma once
// Machine-readable records of a run: every file carries the model, the noise, the scheme, the
// seed and the version that made it.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/mc/statistics.hpp"
#include "escapade/quasipotential/quasipotential.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

namespace escapade {

nlohmann::json to_json(const Duffing& model);
nlohmann::json to_json(const PeriodicOrbit& orbit);
nlohmann::json to_json(const EscapeProblem& problem);
nlohmann::json to_json(const QuantileEstimate& q);
nlohmann::json to_json(const RateEstimate& r);
nlohmann::json to_json(const EscapeStatistics& s);

// Everything that determines a run's numbers: model, noise, scheme, grid, seed, trials, version.
nlohmann::json run_settings(const EscapeProblem& problem, const EnsembleSettings& settings, const StepGrid& grid);

// The frequency response: settings, the folds as jump-up and jump-down frequencies (also in Hz),
// period doublings; write_response_csv gives one row per point of the curve.
nlohmann::json to_json(const FrequencyResponse& response);
void write_response_csv(std::ostream& out, const FrequencyResponse& response, const nlohmann::json& settings);

// The quasipotential: settings of both methods, each method's barrier and what it took, and the
// fit of Monte Carlo rates; write_path_csv gives one row per point of a path (t, x, v, u, action).
nlohmann::json to_json(const QuasipotentialSettings& settings);
nlohmann::json to_json(const Quasipotential& q);
nlohmann::json to_json(const BarrierFit& f);
void write_path_csv(std::ostream& out, const EscapePath& path, const nlohmann::json& settings);

// One row per trial; the settings as '#' comment lines above the header (numpy and pandas skip them).
void write_trials_csv(std::ostream& out, const std::vector<TrialResult>& trials, const nlohmann::json& settings);

}  // namespace escapade
