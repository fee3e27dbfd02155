#pragma once
// The records of a Monte Carlo run, as escape_mc writes them and Python receives them: the escape
// problem (attractors, saddle, escape criterion), the settings that determine the run's numbers,
// the summary, the per-trial table and one trial's replay.
#include "escapade/io/table.hpp"
#include "escapade/mc/ensemble.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace escapade {

template <class S>
nlohmann::json to_json(const EscapeProblem<S>& problem);

// The keys every noisy record (escape_mc's, escape_rate's) shares: version, model, period, sigma,
// scheme, the step asked for and the one taken, seed and start attractor.
template <class S>
nlohmann::json noise_settings(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const StepGrid& grid);

// Everything that determines a run's numbers: model, noise, scheme, grid, seed, trials, version.
template <class S>
nlohmann::json run_settings(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const StepGrid& grid,
                            double tail_start);

// escape_mc's summary: {"settings", "problem", "statistics", "interrupted", "wall_seconds"}.
template <class S>
nlohmann::json ensemble_summary(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const EnsembleRun& run,
                                double tail_start, double wall_seconds);

// One row per trial: trial, outcome, periods, the destination an escaped trial reached (its name;
// empty otherwise) and the section point's components by name.
template <class S>
Table trials_table(const EscapeProblem<S>& problem, const std::vector<TrialResult>& trials);

// One trial's result as a fixed-width record of doubles, for the MPI processes' gathering:
// outcome, periods (exact: far below 2^53), the point's size and max_state_dim components.
constexpr int packed_trial_width = 3 + max_state_dim;
void pack(const TrialResult& result, double* out);
// The result of a packed trial (its index given); std::invalid_argument on a damaged record.
TrialResult unpack_trial(std::uint32_t trial, const double* record);

// One trial's replay: {"trial", "outcome", "periods", "state_names", "section_points"} (one row
// per period: the point after 1, 2, ... periods).
template <class S>
nlohmann::json to_json(const TrialReplay<S>& replay);

}  // namespace escapade
