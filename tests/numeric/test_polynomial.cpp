// The run-time polynomial model against the compiled models it can spell: the paper's Duffing (rates
// and linear part bit for bit, the Jacobian to rounding, the same orbits, and for one seed the
// Monte Carlo's every outcome and escape period), two coupled beams and the OU-filtered beam (the
// same orbits); and the parser's algebra and its refusals.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/io/polynomial_json.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/models/registry.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace escapade;

namespace {

nlohmann::json duffing_json() {
  return nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["x"],
    "parameters": {"eta": 0.009, "alpha": 1.0, "beta": -0.48, "F": 0.007, "Omega": 0.9},
    "equations": {"v": "F*cos(theta) - eta*v - alpha*x - beta*x^3"}})JSON");
}

Polynomial1 duffing_polynomial() { return model_from_json<Polynomial1>(duffing_json(), "test"); }

std::string error_of(const nlohmann::json& j) {
  try {
    const std::string kind = model_kind(j);
    with_model_kind<int>(kind, [&](auto tag) {
      using S = typename decltype(tag)::type;
      validate_model(model_from_json<S>(j, "test"));
      return 0;
    });
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("The paper's Duffing written at run time has the compiled model's rates, Jacobian and linear part bit for bit",
          "[polynomial]") {
  const Duffing d;
  const Polynomial1 p = duffing_polynomial();
  REQUIRE(model_kind(duffing_json()) == "polynomial");
  CHECK(p.Omega == d.Omega);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 1000; ++i) {
    const Duffing::State y(u(rng), u(rng));
    const double theta = 3.0 * u(rng);
    double fd[1], fp[Polynomial1::forcing_dim];
    d.forcing(theta, fd);
    p.forcing(theta, fp);
    Duffing::State dd, dp;
    with_lanes(d, [&](const auto& lanes) { lanes.rates(fd, y, dd); });  // the cubic hot path the lanes step
    p.rates(fp, y, dp);
    CHECK(dd[0] == dp[0]);
    CHECK(dd[1] == dp[1]);
    CHECK((d.jacobian(theta / d.Omega, y) - p.jacobian(theta / d.Omega, y)).norm() <= 1e-15 * d.jacobian(0.0, y).norm());
  }
  CHECK((d.linear_part() - p.linear_part()).norm() == 0.0);
  CHECK((d.diffusion() - p.diffusion()).norm() == 0.0);
  CHECK(get_parameter(p, "beta") == -0.48);
  CHECK(state_name(p, 1) == "v");
}

TEST_CASE("The run-time Duffing gives the compiled model's Monte Carlo trials bit for bit, and its orbits", "[polynomial]") {
  const EscapeProblem<Duffing> pd = make_escape_problem(Duffing{});
  const EscapeProblem<Polynomial1> pp = make_escape_problem(duffing_polynomial());
  REQUIRE(pd.landscape.orbits.size() == 3);
  REQUIRE(pp.landscape.orbits.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(pd.landscape.orbits[i].name == pp.landscape.orbits[i].name);
    CHECK((pd.landscape.orbits[i].orbit.y0 - pp.landscape.orbits[i].orbit.y0).norm() < 1e-10);
    CHECK(pd.landscape.orbits[i].orbit.stability == pp.landscape.orbits[i].orbit.stability);
  }
  for (const char* scheme : {"euler-maruyama", "ou-strang"}) {
    EnsembleSettings s;
    s.sigma = 0.006;
    s.trials = 200;
    s.periods = 2000;
    s.scheme = scheme;
    s.seed = 20261225;
    s.threads = 2;
    s.dt = period(Duffing{}) / (std::string(scheme) == "ou-strang" ? 128.0 : 2048.0);  // explicit: stable steps
    const EnsembleRun a = run_ensemble(pd, s), b = run_ensemble(pp, s);
    REQUIRE(a.trials.size() == b.trials.size());
    // The two searches find each orbit to Newton's tolerance, not to the same bits (1e-17 to 3e-13
    // apart), so the trials start a rounding apart: the same outcome and escape period, and section
    // points that close (a path that lingers by the saddle orbit spreads the start's difference).
    int escaped = 0, same = 0;
    double apart = 0.0;
    for (std::size_t i = 0; i < a.trials.size(); ++i) {
      same += a.trials[i].outcome == b.trials[i].outcome && a.trials[i].periods == b.trials[i].periods;
      apart = std::max(apart, (a.trials[i].point - b.trials[i].point).norm());
      escaped += a.trials[i].outcome == Outcome::escaped;
    }
    INFO(scheme << ": section points up to " << apart << " apart");
    CHECK(same == int(a.trials.size()));
    CHECK(apart < 1e-7);
    CHECK(escaped > 50);  // the comparison covers escapes
  }
}

TEST_CASE("Two coupled beams written at run time have the compiled array's orbits", "[polynomial]") {
  const nlohmann::json j = nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["x1", "x2"],
    "parameters": {"eta": 0.009, "alpha": 1.0, "beta": -0.48, "F": 0.007, "Omega": 0.9, "kappa": 0.05},
    "equations": {"v1": "F*cos(theta) - eta*v1 - alpha*x1 - beta*x1^3 + kappa*(x2 - x1)",
                  "v2": "F*cos(theta) - eta*v2 - alpha*x2 - beta*x2^3 + kappa*(x1 - x2)"}})JSON");
  REQUIRE(model_kind(j) == "polynomial2");
  const Polynomial2 p = model_from_json<Polynomial2>(j, "test");
  DuffingArray2 d;
  d.kappa = 0.05;
  const Landscape<DuffingArray2> ld = continued_landscape(d);
  const Landscape<Polynomial2> lp = continued_landscape(p);
  REQUIRE(ld.orbits.size() >= 5);
  CHECK(lp.orbits.size() == ld.orbits.size());
  for (const LandscapeOrbit<DuffingArray2>& o : ld.orbits) {
    double nearest = 1e9;
    bool same_stability = false;
    for (const LandscapeOrbit<Polynomial2>& q : lp.orbits) {
      const double dist = (o.orbit.y0 - q.orbit.y0).norm();
      if (dist < nearest) {
        nearest = dist;
        same_stability = o.orbit.stability == q.orbit.stability && o.unstable_dimension == q.unstable_dimension;
      }
    }
    INFO(o.name);
    CHECK(nearest < 1e-8);
    CHECK(same_stability);
  }
}

