// Arrays of coupled beams against what is known independently: uncoupled (kappa = 0) their period-1
// orbits are the products of the single beam's, with its multipliers; coupled, the two localised
// orbits of two identical beams are mirror images; the Jacobian is the rates' derivative and the
// linear part the model's linear terms; the noise has the asked variance and correlation; a second
// integrator (CVODES, adaptive and error-controlled) finds every orbit again with its multipliers.
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/models/duffing_array.hpp"
#include "escapade/core/orbit/landscape.hpp"
#include "escapade/orbit/cvodes_period_map.hpp"
#include "escapade/continuation/frequency_response.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace escapade;

namespace {

// The index of a fixed point of the period map, sign det(I - M); over all of them it sums to 1 for
// a dissipative map of R^n that carries a large ball into itself (Lefschetz), 1 per beam's product.
template <class S>
int index_sum(const std::vector<PeriodicOrbit<S>>& orbits) {
  int sum = 0;
  for (const auto& o : orbits) sum += (Matrix<S>::Identity() - o.monodromy).determinant() > 0 ? 1 : -1;
  return sum;
}

std::vector<double> moduli(const Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1>& mu) {
  std::vector<double> m;
  for (int i = 0; i < mu.size(); ++i) m.push_back(std::abs(mu[i]));
  std::sort(m.begin(), m.end());
  return m;
}

}  // namespace

TEST_CASE("Two uncoupled beams: 9 period-1 orbits, 4 stable, each the product of single-beam orbits", "[models][array]") {
  DuffingArray2 a;
  a.kappa = 0.0;
  const auto orbits = find_period_one_orbits(a);
  const auto single = find_period_one_orbits(a.beam(0));
  REQUIRE(single.size() == 3);  // the paper's beam at Omega = 0.9: low, saddle, high
  REQUIRE(orbits.size() == 9);
  int stable = 0;
  for (const auto& o : orbits) {
    stable += o.stability == Stability::stable;
    // Each beam sits on one of the single beam's orbits, and the multipliers are theirs together.
    std::vector<double> expected;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d beam(o.y0[i], o.y0[2 + i]);
      const auto match = std::find_if(single.begin(), single.end(), [&](const auto& s) { return (s.y0 - beam).norm() < 1e-8; });
      REQUIRE(match != single.end());
      for (int k = 0; k < 2; ++k) expected.push_back(std::abs(match->multipliers[k]));
    }
    std::sort(expected.begin(), expected.end());
    const std::vector<double> got = moduli(o.multipliers);
    for (std::size_t k = 0; k < 4; ++k) CHECK(got[k] == Approx(expected[k]).epsilon(1e-8));
  }
  CHECK(stable == 4);
  CHECK(index_sum(orbits) == 1);
  CHECK(index_sum(single) == 1);
}

TEST_CASE("Two coupled beams at kappa = 0.05: 7 orbits, 3 stable, the localised pair mirror images", "[models][array]") {
  const DuffingArray2 a;  // kappa = 0.05, Omega = 0.9
  const auto orbits = find_period_one_orbits(a);
  CHECK(orbits.size() == 7);
  CHECK(index_sum(orbits) == 1);
  std::vector<PeriodicOrbit<DuffingArray2>> stable;
  for (const auto& o : orbits)
    if (o.stability == Stability::stable) stable.push_back(o);
  REQUIRE(stable.size() == 3);
  // The in-phase low orbit (x1 = x2) and two localised ones, each the other with the beams swapped.
  const auto swapped = [](const DuffingArray2::State& y) { return DuffingArray2::State(y[1], y[0], y[3], y[2]); };
  int in_phase = 0, mirrored = 0;
  for (const auto& o : stable) {
    if (std::abs(o.y0[0] - o.y0[1]) < 1e-8) {
      ++in_phase;
      continue;
    }
    for (const auto& p : stable)
      if (&p != &o && (p.y0 - swapped(o.y0)).norm() < 1e-8) {
        ++mirrored;
        const std::vector<double> a_mu = moduli(o.multipliers), b_mu = moduli(p.multipliers);
        for (std::size_t k = 0; k < 4; ++k) CHECK(a_mu[k] == Approx(b_mu[k]).epsilon(1e-8));
      }
  }
  CHECK(in_phase == 1);
  CHECK(mirrored == 2);
}

