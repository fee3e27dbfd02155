// The models of the System interface against independent values: each Jacobian against central
// differences of its own drift, the double well's in-well orbits against the linearisation at the
// well bottom, continuation in the forcing amplitude against continuation in the frequency, the
// OU-noise model's orbits against the white-noise model's, and the semi-implicit scheme's
// stationary variance against the exact covariance of its own linear recursion.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/core/rng/normal_stream.hpp"
#include "escapade/core/sde/lane_block.hpp"
#include "escapade/core/sde/steppers.hpp"
#include "escapade/models/duffing.hpp"
#include "escapade/models/filtered_noise.hpp"
#include "escapade/models/helmholtz.hpp"
#include "escapade/mc/escape_problem.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

using namespace escapade;

static_assert(check_system<Duffing>());
static_assert(check_system<DuffingOU>());
static_assert(check_system<DuffingBandpass>());

namespace {

// Uniforms in [-1, 1] from consecutive Philox words of one seed: the same on every library.
class Uniforms {
 public:
  explicit Uniforms(std::uint64_t seed) : seed_(seed) {}
  double next() {
    if (used_ == 4) {
      block_ = philox_block(seed_, 0, Stream::initial_state, counter_++);
      used_ = 0;
    }
    return 2.0 * (double(block_.v[used_++]) + 0.5) * 0x1p-32 - 1.0;
  }

