#pragma once
// The phase-0 period map P(y0) = y(T) of the noise-free flow and its derivatives: the monodromy
// matrix dP/dy0 from the variational equations Phi' = J Phi, Phi(0) = I, and dP/dp for one
// parameter p, all integrated with the state by the core's RK4 on a fixed grid.
//
// The integration runs in the forcing phase tau = Omega t, where the period is 2 pi whatever
// Omega: dy/dtau = g = f(tau / Omega, y) / Omega. The drift depends on Omega only through the
// phase (the System requirement), so dg/dOmega = -g / Omega at fixed tau and s = dy/dOmega obeys
// s' = (J / Omega) s - g / Omega; for any other parameter s' = (J / Omega) s + (df/dp) / Omega,
// df/dp by central differences (exact to rounding for a drift linear in p).
#include "escapade/core/ode/rk4.hpp"

#include <cmath>
#include <complex>
#include <string>

namespace escapade {

template <class S>
using Matrix = Eigen::Matrix<double, S::dim, S::dim>;

template <class S>
struct FlowResult {
  typename S::State y;                                       // state after the integration
  Matrix<S> phi;                                             // d y / d y0
  typename S::State d_parameter = S::State::Zero();          // d y / d p, the end moving with the period for Omega
  double max_abs_x = 0.0;                                    // max |q_0| along the way
  std::complex<double> first_harmonic{0.0, 0.0};             // (2/T) int q_0 e^{-i Omega t} dt over the last period
};

namespace detail {
// The state with its variations, as one RK4 state.
template <class S>
struct Variations {
  typename S::State y;
  Matrix<S> phi;
  typename S::State s;
  friend Variations operator+(const Variations& a, const Variations& b) { return {a.y + b.y, a.phi + b.phi, a.s + b.s}; }
  friend Variations operator*(double c, const Variations& a) { return {c * a.y, c * a.phi, c * a.s}; }
};
}  // namespace detail

// Integrates state and variational equations from t0 over `periods` forcing periods, with the
// sensitivity to parameter `sensitivity` (an index of the model's parameters; -1: Omega).
template <class S>
FlowResult<S> flow_with_variations(const S& model, const typename S::State& y0, double t0, int periods, int steps_per_period,
                                   int sensitivity = -1) {
  using State = typename S::State;
  steps_per_period = stable_rk4_steps(model, steps_per_period);
  const double omega = model.Omega, h = 2.0 * pi / steps_per_period, tau0 = omega * t0;
  const std::size_t index = sensitivity < 0 ? parameter_index(model, "Omega") : std::size_t(sensitivity);
  const bool wrt_omega = parameter_info(model, index).name == "Omega";
  const double p0 = parameter_value(model, index), dp = 1e-6 * std::max(1.0, std::fabs(p0));
  S up = model, down = model;
  set_parameter_value(up, index, p0 + dp);
  set_parameter_value(down, index, p0 - dp);
  // The derivatives in tau of (y, Phi, s) at phase tau.
  auto rates = [&](double tau, const detail::Variations<S>& v) {
    const double t = tau / omega;
    detail::Variations<S> d;
    d.y = drift(model, t, v.y) / omega;
    const Matrix<S> j = model.jacobian(t, v.y) / omega;
    d.phi = j * v.phi;
    d.s = wrt_omega ? State(j * v.s - d.y / omega)
                    : State(j * v.s + (drift(up, t, v.y) - drift(down, t, v.y)) / (2.0 * dp * omega));
    return d;
  };
  FlowResult<S> r;
  detail::Variations<S> v{y0, Matrix<S>::Identity(), State::Zero()};
  r.max_abs_x = std::fabs(y0[0]);
  std::complex<double> harmonic = 0.0;
  for (int p = 0; p < periods; ++p) {
    for (int k = 0; k < steps_per_period; ++k) {
      const double tau = tau0 + 2.0 * pi * p + h * k;
      // Trapezoid rule on a periodic integrand: spectrally accurate over the last period.
      if (p == periods - 1) harmonic += v.y[0] * std::exp(std::complex<double>(0.0, -tau));
      v = rk4_step(rates, tau, v, h);
      r.max_abs_x = std::max(r.max_abs_x, std::fabs(v.y[0]));
    }
  }
  r.y = v.y;
  r.phi = v.phi;
  r.d_parameter = v.s;
  r.first_harmonic = harmonic * (2.0 / steps_per_period);
  return r;
}

}  // namespace escapade
