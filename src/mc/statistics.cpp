#include "escapade/mc/statistics.hpp"

#include "escapade/core/rng/normal_stream.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace escapade {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

void require_trials(const std::vector<TrialResult>& trials, const char* who) {
  if (trials.empty()) throw std::invalid_argument(std::string(who) + ": no trials");
}

void require_open_unit(double value, const char* what) {
  if (!(value > 0.0 && value < 1.0)) throw std::invalid_argument(std::string(what) + " must lie in (0, 1)");
}

// ---- Kaplan-Meier -------------------------------------------------------------------------------

struct TimedOutcome {
  double time;
  bool escaped;
};

std::vector<TimedOutcome> sorted_times(const std::vector<TrialResult>& trials) {
  std::vector<TimedOutcome> times;
  times.reserve(trials.size());
  for (const TrialResult& t : trials) times.push_back({double(t.periods), t.outcome == Outcome::escaped});
  std::sort(times.begin(), times.end(), [](const TimedOutcome& a, const TimedOutcome& b) { return a.time < b.time; });
  return times;
}

// ---- quantiles ----------------------------------------------------------------------------------

// A product of many factors (1 - d/n) that is 1/2 in exact arithmetic can land a few ulps above
// it; this slack keeps "S(t) <= 1 - p" true there.
constexpr double survival_slack = 1e-12;

std::size_t first_at_or_below(const SurvivalCurve& km, double target) {
  for (std::size_t i = 0; i < km.survival.size(); ++i)
    if (km.survival[i] <= target + survival_slack) return i;
  return km.survival.size();
}

// ---- resampling ---------------------------------------------------------------------------------

// Consecutive 32-bit words of Philox(seed, draw, Stream::resampling), four per counter value.
class ResamplingWords {
 public:
  ResamplingWords(std::uint64_t seed, std::uint32_t draw) : seed_(seed), draw_(draw) {}

  std::uint32_t next() {
    if (used_ == 4) {
      block_ = philox_block(seed_, draw_, Stream::resampling, counter_++);
      used_ = 0;
    }
    return block_.v[used_++];
  }

  // Uniform on [0, range), range >= 1: Lemire's multiply-shift, rejecting the low products that
  // would make some results one count more likely than others.
  std::uint32_t below(std::uint32_t range) {
    std::uint64_t product = std::uint64_t(next()) * range;
    if (std::uint32_t(product) < range) {
      const std::uint32_t threshold = (0u - range) % range;  // 2^32 mod range
      while (std::uint32_t(product) < threshold) product = std::uint64_t(next()) * range;
    }
    return std::uint32_t(product >> 32);
  }

 private:
  std::uint64_t seed_;
  std::uint32_t draw_;
  std::uint64_t counter_ = 0;
  r123::Philox4x32::ctr_type block_{};
  int used_ = 4;
};

// The first bin_size entries of a Fisher-Yates shuffle of 0 .. n-1: a uniform bin without
// replacement. Starting from the identity each time makes the bin a function of (seed, draw) alone.
std::vector<std::uint32_t> draw_bin(std::uint32_t n, std::uint32_t bin_size, ResamplingWords& words) {
  std::vector<std::uint32_t> index(n);
  for (std::uint32_t i = 0; i < n; ++i) index[i] = i;
  for (std::uint32_t i = 0; i < bin_size; ++i) std::swap(index[i], index[i + words.below(n - i)]);
  index.resize(bin_size);
  return index;
}

// P_H(t) of one bin on the grid: the fraction of the bin not escaped by t.
std::vector<double> bin_survival(const std::vector<TrialResult>& trials, const std::vector<std::uint32_t>& bin,
                                 const std::vector<double>& time_grid) {
  std::vector<double> escapes;
  for (std::uint32_t i : bin)
    if (trials[i].outcome == Outcome::escaped) escapes.push_back(double(trials[i].periods));
  std::sort(escapes.begin(), escapes.end());
  std::vector<double> survival(time_grid.size());
  const double n = double(bin.size());
  for (std::size_t k = 0; k < time_grid.size(); ++k) {
    const auto escaped_by_t = std::upper_bound(escapes.begin(), escapes.end(), time_grid[k]) - escapes.begin();
    survival[k] = (n - double(escaped_by_t)) / n;
  }
  return survival;
}

