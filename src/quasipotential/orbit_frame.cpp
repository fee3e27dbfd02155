// The periodic Lyapunov solution along the start orbit that launches method 1.
#include "escapade/core/ode/rk4.hpp"
#include "escapade/quasipotential/quasipotential.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace escapade {

namespace {

// The orbit with Phi (Phi' = A Phi) and Sigma (Sigma' = A Sigma + Sigma A^T + Q), as one RK4 state.
struct Frame {
  Vector2 y;
  Matrix2 phi, sigma;
  friend Frame operator+(const Frame& a, const Frame& b) { return {a.y + b.y, a.phi + b.phi, a.sigma + b.sigma}; }
  friend Frame operator*(double c, const Frame& a) { return {c * a.y, c * a.phi, c * a.sigma}; }
};

Frame integrate_frame(const NoisySystem& s, const Frame& f, double t0, double h, int n) {
  const Matrix2 q = s.noise.asDiagonal();
  auto rates = [&](double t, const Frame& g) {
    const Matrix2 a = s.jacobian(t, g.y);
    return Frame{s.drift(t, g.y), a * g.phi, a * g.sigma + g.sigma * a.transpose() + q};
  };
  return rk4_steps(rates, t0, f, h, n);
}

}  // namespace

OrbitFrame orbit_frame(const NoisySystem& s, const Vector2& phase0_point, double t, int steps_per_period) {
  if (!(t >= 0.0 && t < s.period)) throw std::invalid_argument("orbit_frame needs 0 <= t < period");
  if (steps_per_period < 1) throw std::invalid_argument("steps_per_period must be positive");
  const double h = s.period / steps_per_period;
  const Frame one = integrate_frame(s, Frame{phase0_point, Matrix2::Identity(), Matrix2::Zero()}, 0.0, h,
                                    steps_per_period);
  // Sigma0 = M Sigma0 M^T + W as (I - M (x) M) vec(Sigma0) = vec(W); the start orbit is stable,
  // so no product of two multipliers is 1 and the system is regular.
  const Matrix2& m = one.phi;
  Eigen::Matrix4d k;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) k(2 * i + j, 2 * a + b) = double(i == a && j == b) - m(i, a) * m(j, b);
  const Eigen::Vector4d w(one.sigma(0, 0), one.sigma(0, 1), one.sigma(1, 0), one.sigma(1, 1));
  const Eigen::Vector4d s0 = k.fullPivLu().solve(w);
  Matrix2 sigma0;
  sigma0 << s0[0], 0.5 * (s0[1] + s0[2]), 0.5 * (s0[1] + s0[2]), s0[3];
  if (!(sigma0.determinant() > 0.0 && sigma0(0, 0) > 0.0))
    throw std::invalid_argument("the start orbit's periodic Lyapunov solution is not positive definite: is the orbit stable?");
  const int n = int(std::ceil(t / h - 1e-9));
  const Frame f = n == 0 ? Frame{phase0_point, Matrix2::Identity(), sigma0}
                         : integrate_frame(s, Frame{phase0_point, Matrix2::Identity(), sigma0}, 0.0, t / n, n);
  OrbitFrame out;
  out.t = t;
  out.point = f.y;
  out.sigma = 0.5 * (f.sigma + f.sigma.transpose());
  return out;
}

}  // namespace escapade
