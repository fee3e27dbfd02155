// Escape-time statistics against independent values: textbook definitions worked by hand, closed
// forms of the distributions, and coverage of the confidence intervals on simulated exponential
// escape times. The simulated data come from Philox words, so they are the same on every standard
// library.
#include "escapade/statistics/barrier_fit.hpp"
#include "escapade/statistics/destinations.hpp"
#include "escapade/statistics/distributions.hpp"
#include "escapade/statistics/summary.hpp"

#include "escapade/core/rng/normal_stream.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace escapade;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TrialResult trial(Outcome outcome, std::int64_t periods) {
  TrialResult t;
  t.outcome = outcome;
  t.periods = periods;
  return t;
}

// Uniforms in (0, 1) from consecutive Philox words of one (seed, replication) key.
class TestUniforms {
 public:
  TestUniforms(std::uint64_t seed, std::uint32_t replication) : seed_(seed), replication_(replication) {}
  double next() {
    if (used_ == 4) {
      block_ = philox_block(seed_, replication_, Stream::initial_state, counter_++);
      used_ = 0;
    }
    return (double(block_.v[used_++]) + 0.5) * 0x1p-32;
  }

 private:
  std::uint64_t seed_;
  std::uint32_t replication_;
  std::uint64_t counter_ = 0;
  r123::Philox4x32::ctr_type block_{};
  int used_ = 4;
};

// n trials whose escape time is exponential with `rate` per period, seen at the first section
// crossing after it (period ceil(T)), and censored at the horizon when that is later.
std::vector<TrialResult> exponential_trials(int n, double rate, std::int64_t horizon, std::uint64_t seed,
                                            std::uint32_t replication) {
  TestUniforms uniforms(seed, replication);
  std::vector<TrialResult> trials;
  for (int i = 0; i < n; ++i) {
    const double t = -std::log(uniforms.next()) / rate;
    const auto period = std::max<std::int64_t>(1, std::int64_t(std::ceil(t)));
    trials.push_back(period <= horizon ? trial(Outcome::escaped, period) : trial(Outcome::censored, horizon));
    trials.back().trial = std::uint32_t(i);
  }
  return trials;
}

// Coverage of a nominal 95% interval in 200 replications is Binomial(200, 0.95): mean 190,
// sd sqrt(200 * 0.95 * 0.05) = 3.08, so the 3-sigma band is [180.8, 199.2], i.e. 181 .. 199.
constexpr int replications = 200;
constexpr int coverage_low = 181, coverage_high = 199;

// The hand-worked sample: (period, outcome), deliberately unsorted, with ties of events, of an
// event and a censoring, and a diverged trial (censored) tied with events.
std::vector<TrialResult> hand_sample() {
  return {trial(Outcome::escaped, 5),  trial(Outcome::censored, 2), trial(Outcome::escaped, 2),
          trial(Outcome::censored, 7), trial(Outcome::escaped, 3),  trial(Outcome::diverged, 5),
          trial(Outcome::escaped, 8),  trial(Outcome::censored, 4), trial(Outcome::escaped, 2),
          trial(Outcome::escaped, 5)};
}

}  // namespace

