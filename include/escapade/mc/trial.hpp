#pragma once
// One lockstep block of Monte Carlo trials: Euler-Maruyama from the start point, the escape
// detector at every phase-0 section crossing, until each trial has escaped, diverged, or reached
// the horizon. A trial's noise depends only on (seed, trial, step), so its result does not depend
// on the block, the thread or the order it runs in.
#include "escapade/poincare/escape_detector.hpp"
#include "escapade/sde/euler_maruyama.hpp"
#include "escapade/sde/lane_block.hpp"

#include <algorithm>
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

// Called at every section crossing with the period count and the block's states; returning false
// stops the block (cancellation). Lanes that have finished hold x = v = 0.
struct NoObserver {
  template <int Lanes>
  bool operator()(std::int64_t, const double (&)[Lanes], const double (&)[Lanes], const bool (&)[Lanes]) const {
    return true;
  }
};

template <class Model, int Lanes, class Observer = NoObserver>
void run_trial_block(const EulerMaruyama<Model>& em, const EscapeDetector& detector, const State& start,
                     std::uint64_t seed, const std::uint32_t (&trial)[Lanes], std::int64_t horizon,
                     TrialResult (&out)[Lanes], Observer&& observe = {}) {
  LaneBlock<EulerMaruyama<Model>, Lanes> block(em, seed, trial, start);
  double (&x)[Lanes] = block.x;
  double (&v)[Lanes] = block.v;
  double last_x[Lanes], last_v[Lanes];
  bool active[Lanes];
  for (int l = 0; l < Lanes; ++l) {
    last_x[l] = start[0];
    last_v[l] = start[1];
    active[l] = true;
    out[l] = TrialResult{trial[l], Outcome::censored, horizon, 0.0, 0.0};
  }
  int remaining = Lanes;
  for (std::int64_t period = 1; period <= horizon && remaining > 0; ++period) {
    block.advance_to(period * em.grid.steps_per_period);
    for (int l = 0; l < Lanes; ++l) {
      if (!active[l]) continue;
      const bool escaped = detector.destination.contains(x[l], v[l]);
      const bool diverged = !escaped && detector.diverged(x[l]);
      if (diverged) {
        out[l] = TrialResult{trial[l], Outcome::diverged, period, last_x[l], last_v[l]};
      } else if (escaped || period == horizon) {
        out[l] = TrialResult{trial[l], escaped ? Outcome::escaped : Outcome::censored, period, x[l], v[l]};
      }
      last_x[l] = x[l];
      last_v[l] = v[l];
      if (escaped || diverged) {
        active[l] = false;
        x[l] = v[l] = 0.0;  // a finished lane keeps stepping in lockstep: keep it finite
        --remaining;
      }
    }
    if (!observe(period, x, v, active)) {  // cancelled: what was seen so far is censored here
      for (int l = 0; l < Lanes; ++l)
        if (active[l]) out[l] = TrialResult{trial[l], Outcome::censored, period, x[l], v[l]};
      break;
    }
  }
}

}  // namespace escapade
