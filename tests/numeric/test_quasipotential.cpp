// The quasipotential against exact cases (the forced linear oscillator's field, the unforced
// oscillator's barrier 2 eta DeltaV), the two independent methods against each other, the paper's
// values at Omega = 0.9, and the model's symmetry (x, v, t) -> (-x, -v, t + T/2).
#include "escapade/models/duffing.hpp"
#include "escapade/quasipotential/quasipotential.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace escapade;

using State = Vector2;

namespace {

// The forced linear oscillator's periodic response x_p = a cos(Omega t) + b sin(Omega t).
struct LinearResponse {
  double a, b, omega;
  State at(double t) const {
    return {a * std::cos(omega * t) + b * std::sin(omega * t), omega * (-a * std::sin(omega * t) + b * std::cos(omega * t))};
  }
};

LinearResponse linear_response(const Duffing& m) {
  const double k = m.alpha - m.Omega * m.Omega, d = m.eta * m.Omega, det = k * k + d * d;
  return {m.F * k / det, m.F * d / det, m.Omega};
}

double relative(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

}  // namespace

TEST_CASE("forced linear oscillator: the quasipotential eta [w^2 (x - x_p)^2 + (v - x_p')^2] is exact",
          "[quasipotential]") {
  Duffing m;
  m.beta = 0.0;
  m.alpha = 1.3;  // w^2
  const LinearResponse xp = linear_response(m);
  const NoisySystem system = noisy_system(m);
  auto exact = [&](double t, const State& y) {
    const State d = y - xp.at(t);
    return m.eta * (m.alpha * d[0] * d[0] + d[1] * d[1]);
  };
  SECTION("the periodic Lyapunov solution is diag(1 / (2 eta w^2), 1 / (2 eta)) at every phase") {
    for (double fraction : {0.0, 0.37, 0.81}) {
      const OrbitFrame f = orbit_frame(system, xp.at(0.0), fraction * period(m));
      CHECK((f.point - xp.at(f.t)).norm() < 1e-10);
      CHECK(f.sigma(0, 0) == Approx(1.0 / (2.0 * m.eta * m.alpha)).epsilon(1e-8));
      CHECK(f.sigma(1, 1) == Approx(1.0 / (2.0 * m.eta)).epsilon(1e-8));
      CHECK(std::fabs(f.sigma(0, 1)) < 1e-8 * f.sigma(1, 1));
    }
  }
  SECTION("the action along characteristics equals the field where they stop") {
    // A 'basin' that the path leaves at a fixed time: the bisection then stops it there.
    for (const auto& launch : {std::pair<double, double>{0.3, 0.0}, {2.1, 1.7}, {4.4, 5.9}}) {
      const double t0 = launch.second / (2.0 * pi) * period(m), stop = t0 + 40.3 * period(m);
      const StartBasin before_stop = [stop](double t, const State&) { return t < stop; };
      ActionPlotSettings s;
      s.steps_per_period = 512;  // RK4's phase error over 40 periods: 3e-6 at 128 steps, / 256 here
      EscapePath path;
      const double action = launch_action(system, xp.at(0.0), before_stop, launch.first, launch.second, s, &path);
      CHECK(path.crossing_time == Approx(stop).epsilon(1e-6));
      // Grown from the launch level 1e-8 by about exp(eta * 40 T).
      CHECK(action > 10.0 * s.launch_level);
      CHECK(relative(action, exact(path.crossing_time, path.crossing_point)) < 1e-6);
      CHECK(relative(path.action.back(), action) < 1e-12);
    }
  }
}

TEST_CASE("unforced oscillator: the barrier is 2 eta DeltaV = 9.375e-3", "[quasipotential]") {
  Duffing m;
  m.F = 0.0;
  const double saddle = std::sqrt(m.alpha / -m.beta), barrier = 2.0 * m.eta * (0.25 * m.alpha * m.alpha / -m.beta);
  REQUIRE(barrier == Approx(9.375e-3).epsilon(1e-12));
  SECTION("direct minimisation") {
    const MinimumActionResult r = minimum_action(oscillator(m), State(0.0, 0.0), State(saddle, 0.0));
    CHECK(r.converged);
    CHECK(relative(r.barrier, barrier) < 1e-5);
  }
  SECTION("the action plot sees no crossing: without forcing the separatrix is invariant") {
    // The fluctuational path x'' = +eta x' - V'(x) is the damped motion reversed in time, so it
    // cannot cross the damped flow's separatrix: the first-crossing criterion needs the forcing.
    const double energy = 0.25 / -m.beta;
    const StartBasin in_well = [m, saddle, energy](double, const State& y0) {
      State y = y0;
      const double h = period(m) / 128;
      for (int k = 0; k < 100000; ++k) {
        const double e = 0.5 * y[1] * y[1] + 0.5 * y[0] * y[0] + 0.25 * m.beta * std::pow(y[0], 4);
        if (e < 0.9 * energy && std::fabs(y[0]) < saddle) return true;
        if (std::fabs(y[0]) > 1.5 * saddle && y[0] * y[1] > 0.0) return false;
        const State k1 = drift(m, 0.0, y), k2 = drift(m, 0.0, State(y + 0.5 * h * k1)),
                    k3 = drift(m, 0.0, State(y + 0.5 * h * k2)), k4 = drift(m, 0.0, State(y + h * k3));
        y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      return true;
    };
    ActionPlotSettings s;
    s.max_periods = 600;
    CHECK(std::isinf(launch_action(noisy_system(m), State(0.0, 0.0), in_well, 0.3, 0.0, s)));
  }
}

TEST_CASE("the paper's model at Omega = 0.9: both methods, both directions, the paper's values", "[quasipotential]") {
  const Duffing m;
  const Quasipotential<Duffing> down = quasipotential(m, Direction::high_to_low);
  const Quasipotential<Duffing> up = quasipotential(m, Direction::low_to_high);
  // The two methods share only the model.
  CHECK(relative(down.shooting.barrier, down.direct.barrier) < 1e-3);
  CHECK(relative(up.shooting.barrier, up.direct.barrier) < 1e-3);
  // The paper: 4.21e-5 and 2.82e-3, within 1%.
  CHECK(relative(down.barrier(), 4.21e-5) < 0.01);
  CHECK(relative(up.barrier(), 2.82e-3) < 0.01);
  CHECK(up.barrier() / down.barrier() > 60.0);  // "about 67 times larger"
  CHECK(down.direct.converged);
  CHECK(up.direct.converged);
  // The action plot's value is an upper bound (the action at a boundary point), the direct
  // method's a finite-horizon one: neither may undercut the other by more than the grid error.
  CHECK(down.shooting.barrier > down.direct.barrier * (1.0 - 1e-4));
  // The path ends where it crossed, with the action it reports.
  CHECK(relative(down.shooting.path.action.back(), down.shooting.barrier) < 1e-12);

  // Halving the step or the launch level moves the result by less than 1e-4 relative.
  ActionPlotSettings fine = QuasipotentialSettings{}.action_plot;
  fine.steps_per_period *= 2;
  ActionPlotSettings lower = QuasipotentialSettings{}.action_plot;
  lower.launch_level *= 0.5;
  const StartBasin basin = start_basin(m, down.start, down.destination, down.saddle);
  const NoisySystem system = noisy_system(m);
  // (The whole search again: the optimum sits at the edge of a jump in the objective, so one
  // launch at the old optimum may fall on the other side of it.)
  CHECK(relative(action_plot(system, down.start.y0, basin, fine).barrier, down.shooting.barrier) < 1e-4);
  const ActionPlotResult lowered = action_plot(system, down.start.y0, basin, lower);
  CHECK(relative(lowered.barrier, down.shooting.barrier) < 1e-4);
  MinimumActionSettings finer;
  finer.steps_per_period *= 2;
  const MinimumActionResult direct_fine = minimum_action(oscillator(m), down.start.y0, down.saddle.y0, finer);
  CHECK(relative(direct_fine.barrier, down.direct.barrier) < 1e-4);
}

TEST_CASE("symmetry (x, v, t) -> (-x, -v, t + T/2): launch phases psi and psi + pi give the same action",
          "[quasipotential]") {
  const Duffing m;
  const Quasipotential<Duffing> q = quasipotential(m, Direction::high_to_low, [] {
    QuasipotentialSettings s;
    s.shooting = s.direct = false;
    return s;
  }());
  const StartBasin basin = start_basin(m, q.start, q.destination, q.saddle);
  const NoisySystem system = noisy_system(m);
  const ActionPlotSettings s;
  for (const auto& launch : {std::pair<double, double>{0.4, 0.3}, {1.9, 2.2}, {5.0, 1.1}}) {
    const double a = launch_action(system, q.start.y0, basin, launch.first, launch.second, s);
    const double b = launch_action(system, q.start.y0, basin, launch.first + pi, launch.second + pi, s);
    REQUIRE(std::isfinite(a));
    CHECK(relative(b, a) < 1e-6);
  }
}
