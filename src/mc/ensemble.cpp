#include "escapade/mc/ensemble.hpp"

#include <omp.h>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace escapade {

void validate(const EnsembleSettings& s, const Duffing& model) {
  if (!std::isfinite(s.sigma) || s.sigma < 0.0) throw std::invalid_argument("sigma must be finite and >= 0");
  if (s.trials == 0) throw std::invalid_argument("trials must be at least 1");
  if (s.periods <= 0 || s.periods >= (std::int64_t(1) << 32))
    throw std::invalid_argument("periods must be at least 1 and below 2^32 (the noise counts periods in 32 bits)");
  if (std::uint64_t(s.first_trial) + s.trials > (std::uint64_t(1) << 32))
    throw std::invalid_argument("trial indices must fit in 32 bits");
  if (s.threads < 0) throw std::invalid_argument("threads must be >= 0");
  StepGrid::for_model(model, s.dt);  // throws on dt outside (0, T]
}

namespace {
constexpr int lanes = noise_lanes;
}  // namespace

EnsembleRun run_ensemble(const EscapeProblem& problem, const EnsembleSettings& s, EnsembleProgress* progress) {
  validate(s, problem.model);
  EnsembleRun run;
  run.grid = StepGrid::for_model(problem.model, s.dt);
  run.trials.resize(s.trials);
  for (std::uint32_t i = 0; i < s.trials; ++i) run.trials[i] = TrialResult{s.first_trial + i, Outcome::censored, 0, 0.0, 0.0};
  const EulerMaruyama<Duffing> em(problem.model, run.grid, s.sigma);
  if (progress) progress->total = std::int64_t(s.trials) * s.periods;
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> cancelled{false};
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();

  // Each thread runs one block whose lanes draw the next trial as they free up; a trial's result
  // goes to its own slot, whoever ran it.
#pragma omp parallel num_threads(threads)
  {
    auto next_trial = [&](std::uint32_t& t) {
      if (cancelled) return false;
      const std::uint64_t i = next++;
      t = s.first_trial + std::uint32_t(i);
      return i < s.trials;
    };
    auto report = [&](const TrialResult& r) {
      run.trials[r.trial - s.first_trial] = r;
      if (progress) progress->done += s.periods - r.periods;  // the rest of its horizon needs no work
    };
    auto observe = [&](const auto& /*block*/, const bool(&active)[lanes]) {
      if (!progress) return true;
      for (bool a : active) progress->done += a;
      if (progress->cancel.load(std::memory_order_relaxed)) cancelled = true;
      return !cancelled;
    };
    run_trials<Duffing, lanes>(em, problem.detector, problem.start_orbit().y0, s.seed, s.periods, next_trial, report,
                               observe);
  }
  run.cancelled = cancelled;
  return run;
}

TrialReplay replay_trial(const EscapeProblem& problem, const EnsembleSettings& s, std::uint32_t trial) {
  validate(s, problem.model);
  const EulerMaruyama<Duffing> em(problem.model, StepGrid::for_model(problem.model, s.dt), s.sigma);
  bool taken = false;
  auto only_this = [&](std::uint32_t& t) {
    t = trial;
    return !std::exchange(taken, true);
  };
  TrialReplay replay;
  auto keep = [&](const TrialResult& r) { replay.result = r; };
  auto record = [&](const auto& block, const bool(&active)[lanes]) {
    // The lane of a trial that has just ended is idle; its last point is in the result.
    if (active[0]) replay.section_points.emplace_back(block.x[0], block.v[0]);
    return true;
  };
  run_trials<Duffing, lanes>(em, problem.detector, problem.start_orbit().y0, s.seed, s.periods, only_this, keep,
                             record);
  // The escape point ends the record; a diverged trial's ends at its last point inside the bound.
  if (replay.result.outcome == Outcome::escaped) replay.section_points.emplace_back(replay.result.x, replay.result.v);
  return replay;
}

}  // namespace escapade
