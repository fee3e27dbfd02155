#include "escapade/basins/basins.hpp"

#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/ode/rk4.hpp"
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/core/orbit/landscape.hpp"
#include "escapade/models/registry.hpp"
#include "escapade/orbit/setup_bound.hpp"

#include <omp.h>

#include <mutex>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <stdexcept>

namespace escapade {

namespace {

// Lanes of one lockstep block: eight AVX-512 registers of doubles. The lane loop runs once per
// RK4 step over all of them; its independent iterations hide the latency of the step's chain of
// dependent multiply-adds, which one register's worth of lanes would leave exposed (bench/basins.py
// measures the grid's cost).
constexpr int lanes = 64;

double section_angle(double phase) {
  double theta = std::fmod(phase, 2.0 * pi);
  if (theta < 0.0) theta += 2.0 * pi;
  return theta >= 2.0 * pi ? 0.0 : theta;
}

// Axis with exact point symmetry: for lo = -hi, axis[n-1-j] == -axis[j] bit for bit.
std::vector<double> make_axis(double lo, double hi, int n) {
  std::vector<double> a(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) a[std::size_t(j)] = (double(n - 1 - j) * lo + double(j) * hi) / double(n - 1);
  return a;
}

template <class S>
struct Classifier {
  std::vector<CaptureBall<S>> balls;
  double bound = 10.0;
  int max_periods = 0;
  // The label of a section point after `periods` periods, or -1 while undecided.
  template <class Y>
  int operator()(const Y& y, int periods) const {
    for (std::size_t a = 0; a < balls.size(); ++a)
      if (balls[a].contains(y)) return int(a);
    if (outside<S>(y, bound)) return int(balls.size());        // diverged (NaN included)
    if (periods >= max_periods) return int(balls.size()) + 1;  // undetermined
    return -1;
  }
};

// One thread's lockstep block: pulls grid points from `next` until none is left. A grid point
// (x[j], v[i]) is `base` with its coordinates ix = x[j] and iv = v[i].
template <class S, int L, class Flow, class NextPoint>
ESCAPADE_KERNEL void run_block(const Flow& stepper, const Classifier<S>& classify, const std::vector<double>& xs,
               const std::vector<double>& vs, const typename S::State& base, int ix, int iv, NextPoint&& next_point,
               std::uint8_t* labels, Progress* progress) {
  constexpr int n = S::dim;
  const std::int64_t nx = std::int64_t(xs.size()), total = nx * std::int64_t(vs.size());
  alignas(64) double X[n][L];
  std::int64_t point[L];
  int periods[L];
  bool active[L];
  int running = 0;
  std::int64_t decided = 0;
  auto lane = [&](int l) {
    typename S::State y;
    for (int i = 0; i < n; ++i) y[i] = X[i][l];
    return y;
  };
  auto take = [&](int l) {
    for (;;) {
      const std::int64_t p = next_point();
      if (p >= total) break;
      typename S::State y = base;
      y[ix] = xs[std::size_t(p % nx)];
      y[iv] = vs[std::size_t(p / nx)];
      const int label = classify(y, 0);
      if (label >= 0) {
        labels[p] = std::uint8_t(label);
        ++decided;
        continue;
      }
      for (int i = 0; i < n; ++i) X[i][l] = y[i];
      point[l] = p;
      periods[l] = 0;
      active[l] = true;
      ++running;
      return;
    }
    for (int i = 0; i < n; ++i) X[i][l] = 0.0;  // an idle lane steps from rest: finite, and no one reads it
    active[l] = false;
  };
  for (int l = 0; l < L; ++l) take(l);
  while (running > 0) {
    stepper.template period_lanes<L>(&X[0][0]);
    for (int l = 0; l < L; ++l) {
      if (!active[l]) continue;
      const int label = classify(lane(l), ++periods[l]);
      if (label < 0) continue;
      labels[point[l]] = std::uint8_t(label);
      ++decided;
      --running;
      take(l);
    }
    if (progress && decided > 0) {
      progress->add(decided);
      decided = 0;
    }
    if (progress && progress->cancelled()) break;  // the points left stay undetermined
  }
  if (progress && decided > 0) progress->add(decided);
}

bool finite(double a) { return std::isfinite(a); }

// The state index of a coordinate named `name` (empty: `fallback`); std::invalid_argument naming
// the model's coordinates otherwise.
template <class S>
int coordinate(const S& model, const std::string& name, int fallback) {
  if (name.empty()) return fallback;
  std::string known;
  for (int i = 0; i < S::dim; ++i) {
    if (name == state_name(model, i)) return i;
    known += (i ? ", " : "") + state_name(model, i);
  }
  throw std::invalid_argument("no coordinate '" + name + "' (" + S::kind + " has " + known + ")");
}

// The slice's coordinates and base point from the settings, into r.
template <class S>
void resolve_slice(const S& model, const BasinSettings& s, const Landscape<S>& landscape,
                   const std::vector<PeriodicOrbit<S>>& stable_orbits, double t0, BasinResult<S>& r) {
  r.x_index = coordinate(model, s.x_axis, 0);
  r.v_index = coordinate(model, s.v_axis, S::dof);
  if (r.x_index == r.v_index) throw std::invalid_argument("the slice needs two different coordinates");
  r.base = S::State::Zero();
  r.through = s.through;
  if (s.through.empty() && S::dof > 1) {
    for (const LandscapeOrbit<S>& o : landscape.orbits)  // the first stable orbit given, by its landscape name
      if ((o.orbit.y0 - stable_orbits.front().y0).norm() < 1e-7) r.through = o.name;
  }
  if (!r.through.empty()) r.base = orbit_point_at(model, landscape.at(r.through).orbit.y0, t0);
  for (const auto& [name, value] : s.at) {
    if (!std::isfinite(value)) throw std::invalid_argument("the slice's value of " + name + " must be finite");
    r.base[coordinate(model, name, 0)] = value;
  }
}

}  // namespace

template <class S>
CaptureCheck check_points_lanes(const S& model, const std::vector<typename S::State>& points,
                                const typename S::State& center, double phase, int periods, double tolerance,
                                int steps_per_period) {
  constexpr int n = S::dim;
  CaptureCheck check;
  check.periods = periods;
  check.samples = int(points.size());
  with_lanes(model, [&](const auto& lane_model) {
  const PeriodFlow<std::decay_t<decltype(lane_model)>> stepper(lane_model, section_angle(phase), steps_per_period);
  for (std::size_t first = 0; first < points.size(); first += lanes) {
    alignas(64) double X[n][lanes];
    const std::size_t count = std::min<std::size_t>(lanes, points.size() - first);
    for (std::size_t l = 0; l < std::size_t(lanes); ++l) {
      const typename S::State& p = l < count ? points[first + l] : center;  // padding: never read back
      for (int i = 0; i < n; ++i) X[i][l] = p[i];
    }
    for (int k = 0; k < periods; ++k) stepper.template period_lanes<lanes>(&X[0][0]);
    for (std::size_t l = 0; l < count; ++l) {
      double d2 = 0.0;
      for (int i = 0; i < n; ++i) d2 += (X[i][l] - center[i]) * (X[i][l] - center[i]);
      const double d = std::sqrt(d2);
      check.worst_distance =
          std::isfinite(d) ? std::max(check.worst_distance, d) : std::numeric_limits<double>::infinity();
    }
  }
  });
  check.safe = check.worst_distance < tolerance;
  return check;
}

template <class S>
CaptureCheck check_capture_lanes(const S& model, const CaptureBall<S>& ball, double phase, int periods,
                                 double tolerance, int steps_per_period) {
  return check_points_lanes(model, capture_samples(ball), ball.center, phase, periods, tolerance, steps_per_period);
}

template <class S>
CaptureBall<S> safe_capture_ball_lanes(const S& model, const typename S::State& center,
                                       const std::vector<typename S::State>& others, double phase,
                                       CaptureCheck* check_out) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const auto& o : others) nearest = std::min(nearest, (o - center).norm());
  CaptureBall<S> ball{center, 0.5 * nearest};
  CaptureCheck check = check_capture_lanes(model, ball, phase);
  for (int i = 0; i < 30 && !check.safe; ++i) {
    ball.radius *= 0.8;
    check = check_capture_lanes(model, ball, phase);
  }
  if (check_out) *check_out = check;
  return ball;
}

