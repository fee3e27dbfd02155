#include "escapade/basins/basins.hpp"

#include "escapade/continuation/frequency_response.hpp"
#include "escapade/orbit/attractors.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace escapade {

namespace {

// Lanes of one lockstep block: eight AVX-512 registers of doubles. The lane loop runs once per
// RK4 step over all of them; its independent iterations hide the latency of the step's chain of
// dependent multiply-adds, which one register's worth of lanes would leave exposed (measured on
// a 1000 x 1000 grid: 8 lanes 5.5 s, 16 2.8 s, 32 2.0 s, 64 1.8 s of CPU).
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

// The fixed-step RK4 of one period from the section, with the forcing tabulated at the start,
// middle and end of every step: f0[k] = F cos(theta + 2 pi k/n), fh[k] at k + 1/2, f1[k] at k + 1.
struct PeriodStepper {
  int n = 0;
  double h = 0.0;
  Duffing model;
  std::vector<double> f0, fh, f1;

  PeriodStepper(const Duffing& m, double theta, int steps) : n(steps), h(m.period() / steps), model(m) {
    f0.resize(std::size_t(n));
    fh.resize(std::size_t(n));
    f1.resize(std::size_t(n));
    for (int k = 0; k < n; ++k) {
      f0[std::size_t(k)] = m.F * std::cos(theta + 2.0 * pi * k / n);
      fh[std::size_t(k)] = m.F * std::cos(theta + 2.0 * pi * (k + 0.5) / n);
      f1[std::size_t(k)] = m.F * std::cos(theta + 2.0 * pi * (k + 1) / n);
    }
  }

  // One forcing period for L lanes in lockstep.
  template <int L>
  void period(double* __restrict x, double* __restrict v) const {
    const double eta = model.eta, alpha = model.alpha, beta = model.beta;
    const double hh = 0.5 * h, h6 = h / 6.0;
    for (int k = 0; k < n; ++k) {
      const double fa = f0[std::size_t(k)], fm = fh[std::size_t(k)], fb = f1[std::size_t(k)];
#pragma omp simd aligned(x, v : 64)
      for (int l = 0; l < L; ++l) {
        const double x1 = x[l], v1 = v[l];
        const double a1 = fa - eta * v1 - alpha * x1 - beta * x1 * x1 * x1;
        const double x2 = x1 + hh * v1, v2 = v1 + hh * a1;
        const double a2 = fm - eta * v2 - alpha * x2 - beta * x2 * x2 * x2;
        const double x3 = x1 + hh * v2, v3 = v1 + hh * a2;
        const double a3 = fm - eta * v3 - alpha * x3 - beta * x3 * x3 * x3;
        const double x4 = x1 + h * v3, v4 = v1 + h * a3;
        const double a4 = fb - eta * v4 - alpha * x4 - beta * x4 * x4 * x4;
        x[l] = x1 + h6 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
        v[l] = v1 + h6 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      }
    }
  }
};

struct Classifier {
  std::vector<CaptureBall> balls;
  double bound = 10.0;
  int max_periods = 0;
  // The label of a section point after `periods` periods, or -1 while undecided.
  int operator()(double x, double v, int periods) const {
    for (std::size_t a = 0; a < balls.size(); ++a)
      if (balls[a].contains(x, v)) return int(a);
    if (!(std::fabs(x) <= bound)) return int(balls.size());       // diverged (NaN included)
    if (periods >= max_periods) return int(balls.size()) + 1;     // undetermined
    return -1;
  }
};

// One thread's lockstep block: pulls grid points from `next` until none is left.
template <int L>
void run_block(const PeriodStepper& stepper, const Classifier& classify, const std::vector<double>& xs,
               const std::vector<double>& vs, std::atomic<std::int64_t>& next, std::uint8_t* labels,
               std::atomic<std::int64_t>* progress, const std::atomic<bool>* cancel) {
  const std::int64_t nx = std::int64_t(xs.size()), total = nx * std::int64_t(vs.size());
  alignas(64) double x[L], v[L];
  std::int64_t point[L];
  int periods[L];
  bool active[L];
  int running = 0;
  std::int64_t decided = 0;
  auto take = [&](int l) {
    for (;;) {
      const std::int64_t p = next.fetch_add(1, std::memory_order_relaxed);
      if (p >= total) break;
      const double x0 = xs[std::size_t(p % nx)], v0 = vs[std::size_t(p / nx)];
      const int label = classify(x0, v0, 0);
      if (label >= 0) {
        labels[p] = std::uint8_t(label);
        ++decided;
        continue;
      }
      x[l] = x0;
      v[l] = v0;
      point[l] = p;
      periods[l] = 0;
      active[l] = true;
      ++running;
      return;
    }
    x[l] = v[l] = 0.0;  // an idle lane steps from rest: finite, and no one reads it
    active[l] = false;
  };
  for (int l = 0; l < L; ++l) take(l);
  while (running > 0) {
    stepper.period<L>(x, v);
    for (int l = 0; l < L; ++l) {
      if (!active[l]) continue;
      const int label = classify(x[l], v[l], ++periods[l]);
      if (label < 0) continue;
      labels[point[l]] = std::uint8_t(label);
      ++decided;
      --running;
      take(l);
    }
    if (progress && decided > 0) {
      progress->fetch_add(decided, std::memory_order_relaxed);
      decided = 0;
    }
    if (cancel && cancel->load(std::memory_order_relaxed)) break;  // the points left stay undetermined
  }
  if (progress && decided > 0) progress->fetch_add(decided, std::memory_order_relaxed);
}

bool finite(double a) { return std::isfinite(a); }

}  // namespace

