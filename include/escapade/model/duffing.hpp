#pragma once
// The paper's model, x'' + eta x' + alpha x + beta x^3 = F cos(Omega t) + sigma xi(t), noise in the
// velocity equation only. A model is a small value type; the steppers, the orbit finder and the
// escape detector are templates over any type with these members.
#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace escapade {

inline constexpr double pi = 3.14159265358979323846;
using State = Eigen::Vector2d;     // (x, v)
using Matrix2 = Eigen::Matrix2d;

struct Duffing {
  double eta = 0.009;   // damping
  double alpha = 1.0;   // linear stiffness
  double beta = -0.48;  // cubic stiffness (negative: softening)
  double F = 0.007;     // forcing amplitude
  double Omega = 0.9;   // forcing frequency (f = Omega f_n)

  double period() const { return 2.0 * pi / Omega; }
  double forcing(double t) const { return F * std::cos(Omega * t); }
  // The acceleration given the forcing value at that instant: the Monte Carlo stepper tabulates
  // the forcing once per step of a period and calls this in its inner loop.
  double acceleration(double x, double v, double forcing_value) const {
    return forcing_value - eta * v - alpha * x - beta * x * x * x;
  }
  State drift(double t, const State& y) const { return {y[1], acceleration(y[0], y[1], forcing(t))}; }
  Matrix2 jacobian(double /*t*/, const State& y) const {
    Matrix2 j;
    j << 0.0, 1.0, -alpha - 3.0 * beta * y[0] * y[0], -eta;
    return j;
  }
  // Trace of the Jacobian, constant here: det(monodromy) = exp(trace * T) by Liouville.
  double divergence() const { return -eta; }
  // |x| of the softening potential's barrier, beyond which trajectories run away (inf if none).
  double barrier() const {
    return (beta < 0.0 && alpha > 0.0) ? std::sqrt(alpha / -beta) : std::numeric_limits<double>::infinity();
  }
};

}  // namespace escapade
