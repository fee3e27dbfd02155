// The Monte Carlo escape engine: reproducibility (threads, replay), the safety of the escape
// criterion, and the escape-time distribution against an independent implementation's figure.
#include <string>
#include "escapade/mc/ensemble.hpp"
#include "escapade/statistics/summary.hpp"
#include "escapade/models/duffing.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace escapade;

using State = Duffing::State;

namespace {
EnsembleSettings quick(double sigma, std::uint32_t trials, std::int64_t periods) {
  EnsembleSettings s;
  s.sigma = sigma;
  s.trials = trials;
  s.periods = periods;
  s.dt = 1e-3;
  s.seed = 20261213;
  return s;
}
}  // namespace

TEST_CASE("The same seed gives bitwise-identical trials with 1 and 2 threads", "[mc]") {
  const EscapeProblem<Duffing> p = make_escape_problem(Duffing{});
  EnsembleSettings s = quick(0.012, 37, 120);  // 37: the last block is partly filled
  s.threads = 1;
  const EnsembleRun one = run_ensemble(p, s);
  s.threads = 2;
  const EnsembleRun two = run_ensemble(p, s);
  REQUIRE(one.trials.size() == 37);
  int escaped = 0;
  for (std::size_t i = 0; i < one.trials.size(); ++i) {
    CHECK(one.trials[i].trial == i);
    CHECK(one.trials[i].outcome == two.trials[i].outcome);
    CHECK(one.trials[i].periods == two.trials[i].periods);
    REQUIRE(one.trials[i].point.size() == Duffing::dim);
    REQUIRE(two.trials[i].point.size() == Duffing::dim);
    CHECK(one.trials[i].point == two.trials[i].point);  // x and v, bit for bit
    escaped += one.trials[i].outcome == Outcome::escaped;
  }
  CHECK(escaped > 0);  // the comparison covers escapes, not only censored trials
}

TEST_CASE("A replayed trial matches its row in the ensemble", "[mc]") {
  const EscapeProblem<Duffing> p = make_escape_problem(Duffing{});
  EnsembleSettings s = quick(0.012, 40, 120);
  s.first_trial = 1000;
  const EnsembleRun run = run_ensemble(p, s);
  for (std::uint32_t i : {0u, 17u, 39u}) {
    const TrialReplay<Duffing> r = replay_trial(p, s, 1000 + i);
    const TrialResult& row = run.trials[i];
    CHECK(r.result.trial == row.trial);
    CHECK(r.result.outcome == row.outcome);
    CHECK(r.result.periods == row.periods);
    REQUIRE(r.result.point.size() == row.point.size());
    CHECK(r.result.point == row.point);  // x and v
    CHECK(r.section_points.size() == std::size_t(row.periods));
    CHECK(r.section_points.back() == State(row.point));
  }
}

TEST_CASE("Every state declared escaped goes on to the destination under the noise-free flow", "[mc]") {
  for (const std::string start : {"high", "low"}) {
    const EscapeProblem<Duffing> p = make_escape_problem(Duffing{}, {start});
    REQUIRE(p.capture_check.safe);
    // Low -> high needs much more noise (its barrier is about 67 times higher).
    EnsembleSettings s = quick(start == "high" ? 0.012 : 0.06, 128, 300);
    const EnsembleRun run = run_ensemble(p, s);
    int escaped = 0;
    for (const TrialResult& t : run.trials) {
      if (t.outcome != Outcome::escaped) continue;
      ++escaped;
      const State end = flow(p.model, State(t.point), 0.0, 800, 256);
      CHECK((end - p.destination_orbit().y0).norm() < 1e-3);
    }
    CHECK(escaped >= 10);
  }
}

TEST_CASE("Strong noise makes trials run away: diverged, with a finite last point", "[mc]") {
  const EscapeProblem<Duffing> p = make_escape_problem(Duffing{});
  const EnsembleRun run = run_ensemble(p, quick(0.15, 32, 200));
  int diverged = 0;
  for (const TrialResult& t : run.trials) {
    REQUIRE(t.point.size() == Duffing::dim);
    CHECK(std::isfinite(t.point[0]));
    CHECK(std::isfinite(t.point[1]));
    if (t.outcome != Outcome::diverged) continue;
    ++diverged;
    CHECK(std::fabs(t.point[0]) <= p.detector.divergence_bound);
    // Its replay ends at that point, one period before the run-away was seen.
    const TrialReplay<Duffing> r = replay_trial(p, quick(0.15, 1, 200), t.trial);
    CHECK(r.result.outcome == Outcome::diverged);
    CHECK(r.section_points.size() == std::size_t(t.periods - 1));
  }
  CHECK(diverged > 0);
}

TEST_CASE("A capture ball reaching past the basin boundary is reported unsafe", "[mc]") {
  const Duffing m;
  const auto a = bistable_attractors(find_period_one_orbits(m));
  REQUIRE(a);
  // A ball around the low attractor that contains the saddle's section point cannot be safe.
  const CaptureBall<Duffing> too_big{a->low.y0, 1.2 * (a->saddle.y0 - a->low.y0).norm()};
  CHECK_FALSE(check_capture(m, too_big).safe);
}

TEST_CASE("Omega without bistability is refused", "[mc]") {
  CHECK_THROWS_AS(make_escape_problem(Duffing{{0.009, 1.0, -0.48, 0.007, 0.7}}),
                  std::invalid_argument);
}

TEST_CASE("Median escape at sigma = 0.008 agrees with an independent implementation", "[mc][slow]") {
  // Reference: an independent implementation with capture radius 0.3 around the low attractor,
  // dt = 1e-4, 400 trials: median 92 periods, 95% interval 86 to 101. Both medians carry sampling
  // error; they must agree within the two intervals combined in quadrature.
  const EscapeProblem<Duffing> p = make_escape_problem(Duffing{}, {"high", {}, 0.3});
  REQUIRE(p.capture_check.safe);
  EnsembleSettings s;
  s.sigma = 0.008;
  s.trials = 400;
  s.periods = 2000;
  s.scheme = "euler-maruyama";  // the reference's scheme and step
  s.dt = 1e-4;
  s.seed = 8;
  const EnsembleRun run = run_ensemble(p, s);
  const QuantileEstimate median = survival_quantile(kaplan_meier(run.trials), 0.5);
  REQUIRE(median.reached);
  const double ours = 0.5 * (median.upper - median.lower), theirs = 0.5 * (101.0 - 86.0);
  INFO("median " << median.value << " [" << median.lower << ", " << median.upper << "]");
  CHECK(std::fabs(median.value - 92.0) < std::hypot(ours, theirs));
}
