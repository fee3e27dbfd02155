#include "escapade/continuation/frequency_response.hpp"

#include "escapade/core/orbit/attractors.hpp"
#include "escapade/core/orbit/landscape.hpp"
#include "escapade/models/registry.hpp"
#include "escapade/orbit/setup_bound.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <optional>
#include <limits>
#include <stdexcept>

namespace escapade {

namespace {

// A point u = (y0, p) of the curve's space.
template <class S>
using Vec = Eigen::Matrix<double, S::dim + 1, 1>;
template <class S>
using Jacobian = Eigen::Matrix<double, S::dim, S::dim + 1>;
template <class S>
using Square = Eigen::Matrix<double, S::dim + 1, S::dim + 1>;

// G(u) = P(y0; p) - y0 at u = (y0, p), with its Jacobian [M - I, dP/dp].
template <class S>
struct Evaluation {
  Vec<S> u;
  FlowResult<S> flow;
  typename S::State residual;
  Jacobian<S> jacobian;
};

template <class S>
class PeriodMapOnCurve {
 public:
  static constexpr int n = S::dim;
  PeriodMapOnCurve(const S& model, const std::string& parameter, int steps_per_period, int& evaluations)
      : model_(model), index_(int(parameter_index(model, parameter))),
        steps_(steps_per_period), evaluations_(evaluations) {}

  S model_at(double p) const {
    S m = model_;
    set_parameter_value(m, std::size_t(index_), p);
    return m;
  }

  Evaluation<S> at(const Vec<S>& u) const {
    ++evaluations_;
    Evaluation<S> e{u, flow_with_variations(model_at(u[n]), typename S::State(u.template head<n>()), 0.0, 1, steps_, index_),
                    {}, {}};
    e.residual = e.flow.y - u.template head<n>();
    e.jacobian.template leftCols<n>() = e.flow.phi - Matrix<S>::Identity();
    e.jacobian.col(n) = e.flow.d_parameter;
    return e;
  }

  PeriodicOrbit<S> orbit(const Vec<S>& u) const {
    return orbit_from_flow<S>(typename S::State(u.template head<n>()), at(u).flow);
  }

