// Models known only through their rates: a function model (accelerations through a C function
// pointer, as numba's cfunc gives them) of the paper's Duffing against the compiled model; the
// compiled quintic beam of examples/own_model against the same equations written at run time; and
// the run-time models' orbit guesses against a brute-force attractor search by forward integration.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/ode/rk4.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/models/registry.hpp"

#include "quintic_beam.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <random>

using namespace escapade;

namespace {

// The paper's Duffing as a C function, its terms in the order and with the fused multiply-adds of
// the polynomial model's evaluation (which is the compiled model's bit for bit): parameters eta,
// alpha, beta, F, Omega.
void duffing_acceleration(const double* y, double theta, const double* p, double* a) {
  const double x = y[0], v = y[1];
  double acc = p[3] * std::cos(theta);
  acc = __builtin_fma(-p[0], v, acc);
  acc = __builtin_fma(-p[1], x, acc);
  acc = __builtin_fma(-p[2] * x * x, x, acc);
  a[0] = acc;
}

PythonModel1 duffing_function_model() {
  auto spec = std::make_shared<FunctionModelSpec>();
  spec->dof = 1;
  spec->states = {"x", "v"};
  spec->parameters = {"eta", "alpha", "beta", "F", "Omega"};
  spec->help = {"", "", "", "", ""};
  spec->defaults = {0.009, 1.0, -0.48, 0.007, 0.9};
  spec->omega = 4;
  spec->acceleration = &duffing_acceleration;
  spec->noise = {1.0};
  spec->record = R"({"kind": "python"})";
  return PythonModel1(spec);
}

}  // namespace

TEST_CASE("A function model of the paper's Duffing has its rates, Jacobian, orbits and Monte Carlo trials", "[function]") {
  const Duffing d;
  const PythonModel1 f = duffing_function_model();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Duffing::State y(u(rng), u(rng));
    const double t = 4.0 * u(rng);
    double fd[1];
    d.forcing(d.Omega * t, fd);
    Duffing::State dd;
    with_lanes(d, [&](const auto& lanes) { lanes.rates(fd, y, dd); });
    CHECK(drift(f, t, y) == dd);
    // Central differences against the exact Jacobian: O(h^2) with h = 1e-6 (1 + |x|).
    CHECK((f.jacobian(t, y) - d.jacobian(t, y)).norm() < 1e-8);
  }
  CHECK((f.linear_part() - d.linear_part()).norm() < 1e-8);  // the phase average cancels the forcing
  CHECK(f.diffusion() == d.diffusion());
  // Omega set as the member (as the frequency sweeps do) or as a parameter reaches the function,
  // and so does every other parameter: a function that returns Omega + 10 beta.
  auto spec = std::make_shared<FunctionModelSpec>(f.spec());
  spec->acceleration = [](const double*, double, const double* p, double* a) { a[0] = p[4] + 10.0 * p[2]; };
  PythonModel1 g(spec);
  const PythonModel1::State y0(0.1, 0.2);
  CHECK(drift(g, 0.0, y0)[1] == 0.9 + 10.0 * -0.48);
  g.Omega = 1.1;
  CHECK(drift(g, 0.0, y0)[1] == 1.1 + 10.0 * -0.48);
  set_parameter_value(g, 4, 1.3);
  set_parameter_value(g, 2, 0.25);
  CHECK(drift(g, 0.0, y0)[1] == 1.3 + 10.0 * 0.25);
  CHECK(get_parameter(g, "Omega") == 1.3);

  const EscapeProblem<Duffing> pd = make_escape_problem(d);
  const EscapeProblem<PythonModel1> pf = make_escape_problem(f);
  REQUIRE(pd.landscape.orbits.size() == 3);
  REQUIRE(pf.landscape.orbits.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(pd.landscape.orbits[i].name == pf.landscape.orbits[i].name);
    CHECK((pd.landscape.orbits[i].orbit.y0 - pf.landscape.orbits[i].orbit.y0).norm() < 1e-9);
    CHECK(pd.landscape.orbits[i].orbit.stability == pf.landscape.orbits[i].orbit.stability);
  }
  // The same rates bit for bit: the same trials, up to the orbit searches' rounding (their Newton
  // iterations use different Jacobians) in the starts.
  EnsembleSettings s;
  s.sigma = 0.006;
  s.trials = 200;
  s.periods = 2000;
  s.scheme = "euler-maruyama";
  s.seed = 20261225;
  s.threads = 2;
  s.dt = period(d) / 2048.0;
  const EnsembleRun a = run_ensemble(pd, s), b = run_ensemble(pf, s);
  REQUIRE(a.trials.size() == b.trials.size());
  int escaped = 0, same = 0;
  for (std::size_t i = 0; i < a.trials.size(); ++i) {
    same += a.trials[i].outcome == b.trials[i].outcome && a.trials[i].periods == b.trials[i].periods;
    escaped += a.trials[i].outcome == Outcome::escaped;
  }
  CHECK(same == int(a.trials.size()));
  CHECK(escaped > 50);
}

