#pragma once
// Monte Carlo trials through one lockstep block: a scheme's steps from the start point, the escape
// detector at every phase-0 section crossing, until a trial has escaped, diverged or reached the
// horizon; its lane then takes the next trial. A trial's noise depends only on (seed, trial,
// period, step), so its result does not depend on the lane, the thread or the order it runs in.
#include "escapade/core/poincare/escape_detector.hpp"
#include "escapade/core/sde/lane_block.hpp"
#include "escapade/core/sde/steppers.hpp"

#include <cstdint>

namespace escapade {

// The largest state dimension a trial's result carries inline.
inline constexpr int max_state_dim = 8;
using SectionPoint = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, max_state_dim, 1>;

struct TrialResult {
  std::uint32_t trial = 0;
  Outcome outcome = Outcome::censored;
  // The escape period (escaped), the period the run-away was seen (diverged) or the horizon.
  std::int64_t periods = 0;
  // The section point at that period; for a diverged trial the last one inside the bound (the
  // run-away itself may have overflowed), so a result is never NaN.
  SectionPoint point;
};

// Where a trial starts: fresh (period 0, the start attractor's point), or resumed from a checkpoint
// at the section crossing where it stopped, with the periods it had run and its state there. The
// noise is keyed by (trial, period), so a resumed trial continues bit for bit as if never stopped.
struct TrialStart {
  std::uint32_t trial = 0;
  std::int64_t periods = 0;
  SectionPoint point;  // empty: the start attractor's point
};

// Called at every section crossing with the block and which lanes hold a running trial;
// returning false stops the run (cancellation).
struct NoObserver {
  template <class Block, int Lanes>
  bool operator()(const Block&, const bool (&)[Lanes]) const {
    return true;
  }
};

// next_trial(start) sets start to the next trial to run (a TrialStart) and returns true, or returns
// false when none is left; report(result) receives each trial as it ends. On cancellation the
// running trials are reported censored where they stopped (their state and period there are a
// TrialStart that resumes them).
// The detector is any with the stepper's state (an EscapeDetector of the model the stepper's
// lanes specialise).
template <class Stepper, int Lanes, class Detector, class NextTrial, class Report, class Observer = NoObserver>
void run_trials(const Stepper& stepper, const Detector& detector, const typename Stepper::System::State& start, std::uint64_t seed, std::int64_t horizon,
                NextTrial&& next_trial, Report&& report, Observer&& observe = {}) {
  using S = typename Stepper::System;
  static_assert(S::dim <= max_state_dim, "a trial's section point holds at most max_state_dim components");
  using State = typename S::State;
  LaneBlock<Stepper, Lanes> block(stepper, seed);
  State last[Lanes];
  bool active[Lanes];
  int running = 0;
  auto take = [&](int l) {
    TrialStart t;
    active[l] = next_trial(t);
    State y = State::Zero();  // an idle lane steps from rest, finite
    if (active[l]) y = t.point.size() == S::dim ? State(t.point) : start;
    block.start(l, t.trial, y, active[l] ? std::uint32_t(t.periods) : 0u);
    last[l] = block.state(l);
    running += active[l];
  };
  auto result = [&](int l, Outcome outcome, const State& y) {
    return TrialResult{block.trial(l), outcome, block.periods(l), SectionPoint(y)};
  };
  for (int l = 0; l < Lanes; ++l) take(l);
  while (running > 0) {
    block.advance_period();
    for (int l = 0; l < Lanes; ++l) {
      if (!active[l]) continue;
      const State y = block.state(l);
      const bool escaped = detector.reached(y) >= 0;
      const bool diverged = !escaped && detector.diverged(y);
      if (diverged) {
        report(result(l, Outcome::diverged, last[l]));
      } else if (escaped || block.periods(l) == horizon) {
        report(result(l, escaped ? Outcome::escaped : Outcome::censored, y));
      } else {
        last[l] = y;
        continue;
      }
      --running;
      take(l);
    }
    if (!observe(block, active)) {
      for (int l = 0; l < Lanes; ++l)
        if (active[l]) report(result(l, Outcome::censored, block.state(l)));
      return;
    }
  }
}

}  // namespace escapade
