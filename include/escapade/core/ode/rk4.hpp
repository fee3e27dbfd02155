#pragma once
// Classical RK4, the one fixed-step ODE integrator of escapade: rk4_step on any state type that
// adds and scales (an Eigen vector, or a bundle such as a state with its variations), the
// noise-free flow of a System over whole periods or a duration, and the lane variant that
// advances many trajectories one forcing period in lockstep on a table of the forcing.
#include "escapade/core/system.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace escapade {

// One step of y' = rate(t, y) from t by h.
template <class Rate, class Y>
Y rk4_step(Rate&& rate, double t, const Y& y, double h) {
  const Y k1 = rate(t, y);
  const Y k2 = rate(t + 0.5 * h, y + 0.5 * h * k1);
  const Y k3 = rate(t + 0.5 * h, y + 0.5 * h * k2);
  const Y k4 = rate(t + h, y + h * k3);
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// `steps` steps of h from t0.
template <class Rate, class Y>
Y rk4_steps(Rate&& rate, double t0, Y y, double h, long steps) {
  for (long k = 0; k < steps; ++k) y = rk4_step(rate, t0 + h * double(k), y, h);
  return y;
}

// At least `steps` per period, and enough that RK4 is stable for the system's fastest linear
// mode at rest (|h lambda| <= 2.5, inside RK4's stability limit of 2.78 on the real axis): a stiff
// noise filter (a band-pass of wide band) would otherwise blow the flow up.
template <class S>
int stable_rk4_steps(const S& s, int steps) {
  const double needed = std::ceil(period(s) * fastest_linear_rate(s) / 2.5);
  if (!std::isfinite(needed) || needed > max_rk4_steps_per_period)
    throw std::invalid_argument("the model is too stiff for RK4 at 2^20 steps a period (validate_model says why)");
  return needed < double(steps) ? steps : int(needed);
}

// The noise-free flow of a system over `periods` forcing periods from t0 (steps_per_period raised
// to what stability needs).
template <class S>
typename S::State flow(const S& s, typename S::State y, double t0, int periods, int steps_per_period) {
  steps_per_period = stable_rk4_steps(s, steps_per_period);
  const double T = period(s), h = T / steps_per_period;
  auto rate = [&s](double t, const typename S::State& z) { return drift(s, t, z); };
  for (int p = 0; p < periods; ++p) y = rk4_steps(rate, t0 + T * p, y, h, steps_per_period);
  return y;
}

// The flow over a duration from t0, at least one step and steps no longer than T / steps_per_period.
template <class S>
typename S::State flow_for(const S& s, const typename S::State& y, double t0, double duration, int steps_per_period) {
  if (!(duration > 0.0)) return y;
  const int steps = std::max(1, int(std::ceil(steps_per_period * duration / period(s))));
  auto rate = [&s](double t, const typename S::State& z) { return drift(s, t, z); };
  return rk4_steps(rate, t0, y, duration / steps, steps);
}

// One forcing period of RK4 from the section at phase theta, for one trajectory or for lanes in
// lockstep, with the forcing tabulated at the start, middle and end of every step: trajectories
// followed for hundreds of periods (basins, capture checks) would otherwise spend most of their
// time in cos.
template <class S>
class PeriodFlow {
 public:
  static constexpr int n = S::dim, fd = S::forcing_dim;

  PeriodFlow(const S& s, double theta, int steps)
      : s_(s), steps_(stable_rk4_steps(s, steps)), h_(period(s) / steps_) {
    steps = steps_;
    table_.resize(std::size_t(3 * steps * fd));
    for (int k = 0; k < steps; ++k) {
      s.forcing(theta + 2.0 * pi * k / steps, &table_[std::size_t((3 * k + 0) * fd)]);
      s.forcing(theta + 2.0 * pi * (k + 0.5) / steps, &table_[std::size_t((3 * k + 1) * fd)]);
      s.forcing(theta + 2.0 * pi * (k + 1) / steps, &table_[std::size_t((3 * k + 2) * fd)]);
    }
  }

  // One period for L lanes, X[i * L + l] component i of lane l.
  template <int L>
  void period_lanes(double* __restrict X) const {
    const double h = h_, hh = 0.5 * h, h6 = h / 6.0;
    for (int k = 0; k < steps_; ++k) {
      const double* fa = &table_[std::size_t(3 * k * fd)];
      const double *fm = fa + fd, *fb = fa + 2 * fd;
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        double y[n], y2[n], y3[n], y4[n], k1[n], k2[n], k3[n], k4[n];
        for (int i = 0; i < n; ++i) y[i] = X[i * L + l];
        s_.rates(fa, y, k1);
        for (int i = 0; i < n; ++i) y2[i] = y[i] + hh * k1[i];
        s_.rates(fm, y2, k2);
        for (int i = 0; i < n; ++i) y3[i] = y[i] + hh * k2[i];
        s_.rates(fm, y3, k3);
        for (int i = 0; i < n; ++i) y4[i] = y[i] + h * k3[i];
        s_.rates(fb, y4, k4);
        for (int i = 0; i < n; ++i) X[i * L + l] = y[i] + h6 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      }
    }
  }

  // One period for one trajectory: rk4_step at local times h k, whose stages pick the table's rows.
  void period_of(typename S::State& y) const {
    const double h = h_;
    for (int k = 0; k < steps_; ++k) {
      const double* f = &table_[std::size_t(3 * k * fd)];
      const double tk = h * k;
      auto rate = [&](double t, const typename S::State& z) {
        typename S::State dz;
        s_.rates(f + fd * int(std::lround((t - tk) / (0.5 * h))), z, dz);
        return dz;
      };
      y = rk4_step(rate, tk, y, h);
    }
  }

  int steps() const { return steps_; }

 private:
  S s_;
  int steps_;
  double h_;
  std::vector<double> table_;
};

}  // namespace escapade