TEST_CASE("The array's Jacobian is its rates' derivative; its linear part is its linear terms", "[models][array]") {
  DuffingArray3 a;
  a.ring = 1.0;
  a.delta = 0.02;
  a.gamma = 0.01;
  a.detune1 = 0.03;
  a.detune3 = -0.02;
  a.kappa = 0.07;
  DuffingArray3::State y;
  y << 0.3, -0.2, 0.5, 0.1, 0.4, -0.3;
  const auto rates = [&](const DuffingArray3::State& z) {
    double f[1];
    a.forcing(0.7, f);
    DuffingArray3::State dz;
    a.rates(f, z, dz);
    return dz;
  };
  const Eigen::Matrix<double, 6, 6> j = a.jacobian(0.0, y);
  for (int k = 0; k < 6; ++k) {
    DuffingArray3::State e = DuffingArray3::State::Zero();
    e[k] = 1e-6;
    const DuffingArray3::State column = (rates(y + e) - rates(y - e)) / 2e-6;
    for (int i = 0; i < 6; ++i) CHECK(j(i, k) == Approx(column[i]).margin(1e-8));
  }
  // Without the nonlinear terms and the forcing, f = L X.
  DuffingArray3 linear = a;
  linear.beta = linear.gamma = linear.delta = linear.F = 0.0;
  const DuffingArray3::State lin = linear.linear_part() * y, direct = [&] {
    double f[1];
    linear.forcing(0.0, f);
    DuffingArray3::State dz;
    linear.rates(f, y, dz);
    return dz;
  }();
  for (int i = 0; i < 6; ++i) CHECK(lin[i] == Approx(direct[i]).margin(1e-15));
  // The ring couples beams 1 and 3; a chain does not.
  CHECK(a.coupling_matrix()(0, 2) == Approx(0.07));
  a.ring = 0.0;
  CHECK(a.coupling_matrix()(0, 2) == 0.0);
}

TEST_CASE("Each beam's noise has unit variance, the asked share common to all", "[models][array]") {
  DuffingArray3 a;
  a.common = 0.3;
  const Eigen::Matrix<double, 6, 6> q = a.diffusion() * a.diffusion().transpose();
  for (int i = 0; i < 3; ++i) {
    CHECK(q(i, i) == 0.0);  // no noise on the displacements
    CHECK(q(3 + i, 3 + i) == Approx(1.0));
    for (int k = 0; k < 3; ++k)
      if (k != i) CHECK(q(3 + i, 3 + k) == Approx(0.3));
  }
}

TEST_CASE("The landscape names every orbit and checks that none is missing", "[models][array][landscape]") {
  SECTION("the paper's beam: high, low and saddle, the orbits the escape problem has always used") {
    const Duffing m;
    const Landscape<Duffing> l = compute_landscape(m);
    REQUIRE(l.orbits.size() == 3);
    CHECK(l.names() == std::vector<std::string>{"low", "saddle", "high"});
    CHECK(l.stable_names() == std::vector<std::string>{"low", "high"});
    CHECK(l.complete);
    const auto triple = bistable_attractors(find_period_one_orbits(m));
    REQUIRE(triple);
    CHECK((l.at("high").orbit.y0 - triple->high.y0).norm() == 0.0);
    CHECK(l.at("saddle").unstable_dimension == 1);
    CHECK(l.at("saddle").index == -1);
    // The amplitude per degree of freedom is the flow's first harmonic of q_0.
    CHECK(l.at("high").amplitudes[0] == Approx(l.at("high").orbit.amplitude).epsilon(1e-6));
    CHECK_THROWS_WITH(l.at("middle"), Catch::Contains("low (stable), saddle, high (stable)"));
  }
  SECTION("two coupled beams: the three stable orbits LL, HL and LH; HH has lost stability") {
    const DuffingArray2 a;
    const Landscape<DuffingArray2> l = compute_landscape(a);
    CHECK(l.complete);
    std::vector<std::string> stable = l.stable_names();
    std::sort(stable.begin(), stable.end());
    CHECK(stable == std::vector<std::string>{"HL", "LH", "LL"});
    CHECK(l.at("HH").unstable_dimension == 1);
    // The localised orbit: one beam high, the other low (the 0.81 and 0.16).
    CHECK(l.at("HL").amplitudes[0] == Approx(0.81).margin(0.02));
    CHECK(l.at("HL").amplitudes[1] == Approx(0.16).margin(0.02));
    CHECK(l.at("LH").amplitudes[0] == Approx(l.at("HL").amplitudes[1]).epsilon(1e-8));
  }
  SECTION("uncoupled: the nine products, named by their beams") {
    DuffingArray2 a;
    a.kappa = 0.0;
    const Landscape<DuffingArray2> l = compute_landscape(a);
    std::vector<std::string> names = l.names();
    std::sort(names.begin(), names.end());
    CHECK(names == std::vector<std::string>{"HH", "HL", "HS", "LH", "LL", "LS", "SH", "SL", "SS"});
    CHECK(l.at("SS").unstable_dimension == 2);
    CHECK(l.at("SS").index == 1);
    CHECK(l.complete);
  }
}