// ---- special functions --------------------------------------------------------------------------

constexpr double epsilon = std::numeric_limits<double>::epsilon();
constexpr double sqrt_two_pi = 2.5066282746310005024;

// log of x^a e^-x / Gamma(a), the common factor of the incomplete gamma series and fraction.
double log_gamma_kernel(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

// P(a, x) by its power series sum x^n / (a (a+1) ... (a+n)); converges fast for x < a + 1.
double lower_gamma_series(double a, double x) {
  double term = 1.0 / a, sum = term;
  for (int n = 1; n < 10000 && std::fabs(term) > epsilon * std::fabs(sum); ++n) {
    term *= x / (a + n);
    sum += term;
  }
  return sum * std::exp(log_gamma_kernel(a, x));
}

// Q(a, x) by Legendre's continued fraction 1/(x+1-a - 1(1-a)/(x+3-a - 2(2-a)/(x+5-a - ...))),
// evaluated forward by the modified Lentz method; converges fast for x > a + 1.
double upper_gamma_fraction(double a, double x) {
  constexpr double tiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny, d = 1.0 / b, value = d;
  for (int n = 1; n < 10000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    d = std::fabs(d) < tiny ? tiny : d;
    c = b + an / c;
    c = std::fabs(c) < tiny ? tiny : c;
    d = 1.0 / d;
    const double factor = c * d;
    value *= factor;
    if (std::fabs(factor - 1.0) < epsilon) break;
  }
  return value * std::exp(log_gamma_kernel(a, x));
}

struct GammaTails {
  double lower, upper;  // P(a, x) and Q(a, x) = 1 - P(a, x), each computed where it is accurate
};

GammaTails regularized_gamma(double a, double x) {
  if (x <= 0.0) return {0.0, 1.0};
  if (x < a + 1.0) {
    const double p = lower_gamma_series(a, x);
    return {p, 1.0 - p};
  }
  const double q = upper_gamma_fraction(a, x);
  return {1.0 - q, q};
}

// A start for Newton: Wilson-Hilferty's cube-root normal approximation of the chi-square, or,
// where it goes negative (few degrees of freedom, far lower tail), the leading term of the
// series, P ~ x^a / Gamma(a + 1).
double gamma_quantile_guess(double p, double a) {
  const double h = 1.0 / (9.0 * a);  // 2 / (9 k) with k = 2a degrees of freedom
  const double root = 1.0 - h + normal_quantile(p) * std::sqrt(h);
  if (root > 0.0) return a * root * root * root;
  return std::exp((std::log(p) + std::lgamma(a + 1.0)) / a);
}

// x with P(a, x) = p. For p <= 1/2 the residual is P - p, above it (1 - p) - Q, so the smaller
// tail is matched and no digits cancel against 1; both increase with x at the density rate.
// Newton steps that leave the bracket become bisections.
double gamma_quantile(double p, double a) {
  const bool lower_tail = p <= 0.5;
  const double q = 1.0 - p;  // exact for p >= 0.5
  auto residual = [&](double x) {
    const GammaTails g = regularized_gamma(a, x);
    return lower_tail ? g.lower - p : q - g.upper;
  };
  double x = gamma_quantile_guess(p, a);
  double lo = 0.0, hi = std::max(x, 1.0);
  while (residual(hi) < 0.0) lo = hi, hi *= 2.0;
  if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 500; ++iteration) {
    const double r = residual(x);
    if (r == 0.0) return x;
    (r < 0.0 ? lo : hi) = x;
    const double density = std::exp(log_gamma_kernel(a, x)) / x;
    double next = x - r / density;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::fabs(next - x) <= 2.0 * epsilon * x || hi - lo <= 2.0 * epsilon * hi;
    x = next;
    if (converged) break;
  }
  return x;
}

}  // namespace

