// The model's drift and Jacobian against each other and against the paper's equation.
#include "escapade/models/duffing.hpp"
#include "escapade/core/sde/steppers.hpp"

#include <catch2/catch.hpp>

using escapade::Duffing;
using State = Duffing::State;

TEST_CASE("Duffing defaults are the paper's corrected parameters", "[model]") {
  const Duffing m;
  CHECK(m.eta == 0.009);
  CHECK(m.alpha == 1.0);
  CHECK(m.beta == -0.48);
  CHECK(m.F == 0.007);
  CHECK(m.Omega == 0.9);
  CHECK(escapade::period(m) == Approx(2 * escapade::pi / 0.9).epsilon(1e-15));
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
    const State column = (escapade::drift(m, t, State(y + e)) - escapade::drift(m, t, State(y - e))) / (2 * h);
    CHECK(J(0, j) == Approx(column[0]).margin(1e-8));
    CHECK(J(1, j) == Approx(column[1]).margin(1e-8));
  }
  // The divergence of the drift, -(eta + delta x^2), is -eta for the cubic model: Liouville's
  // det(monodromy) = exp(-eta T).
  CHECK(J.trace() == Approx(-m.eta));
}

TEST_CASE("The step grid has a whole number of steps per period", "[model]") {
  const Duffing m;
  const auto g = escapade::StepGrid::for_model(m, 1e-4);
  CHECK(g.steps_per_period == std::llround(escapade::period(m) / 1e-4));
  CHECK(g.dt * double(g.steps_per_period) == Approx(escapade::period(m)).epsilon(1e-15));
  CHECK_THROWS_AS(escapade::StepGrid::for_model(m, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(escapade::StepGrid::for_model(m, 2 * escapade::period(m)), std::invalid_argument);
  CHECK_THROWS_AS(escapade::StepGrid::for_model(m, std::nan("")), std::invalid_argument);
}
