#pragma once
// A lockstep block of trajectories with their noise: the states of `Lanes` trials, each with its
// own period count, sharing the step within the forcing period, and a buffer of their normals
// refilled 256 draws at a time. At a section crossing any lane can start a new trial: its noise
// is keyed by its own (trial, period), so where and when a trial runs changes no draw.
#include "escapade/core/rng/normal_stream.hpp"
#include "escapade/core/sde/steppers.hpp"

#include <algorithm>
#include <cstdint>

namespace escapade {

template <class Stepper, int Lanes>
class LaneBlock {
 public:
  using System = typename Stepper::System;
  using State = typename System::State;
  static constexpr int dim = System::dim;
  static constexpr int m = Stepper::normals_per_step;

  LaneBlock(const Stepper& stepper, std::uint64_t seed) : stepper_(stepper), seed_(seed) {
    for (int l = 0; l < Lanes; ++l) start(l, 0, State::Zero());
  }

  // Starts `trial` in lane l from y, `period` periods into it (0: fresh); only at a section
  // crossing, where every trial's period begins.
  void start(int l, std::uint32_t trial, const State& y, std::uint32_t period = 0) {
    trial_[l] = trial;
    period_[l] = period;
    for (int i = 0; i < dim; ++i) X[i][l] = y[i];
    buffered_until_ = k_;  // the buffer holds the old trial's draws
  }

  // Advances every lane `count` steps; each period end counts a period for every lane.
  void advance(std::int64_t count) {
    const std::int64_t n = stepper_.grid.steps_per_period;
    while (count > 0) {
      if (k_ == buffered_until_) {
        const std::int64_t steps = std::min<std::int64_t>(chunk_steps, n - k_);
        const int groups = int((steps * m + 3) / 4);
        fill_normals<Lanes>(seed_, trial_, period_, Stream::sde, std::uint32_t(k_ * m / 4), groups, z_);
        buffer_start_ = k_;
        buffered_until_ = k_ + steps;
      }
      const std::int64_t steps = std::min(count, buffered_until_ - k_);
      stepper_.template advance<Lanes>(&X[0][0], k_, int(steps), z_ + (k_ - buffer_start_) * m * Lanes);
      k_ += steps;
      count -= steps;
      if (k_ == n) {
        k_ = buffer_start_ = buffered_until_ = 0;
        for (auto& p : period_) ++p;
      }
    }
  }

  // To the next phase-0 section crossing.
  void advance_period() { advance(stepper_.grid.steps_per_period - k_); }

  std::uint32_t trial(int l) const { return trial_[l]; }
  std::uint32_t periods(int l) const { return period_[l]; }  // periods completed by lane l's trial
  State state(int l) const {
    State y;
    for (int i = 0; i < dim; ++i) y[i] = X[i][l];
    return y;
  }

  alignas(64) double X[dim][Lanes];  // X[i][l]: component i of lane l

 private:
  // 256 normals per lane: 32 KiB of buffer for 16 lanes; whole groups of four at every refill.
  static constexpr int chunk_steps = (256 / m) / 4 * 4;
  static_assert(chunk_steps >= 4, "at most 64 normals per step");
  const Stepper& stepper_;
  std::uint64_t seed_;
  std::uint32_t trial_[Lanes], period_[Lanes];
  std::int64_t k_ = 0, buffer_start_ = 0, buffered_until_ = 0;  // k_: step within the period
  alignas(64) double z_[chunk_steps * m * Lanes];
};

}  // namespace escapade