SurvivalCurve kaplan_meier(const std::vector<TrialResult>& trials) {
  require_trials(trials, "kaplan_meier");
  const std::vector<TimedOutcome> times = sorted_times(trials);
  SurvivalCurve km;
  int at_risk = int(times.size());
  km.time.push_back(0.0);
  km.survival.push_back(1.0);
  km.std_error.push_back(0.0);
  km.at_risk.push_back(at_risk);
  km.events.push_back(0);
  double survival = 1.0, greenwood_sum = 0.0;
  for (std::size_t i = 0; i < times.size();) {
    // All trials ending at this time: its events, and its censorings, which were still at risk.
    std::size_t end = i;
    int events = 0;
    for (; end < times.size() && times[end].time == times[i].time; ++end) events += times[end].escaped ? 1 : 0;
    if (events > 0) {
      survival *= 1.0 - double(events) / at_risk;
      if (events < at_risk) greenwood_sum += double(events) / (double(at_risk) * double(at_risk - events));
      km.time.push_back(times[i].time);
      km.survival.push_back(survival);
      km.std_error.push_back(survival > 0.0 ? survival * std::sqrt(greenwood_sum) : 0.0);
      km.at_risk.push_back(at_risk);
      km.events.push_back(events);
    }
    at_risk -= int(end - i);
    i = end;
  }
  return km;
}

QuantileEstimate survival_quantile(const SurvivalCurve& km, double probability, double confidence) {
  require_open_unit(probability, "survival_quantile: probability");
  require_open_unit(confidence, "survival_quantile: confidence");
  QuantileEstimate q;
  q.probability = probability;
  const double target = 1.0 - probability;
  const std::size_t crossing = first_at_or_below(km, target);
  q.reached = crossing < km.survival.size();
  if (q.reached) q.value = km.time[crossing];

  // Brookmeyer-Crowley: the steps of the curve on which 1 - p is inside S +- z se.
  const double z = normal_quantile(0.5 * (1.0 + confidence));
  std::size_t first = km.survival.size(), last = 0;
  for (std::size_t i = 0; i < km.survival.size(); ++i) {
    if (std::fabs(km.survival[i] - target) <= z * km.std_error[i]) {
      first = std::min(first, i);
      last = i;
    }
  }
  if (first == km.survival.size()) {
    q.lower = q.reached ? q.value : nan_value;
    q.upper = q.reached ? q.value : infinity;
  } else {
    q.lower = km.time[first];
    q.upper = last + 1 < km.time.size() ? km.time[last + 1] : infinity;
  }
  return q;
}

ResampledSurvival resampled_survival(const std::vector<TrialResult>& trials, const std::vector<double>& time_grid,
                                     int bin_size, int draws, std::uint64_t seed) {
  require_trials(trials, "resampled_survival");
  if (trials.size() > std::size_t(0xffffffffu)) throw std::invalid_argument("resampled_survival: too many trials");
  if (bin_size < 1 || std::size_t(bin_size) > trials.size())
    throw std::invalid_argument("resampled_survival: bin_size must lie in [1, number of trials]");
  if (draws < 1) throw std::invalid_argument("resampled_survival: draws must be >= 1");

  ResampledSurvival out;
  out.time = time_grid;
  out.bin_size = bin_size;
  out.draws = draws;
  out.seed = seed;
  // Welford's running mean and sum of squared deviations at each grid point.
  std::vector<double> mean(time_grid.size(), 0.0), squares(time_grid.size(), 0.0);
  for (int d = 0; d < draws; ++d) {
    ResamplingWords words(seed, std::uint32_t(d));
    const auto bin = draw_bin(std::uint32_t(trials.size()), std::uint32_t(bin_size), words);
    const std::vector<double> survival = bin_survival(trials, bin, time_grid);
    for (std::size_t k = 0; k < time_grid.size(); ++k) {
      const double delta = survival[k] - mean[k];
      mean[k] += delta / (d + 1);
      squares[k] += delta * (survival[k] - mean[k]);
    }
  }
  out.mean = mean;
  out.std_dev.resize(time_grid.size());
  for (std::size_t k = 0; k < time_grid.size(); ++k)
    out.std_dev[k] = draws > 1 ? std::sqrt(std::max(0.0, squares[k]) / (draws - 1)) : nan_value;
  return out;
}