TEST_CASE("Kaplan-Meier follows the product-limit definition on a hand-worked sample", "[statistics]") {
  // Sorted: 2 (e, e, c), 3 (e), 4 (c), 5 (e, e, d), 7 (c), 8 (e). At risk at t: those with time >= t.
  const SurvivalCurve km = kaplan_meier(hand_sample());
  const double s2 = 1.0 - 2.0 / 10, s3 = s2 * (1.0 - 1.0 / 7), s5 = s3 * (1.0 - 2.0 / 5), s8 = s5 * (1.0 - 1.0 / 1);
  const double g2 = 2.0 / (10 * 8), g3 = g2 + 1.0 / (7 * 6), g5 = g3 + 2.0 / (5 * 3);  // Greenwood sums

  CHECK(km.time == std::vector<double>{0, 2, 3, 5, 8});
  CHECK(km.at_risk == std::vector<int>{10, 10, 7, 5, 1});
  CHECK(km.events == std::vector<int>{0, 2, 1, 2, 1});
  const std::vector<double> survival{1.0, s2, s3, s5, s8};
  const std::vector<double> std_error{0.0, s2 * std::sqrt(g2), s3 * std::sqrt(g3), s5 * std::sqrt(g5), 0.0};
  REQUIRE(km.survival.size() == survival.size());
  for (std::size_t i = 0; i < survival.size(); ++i) {
    CHECK(km.survival[i] == Approx(survival[i]).margin(1e-15));
    CHECK(km.std_error[i] == Approx(std_error[i]).margin(1e-15));
  }

  SECTION("a diverged trial counts exactly as a censored one") {
    std::vector<TrialResult> as_censored = hand_sample();
    for (auto& t : as_censored)
      if (t.outcome == Outcome::diverged) t.outcome = Outcome::censored;
    const SurvivalCurve other = kaplan_meier(as_censored);
    CHECK(other.survival == km.survival);
    CHECK(other.at_risk == km.at_risk);
  }
  SECTION("empty input throws") { CHECK_THROWS_AS(kaplan_meier({}), std::invalid_argument); }
}

TEST_CASE("Without censoring Kaplan-Meier is the empirical survival function", "[statistics]") {
  // Rate 0.05 per period over integer periods: many ties. Horizon far beyond every escape.
  const std::vector<TrialResult> trials = exponential_trials(300, 0.05, 1'000'000, 7, 0);
  const SurvivalCurve km = kaplan_meier(trials);
  std::vector<double> distinct;
  for (const auto& t : trials) distinct.push_back(double(t.periods));
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  REQUIRE(km.time.size() == distinct.size() + 1);
  REQUIRE(distinct.size() < trials.size());  // the sample has ties

  const double n = double(trials.size());
  for (std::size_t i = 1; i < km.time.size(); ++i) {
    CHECK(km.time[i] == distinct[i - 1]);
    const double beyond = double(std::count_if(trials.begin(), trials.end(),
                                               [&](const TrialResult& t) { return double(t.periods) > km.time[i]; }));
    const double empirical = beyond / n;
    CHECK(km.survival[i] == Approx(empirical).margin(1e-12));
    // Uncensored, Greenwood's variance telescopes to the binomial S (1 - S) / n.
    CHECK(km.std_error[i] == Approx(std::sqrt(empirical * (1.0 - empirical) / n)).margin(1e-12));
  }
}

