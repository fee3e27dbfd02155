#pragma once
// The phase-0 period map P(y0) = y(T) of the noise-free flow and its derivatives: the monodromy
// matrix dP/dy0 from the variational equations Phi' = J Phi, Phi(0) = I, and dP/dOmega, both
// integrated with the state by classical RK4 on a fixed grid of steps per period.
//
// The integration runs in the forcing phase tau = Omega t, where the period is 2 pi whatever
// Omega: dy/dtau = g = f(tau / Omega, y) / Omega. A model whose drift depends on Omega only through
// the forcing phase Omega t (Duffing's F cos(Omega t)) has dg/dOmega = -g / Omega at fixed tau, so
// s = dy/dOmega obeys s' = (J / Omega) s - g / Omega, s(0) = 0.
#include "escapade/model/duffing.hpp"

#include <cmath>
#include <complex>

namespace escapade {

struct FlowResult {
  State y;          // state after the integration
  Matrix2 phi;      // d y / d y0
  State d_omega = State::Zero();  // d y / d Omega, the end time moving with the period
  double max_abs_x = 0.0;
  std::complex<double> first_harmonic{0.0, 0.0};  // (2/T) int x e^{-i Omega t} dt over the last period
};

// Integrates state and variational equations from t0 over `periods` forcing periods.
template <class Model>
FlowResult flow_with_variations(const Model& model, const State& y0, double t0, int periods, int steps_per_period) {
  const double omega = model.Omega, h = 2.0 * pi / steps_per_period, tau0 = omega * t0;
  FlowResult r;
  r.y = y0;
  r.phi.setIdentity();
  r.max_abs_x = std::fabs(y0[0]);
  std::complex<double> harmonic = 0.0;
  // The derivatives in tau of (y, Phi, s) at phase tau.
  auto rates = [&](double tau, const State& y, const Matrix2& phi, const State& s, State& dy, Matrix2& dphi, State& ds) {
    const double t = tau / omega;
    dy = model.drift(t, y) / omega;
    const Matrix2 j = model.jacobian(t, y) / omega;
    dphi = j * phi;
    ds = j * s - dy / omega;
  };
  for (int p = 0; p < periods; ++p) {
    for (int k = 0; k < steps_per_period; ++k) {
      const double tau = tau0 + 2.0 * pi * p + h * k;
      const State y = r.y, s = r.d_omega;
      const Matrix2 phi = r.phi;
      State k1, k2, k3, k4, s1, s2, s3, s4;
      Matrix2 m1, m2, m3, m4;
      rates(tau, y, phi, s, k1, m1, s1);
      rates(tau + 0.5 * h, y + 0.5 * h * k1, phi + 0.5 * h * m1, s + 0.5 * h * s1, k2, m2, s2);
      rates(tau + 0.5 * h, y + 0.5 * h * k2, phi + 0.5 * h * m2, s + 0.5 * h * s2, k3, m3, s3);
      rates(tau + h, y + h * k3, phi + h * m3, s + h * s3, k4, m4, s4);
      r.y = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      r.phi = phi + (h / 6.0) * (m1 + 2.0 * m2 + 2.0 * m3 + m4);
      r.d_omega = s + (h / 6.0) * (s1 + 2.0 * s2 + 2.0 * s3 + s4);
      r.max_abs_x = std::max(r.max_abs_x, std::fabs(r.y[0]));
      // Trapezoid rule on a periodic integrand: spectrally accurate over the last period.
      if (p == periods - 1) harmonic += y[0] * std::exp(std::complex<double>(0.0, -tau));
    }
  }
  r.first_harmonic = harmonic * (2.0 / steps_per_period);
  return r;
}

// The noise-free flow of the state alone (no variations), for capture checks and basins.
template <class Model>
State flow(const Model& model, State y, double t0, int periods, int steps_per_period) {
  const double h = model.period() / steps_per_period;
  for (int p = 0; p < periods; ++p)
    for (int k = 0; k < steps_per_period; ++k) {
      const double t = t0 + model.period() * p + h * k;
      const State k1 = model.drift(t, y);
      const State k2 = model.drift(t + 0.5 * h, y + 0.5 * h * k1);
      const State k3 = model.drift(t + 0.5 * h, y + 0.5 * h * k2);
      const State k4 = model.drift(t + h, y + h * k3);
      y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  return y;
}

}  // namespace escapade