RateEstimate exponential_tail_rate(const std::vector<TrialResult>& trials, double tail_start, double confidence) {
  require_trials(trials, "exponential_tail_rate");
  if (!(tail_start >= 0.0)) throw std::invalid_argument("exponential_tail_rate: tail_start must be >= 0");
  require_open_unit(confidence, "exponential_tail_rate: confidence");
  RateEstimate r;
  r.tail_start = tail_start;
  r.confidence = confidence;
  // A trial's periods is already its end: the escape, the divergence or the horizon.
  for (const TrialResult& t : trials) {
    const double end = double(t.periods);
    if (end <= tail_start) continue;
    r.exposure += end - tail_start;
    if (t.outcome == Outcome::escaped) ++r.events;
  }
  const double alpha = 1.0 - confidence;
  if (r.exposure <= 0.0) {
    r.lower = 0.0;
    r.upper = infinity;
    return r;
  }
  const double d = double(r.events), two_exposure = 2.0 * r.exposure;
  r.rate = d / r.exposure;
  r.lower = r.events > 0 ? chi_square_quantile(0.5 * alpha, 2.0 * d) / two_exposure : 0.0;
  r.upper = chi_square_quantile(1.0 - 0.5 * alpha, 2.0 * d + 2.0) / two_exposure;
  return r;
}

double normal_quantile(double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("normal_quantile: p must lie in [0, 1]");
  if (p == 0.0) return -infinity;
  if (p == 1.0) return infinity;
  if (p > 0.5) return -normal_quantile(1.0 - p);  // 1 - p is exact here; the lower half refines best

  // Acklam's rational approximations (relative error 1.15e-9), central region and lower tail.
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double t = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) /
        ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1.0);
  } else {
    const double t = p - 0.5, r = t * t;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * t /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  }
  // One Halley step on Phi(x) - p, with Phi(x) = erfc(-x / sqrt 2) / 2 accurate for x <= 0.
  const double error = 0.5 * std::erfc(-x / std::sqrt(2.0)) - p;
  const double u = error * sqrt_two_pi * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double chi_square_quantile(double p, double dof) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("chi_square_quantile: p must lie in [0, 1]");
  if (!(dof > 0.0)) throw std::invalid_argument("chi_square_quantile: dof must be > 0");
  if (p == 0.0) return 0.0;
  if (p == 1.0) return infinity;
  return 2.0 * gamma_quantile(p, 0.5 * dof);  // chi2(k) is Gamma(k/2, scale 2)
}

EscapeStatistics summarize(const std::vector<TrialResult>& trials, double tail_start, double confidence) {
  require_trials(trials, "summarize");
  EscapeStatistics s;
  s.trials = int(trials.size());
  for (const TrialResult& t : trials) {
    s.escaped += t.outcome == Outcome::escaped ? 1 : 0;
    s.censored += t.outcome == Outcome::censored ? 1 : 0;
    s.diverged += t.outcome == Outcome::diverged ? 1 : 0;
  }
  const SurvivalCurve km = kaplan_meier(trials);
  s.median = survival_quantile(km, 0.5, confidence);
  s.lower_quartile = survival_quantile(km, 0.25, confidence);
  s.upper_quartile = survival_quantile(km, 0.75, confidence);
  s.rate = exponential_tail_rate(trials, tail_start, confidence);
  return s;
}