TEST_CASE("survival_quantile on hand-worked curves", "[statistics]") {
  const SurvivalCurve km = kaplan_meier(hand_sample());

  SECTION("the smallest time at which the curve is at or below 1 - p") {
    // S = 1, 0.8, 0.686, 0.411, 0 at t = 0, 2, 3, 5, 8.
    CHECK(survival_quantile(km, 0.5).value == 5);
    CHECK(survival_quantile(km, 0.25).value == 3);
    CHECK(survival_quantile(km, 0.75).value == 8);
    CHECK(survival_quantile(km, 0.2).value == 2);  // S(2) = 0.8 exactly: "at or below"
  }
  SECTION("Brookmeyer-Crowley interval of the median") {
    // |S - 1/2| against 1.96 se:  t=2: 0.300 > 0.248;  t=3: 0.186 <= 0.297;  t=5: 0.089 <= 0.344;
    // t=8: 0.5 > 0 (se = 0). The set is [3, 8).
    const QuantileEstimate q = survival_quantile(km, 0.5);
    CHECK(q.reached);
    CHECK(q.probability == 0.5);
    CHECK(q.lower == 3);
    CHECK(q.upper == 8);
  }
  SECTION("an interval still open at the end of the data has upper = +inf") {
    // Events at 1, 2, 3 among 10 trials, the rest censored at 4: S = 0.9, 0.8, 0.7, se ~ 0.14.
    std::vector<TrialResult> trials;
    for (int t = 1; t <= 3; ++t) trials.push_back(trial(Outcome::escaped, t));
    for (int i = 0; i < 7; ++i) trials.push_back(trial(Outcome::censored, 4));
    const QuantileEstimate q = survival_quantile(kaplan_meier(trials), 0.25);
    CHECK(q.reached);
    CHECK(q.value == 3);
    CHECK(q.upper == inf);
  }
  SECTION("a product that is exactly 1/2 counts as reached") {
    // Four uncensored escapes: S(2) = (1 - 1/4)(1 - 1/3) = 1/2.
    std::vector<TrialResult> trials;
    for (int t = 1; t <= 4; ++t) trials.push_back(trial(Outcome::escaped, t));
    CHECK(survival_quantile(kaplan_meier(trials), 0.5).value == 2);
  }
  SECTION("a quantile beyond the data is not reached") {
    const std::vector<TrialResult> trials(5, trial(Outcome::censored, 100));
    const QuantileEstimate q = survival_quantile(kaplan_meier(trials), 0.5);
    CHECK_FALSE(q.reached);
    CHECK(std::isnan(q.value));
    CHECK(std::isnan(q.lower));
    CHECK(q.upper == inf);
  }
  SECTION("probability and confidence outside (0, 1) throw") {
    CHECK_THROWS_AS(survival_quantile(km, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(survival_quantile(km, 1.0), std::invalid_argument);
    CHECK_THROWS_AS(survival_quantile(km, 0.5, 1.0), std::invalid_argument);
  }
}

TEST_CASE("The median interval covers ln 2 / lambda in about 95% of replications", "[statistics]") {
  // 100 trials per replication, median 69.3 periods, horizon 300 (censors 5%). The time scale is
  // large against one period, so observing escapes at whole periods barely moves the median.
  const double rate = 0.01, true_median = std::log(2.0) / rate;
  int covered = 0;
  for (int r = 0; r < replications; ++r) {
    const QuantileEstimate q = survival_quantile(kaplan_meier(exponential_trials(100, rate, 300, 11, r)), 0.5);
    REQUIRE(q.reached);
    covered += (q.lower <= true_median && true_median <= q.upper) ? 1 : 0;
  }
  CHECK(covered >= coverage_low);
  CHECK(covered <= coverage_high);
}

TEST_CASE("exponential_tail_rate", "[statistics]") {
  SECTION("events and exposure after the tail start, by hand") {
    // tail_start 3: the trials at 2, 2, 2 and 3 are gone; the exposure is 2+4+2+5+1+2 = 16 (periods
    // 5, 7, 5, 8, 4, 5 less 3), the escapes after 3 those at 5, 8, 5.
    const RateEstimate r = exponential_tail_rate(hand_sample(), 3.0);
    CHECK(r.events == 3);
    CHECK(r.exposure == 16.0);
    CHECK(r.rate == Approx(3.0 / 16.0));
    CHECK(r.tail_start == 3.0);
    CHECK(r.confidence == 0.95);
    CHECK(r.lower < r.rate);
    CHECK(r.upper > r.rate);
  }
  SECTION("no escapes: rate 0 and the exact upper bound -ln(alpha/2) / E") {
    const std::vector<TrialResult> trials(4, trial(Outcome::censored, 50));
    const RateEstimate r = exponential_tail_rate(trials, 10.0, 0.9);
    CHECK(r.events == 0);
    CHECK(r.exposure == 160.0);
    CHECK(r.rate == 0.0);
    CHECK(r.lower == 0.0);
    // chi2(1 - alpha/2, 2) / 2E with the dof-2 closed form -2 ln(alpha/2).
    CHECK(r.upper == Approx(-std::log(0.05) / 160.0).epsilon(1e-12));
  }
  SECTION("nobody at risk: no rate, an unbounded interval") {
    const RateEstimate r = exponential_tail_rate(hand_sample(), 8.0);
    CHECK(r.exposure == 0.0);
    CHECK(std::isnan(r.rate));
    CHECK(r.upper == inf);
  }
  SECTION("invalid arguments throw") {
    CHECK_THROWS_AS(exponential_tail_rate({}, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(exponential_tail_rate(hand_sample(), -1.0), std::invalid_argument);
    CHECK_THROWS_AS(exponential_tail_rate(hand_sample(), 0.0, 0.0), std::invalid_argument);
  }
}

// Escapes seen at whole periods are geometric with per-period hazard h = 1 - exp(-lambda), and
// events / exposure is exactly the geometric maximum-likelihood estimate of h: h is its target
// (lambda (1 - lambda/2 + ...), 0.5% below lambda here, a tenth of the sampling error).
TEST_CASE("exponential_tail_rate recovers lambda from censored exponential data", "[statistics]") {
  const double lambda = 0.01, hazard = 1.0 - std::exp(-lambda);
  const double tail_start = 20.0;
  const std::int64_t horizon = 250;

  SECTION("a large sample") {
    const RateEstimate r = exponential_tail_rate(exponential_trials(20000, lambda, horizon, 3, 0), tail_start);
    REQUIRE(r.events > 10000);
    CHECK(std::fabs(r.rate - hazard) < 4.0 * r.rate / std::sqrt(double(r.events)));
    CHECK(r.rate == Approx(lambda).epsilon(0.03));
    CHECK(r.lower < hazard);
    CHECK(hazard < r.upper);
  }
  SECTION("the exact interval covers the rate in about 95% of replications") {
    // 400 trials, ~330 at risk at the tail start, ~300 escapes before the horizon.
    int covered = 0;
    for (int rep = 0; rep < replications; ++rep) {
      const RateEstimate r = exponential_tail_rate(exponential_trials(400, lambda, horizon, 5, rep), tail_start);
      covered += (r.lower <= hazard && hazard <= r.upper) ? 1 : 0;
    }
    CHECK(covered >= coverage_low);
    CHECK(covered <= coverage_high);
  }
}

TEST_CASE("chi_square_quantile against closed forms", "[statistics]") {
  const std::vector<double> probabilities{1e-10, 1e-4, 0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.975, 0.999, 1.0 - 1e-9};

  SECTION("dof 2 is exponential with mean 2: -2 ln(1 - p)") {
    for (double p : probabilities) CHECK(chi_square_quantile(p, 2.0) == Approx(-2.0 * std::log1p(-p)).epsilon(1e-12));
  }
  SECTION("dof 1 is a squared standard normal: z((1 + p) / 2)^2") {
    // Written as z((1 - p) / 2)^2, the same by symmetry: 1 - p is exact for p >= 1/2, where
    // (1 + p) / 2 would round the small tail away. Below p = 0.01 the argument sits so close to
    // 1/2 that its own rounding limits z, so there the check is the CDF erf(sqrt(x / 2)) itself.
    for (double p : probabilities) {
      const double x = chi_square_quantile(p, 1.0);
      if (p >= 0.01) {
        const double z = normal_quantile(0.5 * (1.0 - p));
        CHECK(x == Approx(z * z).epsilon(1e-10));
      }
      if (p <= 0.5)
        CHECK(std::erf(std::sqrt(0.5 * x)) == Approx(p).epsilon(1e-12));
      else
        CHECK(std::erfc(std::sqrt(0.5 * x)) == Approx(1.0 - p).epsilon(1e-12));
    }
  }
  SECTION("even dof 2k: the upper tail is the Poisson(x/2) probability of fewer than k events") {
    for (int k : {2, 3, 10, 150, 600}) {
      for (double p : probabilities) {
        const double x = chi_square_quantile(p, 2.0 * k), mu = 0.5 * x;
        double tail = 0.0;
        for (int j = 0; j < k; ++j) tail += std::exp(j * std::log(mu) - mu - std::lgamma(j + 1.0));
        CHECK(tail == Approx(1.0 - p).epsilon(1e-9));
      }
    }
  }
  SECTION("ends and invalid arguments") {
    CHECK(chi_square_quantile(0.0, 3.0) == 0.0);
    CHECK(chi_square_quantile(1.0, 3.0) == inf);
    CHECK_THROWS_AS(chi_square_quantile(0.5, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(chi_square_quantile(1.5, 2.0), std::invalid_argument);
  }
}

TEST_CASE("normal_quantile inverts the normal CDF", "[statistics]") {
  SECTION("round trip through erfc, both tails") {
    for (int k = 1; k <= 300; k += 7) {
      for (double p : {std::pow(10.0, -k), 3.0 * std::pow(10.0, -k)}) {
        if (p >= 0.5) continue;
        const double x = normal_quantile(p);
        CHECK(0.5 * std::erfc(-x / std::sqrt(2.0)) == Approx(p).epsilon(1e-12));
        // Upper tail: q = 1 - p rounded; its own tail 1 - q is exact.
        const double q = 1.0 - p;
        if (q < 1.0) CHECK(0.5 * std::erfc(normal_quantile(q) / std::sqrt(2.0)) == Approx(1.0 - q).epsilon(1e-12));
      }
    }
    for (double p : {0.02425, 0.1, 0.25, 0.4, 0.49}) {  // the central approximation's region
      const double x = normal_quantile(p);
      CHECK(0.5 * std::erfc(-x / std::sqrt(2.0)) == Approx(p).epsilon(1e-13));
    }
  }
  SECTION("known values") {
    CHECK(normal_quantile(0.5) == 0.0);
    CHECK(normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-14));
    CHECK(normal_quantile(0.0) == -inf);
    CHECK(normal_quantile(1.0) == inf);
    CHECK_THROWS_AS(normal_quantile(-0.1), std::invalid_argument);
  }
}

TEST_CASE("student_t_quantile against closed forms", "[statistics]") {
  const double pi = 3.14159265358979323846;
  for (double p : {0.001, 0.025, 0.2, 0.5, 0.8, 0.975, 0.999}) {
    // dof 1 is Cauchy: tan(pi (p - 1/2)); dof 2: (2p - 1) / sqrt(2 p (1 - p)).
    CHECK(student_t_quantile(p, 1.0) == Approx(std::tan(pi * (p - 0.5))).epsilon(1e-12).margin(1e-15));
    CHECK(student_t_quantile(p, 2.0) == Approx((2.0 * p - 1.0) / std::sqrt(2.0 * p * (1.0 - p))).epsilon(1e-12).margin(1e-15));
    // Large dof tends to the normal, within O(1/dof).
    CHECK(student_t_quantile(p, 1e6) == Approx(normal_quantile(p)).epsilon(1e-5).margin(1e-12));
  }
  CHECK(student_t_quantile(0.0, 3.0) == -std::numeric_limits<double>::infinity());
  CHECK(student_t_quantile(1.0, 3.0) == std::numeric_limits<double>::infinity());
  CHECK_THROWS_AS(student_t_quantile(0.5, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(student_t_quantile(-0.5, 3.0), std::invalid_argument);
}

TEST_CASE("resampled_survival", "[statistics]") {
  const std::vector<TrialResult> trials = exponential_trials(400, 0.02, 100, 9, 0);
  const std::vector<double> grid{0, 10, 25, 50, 75, 100};
  // The paper's P_H(t) over all trials: the fraction not escaped by t.
  auto population_survival = [&](double t) {
    const auto escaped = std::count_if(trials.begin(), trials.end(), [&](const TrialResult& r) {
      return r.outcome == Outcome::escaped && double(r.periods) <= t;
    });
    return 1.0 - double(escaped) / double(trials.size());
  };

  SECTION("a bin of all trials gives the empirical survival with no spread") {
    const ResampledSurvival r = resampled_survival(trials, grid, int(trials.size()), 5, 1);
    CHECK(r.time == grid);
    CHECK(r.bin_size == int(trials.size()));
    CHECK(r.draws == 5);
    CHECK(r.seed == 1);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      CHECK(r.mean[k] == Approx(population_survival(grid[k])).margin(1e-15));
      CHECK(r.std_dev[k] == 0.0);
    }
  }
  SECTION("bins without replacement: mean and spread of the hypergeometric fraction") {
    // A bin of n from N with a fraction s surviving has mean s and variance s(1-s)/n (N-n)/(N-1).
    const int n = 50, draws = 4000;
    const double N = double(trials.size());
    const ResampledSurvival r = resampled_survival(trials, grid, n, draws, 2);
    for (std::size_t k = 1; k < grid.size(); ++k) {
      const double s = population_survival(grid[k]);
      const double sd = std::sqrt(s * (1.0 - s) / n * (N - n) / (N - 1.0));
      CHECK(std::fabs(r.mean[k] - s) < 4.0 * sd / std::sqrt(double(draws)));
      CHECK(r.std_dev[k] == Approx(sd).epsilon(0.06));  // relative sd of the estimate ~ 1/sqrt(2 draws) = 1.1%
    }
  }
  SECTION("reproducible for a seed, different for another") {
    const ResampledSurvival a = resampled_survival(trials, grid, 50, 10, 42);
    const ResampledSurvival b = resampled_survival(trials, grid, 50, 10, 42);
    const ResampledSurvival c = resampled_survival(trials, grid, 50, 10, 43);
    CHECK(a.mean == b.mean);
    CHECK(a.std_dev == b.std_dev);
    CHECK(a.mean != c.mean);
  }
  SECTION("a single draw has no sample deviation") {
    const ResampledSurvival r = resampled_survival(trials, grid, 50, 1, 0);
    CHECK(std::isnan(r.std_dev[1]));
  }
  SECTION("invalid arguments throw") {
    CHECK_THROWS_AS(resampled_survival(trials, grid, int(trials.size()) + 1), std::invalid_argument);
    CHECK_THROWS_AS(resampled_survival(trials, grid, 0), std::invalid_argument);
    CHECK_THROWS_AS(resampled_survival(trials, grid, 50, 0), std::invalid_argument);
    CHECK_THROWS_AS(resampled_survival({}, grid, 1), std::invalid_argument);
  }
}

TEST_CASE("summarize counts outcomes and reports the quartiles and rate", "[statistics]") {
  const EscapeStatistics s = summarize(hand_sample(), 3.0);
  CHECK(s.trials == 10);
  CHECK(s.escaped == 6);
  CHECK(s.censored == 3);
  CHECK(s.diverged == 1);
  CHECK(s.median.probability == 0.5);
  CHECK(s.median.value == 5);
  CHECK(s.lower_quartile.probability == 0.25);
  CHECK(s.lower_quartile.value == 3);
  CHECK(s.upper_quartile.probability == 0.75);
  CHECK(s.upper_quartile.value == 8);
  CHECK(s.rate.rate == Approx(3.0 / 16.0));
  CHECK_THROWS_AS(summarize({}, 0.0), std::invalid_argument);
}

TEST_CASE("fit_barrier recovers the line log lambda = log C - U / sigma^2", "[statistics][barrier]") {
  const std::vector<double> sigma = {0.003, 0.0035, 0.004, 0.0045, 0.0049};
  const double U = 4.2e-5, log_c = -1.3;
  SECTION("exact rates give the exact barrier and prefactor") {
    std::vector<double> rate, error;
    for (double s : sigma) {
      rate.push_back(std::exp(log_c - U / (s * s)));
      error.push_back(0.1);
    }
    const BarrierFit f = fit_barrier(sigma, rate, error);
    CHECK(f.barrier == Approx(U).epsilon(1e-10));
    CHECK(f.log_prefactor == Approx(log_c).epsilon(1e-10));
    CHECK(f.chi_square == Approx(0.0).margin(1e-16));
    CHECK(f.sigma_min == 0.003);
    CHECK(f.sigma_max == 0.0049);
  }
  SECTION("the interval covers the true barrier at its nominal rate on simulated escape times") {
    // 200 exponential escape times per sigma; rate = n / sum t, se(log rate) = 1 / sqrt(n).
    std::mt19937_64 words(20261213);
    auto uniform = [&] { return (double(words() >> 11) + 0.5) * 0x1.0p-53; };
    const int replicates = 400, n = 200;
    int covered = 0;
    for (int r = 0; r < replicates; ++r) {
      std::vector<RateEstimate> rates;
      for (double s : sigma) {
        const double lambda = std::exp(log_c - U / (s * s));
        double exposure = 0.0;
        for (int i = 0; i < n; ++i) exposure += -std::log(uniform()) / lambda;
        RateEstimate e;
        e.rate = n / exposure;
        e.events = n;
        rates.push_back(e);
      }
      const BarrierFit f = fit_barrier(sigma, rates);
      covered += (f.lower <= U && U <= f.upper) ? 1 : 0;
    }
    // Binomial band: 0.95 +- 3 sqrt(0.95 * 0.05 / 400) = 0.95 +- 0.033. (The chi^2 scaling only
    // widens, so coverage can sit a little above nominal.)
    const double coverage = double(covered) / replicates;
    CHECK(coverage > 0.95 - 0.033);
    CHECK(coverage < 0.95 + 0.033 + 0.02);
  }
  SECTION("bad input is refused") {
    CHECK_THROWS_AS(fit_barrier({0.003}, std::vector<double>{1e-3}, std::vector<double>{0.1}), std::invalid_argument);
    CHECK_THROWS_AS(fit_barrier({0.003, 0.003}, std::vector<double>{1e-3, 2e-3}, std::vector<double>{0.1, 0.1}),
                    std::invalid_argument);
    CHECK_THROWS_AS(fit_barrier({0.003, 0.004}, std::vector<double>{0.0, 2e-3}, std::vector<double>{0.1, 0.1}),
                    std::invalid_argument);
  }
}

TEST_CASE("beta_quantile against closed forms", "[statistics]") {
  // Beta(a, 1): F(x) = x^a; Beta(1, b): F(x) = 1 - (1 - x)^b; Beta(2, 2): F(x) = 3x^2 - 2x^3.
  for (double p : {0.025, 0.3, 0.5, 0.975}) {
    CHECK(beta_quantile(p, 3.0, 1.0) == Approx(std::pow(p, 1.0 / 3.0)).epsilon(1e-12));
    CHECK(beta_quantile(p, 1.0, 7.0) == Approx(1.0 - std::pow(1.0 - p, 1.0 / 7.0)).epsilon(1e-12));
    const double x = beta_quantile(p, 2.0, 2.0);
    CHECK(3.0 * x * x - 2.0 * x * x * x == Approx(p).epsilon(1e-12));
  }
  CHECK(beta_quantile(0.0, 2.0, 3.0) == 0.0);
  CHECK(beta_quantile(1.0, 2.0, 3.0) == 1.0);
  CHECK_THROWS_AS(beta_quantile(0.5, 0.0, 1.0), std::invalid_argument);
}

TEST_CASE("destination_statistics on a hand-worked sample of two destinations", "[statistics]") {
  // The escapes of hand_sample() (periods 5, 2, 3, 8, 2, 5 in trial order) go to A, B, A, B, A, B.
  const std::vector<TrialResult> trials = hand_sample();
  const std::vector<int> to = {0, -1, 1, -1, 0, -1, 1, -1, 0, 1};
  const std::vector<DestinationStatistics> d = destination_statistics(trials, to, {"A", "B"}, 0.0);
  REQUIRE(d.size() == 2);
  CHECK(d[0].name == "A");
  CHECK(d[0].escaped == 3);
  CHECK(d[1].escaped == 3);
  // Clopper-Pearson for 3 of 6 at 95%: [0.11812, 0.88188] (the beta quantiles' definition).
  CHECK(d[0].share == 0.5);
  CHECK(d[0].share_lower == Approx(0.118117).epsilon(1e-5));
  CHECK(d[0].share_upper == Approx(0.881883).epsilon(1e-5));
  // The rates share the total's exposure, so they add up to it.
  const RateEstimate total = exponential_tail_rate(trials, 0.0);
  CHECK(d[0].rate.exposure == total.exposure);
  CHECK(d[0].rate.events + d[1].rate.events == total.events);
  CHECK(d[0].rate.rate + d[1].rate.rate == Approx(total.rate).epsilon(1e-14));
  // Aalen-Johansen by hand: periods 2 (A, B of 10 at risk), 3 (A of 7), 5 (A, B of 5), 8 (B of 1).
  CHECK(d[0].time == std::vector<double>{2, 3, 5, 8});
  const std::vector<double> a = {0.1, 0.1 + 0.8 / 7, 0.1 + 0.8 / 7 + 0.8 * 6 / 7 / 5, 0.1 + 0.8 / 7 + 0.8 * 6 / 7 / 5};
  const std::vector<double> b = {0.1, 0.1, 0.1 + 0.8 * 6 / 7 / 5, 0.1 + 0.8 * 6 / 7 / 5 + 0.8 * 6 / 7 * 3 / 5};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(d[0].incidence[k] == Approx(a[k]).epsilon(1e-12));
    CHECK(d[1].incidence[k] == Approx(b[k]).epsilon(1e-12));
  }
  // A second method: the incidences and the Kaplan-Meier survival add up to 1 at every escape period.
  const SurvivalCurve km = kaplan_meier(trials);
  for (std::size_t k = 0; k < km.time.size(); ++k) {
    const auto at = std::find(d[0].time.begin(), d[0].time.end(), km.time[k]);
    if (at == d[0].time.end()) continue;
    const std::size_t j = std::size_t(at - d[0].time.begin());
    CHECK(d[0].incidence[j] + d[1].incidence[j] + km.survival[k] == Approx(1.0).epsilon(1e-12));
  }
  CHECK_THROWS_AS(destination_statistics(trials, {0, -1}, {"A", "B"}, 0.0), std::invalid_argument);
  std::vector<int> unnamed = to;
  unnamed[0] = -1;  // an escaped trial with no destination
  CHECK_THROWS_AS(destination_statistics(trials, unnamed, {"A", "B"}, 0.0), std::invalid_argument);
}

TEST_CASE("destination_statistics recovers the shares and rates of competing exponential escapes", "[statistics]") {
  // Escape after Exp(lambda) periods, to B with probability 3/4: the rate to B is 3/4 of the total hazard.
  const double lambda = 0.02, hazard = 1.0 - std::exp(-lambda), to_b = 0.75;
  std::vector<TrialResult> trials = exponential_trials(4000, lambda, 1000, 11, 0);
  TestUniforms coin(12, 0);
  std::vector<int> to;
  for (const TrialResult& t : trials) {
    const bool b = coin.next() < to_b;
    to.push_back(t.outcome == Outcome::escaped ? (b ? 1 : 0) : -1);
  }
  const std::vector<DestinationStatistics> d = destination_statistics(trials, to, {"A", "B"}, 0.0);
  const int n = d[0].escaped + d[1].escaped;
  REQUIRE(n > 3900);
  CHECK(std::fabs(d[1].share - to_b) < 3.3 * std::sqrt(to_b * (1.0 - to_b) / n));
  CHECK(d[1].share_lower < to_b);
  CHECK(to_b < d[1].share_upper);
  for (int j : {0, 1}) {
    const double expected = hazard * (j == 1 ? to_b : 1.0 - to_b);
    const RateEstimate& r = d[std::size_t(j)].rate;
    CHECK(std::fabs(r.rate - expected) < 3.3 * r.rate / std::sqrt(double(r.events)));
  }
  // Far past every escape the incidences are the shares.
  CHECK(d[1].incidence.back() == Approx(d[1].share).epsilon(1e-12));
}
