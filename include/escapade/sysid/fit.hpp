#pragma once
// System identification from a frequency sweep, the paper's two steps, both with NLopt:
//  1. the analytic fit: Nayfeh's curve with eta = F0, the paper's cost
//     C(beta, F0) = sqrt(sum_i (1 + 3/8 beta A_i^2 + s_i sqrt(F0^2/(4 A_i^2) - F0^2/4) - Omega_i)^2);
//  2. the numerical refinement of (beta, F, eta) so that the continued frequency response passes
//     through the samples: the residual of sample i is the continued amplitude on its branch at
//     Omega_i minus A_i (past the end of a branch, the distance to its end, with Omega weighed 10x).
// Each gives the fitted values, the residual, and standard errors from the curvature of the
// least-squares cost at the optimum (s^2 (J^T J)^-1, s^2 = sum r^2 / (N - p)).
#include "escapade/models/duffing.hpp"
#include "escapade/sysid/sweep_data.hpp"

#include <string>
#include <vector>

namespace escapade {

struct FitResult {
  std::string step;                  // "analytic" or "numerical"
  std::string algorithm;             // the NLopt algorithm
  std::vector<std::string> names;    // the fitted parameters
  std::vector<double> values, std_errors;
  double cost = 0.0;                 // sqrt(sum r^2): the paper's C for the analytic step
  double rms = 0.0;                  // sqrt(sum r^2 / N)
  int evaluations = 0;
  std::string stop_reason;
  Duffing model;                     // the fitted model (alpha = 1; Omega left at its default)
};

// The analytic residuals r_i(beta, F0) with eta = F0 (A_i > 1 taken on the curve's tip, A = 1).
std::vector<double> analytic_residuals(const SweepData& data, double beta, double F0);

FitResult fit_analytic(const SweepData& data, double beta_start = -0.1, double F0_start = 0.01);

// The numerical residuals of a model against the samples (amplitudes of the continued curve).
std::vector<double> numerical_residuals(const SweepData& data, const Duffing& model);

FitResult fit_numerical(const SweepData& data, const Duffing& start, int max_evaluations = 300);

}  // namespace escapade
