#pragma once
// The phase-0 period map P(y0) = y(T) of the noise-free flow and its Jacobian, the monodromy
// matrix, from the variational equations Phi' = J(t, y) Phi, Phi(0) = I, integrated with the state
// by classical RK4 on a fixed grid of steps per period.
#include "escapade/model/duffing.hpp"

#include <cmath>
#include <complex>

namespace escapade {

struct FlowResult {
  State y;          // state after the integration
  Matrix2 phi;      // d y / d y0
  double max_abs_x = 0.0;
  std::complex<double> first_harmonic{0.0, 0.0};  // (2/T) int x e^{-i Omega t} dt over a period
};

// Integrates state and variational equations from t0 over `periods` forcing periods.
template <class Model>
FlowResult flow_with_variations(const Model& model, const State& y0, double t0, int periods, int steps_per_period) {
  const double T = model.period();
  const double h = T / steps_per_period;
  FlowResult r;
  r.y = y0;
  r.phi.setIdentity();
  r.max_abs_x = std::fabs(y0[0]);
  std::complex<double> harmonic = 0.0;
  auto x_weight = [&](double t, double x) { return x * std::exp(std::complex<double>(0.0, -model.Omega * t)); };
  for (int p = 0; p < periods; ++p) {
    for (int k = 0; k < steps_per_period; ++k) {
      const double t = t0 + T * p + h * k;
      const State y = r.y;
      const Matrix2 phi = r.phi;
      const State k1 = model.drift(t, y);
      const Matrix2 m1 = model.jacobian(t, y) * phi;
      const State y2 = y + 0.5 * h * k1;
      const State k2 = model.drift(t + 0.5 * h, y2);
      const Matrix2 m2 = model.jacobian(t + 0.5 * h, y2) * (phi + 0.5 * h * m1);
      const State y3 = y + 0.5 * h * k2;
      const State k3 = model.drift(t + 0.5 * h, y3);
      const Matrix2 m3 = model.jacobian(t + 0.5 * h, y3) * (phi + 0.5 * h * m2);
      const State y4 = y + h * k3;
      const State k4 = model.drift(t + h, y4);
      const Matrix2 m4 = model.jacobian(t + h, y4) * (phi + h * m3);
      r.y = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      r.phi = phi + (h / 6.0) * (m1 + 2.0 * m2 + 2.0 * m3 + m4);
      r.max_abs_x = std::max(r.max_abs_x, std::fabs(r.y[0]));
      // Trapezoid rule on a periodic integrand: spectrally accurate over the last period.
      if (p == periods - 1) harmonic += x_weight(t, y[0]);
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