void validate(const BasinSettings& s) {
  if (s.nx < 2 || s.nv < 2) throw std::invalid_argument("the grid needs nx >= 2 and nv >= 2 points");
  if (std::int64_t(s.nx) * std::int64_t(s.nv) > (std::int64_t(1) << 34))
    throw std::invalid_argument("the grid is too large (nx * nv > 2^34)");
  if (!finite(s.x_min) || !finite(s.x_max) || !finite(s.v_min) || !finite(s.v_max))
    throw std::invalid_argument("the box bounds must be finite");
  if (!(s.x_min < s.x_max)) throw std::invalid_argument("the box needs x_min < x_max");
  if (!(s.v_min < s.v_max)) throw std::invalid_argument("the box needs v_min < v_max");
  if (!finite(s.phase)) throw std::invalid_argument("the section phase must be finite");
  if (s.max_periods < 1) throw std::invalid_argument("max periods must be >= 1");
  if (s.steps_per_period < 4) throw std::invalid_argument("steps per period must be >= 4");
  if (!(s.divergence_bound > 0.0) || !finite(s.divergence_bound))
    throw std::invalid_argument("the divergence bound must be positive and finite");
  if (s.threads < 0 || s.threads > max_threads)
    throw std::invalid_argument("threads must be in 0 .. " + std::to_string(max_threads) + " (0: all)");
}

