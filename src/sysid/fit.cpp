#include "escapade/sysid/fit.hpp"

#include "escapade/continuation/frequency_response.hpp"

#include <Eigen/Dense>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace escapade {

namespace {

double sum_of_squares(const std::vector<double>& r) {
  double s = 0.0;
  for (double v : r) s += v * v;
  return s;
}

// The Nayfeh root's width factor sqrt(1/(4A^2) - 1/4) (times F0): zero at the tip A = 1.
double width(double A) { return std::sqrt(std::max(0.0, (1.0 - A * A) / (4.0 * A * A))); }

// Standard errors from the curvature of a least-squares cost: s^2 (J^T J)^-1.
std::vector<double> standard_errors(const Eigen::MatrixXd& J, double ssr) {
  const double dof = double(J.rows() - J.cols());
  const Eigen::MatrixXd cov = (ssr / std::max(dof, 1.0)) * (J.transpose() * J).inverse();
  std::vector<double> se;
  for (int k = 0; k < cov.rows(); ++k) se.push_back(std::sqrt(std::max(0.0, cov(k, k))));
  return se;
}

// Runs an NLopt minimisation; roundoff-limited ends keep the best point (NLopt throws there).
std::string minimise(nlopt::opt& opt, std::vector<double>& x, double& value) {
  try {
    const nlopt::result r = opt.optimize(x, value);
    switch (r) {
      case nlopt::FTOL_REACHED: return "ftol reached";
      case nlopt::XTOL_REACHED: return "xtol reached";
      case nlopt::MAXEVAL_REACHED: return "maximum evaluations reached";
      default: return "converged";
    }
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff limited";
  }
}

}  // namespace

std::vector<double> analytic_residuals(const SweepData& d, double beta, double F0) {
  std::vector<double> r(d.omega.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double A = d.amplitude[i];
    r[i] = 1.0 + 0.375 * beta * A * A + d.sign[i] * F0 * width(A) - d.omega[i];
  }
  return r;
}

FitResult fit_analytic(const SweepData& d, double beta_start, double F0_start) {
  if (d.omega.size() < 3) throw std::invalid_argument("the analytic fit needs at least 3 samples");
  FitResult f;
  f.step = "analytic";
  f.names = {"beta", "F0"};
  // The residual is linear in (beta, F0): the gradient of the cost is exact and L-BFGS reaches
  // the least-squares solution from any start.
  nlopt::opt opt(nlopt::LD_LBFGS, 2);
  opt.set_lower_bounds({-100.0, 0.0});
  opt.set_upper_bounds({100.0, 10.0});
  opt.set_ftol_rel(1e-15);
  opt.set_xtol_rel(1e-13);
  opt.set_maxeval(10000);
  struct Context {
    const SweepData* data;
    int evaluations;
  } ctx{&d, 0};
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& grad, void* p) {
        auto& c = *static_cast<Context*>(p);
        ++c.evaluations;
        const std::vector<double> r = analytic_residuals(*c.data, x[0], x[1]);
        if (!grad.empty()) {
          grad[0] = grad[1] = 0.0;
          for (std::size_t i = 0; i < r.size(); ++i) {
            const double A = c.data->amplitude[i];
            grad[0] += 2.0 * r[i] * 0.375 * A * A;
            grad[1] += 2.0 * r[i] * c.data->sign[i] * width(A);
          }
        }
        return sum_of_squares(r);
      },
      &ctx);
  std::vector<double> x = {beta_start, std::max(F0_start, 1e-9)};
  double ssr = 0.0;
  f.stop_reason = minimise(opt, x, ssr);
  f.algorithm = "NLopt LD_LBFGS";
  f.evaluations = ctx.evaluations;
  f.values = x;
  Eigen::MatrixXd J(d.omega.size(), 2);
  for (std::size_t i = 0; i < d.omega.size(); ++i) {
    J(Eigen::Index(i), 0) = 0.375 * d.amplitude[i] * d.amplitude[i];
    J(Eigen::Index(i), 1) = d.sign[i] * width(d.amplitude[i]);
  }
  ssr = sum_of_squares(analytic_residuals(d, x[0], x[1]));
  f.std_errors = standard_errors(J, ssr);
  f.cost = std::sqrt(ssr);
  f.rms = std::sqrt(ssr / double(d.omega.size()));
  f.model = Duffing{{x[1], 1.0, x[0], x[1], Duffing{}.Omega}};  // eta = F0
  return f;
}

