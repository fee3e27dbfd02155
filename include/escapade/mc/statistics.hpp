#pragma once
// Escape-time statistics of a Monte Carlo ensemble. Event times are in forcing periods. An escape
// is the event; a censored trial is censored at `periods` (the horizon, or the period a cancelled
// run stopped); a diverged trial is censored at the period its run-away was seen. So every
// estimate here is cause-specific: it describes escapes to the destination attractor, with
// run-aways over the barrier treated as losses to follow-up.
#include "escapade/core/mc/trial.hpp"

#include <cstdint>
#include <limits>
#include <vector>

namespace escapade {

// Kaplan-Meier estimate of P(escape period > t): time[0] = 0 with survival 1, then one entry per
// distinct escape period. at_risk counts the trials whose time is >= that period (a trial censored
// at an event period is still at risk there), events the escapes at it. std_error is Greenwood's;
// it is 0 where the curve has reached 0.
struct SurvivalCurve {
  std::vector<double> time;
  std::vector<double> survival;
  std::vector<double> std_error;
  std::vector<int> at_risk;
  std::vector<int> events;
};

// Throws std::invalid_argument on empty input.
SurvivalCurve kaplan_meier(const std::vector<TrialResult>& trials);

// The `probability` quantile of the escape time: value = the smallest time with S(t) <= 1 - p.
// The confidence interval is Brookmeyer-Crowley's, the times where |S(t) - (1 - p)| <= z se(t)
// with Greenwood's se: lower and upper are the ends of that set, upper = +inf when the set runs
// to the end of the curve (the interval is not closed within the data). reached = false (value
// NaN) when the curve never falls to 1 - p. Where the set is empty because the curve jumps past
// 1 - p with no uncertainty left (se = 0), lower = upper = value; where it is empty and the
// quantile is not reached, lower = NaN and upper = +inf.
struct QuantileEstimate {
  double probability = 0.5;
  bool reached = false;
  double value = std::numeric_limits<double>::quiet_NaN();
  double lower = std::numeric_limits<double>::quiet_NaN();
  double upper = std::numeric_limits<double>::quiet_NaN();
};

// probability and confidence in (0, 1), else std::invalid_argument.
QuantileEstimate survival_quantile(const SurvivalCurve& km, double probability, double confidence = 0.95);

// The paper's estimate of the survival: P_H(t) = the fraction of a bin of n trials whose escape
// period is > t (censored and diverged trials count as not escaped, as in the paper's formula),
// for `draws` bins of n trials drawn without replacement from all trials; mean and sample standard
// deviation over the draws at each point of the time grid (periods). Draw d is a partial
// Fisher-Yates shuffle driven by Philox(seed, d, Stream::resampling), so it depends only on
// (seed, d). With one draw std_dev is NaN (a sample deviation needs two).
struct ResampledSurvival {
  std::vector<double> time;
  std::vector<double> mean;
  std::vector<double> std_dev;
  int bin_size = 50;
  int draws = 10;
  std::uint64_t seed = 0;
};

// Throws std::invalid_argument on empty input, bin_size < 1, bin_size > trials.size() or draws < 1.
ResampledSurvival resampled_survival(const std::vector<TrialResult>& trials, const std::vector<double>& time_grid,
                                     int bin_size = 50, int draws = 10, std::uint64_t seed = 0);

// Escape rate per period from the exponential tail of the survival. Only the trials still at risk
// at tail_start count: lambda = escapes after tail_start / exposure, exposure = sum over trials of
// (end period - tail_start)+, the exponential maximum-likelihood estimate under censoring. The
// interval is the exact Poisson one, lower = chi2(alpha/2, 2d) / 2E and
// upper = chi2(1 - alpha/2, 2d + 2) / 2E. With no escapes rate = lower = 0 and upper stays finite;
// with no exposure (nobody at risk) rate = NaN, lower = 0, upper = +inf.
struct RateEstimate {
  double rate = std::numeric_limits<double>::quiet_NaN();
  double lower = std::numeric_limits<double>::quiet_NaN();
  double upper = std::numeric_limits<double>::quiet_NaN();
  double tail_start = 0;
  int events = 0;
  double exposure = 0;
  double confidence = 0.95;
};

// Throws std::invalid_argument on empty input, tail_start < 0 (or NaN) or confidence outside (0, 1).
RateEstimate exponential_tail_rate(const std::vector<TrialResult>& trials, double tail_start,
                                   double confidence = 0.95);

// Standard normal inverse CDF, relative error ~1e-15: Acklam's rational approximation refined by
// one Halley step on std::erfc. -inf at 0, +inf at 1; std::invalid_argument outside [0, 1].
double normal_quantile(double p);

// Chi-square inverse CDF with dof > 0 degrees of freedom (not necessarily an integer), from the
// regularized incomplete gamma function by safeguarded Newton. 0 at p = 0, +inf at p = 1;
// std::invalid_argument for p outside [0, 1] or dof <= 0.
double chi_square_quantile(double p, double dof);

// Everything a run's summary reports. lower_quartile is the 0.25 quantile of the escape time,
// upper_quartile the 0.75 one; the survival curves are empty unless asked for.
struct EscapeStatistics {
  int trials = 0, escaped = 0, censored = 0, diverged = 0;
  QuantileEstimate median, lower_quartile, upper_quartile;
  RateEstimate rate;
  SurvivalCurve survival;           // Kaplan-Meier
  ResampledSurvival resampled;      // the paper's P_H(t)
};

EscapeStatistics summarize(const std::vector<TrialResult>& trials, double tail_start, double confidence = 0.95);

// The rate's default tail start: three e-folding times of the start attractor's slowest Floquet
// multiplier (|mu| < 1), when the trials have spread into the quasi-stationary distribution and
// the survival is exponential, and at the latest half the horizon.
double default_tail_start(double slowest_multiplier_modulus, std::int64_t periods);

// The whole bundle a run reports, computed once for the commands and Python alike: summarize at
// tail_start (< 0: default_tail_start), the Kaplan-Meier curve, and the resampled survival on
// 101 points over [0, horizon] with bins of min(50, trials) trials and 10 draws from `seed`.
struct StatisticsSettings {
  std::int64_t horizon = 0;        // the run's periods
  double tail_start = -1.0;        // < 0: the default from the multiplier
  double slowest_multiplier = 0.0; // |mu| of the start attractor's slowest Floquet multiplier
  double confidence = 0.95;
  int bin_size = 50, draws = 10;
  std::uint64_t seed = 0;
};
EscapeStatistics escape_statistics(const std::vector<TrialResult>& trials, const StatisticsSettings& settings);

// The barrier from escape rates across noise levels: the weighted least-squares line
// log lambda = log C - U / sigma^2, weights 1 / se^2 with se the standard error of log lambda
// (1 / sqrt(events) for a Poisson count). The interval is normal, its standard error scaled up by
// sqrt(chi^2 / dof) when the points scatter more than their errors say (dof = n - 2 > 0).
struct BarrierFit {
  double barrier = 0.0, lower = 0.0, upper = 0.0;  // U and its interval
  double standard_error = 0.0;
  double log_prefactor = 0.0;                      // log C
  double chi_square = 0.0;
  int dof = 0;
  double sigma_min = 0.0, sigma_max = 0.0;         // the window the fit saw
  double confidence = 0.95;
};

// Throws std::invalid_argument unless there are at least two distinct sigma > 0, every rate > 0
// and every se > 0, all of one length.
BarrierFit fit_barrier(const std::vector<double>& sigma, const std::vector<double>& rate,
                       const std::vector<double>& log_rate_error, double confidence = 0.95);
// The same from tail-rate estimates, se = 1 / sqrt(events).
BarrierFit fit_barrier(const std::vector<double>& sigma, const std::vector<RateEstimate>& rates,
                       double confidence = 0.95);

}  // namespace escapade