CaptureCheck check_points_lanes(const Duffing& model, const std::vector<State>& points, const State& center,
                                double phase, int periods, double tolerance, int steps_per_period) {
  CaptureCheck check;
  check.periods = periods;
  check.samples = int(points.size());
  const PeriodStepper stepper(model, section_angle(phase), steps_per_period);
  for (std::size_t first = 0; first < points.size(); first += lanes) {
    alignas(64) double x[lanes], v[lanes];
    const std::size_t count = std::min<std::size_t>(lanes, points.size() - first);
    for (std::size_t l = 0; l < std::size_t(lanes); ++l) {
      const State& p = l < count ? points[first + l] : center;  // padding: never read back
      x[l] = p[0];
      v[l] = p[1];
    }
    for (int k = 0; k < periods; ++k) stepper.period<lanes>(x, v);
    for (std::size_t l = 0; l < count; ++l) {
      const double d = (State(x[l], v[l]) - center).norm();
      check.worst_distance =
          std::isfinite(d) ? std::max(check.worst_distance, d) : std::numeric_limits<double>::infinity();
    }
  }
  check.safe = check.worst_distance < tolerance;
  return check;
}

CaptureCheck check_capture_lanes(const Duffing& model, const CaptureBall& ball, double phase, int periods,
                                 double tolerance, int steps_per_period) {
  return check_points_lanes(model, capture_samples(ball), ball.center, phase, periods, tolerance, steps_per_period);
}

CaptureBall safe_capture_ball_lanes(const Duffing& model, const State& center, const std::vector<State>& others,
                                    double phase, CaptureCheck* check_out) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const State& o : others) nearest = std::min(nearest, (o - center).norm());
  CaptureBall ball{center, 0.5 * nearest};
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
  if (s.threads < 0) throw std::invalid_argument("threads must be >= 0 (0: all)");
}