 private:
  std::uint64_t seed_;
  std::uint64_t counter_ = 0;
  r123::Philox4x32::ctr_type block_{};
  int used_ = 4;
};

// Every model of the family with all of its force law switched on (quintic stiffness, nonlinear
// damping), so that each term of the Jacobian is exercised.
template <class S>
S full_law(S s) {
  s.eta = 0.05;
  s.alpha = 1.3;
  s.beta = -0.48;
  s.F = 0.2;
  s.Omega = 0.9;
  s.gamma = 0.07;
  s.delta = 0.3;
  return s;
}

// The Jacobian at `count` random states (components in [-1.5, 1.5]) and times against central
// differences of drift() with step h. The error of a central difference is at most
// h^2 / 6 max |f'''| (truncation) plus about eps |terms| / h (rounding of the two drifts); of the
// drift's components only the acceleration is nonlinear, and along x its third derivative is
// -6 beta - 60 gamma x^2 (the damping term (eta + delta x^2) v is quadratic in x), along every
// other component zero.
template <class S>
void check_jacobian(const S& s, std::uint64_t seed, int count) {
  using State = typename S::State;
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double h = 1e-5;
  Uniforms u(seed);
  for (int k = 0; k < count; ++k) {
    State y;
    for (int i = 0; i < S::dim; ++i) y[i] = 1.5 * u.next();
    const double t = 10.0 * (u.next() + 1.0);
    const auto J = s.jacobian(t, y);
    const double x = std::fabs(y[0]) + h;
    const double third = 6.0 * std::fabs(s.beta) + 60.0 * std::fabs(s.gamma) * x * x;
    // The size of the terms the drift sums, for the rounding: |F|, the damping, each stiffness, the rest.
    double terms = std::fabs(s.F) + (std::fabs(s.eta) + std::fabs(s.delta) * x * x) * 2.0 + std::fabs(s.alpha) * x +
                   std::fabs(s.beta) * x * x * x + std::fabs(s.gamma) * std::pow(x, 5);
    for (int i = 0; i < S::dim; ++i) terms += 10.0 * std::fabs(y[i]);
    const double tolerance = h * h / 6.0 * third + 16.0 * eps * (1.0 + terms) / h;
    for (int j = 0; j < S::dim; ++j) {
      State e = State::Zero();
      e[j] = h;
      const State column = (drift(s, t, State(y + e)) - drift(s, t, State(y - e))) / (2.0 * h);
      for (int i = 0; i < S::dim; ++i) {
        INFO(S::kind << ": state " << k << " (" << y.transpose() << "), d f_" << i << " / d y_" << j << ", tolerance "
                     << tolerance);
        CHECK(std::fabs(J(i, j) - column[i]) <= tolerance);
      }
    }
  }
}

// The multipliers as a set: the largest distance from each of `a` to the nearest of `b`.
template <class A, class B>
double multiplier_distance(const A& a, const B& b) {
  double worst = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < b.size(); ++j) nearest = std::min(nearest, std::abs(a[i] - b[j]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// The period-1 orbits at the model's Omega that either finder reaches: shooting from the
// model's guesses, which can miss an orbit near a fold, and shooting at the crossings of the
// frequency response continued from its lowest orbit (continued_orbits), which misses an orbit on
// a part of the response not connected to that one: at Omega = 0.9 and F = 0.053 the high orbit
// (the curve from the low orbit turns at Omega = 0.9 and leaves the range along the saddle branch
// towards low Omega).
std::vector<PeriodicOrbit<Duffing>> period_one_orbits(const Duffing& m) {
  std::vector<PeriodicOrbit<Duffing>> orbits = continued_orbits(m);
  for (const PeriodicOrbit<Duffing>& o : find_period_one_orbits(m)) add_distinct(orbits, o);
  return orbits;
}

}  // namespace

TEST_CASE("Every model's Jacobian is the derivative of its drift", "[models]") {
  SECTION("Duffing: the paper's cubic oscillator and the full force law") {
    check_jacobian(Duffing{}, 1, 8);
    check_jacobian(full_law(Duffing{}), 2, 8);
  }
  SECTION("DuffingOU") {
    DuffingOU ou = full_law(DuffingOU{});
    ou.tau_c = 0.7;
    check_jacobian(DuffingOU{}, 3, 8);
    check_jacobian(ou, 4, 8);
  }
  SECTION("DuffingBandpass") {
    DuffingBandpass bp = full_law(DuffingBandpass{});
    bp.omega_c = 1.1;
    bp.bandwidth = 0.3;
    check_jacobian(DuffingBandpass{}, 5, 8);
    check_jacobian(bp, 6, 8);
  }
}

TEST_CASE("Double well: the in-well orbits' Floquet multipliers are the linearisation's at the well bottom", "[models]") {
  // x'' + eta x' - x + x^3 = F cos(Omega t), V = -x^2/2 + x^4/4: wells at x = +-1 with V'' = 2,
  // V''' = +-6. Near a well bottom the oscillator is the damped linear one, A = [[0, 1], [-2, -eta]],
  // whose monodromy over one period is exp(A T): multipliers exp(lambda T),
  // lambda = -eta / 2 +- i w, w = sqrt(2 - eta^2 / 4).
  Duffing well;
  well.eta = 0.1;
  well.alpha = -1.0;
  well.beta = 1.0;
  well.Omega = 1.2;
  const double T = period(well), w0 = std::sqrt(2.0), w = std::sqrt(2.0 - 0.25 * well.eta * well.eta);
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -2.0, -well.eta;
  const Eigen::Vector2cd lambda = Eigen::EigenSolver<Eigen::Matrix2d>(A, false).eigenvalues();
  REQUIRE(std::fabs(lambda[0].real() + 0.5 * well.eta) < 1e-14);
  REQUIRE(std::fabs(std::fabs(lambda[0].imag()) - w) < 1e-14);
  const Eigen::Vector2cd expected(std::exp(lambda[0] * T), std::exp(lambda[1] * T));
  const double modulus = std::exp(-0.5 * well.eta * T);
  // The tolerance, from the forcing. The orbit is the well bottom plus delta(t) = delta0 +
  // a cos(Omega t - phi), a = F / |V'' - Omega^2 + i eta Omega| (0.017 at F = 0.01), and the
  // variational equation's stiffness is V''(x(t)) = 2 + 6 delta + 3 delta^2. Its first-order part
  // 6 a cos(Omega t - phi) has zero mean, and Omega is far from the parametric resonances 2 w / k:
  // the multipliers move only at second order in F, and only by a rotation (their moduli stay
  // exp(-eta T / 2) exactly, the damping being linear: det M = exp(-eta T) by Liouville). Two
  // second-order shifts of w^2: the mean stiffness, 2 + 6 delta0 + 3 a^2 / 2 = 2 - 3 a^2 (the
  // orbit's mean sits at delta0 = -3 a^2 / 4, where 2 delta0 + 3 <delta^2> = 0), and the
  // parametric term of the modulation e = 6 a, -(e^2 / 4) [1 / (w0^2 - (w0 + Omega)^2) +
  // 1 / (w0^2 - (w0 - Omega)^2)] (harmonic balance on the sidebands w0 +- Omega). The multipliers
  // then turn by T dw = T d(w^2) / (2 w): |mu - mu_lin| = |mu| T |d(w^2)| / (2 w), 2.5e-3 at
  // F = 0.01. Left out: the damping in the sidebands' denominators (eta Omega against
  // |w0^2 - (w0 +- Omega)^2|, below 7%) and the next order (a^2 = 3e-4 relative). The test allows
  // 10% about the prediction, and checks the F^2 law itself by halving F.
  auto predicted = [&](double F) {
    const double k = 2.0 - well.Omega * well.Omega, a = F / std::hypot(k, well.eta * well.Omega), e = 6.0 * a;
    const double mean = -3.0 * a * a;
    const double parametric = -0.25 * e * e *
                              (1.0 / (w0 * w0 - (w0 + well.Omega) * (w0 + well.Omega)) +
                               1.0 / (w0 * w0 - (w0 - well.Omega) * (w0 - well.Omega)));
    return modulus * T * std::fabs(mean + parametric) / (2.0 * w);
  };
  std::vector<double> deviation;
  for (double F : {0.01, 0.005}) {
    well.F = F;
    const auto orbits = find_period_one_orbits(well);
    double worst = 0.0;
    for (double bottom : {1.0, -1.0}) {
      const PeriodicOrbit<Duffing>* in_well = nullptr;
      for (const PeriodicOrbit<Duffing>& o : orbits)
        if (o.stability == Stability::stable && std::fabs(o.y0[0] - bottom) < 0.1 && std::fabs(o.y0[1]) < 0.1) in_well = &o;
      INFO("F = " << F << ", well at x = " << bottom);
      REQUIRE(in_well != nullptr);
      // The orbit stays within its oscillation's amplitude of the bottom.
      const double a = F / std::fabs(2.0 - well.Omega * well.Omega);
      CHECK(std::fabs(in_well->y0[0] - bottom) < 1.5 * a);
      CHECK(in_well->max_abs_x < std::fabs(bottom) + 1.5 * a);
      const double d = multiplier_distance(in_well->multipliers, expected);
      INFO("multipliers " << in_well->multipliers.transpose() << ", linearisation " << expected.transpose() << ": "
                          << d << ", predicted " << predicted(F));
      CHECK(std::fabs(d - predicted(F)) < 0.1 * predicted(F));
      CHECK(d < 0.01 * modulus);  // the linearisation's multipliers, to a part in a hundred
      for (int i = 0; i < 2; ++i) CHECK(std::abs(in_well->multipliers[i]) == Approx(modulus).epsilon(1e-9));
      worst = std::max(worst, d);
    }
    deviation.push_back(worst);
  }
  // Halving F quarters the deviation: second order, the next order adding a relative O(a^2)
  // (a^2 = 3e-4, times coefficients of order 10).
  INFO("deviation " << deviation[0] << " at F = 0.01, " << deviation[1] << " at F = 0.005");
  CHECK(deviation[0] / deviation[1] == Approx(4.0).epsilon(0.01));
}

TEST_CASE("Continuation in F: its folds are where the frequency response's fold passes Omega = 0.9", "[models][continuation]") {
  // At Omega = 0.9 the curve in F is one branch from the low orbit at small F: the low orbit grows
  // until it meets the saddle at F = 0.053 (the jump-up fold has come down to 0.9), the saddle
  // runs back down to F = 0.0059, where it meets the high orbit (the jump-down fold passes 0.9),
  // and the high orbit grows with F. Over F in [0.001, 0.012] alone the continuation from the low
  // orbit meets no fold (it leaves the range on the low branch, the fold at 0.0059 lying on the
  // saddle-high part of the curve), so the range runs on to 0.06.
  const Duffing paper;  // Omega = 0.9
  ContinuationSettings s;
  s.parameter = "F";
  s.lower = 0.001;
  s.upper = 0.06;
  s.initial_step = 0.002;
  const FrequencyResponse<Duffing> inF = continue_frequency_response(paper, s);
  CHECK(inF.complete);
  REQUIRE(inF.folds.size() == 2);
  CHECK(inF.points.front().value == Approx(0.001));
  CHECK(inF.points.front().branch == "low");
  CHECK(inF.points.back().branch == "high");
  // Both folds inside the range, the saddle between them.
  CHECK(inF.folds[0].value > inF.folds[1].value);
  for (const ResponsePoint<Duffing>& p : inF.points)
    if (p.branch == "saddle") CHECK(p.orbit.stability == Stability::saddle);
  for (const SpecialPoint<Duffing>& fold : inF.folds) {
    const double Fstar = fold.value;
    INFO("fold in F at " << Fstar);
    CHECK(Fstar > s.lower);
    CHECK(Fstar < s.upper);
    // A fold of the period map: a multiplier +1.
    CHECK(std::abs(fold.orbit.multipliers[0] - 1.0) < 1e-6);
    // The frequency response at F = F* has a fold at Omega = 0.9: the same point of the fold
    // curve in (F, Omega), reached along the other parameter.
    Duffing at = paper;
    at.F = Fstar;
    ContinuationSettings inOmega;
    inOmega.lower = 0.8;
    inOmega.upper = 1.0;
    const FrequencyResponse<Duffing> response = continue_frequency_response(at, inOmega);
    double nearest = 1.0;
    for (const SpecialPoint<Duffing>& f : response.folds) nearest = std::min(nearest, std::fabs(f.value - 0.9));
    CHECK(nearest < 1e-6);
    // And across F* the number of period-1 orbits at Omega = 0.9 changes between 1 and 3.
    const double epsilon = 0.01 * Fstar;
    Duffing below = paper, above = paper;
    below.F = Fstar - epsilon;
    above.F = Fstar + epsilon;
    const std::size_t n_below = period_one_orbits(below).size(), n_above = period_one_orbits(above).size();
    INFO(n_below << " orbits below, " << n_above << " above");
    CHECK(std::min(n_below, n_above) == 1);
    CHECK(std::max(n_below, n_above) == 3);
  }
}

TEST_CASE("DuffingOU: the orbits are Duffing's with the noise state at rest, the extra multiplier exp(-T / tau_c)",
          "[models]") {
  // With z = 0 the noise force stays 0 and (x, v) follow Duffing's equation exactly. tau_c is short
  // against the oscillator's time scales (the period 7, the damping time 1 / eta = 111); it is kept
  // at 0.5 so that RK4 resolves the decay exp(-T / tau_c) = exp(-14) to 1e-9: the relative error of
  // RK4's growth factor over one period of N steps is (T / tau_c)^5 / (120 N^4), 1.6e-11 at N = 4096.
  for (double Omega : {0.85, 0.9, 0.95}) {
    Duffing white;
    white.Omega = Omega;
    DuffingOU ou;
    ou.Omega = Omega;
    ou.tau_c = 0.5;
    ShootingOptions options;
    options.steps_per_period = 4096;
    const auto expected = find_period_one_orbits(white, options);
    const auto orbits = find_period_one_orbits(ou, options);
    INFO("Omega " << Omega);
    REQUIRE_FALSE(expected.empty());
    REQUIRE(orbits.size() == expected.size());
    const double decay = std::exp(-period(ou) / ou.tau_c);
    for (std::size_t k = 0; k < orbits.size(); ++k) {
      const PeriodicOrbit<DuffingOU>& o = orbits[k];
      const PeriodicOrbit<Duffing>& w = expected[k];
      INFO("orbit " << k << " at (" << o.y0.transpose() << ")");
      CHECK((o.y0.head<2>() - w.y0).norm() < 1e-9);
      CHECK(std::fabs(o.y0[2]) < 1e-9);
      CHECK(o.stability == w.stability);
      CHECK(std::fabs(o.amplitude - w.amplitude) < 1e-9);
      // The oscillator's two multipliers, then the noise state's, smallest.
      CHECK(multiplier_distance(o.multipliers.head<2>(), w.multipliers) < 1e-9);
      CHECK(std::fabs(o.multipliers[2].imag()) == 0.0);
      CHECK(std::fabs(o.multipliers[2].real() - decay) < 1e-9 * decay);
    }
  }
}

namespace {

constexpr int lanes = noise_lanes;
using SemiImplicit = LaneStepper<SemiImplicitEulerMaruyama<Duffing>>;

struct Moment {
  double mean, std_error;
};

// As test_euler_maruyama.cpp: `blocks` lockstep blocks from rest; after `burn_in` steps, component
// `i`'s square sampled every `every` steps, `samples` times. The standard error treats the samples
// as independent (the caller inflates it for their correlation).
Moment mean_square(const SemiImplicit& stepper, int i, int blocks, std::int64_t burn_in, std::int64_t every, int samples,
                   std::uint64_t seed) {
  double sum = 0, sum2 = 0;
  long count = 0;
  for (int b = 0; b < blocks; ++b) {
    LaneBlock<SemiImplicit, lanes> block(stepper, seed);
    for (int l = 0; l < lanes; ++l) block.start(l, std::uint32_t(b * lanes + l), Duffing::State(0.0, 0.0));
    block.advance(burn_in);
    for (int k = 0; k < samples; ++k) {
      block.advance(every);
      for (double y : block.X[i]) {
        sum += y * y;
        sum2 += y * y * y * y;
        ++count;
      }
    }
  }
  const double mean = sum / count;
  return {mean, std::sqrt((sum2 / count - mean * mean) / count)};
}

// The stationary covariance of y' = A y + b z: P = A P A^T + b b^T, by the Kronecker form.
Eigen::Matrix2d discrete_lyapunov(const Eigen::Matrix2d& A, const Eigen::Vector2d& b) {
  Eigen::Matrix4d kron;  // vec(A P A^T) = (A kron A) vec(P), column-major vec
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) kron.block<2, 2>(2 * i, 2 * j) = A(i, j) * A;
  const Eigen::Matrix2d Q = b * b.transpose();
  const Eigen::Vector4d q(Q(0, 0), Q(1, 0), Q(0, 1), Q(1, 1));
  const Eigen::Vector4d p = (Eigen::Matrix4d::Identity() - kron).fullPivLu().solve(q);
  Eigen::Matrix2d P;
  P << p(0), p(2), p(1), p(3);
  return P;
}

// 1 + 2 sum_j rho_j^2 for the squares of component i sampled every `every` steps: for a stationary
// Gaussian process corr(y_i(t)^2, y_i(s)^2) = rho(t - s)^2 with rho the autocorrelation, here
// rho(m steps) = (A^m P)_ii / P_ii. The variance of the sample mean is at most the independent
// samples' times this factor.
double correlation_inflation(const Eigen::Matrix2d& A, const Eigen::Matrix2d& P, int i, int every) {
  Eigen::Matrix2d step = Eigen::Matrix2d::Identity();
  for (int k = 0; k < every; ++k) step = A * step;
  Eigen::Matrix2d lag = step;
  double factor = 1.0;
  for (int j = 1; j < 10000; ++j) {
    const double rho = (lag * P)(i, i) / P(i, i);
    factor += 2.0 * rho * rho;
    if (rho * rho < 1e-16) break;
    lag = step * lag;
  }
  return factor;
}

}  // namespace

TEST_CASE("Semi-implicit Euler-Maruyama on the linear oscillator: the stationary variances of its own recursion",
          "[sde][models]") {
  // x'' + eta x' + x = sigma xi, one step: v' = v + (-x - eta v) dt + n z, x' = x + v' dt, with
  // n = sigma sqrt(dt): y' = A y + b z, A = [[1 - dt^2, dt (1 - eta dt)], [-dt, 1 - eta dt]],
  // b = (dt n, n). At dt = 0.05 its var x lies 0.06% above the continuous sigma^2 / (2 eta) and its
  // var v 1.3% above, while the explicit scheme's var x would be 11% above: the run tells the
  // schemes apart.
  const double eta = 0.5, sigma = 0.3, dt = 0.05;
  const Duffing linear{{eta, 1.0, 0.0, 0.0, 2 * pi}};  // period 1
  const SemiImplicit stepper(linear, StepGrid::for_model(linear, dt), sigma);
  const double h = stepper.grid.dt, n = sigma * std::sqrt(h);
  REQUIRE(h == Approx(dt).epsilon(1e-12));
  Eigen::Matrix2d A;
  A << 1.0 - h * h, h * (1.0 - eta * h), -h, 1.0 - eta * h;
  const Eigen::Matrix2d P = discrete_lyapunov(A, Eigen::Vector2d(h * n, n));
  // The explicit scheme's, for contrast: A = [[1, dt], [-dt, 1 - eta dt]], b = (0, n).
  Eigen::Matrix2d A_explicit;
  A_explicit << 1.0, h, -h, 1.0 - eta * h;
  const Eigen::Matrix2d P_explicit = discrete_lyapunov(A_explicit, Eigen::Vector2d(0.0, n));
  const double continuous = sigma * sigma / (2.0 * eta);
  CHECK(std::fabs(P(0, 0) - continuous) < 1e-3 * continuous);
  CHECK(std::fabs(P_explicit(0, 0) - continuous) > 0.1 * continuous);

  // Samples 8 time units (160 steps, four damping times of x^2) apart; burn-in 40 time units
  // (from rest the variance approaches P like 1 - exp(-eta t): 2e-9 left).
  const int every = 160;
  const std::int64_t burn_in = 800;
  for (int i : {0, 1}) {
    const Moment m = mean_square(stepper, i, 32, burn_in, every, 1000, 17);
    const double inflation = std::sqrt(correlation_inflation(A, P, i, every));
    INFO((i == 0 ? "x" : "v") << ": mean square " << m.mean << " +- " << m.std_error << " (x " << inflation
                              << "), scheme " << P(i, i) << ", explicit scheme " << P_explicit(i, i) << ", continuous "
                              << continuous);
    CHECK(inflation < 1.1);
    CHECK(std::fabs(m.mean - P(i, i)) < 4 * inflation * m.std_error);
    CHECK(std::fabs(m.mean - P_explicit(i, i)) > 8 * inflation * m.std_error);
  }
}

TEST_CASE("Helmholtz, the README's added model: the linear limit is the closed-form response, and the defaults are bistable",
          "[models]") {
  static_assert(check_system<Helmholtz>());
  SECTION("kappa = 0: the forced damped linear oscillator, x = Re(F e^{i Omega t} / (alpha - Omega^2 + i eta Omega))") {
    Helmholtz m;
    m.kappa = 0.0;
    m.Omega = 0.7;
    const std::complex<double> response = m.F / std::complex<double>(m.alpha - m.Omega * m.Omega, m.eta * m.Omega);
    const auto orbits = find_period_one_orbits(m);
    REQUIRE(orbits.size() == 1);
    const Helmholtz::State expected(response.real(), -m.Omega * response.imag());  // x(0), x'(0)
    CHECK((orbits[0].y0 - expected).norm() < 1e-10);
    CHECK(orbits[0].amplitude == Approx(std::abs(response)).epsilon(1e-9));
    // Multipliers: the eigenvalues of exp(A T), modulus exp(-eta T / 2) for the underdamped pair.
    const double modulus = std::exp(-m.eta * period(m) / 2);
    CHECK(std::abs(orbits[0].multipliers[0]) == Approx(modulus).epsilon(1e-9));
    CHECK(std::abs(orbits[0].multipliers[1]) == Approx(modulus).epsilon(1e-9));
  }
  SECTION("the Jacobian is the derivative of the drift: central differences are exact for its quadratic force") {
    const Helmholtz m;
    for (const Helmholtz::State& y : {Helmholtz::State(0.3, -0.2), Helmholtz::State(-0.7, 0.9), Helmholtz::State(0.95, 0.1)}) {
      const auto J = m.jacobian(1.3, y);
      for (int j = 0; j < 2; ++j) {
        const Helmholtz::State e = 1e-4 * Helmholtz::State::Unit(j);
        const Helmholtz::State column = (drift(m, 1.3, Helmholtz::State(y + e)) - drift(m, 1.3, Helmholtz::State(y - e))) / 2e-4;
        CHECK((J.col(j) - column).norm() < 1e-10);  // rounding only: about eps / 1e-4
      }
    }
  }
  SECTION("the defaults: two stable orbits in the well and a saddle between, each a fixed point of a finer flow") {
    const Helmholtz m;
    const EscapeProblem<Helmholtz> p = make_escape_problem(m);
    const PeriodicOrbit<Helmholtz>& high = p.landscape.at("high").orbit;
    const PeriodicOrbit<Helmholtz>& low = p.landscape.at("low").orbit;
    const PeriodicOrbit<Helmholtz>& saddle = p.landscape.at("saddle").orbit;
    CHECK(p.from == "high");
    CHECK(p.to == std::vector<std::string>{"low"});
    CHECK(p.saddle() == &saddle);
    CHECK(high.amplitude > saddle.amplitude);
    CHECK(saddle.amplitude > low.amplitude);
    CHECK(saddle.stability == Stability::saddle);
    CHECK(high.max_abs_x < m.barrier());  // both inside the well
    for (const PeriodicOrbit<Helmholtz>* o : {&high, &low, &saddle})
      CHECK((flow(m, o->y0, 0.0, 1, 8192) - o->y0).norm() < 1e-10);
    CHECK(p.capture_check.safe);
  }
}
