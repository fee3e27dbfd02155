#pragma once
// The ensemble runner: trials in lockstep blocks of noise_lanes, blocks spread over OpenMP
// threads, results written to a preallocated array by trial index, so the output is the same to
// the bit for any thread count, and any trial can be replayed alone.
#include "escapade/mc/escape_problem.hpp"
#include "escapade/mc/trial.hpp"

#include <atomic>
#include <cstdint>
#include <vector>

namespace escapade {

struct EnsembleSettings {
  double sigma = 0.0045;
  double dt = 1e-4;               // requested; the run uses dt_eff = T / round(T / dt)
  std::int64_t periods = 5000;    // horizon
  std::uint32_t trials = 200;
  std::uint32_t first_trial = 0;  // trials first_trial .. first_trial + trials - 1 (split a study over nodes)
  std::uint64_t seed = 1;
  int threads = 0;                // 0: OpenMP's default
};

// Shared with a watcher thread: progress in trial-periods, and a flag that stops the run at the
// next section crossing (the trials still running are then censored where they are).
struct EnsembleProgress {
  std::atomic<std::int64_t> done{0};
  std::int64_t total = 0;
  std::atomic<bool> cancel{false};
};

struct EnsembleRun {
  std::vector<TrialResult> trials;  // trials[i] is trial first_trial + i
  StepGrid grid;
  bool cancelled = false;
};

// Throws std::invalid_argument on settings no run could use (sigma negative or not finite, no
// trials, no periods, dt not in (0, T]).
void validate(const EnsembleSettings& settings, const Duffing& model);

EnsembleRun run_ensemble(const EscapeProblem& problem, const EnsembleSettings& settings,
                         EnsembleProgress* progress = nullptr);

// One trial alone, with its section point after every period (the paper's single-trial figure).
struct TrialReplay {
  TrialResult result;
  // section_points[p-1] is the point after p periods, up to the escape or the horizon (a diverged
  // trial's record stops at its last point inside the divergence bound).
  std::vector<State> section_points;
};
TrialReplay replay_trial(const EscapeProblem& problem, const EnsembleSettings& settings, std::uint32_t trial);

}  // namespace escapade
