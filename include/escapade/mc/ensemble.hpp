#pragma once
// The ensemble runner: trials in lockstep blocks of noise_lanes, blocks spread over OpenMP
// threads, results written to a preallocated array by trial index, so the output is the same to
// the bit for any thread count, and any trial can be replayed alone.
#include "escapade/core/mc/trial.hpp"
#include "escapade/core/progress.hpp"
#include "escapade/core/work_source.hpp"
#include "escapade/mc/escape_problem.hpp"
#include "escapade/statistics/destinations.hpp"
#include "escapade/statistics/summary.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace escapade {

// The default scheme and step are the validated large-step choice (README: "Large steps");
// the paper's explicit scheme is scheme = "euler-maruyama" with dt = 1e-4.
struct EnsembleSettings {
  double sigma = 0.0045;
  std::int64_t steps_per_period = 128;  // whole steps per forcing period
  double dt = 0.0;                // > 0: instead, dt_eff = T / round(T / dt)
  std::string scheme = "ou-strang";
  std::int64_t periods = 5000;    // horizon
  std::uint32_t trials = 200;
  std::uint32_t first_trial = 0;  // trials first_trial .. first_trial + trials - 1 (split a study over nodes)
  std::uint64_t seed = 1;
  int threads = 0;                // 0: OpenMP's default
};

struct EnsembleRun {
  std::vector<TrialResult> trials;  // trials[i] is trial first_trial + i
  std::vector<std::uint8_t> ran;    // with a WorkSource: ran[i] when this process ran trials[i]
  StepGrid grid;
  bool cancelled = false;
};

// The most trials one run holds (a few hundred bytes each, in memory and in the checkpoint): a larger
// study is split with --first-trial, trial i's noise being the same in any split.
inline constexpr std::uint32_t max_trials = std::uint32_t(1) << 22;

// Throws std::invalid_argument on settings no run could use (sigma negative or not finite, no
// trials or more than max_trials, no periods, dt not in (0, T] or finer than max_steps_per_period,
// an unknown scheme or one the model cannot take, threads outside 0 .. max_threads).
template <class S>
void validate(const EnsembleSettings& settings, const S& model);

// The run's step grid: dt_eff = T / round(T / dt) when dt is given, else steps_per_period.
template <class S>
StepGrid step_grid(const EnsembleSettings& settings, const S& model) {
  if (settings.dt != 0.0) return StepGrid::for_model(model, settings.dt);
  return StepGrid{settings.steps_per_period, period(model) / double(settings.steps_per_period)};
}

// `progress` counts trial-periods (total = trials x periods) and stops the run at the next
// section crossing when cancelled (the trials still running are then censored where they are).
// With `work`, the run takes those trials (fresh or resumed from a checkpoint, see TrialStart)
// instead of first_trial .. first_trial + trials - 1, and run.trials follows its order. With
// `source`, only the items it hands out run here (run.ran marks them); the others stay as given.
template <class S>
EnsembleRun run_ensemble(const EscapeProblem<S>& problem, const EnsembleSettings& settings, Progress* progress = nullptr,
                         const std::vector<TrialStart>* work = nullptr, const WorkSource& source = {});

// One trial alone, with its section point after every period (the paper's single-trial figure).
template <class S>
struct TrialReplay {
  TrialResult result;
  // section_points[p-1] is the point after p periods, up to the escape or the horizon (a diverged
  // trial's record stops at its last point inside the divergence bound).
  std::vector<typename S::State> section_points;
  std::vector<std::string> state_names;  // the model's, for the record
};
template <class S>
TrialReplay<S> replay_trial(const EscapeProblem<S>& problem, const EnsembleSettings& settings, std::uint32_t trial);

// The statistics of a finished run (escape_statistics over its horizon, with the start attractor's
// slowest multiplier for the default tail start, and the run's seed for the resampling).
template <class S>
EscapeStatistics run_statistics(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const EnsembleRun& run,
                                double tail_start = -1.0);

// Where a finished run's escapes went: destination_statistics over the problem's destinations,
// each escape's destination read from its section point, at the run's tail start.
template <class S>
std::vector<DestinationStatistics> run_destinations(const EscapeProblem<S>& problem, const EnsembleRun& run,
                                                    double tail_start);

}  // namespace escapade