 private:
  S model_;
  int index_;
  int steps_;
  int& evaluations_;
};

// The unit tangent of the curve: the null vector of the n x (n+1) Jacobian (for n = 2 the cross
// product of its rows), oriented along the previous tangent.
template <class S>
Vec<S> tangent(const Jacobian<S>& j, const Vec<S>& previous) {
  Vec<S> t;
  if constexpr (S::dim == 2) {
    t = Eigen::Vector3d(j.row(0)).cross(Eigen::Vector3d(j.row(1))).normalized();
  } else {
    Square<S> a = Square<S>::Zero();
    a.template topRows<S::dim>() = j;
    a.row(S::dim) = previous.transpose();
    Vec<S> rhs = Vec<S>::Zero();
    rhs[S::dim] = 1.0;
    t = a.fullPivLu().solve(rhs).normalized();
  }
  return t.dot(previous) < 0.0 ? Vec<S>(-t) : t;
}

// Newton on {G(u) = 0, t . (u - predicted) = 0}: the point of the curve on the hyperplane through
// the predicted point normal to the tangent.
template <class S>
std::optional<Evaluation<S>> correct(const PeriodMapOnCurve<S>& map, Vec<S> u, const Vec<S>& t, double tolerance,
                                     int& iterations) {
  const Vec<S> predicted = u;
  for (iterations = 1; iterations <= 8; ++iterations) {
    const Evaluation<S> e = map.at(u);
    if (!e.residual.allFinite()) return std::nullopt;
    Square<S> a;
    a.template topRows<S::dim>() = e.jacobian;
    a.row(S::dim) = t.transpose();
    Vec<S> rhs;
    rhs << -e.residual, -t.dot(u - predicted);
    const Vec<S> du = a.fullPivLu().solve(rhs);
    if (e.residual.norm() < tolerance && du.norm() < 1e3 * tolerance) return e;
    u += du;
  }
  return std::nullopt;
}

// Newton on {G(u) = 0, indicator(M) = 0}, the gradient of the indicator by central differences:
// det(M - I) locates a fold (a multiplier +1), det(M + I) a period doubling (a multiplier -1).
template <class S, class Indicator>
std::optional<Vec<S>> refine(const PeriodMapOnCurve<S>& map, Vec<S> u, Indicator indicator, double tolerance) {
  constexpr int n = S::dim;
  auto value = [&](const Vec<S>& w) { return indicator(map.at(w).flow.phi); };
  for (int it = 0; it < 30; ++it) {
    const Evaluation<S> e = map.at(u);
    Square<S> a;
    a.template topRows<n>() = e.jacobian;
    const double delta = 1e-6;
    for (int k = 0; k <= n; ++k) {
      Vec<S> step = Vec<S>::Zero();
      step[k] = delta;
      a(n, k) = (value(u + step) - value(u - step)) / (2 * delta);
    }
    Vec<S> rhs;
    rhs << -e.residual, -indicator(e.flow.phi);
    const Vec<S> du = a.fullPivLu().solve(rhs);
    if (!du.allFinite()) return std::nullopt;
    u += du;
    if (std::fabs(du[n]) < tolerance && du.template head<n>().norm() < 1e-9) return u;
  }
  return std::nullopt;
}

// Where Omega turns on the arc from u (tangent t) over arclength h: bisection on the tangent's
// Omega component of corrected points. Slower than Newton, but it cannot leave the curve.
template <class S>
std::optional<Vec<S>> bisect_fold(const PeriodMapOnCurve<S>& map, const Vec<S>& u, const Vec<S>& t, double h,
                                  double tolerance) {
  double lo = 0.0, hi = h;
  std::optional<Vec<S>> best;
  for (int it = 0; it < 60 && hi - lo > 1e-3 * tolerance; ++it) {
    const double mid = 0.5 * (lo + hi);
    int iterations = 0;
    const auto e = correct(map, u + mid * t, t, tolerance, iterations);
    if (!e) return best;
    best = e->u;
    (tangent<S>(e->jacobian, t)[S::dim] * t[S::dim] > 0.0 ? lo : hi) = mid;
  }
  return best;
}

template <class M>
double fold_indicator(const M& m) {
  return (m - M::Identity()).determinant();
}
template <class M>
double doubling_indicator(const M& m) {
  return (m + M::Identity()).determinant();
}

// The branch that crosses the curve at branch point b: there the Jacobian [M - I, dP/dp] has a
// two-dimensional null space, the curve's tangent and the other branch's direction; the smallest
// two right singular vectors span it, and their combination orthogonal to the curve's tangent
// starts the branch (a predictor off the curve by one initial step, corrected on the hyperplane
// normal to it, which the curve itself meets only far away). Followed as the curve is, until it
// leaves the range, comes back to a branch point, or stalls.
template <class S>
Branch<S> follow_branch(const PeriodMapOnCurve<S>& map, const ContinuationSettings& s,
                        const std::vector<std::pair<Evaluation<S>, Vec<S>>>& crossings, std::size_t b, int direction) {
  constexpr int n = S::dim;
  const Evaluation<S>& at = crossings[b].first;
  const Vec<S>& curve = crossings[b].second;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(at.jacobian), Eigen::ComputeFullV);
  const Eigen::MatrixXd null = svd.matrixV().rightCols(2);
  const Eigen::Vector2d a = null.transpose() * Eigen::VectorXd(curve);
  Branch<S> branch;
  branch.branch_point = b;
  branch.direction = direction;
  branch.points.push_back({at.u[n], orbit_from_flow<S>(typename S::State(at.u.template head<n>()), at.flow), ""});
  // The curve's tangent must lie in that null space (|a| = 1) and the space be two-dimensional (the
  // second smallest singular value small beside the largest): else this is no simple branch point.
  const Eigen::VectorXd sv = svd.singularValues();
  if (!(a.norm() > 0.5) || !(sv[sv.size() - 1] < 1e-2 * sv[0])) return branch;  // not followed: complete stays false
  Vec<S> t = Vec<S>(null * Eigen::Vector2d(-a[1], a[0])).normalized() * double(direction);
  Vec<S> u = at.u;
  double h = s.initial_step;
  const int most = std::max(2, s.max_points / 4);
  while (int(branch.points.size()) < most) {
    int iterations = 0;
    const auto next = correct(map, Vec<S>(u + h * t), t, s.tolerance, iterations);
    if (!next) {
      h *= 0.5;
      if (h < s.min_step) return branch;  // stalled: complete stays false
      continue;
    }
    t = tangent<S>(next->jacobian, t);
    u = next->u;
    branch.points.push_back({u[n], orbit_from_flow<S>(typename S::State(u.template head<n>()), next->flow), ""});
    if (u[n] > s.upper || u[n] < s.lower) {  // kept: crossings up to the range's end are read off it
      branch.complete = true;
      return branch;
    }
    for (const auto& c : crossings)  // back on the curve at a branch point (its own, or another)
      if (branch.points.size() > 4 && (u - c.first.u).norm() < 2.0 * h) {
        branch.complete = true;
        return branch;
      }
    h = iterations <= 2 ? std::min(1.5 * h, s.max_step) : iterations >= 5 ? std::max(0.7 * h, s.min_step) : h;
  }
  return branch;
}

// Segments between folds get branch names: with two folds the outer segment of larger amplitude
// is "high", the other "low" and the middle "saddle".
template <class S>
void name_branches(FrequencyResponse<S>& r, const std::vector<std::size_t>& fold_index) {
  const bool omega = r.settings.parameter == "Omega";  // jump-up and jump-down are frequencies
  const std::size_t segments = fold_index.size() + 1;
  auto segment_of = [&](std::size_t i) {
    return std::size_t(std::upper_bound(fold_index.begin(), fold_index.end(), i) - fold_index.begin());
  };
  std::vector<std::string> names(segments);
  if (segments == 1) {
    names[0] = "single";
  } else if (segments == 3) {
    // The outer segment that ends at the fold of larger amplitude is the high branch (the first
    // one for a hardening response followed upwards, the last for a softening one).
    const bool first_high = r.folds[0].orbit.amplitude > r.folds[1].orbit.amplitude;
    names = {first_high ? "high" : "low", "saddle", first_high ? "low" : "high"};
    if (omega) {
      r.folds[0].name = first_high ? "jump-down" : "jump-up";
      r.folds[1].name = first_high ? "jump-up" : "jump-down";
    }
  } else {
    for (std::size_t s = 0; s < segments; ++s) names[s] = "segment-" + std::to_string(s);
  }
  for (std::size_t i = 0; i < r.points.size(); ++i) r.points[i].branch = names[segment_of(i)];
}

}  // namespace

