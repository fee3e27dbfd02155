#pragma once
// A lockstep block of trajectories with their noise: the states of `Lanes` trials and a buffer of
// their normals, refilled 256 steps at a time, advanced by a stepper to any later step. The
// normals of step k come from counter group k / 4, so where a block stops and restarts does not
// change a single draw.
#include "escapade/rng/normal_stream.hpp"
#include "escapade/model/duffing.hpp"

#include <algorithm>
#include <cstdint>

namespace escapade {

template <class Stepper, int Lanes>
class LaneBlock {
 public:
  LaneBlock(const Stepper& stepper, std::uint64_t seed, const std::uint32_t (&trial)[Lanes], const State& start)
      : stepper_(stepper), seed_(seed) {
    for (int l = 0; l < Lanes; ++l) {
      trial_[l] = trial[l];
      x[l] = start[0];
      v[l] = start[1];
    }
  }

  void advance_to(std::int64_t end) {
    while (step_ < end) {
      if (step_ == buffered_until_) {
        fill_normals<Lanes>(seed_, trial_, Stream::sde, std::uint64_t(step_ / 4), chunk_groups, z_);
        buffered_until_ = step_ + chunk_steps;
      }
      const int count = int(std::min(end, buffered_until_) - step_);
      stepper_.template advance<Lanes>(x, v, step_, count, z_ + (chunk_steps - (buffered_until_ - step_)) * Lanes);
      step_ += count;
    }
  }

  std::int64_t step() const { return step_; }

  double x[Lanes], v[Lanes];

 private:
  static constexpr int chunk_groups = 64;  // 256 steps: 32 KiB of normals for 16 lanes
  static constexpr int chunk_steps = 4 * chunk_groups;
  const Stepper& stepper_;
  std::uint64_t seed_;
  std::uint32_t trial_[Lanes];
  std::int64_t step_ = 0, buffered_until_ = 0;
  alignas(64) double z_[chunk_steps * Lanes];
};

}  // namespace escapade
