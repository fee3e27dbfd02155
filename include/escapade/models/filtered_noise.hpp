#pragma once
// The Duffing oscillator driven by filtered noise instead of white noise: the paper's first item
// of future work (a motor delivers band-limited, correlated noise). The noise force is a state of
// the system, driven by white noise of intensity sigma:
//
//  * DuffingOU: an Ornstein-Uhlenbeck force z of correlation time tau_c,
//        x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + z,
//        tau_c z' = -z + sigma xi(t);
//    its correlation is <z(t) z(s)> = sigma^2 / (2 tau_c) exp(-|t - s| / tau_c), whose integral
//    over s is sigma^2: as tau_c -> 0 the force becomes the white noise sigma xi of Duffing.
//  * DuffingBandpass: a second-order band-pass force w (centre frequency omega_c, bandwidth b),
//        q'' + b q' + omega_c^2 q = b sigma xi(t),   w = q',
//    transfer function b s / (s^2 + b s + omega_c^2), of gain 1 at omega_c: its spectral density
//    there is white noise's, and as b -> infinity the force becomes sigma xi.
#include "escapade/models/duffing.hpp"

#include <array>
#include <stdexcept>
#include <cmath>
#include <vector>

namespace escapade {

struct DuffingOU : DuffingFamily<DuffingOU> {
  static constexpr const char* kind = "duffing_ou";
  static constexpr const char* equation =
      "x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + z, tau_c z' = -z + sigma xi(t)";
  static constexpr int dof = 1, dim = 3, noise_dim = 1, forcing_dim = 1;
  using State = Eigen::Matrix<double, dim, 1>;
  static constexpr std::array<const char*, dim> state_names{{"x", "v", "z"}};

  double tau_c = 1.0;  // correlation time of the noise force (model time units)

  static constexpr auto parameters = join(
      duffing_parameters<DuffingOU>(),
      std::array<Parameter<DuffingOU>, 1>{{{"tau_c", &DuffingOU::tau_c, "correlation time of the OU noise force", false}}});

  void validate() const {
    if (!(tau_c > 0.0)) throw std::invalid_argument("duffing_ou's tau_c must be positive (a correlation time)");
  }

  template <bool Cubic, class Y, class DY>
  void rates_of(const double* forcing_value, const Y& y, DY& dy) const {
    dy[0] = y[1];
    dy[1] = force<Cubic>(y[0], y[1], forcing_value[0]) + y[2];
    dy[2] = -y[2] / tau_c;
  }
  Eigen::Matrix3d jacobian(double /*t*/, const State& y) const {
    Eigen::Matrix3d j;
    j << 0.0, 1.0, 0.0, stiffness(y[0], y[1]), damping(y[0]), 1.0, 0.0, 0.0, -1.0 / tau_c;
    return j;
  }
  Eigen::Matrix<double, dim, 1> diffusion() const { return {0.0, 0.0, 1.0 / tau_c}; }
  // The damped linear oscillator driven by the OU force, which the splitting schemes solve exactly.
  Eigen::Matrix3d linear_part() const {
    Eigen::Matrix3d l;
    l << 0.0, 1.0, 0.0, -alpha, -eta, 1.0, 0.0, 0.0, -1.0 / tau_c;
    return l;
  }
  std::vector<State> orbit_guesses() const {
    std::vector<State> out;
    for (const Eigen::Vector2d& g : duffing_guesses()) out.emplace_back(g[0], g[1], 0.0);
    return out;
  }
};

struct DuffingBandpass : DuffingFamily<DuffingBandpass> {
  static constexpr const char* kind = "duffing_bandpass";
  static constexpr const char* equation =
      "x'' + (eta + delta x^2) x' + alpha x + beta x^3 + gamma x^5 = F cos(Omega t) + w, "
      "w = q', q'' + b q' + omega_c^2 q = b sigma xi(t)";
  static constexpr int dof = 1, dim = 4, noise_dim = 1, forcing_dim = 1;
  using State = Eigen::Matrix<double, dim, 1>;
  static constexpr std::array<const char*, dim> state_names{{"x", "v", "q", "w"}};

  double omega_c = 0.9;   // centre frequency of the filter (rad per model time unit)
  double bandwidth = 0.5; // b: the -3 dB bandwidth (rad per model time unit)

  static constexpr auto parameters =
      join(duffing_parameters<DuffingBandpass>(),
           std::array<Parameter<DuffingBandpass>, 2>{{
               {"omega_c", &DuffingBandpass::omega_c, "centre frequency of the band-pass noise", false},
               {"bandwidth", &DuffingBandpass::bandwidth, "bandwidth b of the band-pass noise", false},
           }});

  void validate() const {
    if (!(omega_c > 0.0)) throw std::invalid_argument("duffing_bandpass's omega_c must be positive (the filter's centre)");
    if (!(bandwidth > 0.0))
      throw std::invalid_argument("duffing_bandpass's bandwidth must be positive (at 0 the filter never forgets its start)");
  }

  template <bool Cubic, class Y, class DY>
  void rates_of(const double* forcing_value, const Y& y, DY& dy) const {
    dy[0] = y[1];
    dy[1] = force<Cubic>(y[0], y[1], forcing_value[0]) + y[3];
    dy[2] = y[3];
    dy[3] = -omega_c * omega_c * y[2] - bandwidth * y[3];
  }
  Eigen::Matrix4d jacobian(double /*t*/, const State& y) const {
    Eigen::Matrix4d j = Eigen::Matrix4d::Zero();
    j(0, 1) = 1.0;
    j(1, 0) = stiffness(y[0], y[1]);
    j(1, 1) = damping(y[0]);
    j(1, 3) = 1.0;
    j(2, 3) = 1.0;
    j(3, 2) = -omega_c * omega_c;
    j(3, 3) = -bandwidth;
    return j;
  }
  Eigen::Matrix<double, dim, 1> diffusion() const { return {0.0, 0.0, 0.0, bandwidth}; }
  // The damped linear oscillator driven by the linear filter, which the splitting schemes solve exactly.
  Eigen::Matrix4d linear_part() const {
    Eigen::Matrix4d l = Eigen::Matrix4d::Zero();
    l(0, 1) = 1.0;
    l(1, 0) = -alpha;
    l(1, 1) = -eta;
    l(1, 3) = 1.0;
    l(2, 3) = 1.0;
    l(3, 2) = -omega_c * omega_c;
    l(3, 3) = -bandwidth;
    return l;
  }
  std::vector<State> orbit_guesses() const {
    std::vector<State> out;
    for (const Eigen::Vector2d& g : duffing_guesses()) out.emplace_back(g[0], g[1], 0.0, 0.0);
    return out;
  }
};

}  // namespace escapade
