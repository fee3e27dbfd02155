#pragma once
// Orbit guesses for a model known only through its rates (the run-time models): the rest states of
// its unforced (or phase-averaged) system, the linear forced response about each stable one, and a
// polar grid about it out to the nearest hilltop; and a response range from their linear
// frequencies. A model supplies three callables: the unforced rates f0(X), their Jacobian J0(X) and
// b(X), the forcing's first harmonic at X as a complex vector (cos theta - i sin theta: b = c_cos - i c_sin).
#include "escapade/core/ode/rk4.hpp"
#include "escapade/core/system.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace escapade {

// Whether a rest state with Jacobian j attracts (every eigenvalue in the left half-plane).
template <int N>
bool rest_attracts(const Eigen::Matrix<double, N, N>& j) {
  const auto lambda = Eigen::EigenSolver<Eigen::Matrix<double, N, N>>(j, false).eigenvalues();
  for (int i = 0; i < N; ++i)
    if (!(lambda[i].real() < 0.0)) return false;
  return true;
}

// The rest states (velocities 0) of the unforced rates f0, by Newton from the origin and points on
// each coordinate axis; the unknowns are the displacements and the auxiliary states.
template <int Dof, int Dim, class F0, class J0>
std::vector<Eigen::Matrix<double, Dim, 1>> rest_states(const F0& f0, const J0& j0) {
  using State = Eigen::Matrix<double, Dim, 1>;
  constexpr int n = Dim - Dof;  // q and w
  auto slot = [](int c) { return c < Dof ? c : 2 * Dof + (c - Dof); };
  std::vector<State> found;
  std::vector<State> starts{State::Zero()};
  for (int i = 0; i < Dof; ++i)
    for (double s : {-4.0, -2.0, -1.0, -0.5, 0.5, 1.0, 2.0, 4.0}) {
      State x = State::Zero();
      x[i] = s;
      starts.push_back(x);
    }
  for (State x : starts) {
    bool ok = false;
    for (int it = 0; it < 60; ++it) {
      const State f = f0(x);
      Eigen::Matrix<double, n, 1> g;
      for (int r = 0; r < n; ++r) g[r] = f[Dof + r];
      if (!g.allFinite()) break;
      if (g.norm() < 1e-13) {
        ok = true;
        break;
      }
      const Eigen::Matrix<double, Dim, Dim> jf = j0(x);
      Eigen::Matrix<double, n, n> a;
      for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c) a(r, c) = jf(Dof + r, slot(c));
      const Eigen::FullPivLU<Eigen::Matrix<double, n, n>> lu(a);
      if (!lu.isInvertible()) break;
      const Eigen::Matrix<double, n, 1> d = lu.solve(g);
      for (int c = 0; c < n; ++c) x[slot(c)] -= d[c];
      if (x.norm() > 1e6) break;
    }
    if (!ok) continue;
    bool known = false;
    for (const State& e : found) known = known || (e - x).norm() < 1e-8 * (1.0 + x.norm());
    if (!known) found.push_back(x);
  }
  return found;
}

// The phase-0 point of the linear forced response about rest state e: X = Re(A e^{i theta}) with
// (i Omega - J) A = b.
template <int Dim>
Eigen::Matrix<double, Dim, 1> linear_forced_response(const Eigen::Matrix<double, Dim, Dim>& j,
                                                     const Eigen::Matrix<std::complex<double>, Dim, 1>& b, double Omega) {
  const Eigen::Matrix<std::complex<double>, Dim, Dim> a =
      std::complex<double>(0.0, Omega) * Eigen::Matrix<std::complex<double>, Dim, Dim>::Identity() -
      j.template cast<std::complex<double>>();
  const Eigen::Matrix<std::complex<double>, Dim, 1> amp = a.fullPivLu().solve(b);
  Eigen::Matrix<double, Dim, 1> out;
  for (int i = 0; i < Dim; ++i) out[i] = amp[i].real();
  return out.allFinite() ? out : Eigen::Matrix<double, Dim, 1>::Zero();
}

