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
#include <string>
#include <vector>

namespace escapade {

// The finest grid a run takes: 2^20 steps a forcing period (the paper's dt = 1e-4 is 69 813).
inline constexpr std::int64_t max_steps_per_period = std::int64_t(1) << 20;

struct StepGrid {
  std::int64_t steps_per_period = 0;
  double dt = 0.0;  // the step actually used, dt_eff

  static StepGrid for_period(double T, double dt_requested) {
    if (!(dt_requested > 0.0) || !(dt_requested <= T))
      throw std::invalid_argument("dt must be positive and no larger than the forcing period");
    if (!(T / dt_requested <= double(max_steps_per_period)))
      throw std::invalid_argument("dt must be at least the forcing period / 2^20 (" + std::to_string(T / double(max_steps_per_period)) +
                                  "): at most 2^20 steps a period");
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

namespace detail {
// a * b + c rounded once, as the source writes it (the build does not contract on its own).
inline double fused(double a, double b, double c) { return __builtin_fma(a, b, c); }

// Row i of a matrix times a vector given by its components v(j): the one inner product of the
// steppers (noise increments, linear steps), written for plain arrays so that lanes vectorise.
template <class M, class V>
double row_dot(const M& m, int i, V&& v) {
  double sum = 0.0;
  for (int j = 0; j < int(M::ColsAtCompileTime); ++j) sum += m(i, j) * v(j);
  return sum;
}

// The additive noise of a step, sigma sqrt(dt) G z: row i of it from normals z[0], z[stride], ...
template <class S>
struct Increment {
  Eigen::Matrix<double, S::dim, S::noise_dim> scale;
  Increment(const S& s, double dt, double sigma) : scale(sigma * std::sqrt(dt) * s.diffusion()) {
    if (!scale.template topRows<S::dof>().isZero(0.0))
      throw std::invalid_argument(std::string(S::kind) + ": noise must enter the velocities and auxiliary states only");
  }
  double operator()(int i, const double* z, int stride) const {
    return row_dot(scale, i, [&](int j) { return z[j * stride]; });
  }
};
}  // namespace detail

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

  EulerMaruyama(const S& s, double dt, double sigma) : s_(s), dt_(dt), noise_(s, dt, sigma) {}

  // The displacements move with the old velocities (their drift, by the System interface) and take
  // no noise; the rest take the drift and the noise.
  template <class Y>
  void step(const double* f_now, const double* /*f_next*/, Y& y, const double* z, int stride) const {
    double f[S::dim];
    s_.rates(f_now, y, f);
    for (int i = 0; i < S::dof; ++i) y[i] = detail::fused(f[i], dt_, y[i]);
    for (int i = S::dof; i < S::dim; ++i) y[i] += detail::fused(f[i], dt_, noise_(i, z, stride));
  }

  const S& system() const { return s_; }
  double dt() const { return dt_; }

 private:
  S s_;
  double dt_;
  detail::Increment<S> noise_;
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

  SemiImplicitEulerMaruyama(const S& s, double dt, double sigma) : s_(s), dt_(dt), noise_(s, dt, sigma) {}

  template <class Y>
  void step(const double* f_now, const double* /*f_next*/, Y& y, const double* z, int stride) const {
    double f[S::dim];
    s_.rates(f_now, y, f);
    for (int i = S::dof; i < S::dim; ++i) y[i] += detail::fused(f[i], dt_, noise_(i, z, stride));
    for (int i = 0; i < S::dof; ++i) y[i] = detail::fused(y[S::dof + i], dt_, y[i]);
  }

  const S& system() const { return s_; }
  double dt() const { return dt_; }

 private:
  S s_;
  double dt_;
  detail::Increment<S> noise_;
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
