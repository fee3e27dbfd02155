#include "escapade/continuation/frequency_response.hpp"

#include "escapade/continuation/analytic.hpp"
#include "escapade/orbit/attractors.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace escapade {

namespace {

using Vec3 = Eigen::Vector3d;
using Jacobian = Eigen::Matrix<double, 2, 3>;

// G(u) = P(y0; Omega) - y0 at u = (x0, v0, Omega), with its Jacobian [M - I, dP/dOmega].
struct Evaluation {
  Vec3 u;
  FlowResult flow;
  State residual;
  Jacobian jacobian;
};

class PeriodMapOnCurve {
 public:
  PeriodMapOnCurve(const Duffing& model, int steps_per_period, int& evaluations)
      : model_(model), steps_(steps_per_period), evaluations_(evaluations) {}

  Duffing model_at(double omega) const {
    Duffing m = model_;
    m.Omega = omega;
    return m;
  }

  Evaluation at(const Vec3& u) const {
    ++evaluations_;
    Evaluation e{u, flow_with_variations(model_at(u[2]), u.head<2>(), 0.0, 1, steps_), {}, {}};
    e.residual = e.flow.y - u.head<2>();
    e.jacobian.leftCols<2>() = e.flow.phi - Matrix2::Identity();
    e.jacobian.col(2) = e.flow.d_omega;
    return e;
  }

  PeriodicOrbit orbit(const Vec3& u) const { return orbit_from_flow(u.head<2>(), at(u).flow); }

 private:
  Duffing model_;
  int steps_;
  int& evaluations_;
};

// The unit tangent of the curve: the null vector of the 2 x 3 Jacobian (the cross product of its
// rows), oriented along the previous tangent.
Vec3 tangent(const Jacobian& j, const Vec3& previous) {
  Vec3 t = Vec3(j.row(0)).cross(Vec3(j.row(1))).normalized();
  return t.dot(previous) < 0.0 ? Vec3(-t) : t;
}

// Newton on {G(u) = 0, t . (u - predicted) = 0}: the point of the curve on the hyperplane through
// the predicted point normal to the tangent.
std::optional<Evaluation> correct(const PeriodMapOnCurve& map, Vec3 u, const Vec3& t, double tolerance, int& iterations) {
  const Vec3 predicted = u;
  for (iterations = 1; iterations <= 8; ++iterations) {
    const Evaluation e = map.at(u);
    if (!e.residual.allFinite()) return std::nullopt;
    Eigen::Matrix3d a;
    a.topRows<2>() = e.jacobian;
    a.row(2) = t.transpose();
    Vec3 rhs;
    rhs << -e.residual, -t.dot(u - predicted);
    const Vec3 du = a.fullPivLu().solve(rhs);
    if (e.residual.norm() < tolerance && du.norm() < 1e3 * tolerance) return e;
    u += du;
  }
  return std::nullopt;
}

// Newton on {G(u) = 0, indicator(M) = 0}, the gradient of the indicator by central differences:
// det(M - I) locates a fold (a multiplier +1), det(M + I) a period doubling (a multiplier -1).
template <class Indicator>
std::optional<Vec3> refine(const PeriodMapOnCurve& map, Vec3 u, Indicator indicator, double omega_tolerance) {
  auto value = [&](const Vec3& w) { return indicator(map.at(w).flow.phi); };
  for (int it = 0; it < 30; ++it) {
    const Evaluation e = map.at(u);
    Eigen::Matrix3d a;
    a.topRows<2>() = e.jacobian;
    const double delta = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Vec3 step = Vec3::Zero();
      step[k] = delta;
      a(2, k) = (value(u + step) - value(u - step)) / (2 * delta);
    }
    Vec3 rhs;
    rhs << -e.residual, -indicator(e.flow.phi);
    const Vec3 du = a.fullPivLu().solve(rhs);
    if (!du.allFinite()) return std::nullopt;
    u += du;
    if (std::fabs(du[2]) < omega_tolerance && du.head<2>().norm() < 1e-9) return u;
  }
  return std::nullopt;
}

// Where Omega turns on the arc from u (tangent t) over arclength h: bisection on the tangent's
// Omega component of corrected points. Slower than Newton, but it cannot leave the curve.
std::optional<Vec3> bisect_fold(const PeriodMapOnCurve& map, const Vec3& u, const Vec3& t, double h, double tolerance) {
  double lo = 0.0, hi = h;
  std::optional<Vec3> best;
  for (int it = 0; it < 60 && hi - lo > 1e-3 * tolerance; ++it) {
    const double mid = 0.5 * (lo + hi);
    int iterations = 0;
    const auto e = correct(map, u + mid * t, t, tolerance, iterations);
    if (!e) return best;
    best = e->u;
    (tangent(e->jacobian, t)[2] * t[2] > 0.0 ? lo : hi) = mid;
  }
  return best;
}

double fold_indicator(const Matrix2& m) { return (m - Matrix2::Identity()).determinant(); }
double doubling_indicator(const Matrix2& m) { return (m + Matrix2::Identity()).determinant(); }

// Segments between folds get branch names: with two folds the outer segment of larger amplitude
// is "high", the other "low" and the middle "saddle".
void name_branches(FrequencyResponse& r, const std::vector<std::size_t>& fold_index) {
  const std::size_t segments = fold_index.size() + 1;
  auto segment_of = [&](std::size_t i) {
    return std::size_t(std::upper_bound(fold_index.begin(), fold_index.end(), i) - fold_index.begin());
  };
  std::vector<std::string> names(segments);
  if (segments == 1) {
    names[0] = "single";
  } else if (segments == 3) {
    const bool first_high = r.points.front().orbit.amplitude > r.points.back().orbit.amplitude;
    names = {first_high ? "high" : "low", "saddle", first_high ? "low" : "high"};
    r.folds[0].name = first_high ? "jump-down" : "jump-up";
    r.folds[1].name = first_high ? "jump-up" : "jump-down";
  } else {
    for (std::size_t s = 0; s < segments; ++s) names[s] = "segment-" + std::to_string(s);
  }
  for (std::size_t i = 0; i < r.points.size(); ++i) r.points[i].branch = names[segment_of(i)];
}

}  // namespace

