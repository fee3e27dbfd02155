#pragma once
// Periodic orbits by shooting: Newton on G(y0) = P(y0) - y0 = 0 with G' = M - I, M the monodromy
// matrix; then the Floquet multipliers (eigenvalues of M) classify the orbit.
#include "escapade/core/orbit/period_map.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <complex>
#include <optional>

namespace escapade {

enum class Stability { stable, saddle, unstable };

inline const char* to_string(Stability s) {
  switch (s) {
    case Stability::stable: return "stable";
    case Stability::saddle: return "saddle";
    default: return "unstable";
  }
}

// The finer Floquet type of the two multipliers of largest modulus: a node has real ones, a
// focus a complex pair; a saddle has one real multiplier above +1 (a fold on its branch), a flip
// saddle one below -1 (past a period doubling).
enum class FloquetType { stable_node, stable_focus, saddle, flip_saddle, unstable_node, unstable_focus };

inline const char* to_string(FloquetType t) {
  switch (t) {
    case FloquetType::stable_node: return "stable node";
    case FloquetType::stable_focus: return "stable focus";
    case FloquetType::saddle: return "saddle";
    case FloquetType::flip_saddle: return "flip saddle";
    case FloquetType::unstable_node: return "unstable node";
    default: return "unstable focus";
  }
}

template <class S>
struct PeriodicOrbit {
  using Multipliers = Eigen::Matrix<std::complex<double>, S::dim, 1>;
  typename S::State y0;                   // phase-0 section point
  Matrix<S> monodromy;
  Multipliers multipliers;                // Floquet multipliers, largest modulus first
  Stability stability = Stability::stable;
  FloquetType type = FloquetType::stable_focus;
  double amplitude = 0.0;                 // first-harmonic amplitude of q_0
  double max_abs_x = 0.0;                 // max |q_0| over the period
  int newton_iterations = 0;
  double residual = 0.0;                  // |P(y0) - y0|
};

struct ShootingOptions {
  int steps_per_period = 2048;
  int max_iterations = 40;
  double tolerance = 1e-12;  // on |P(y0) - y0|
};

// Unstable multipliers: how many lie outside the unit circle.
template <class V>
int unstable_count(const V& mu) {
  int n = 0;
  for (int i = 0; i < mu.size(); ++i) n += std::abs(mu[i]) >= 1.0;
  return n;
}

template <class V>
FloquetType floquet_type(const V& mu) {
  const bool complex_pair = std::abs(mu[0].imag()) > 1e-12 * std::abs(mu[0]);
  const double a = std::abs(mu[0]), b = std::abs(mu[1]);
  if (a < 1.0 && b < 1.0) return complex_pair ? FloquetType::stable_focus : FloquetType::stable_node;
  if (a >= 1.0 && b >= 1.0) return complex_pair ? FloquetType::unstable_focus : FloquetType::unstable_node;
  const std::complex<double> outside = a >= 1.0 ? mu[0] : mu[1];
  return outside.real() < 0.0 ? FloquetType::flip_saddle : FloquetType::saddle;
}

// Stable: every multiplier inside the unit circle; saddle: exactly one outside.
template <class V>
Stability classify(const V& mu) {
  const int outside = unstable_count(mu);
  if (outside == 0) return Stability::stable;
  if (outside == 1) return Stability::saddle;
  return Stability::unstable;
}

// The orbit through y0 as seen from one period of its flow.
template <class S>
PeriodicOrbit<S> orbit_from_flow(const typename S::State& y0, const FlowResult<S>& f) {
  PeriodicOrbit<S> orbit;
  orbit.y0 = y0;
  orbit.monodromy = f.phi;
  typename PeriodicOrbit<S>::Multipliers mu = Eigen::EigenSolver<Matrix<S>>(f.phi, false).eigenvalues();
  std::stable_sort(mu.data(), mu.data() + mu.size(),
                   [](const std::complex<double>& a, const std::complex<double>& b) { return std::abs(a) > std::abs(b); });
  orbit.multipliers = mu;
  orbit.stability = classify(mu);
  orbit.type = floquet_type(mu);
  orbit.amplitude = std::abs(f.first_harmonic);
  orbit.max_abs_x = f.max_abs_x;
  orbit.residual = (f.y - y0).norm();
  return orbit;
}

template <class S>
PeriodicOrbit<S> describe_orbit(const S& model, const typename S::State& y0, const ShootingOptions& opt = {}) {
  return orbit_from_flow<S>(y0, flow_with_variations(model, y0, 0.0, 1, opt.steps_per_period));
}

// Newton from a guess; empty when it does not converge (the guess was outside the orbit's reach).
template <class S>
std::optional<PeriodicOrbit<S>> shoot(const S& model, typename S::State y, const ShootingOptions& opt = {}) {
  using State = typename S::State;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    const FlowResult<S> f = flow_with_variations(model, y, 0.0, 1, opt.steps_per_period);
    const State g = f.y - y;
    if (!g.allFinite()) return std::nullopt;
    const State dy = (f.phi - Matrix<S>::Identity()).fullPivLu().solve(-g);
    // Damped step: the period map of a softening oscillator is steep far from an orbit.
    const double scale = std::min(1.0, 0.5 / std::max(dy.norm(), 1e-300));
    y += scale * dy;
    if (g.norm() < opt.tolerance && scale == 1.0) {
      PeriodicOrbit<S> orbit = describe_orbit(model, y, opt);
      orbit.newton_iterations = it;
      return orbit;
    }
  }
  return std::nullopt;
}

}  // namespace escapade