double default_tail_start(double mu, std::int64_t periods) {
  const double relaxation = mu < 1.0 ? -1.0 / std::log(mu) : double(periods);
  return std::min(std::ceil(3.0 * relaxation), 0.5 * double(periods));
}

EscapeStatistics escape_statistics(const std::vector<TrialResult>& trials, const StatisticsSettings& o) {
  require_trials(trials, "escape_statistics");
  const double tail = o.tail_start >= 0.0 ? o.tail_start : default_tail_start(o.slowest_multiplier, o.horizon);
  EscapeStatistics s = summarize(trials, tail, o.confidence);
  s.survival = kaplan_meier(trials);
  std::vector<double> grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(double(o.horizon) * i / 100.0);
  s.resampled = resampled_survival(trials, grid, std::min<int>(o.bin_size, int(trials.size())), o.draws, o.seed);
  return s;
}

BarrierFit fit_barrier(const std::vector<double>& sigma, const std::vector<double>& rate,
                       const std::vector<double>& log_rate_error, double confidence) {
  const std::size_t n = sigma.size();
  if (rate.size() != n || log_rate_error.size() != n)
    throw std::invalid_argument("fit_barrier: sigma, rate and errors must have one length");
  if (!(confidence > 0.0 && confidence < 1.0)) throw std::invalid_argument("fit_barrier: confidence must lie in (0, 1)");
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(sigma[i] > 0.0) || !(rate[i] > 0.0) || !(log_rate_error[i] > 0.0) || !std::isfinite(log_rate_error[i]))
      throw std::invalid_argument("fit_barrier: every sigma, rate and error must be positive (a rate needs escapes)");
    const double w = 1.0 / (log_rate_error[i] * log_rate_error[i]);
    sw += w;
    sx += w / (sigma[i] * sigma[i]);
    sy += w * std::log(rate[i]);
  }
  const double xm = sx / sw, ym = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = 1.0 / (log_rate_error[i] * log_rate_error[i]), dx = 1.0 / (sigma[i] * sigma[i]) - xm;
    sxx += w * dx * dx;
    sxy += w * dx * (std::log(rate[i]) - ym);
  }
  if (n < 2 || !(sxx > 0.0)) throw std::invalid_argument("fit_barrier: needs at least two distinct sigma");
  BarrierFit f;
  const double slope = sxy / sxx;
  f.barrier = -slope;
  f.log_prefactor = ym - slope * xm;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = (std::log(rate[i]) - (f.log_prefactor + slope / (sigma[i] * sigma[i]))) / log_rate_error[i];
    f.chi_square += r * r;
  }
  f.dof = int(n) - 2;
  const double scale = f.dof > 0 ? std::sqrt(std::max(1.0, f.chi_square / f.dof)) : 1.0;
  f.standard_error = scale / std::sqrt(sxx);
  const double z = normal_quantile(0.5 + 0.5 * confidence);
  f.lower = f.barrier - z * f.standard_error;
  f.upper = f.barrier + z * f.standard_error;
  f.sigma_min = *std::min_element(sigma.begin(), sigma.end());
  f.sigma_max = *std::max_element(sigma.begin(), sigma.end());
  f.confidence = confidence;
  return f;
}

BarrierFit fit_barrier(const std::vector<double>& sigma, const std::vector<RateEstimate>& rates, double confidence) {
  std::vector<double> rate, error;
  for (const RateEstimate& r : rates) {
    rate.push_back(r.rate);
    error.push_back(r.events > 0 ? 1.0 / std::sqrt(double(r.events)) : 0.0);
  }
  return fit_barrier(sigma, rate, error, confidence);
}

}  // namespace escapade
