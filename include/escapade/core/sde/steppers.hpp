#pragma once
// The SDE steppers: a scheme is a small type that declares its orders and does one step of one
// trajectory (diffrax's way: choosing a scheme is passing a different type). LaneStepper puts a
// scheme on a grid of a whole number of steps per forcing period, so that every phase-0 section
// crossing falls on a step (dt_eff = T / round(T / dt)), with the forcing tabulated once per step
// of the period, and advances lockstep lanes of trajectories.
//
// Requirements on a scheme type Sc over a System S (sc a const Sc):
//
// | expression                               | meaning                                                    |
// | ---------------------------------------- | ---------------------------------------------------------- |
// | Sc::name                                 | const char*: the name --scheme takes and outputs record    |
// | Sc::strong_order, Sc::weak_order         | double constants, for additive noise                       |
// | Sc::normals_per_step                     | int constant: standard normals one step draws              |
// | Sc(s, dt, sigma)                         | the scheme for system s at step dt and noise intensity     |
// | sc.step(f_now, f_next, y, z, stride)     | one step of y (dim doubles, indexable) from t to t + dt;   |
// |                                          | f_now, f_next the tabulated forcing at t and t + dt; the   |
// |                                          | normals are z[0], z[stride], ...                           |
#include "escapade/core/system.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace escapade {

struct StepGrid {
  std::int64_t steps_per_period = 0;
  double dt = 0.0;  // the step actually used, dt_eff

  static StepGrid for_period(double T, double dt_requested) {
    if (!(dt_requested > 0.0) || !(dt_requested <= T))
      throw std::invalid_argument("dt must be positive and no larger than the forcing period");
    StepGrid grid;
    grid.steps_per_period = std::max<std::int64_t>(1, std::llround(T / dt_requested));
    grid.dt = T / double(grid.steps_per_period);
    return grid;
  }
  template <class S>
  static StepGrid for_model(const S& s, double dt_requested) {
    return for_period(period(s), dt_requested);
  }
};

// Explicit Euler-Maruyama, the paper's scheme: X' = X + f(t, X) dt + sigma G sqrt(dt) z.
// Additive noise: strong order 1, weak order 1. On a lightly damped oscillator it adds an
// anti-damping of about omega^2 dt to the energy decay rate.
template <class S>
class EulerMaruyama {
 public:
  using System = S;
  static constexpr const char* name = "euler-maruyama";
  static constexpr double strong_order = 1.0, weak_order = 1.0;
  static constexpr int normals_per_step = S::noise_dim;

  EulerMaruyama(const S& s, double dt, double sigma) : s_(s), dt_(dt), noise_(sigma * std::sqrt(dt) * s.diffusion()) {}

  template <class Y>
  void step(const double* f_now, const double* /*f_next*/, Y& y, const double* z, int stride) const {
    double f[S::dim];
    s_.rates(f_now, y, f);
    for (int i = 0; i < S::dim; ++i) y[i] += f[i] * dt_ + increment(i, z, stride);
  }

  const S& system() const { return s_; }
  double dt() const { return dt_; }

 private:
  double increment(int i, const double* z, int stride) const {
    double w = 0.0;
    for (int j = 0; j < S::noise_dim; ++j) w += noise_(i, j) * z[j * stride];
    return w;
  }
  S s_;
  double dt_;
  Eigen::Matrix<double, S::dim, S::noise_dim> noise_;
};

// Semi-implicit (symplectic) Euler-Maruyama: the velocities and auxiliary states take an explicit
// step, then the displacements move with the new velocities, q' = q + q'_new dt. Its step map
// contracts phase-space volume by exactly the flow's first-order factor, so it does not add the
// explicit scheme's anti-damping; strong order 1, weak order 1.
template <class S>
class SemiImplicitEulerMaruyama {
 public:
  using System = S;
  static constexpr const char* name = "semi-implicit-euler-maruyama";
  static constexpr double strong_order = 1.0, weak_order = 1.0;
  static constexpr int normals_per_step = S::noise_dim;

  SemiImplicitEulerMaruyama(const S& s, double dt, double sigma)
      : s_(s), dt_(dt), noise_(sigma * std::sqrt(dt) * s.diffusion()) {}

  template <class Y>
  void step(const double* f_now, const double* /*f_next*/, Y& y, const double* z, int stride) const {
    double f[S::dim];
    s_.rates(f_now, y, f);
    for (int i = S::dof; i < S::dim; ++i) {
      double w = 0.0;
      for (int j = 0; j < S::noise_dim; ++j) w += noise_(i, j) * z[j * stride];
      y[i] += f[i] * dt_ + w;
    }
    for (int i = 0; i < S::dof; ++i) y[i] += y[S::dof + i] * dt_;
  }

  const S& system() const { return s_; }
  double dt() const { return dt_; }

 private:
  S s_;
  double dt_;
  Eigen::Matrix<double, S::dim, S::noise_dim> noise_;
};

// A scheme on the step grid of its system's forcing period, with the forcing tabulated at every
// step (row steps_per_period repeats row 0), advancing lanes of trajectories in lockstep.
template <class Scheme>
class LaneStepper {
 public:
  using System = typename Scheme::System;
  static constexpr int dim = System::dim, fd = System::forcing_dim;
  static constexpr int normals_per_step = Scheme::normals_per_step;
  static constexpr const char* name = Scheme::name;

  LaneStepper(const System& s, const StepGrid& g, double sigma) : scheme(s, g.dt, sigma), grid(g) {
    table_.resize(std::size_t((g.steps_per_period + 1) * fd));
    for (std::int64_t k = 0; k <= g.steps_per_period; ++k)
      s.forcing(s.Omega * (double(k % g.steps_per_period) * g.dt), &table_[std::size_t(k * fd)]);
  }

  // Advances L lanes, X[i * L + l] component i of lane l, `count` steps from step index `step`
  // (counted from t = 0), with normals z[(s * m + j) * L + l] for step s, normal j < m of the step.
  template <int L>
  void advance(double* __restrict X, std::int64_t step, int count, const double* __restrict z) const {
    constexpr int m = Scheme::normals_per_step;
    std::int64_t phase = step % grid.steps_per_period;
    for (int s = 0; s < count; ++s) {
      const double *f_now = &table_[std::size_t(phase * fd)], *f_next = f_now + fd;
      if (++phase == grid.steps_per_period) phase = 0;
      const double* __restrict zs = z + std::size_t(s) * m * L;
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        double y[dim];
        for (int i = 0; i < dim; ++i) y[i] = X[i * L + l];
        scheme.step(f_now, f_next, y, zs + l, L);
        for (int i = 0; i < dim; ++i) X[i * L + l] = y[i];
      }
    }
  }

  const System& system() const { return scheme.system(); }

  Scheme scheme;
  StepGrid grid;

 private:
  std::vector<double> table_;
};

}  // namespace escapade
