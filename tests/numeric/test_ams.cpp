// Adaptive multilevel splitting: the probability and the rate of an Ornstein-Uhlenbeck process
// against their closed forms (scale function, mean first passage time), reproducibility for any
// thread count, and the oscillator's escape rate against direct Monte Carlo and across two scores.
#include "escapade/mc/ensemble.hpp"
#include "escapade/statistics/distributions.hpp"
#include "escapade/models/duffing.hpp"
#include "escapade/rare/ams.hpp"
#include "escapade/rare/rare_event.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

using namespace escapade;

namespace {

// dX = -X dt + sqrt(2 eps) dW sampled every h by its exact transition, X' = X e^-h + sqrt(eps (1 - e^-2h)) z:
// a chain of the AMS concept, A = {x <= a}, B = {x >= b}, score x.
struct OuChain {
  using State = double;
  static constexpr int lanes = noise_lanes;
  double eps = 1.0, h = 2.5e-4, a = 1.0, b = 6.0, x0 = 0.0;

  class Block {
   public:
    Block(const OuChain& c, std::uint64_t key)
        : key_(key), decay_(std::exp(-c.h)), spread_(std::sqrt(c.eps * -std::expm1(-2.0 * c.h))) {
      for (int l = 0; l < lanes; ++l) start(l, 0, 0.0);
    }
    void start(int l, std::uint32_t id, double y) {
      id_[l] = id;
      step_[l] = 0;
      x_[l] = y;
    }
    void advance() {
      double z[4 * lanes];
      fill_normals<lanes>(key_, id_, step_, Stream::sde, 0, 1, z);  // draw 0 of "period" = step since start
      for (int l = 0; l < lanes; ++l) {
        x_[l] = x_[l] * decay_ + spread_ * z[l];
        ++step_[l];
      }
    }
    double state(int l) const { return x_[l]; }

   private:
    std::uint64_t key_;
    double decay_, spread_;
    std::uint32_t id_[lanes], step_[lanes];
    double x_[lanes];
  };

  double start_point() const { return x0; }
  Region region(double y) const { return y <= a ? Region::start : y >= b ? Region::target : Region::none; }
  double score(double y) const { return y; }
};

// Composite Simpson's rule on n (even) intervals.
double simpson(const std::function<double(double)>& f, double lo, double hi, int n = 20000) {
  const double dx = (hi - lo) / n;
  double sum = f(lo) + f(hi);
  for (int i = 1; i < n; ++i) sum += f(lo + i * dx) * (i % 2 ? 4.0 : 2.0);
  return sum * dx / 3.0;
}

// A barrier watched every h instead of continuously acts as one moved away by 0.5826 sigma sqrt(h)
// (Broadie, Glasserman & Kou 1997), sigma = sqrt(2 eps) the process's noise.
double monitoring_shift(const OuChain& c) { return 0.5826 * std::sqrt(2.0 * c.eps * c.h); }

}  // namespace

TEST_CASE("AMS gives the Ornstein-Uhlenbeck probability of reaching b before a at p ~ 1e-7", "[rare]") {
  OuChain c;  // a = 1, start 1.5, b = 6
  AmsSettings s;
  s.replicas = 100;
  s.kill = 5;
  s.seed = 20261215;
  const int runs = 12;
  std::vector<double> p;
  for (int r = 0; r < runs; ++r) p.push_back(ams_splitting(c, std::vector<double>(100, 1.5), s, std::uint32_t(r)).probability);
  const RunMean m = run_mean(p);
  // The scale function s(x) = int exp(U / eps), U = x^2 / 2: p = (s(x0) - s(a)) / (s(b) - s(a)), both
  // barriers moved for the discrete watch.
  const double d = monitoring_shift(c);
  auto scale = [&](double x) { return simpson([&](double y) { return std::exp(y * y / (2.0 * c.eps)); }, 0.0, x); };
  const double exact = (scale(1.5) - scale(c.a - d)) / (scale(c.b + d) - scale(c.a - d));
  INFO("AMS " << m.value << " +- " << m.standard_error << ", closed form " << exact);
  CHECK(exact > 5e-8);
  CHECK(exact < 2e-7);
  CHECK(m.lower <= exact);
  CHECK(exact <= m.upper);
  CHECK(m.standard_error < 0.15 * m.value);  // the interval is a sharp test, not a wide net
}

TEST_CASE("AMS gives the Ornstein-Uhlenbeck rate of reaching b against the mean first passage time", "[rare]") {
  OuChain c;
  c.b = 5.0;
  c.x0 = 0.0;
  AmsSettings s;
  s.replicas = 100;
  s.kill = 5;
  s.runs = 12;
  s.burn_in = std::int64_t(3.0 / c.h);
  s.seed = 77;
  const AmsResult r = ams_rate(c, s);
  // T(0 -> b) = (1/eps) int_0^b e^{U(y)/eps} int_-inf^y e^{-U(z)/eps} dz dy, the inner integral
  // sqrt(2 pi eps) Phi(y / sqrt(eps)); the rate per step is h / T.
  const double b = c.b + monitoring_shift(c);
  const double T = simpson([&](double y) {
    return std::exp(y * y / (2.0 * c.eps)) * std::sqrt(2.0 * pi * c.eps) * 0.5 * std::erfc(-y / std::sqrt(2.0 * c.eps));
  }, 0.0, b) / c.eps;
  const double exact = c.h / T;
  INFO("AMS rate per step " << r.rate.value << " +- " << r.rate.standard_error << ", closed form " << exact
                            << "; p " << r.probability.value << ", nu " << r.excursion_rate.value);
  CHECK(r.probability.value < 1e-5);
  CHECK(r.rate.lower <= exact);
  CHECK(exact <= r.rate.upper);
  CHECK(r.rate.standard_error < 0.15 * r.rate.value);
}

