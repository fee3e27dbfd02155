// The model's drift and Jacobian against each other and against the paper's equation.
#include "escapade/models/duffing.hpp"
#include "escapade/core/sde/steppers.hpp"

#include <catch2/catch.hpp>

using escapade::Duffing;
using escapade::State;

TEST_CASE("Duffing defaults are the paper's corrected parameters", "[model]") {
  const Duffing m;
  CHECK(m.eta == 0.009);
  CHECK(m.alpha == 1.0);
  CHECK(m.beta == -0.48);
  CHECK(m.F == 0.007);
  CHECK(m.Omega == 0.9);
  CHECK(m.period() == Approx(2 * escapade::pi / 0.9).epsilon(1e-15));
  CHECK(m.barrier() == Approx(std::sqrt(1 / 0.48)).epsilon(1e-15));
}

TEST_CASE("The Jacobian is the derivative of the drift", "[model]") {
  const Duffing m;
  const State y(0.7, -0.3);
  const double t = 1.3, h = 1e-6;
  const auto J = m.jacobian(t, y);
  for (int j = 0; j < 2; ++j) {
    State e = State::Zero();
    e[j] = h;
    const State column = (m.drift(t, y + e) - m.drift(t, y - e)) / (2 * h);
    CHECK(J(0, j) == Approx(column[0]).margin(1e-8));
    CHECK(J(1, j) == Approx(column[1]).margin(1e-8));
  }
  CHECK(J.trace() == Approx(m.divergence()));
}

TEST_CASE("The step grid has a whole number of steps per period", "[model]") {
  const Duffing m;
  const auto g = escapade::StepGrid::for_model(m, 1e-4);
  CHECK(g.steps_per_period == std::llround(m.period() / 1e-4));
  CHECK(g.dt * double(g.steps_per_period) == Approx(m.period()).epsilon(1e-15));
  CHECK_THROWS_AS(escapade::StepGrid::for_model(m, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(escapade::StepGrid::for_model(m, 2 * m.period()), std::invalid_argument);
  CHECK_THROWS_AS(escapade::StepGrid::for_model(m, std::nan("")), std::invalid_argument);
}
