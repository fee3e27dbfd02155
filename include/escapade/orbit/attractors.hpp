#pragma once
// The period-1 orbits of the forced Duffing oscillator at one Omega, and the bistable triple
// (high-amplitude attractor, low-amplitude attractor, saddle) that the Monte Carlo escapes between.
#include "escapade/orbit/shooting.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <optional>
#include <vector>

namespace escapade {

// Single-term harmonic balance x = a cos(Omega t) + b sin(Omega t) of amplitude A: the section
// point of that guess, with kappa = alpha - Omega^2 + 3/4 beta A^2 solving
// kappa a + eta Omega b = F, -eta Omega a + kappa b = 0.
inline State harmonic_balance_point(const Duffing& m, double A) {
  const double kappa = m.alpha - m.Omega * m.Omega + 0.75 * m.beta * A * A, d = m.eta * m.Omega;
  const double det = kappa * kappa + d * d;
  const double a = m.F * kappa / det, b = m.F * d / det;
  return {a, b * m.Omega};
}

// The amplitudes of the harmonic-balance solutions: the real positive roots s = A^2 of
// (3/4 beta)^2 s^3 + 2 (alpha - Omega^2)(3/4 beta) s^2 + ((alpha - Omega^2)^2 + (eta Omega)^2) s - F^2.
inline std::vector<double> harmonic_balance_amplitudes(const Duffing& m) {
  const double k = m.alpha - m.Omega * m.Omega, c = 0.75 * m.beta;
  std::vector<double> amplitudes;
  if (c == 0.0) {
    amplitudes.push_back(m.F / std::sqrt(k * k + m.eta * m.eta * m.Omega * m.Omega));
    return amplitudes;
  }
  const double a2 = 2 * k * c / (c * c), a1 = (k * k + m.eta * m.eta * m.Omega * m.Omega) / (c * c),
               a0 = -m.F * m.F / (c * c);
  Eigen::Matrix3d companion;
  companion << 0, 0, -a0, 1, 0, -a1, 0, 1, -a2;
  const Eigen::Vector3cd roots = Eigen::EigenSolver<Eigen::Matrix3d>(companion, false).eigenvalues();
  for (int i = 0; i < 3; ++i)
    if (std::abs(roots[i].imag()) < 1e-9 * std::abs(roots[i]) && roots[i].real() > 0.0)
      amplitudes.push_back(std::sqrt(roots[i].real()));
  std::sort(amplitudes.begin(), amplitudes.end());
  return amplitudes;
}

// Adds an orbit unless it is already among them (section points within 1e-7).
inline void add_distinct(std::vector<PeriodicOrbit>& orbits, const PeriodicOrbit& orbit) {
  const bool known = std::any_of(orbits.begin(), orbits.end(),
                                 [&](const PeriodicOrbit& o) { return (o.y0 - orbit.y0).norm() < 1e-7; });
  if (!known) orbits.push_back(orbit);
}

inline void sort_by_amplitude(std::vector<PeriodicOrbit>& orbits) {
  std::sort(orbits.begin(), orbits.end(),
            [](const PeriodicOrbit& a, const PeriodicOrbit& b) { return a.amplitude < b.amplitude; });
}

// All distinct period-1 orbits Newton reaches from harmonic-balance guesses: the roots of the
// cubic, then a scan of amplitudes up to the barrier (harmonic balance misplaces the strongly
// nonlinear high branch, and may miss a branch near a fold). Sorted by amplitude.
inline std::vector<PeriodicOrbit> find_period_one_orbits(const Duffing& m, const ShootingOptions& opt = {}) {
  std::vector<State> guesses;
  for (double A : harmonic_balance_amplitudes(m)) guesses.push_back(harmonic_balance_point(m, A));
  // Softening: orbits live inside the barrier. Otherwise scan past the static and the cubic
  // amplitude scales of the forcing.
  const bool softening = std::isfinite(m.barrier());
  const double top = softening ? m.barrier()
                               : 2.0 * std::max({1.0, m.F / std::max(std::fabs(m.alpha), 1e-12),
                                                 m.beta != 0.0 ? std::cbrt(m.F / std::fabs(m.beta)) : 0.0});
  for (int i = 1; i <= 30; ++i) guesses.push_back(harmonic_balance_point(m, top * i / 31.0));
  std::vector<PeriodicOrbit> orbits;
  for (const State& g : guesses) {
    const auto orbit = shoot(m, g, opt);
    if (orbit && (!softening || orbit->max_abs_x < top)) add_distinct(orbits, *orbit);
  }
  sort_by_amplitude(orbits);
  return orbits;
}

struct Attractors {
  PeriodicOrbit high, low, saddle;
};

// The bistable triple among the given period-1 orbits, or empty when they are not exactly two
// stable orbits and a saddle between them.
inline std::optional<Attractors> bistable_attractors(const std::vector<PeriodicOrbit>& orbits) {
  std::vector<PeriodicOrbit> stable, saddles;
  for (const PeriodicOrbit& o : orbits) (o.stability == Stability::stable ? stable : saddles).push_back(o);
  if (stable.size() != 2 || saddles.empty()) return std::nullopt;
  if (stable[0].amplitude > stable[1].amplitude) std::swap(stable[0], stable[1]);
  Attractors a{stable[1], stable[0], saddles.front()};
  // The saddle between them: the one whose amplitude lies between the two attractors'.
  for (const PeriodicOrbit& s : saddles)
    if (s.amplitude > a.low.amplitude && s.amplitude < a.high.amplitude) a.saddle = s;
  return a;
}

// The same from the orbits that shooting from harmonic-balance guesses finds: quick, but it can
// miss an orbit near a fold, where the library's continued_orbits does not.
inline std::optional<Attractors> bistable_attractors(const Duffing& m, const ShootingOptions& opt = {}) {
  return bistable_attractors(find_period_one_orbits(m, opt));
}

}  // namespace escapade
