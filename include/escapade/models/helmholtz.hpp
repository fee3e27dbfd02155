#pragma once
// The Helmholtz oscillator, Thompson's "escape equation" for a ship rolling to capsize or a
// structure buckling: x'' + eta x' + alpha x + kappa x^2 = F cos(Omega t) + sigma xi(t). Its cubic
// potential V = alpha x^2 / 2 + kappa x^3 / 3 has one well and a hilltop at x = -alpha / kappa, past
// which the motion runs away; near resonance the well holds a low- and a high-amplitude periodic
// response, between which noise moves it. README's worked example of adding a model: this header
// and one line in registry.hpp.
#include "escapade/core/system.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <cmath>
#include <limits>
#include <vector>

namespace escapade {

struct Helmholtz {
  static constexpr const char* kind = "helmholtz";
  static constexpr const char* equation = "x'' + eta x' + alpha x + kappa x^2 = F cos(Omega t) + sigma xi(t)";
  static constexpr int dof = 1, dim = 2, noise_dim = 1, forcing_dim = 1;
  using State = Eigen::Matrix<double, dim, 1>;
  static constexpr std::array<const char*, dim> state_names{{"x", "v"}};

  double eta = 0.1, alpha = 1.0, kappa = -1.0, F = 0.045, Omega = 0.885;  // inside the bistable range

  static constexpr std::array<Parameter<Helmholtz>, 5> parameters{{
      {"eta", &Helmholtz::eta, "linear damping"},
      {"alpha", &Helmholtz::alpha, "linear stiffness"},
      {"kappa", &Helmholtz::kappa, "quadratic stiffness (the well's asymmetry)"},
      {"F", &Helmholtz::F, "forcing amplitude"},
      {"Omega", &Helmholtz::Omega, "forcing frequency"},
  }};

  void validate() const {
    if (!(alpha > 0.0))
      throw std::invalid_argument("helmholtz's alpha must be positive: the well the orbits are sought in is at x = 0 "
                                  "(alpha < 0 is the same escape with the well at x = -alpha/kappa: shift x)");
  }

  void forcing(double theta, double* out) const { out[0] = F * std::cos(theta); }
  template <class Y, class DY>
  void rates(const double* f, const Y& y, DY& dy) const {
    dy[0] = y[1];
    dy[1] = f[0] - eta * y[1] - alpha * y[0] - kappa * y[0] * y[0];
  }
  Eigen::Matrix2d jacobian(double /*t*/, const State& y) const {
    Eigen::Matrix2d j;
    j << 0.0, 1.0, -alpha - 2.0 * kappa * y[0], -eta;
    return j;
  }
  Eigen::Matrix<double, 2, 1> diffusion() const { return {0.0, 1.0}; }
  Eigen::Matrix2d linear_part() const {
    Eigen::Matrix2d l;
    l << 0.0, 1.0, -alpha, -eta;
    return l;
  }
  // The hilltop: past it the motion runs away.
  double barrier() const {
    return kappa != 0.0 && alpha > 0.0 ? std::fabs(alpha / kappa) : std::numeric_limits<double>::infinity();
  }
  // Phase-0 points of linear responses x = A cos(Omega t - phi) of amplitudes up to the hilltop.
  std::vector<State> orbit_guesses() const {
    const double k = alpha - Omega * Omega, d = eta * Omega, det = k * k + d * d;
    std::vector<State> guesses;
    const double top = std::isfinite(barrier()) ? barrier() : 1.0;
    for (int i = 1; i <= 30; ++i) {
      const double scale = top * i / 31.0 / std::max(F / std::sqrt(det), 1e-12);
      guesses.emplace_back(scale * F * k / det, scale * F * d / det * Omega);
    }
    return guesses;
  }
  // The response's folds lie below the linear resonance (the well softens): from half of it to 10%
  // past the higher of it and Omega.
  std::array<double, 2> response_range() const {
    const double w = std::sqrt(std::max(alpha, 1e-12));
    return {0.5 * std::min(w, Omega), 1.1 * std::max(w, Omega)};
  }
};

}  // namespace escapade
