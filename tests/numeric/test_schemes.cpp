// The SDE schemes against exact results: the stationary covariance of the damped linear
// oscillator (which the splitting reproduces at any step), the weak order by halving the step on
// the forced linear oscillator (whose moments each scheme propagates exactly as an affine map),
// and the deterministic limit's period-1 orbit against the continuation, to the scheme's order.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/core/sde/lane_block.hpp"
#include "escapade/core/sde/schemes.hpp"
#include "escapade/models/duffing.hpp"
#include "escapade/models/filtered_noise.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <string>
#include <vector>

using namespace escapade;

namespace {

constexpr int lanes = noise_lanes;

Duffing linear(double eta, double F) {
  Duffing m;
  m.eta = eta;
  m.alpha = 1.0;
  m.beta = 0.0;
  m.F = F;
  m.Omega = 0.9;
  return m;
}

// The second moments of x and v, sampled from lockstep lanes every `every` steps after a
// burn-in, with standard errors of independent samples.
struct Moments {
  double xx, vv, xv, se_xx, se_vv, se_xv;
};
template <class Scheme>
Moments stationary_moments(const Duffing& m, std::int64_t steps_per_period, double sigma, int blocks, std::int64_t burn_in,
                           std::int64_t every, int samples) {
  const StepGrid grid{steps_per_period, period(m) / double(steps_per_period)};
  const LaneStepper<Scheme> stepper(m, grid, sigma);
  double s[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
  long n = 0;
  for (int b = 0; b < blocks; ++b) {
    LaneBlock<LaneStepper<Scheme>, lanes> block(stepper, 17);
    for (int l = 0; l < lanes; ++l) block.start(l, std::uint32_t(b * lanes + l), Duffing::State::Zero());
    block.advance(burn_in);
    for (int k = 0; k < samples; ++k) {
      block.advance(every);
      for (int l = 0; l < lanes; ++l) {
        const double x = block.X[0][l], v = block.X[1][l];
        const double q[3] = {x * x, v * v, x * v};
        for (int i = 0; i < 3; ++i) {
          s[i] += q[i];
          s2[i] += q[i] * q[i];
        }
        ++n;
      }
    }
  }
  double mean[3], se[3];
  for (int i = 0; i < 3; ++i) {
    mean[i] = s[i] / double(n);
    se[i] = std::sqrt((s2[i] / double(n) - mean[i] * mean[i]) / double(n));
  }
  return {mean[0], mean[1], mean[2], se[0], se[1], se[2]};
}

}  // namespace

TEST_CASE("ou-strang reproduces the damped linear oscillator's stationary covariance at dt = T/16", "[schemes]") {
  // dX = L X dt + sigma (0, 1) dW: var x = sigma^2 / (2 eta alpha), var v = sigma^2 / (2 eta), cov 0.
  // eta = 0.2 relaxes in 2/eta = 10 time units (1.4 periods); samples two periods apart are
  // nearly independent (correlation exp(-eta * 14) = 0.06 of x^2), so the standard errors hold.
  const Duffing m = linear(0.2, 0.0);
  const double sigma = 0.1, var_x = sigma * sigma / (2 * 0.2), var_v = var_x;
  const Moments exact = stationary_moments<OuStrang<Duffing>>(m, 16, sigma, 8, 16 * 20, 32, 500);
  CHECK(std::fabs(exact.xx - var_x) < 4 * exact.se_xx);
  CHECK(std::fabs(exact.vv - var_v) < 4 * exact.se_vv);
  CHECK(std::fabs(exact.xv) < 4 * exact.se_xv);
  // The test tells a scheme that is not exact apart. Explicit Euler-Maruyama is unstable at that
  // step (it multiplies the energy by about 1 + (omega dt)^2 a step); at 256 steps per period it
  // runs, with an anti-damping of about omega^2 dt / 2 = 0.012 against eta = 0.2: a 6% excess
  // in var x, ten standard errors.
  const Moments em = stationary_moments<EulerMaruyama<Duffing>>(m, 256, sigma, 8, 256 * 20, 512, 500);
  CHECK(std::fabs(em.xx - var_x) > 5 * em.se_xx);
}

namespace {

// The mean and covariance after `periods` periods from x0 (deterministic), propagated exactly
// through the scheme's own affine step: mean' = step(mean, z = 0), Sigma' = A Sigma A^T + B B^T,
// with A and B read off the implementation's step.
template <class Scheme>
std::pair<Eigen::Vector2d, Eigen::Matrix2d> scheme_moments(const Duffing& m, int steps_per_period, double sigma,
                                                          const Eigen::Vector2d& x0, int periods) {
  const double dt = period(m) / steps_per_period;
  const Scheme scheme(m, dt, sigma);
  constexpr int nz = Scheme::normals_per_step;
  const double zero_z[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  const double f0 = 0.0;  // the homogeneous part: A and B do not depend on the forcing
  auto apply = [&](const double* fa, const double* fb, Eigen::Vector2d y, const double* z) {
    double w[2] = {y[0], y[1]};
    scheme.step(fa, fb, w, z, 1);
    return Eigen::Vector2d(w[0], w[1]);
  };
  Eigen::Matrix2d a;
  for (int j = 0; j < 2; ++j) a.col(j) = apply(&f0, &f0, Eigen::Vector2d::Unit(j), zero_z);
  Eigen::Matrix<double, 2, nz> b;
  for (int j = 0; j < nz; ++j) {
    double z[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    z[j] = 1.0;
    b.col(j) = apply(&f0, &f0, Eigen::Vector2d::Zero(), z);
  }
  Eigen::Vector2d mean = x0;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (int k = 0; k < periods * steps_per_period; ++k) {
    double fa, fb;
    m.forcing(m.Omega * (k * dt), &fa);
    m.forcing(m.Omega * ((k + 1) * dt), &fb);
    mean = apply(&fa, &fb, mean, zero_z);
    cov = a * cov * a.transpose() + b * b.transpose();
  }
  return {mean, cov};
}

// The exact moments: the mean by RK4 at 4096 steps per period (error far below the schemes'),
// the covariance by Van Loan's exponential over the whole time.
std::pair<Eigen::Vector2d, Eigen::Matrix2d> exact_moments(const Duffing& m, double sigma, const Eigen::Vector2d& x0,
                                                         int periods) {
  const Eigen::Vector2d mean = flow(m, x0, 0.0, periods, 4096);
  const LinearStep<2> s = exact_linear_step<2, 1>(m.linear_part(), m.diffusion(), periods * period(m));
  return {mean, sigma * sigma * s.Q};
}

template <class Scheme>
double weak_error(const Duffing& m, int steps, double sigma, const Eigen::Vector2d& x0, int periods) {
  const auto [mean, cov] = scheme_moments<Scheme>(m, steps, sigma, x0, periods);
  const auto [em, ec] = exact_moments(m, sigma, x0, periods);
  // E[x^2] and E[v^2]: the observables' weak error.
  return std::fabs(cov(0, 0) + mean[0] * mean[0] - ec(0, 0) - em[0] * em[0]) +
         std::fabs(cov(1, 1) + mean[1] * mean[1] - ec(1, 1) - em[1] * em[1]);
}

// From `steps` per period: explicit Euler's leading term dominates only where its anti-damping,
// omega^2 dt, is well below eta.
template <class Scheme>
void check_weak_order(double order, int steps) {
  const Duffing m = linear(0.05, 0.3);
  const Eigen::Vector2d x0(0.5, -0.2);
  const double sigma = 0.3;
  const double e1 = weak_error<Scheme>(m, steps, sigma, x0, 2), e2 = weak_error<Scheme>(m, 2 * steps, sigma, x0, 2),
               e3 = weak_error<Scheme>(m, 4 * steps, sigma, x0, 2);
  INFO(Scheme::name << ": errors " << e1 << ", " << e2 << ", " << e3);
  // Halving the step divides the error by 2^order (the leading term dominates at these steps).
  CHECK(std::log2(e1 / e2) == Approx(order).margin(0.15));
  CHECK(std::log2(e2 / e3) == Approx(order).margin(0.1));
  CHECK(Scheme::weak_order == order);
}

}  // namespace

TEST_CASE("weak order by halving the step: E[x^2] and E[v^2] of the forced linear oscillator", "[schemes]") {
  check_weak_order<EulerMaruyama<Duffing>>(1.0, 1024);
  check_weak_order<SemiImplicitEulerMaruyama<Duffing>>(1.0, 64);
  check_weak_order<OuStrang<Duffing>>(2.0, 64);
  check_weak_order<Baoab<Duffing>>(2.0, 64);
}

namespace {

// The fixed point of the scheme's noise-free period map near y, by Newton with a central
// difference Jacobian.
template <class Scheme>
Eigen::Vector2d scheme_orbit(const Duffing& m, int steps, Eigen::Vector2d y) {
  const double dt = period(m) / steps;
  const Scheme scheme(m, dt, 0.0);
  const double z[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  auto map = [&](const Eigen::Vector2d& y0) {
    double w[2] = {y0[0], y0[1]};
    for (int k = 0; k < steps; ++k) {
      double fa, fb;
      m.forcing(m.Omega * (k * dt), &fa);
      m.forcing(m.Omega * ((k + 1) * dt), &fb);
      scheme.step(&fa, &fb, w, z, 1);
    }
    return Eigen::Vector2d(w[0], w[1]);
  };
  for (int it = 0; it < 30; ++it) {
    const Eigen::Vector2d g = map(y) - y;
    Eigen::Matrix2d j;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector2d e = 1e-7 * Eigen::Vector2d::Unit(c);
      j.col(c) = (map(y + e) - map(y - e)) / 2e-7 - Eigen::Vector2d::Unit(c);
    }
    const Eigen::Vector2d dy = j.fullPivLu().solve(-g);
    y += dy;
    if (dy.norm() < 1e-14) break;
  }
  return y;
}

// From `steps` per period (first-order schemes need more: at 128 steps explicit Euler's
// anti-damping, omega^2 dt, is six times eta, and its orbit sits far from the flow's).
template <class Scheme>
void check_orbit_order(const PeriodicOrbit<Duffing>& orbit, const Duffing& m, double order, int steps) {
  const double e1 = (scheme_orbit<Scheme>(m, steps, orbit.y0) - orbit.y0).norm();
  const double e2 = (scheme_orbit<Scheme>(m, 2 * steps, orbit.y0) - orbit.y0).norm();
  const double e3 = (scheme_orbit<Scheme>(m, 4 * steps, orbit.y0) - orbit.y0).norm();
  INFO(Scheme::name << ": orbit errors " << e1 << ", " << e2 << ", " << e3);
  CHECK(std::log2(e1 / e2) == Approx(order).margin(0.2));
  CHECK(std::log2(e2 / e3) == Approx(order).margin(0.15));
}

}  // namespace

TEST_CASE("the deterministic limit: each scheme's period-1 orbits converge to the continued ones at its order",
          "[schemes]") {
  const Duffing m;  // the paper's model at Omega = 0.9
  const auto a = bistable_attractors(continued_orbits(m));
  REQUIRE(a);
  for (const PeriodicOrbit<Duffing>* o : {&a->high, &a->low}) {
    check_orbit_order<EulerMaruyama<Duffing>>(*o, m, 1.0, 2048);
    check_orbit_order<SemiImplicitEulerMaruyama<Duffing>>(*o, m, 1.0, 1024);
    check_orbit_order<OuStrang<Duffing>>(*o, m, 2.0, 128);
    check_orbit_order<Baoab<Duffing>>(*o, m, 2.0, 128);
  }
}

TEST_CASE("the splittings refuse systems without the structure they need", "[schemes]") {
  CHECK_THROWS_WITH(Baoab<DuffingOU>(DuffingOU{}, 0.01, 0.001),
                    Catch::Contains("auxiliary states"));
  CHECK_NOTHROW(OuStrang<DuffingOU>(DuffingOU{}, 0.01, 0.001));
}
