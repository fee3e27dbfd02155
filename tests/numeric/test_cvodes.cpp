// The CVODES period map against the RK4 one: the same period-1 orbits and Floquet multipliers,
// the linear oscillator's exact orbit, Liouville's formula, d y / d Omega against finite
// differences, and the plain flow against the period map.
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/models/duffing.hpp"
#include "escapade/orbit/cvodes_period_map.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace escapade;

using State = Vector2;
using Orbit = PeriodicOrbit<Duffing>;

namespace {

Duffing paper_model(double Omega) { return Duffing{{0.009, 1.0, -0.48, 0.007, Omega}}; }

// One order for both shooters' multipliers: modulus descending, a complex pair (equal moduli to
// rounding) with the positive imaginary part first.
Eigen::Vector2cd canonical(Eigen::Vector2cd mu) {
  const double a = std::abs(mu[0]), b = std::abs(mu[1]);
  const bool pair = std::fabs(a - b) < 1e-9;
  if (pair ? mu[1].imag() > mu[0].imag() : b > a) std::swap(mu[0], mu[1]);
  return mu;
}

double multiplier_difference(const Eigen::Vector2cd& a, const Eigen::Vector2cd& b) {
  const Eigen::Vector2cd d = canonical(a) - canonical(b);
  return std::max(std::abs(d[0]), std::abs(d[1]));
}

void check_same_orbit(const Duffing& m, const Orbit& rk4, const Orbit& cv) {
  CHECK((cv.y0 - rk4.y0).norm() < 1e-9);
  CHECK(multiplier_difference(cv.multipliers, rk4.multipliers) < 1e-8);
  CHECK(std::fabs(cv.monodromy.determinant() - std::exp(-m.eta * period(m))) < 1e-10);
  CHECK(cv.stability == rk4.stability);
  CHECK(cv.residual < 1e-10);
}

}  // namespace

TEST_CASE("shoot_cvodes finds every RK4 period-1 orbit again, with the same multipliers", "[orbit][cvodes]") {
  for (double Omega : {0.85, 0.9, 0.95}) {
    const Duffing m = paper_model(Omega);
    const auto orbits = find_period_one_orbits(m);
    REQUIRE_FALSE(orbits.empty());
    for (const Orbit& rk4 : orbits) {
      INFO("Omega " << Omega << ", RK4 orbit at (" << rk4.y0.transpose() << "), " << to_string(rk4.stability));
      const auto from_point = shoot_cvodes(m, rk4.y0);
      REQUIRE(from_point);
      check_same_orbit(m, rk4, *from_point);
      // From off the orbit Newton has real work to do; the orbits lie >= 0.4 apart here.
      const auto from_nearby = shoot_cvodes(m, rk4.y0 + State(2e-3, -1e-3));
      REQUIRE(from_nearby);
      CHECK(from_nearby->newton_iterations > 1);
      check_same_orbit(m, rk4, *from_nearby);
    }
  }
}

TEST_CASE("shoot_cvodes finds the linear forced oscillator's exact orbit", "[orbit][cvodes]") {
  for (double Omega : {0.5, 0.9, 0.99, 1.3}) {
    const Duffing linear{{0.009, 1.0, 0.0, 0.007, Omega}};
    const double k = 1 - Omega * Omega, d = linear.eta * Omega, D = k * k + d * d;
    const State exact(linear.F * k / D, linear.F * d / D * Omega);
    const auto orbit = shoot_cvodes(linear, State(0.0, 0.0));
    REQUIRE(orbit);
    CHECK((orbit->y0 - exact).norm() < 1e-10 * std::max(1.0, exact.norm()));
    // Both multipliers of the damped linear oscillator have modulus exp(-eta T / 2).
    const double modulus = std::exp(-0.5 * linear.eta * period(linear));
    CHECK(std::abs(orbit->multipliers[0]) == Approx(modulus).epsilon(1e-9));
    CHECK(std::abs(orbit->multipliers[1]) == Approx(modulus).epsilon(1e-9));
    CHECK(orbit->stability == Stability::stable);
  }
}

