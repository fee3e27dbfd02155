#pragma once
// Escape detection on the phase-0 Poincare section. A trial has escaped from its start attractor
// at the first section crossing whose point lies in the destination attractor's capture set: the
// Euclidean ball of a given radius around the destination's section point, in the full state. The
// ball is safe when the noise-free flow carries every point of it to the destination;
// check_capture tests that on sample points, and safe_capture_ball shrinks the radius until it
// passes. A section point whose displacements run past the divergence bound (or any component is
// not finite) has run away: the trial ends as diverged.
#include "escapade/core/orbit/shooting.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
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

// The outcome named by to_string; std::invalid_argument for any other name.
inline Outcome outcome_named(const std::string& name) {
  for (Outcome o : {Outcome::escaped, Outcome::censored, Outcome::diverged})
    if (name == to_string(o)) return o;
  throw std::invalid_argument("an outcome is 'escaped', 'censored' or 'diverged', not '" + name + "'");
}

template <class S>
struct CaptureBall {
  typename S::State center;
  double radius = 0.0;
  template <class Y>
  bool contains(const Y& y) const {
    double d2 = 0.0;
    for (int i = 0; i < S::dim; ++i) {
      const double d = y[i] - center[i];
      d2 += d * d;
    }
    return d2 < radius * radius;
  }
};

template <class S>
struct EscapeDetector {
  CaptureBall<S> destination;
  double divergence_bound = 10.0;  // on every displacement |q_i| at a section crossing
  template <class Y>
  bool diverged(const Y& y) const {
    return outside<S>(y, divergence_bound);
  }
};

struct CaptureCheck {
  bool safe = false;
  int samples = 0;
  int periods = 0;
  double worst_distance = 0.0;  // largest distance to the destination after `periods`
};

// The sample points: in the (q_0, q_0') plane 48 on the boundary circle and 16 inside it (radii
// r/2 and r/4); with more dimensions also both ends of every further axis and the diagonals
// between it and q_0, on the boundary.
template <class S>
std::vector<typename S::State> capture_samples(const CaptureBall<S>& ball) {
  using State = typename S::State;
  std::vector<State> points;
  auto ring = [&](double r, int n, double offset) {
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * pi * (i + offset) / n;
      State p = ball.center;
      p[0] += r * std::cos(a);
      p[S::dof] += r * std::sin(a);
      points.push_back(p);
    }
  };
  const double edge = ball.radius * (1.0 - 1e-9);
  ring(edge, 48, 0.0);
  ring(0.5 * ball.radius, 8, 0.25);
  ring(0.25 * ball.radius, 8, 0.5);
  for (int i = 1; i < S::dim; ++i) {
    if (i == S::dof) continue;
    for (double sign : {1.0, -1.0}) {
      State p = ball.center;
      p[i] += sign * edge;
      points.push_back(p);
      for (double other : {1.0, -1.0}) {
        State q = ball.center;
        q[i] += sign * edge / std::sqrt(2.0);
        q[0] += other * edge / std::sqrt(2.0);
        points.push_back(q);
      }
    }
  }
  return points;
}

// The ball lies on the section through time t0 (phase Omega t0): the samples start there.
template <class S>
CaptureCheck check_capture(const S& model, const CaptureBall<S>& ball, int periods = 600, double tolerance = 1e-3,
                           int steps_per_period = 256, double t0 = 0.0) {
  CaptureCheck check;
  check.periods = periods;
  const auto points = capture_samples(ball);
  check.samples = int(points.size());
  for (const auto& p : points) {
    const auto end = flow(model, p, t0, periods, steps_per_period);
    const double d = (end - ball.center).norm();
    check.worst_distance = std::isfinite(d) ? std::max(check.worst_distance, d) : std::numeric_limits<double>::infinity();
  }
  check.safe = check.worst_distance < tolerance;
  return check;
}

// The largest safe ball found by shrinking from half the distance between the destination and
// the nearest other orbit on the section. On the section through time t0, destination.y0 and
// `others` are the orbits' points at t0.
template <class S>
CaptureBall<S> safe_capture_ball(const S& model, const PeriodicOrbit<S>& destination,
                                 const std::vector<typename S::State>& others, CaptureCheck* check_out = nullptr,
                                 double t0 = 0.0) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& o : others) nearest = std::min(nearest, (o - destination.y0).norm());
  CaptureBall<S> ball{destination.y0, 0.5 * nearest};
  CaptureCheck check = check_capture(model, ball, 600, 1e-3, 256, t0);
  for (int i = 0; i < 30 && !check.safe; ++i) {
    ball.radius *= 0.8;
    check = check_capture(model, ball, 600, 1e-3, 256, t0);
  }
  if (check_out) *check_out = check;
  return ball;
}

}  // namespace escapade