template <class S>
void check_slice(const BasinSettings& s, const S& model) {
  if (coordinate(model, s.x_axis, 0) == coordinate(model, s.v_axis, S::dof))
    throw std::invalid_argument("the slice needs two different coordinates");
  for (const auto& a : s.at) (void)coordinate(model, a.first, 0);
}

template <class S>
typename S::State orbit_point_at(const S& model, const typename S::State& phase0_point, double t, int steps_per_period) {
  return flow_for(model, phase0_point, 0.0, t, steps_per_period);
}

template <class S>
std::vector<std::string> attractor_names(const std::vector<PeriodicOrbit<S>>& orbits) {
  std::vector<std::string> names;
  if (orbits.size() == 2) {
    const bool first_high = orbits[0].amplitude > orbits[1].amplitude;
    names = {first_high ? "high" : "low", first_high ? "low" : "high"};
  } else {
    for (std::size_t a = 0; a < orbits.size(); ++a) names.push_back("attractor" + std::to_string(a));
  }
  return names;
}

namespace {

// The basins of `stable_orbits`, the landscape's orbits being the neighbours their balls avoid.
template <class S>
BasinResult<S> basins_among(const Landscape<S>& landscape, const std::vector<PeriodicOrbit<S>>& stable_orbits,
                            const BasinSettings& settings, Progress* progress, const WorkSource& source,
                            std::chrono::steady_clock::time_point start) {
  using State = typename S::State;
  const S& model = landscape.model;
  if (stable_orbits.empty()) throw std::invalid_argument("no stable orbit to compute basins of");
  if (stable_orbits.size() > 250) throw std::invalid_argument("too many orbits for 8-bit labels");
  for (std::size_t a = 0; a < stable_orbits.size(); ++a) {
    const PeriodicOrbit<S>& o = stable_orbits[a];
    if (o.stability != Stability::stable || !o.y0.allFinite())
      throw std::invalid_argument("compute_basins needs stable orbits; one given is " + std::string(to_string(o.stability)));
    for (std::size_t b = 0; b < a; ++b)
      if ((stable_orbits[b].y0 - o.y0).norm() < 1e-7) throw std::invalid_argument("two of the orbits given coincide");
  }

  BasinResult<S> r;
  r.model = model;
  r.settings = settings;
  r.x = make_axis(settings.x_min, settings.x_max, settings.nx);
  r.v = make_axis(settings.v_min, settings.v_max, settings.nv);
  const double theta = section_angle(settings.phase), t0 = theta / model.Omega;
  r.section_phase = theta;

  // Neighbours on the section: the given orbits and every period-1 orbit of the landscape.
  std::vector<State> neighbours0;
  for (const PeriodicOrbit<S>& o : stable_orbits) neighbours0.push_back(o.y0);
  for (const LandscapeOrbit<S>& l : landscape.orbits) {
    const PeriodicOrbit<S>& o = l.orbit;
    const bool known = std::any_of(neighbours0.begin(), neighbours0.end(),
                                   [&](const State& p) { return (p - o.y0).norm() < 1e-7; });
    if (!known) neighbours0.push_back(o.y0);
  }
  std::vector<State> neighbours;
  for (const State& p : neighbours0) neighbours.push_back(orbit_point_at(model, p, t0));

  // Names: the paper's (high, low) for one degree of freedom, the landscape's (LL, HL) for several.
  std::vector<std::string> names = attractor_names(stable_orbits);
  if constexpr (S::dof > 1)
    for (std::size_t a = 0; a < stable_orbits.size(); ++a)
      for (const LandscapeOrbit<S>& o : landscape.orbits)
        if ((o.orbit.y0 - stable_orbits[a].y0).norm() < 1e-7) names[a] = o.name;
  resolve_slice(model, settings, landscape, stable_orbits, t0, r);
  Classifier<S> classify;
  classify.bound = settings.divergence_bound;
  classify.max_periods = settings.max_periods;
  for (std::size_t a = 0; a < stable_orbits.size(); ++a) {
    BasinAttractor<S> att;
    att.name = names[a];
    att.phase0_point = stable_orbits[a].y0;
    att.section_point = orbit_point_at(model, stable_orbits[a].y0, t0);
    std::vector<State> others;
    for (const State& p : neighbours)
      if ((p - att.section_point).norm() > 1e-7) others.push_back(p);
    // A lone orbit: start from a ball of radius 0.5 and shrink from there.
    if (others.empty()) others.push_back(att.section_point + State::Unit(0));
    const CaptureBall<S> ball = safe_capture_ball_lanes(model, att.section_point, others, theta, &att.capture_check);
    att.capture_radius = ball.radius;
    classify.balls.push_back(ball);
    r.attractors.push_back(att);
  }

  const std::int64_t total = std::int64_t(settings.nx) * std::int64_t(settings.nv);
  if (progress) progress->total = total;
  r.labels.assign(std::size_t(total), r.undetermined_label());
  std::atomic<std::int64_t> next{0};
  // With a source: chunks of points from it, handed out here one at a time.
  constexpr std::int64_t chunk = 256;
  std::mutex chunk_mutex;
  std::int64_t chunk_next = 0, chunk_end = 0;
  bool exhausted = false;
  auto next_point = [&]() -> std::int64_t {
    if (!source) return next.fetch_add(1, std::memory_order_relaxed);
    const std::lock_guard<std::mutex> lock(chunk_mutex);
    if (exhausted) return total;
    if (chunk_next >= chunk_end) {
      chunk_next = source(chunk);
      chunk_end = std::min(chunk_next + chunk, total);
      if (chunk_next >= total) {
        exhausted = true;
        return total;
      }
    }
    return chunk_next++;
  };
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  r.threads = threads;
  std::uint8_t* labels = r.labels.data();
  with_lanes(model, [&](const auto& lane_model) {
    const PeriodFlow<std::decay_t<decltype(lane_model)>> stepper(lane_model, theta, settings.steps_per_period);
#pragma omp parallel num_threads(threads)
    run_block<S, lanes>(stepper, classify, r.x, r.v, r.base, r.x_index, r.v_index, next_point, labels, progress);
  });
  r.cancelled = progress && progress->cancelled();

  r.recount();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

template <class S>
BasinResult<S> compute_basins(const S& model, const std::vector<PeriodicOrbit<S>>& stable_orbits,
                              const BasinSettings& settings, Progress* progress, const WorkSource& source) {
  const auto start = std::chrono::steady_clock::now();
  validate(settings);
  validate_model(model);
  check_setup_work(model);
  for (const PeriodicOrbit<S>& o : stable_orbits)  // before the orbit search
    if (o.stability != Stability::stable || !o.y0.allFinite())
      throw std::invalid_argument("compute_basins needs stable orbits; one given is " + std::string(to_string(o.stability)));
  return basins_among(continued_landscape(model), stable_orbits, settings, progress, source, start);
}

template <class S>
BasinResult<S> compute_basins(const Landscape<S>& landscape, const BasinSettings& settings, Progress* progress,
                              const WorkSource& source) {
  const auto start = std::chrono::steady_clock::now();
  validate(settings);
  std::vector<PeriodicOrbit<S>> stable;
  for (const LandscapeOrbit<S>& o : landscape.orbits)
    if (o.orbit.stability == Stability::stable) stable.push_back(o.orbit);
  if (stable.empty()) {
    char omega[32];
    std::snprintf(omega, sizeof omega, "%.6g", landscape.model.Omega);
    throw std::invalid_argument(std::string("no stable period-1 orbit found at Omega = ") + omega);
  }
  return basins_among(landscape, stable, settings, progress, source, start);
}

template <class S>
BasinResult<S> compute_basins(const S& model, const BasinSettings& settings, Progress* progress) {
  validate(settings);
  validate_model(model);
  check_setup_work(model);
  const Landscape<S> landscape = continued_landscape(model);
  if (progress && progress->cancelled()) {  // stopped during the orbit search: nothing decided
    BasinResult<S> r;
    r.model = model;
    r.settings = settings;
    r.cancelled = true;
    return r;
  }
  return compute_basins(landscape, settings, progress);
}

#define ESCAPADE_INSTANTIATE(M)                                                                              \
  template BasinResult<M> compute_basins<M>(const M&, const std::vector<PeriodicOrbit<M>>&, const BasinSettings&, \
                                            Progress*, const WorkSource&);                                    \
  template BasinResult<M> compute_basins<M>(const M&, const BasinSettings&, Progress*);                      \
  template BasinResult<M> compute_basins<M>(const Landscape<M>&, const BasinSettings&, Progress*, const WorkSource&); \
  template void check_slice<M>(const BasinSettings&, const M&);                                              \
  template M::State orbit_point_at<M>(const M&, const M::State&, double, int);                               \
  template CaptureCheck check_capture_lanes<M>(const M&, const CaptureBall<M>&, double, int, double, int);     \
  template CaptureCheck check_points_lanes<M>(const M&, const std::vector<M::State>&, const M::State&, double, int, \
                                              double, int);                                                  \
  template CaptureBall<M> safe_capture_ball_lanes<M>(const M&, const M::State&, const std::vector<M::State>&,   \
                                                     double, CaptureCheck*);                                 \
  template std::vector<std::string> attractor_names<M>(const std::vector<PeriodicOrbit<M>>&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
