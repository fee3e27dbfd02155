#pragma once
// The noise-free set-up's work bound. The set-up (the orbit search, capture checks over hundreds of
// periods, the basins' classification) integrates with RK4 at the steps a period the model's fastest
// linear mode needs, and does not poll for signals: a model that needs more than 2^16 steps a period
// (256 times the default grid; validate_model allows up to 2^20) is refused before it starts, rather
// than left running for hours deaf to Ctrl-C.
#include "escapade/core/system.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace escapade {

inline constexpr double max_setup_steps_per_period = double(1 << 16);

template <class S>
void check_setup_work(const S& s) {
  const double steps = period(s) * fastest_linear_rate(s) / 2.5;  // RK4 stable for |h lambda| <= 2.5
  if (!(steps <= max_setup_steps_per_period)) {
    char b[240];
    std::snprintf(b, sizeof b, " at Omega = %.4g is too stiff for the set-up: its fastest linear mode (rate %.3g) needs "
                  "%.3g RK4 steps a period, more than 2^16: check the parameters' scale", s.Omega, fastest_linear_rate(s),
                  steps);
    throw std::invalid_argument(S::kind + std::string(b));
  }
}

}  // namespace escapade