FrequencyResponse continue_frequency_response(const Duffing& model, const ContinuationSettings& s) {
  if (!(s.omega_min > 0.0 && s.omega_max > s.omega_min))
    throw std::invalid_argument("the Omega range must satisfy 0 < omega_min < omega_max");
  if (!(s.initial_step > 0.0 && s.min_step > 0.0 && s.max_step >= s.min_step))
    throw std::invalid_argument("continuation steps must be positive with min_step <= max_step");
  FrequencyResponse r{model, s, {}, {}, {}, 0, false};
  const PeriodMapOnCurve map(model, s.steps_per_period, r.period_map_evaluations);

  Duffing start_model = model;
  start_model.Omega = s.omega_min;
  const auto start_orbits = find_period_one_orbits(start_model, {s.steps_per_period, 40, s.tolerance});
  if (start_orbits.empty()) throw std::runtime_error("no period-1 orbit found at omega_min");
  Vec3 u;
  u << start_orbits.front().y0, s.omega_min;
  Evaluation e = map.at(u);
  Vec3 t = tangent(e.jacobian, Vec3(0.0, 0.0, 1.0));
  r.points.push_back({u[2], orbit_from_flow(u.head<2>(), e.flow), ""});

  std::vector<std::size_t> fold_index;
  double h = s.initial_step;
  while (int(r.points.size()) < s.max_points) {
    int iterations = 0;
    const auto next = correct(map, u + h * t, t, s.tolerance, iterations);
    if (!next) {
      h *= 0.5;
      if (h < s.min_step) throw std::runtime_error("continuation stalled at Omega = " + std::to_string(u[2]));
      continue;
    }
    const Vec3 t_next = tangent(next->jacobian, t);
    const Vec3 u_next = next->u;
    // A fold: Omega turns back (its tangent component changes sign).
    if (t[2] * t_next[2] < 0.0) {
      const double theta = t[2] / (t[2] - t_next[2]);
      auto fold = refine(map, u + theta * (u_next - u), fold_indicator, s.special_tolerance);
      if (!fold) {  // Newton's start was too far: bisect along the arc, then polish
        const auto near = bisect_fold(map, u, t, h, s.tolerance);
        if (near) fold = refine(map, *near, fold_indicator, s.special_tolerance);
        if (!fold) fold = near;
      }
      if (!fold) throw std::runtime_error("fold refinement failed near Omega = " + std::to_string(u[2]));
      r.folds.push_back({SpecialPoint::Kind::fold, (*fold)[2], map.orbit(*fold), "fold"});
      fold_index.push_back(r.points.size());
    }
    // A period doubling: a multiplier crosses -1.
    const double d0 = doubling_indicator(e.flow.phi), d1 = doubling_indicator(next->flow.phi);
    if (d0 * d1 < 0.0) {
      const double theta = d0 / (d0 - d1);
      if (const auto pd = refine(map, u + theta * (u_next - u), doubling_indicator, s.special_tolerance))
        r.period_doublings.push_back({SpecialPoint::Kind::period_doubling, (*pd)[2], map.orbit(*pd), "period-doubling"});
    }
    u = u_next;
    t = t_next;
    e = *next;
    if (u[2] > s.omega_max || u[2] < s.omega_min) {
      r.complete = true;
      break;
    }
    r.points.push_back({u[2], orbit_from_flow(u.head<2>(), e.flow), ""});
    h = iterations <= 2 ? std::min(1.5 * h, s.max_step) : iterations >= 5 ? std::max(0.7 * h, s.min_step) : h;
  }
  name_branches(r, fold_index);
  return r;
}

std::vector<PeriodicOrbit> orbits_at(const FrequencyResponse& r, double omega, const ShootingOptions& options) {
  Duffing at = r.model;
  at.Omega = omega;
  std::vector<PeriodicOrbit> orbits;
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    const ResponsePoint &a = r.points[i - 1], &b = r.points[i];
    if ((a.omega - omega) * (b.omega - omega) > 0.0 || a.omega == b.omega) continue;
    const double w = (omega - a.omega) / (b.omega - a.omega);
    const auto orbit = shoot(at, (1 - w) * a.orbit.y0 + w * b.orbit.y0, options);
    if (orbit) add_distinct(orbits, *orbit);
  }
  sort_by_amplitude(orbits);
  return orbits;
}

std::vector<PeriodicOrbit> continued_orbits(const Duffing& model, const ShootingOptions& options) {
  ContinuationSettings s;
  const double resonance = std::sqrt(std::max(model.alpha, 1e-12));
  s.omega_min = 0.75 * std::min(model.Omega, resonance);
  double top = std::max(model.Omega, resonance);
  if (model.beta != 0.0 && model.alpha > 0.0)
    for (double f : harmonic_balance_folds(model, s.omega_min, 3.0 * top).omega) top = std::max(top, f);
  s.omega_max = 1.1 * top;
  s.steps_per_period = 256;  // the curve only guides; shooting at Omega gives the accuracy
  s.tolerance = 1e-9;
  return orbits_at(continue_frequency_response(model, s), model.Omega, options);
}

}  // namespace escapade
