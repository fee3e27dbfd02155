#include "escapade/mc/ensemble.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>

namespace escapade {

void validate(const EnsembleSettings& s, const Duffing& model) {
  if (!std::isfinite(s.sigma) || s.sigma < 0.0) throw std::invalid_argument("sigma must be finite and >= 0");
  if (s.trials == 0) throw std::invalid_argument("trials must be at least 1");
  if (s.periods <= 0) throw std::invalid_argument("periods must be at least 1");
  if (std::uint64_t(s.first_trial) + s.trials > (std::uint64_t(1) << 32))
    throw std::invalid_argument("trial indices must fit in 32 bits");
  if (s.threads < 0) throw std::invalid_argument("threads must be >= 0");
  StepGrid::for_model(model, s.dt);  // throws on dt outside (0, T]
}

namespace {

constexpr int lanes = noise_lanes;

// Trial indices of block b; the last block repeats its last trial to fill the lanes (the copies
// are discarded: a lane's result depends only on its own trial index).
void block_trials(const EnsembleSettings& s, std::size_t b, std::uint32_t (&trial)[lanes]) {
  for (int l = 0; l < lanes; ++l) {
    const std::uint64_t i = std::min<std::uint64_t>(b * lanes + l, s.trials - 1);
    trial[l] = s.first_trial + std::uint32_t(i);
  }
}

}  // namespace

EnsembleRun run_ensemble(const EscapeProblem& problem, const EnsembleSettings& s, EnsembleProgress* progress) {
  validate(s, problem.model);
  EnsembleRun run;
  run.grid = StepGrid::for_model(problem.model, s.dt);
  run.trials.resize(s.trials);
  const EulerMaruyama<Duffing> em(problem.model, run.grid, s.sigma);
  const std::size_t blocks = (s.trials + lanes - 1) / lanes;
  if (progress) progress->total = std::int64_t(blocks) * lanes * s.periods;
  std::atomic<bool> cancelled{false};
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();

#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (std::size_t b = 0; b < blocks; ++b) {
    std::uint32_t trial[lanes];
    block_trials(s, b, trial);
    TrialResult out[lanes];
    std::int64_t reported = 0;
    auto observe = [&](std::int64_t period, const double(&)[lanes], const double(&)[lanes], const bool(&)[lanes]) {
      if (!progress) return true;
      progress->done += lanes;
      reported = period;
      if (progress->cancel.load(std::memory_order_relaxed)) {
        cancelled = true;
        return false;
      }
      return true;
    };
    run_trial_block<Duffing, lanes>(em, problem.detector, problem.start_orbit().y0, s.seed, trial, s.periods, out,
                                    observe);
    if (progress) progress->done += (s.periods - reported) * lanes;  // a block that ends early counts as done
    for (int l = 0; l < lanes; ++l) {
      const std::uint64_t i = b * lanes + l;
      if (i < s.trials) run.trials[i] = out[l];
    }
  }
  run.cancelled = cancelled;
  return run;
}

TrialReplay replay_trial(const EscapeProblem& problem, const EnsembleSettings& s, std::uint32_t trial) {
  validate(s, problem.model);
  const EulerMaruyama<Duffing> em(problem.model, StepGrid::for_model(problem.model, s.dt), s.sigma);
  std::uint32_t trials[lanes];
  for (auto& t : trials) t = trial;
  TrialResult out[lanes];
  TrialReplay replay;
  auto record = [&](std::int64_t, const double(&x)[lanes], const double(&v)[lanes], const bool(&active)[lanes]) {
    // A finished lane has been reset; its last point is in the result.
    if (active[0]) replay.section_points.emplace_back(x[0], v[0]);
    return true;
  };
  run_trial_block<Duffing, lanes>(em, problem.detector, problem.start_orbit().y0, s.seed, trials, s.periods, out,
                                  record);
  replay.result = out[0];
  // The escape point ends the record; a diverged trial's ends at its last point inside the bound.
  if (replay.result.outcome == Outcome::escaped) replay.section_points.emplace_back(out[0].x, out[0].v);
  return replay;
}

}  // namespace escapade