TEST_CASE("The compiled quintic beam of examples/own_model equals its equations written at run time", "[function]") {
  static_assert(check_system<QuinticBeam>());
  const QuinticBeam q;
  const nlohmann::json j = nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["x"],
    "parameters": {"eta": 0.009, "mu": 0.002, "alpha": 1.0, "beta": -0.48, "gamma": 0.1, "F": 0.007, "Omega": 0.9},
    "equations": {"v": "F*cos(theta) - eta*v - mu*x^2*v - alpha*x - beta*x^3 - gamma*x^5"}})JSON");
  const Polynomial1 p = model_from_json<Polynomial1>(j, "test");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const QuinticBeam::State y(u(rng), u(rng));
    const double t = 3.0 * u(rng);
    const double scale = 1.0 + drift(p, t, y).norm();
    CHECK((drift(q, t, y) - drift(p, t, y)).norm() < 1e-14 * scale);
    CHECK((q.jacobian(t, y) - p.jacobian(t, y)).norm() < 1e-13 * (1.0 + p.jacobian(t, y).norm()));
  }
  // The orbits shot from the same guesses (the header-only search: the library is not built for
  // the example's type).
  const Landscape<QuinticBeam> lq = compute_landscape(q);
  const Landscape<Polynomial1> lp = landscape_of(p, find_period_one_orbits(p, q.orbit_guesses()));
  REQUIRE(lq.orbits.size() >= 3);
  REQUIRE(lq.orbits.size() == lp.orbits.size());
  for (std::size_t i = 0; i < lq.orbits.size(); ++i) {
    CHECK((lq.orbits[i].orbit.y0 - lp.orbits[i].orbit.y0).norm() < 1e-9);
    CHECK(lq.orbits[i].orbit.stability == lp.orbits[i].orbit.stability);
  }
}

TEST_CASE("A run-time model's orbit search finds every attractor a brute-force forward integration finds", "[function]") {
  // Three wells (V = x^2/2 - x^4/4 + x^6/30: rest states 0, +-1.90, hilltops +-1.18), forced
  // near the outer wells' resonance: each holds orbits of its own, and large orbits span the wells.
  const nlohmann::json j = nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["x"],
    "parameters": {"eta": 0.05, "gamma": 0.2, "F": 0.12, "Omega": 1.5},
    "equations": {"v": "F*cos(theta) - eta*v - x + x^3 - gamma*x^5"}})JSON");
  const Polynomial1 p = model_from_json<Polynomial1>(j, "test");
  const Landscape<Polynomial1> l = continued_landscape(p);
  // The attractors: where trajectories from a grid of starts settle (noise-free RK4, 400 periods;
  // settled when the last period moves the phase-0 point by less than 1e-8).
  std::vector<Polynomial1::State> attractors;
  for (int a = 0; a < 13; ++a)
    for (int b = 0; b < 13; ++b) {
      Polynomial1::State y(-3.0 + 0.5 * a, -3.0 + 0.5 * b);
      y = flow(p, y, 0.0, 400, 256);
      const Polynomial1::State next = flow(p, y, 0.0, 1, 256);
      if (!next.allFinite() || (next - y).norm() > 1e-8) continue;
      bool known = false;
      for (const auto& e : attractors) known = known || (e - next).norm() < 1e-5;
      if (!known) attractors.push_back(next);
    }
  REQUIRE(attractors.size() >= 3);
  for (const auto& e : attractors) {
    double nearest = 1e9;
    for (const LandscapeOrbit<Polynomial1>& o : l.orbits)
      if (o.orbit.stability == Stability::stable) nearest = std::min(nearest, (o.orbit.y0 - e).norm());
    INFO("attractor at x = " << e[0] << ", v = " << e[1]);
    CHECK(nearest < 1e-6);
  }
}