TEST_CASE("AMS runs are bitwise identical for 1 and 2 threads", "[rare]") {
  OuChain c;
  c.b = 4.0;
  AmsSettings s;
  s.replicas = 40;
  s.kill = 3;
  s.runs = 5;
  s.burn_in = 1000;
  s.threads = 1;
  const AmsResult one = ams_rate(c, s);
  s.threads = 2;
  const AmsResult two = ams_rate(c, s);
  for (int i = 0; i < s.runs; ++i) {
    CHECK(one.runs[i].probability == two.runs[i].probability);
    CHECK(one.runs[i].rate == two.runs[i].rate);
    CHECK(one.runs[i].steps == two.runs[i].steps);
    CHECK(one.runs[i].probability > 0.0);
  }
  CHECK(one.runs[0].probability != one.runs[1].probability);  // the runs are independent
}

TEST_CASE("AMS runs shared out by a schedule in two parts give the one-call result to the bit", "[rare]") {
  // escape_rate's checkpoints and MPI processes: runs in any split, in any order, merged by index.
  OuChain c;
  c.b = 4.0;
  AmsSettings s;
  s.replicas = 40;
  s.kill = 3;
  s.runs = 6;
  s.first_run = 10;
  s.burn_in = 1000;
  const AmsResult whole = ams_rate(c, s);
  std::vector<AmsRun> seen;
  std::vector<AmsRun> merged;
  for (const std::vector<std::uint32_t>& part : {std::vector<std::uint32_t>{15, 11, 13}, std::vector<std::uint32_t>{10, 12, 14}}) {
    AmsSchedule schedule;
    schedule.runs = part;
    schedule.finished = [&](const AmsRun& r) { seen.push_back(r); };
    const AmsResult r = ams_rate(c, s, nullptr, &schedule);
    CHECK(r.runs.size() == part.size());
    merged.insert(merged.end(), r.runs.begin(), r.runs.end());
  }
  CHECK(seen.size() == 6);
  const AmsResult again = ams_estimate(merged, false);
  REQUIRE(again.runs.size() == whole.runs.size());
  for (std::size_t i = 0; i < whole.runs.size(); ++i) {
    CHECK(again.runs[i].run == 10 + i);
    CHECK(again.runs[i].rate == whole.runs[i].rate);
    CHECK(again.runs[i].steps == whole.runs[i].steps);
  }
  CHECK(again.rate.value == whole.rate.value);
  CHECK(again.rate.standard_error == whole.rate.standard_error);
  CHECK(again.probability.value == whole.probability.value);
  CHECK(again.steps == whole.steps);
}

namespace {
RareEventSettings splitting(double sigma, const std::string& score, int replicas, int runs) {
  RareEventSettings s;
  s.sigma = sigma;
  s.score = score;
  s.ams.replicas = replicas;
  s.ams.kill = replicas / 20;
  s.ams.runs = runs;
  s.ams.seed = 20261215;
  return s;
}
// The half-width of a 95% interval as a standard error.
double standard_error(double lower, double upper) { return (upper - lower) / (2.0 * 1.96); }
}  // namespace

TEST_CASE("Splitting agrees with direct Monte Carlo high to low at Omega = 0.9 and sigma = 0.004", "[rare]") {
  const EscapeProblem<Duffing> p = make_escape_problem(Duffing{});
  EnsembleSettings mc;
  mc.sigma = 0.004;
  mc.trials = 400;
  mc.periods = 40000;
  mc.seed = 5;
  const EnsembleRun run = run_ensemble(p, mc);
  StatisticsSettings o;
  o.horizon = mc.periods;
  o.slowest_multiplier = std::abs(p.start_orbit().multipliers[0]);
  const RateEstimate direct = escape_statistics(run.trials, o).rate;
  const RareEventResult<Duffing> r = rare_event_rate(p, splitting(0.004, "quasipotential", 100, 10));
  const double se = std::hypot(standard_error(direct.lower, direct.upper), r.ams.rate.standard_error);
  INFO("direct " << direct.rate << " [" << direct.lower << ", " << direct.upper << "], splitting " << r.ams.rate.value
                 << " +- " << r.ams.rate.standard_error << ", p " << r.ams.probability.value);
  CHECK(direct.events > 300);
  CHECK(std::abs(r.ams.rate.value - direct.rate) <= 1.96 * se);
}

TEST_CASE("Two score functions give the same rate at sigma = 0.002 out of direct Monte Carlo reach", "[rare]") {
  const EscapeProblem<Duffing> p = make_escape_problem(Duffing{});
  const RareEventResult<Duffing> q = rare_event_rate(p, splitting(0.002, "quasipotential", 200, 10));
  const RareEventResult<Duffing> d = rare_event_rate(p, splitting(0.002, "distance", 200, 10));
  const double se = std::hypot(q.ams.rate.standard_error, d.ams.rate.standard_error);
  INFO("quasipotential " << q.ams.rate.value << " +- " << q.ams.rate.standard_error << ", distance " << d.ams.rate.value
                         << " +- " << d.ams.rate.standard_error);
  CHECK(q.ams.rate.value < 1e-4);  // 1e4 periods or more per escape and per trial
  CHECK(std::abs(q.ams.rate.value - d.ams.rate.value) <= 1.96 * se);
  CHECK(q.covariance_source == "periodic-lyapunov");
}