// Phase-0 guesses from the rest states: each stable one, its linear response and larger copies of
// it (a strongly nonlinear branch lies further out), and a polar grid in each coordinate's
// (q_i, q_i' / Omega) plane about it, out to the nearest hilltop (past which trajectories run away)
// or, with none, to the larger of 2 and four times the linear response: a branch far from the linear
// one lies off its direction (a well of its own, a resonance of another harmonic). A model adds
// settled_guesses of these.
template <int Dof, int Dim, class F0, class J0, class B>
std::vector<Eigen::Matrix<double, Dim, 1>> rest_state_guesses(const F0& f0, const J0& j0, const B& b, double Omega) {
  using State = Eigen::Matrix<double, Dim, 1>;
  std::vector<State> out;
  const std::vector<State> rest = rest_states<Dof, Dim>(f0, j0);
  for (const State& e : rest) {
    const Eigen::Matrix<double, Dim, Dim> je = j0(e);
    if (!rest_attracts<Dim>(je)) continue;  // a hilltop's forced orbits lie past the runaway barrier
    out.push_back(e);
    const State r = linear_forced_response<Dim>(je, b(e), Omega);
    for (double s : {1.0, 2.0, 4.0, 8.0}) out.push_back(e + s * r);
    double reach = std::max(1.0, 2.0 * r.template head<Dof>().norm()) * 2.0;
    for (const State& h : rest)
      if (!rest_attracts<Dim>(j0(h))) reach = std::min(reach, (h - e).template head<Dof>().norm());
    for (int i = 0; i < Dof; ++i)
      for (int k = 1; k <= 5; ++k)
        for (int a = 0; a < 6; ++a) {
          const double radius = reach * k / 5.5, phi = 2.0 * pi * (a + 0.5 * (k % 2)) / 6.0;
          State g = e + r;
          g[i] = e[i] + radius * std::cos(phi);
          g[Dof + i] = e[Dof + i] + radius * Omega * std::sin(phi);
          out.push_back(g);
        }
  }
  return out;
}

// Where guesses settle under the noise-free flow (80 periods of RK4 at 64 steps): an attractor of
// a lightly damped, strongly forced oscillator can have a Newton basin far smaller than its basin
// of attraction, so that no guess near it converges while the flow from them reaches it. Distinct
// (2e-2 apart: Newton takes it from there), bounded end points only.
template <class S>
std::vector<typename S::State> settled_guesses(const S& s, const std::vector<typename S::State>& guesses) {
  std::vector<typename S::State> out;
  for (const typename S::State& g : guesses) {
    const typename S::State y = flow(s, g, 0.0, 80, 64);
    if (!y.allFinite() || y.norm() > 1e3) continue;
    bool known = false;
    for (const typename S::State& e : out) known = known || (e - y).norm() < 2e-2;
    if (!known) out.push_back(y);
  }
  return out;
}

// From a quarter below the lowest to twice the highest of Omega and the stable rest states' linear
// frequencies.
template <int Dof, int Dim, class F0, class J0>
std::array<double, 2> rest_frequency_range(const F0& f0, const J0& j0, double Omega) {
  double lo = Omega, hi = Omega;
  for (const auto& e : rest_states<Dof, Dim>(f0, j0)) {
    const Eigen::Matrix<double, Dim, Dim> je = j0(e);
    if (!rest_attracts<Dim>(je)) continue;
    const auto lambda = Eigen::EigenSolver<Eigen::Matrix<double, Dim, Dim>>(je, false).eigenvalues();
    for (int i = 0; i < Dim; ++i)
      if (std::abs(lambda[i].imag()) > 1e-9) {
        lo = std::min(lo, std::abs(lambda[i].imag()));
        hi = std::max(hi, std::abs(lambda[i].imag()));
      }
  }
  return {0.75 * lo, 2.0 * hi};
}

}  // namespace escapade
