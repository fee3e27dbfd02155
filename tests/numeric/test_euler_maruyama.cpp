// Euler-Maruyama against exact results: the Ornstein-Uhlenbeck process (the model with
// alpha = beta = F = 0 makes v an OU process) and the linear damped oscillator with velocity noise.
#include "escapade/models/duffing.hpp"
#include "escapade/core/sde/steppers.hpp"
#include "escapade/core/sde/lane_block.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace {

constexpr int lanes = escapade::noise_lanes;
using escapade::Duffing;
using escapade::EulerMaruyama;
using escapade::StepGrid;
// The explicit scheme on the step grid of the forcing period, advancing lanes in lockstep.
using Stepper = escapade::LaneStepper<EulerMaruyama<Duffing>>;

// Runs `blocks` lockstep blocks from (0, 0); after `burn_in` steps, samples v^2 every `every` steps
// for `samples` samples. Returns the mean of v^2 and its standard error (samples independent).
struct Moment {
  double mean, std_error;
};
Moment mean_v2(const Stepper& em, int blocks, std::int64_t burn_in, std::int64_t every, int samples,
               std::uint64_t seed) {
  double sum = 0, sum2 = 0;
  long count = 0;
  for (int b = 0; b < blocks; ++b) {
    std::uint32_t trial[lanes];
    for (int l = 0; l < lanes; ++l) trial[l] = std::uint32_t(b * lanes + l);
    escapade::LaneBlock<Stepper, lanes> block(em, seed);
    for (int l = 0; l < lanes; ++l) block.start(l, trial[l], Duffing::State(0.0, 0.0));
    block.advance(burn_in);
    for (int k = 0; k < samples; ++k) {
      block.advance(every);
      for (double v : block.X[1]) {  // component 1: the velocity of every lane
        sum += v * v;
        sum2 += v * v * v * v;
        ++count;
      }
    }
  }
  const double mean = sum / count;
  return {mean, std::sqrt((sum2 / count - mean * mean) / count)};
}

}  // namespace

TEST_CASE("Euler-Maruyama on Ornstein-Uhlenbeck: stationary variance of the scheme", "[sde]") {
  // dv = -theta v dt + sigma dW. The scheme's own stationary variance is sigma^2 / (2 theta - theta^2 dt),
  // 2.6% above the continuous sigma^2 / (2 theta) at dt = 0.05: the test tells the two apart.
  const double theta = 1.0, sigma = 1.0;
  const Duffing ou{{theta, 0.0, 0.0, 0.0, 2 * escapade::pi}};  // period 1
  const Stepper em(ou, StepGrid::for_model(ou, 0.05), sigma);
  const double dt = em.grid.dt;
  // Samples 20 steps (one correlation time) apart: the correlation of v^2 is exp(-2) = 0.14, so
  // the independent-sample standard error is inflated by at most sqrt(1.14/0.86) = 1.15.
  const Moment m = mean_v2(em, 64, 400, 20, 2000, 11);
  const double scheme = sigma * sigma / (2 * theta - theta * theta * dt);
  const double continuous = sigma * sigma / (2 * theta);
  CHECK(std::fabs(m.mean - scheme) < 4 * 1.15 * m.std_error);
  CHECK(std::fabs(m.mean - continuous) > 8 * 1.15 * m.std_error);
}

TEST_CASE("Euler-Maruyama has weak order 1", "[sde]") {
  // E v(1)^2 from v(0) = 0 for OU is sigma^2 (1 - exp(-2 theta)) / (2 theta). The scheme's own value
  // after n steps is sigma^2 dt (1 - r^(2n)) / (1 - r^2), r = 1 - theta dt, whose error is
  // theta dt E v^2 + O(dt^2): the test checks the simulation against that closed form at two steps,
  // and the ratio of the errors against the closed form's. 2^17 paths: standard error 0.002.
  const double theta = 1.0, sigma = 1.0;
  const double exact = sigma * sigma * (1 - std::exp(-2 * theta)) / (2 * theta);
  std::vector<double> error, predicted, se;
  for (double dt : {0.2, 0.1}) {
    const Duffing ou{{theta, 0.0, 0.0, 0.0, 2 * escapade::pi}};
    const Stepper em(ou, StepGrid::for_model(ou, dt), sigma);
    const Moment m = mean_v2(em, 8192, 0, em.grid.steps_per_period, 1, 5);
    const double r = 1 - theta * em.grid.dt;
    const double scheme = sigma * sigma * em.grid.dt * (1 - std::pow(r, 2.0 * double(em.grid.steps_per_period))) / (1 - r * r);
    CHECK(std::fabs(m.mean - scheme) < 4 * m.std_error);
    error.push_back(m.mean - exact);
    predicted.push_back(scheme - exact);
    se.push_back(m.std_error);
  }
  const double ratio = error[0] / error[1];
  const double ratio_se = ratio * std::sqrt(std::pow(se[0] / error[0], 2) + std::pow(se[1] / error[1], 2));
  CHECK(std::fabs(ratio - predicted[0] / predicted[1]) < 4 * ratio_se);
  CHECK(std::fabs(std::log2(predicted[0] / predicted[1]) - EulerMaruyama<Duffing>::weak_order) < 0.15);
}

TEST_CASE("Linear damped oscillator with velocity noise: var v = sigma^2 / (2 eta)", "[sde]") {
  const double eta = 0.5, sigma = 0.3, dt = 1e-3;
  const Duffing linear{{eta, 1.0, 0.0, 0.0, 2 * escapade::pi}};
  const Stepper em(linear, StepGrid::for_model(linear, dt), sigma);
  // The scheme's exact stationary covariance: P = A P A^T + Q for y' = A y + (0, sigma sqrt(dt) z).
  Eigen::Matrix2d A;
  A << 1, em.grid.dt, -em.grid.dt, 1 - eta * em.grid.dt;
  Eigen::Matrix2d Q = Eigen::Matrix2d::Zero();
  Q(1, 1) = sigma * sigma * em.grid.dt;
  Eigen::Matrix4d kron;  // vec(A P A^T) = (A kron A) vec(P), column-major vec
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) kron.block<2, 2>(2 * i, 2 * j) = A(i, j) * A;
  const Eigen::Matrix4d K = Eigen::Matrix4d::Identity() - kron;
  Eigen::Vector4d q(Q(0, 0), Q(1, 0), Q(0, 1), Q(1, 1));
  const Eigen::Vector4d p = K.fullPivLu().solve(q);
  const double scheme = p(3);
  const double continuous = sigma * sigma / (2 * eta);
  CHECK(std::fabs(scheme - continuous) < 2 * dt / eta * continuous);  // the scheme's O(dt) bias
  // Samples 4 time units apart (two damping times); burn-in 20 time units.
  const Moment m = mean_v2(em, 32, 20000, 4000, 400, 3);
  CHECK(std::fabs(m.mean - scheme) < 4 * 1.2 * m.std_error);
  CHECK(std::fabs(m.mean - continuous) < 4 * 1.2 * m.std_error + std::fabs(scheme - continuous));
}