TEST_CASE("CVODES finds every orbit of two and three coupled beams again, with the same multipliers", "[models][array][cvodes]") {
  auto confirm = [](const auto& model) {
    const auto orbits = find_period_one_orbits(model);
    REQUIRE(!orbits.empty());
    for (const auto& rk4 : orbits) {
      // From a guess off the RK4 orbit: CVODES's own Newton must come back to it.
      auto guess = rk4.y0;
      guess[0] += 2e-3;
      guess[model.dof] -= 1e-3;
      const auto cv = shoot_cvodes(model, guess);
      REQUIRE(cv);
      CHECK((cv->y0 - rk4.y0).norm() < 1e-8);
      CHECK(cv->stability == rk4.stability);
      const std::vector<double> a = moduli(cv->multipliers), b = moduli(rk4.multipliers);
      for (std::size_t i = 0; i < a.size(); ++i) CHECK(std::fabs(a[i] - b[i]) < 1e-7);
      // Liouville: det M = exp(-N eta T) for N beams of linear damping eta.
      CHECK(std::fabs(cv->monodromy.determinant() - std::exp(-model.dof * model.eta * period(model))) < 1e-9);
    }
  };
  confirm(DuffingArray2{});
  DuffingArray3 three;
  three.kappa = 0.02;
  confirm(three);
}

TEST_CASE("Continuation in kappa from HH meets its pitchfork where a bisection on its multiplier puts it", "[models][array][continuation]") {
  // Two identical beams: HH's real multiplier passes +1 at a symmetry-breaking pitchfork, the
  // parameter going on (no fold). Second method: bisection in kappa on the largest multiplier of
  // the in-phase high orbit (x1 = x2, v1 = v2, the larger amplitude: near the pitchfork the
  // asymmetric saddles HS, SH come close to it, so it is told by its symmetry, not its name).
  auto hh_largest = [](double kappa) {
    DuffingArray2 a;
    a.kappa = kappa;
    const PeriodicOrbit<DuffingArray2>* hh = nullptr;
    const auto orbits = find_period_one_orbits(a);
    for (const auto& o : orbits)
      if (std::fabs(o.y0[0] - o.y0[1]) < 1e-8 && std::fabs(o.y0[2] - o.y0[3]) < 1e-8 && (!hh || o.amplitude > hh->amplitude))
        hh = &o;
    REQUIRE(hh);
    return std::abs(hh->multipliers[0]);
  };
  double lo = 0.0, hi = 0.005;
  REQUIRE(hh_largest(lo) < 1.0);
  REQUIRE(hh_largest(hi) > 1.0);
  while (hi - lo > 1e-7) (hh_largest(0.5 * (lo + hi)) > 1.0 ? hi : lo) = 0.5 * (lo + hi);
  DuffingArray2 a;
  a.kappa = 0.0;
  ContinuationSettings s;
  s.parameter = "kappa";
  s.lower = 0.0;
  s.upper = 0.005;
  s.start = "HH";
  const FrequencyResponse<DuffingArray2> r = continue_frequency_response(a, s);
  REQUIRE(r.branch_points.size() == 1);
  CHECK(r.folds.empty());
  CHECK(std::fabs(r.branch_points[0].value - 0.5 * (lo + hi)) < 1e-5);
  // The branch is HH's: both beams high and equal at the branch point.
  const auto& y = r.branch_points[0].orbit.y0;
  CHECK(std::fabs(y[0] - y[1]) < 1e-8);
  CHECK(r.branch_points[0].orbit.amplitude > 0.7);
}
