#pragma once
// The Duffing family: x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + sigma xi(t),
// noise in the velocity equation only. The paper's softening beam is the default (delta = gamma = 0);
// any signs of alpha and beta give the hardening beam (beta > 0) and the double well (alpha < 0 <
// beta); gamma is a quintic stiffness, delta a nonlinear (van der Pol type) damping.
//
// DuffingTerms holds the oscillator's parameters and force law, shared by every model built on it
// (the filtered-noise models add their noise state to it); Duffing is the white-noise system.
#include "escapade/core/system.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace escapade {

struct DuffingTerms {
  double eta = 0.009;   // linear damping
  double alpha = 1.0;   // linear stiffness
  double beta = -0.48;  // cubic stiffness (negative: softening)
  double F = 0.007;     // forcing amplitude
  double Omega = 0.9;   // forcing frequency (f = Omega f_n)
  double gamma = 0.0;   // quintic stiffness
  double delta = 0.0;   // nonlinear damping: the damping force is (eta + delta x^2) x'

  // The restoring and damping forces with the forcing value given: the one force law of the
  // family, written out for the cubic oscillator (delta = gamma = 0) alone too, which the lanes
  // step at half the cost (see DuffingLanes).
  template <bool Cubic>
  double force(double x, double v, double forcing_value) const {
    if constexpr (Cubic) {  // the lanes' hot path, its multiply-adds fused: f - eta v - alpha x - beta x^3
      return __builtin_fma(-(beta * x * x), x, __builtin_fma(-alpha, x, __builtin_fma(-eta, v, forcing_value)));
    } else {
      return forcing_value - (eta + delta * x * x) * v - alpha * x - beta * x * x * x - gamma * x * x * x * x * x;
    }
  }
  double acceleration(double x, double v, double forcing_value) const {
    return cubic() ? force<true>(x, v, forcing_value) : force<false>(x, v, forcing_value);
  }
  // d acceleration / dx and d acceleration / dv.
  double stiffness(double x, double v) const {
    return -alpha - 3.0 * beta * x * x - 5.0 * gamma * x * x * x * x - 2.0 * delta * x * v;
  }
  double damping(double x) const { return -(eta + delta * x * x); }
  bool cubic() const { return gamma == 0.0 && delta == 0.0; }

  // |x| of the potential's outermost maximum, beyond which trajectories run away (inf if the
  // potential rises at infinity).
  double barrier() const {
    const bool falls = gamma < 0.0 || (gamma == 0.0 && (beta < 0.0 || (beta == 0.0 && alpha < 0.0)));
    if (!falls) return std::numeric_limits<double>::infinity();
    double s = -1.0;  // the largest positive root of V'(x)/x = alpha + beta s + gamma s^2, s = x^2
    if (gamma == 0.0) {
      if (beta != 0.0) s = -alpha / beta;
    } else {
      const double d = beta * beta - 4.0 * gamma * alpha;
      if (d >= 0.0)
        for (double r : {(-beta + std::sqrt(d)) / (2.0 * gamma), (-beta - std::sqrt(d)) / (2.0 * gamma)}) s = std::max(s, r);
    }
    return s > 0.0 ? std::sqrt(s) : 0.0;
  }
  // The stable equilibria's positions x >= 0 (the bottom of each well) and the linear resonance
  // there, sqrt(V''): 0 and sqrt(alpha) for alpha > 0, the wells' bottoms for a double well.
  std::vector<double> wells() const {
    if (alpha > 0.0) return {0.0};
    std::vector<double> out;
    const double d = beta * beta - 4.0 * gamma * alpha;
    const std::vector<double> roots = gamma == 0.0 ? std::vector<double>{beta != 0.0 ? -alpha / beta : -1.0}
                                                   : (d < 0.0 ? std::vector<double>{}
                                                              : std::vector<double>{(-beta + std::sqrt(d)) / (2.0 * gamma),
                                                                                    (-beta - std::sqrt(d)) / (2.0 * gamma)});
    for (double s : roots)
      if (s > 0.0 && alpha + 3.0 * beta * s + 5.0 * gamma * s * s > 0.0) out.push_back(std::sqrt(s));
    return out;
  }
  double resonance() const {
    const std::vector<double> w = wells();
    if (w.empty()) return 1.0;
    const double s = w.front() * w.front();
    return std::sqrt(std::max(alpha + 3.0 * beta * s + 5.0 * gamma * s * s, 1e-12));
  }

