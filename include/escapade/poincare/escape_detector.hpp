#pragma once
// Escape detection on the phase-0 Poincare section. A trial has escaped from its start attractor
// at the first section crossing whose point lies in the destination attractor's capture set: the
// Euclidean ball of a given radius around the destination's section point in (x, v). The ball is
// safe when the noise-free flow carries every point of it to the destination; check_capture
// tests that on sample points, and safe_capture_ball shrinks the radius until it passes.
#include "escapade/orbit/period_map.hpp"
#include "escapade/orbit/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace escapade {

enum class Outcome : std::uint8_t { escaped = 0, censored = 1, diverged = 2 };

inline const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::escaped: return "escaped";
    case Outcome::censored: return "censored";
    default: return "diverged";
  }
}

struct CaptureBall {
  State center;
  double radius = 0.0;
  bool contains(double x, double v) const {
    const double dx = x - center[0], dv = v - center[1];
    return dx * dx + dv * dv < radius * radius;
  }
};

struct EscapeDetector {
  CaptureBall destination;
  // A section point with |x| past this bound (or not finite) has run away over the softening
  // barrier: the trial ends as diverged.
  double divergence_bound = 10.0;
  bool diverged(double x) const { return !(std::fabs(x) <= divergence_bound); }
};

struct CaptureCheck {
  bool safe = false;
  int samples = 0;
  int periods = 0;
  double worst_distance = 0.0;  // largest distance to the destination after `periods`
};

// The sample points: 48 on the boundary circle and 16 inside it (radii r/2 and r/4).
inline std::vector<State> capture_samples(const CaptureBall& ball) {
  std::vector<State> points;
  auto ring = [&](double r, int n, double offset) {
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * pi * (i + offset) / n;
      points.push_back(ball.center + r * State(std::cos(a), std::sin(a)));
    }
  };
  ring(ball.radius * (1.0 - 1e-9), 48, 0.0);
  ring(0.5 * ball.radius, 8, 0.25);
  ring(0.25 * ball.radius, 8, 0.5);
  return points;
}

// The ball lies on the section through time t0 (phase Omega t0): the samples start there.
template <class Model>
CaptureCheck check_capture(const Model& model, const CaptureBall& ball, int periods = 600, double tolerance = 1e-3,
                           int steps_per_period = 256, double t0 = 0.0) {
  CaptureCheck check;
  check.periods = periods;
  const std::vector<State> points = capture_samples(ball);
  check.samples = int(points.size());
  for (const State& p : points) {
    const State end = flow(model, p, t0, periods, steps_per_period);
    const double d = (end - ball.center).norm();
    check.worst_distance = std::isfinite(d) ? std::max(check.worst_distance, d) : std::numeric_limits<double>::infinity();
  }
  check.safe = check.worst_distance < tolerance;
  return check;
}

// The largest safe ball found by shrinking from half the distance between the destination and
// the nearest other orbit on the section. On the section through time t0, destination.y0 and
// `others` are the orbits' points at t0.
template <class Model>
CaptureBall safe_capture_ball(const Model& model, const PeriodicOrbit& destination, const std::vector<State>& others,
                              CaptureCheck* check_out = nullptr, double t0 = 0.0) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const State& o : others) nearest = std::min(nearest, (o - destination.y0).norm());
  CaptureBall ball{destination.y0, 0.5 * nearest};
  CaptureCheck check = check_capture(model, ball, 600, 1e-3, 256, t0);
  for (int i = 0; i < 30 && !check.safe; ++i) {
    ball.radius *= 0.8;
    check = check_capture(model, ball, 600, 1e-3, 256, t0);
  }
  if (check_out) *check_out = check;
  return ball;
}

}  // namespace escapade
