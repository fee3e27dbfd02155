#pragma once
// Monte Carlo trials through one lockstep block: Euler-Maruyama from the start point, the escape
// detector at every phase-0 section crossing, until a trial has escaped, diverged or reached the
// horizon; its lane then takes the next trial. A trial's noise depends only on (seed, trial,
// period, step), so its result does not depend on the lane, the thread or the order it runs in.
#include "escapade/poincare/escape_detector.hpp"
#include "escapade/sde/euler_maruyama.hpp"
#include "escapade/sde/lane_block.hpp"

#include <cstdint>

namespace escapade {

struct TrialResult {
  std::uint32_t trial = 0;
  Outcome outcome = Outcome::censored;
  // The escape period (escaped), the period the run-away was seen (diverged) or the horizon.
  std::int64_t periods = 0;
  // The section point at that period; for a diverged trial the last one inside the bound (the
  // run-away itself may have overflowed), so a result is never NaN.
  double x = 0.0, v = 0.0;
};

// Called at every section crossing with the block and which lanes hold a running trial;
// returning false stops the run (cancellation).
struct NoObserver {
  template <class Block, int Lanes>
  bool operator()(const Block&, const bool (&)[Lanes]) const {
    return true;
  }
};

// next_trial(t) sets t to the next trial to run and returns true, or returns false when none is
// left; report(result) receives each trial as it ends. On cancellation the running trials are
// reported censored where they stopped.
template <class Model, int Lanes, class NextTrial, class Report, class Observer = NoObserver>
void run_trials(const EulerMaruyama<Model>& em, const EscapeDetector& detector, const State& start,
                std::uint64_t seed, std::int64_t horizon, NextTrial&& next_trial, Report&& report,
                Observer&& observe = {}) {
  LaneBlock<EulerMaruyama<Model>, Lanes> block(em, seed);
  double last_x[Lanes], last_v[Lanes];
  bool active[Lanes];
  int running = 0;
  auto take = [&](int l) {
    std::uint32_t t = 0;
    active[l] = next_trial(t);
    block.start(l, t, active[l] ? start : State(0.0, 0.0));  // an idle lane steps from rest, finite
    last_x[l] = block.x[l];
    last_v[l] = block.v[l];
    running += active[l];
  };
  for (int l = 0; l < Lanes; ++l) take(l);
  while (running > 0) {
    block.advance_period();
    for (int l = 0; l < Lanes; ++l) {
      if (!active[l]) continue;
      const std::int64_t period = block.periods(l);
      const double x = block.x[l], v = block.v[l];
      const bool escaped = detector.destination.contains(x, v);
      const bool diverged = !escaped && detector.diverged(x);
      if (diverged) {
        report(TrialResult{block.trial(l), Outcome::diverged, period, last_x[l], last_v[l]});
      } else if (escaped || period == horizon) {
        report(TrialResult{block.trial(l), escaped ? Outcome::escaped : Outcome::censored, period, x, v});
      } else {
        last_x[l] = x;
        last_v[l] = v;
        continue;
      }
      --running;
      take(l);
    }
    if (!observe(block, active)) {
      for (int l = 0; l < Lanes; ++l)
        if (active[l]) report(TrialResult{block.trial(l), Outcome::censored, block.periods(l), block.x[l], block.v[l]});
      return;
    }
  }
}

}  // namespace escapade