TEST_CASE("d y / d Omega and d y / d y0 agree with central finite differences", "[orbit][cvodes]") {
  const double h = 1e-6;
  struct Case {
    double Omega;
    State y0;
    double phase;
    int periods;
  };
  for (const Case& c : {Case{0.9, State(0.1, 0.05), 0.0, 1}, Case{0.9, State(-0.8, 0.3), 1.0, 1},
                        Case{0.95, State(0.4, -0.2), 2.5, 2}, Case{0.85, State(0.05, 0.0), 0.0, 3}}) {
    INFO("Omega " << c.Omega << ", y0 (" << c.y0.transpose() << "), phase " << c.phase << ", periods " << c.periods);
    const Duffing m = paper_model(c.Omega);
    const CvodesFlow<Duffing> f = cvodes_period_map(m, c.y0, c.phase, c.periods, true);
    auto end = [&](double Omega, const State& y0) {
      return cvodes_period_map(paper_model(Omega), y0, c.phase, c.periods).y;
    };
    const State fd_omega = (end(c.Omega + h, c.y0) - end(c.Omega - h, c.y0)) / (2 * h);
    CHECK((f.d_omega - fd_omega).norm() < 1e-6 * f.d_omega.norm());
    Matrix2 fd_phi;
    for (int j = 0; j < 2; ++j) {
      const State e = h * State::Unit(j);
      fd_phi.col(j) = (end(c.Omega, c.y0 + e) - end(c.Omega, c.y0 - e)) / (2 * h);
    }
    CHECK((f.phi - fd_phi).norm() < 1e-6 * f.phi.norm());
    // Asking for d_omega does not change the map or its monodromy beyond the tolerances.
    const CvodesFlow<Duffing> plain = cvodes_period_map(m, c.y0, c.phase, c.periods);
    CHECK((plain.y - f.y).norm() < 1e-10);
    CHECK((plain.phi - f.phi).norm() < 1e-9 * f.phi.norm());
    CHECK(std::isnan(plain.d_omega[0]));
  }
}

TEST_CASE("cvodes_flow over three periods equals the three-period map, and runs back", "[orbit][cvodes]") {
  const Duffing m = paper_model(0.9);
  for (double t0 : {0.0, 0.7}) {
    const State y0(0.3, -0.1);
    const double t1 = t0 + 3 * period(m);
    const State forward = cvodes_flow(m, y0, t0, t1);
    CHECK((forward - cvodes_period_map(m, y0, m.Omega * t0, 3).y).norm() < 1e-10);
    CHECK((cvodes_flow(m, forward, t1, t0) - y0).norm() < 1e-10);
  }
  // The RK4 flow on a fine grid agrees to its own accuracy.
  const State y0(0.3, -0.1);
  CHECK((cvodes_flow(m, y0, 0.0, 3 * period(m)) - flow(m, y0, 0.0, 3, 8192)).norm() < 1e-10);
}

TEST_CASE("CVODES failures throw with the flag's name; runaway guesses do not shoot", "[orbit][cvodes]") {
  const Duffing m = paper_model(0.9);
  CvodesOptions few_steps;
  few_steps.max_steps = 10;
  CHECK_THROWS_WITH(cvodes_period_map(m, State(0.1, 0.0), 0.0, 1, false, few_steps),
                    Catch::Contains("CV_TOO_MUCH_WORK"));
  CvodesOptions negative;
  negative.rtol = -1.0;
  CHECK_THROWS_WITH(cvodes_flow(m, State(0.1, 0.0), 0.0, 1.0, negative), Catch::Contains("CV_ILL_INPUT"));
  // Beyond the barrier the softening oscillator blows up in finite time.
  CHECK_THROWS_WITH(cvodes_flow(m, State(3.0, 0.0), 0.0, period(m)), Catch::Contains("CV_RHSFUNC_FAIL"));
  CHECK_FALSE(shoot_cvodes(m, State(3.0, 0.0)));
}
