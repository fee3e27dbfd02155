#include "escapade/mc/ensemble.hpp"

#include "escapade/core/sde/schemes.hpp"
#include "escapade/models/registry.hpp"

#include <omp.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace escapade {

template <class S>
void validate(const EnsembleSettings& s, const S& model) {
  validate_model(model);
  if (!std::isfinite(s.sigma) || s.sigma < 0.0) throw std::invalid_argument("sigma must be finite and >= 0");
  if (s.trials == 0) throw std::invalid_argument("trials must be at least 1");
  if (s.periods <= 0 || s.periods >= (std::int64_t(1) << 32))
    throw std::invalid_argument("periods must be at least 1 and below 2^32 (the noise counts periods in 32 bits)");
  if (std::uint64_t(s.first_trial) + s.trials > (std::uint64_t(1) << 32))
    throw std::invalid_argument("trial indices must fit in 32 bits");
  if (s.threads < 0 || s.threads > max_threads)
    throw std::invalid_argument("threads must be in 0 .. " + std::to_string(max_threads) + " (0: all)");
  if (s.steps_per_period < 0 || s.steps_per_period > (std::int64_t(1) << 31))
    throw std::invalid_argument("steps per period must be in 1 .. 2^31 (0: from dt)");
  check_scheme(s.scheme);
  const StepGrid grid = step_grid(s, model);  // throws on dt outside (0, T]
  // The scheme itself: a splitting refuses a system without the structure it needs.
  for_each_scheme([&](auto tag) {
    using Tag = decltype(tag);
    if (s.scheme == Tag::name) typename Tag::template type<S>(model, grid.dt, s.sigma);
  });
}

namespace {

constexpr int lanes = noise_lanes;

// f(LaneStepper<Scheme<L>>) for the settings' scheme, L the model's lane fast path.
template <class S, class F>
void with_stepper(const S& model, const StepGrid& grid, const EnsembleSettings& s, F&& f) {
  with_lanes(model, [&](const auto& lanes) {
    using L = std::decay_t<decltype(lanes)>;
    for_each_scheme([&](auto tag) {
      using Tag = decltype(tag);
      if (s.scheme == Tag::name) f(LaneStepper<typename Tag::template type<L>>(lanes, grid, s.sigma));
    });
  });
}

}  // namespace

template <class S>
EnsembleRun run_ensemble(const EscapeProblem<S>& problem, const EnsembleSettings& s, Progress* progress) {
  validate(s, problem.model);
  EnsembleRun run;
  run.grid = step_grid(s, problem.model);
  run.trials.resize(s.trials);
  for (std::uint32_t i = 0; i < s.trials; ++i) run.trials[i] = TrialResult{s.first_trial + i, Outcome::censored, 0, {}};
  if (progress) progress->total = std::int64_t(s.trials) * s.periods;
  std::atomic<std::uint64_t> next{0};
  std::atomic<bool> cancelled{false};
  // No more threads than blocks of lanes: an idle thread would only hold a block.
  const int available = s.threads > 0 ? s.threads : omp_get_max_threads();
  const int threads = int(std::max<std::uint64_t>(1, std::min<std::uint64_t>(available, (s.trials + lanes - 1) / lanes)));

  with_stepper(problem.model, run.grid, s, [&](const auto& stepper) {
    using Stepper = std::decay_t<decltype(stepper)>;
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
        if (progress) progress->add(s.periods - r.periods);  // the rest of its horizon needs no work
      };
      auto observe = [&](const auto& /*block*/, const bool(&active)[lanes]) {
        if (!progress) return true;
        int running = 0;
        for (bool a : active) running += a;
        progress->add(running);
        if (progress->cancelled()) cancelled = true;
        return !cancelled;
      };
      run_trials<Stepper, lanes>(stepper, problem.detector, problem.start_orbit().y0, s.seed, s.periods, next_trial,
                                 report, observe);
    }
  });
  run.cancelled = cancelled;
  return run;
}

template <class S>
TrialReplay<S> replay_trial(const EscapeProblem<S>& problem, const EnsembleSettings& s, std::uint32_t trial) {
  validate(s, problem.model);
  TrialReplay<S> replay;
  with_stepper(problem.model, step_grid(s, problem.model), s, [&](const auto& stepper) {
    using Stepper = std::decay_t<decltype(stepper)>;
    bool taken = false;
    auto only_this = [&](std::uint32_t& t) {
      t = trial;
      return !std::exchange(taken, true);
    };
    auto keep = [&](const TrialResult& r) { replay.result = r; };
    auto record = [&](const auto& block, const bool(&active)[lanes]) {
      // The lane of a trial that has just ended is idle; its last point is in the result.
      if (active[0]) replay.section_points.push_back(block.state(0));
      return true;
    };
    run_trials<Stepper, lanes>(stepper, problem.detector, problem.start_orbit().y0, s.seed, s.periods, only_this, keep,
                               record);
  });
  // The escape point ends the record; a diverged trial's ends at its last point inside the bound.
  if (replay.result.outcome == Outcome::escaped) replay.section_points.push_back(replay.result.point);
  return replay;
}

#define ESCAPADE_INSTANTIATE(M)                                                                   \
  template void validate<M>(const EnsembleSettings&, const M&);                                  \
  template EnsembleRun run_ensemble<M>(const EscapeProblem<M>&, const EnsembleSettings&, Progress*); \
  template TrialReplay<M> replay_trial<M>(const EscapeProblem<M>&, const EnsembleSettings&, std::uint32_t);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
