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
  if (s.trials > max_trials)
    throw std::invalid_argument("trials must be at most " + std::to_string(max_trials) +
                                " in one run: split a larger study with first_trial (--first-trial), each trial's noise "
                                "being the same in any split");
  if (s.periods <= 0 || s.periods >= (std::int64_t(1) << 32))
    throw std::invalid_argument("periods must be at least 1 and below 2^32 (the noise counts periods in 32 bits)");
  if (std::uint64_t(s.first_trial) + s.trials > (std::uint64_t(1) << 32))
    throw std::invalid_argument("trial indices must fit in 32 bits");
  if (s.threads < 0 || s.threads > max_threads)
    throw std::invalid_argument("threads must be in 0 .. " + std::to_string(max_threads) + " (0: all)");
  if (s.dt == 0.0 && (s.steps_per_period < 1 || s.steps_per_period > max_steps_per_period))
    throw std::invalid_argument("steps per period must be in 1 .. " + std::to_string(max_steps_per_period));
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

// One thread's lockstep block of trials: the Monte Carlo's hot loop, as a kernel (ESCAPADE_KERNEL).
template <class Stepper, class Detector, class State, class Next, class Report, class Observe>
ESCAPADE_KERNEL void lane_worker(const Stepper& stepper, const Detector& detector, const State& start, std::uint64_t seed,
                                 std::int64_t horizon, Next& next, Report& report, Observe& observe) {
  run_trials<Stepper, lanes>(stepper, detector, start, seed, horizon, next, report, observe);
}

}  // namespace

template <class S>
EnsembleRun run_ensemble(const EscapeProblem<S>& problem, const EnsembleSettings& s, Progress* progress,
                         const std::vector<TrialStart>* work, const WorkSource& source) {
  validate(s, problem.model);
  EnsembleRun run;
  run.grid = step_grid(s, problem.model);
  std::vector<TrialStart> fresh;
  if (!work) {
    fresh.resize(s.trials);
    for (std::uint32_t i = 0; i < s.trials; ++i) fresh[i].trial = s.first_trial + i;
    work = &fresh;
  }
  const std::size_t count = work->size();
  std::vector<std::size_t> slot_of;  // the work item of each trial index, for the reports
  std::uint32_t lowest = ~0u, highest = 0;
  for (const TrialStart& w : *work) {
    if (w.periods < 0 || w.periods >= s.periods)
      throw std::invalid_argument("a resumed trial must have run fewer periods than the horizon");
    lowest = std::min(lowest, w.trial);
    highest = std::max(highest, w.trial);
  }
  if (count > 0) {
    slot_of.assign(std::size_t(highest - lowest) + 1, count);
    for (std::size_t i = 0; i < count; ++i) slot_of[(*work)[i].trial - lowest] = i;
  }
  run.trials.resize(count);
  if (source) run.ran.assign(count, 0);
  std::int64_t total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    run.trials[i] = TrialResult{(*work)[i].trial, Outcome::censored, (*work)[i].periods, (*work)[i].point};
    total += s.periods - (*work)[i].periods;
  }
  if (progress) progress->total = total;
  std::atomic<std::int64_t> next{0};
  std::atomic<bool> cancelled{false};
  // No more threads than blocks of lanes: an idle thread would only hold a block.
  const int available = s.threads > 0 ? s.threads : omp_get_max_threads();
  const int threads = int(std::max<std::uint64_t>(1, std::min<std::uint64_t>(available, (count + lanes - 1) / lanes)));

  with_stepper(problem.model, run.grid, s, [&](const auto& stepper) {
    // Each thread runs one block whose lanes draw the next trial as they free up; a trial's result
    // goes to its own slot, whoever ran it.
#pragma omp parallel num_threads(threads)
    {
      auto next_trial = [&](TrialStart& t) {
        if (cancelled) return false;
        const std::int64_t i = claim(source, next);
        if (i < 0 || std::uint64_t(i) >= count) return false;
        if (source) run.ran[std::size_t(i)] = 1;
        t = (*work)[std::size_t(i)];
        return true;
      };
      auto report = [&](const TrialResult& r) {
        run.trials[slot_of[r.trial - lowest]] = r;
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
      lane_worker(stepper, problem.detector, problem.start_orbit().y0, s.seed, s.periods, next_trial, report, observe);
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
    auto only_this = [&](TrialStart& t) {
      t = TrialStart{trial, 0, {}};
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
  replay.state_names = state_names(problem.landscape.model);
  return replay;
}

template <class S>
EscapeStatistics run_statistics(const EscapeProblem<S>& p, const EnsembleSettings& s, const EnsembleRun& run,
                                double tail_start) {
  StatisticsSettings o;
  o.horizon = s.periods;
  o.tail_start = tail_start;
  o.slowest_multiplier = std::abs(p.start_orbit().multipliers[0]);
  o.seed = s.seed;
  return escape_statistics(run.trials, o);
}

template <class S>
std::vector<DestinationStatistics> run_destinations(const EscapeProblem<S>& p, const EnsembleRun& run, double tail_start) {
  std::vector<int> destination;
  for (const TrialResult& r : run.trials)
    destination.push_back(r.outcome == Outcome::escaped ? p.destination_index(r.point) : -1);
  return destination_statistics(run.trials, destination, p.to, tail_start);
}

#define ESCAPADE_INSTANTIATE(M)                                                                   \
  template std::vector<DestinationStatistics> run_destinations<M>(const EscapeProblem<M>&, const EnsembleRun&, double); \
  template EscapeStatistics run_statistics<M>(const EscapeProblem<M>&, const EnsembleSettings&, const EnsembleRun&, \
                                              double);                                                             \
  template void validate<M>(const EnsembleSettings&, const M&);                                  \
  template EnsembleRun run_ensemble<M>(const EscapeProblem<M>&, const EnsembleSettings&, Progress*,               \
                                       const std::vector<TrialStart>*, const WorkSource&);                     \
  template TrialReplay<M> replay_trial<M>(const EscapeProblem<M>&, const EnsembleSettings&, std::uint32_t);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