template <class S>
FrequencyResponse<S> continue_frequency_response(const S& model, const ContinuationSettings& s) {
  constexpr int n = S::dim;
  validate_model(model);
  check_setup_work(model);
  if (!parameter_info(model, parameter_index(model, s.parameter)).continuable)
    throw std::invalid_argument("continuation cannot vary " + s.parameter + " (it is not a continuable parameter)");
  const bool omega = s.parameter == "Omega";
  if (!(std::isfinite(s.lower) && std::isfinite(s.upper) && s.upper > s.lower && (!omega || s.lower > 0.0)))
    throw std::invalid_argument(omega ? "the Omega range must satisfy 0 < omega_min < omega_max"
                                      : "the range of " + s.parameter + " must satisfy lower < upper, both finite");
  if (!(s.initial_step > 0.0 && s.min_step > 0.0 && s.max_step >= s.min_step))
    throw std::invalid_argument("continuation steps must be positive with min_step <= max_step");
  if (s.steps_per_period < 4) throw std::invalid_argument("steps per period must be >= 4");
  if (s.max_points < 2) throw std::invalid_argument("max points must be >= 2");
  FrequencyResponse<S> r{model, s, {}, {}, {}, {}, {}, 0, false, false, {s.lower, s.upper}};
  const PeriodMapOnCurve<S> map(model, s.parameter, s.steps_per_period, r.period_map_evaluations);
  const ShootingOptions shooting{s.steps_per_period, 40, s.tolerance};
  auto orbits_at_value = [&](double p) { return find_period_one_orbits(map.model_at(p), shooting); };
  // How far past the range the curve may be followed to find the response single-valued: the
  // range's width again on either side (Omega stays above a tenth of the lower end).
  const double width = s.upper - s.lower;
  const double floor = omega ? 0.1 * s.lower : s.lower - width, ceiling = s.upper + width;

  // Single-valued at the curve's point u: no orbit there besides the curve's own (the orbit
  // search may miss a large-amplitude one, so the curve's point counts as found).
  auto single_valued = [&](const Vec<S>& at) {
    for (const auto& o : orbits_at_value(at[n]))
      if ((o.y0 - typename S::State(at.template head<n>())).norm() > 1e-6 * (1.0 + o.y0.norm())) return false;
    return true;
  };

  const S at_lower = map.model_at(s.lower);
  const std::vector<typename S::State> lower_guesses = at_lower.orbit_guesses();  // once: the search and the names
  const std::vector<PeriodicOrbit<S>> start_orbits = find_period_one_orbits(at_lower, lower_guesses, shooting);
  if (start_orbits.empty())
    throw std::runtime_error("no period-1 orbit found at " + s.parameter + " = " + std::to_string(s.lower) +
                             ", the start of the continuation");
  Vec<S> u;
  u << start_orbits.front().y0, s.lower;
  if (!s.start.empty())  // a named orbit: its branch, followed from `lower` as it is
    u << landscape_of(at_lower, start_orbits, &lower_guesses).at(s.start).orbit.y0, s.lower;
  Evaluation<S> e = map.at(u);
  Vec<S> t = tangent<S>(e.jacobian, Vec<S>::Unit(n));
  // Where `lower` has several orbits, the curve through the lowest one is first followed down to
  // where the response is single-valued, and the whole curve is taken from there upwards. Where
  // it stays multi-valued (a symmetric double well has an orbit in each well everywhere), the
  // start stays at `lower` and the result says the range cut the curve off.
  bool lower_cut = false;
  if (start_orbits.size() > 1 && s.start.empty()) {
    Vec<S> d = u, td = tangent<S>(e.jacobian, Vec<S>(-Vec<S>::Unit(n)));
    std::optional<Evaluation<S>> found;
    double h = s.initial_step, last = s.lower;
    for (int k = 0; k < s.max_points / 4 && h >= s.min_step;) {
      int iterations = 0;
      const auto next = correct(map, Vec<S>(d + h * td), td, s.tolerance, iterations);
      if (!next) {
        h *= 0.5;
        continue;
      }
      ++k;
      td = tangent<S>(next->jacobian, td);
      d = next->u;
      if (d[n] > s.upper + width || d[n] < floor) break;
      if (d[n] < s.lower && std::fabs(d[n] - last) >= 0.02 * width) {
        last = d[n];
        if (single_valued(d)) {
          found = next;
          break;
        }
      }
      h = iterations <= 2 ? std::min(1.5 * h, s.max_step) : iterations >= 5 ? std::max(0.7 * h, s.min_step) : h;
    }
    if (found) {
      u = found->u;
      e = *found;
      t = -td;
    } else {
      lower_cut = true;
    }
  }
  const double start = u[n];
  r.covered[0] = r.covered[1] = start;
  r.points.push_back({u[n], orbit_from_flow<S>(typename S::State(u.template head<n>()), e.flow), ""});

  std::vector<std::size_t> fold_index;
  std::vector<std::pair<Evaluation<S>, Vec<S>>> crossings;  // each branch point and the curve's tangent there
  double h = s.initial_step;
  double last_check = std::numeric_limits<double>::quiet_NaN();  // the value past the range last checked
  bool entered = start >= s.lower;  // the curve has been inside [lower, upper]
  while (int(r.points.size()) < s.max_points) {
    int iterations = 0;
    const auto next = correct(map, Vec<S>(u + h * t), t, s.tolerance, iterations);
    if (!next) {
      h *= 0.5;
      if (h < s.min_step) {
        if (entered && (u[n] > s.upper || u[n] < s.lower)) {
          r.cut_off = true;  // past the range (a branch running into the escape): say so, keep the rest
          break;
        }
        throw std::runtime_error("continuation stalled at " + s.parameter + " = " + std::to_string(u[n]));
      }
      continue;
    }
    const Vec<S> t_next = tangent<S>(next->jacobian, t);
    const Vec<S> u_next = next->u;
    // A fold: the parameter turns back (its tangent component changes sign).
    if (t[n] * t_next[n] < 0.0) {
      const double theta = t[n] / (t[n] - t_next[n]);
      auto fold = refine(map, Vec<S>(u + theta * (u_next - u)), fold_indicator<Matrix<S>>, s.special_tolerance);
      if (!fold) {  // Newton's start was too far: bisect along the arc, then polish
        const auto near = bisect_fold(map, u, t, h, s.tolerance);
        if (near) fold = refine(map, *near, fold_indicator<Matrix<S>>, s.special_tolerance);
        if (!fold) fold = near;
      }
      if (!fold) throw std::runtime_error("fold refinement failed near " + s.parameter + " = " + std::to_string(u[n]));
      r.folds.push_back({SpecialPoint<S>::Kind::fold, (*fold)[n], map.orbit(*fold), "fold"});
      fold_index.push_back(r.points.size());
    }
    // A branch point: a real multiplier through +1 (det(M - I) changes sign) where the parameter
    // goes on the same way; refined by bisection along the arc on det(M - I).
    const double f0 = fold_indicator(e.flow.phi), f1 = fold_indicator(next->flow.phi);
    if (f0 * f1 < 0.0 && t[n] * t_next[n] > 0.0) {
      double lo = 0.0, hi = h, value = u_next[n];
      std::optional<Evaluation<S>> at;
      for (int it = 0; it < 60 && hi - lo > 1e-3 * s.tolerance; ++it) {
        const double mid = 0.5 * (lo + hi);
        int its = 0;
        const auto m = correct(map, Vec<S>(u + mid * t), t, s.tolerance, its);
        if (!m) break;
        at = m;
        value = m->u[n];
        (fold_indicator(m->flow.phi) * f0 > 0.0 ? lo : hi) = mid;
      }
      if (at) {
        r.branch_points.push_back({SpecialPoint<S>::Kind::branch_point, value,
                                   orbit_from_flow<S>(typename S::State(at->u.template head<n>()), at->flow),
                                   "branch-point"});
        crossings.push_back({*at, t});
      }
    }
    // A period doubling: a multiplier crosses -1.
    const double d0 = doubling_indicator(e.flow.phi), d1 = doubling_indicator(next->flow.phi);
    if (d0 * d1 < 0.0) {
      const double theta = d0 / (d0 - d1);
      if (const auto pd = refine(map, Vec<S>(u + theta * (u_next - u)), doubling_indicator<Matrix<S>>, s.special_tolerance))
        r.period_doublings.push_back({SpecialPoint<S>::Kind::period_doubling, (*pd)[n], map.orbit(*pd), "period-doubling"});
    }
    u = u_next;
    t = t_next;
    e = *next;
    const bool outside = u[n] > s.upper || u[n] < s.lower;
    if (!outside) entered = true;
    if (!entered && (u[n] > ceiling || u[n] < floor)) {
      r.cut_off = true;  // from a start below the range, the curve ran away from it
      break;
    }
    if (entered && outside && !s.start.empty()) {
      r.complete = true;  // one named branch across the range: the other orbits are not asked for
      break;
    }
    if (entered && outside) {
      // Past the range: done where this is the only orbit; else follow the curve on (it turns
      // back at a fold out there), checking again a fiftieth of the range further on.
      if (std::fabs(u[n] - last_check) >= 0.02 * width || last_check != last_check) {
        last_check = u[n];
        if (single_valued(u)) {
          r.complete = true;
          break;
        }
      }
      if (u[n] > ceiling || u[n] < floor) {
        r.cut_off = true;
        break;
      }
    } else {
      last_check = std::numeric_limits<double>::quiet_NaN();
    }
    r.covered[0] = std::min(r.covered[0], u[n]);
    r.covered[1] = std::max(r.covered[1], u[n]);
    r.points.push_back({u[n], orbit_from_flow<S>(typename S::State(u.template head<n>()), e.flow), ""});
    h = iterations <= 2 ? std::min(1.5 * h, s.max_step) : iterations >= 5 ? std::max(0.7 * h, s.min_step) : h;
  }
  if (lower_cut) {
    r.cut_off = true;
    r.complete = false;
  }
  name_branches(r, fold_index);
  if (s.follow_branches)
    for (std::size_t b = 0; b < crossings.size(); ++b)
      for (const int direction : {1, -1}) {
        Branch<S> branch = follow_branch(map, s, crossings, b, direction);
        branch.name = "branch-" + std::to_string(b + 1) + (direction > 0 ? "+" : "-");
        for (ResponsePoint<S>& p : branch.points) p.branch = branch.name;
        r.branches.push_back(std::move(branch));
      }
  return r;
}