  // Single-term harmonic balance x = a cos(Omega t) + b sin(Omega t) of amplitude A: the section
  // point of that guess, with kappa = alpha - Omega^2 + 3/4 beta A^2 + 5/8 gamma A^4 and the
  // damping (eta + delta A^2 / 4) Omega solving kappa a + d b = F, -d a + kappa b = 0.
  Eigen::Vector2d harmonic_balance_point(double A) const {
    const double kappa = alpha - Omega * Omega + 0.75 * beta * A * A + 0.625 * gamma * A * A * A * A;
    const double d = (eta + 0.25 * delta * A * A) * Omega;
    const double det = kappa * kappa + d * d;
    const double a = F * kappa / det, b = F * d / det;
    return {a, b * Omega};
  }
  // The harmonic-balance amplitudes at Omega: for the cubic, the real positive roots s = A^2 of
  // (3/4 beta)^2 s^3 + 2 (alpha - Omega^2)(3/4 beta) s^2 + ((alpha - Omega^2)^2 + (eta Omega)^2) s - F^2;
  // with quintic or nonlinear damping terms, the sign changes of the amplitude equation on a scan.
  std::vector<double> harmonic_balance_amplitudes() const {
    const double k = alpha - Omega * Omega, c = 0.75 * beta;
    std::vector<double> amplitudes;
    if (cubic()) {
      if (c == 0.0) {
        amplitudes.push_back(F / std::sqrt(k * k + eta * eta * Omega * Omega));
        return amplitudes;
      }
      const double a2 = 2 * k * c / (c * c), a1 = (k * k + eta * eta * Omega * Omega) / (c * c), a0 = -F * F / (c * c);
      Eigen::Matrix3d companion;
      companion << 0, 0, -a0, 1, 0, -a1, 0, 1, -a2;
      const Eigen::Vector3cd roots = Eigen::EigenSolver<Eigen::Matrix3d>(companion, false).eigenvalues();
      for (int i = 0; i < 3; ++i)
        if (std::abs(roots[i].imag()) < 1e-9 * std::abs(roots[i]) && roots[i].real() > 0.0)
          amplitudes.push_back(std::sqrt(roots[i].real()));
      std::sort(amplitudes.begin(), amplitudes.end());
      return amplitudes;
    }
    auto g = [&](double A) {
      const double kappa = k + c * A * A + 0.625 * gamma * A * A * A * A, d = (eta + 0.25 * delta * A * A) * Omega;
      return (kappa * kappa + d * d) * A * A - F * F;
    };
    const double top = std::isfinite(barrier()) ? barrier() : 4.0 * std::max(1.0, amplitude_scale());
    const int n = 4000;
    double lo = 0.0, glo = g(lo);
    for (int i = 1; i <= n; ++i) {
      const double hi = top * i / n, ghi = g(hi);
      if ((glo < 0.0) != (ghi < 0.0)) {
        double a = lo, b = hi;
        for (int it = 0; it < 100; ++it) {
          const double m = 0.5 * (a + b);
          ((g(m) < 0.0) == (glo < 0.0) ? a : b) = m;
        }
        amplitudes.push_back(0.5 * (a + b));
      }
      lo = hi;
      glo = ghi;
    }
    return amplitudes;
  }
  // A scale of the response's amplitude: the static and the nonlinear scales of the forcing.
  double amplitude_scale() const {
    return std::max({F / std::max(std::fabs(alpha), 1e-12), beta != 0.0 ? std::cbrt(F / std::fabs(beta)) : 0.0,
                     gamma != 0.0 ? std::pow(F / std::fabs(gamma), 0.2) : 0.0});
  }

  // Phase-0 points to shoot the period-1 orbits from: the harmonic-balance roots, then a scan of
  // amplitudes up to the barrier (harmonic balance misplaces a strongly nonlinear branch, and may
  // miss one near a fold), and the wells' bottoms of a double well.
  std::vector<Eigen::Vector2d> duffing_guesses() const {
    std::vector<Eigen::Vector2d> guesses;
    for (double A : harmonic_balance_amplitudes()) guesses.push_back(harmonic_balance_point(A));
    const bool runaway = std::isfinite(barrier());
    const double top = runaway ? barrier() : 2.0 * std::max(1.0, amplitude_scale());
    for (int i = 1; i <= 30; ++i) guesses.push_back(harmonic_balance_point(top * i / 31.0));
    for (double w : wells())
      if (w > 0.0) {
        guesses.emplace_back(w, 0.0);
        guesses.emplace_back(-w, 0.0);
      }
    return guesses;
  }

