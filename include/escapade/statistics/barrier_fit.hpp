#pragma once
// The barrier U and prefactor C from escape rates across noise levels: log lambda = log C - U / sigma^2.
#include "escapade/statistics/rate.hpp"

#include <string>
#include <vector>

namespace escapade {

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
  // U / sigma^2 over the window, from the fitted U: below about 3 the prefactor's own dependence on
  // sigma biases the slope (several percent), and `warning` says so ("" when the window is fine).
  double difficulty_min = 0.0, difficulty_max = 0.0;
  std::string warning;
};

// The smallest U / sigma^2 at which a fit of log lambda against 1/sigma^2 is taken at its word.
inline constexpr double min_fit_difficulty = 3.0;

// Throws std::invalid_argument unless there are at least two distinct sigma > 0, every rate > 0
// and every se > 0, all of one length.
BarrierFit fit_barrier(const std::vector<double>& sigma, const std::vector<double>& rate,
                       const std::vector<double>& log_rate_error, double confidence = 0.95);
// The same from tail-rate estimates, se = 1 / sqrt(events).
BarrierFit fit_barrier(const std::vector<double>& sigma, const std::vector<RateEstimate>& rates,
                       double confidence = 0.95);

}  // namespace escapade