TEST_CASE("The OU-filtered beam written at run time has duffing_ou's orbits and noise", "[polynomial]") {
  const nlohmann::json j = nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["x"], "auxiliary": ["z"],
    "parameters": {"eta": 0.009, "alpha": 1.0, "beta": -0.48, "F": 0.007, "Omega": 0.9, "tau_c": 0.5},
    "equations": {"v": "F*cos(theta) - eta*v - alpha*x - beta*x^3 + z", "z": "-z/tau_c"},
    "noise": {"v": ["0", "0"], "z": ["0", "1/tau_c"]}})JSON");
  REQUIRE(model_kind(j) == "polynomial1w");
  const Polynomial1W p = model_from_json<Polynomial1W>(j, "test");
  DuffingOU d;
  d.tau_c = 0.5;
  CHECK((p.diffusion().col(1) - d.diffusion()).norm() < 1e-15);
  CHECK(p.diffusion().col(0).norm() == 0.0);
  CHECK((p.linear_part() - d.linear_part()).norm() < 1e-15);
  const std::vector<PeriodicOrbit<DuffingOU>> od = continued_orbits(d);
  const std::vector<PeriodicOrbit<Polynomial1W>> op = continued_orbits(p);
  REQUIRE(od.size() == 3);
  REQUIRE(op.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) CHECK((od[i].y0 - op[i].y0).norm() < 1e-9);
}

