// Periodic orbits by shooting against the linear oscillator's exact orbit, Liouville's formula,
// and the bistable structure the paper reports at Omega = 0.9.
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/models/duffing.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace escapade;

using State = Duffing::State;
using Orbit = PeriodicOrbit<Duffing>;

TEST_CASE("Shooting finds the linear forced oscillator's exact periodic orbit", "[orbit]") {
  for (double Omega : {0.5, 0.9, 0.99, 1.3}) {
    const Duffing linear{{0.009, 1.0, 0.0, 0.007, Omega}};
    // x_p = a cos(Omega t) + b sin(Omega t) with (1 - Omega^2) a + eta Omega b = F, -eta Omega a + (1 - Omega^2) b = 0.
    const double k = 1 - Omega * Omega, d = linear.eta * Omega, D = k * k + d * d;
    const State exact(linear.F * k / D, linear.F * d / D * Omega);
    const auto orbit = shoot(linear, State(0.0, 0.0));
    REQUIRE(orbit);
    CHECK((orbit->y0 - exact).norm() < 1e-10 * std::max(1.0, exact.norm()));
    CHECK(orbit->amplitude == Approx(linear.F / std::sqrt(D)).epsilon(1e-9));
    CHECK(orbit->stability == Stability::stable);
  }
}

TEST_CASE("det of the monodromy matrix is exp(-eta T) (Liouville)", "[orbit]") {
  for (double Omega : {0.85, 0.9, 0.95}) {
    const Duffing m{{0.009, 1.0, -0.48, 0.007, Omega}};
    const auto orbits = find_period_one_orbits(m);
    REQUIRE_FALSE(orbits.empty());
    for (const Orbit& o : orbits) {
      CHECK(std::fabs(o.monodromy.determinant() - std::exp(-m.eta * period(m))) < 1e-10);
      CHECK(o.residual < 1e-11);
    }
  }
}

TEST_CASE("At Omega = 0.9: one stable high, one stable low and one saddle orbit", "[orbit]") {
  const Duffing m;  // the paper's corrected parameters
  const auto orbits = find_period_one_orbits(m);
  REQUIRE(orbits.size() == 3);
  CHECK(orbits[0].stability == Stability::stable);
  CHECK(orbits[1].stability == Stability::saddle);
  CHECK(orbits[2].stability == Stability::stable);
  // The saddle has real multipliers on either side of 1.
  CHECK(std::abs(orbits[1].multipliers[0].imag()) < 1e-12);
  CHECK(orbits[1].multipliers[0].real() > 1.0);
  CHECK(std::abs(orbits[1].multipliers[1]) < 1.0);
  const auto a = bistable_attractors(orbits);
  REQUIRE(a);
  CHECK(a->high.amplitude > a->saddle.amplitude);
  CHECK(a->saddle.amplitude > a->low.amplitude);
  // Each is a fixed point of the period map computed independently on a 4x finer grid.
  for (const Orbit* o : {&a->high, &a->low, &a->saddle}) {
    const State end = flow(m, o->y0, 0.0, 1, 8192);
    CHECK((end - o->y0).norm() < 1e-9);
  }
}

TEST_CASE("Omega outside the bistable range has a single stable orbit", "[orbit]") {
  for (double Omega : {0.7, 1.1}) {
    const Duffing m{{0.009, 1.0, -0.48, 0.007, Omega}};
    CHECK_FALSE(bistable_attractors(find_period_one_orbits(m)));
  }
}