std::vector<double> numerical_residuals(const SweepData& d, const Duffing& model) {
  const auto [lo, hi] = std::minmax_element(d.omega.begin(), d.omega.end());
  ContinuationSettings s;
  s.lower = std::max(0.05, *lo - 0.05);
  s.upper = *hi + 0.05;
  s.steps_per_period = 256;
  s.tolerance = 1e-9;
  s.max_points = 4000;
  std::vector<double> failed(d.omega.size() + d.jumps.size(), 10.0);
  FrequencyResponse<Duffing> r;
  try {
    r = continue_frequency_response(model, s);
  } catch (const std::exception&) {
    return failed;  // no curve for these parameters: far from the data
  }
  // The stable branches as polylines sorted in Omega. The curve starts on the low branch below
  // the resonance: its stable points before the first fold are the low branch, stable points past
  // a fold the high one; a curve without folds serves both.
  struct Node {
    double omega, amplitude;
    Vector2 y0;
    bool operator<(const Node& o) const { return omega < o.omega; }
  };
  std::vector<Node> high, low;
  for (const ResponsePoint<Duffing>& p : r.points) {
    if (p.orbit.stability != Stability::stable) continue;
    const bool past_fold = p.branch != r.points.front().branch;
    const Node n{p.value, p.orbit.amplitude, p.orbit.y0};
    if (past_fold || r.folds.empty()) high.push_back(n);
    if (!past_fold) low.push_back(n);
  }
  std::sort(high.begin(), high.end());
  std::sort(low.begin(), low.end());
  std::vector<double> res(d.omega.size());
  for (std::size_t i = 0; i < res.size(); ++i) {
    const auto& branch = d.sign[i] > 0 ? high : low;
    if (branch.size() < 2) {  // the model has no such branch here: worse than any sample on one
      res[i] = 1.0 + d.amplitude[i];
      continue;
    }
    const double w = d.omega[i], A = d.amplitude[i];
    if (w < branch.front().omega || w > branch.back().omega) {
      const Node& end = w < branch.front().omega ? branch.front() : branch.back();
      res[i] = std::hypot(end.amplitude - A, 10.0 * (w - end.omega));
      continue;
    }
    const auto it = std::lower_bound(branch.begin(), branch.end(), Node{w, 0.0, Vector2::Zero()});
    const std::size_t k = std::max<std::size_t>(1, std::size_t(it - branch.begin()));
    const Node &a = branch[k - 1], &b = branch[k];
    const double t = b.omega > a.omega ? (w - a.omega) / (b.omega - a.omega) : 0.0;
    // The orbit at the sample's own Omega, by shooting from the interpolated section point: the
    // residual then carries no interpolation error.
    Duffing at = model;
    at.Omega = w;
    const auto orbit = shoot(at, Vector2((1 - t) * a.y0 + t * b.y0), {256, 12, 1e-10});
    res[i] = (orbit ? orbit->amplitude : (1 - t) * a.amplitude + t * b.amplitude) - A;
  }
  // Each jump seen in a sweep brackets the model's fold: the end of the branch it jumped off,
  // which the amplitudes alone constrain only from one side.
  for (const SweepJump& j : d.jumps) {
    const auto& branch = j.from_sign > 0 ? high : low;
    if (branch.size() < 2) {
      res.push_back(1.0);
      continue;
    }
    const double fold = j.from_sign > 0 ? branch.front().omega : branch.back().omega;
    const double lo = std::min(j.omega_before, j.omega_after), hi = std::max(j.omega_before, j.omega_after);
    res.push_back(10.0 * (fold < lo ? lo - fold : fold > hi ? fold - hi : 0.0));
  }
  return res;
}

