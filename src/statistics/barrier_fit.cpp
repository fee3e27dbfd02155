#include "escapade/statistics/barrier_fit.hpp"

#include "escapade/statistics/distributions.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace escapade {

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
  f.difficulty_min = f.barrier / (f.sigma_max * f.sigma_max);
  f.difficulty_max = f.barrier / (f.sigma_min * f.sigma_min);
  if (!(f.difficulty_min >= min_fit_difficulty)) {
    char b[400];
    std::snprintf(b, sizeof b, "U/sigma^2 over the window is %.3g to %.3g: below about %g the Arrhenius law's prefactor "
                  "still varies with sigma and biases the fitted U by several percent; fit rates at smaller sigma "
                  "(escape_rate reaches them), or compare with the minimum-action U", f.difficulty_min, f.difficulty_max,
                  min_fit_difficulty);
    f.warning = b;
  }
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