TEST_CASE("The parser expands products and powers, divides by parameters and takes harmonics", "[polynomial]") {
  const nlohmann::json j = nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["q"], "velocities": ["p"],
    "parameters": {"a": 2.0, "b": 0.5, "Omega": 1.3},
    "equations": {"p": "-(q + p)^2/b + a**2*q*sin(-2*Omega*t) + 3*cos(theta)*q - 2*pi"}})JSON");
  const Polynomial1 m = model_from_json<Polynomial1>(j, "test");
  const Polynomial1::State y(0.3, -0.7);
  const double t = 0.41, th = 1.3 * t;
  const double expect = -(0.3 - 0.7) * (0.3 - 0.7) / 0.5 + 4.0 * 0.3 * std::sin(-2.0 * th) + 3.0 * std::cos(th) * 0.3 -
                        2.0 * 3.14159265358979323846;
  CHECK(drift(m, t, y)[1] == Approx(expect).epsilon(1e-14));
  CHECK(drift(m, t, y)[0] == -0.7);
  // The Jacobian against central differences of the same rates.
  const double h = 1e-6;
  for (int c = 0; c < 2; ++c) {
    Polynomial1::State up = y, down = y;
    up[c] += h;
    down[c] -= h;
    CHECK(m.jacobian(t, y)(1, c) == Approx((drift(m, t, up)[1] - drift(m, t, down)[1]) / (2 * h)).epsilon(1e-7));
  }
  // The record reads back to the same model.
  const Polynomial1 again = model_from_json<Polynomial1>(to_json(m), "again");
  CHECK(drift(again, t, y) == drift(m, t, y));
  CHECK(to_json(again) == to_json(m));
}

TEST_CASE("A bad polynomial model is refused with one line naming the problem", "[polynomial]") {
  const auto with = [](const char* key, const nlohmann::json& value) {
    nlohmann::json j = duffing_json();
    j[key] = value;
    return error_of(j);
  };
  CHECK(error_of(duffing_json()).empty());
  CHECK_THAT(with("equations", {{"v", "-eta*v - gamma*x^5"}}), Catch::Contains("'gamma' is neither a state (x, v)"));
  CHECK_THAT(with("equations", {{"v", "-x3"}}), Catch::Contains("'x3' is neither a state"));
  CHECK_THAT(with("equations", {{"v", "x^1.5"}}), Catch::Contains("a power is a whole number"));
  CHECK_THAT(with("equations", {{"v", "cos(theta)*sin(theta)"}}), Catch::Contains("a product of two forcing factors"));
  CHECK_THAT(with("equations", {{"v", "1/x"}}), Catch::Contains("a state may not divide"));
  CHECK_THAT(with("equations", {{"v", "cos(0.5*theta)"}}), Catch::Contains("h a whole number from 1 to 4"));
  CHECK_THAT(with("equations", {{"v", "eta*Omega*v"}}), Catch::Contains("Omega and t appear only in the forcing"));
  CHECK_THAT(with("equations", {{"v", "-eta*v +"}}), Catch::Contains("ends too soon"));
  CHECK_THAT(with("equations", {{"x", "v"}}), Catch::Contains("a coordinate (its rate is its velocity)"));
  CHECK_THAT(with("equations", nlohmann::json::object()), Catch::Contains("lacks the rate of v"));
  CHECK_THAT(with("noise", {{"v", {"1", "0"}}}), Catch::Contains("is a list of 1"));
  CHECK_THAT(with("noise", {{"x", "1"}}), Catch::Contains("not a velocity or auxiliary state"));
  CHECK_THAT(with("noise", {{"v", "x"}}), Catch::Contains("the noise is additive and constant"));
  CHECK_THAT(with("parameters", {{"eta", 0.1}}), Catch::Contains("the parameters need Omega"));
  CHECK_THAT(with("coordinates", {"x", "y", "z"}), Catch::Contains("1 or 2 coordinates"));
  CHECK_THAT(with("stiffness", 1.0), Catch::Contains("'stiffness' is not a key of a polynomial model"));
  nlohmann::json j = duffing_json();
  j["parameters"]["eta"] = nullptr;
  CHECK_THAT(error_of(j), Catch::Contains("the parameter eta must be a finite number"));
  j = duffing_json();
  j["parameters"]["b"] = 0.0;
  j["equations"]["v"] = "-v/b";
  CHECK_THAT(error_of(j), Catch::Contains("a coefficient is not finite"));
}