FitResult fit_numerical(const SweepData& d, const Duffing& start, int max_evaluations) {
  if (d.omega.size() < 4) throw std::invalid_argument("the numerical fit needs at least 4 samples");
  FitResult f;
  f.step = "numerical";
  f.names = {"beta", "F", "eta"};
  // Derivative-free (each cost is a continuation), in (beta, ln F, ln eta) so that the simplex
  // steps are relative for the two small positive parameters.
  nlopt::opt opt(nlopt::LN_BOBYQA, 3);
  opt.set_lower_bounds({-10.0, std::log(1e-6), std::log(1e-6)});
  opt.set_upper_bounds({10.0, std::log(1.0), std::log(1.0)});
  opt.set_initial_step({0.02, 0.05, 0.05});
  opt.set_xtol_rel(1e-7);
  opt.set_ftol_abs(1e-14);
  opt.set_maxeval(max_evaluations);
  struct Context {
    const SweepData* data;
    double alpha;
    int evaluations;
  } ctx{&d, start.alpha, 0};
  auto model_at = [&](const std::vector<double>& x) {
    return Duffing{{std::exp(x[2]), start.alpha, x[0], std::exp(x[1]), start.Omega}};
  };
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* p) {
        auto& c = *static_cast<Context*>(p);
        ++c.evaluations;
        return sum_of_squares(numerical_residuals(*c.data, Duffing{{std::exp(x[2]), c.alpha, x[0], std::exp(x[1]), 0.9}}));
      },
      &ctx);
  // The analytic step's eta = F0 puts the peak amplitude near F0 / (eta Omega), which for a
  // strongly softening model can lie past the barrier, where the continued curve has no high
  // branch. Start instead with the forcing that puts that peak at the largest sample.
  Duffing first = start;
  const auto top = std::max_element(d.amplitude.begin(), d.amplitude.end()) - d.amplitude.begin();
  first.F = std::min(start.F, d.amplitude[std::size_t(top)] * start.eta * d.omega[std::size_t(top)]);
  std::vector<double> x = {first.beta, std::log(first.F), std::log(first.eta)};
  double ssr = 0.0;
  f.stop_reason = minimise(opt, x, ssr);
  f.algorithm = "NLopt LN_BOBYQA";
  f.evaluations = ctx.evaluations;
  f.model = model_at(x);
  f.values = {f.model.beta, f.model.F, f.model.eta};
  // Curvature by central differences of the residuals in (beta, F, eta), relative steps.
  const std::vector<double> r0 = numerical_residuals(d, f.model);
  Eigen::MatrixXd J(r0.size(), 3);
  for (int k = 0; k < 3; ++k) {
    std::vector<double> up = f.values, down = f.values;
    const double h = 1e-4 * std::max(std::fabs(f.values[k]), 1e-6);
    up[k] += h;
    down[k] -= h;
    const auto ru = numerical_residuals(d, Duffing{{up[2], start.alpha, up[0], up[1], start.Omega}});
    const auto rd = numerical_residuals(d, Duffing{{down[2], start.alpha, down[0], down[1], start.Omega}});
    for (std::size_t i = 0; i < r0.size(); ++i) J(Eigen::Index(i), k) = (ru[i] - rd[i]) / (2 * h);
  }
  ssr = sum_of_squares(r0);
  f.std_errors = standard_errors(J, ssr);
  f.cost = std::sqrt(ssr);
  f.rms = std::sqrt(ssr / double(d.omega.size()));
  return f;
}

}  // namespace escapade