  // An Omega range that holds the response's folds: from a quarter below the lower of Omega and
  // the linear resonance to 10% past the highest of Omega, the resonance and (cubic) the
  // harmonic-balance folds or (otherwise) the backbone at the resonant amplitude.
  std::array<double, 2> response_range() const;
};

// The oscillator's parameters, for any model built on DuffingTerms.
template <class S>
constexpr std::array<Parameter<S>, 7> duffing_parameters() {
  return {{
      {"eta", &S::eta, "linear damping"},
      {"alpha", &S::alpha, "linear stiffness (negative: double well)"},
      {"beta", &S::beta, "cubic stiffness (negative: softening)"},
      {"F", &S::F, "forcing amplitude"},
      {"Omega", &S::Omega, "forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)"},
      {"gamma", &S::gamma, "quintic stiffness"},
      {"delta", &S::delta, "nonlinear damping: the damping force is (eta + delta x^2) x'"},
  }};
}

// The lane fast path of a model of the family: the model with its force law fixed at compile
// time to the cubic one or the full one, so that the lockstep lanes vectorise without a branch.
template <class Model, bool Cubic>
struct DuffingLanes : Model {
  explicit DuffingLanes(const Model& m) : Model(m) {}
  template <class Y, class DY>
  void rates(const double* forcing_value, const Y& y, DY& dy) const {
    this->template rates_of<Cubic>(forcing_value, y, dy);
  }
};

template <class Model, class Fn>
void duffing_lanes(const Model& m, Fn&& f) {
  if (m.cubic()) {
    f(DuffingLanes<Model, true>(m));
  } else {
    f(DuffingLanes<Model, false>(m));
  }
}

// What every model of the family shares: the forcing F cos(theta), the choice of the cubic or
// the full force law by the parameters, and the lane fast path. Derived writes rates_of<Cubic>,
// its state equations.
template <class Derived>
struct DuffingFamily : DuffingTerms {
  void forcing(double theta, double* out) const { out[0] = F * std::cos(theta); }
  template <class Y, class DY>
  void rates(const double* forcing_value, const Y& y, DY& dy) const {
    const Derived& d = static_cast<const Derived&>(*this);
    if (cubic()) {
      d.template rates_of<true>(forcing_value, y, dy);
    } else {
      d.template rates_of<false>(forcing_value, y, dy);
    }
  }
  template <class Fn>
  void with_lanes(Fn&& f) const {
    duffing_lanes(static_cast<const Derived&>(*this), f);
  }
};

// The paper's model with white noise: state (x, v), dv gets sigma dW.
struct Duffing : DuffingFamily<Duffing> {
  static constexpr const char* kind = "duffing";
  static constexpr const char* equation =
      "x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + sigma xi(t)";
  static constexpr int dof = 1, dim = 2, noise_dim = 1, forcing_dim = 1;
  using State = Eigen::Matrix<double, dim, 1>;
  static constexpr std::array<const char*, dim> state_names{{"x", "v"}};
  static constexpr auto parameters = duffing_parameters<Duffing>();

  template <bool Cubic, class Y, class DY>
  void rates_of(const double* forcing_value, const Y& y, DY& dy) const {
    dy[0] = y[1];
    dy[1] = force<Cubic>(y[0], y[1], forcing_value[0]);
  }
  Eigen::Matrix2d jacobian(double /*t*/, const State& y) const {
    Eigen::Matrix2d j;
    j << 0.0, 1.0, stiffness(y[0], y[1]), damping(y[0]);
    return j;
  }
  Eigen::Matrix<double, 2, 1> diffusion() const { return {0.0, 1.0}; }
  // The damped linear oscillator, which the splitting schemes solve exactly.
  Eigen::Matrix2d linear_part() const {
    Eigen::Matrix2d l;
    l << 0.0, 1.0, -alpha, -eta;
    return l;
  }
  std::vector<State> orbit_guesses() const { return duffing_guesses(); }
};

}  // namespace escapade

// DuffingTerms::response_range is defined there, after the harmonic-balance folds it uses.
#include "escapade/models/duffing_analytic.hpp"