State orbit_point_at(const Duffing& model, const State& phase0_point, double t, int steps_per_period) {
  if (!(t > 0.0)) return phase0_point;
  const int steps = std::max(1, int(std::ceil(steps_per_period * t / model.period())));
  const double h = t / steps;
  State y = phase0_point;
  for (int k = 0; k < steps; ++k) {
    const double s = h * k;
    const State k1 = model.drift(s, y);
    const State k2 = model.drift(s + 0.5 * h, y + 0.5 * h * k1);
    const State k3 = model.drift(s + 0.5 * h, y + 0.5 * h * k2);
    const State k4 = model.drift(s + h, y + h * k3);
    y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return y;
}

std::vector<std::string> attractor_names(const std::vector<PeriodicOrbit>& orbits) {
  std::vector<std::string> names;
  if (orbits.size() == 2) {
    const bool first_high = orbits[0].amplitude > orbits[1].amplitude;
    names = {first_high ? "high" : "low", first_high ? "low" : "high"};
  } else {
    for (std::size_t a = 0; a < orbits.size(); ++a) names.push_back("attractor" + std::to_string(a));
  }
  return names;
}

BasinResult compute_basins(const Duffing& model, const std::vector<PeriodicOrbit>& stable_orbits,
                           const BasinSettings& settings, std::atomic<std::int64_t>* progress,
                           const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  validate(settings);
  if (stable_orbits.empty()) throw std::invalid_argument("no stable orbit to compute basins of");
  if (stable_orbits.size() > 250) throw std::invalid_argument("too many orbits for 8-bit labels");
  for (std::size_t a = 0; a < stable_orbits.size(); ++a) {
    const PeriodicOrbit& o = stable_orbits[a];
    if (o.stability != Stability::stable || !o.y0.allFinite())
      throw std::invalid_argument("compute_basins needs stable orbits; one given is " + std::string(to_string(o.stability)));
    for (std::size_t b = 0; b < a; ++b)
      if ((stable_orbits[b].y0 - o.y0).norm() < 1e-7) throw std::invalid_argument("two of the orbits given coincide");
  }

  BasinResult r;
  r.settings = settings;
  r.x = make_axis(settings.x_min, settings.x_max, settings.nx);
  r.v = make_axis(settings.v_min, settings.v_max, settings.nv);
  const double theta = section_angle(settings.phase), t0 = theta / model.Omega;
  r.section_phase = theta;

  // Neighbours on the section: the given orbits and every period-1 orbit on the continued curve.
  std::vector<State> neighbours0;
  for (const PeriodicOrbit& o : stable_orbits) neighbours0.push_back(o.y0);
  for (const PeriodicOrbit& o : continued_orbits(model)) {
    const bool known = std::any_of(neighbours0.begin(), neighbours0.end(),
                                   [&](const State& p) { return (p - o.y0).norm() < 1e-7; });
    if (!known) neighbours0.push_back(o.y0);
  }
  std::vector<State> neighbours;
  for (const State& p : neighbours0) neighbours.push_back(orbit_point_at(model, p, t0));

  const std::vector<std::string> names = attractor_names(stable_orbits);
  Classifier classify;
  classify.bound = settings.divergence_bound;
  classify.max_periods = settings.max_periods;
  for (std::size_t a = 0; a < stable_orbits.size(); ++a) {
    BasinAttractor att;
    att.name = names[a];
    att.phase0_point = stable_orbits[a].y0;
    att.section_point = orbit_point_at(model, stable_orbits[a].y0, t0);
    std::vector<State> others;
    for (const State& p : neighbours)
      if ((p - att.section_point).norm() > 1e-7) others.push_back(p);
    // A lone orbit: start from a ball of radius 0.5 and shrink from there.
    if (others.empty()) others.push_back(att.section_point + State(1.0, 0.0));
    const CaptureBall ball = safe_capture_ball_lanes(model, att.section_point, others, theta, &att.capture_check);
    att.capture_radius = ball.radius;
    classify.balls.push_back(ball);
    r.attractors.push_back(att);
  }

  const std::int64_t total = std::int64_t(settings.nx) * std::int64_t(settings.nv);
  r.labels.assign(std::size_t(total), r.undetermined_label());
  const PeriodStepper stepper(model, theta, settings.steps_per_period);
  std::atomic<std::int64_t> next{0};
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  r.threads = threads;
  std::uint8_t* labels = r.labels.data();
#pragma omp parallel num_threads(threads)
  run_block<lanes>(stepper, classify, r.x, r.v, next, labels, progress, cancel);
  r.cancelled = cancel && cancel->load();

  r.counts.assign(r.attractors.size() + 2, 0);
  for (std::uint8_t l : r.labels) ++r.counts[l];
  for (std::int64_t c : r.counts) r.fractions.push_back(double(c) / double(total));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace escapade
