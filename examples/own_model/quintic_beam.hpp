#pragma once
// A model of one's own, compiled (docs/howto/new_model.md): a beam with quintic stiffness and
// nonlinear (van der Pol type) damping,
//
//     x'' + eta x' + mu x^2 x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + sigma xi(t).
//
// examples/own_model/build.sh builds escapade's commands for it alone (--system quintic-beam).
#include "escapade/core/system.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace escapade {

struct QuinticBeam {
  static constexpr const char* kind = "quintic-beam";
  static constexpr const char* equation =
      "x'' + eta x' + mu x^2 x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + sigma xi(t)";
  static constexpr int dof = 1, dim = 2, noise_dim = 1, forcing_dim = 1;
  using State = Eigen::Matrix<double, dim, 1>;
  static constexpr std::array<const char*, dim> state_names{{"x", "v"}};

  // The paper's beam with a stiffening quintic term (one well: gamma > beta^2 / 4 alpha) and a little
  // nonlinear damping.
  double eta = 0.009, mu = 0.002, alpha = 1.0, beta = -0.48, gamma = 0.1, F = 0.007, Omega = 0.9;

  static constexpr std::array<Parameter<QuinticBeam>, 7> parameters{{
      {"eta", &QuinticBeam::eta, "linear damping"},
      {"mu", &QuinticBeam::mu, "nonlinear damping (of x^2 x')"},
      {"alpha", &QuinticBeam::alpha, "linear stiffness"},
      {"beta", &QuinticBeam::beta, "cubic stiffness"},
      {"gamma", &QuinticBeam::gamma, "quintic stiffness"},
      {"F", &QuinticBeam::F, "forcing amplitude"},
      {"Omega", &QuinticBeam::Omega, "forcing frequency"},
  }};

  void forcing(double theta, double* out) const { out[0] = F * std::cos(theta); }
  template <class Y, class DY>
  void rates(const double* f, const Y& y, DY& dy) const {
    const double x = y[0], v = y[1], x2 = x * x;
    dy[0] = v;
    dy[1] = f[0] - eta * v - mu * x2 * v - x * (alpha + x2 * (beta + gamma * x2));
  }
  Eigen::Matrix2d jacobian(double /*t*/, const State& y) const {
    const double x = y[0], v = y[1], x2 = x * x;
    Eigen::Matrix2d j;
    j << 0.0, 1.0, -2.0 * mu * x * v - alpha - 3.0 * beta * x2 - 5.0 * gamma * x2 * x2, -eta - mu * x2;
    return j;
  }
  Eigen::Matrix<double, 2, 1> diffusion() const { return {0.0, 1.0}; }
  Eigen::Matrix2d linear_part() const {
    Eigen::Matrix2d l;
    l << 0.0, 1.0, -alpha, -eta;
    return l;
  }
  // Phase-0 points of linear responses x = A cos(Omega t - phi), amplitudes 0.1 to 3.
  std::vector<State> orbit_guesses() const {
    const double k = alpha - Omega * Omega, d = eta * Omega, det = k * k + d * d;
    std::vector<State> guesses;
    for (int i = 1; i <= 30; ++i) {
      const double a = 0.1 * i, scale = a * std::sqrt(det) / std::max(F, 1e-12);
      guesses.emplace_back(scale * F * k / det, scale * F * d / det * Omega);
    }
    return guesses;
  }
  std::array<double, 2> response_range() const { return {0.5, 2.0}; }
};

}  // namespace escapade