template <class S>
std::vector<PeriodicOrbit<S>> orbits_at(const FrequencyResponse<S>& r, double value, const ShootingOptions& options) {
  S at = r.model;
  set_parameter(at, r.settings.parameter, value);
  std::vector<PeriodicOrbit<S>> orbits;
  const auto crossing = [&](const std::vector<ResponsePoint<S>>& points) {
    for (std::size_t i = 1; i < points.size(); ++i) {
      const ResponsePoint<S> &a = points[i - 1], &b = points[i];
      if ((a.value - value) * (b.value - value) > 0.0 || a.value == b.value) continue;
      const double w = (value - a.value) / (b.value - a.value);
      const auto orbit = shoot(at, typename S::State((1 - w) * a.orbit.y0 + w * b.orbit.y0), options);
      if (orbit) add_distinct(orbits, *orbit);
    }
  };
  crossing(r.points);
  for (const Branch<S>& b : r.branches) crossing(b.points);
  sort_by_amplitude(orbits);
  return orbits;
}

namespace {

// continued_orbits with the model's guesses given (computed once by a caller that needs them again).
template <class S>
std::vector<PeriodicOrbit<S>> continued_from(const S& model, const std::vector<typename S::State>& guesses,
                                             const ShootingOptions& options) {
  ContinuationSettings s;
  const std::array<double, 2> range = model.response_range();
  s.lower = range[0];
  s.upper = range[1];
  s.steps_per_period = 256;  // the curve only guides; shooting at Omega gives the accuracy
  s.tolerance = 1e-9;
  // Several degrees of freedom: the branches out of branch points too (localised orbits). One: as
  // ever (a symmetric well's pitchforks are the guesses' to find), which keeps its orbits' bits.
  s.follow_branches = S::dof > 1;
  std::vector<PeriodicOrbit<S>> orbits = orbits_at(continue_frequency_response(model, s), model.Omega, options);
  // The one curve through the lowest orbit at the range's start can miss a branch that is not
  // connected to it (an isola, or one cut off by the range): the orbits shooting finds from the
  // model's guesses join them.
  for (const PeriodicOrbit<S>& o : find_period_one_orbits(model, guesses, options)) add_distinct(orbits, o);
  sort_by_amplitude(orbits);
  return orbits;
}

}  // namespace

template <class S>
std::vector<PeriodicOrbit<S>> continued_orbits(const S& model, const ShootingOptions& options) {
  return continued_from(model, model.orbit_guesses(), options);
}

template <class S>
Landscape<S> continued_landscape(const S& model, const ShootingOptions& options) {
  validate_model(model);
  check_setup_work(model);
  const std::vector<typename S::State> guesses = model.orbit_guesses();  // once: the orbit search and the names
  return landscape_of(model, continued_from(model, guesses, options), &guesses);
}

#define ESCAPADE_INSTANTIATE(M)                                                                                  \
  template Landscape<M> continued_landscape<M>(const M&, const ShootingOptions&);                                \
  template FrequencyResponse<M> continue_frequency_response<M>(const M&, const ContinuationSettings&);           \
  template std::vector<PeriodicOrbit<M>> orbits_at<M>(const FrequencyResponse<M>&, double, const ShootingOptions&); \
  template std::vector<PeriodicOrbit<M>> continued_orbits<M>(const M&, const ShootingOptions&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
