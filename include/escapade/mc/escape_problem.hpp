#pragma once
// What a Monte Carlo escape study needs before its first step: the bistable attractors at the
// requested Omega, which one the trials start on, and the safe capture ball of the other.
#include "escapade/orbit/attractors.hpp"
#include "escapade/poincare/escape_detector.hpp"

#include <string>

namespace escapade {

enum class StartAttractor { high, low };

inline const char* to_string(StartAttractor s) { return s == StartAttractor::high ? "high" : "low"; }

struct EscapeProblem {
  Duffing model;
  Attractors attractors;
  StartAttractor start = StartAttractor::high;
  EscapeDetector detector;
  CaptureCheck capture_check;

  const PeriodicOrbit& start_orbit() const { return start == StartAttractor::high ? attractors.high : attractors.low; }
  const PeriodicOrbit& destination_orbit() const {
    return start == StartAttractor::high ? attractors.low : attractors.high;
  }
};

// Throws std::invalid_argument when the model is not bistable at its Omega. A capture radius of 0
// picks the largest safe one; a given radius is checked and the check reported, not overridden.
EscapeProblem make_escape_problem(const Duffing& model, StartAttractor start, double capture_radius = 0.0,
                                  double divergence_bound = 10.0);

}  // namespace escapade
