// The quasipotential of the paper's model: its attractors and basin test, both methods at one
// Omega, and both barriers across the bistable range.
#include "escapade/basins/basins.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/orbit/attractors.hpp"
#include "escapade/quasipotential/quasipotential.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <string>

namespace escapade {

const char* to_string(Direction d) { return d == Direction::high_to_low ? "high->low" : "low->high"; }

namespace {

// A level set 1/2 dX^T Sigma^-1 dX < level of the start orbit's quadratic quasipotential on the
// phase-0 section. Shaped like the linearised flow, it fills far more of a thin spiral basin than
// a ball does, so most of a path's basin checks end at once.
struct CaptureEllipse {
  State center;
  Matrix2 inverse;
  double level = 0.0;
  bool contains(const State& y) const {
    const State d = y - center;
    return 0.5 * d.dot(inverse * d) < level;
  }
};

// The largest safe ellipse found by shrinking from a quarter of the nearest other orbit's level:
// its 64 samples (as capture_samples lays them out on a ball) must end within 1e-3 of the orbit
// after 600 noise-free periods.
CaptureEllipse safe_capture_ellipse(const Duffing& model, const PeriodicOrbit& start, const std::vector<State>& others) {
  const Matrix2 sigma = orbit_frame(noisy_system(model), start.y0, 0.0).sigma;
  CaptureEllipse e{start.y0, sigma.inverse(), std::numeric_limits<double>::infinity()};
  for (const State& o : others) e.level = std::min(e.level, 0.25 * 0.5 * (o - start.y0).dot(e.inverse * (o - start.y0)));
  const Matrix2 l = sigma.llt().matrixL();
  for (int i = 0; i < 40; ++i, e.level *= 0.7) {
    std::vector<State> points;
    for (const State& unit : capture_samples(CaptureBall{State::Zero(), 1.0}))
      points.push_back(start.y0 + std::sqrt(2.0 * e.level) * (l * unit));
    if (check_points_lanes(model, points, start.y0, 0.0).safe) return e;
  }
  throw std::runtime_error("no safe capture ellipse around the start attractor");
}

// Near the saddle the flow lingers for periods on end; there the side of the stable manifold,
// which is the basin boundary, is the sign of the component along the unstable eigenvector (to
// second order in the distance, within `radius`).
struct SaddleSide {
  State point, unstable_left;  // left eigenvector of the unstable multiplier
  double radius = 1e-3;
  double home_sign = 1.0;      // the sign of the component on the start attractor's side
  bool near(const State& y) const { return (y - point).norm() < radius; }
  bool home(const State& y) const { return unstable_left.dot(y - point) * home_sign > 0.0; }
};

SaddleSide saddle_side(const Duffing& model, const PeriodicOrbit& saddle, const CaptureEllipse& home,
                       const CaptureBall& away) {
  const Eigen::EigenSolver<Matrix2> eigen(saddle.monodromy);
  const int u = std::abs(eigen.eigenvalues()[0]) > std::abs(eigen.eigenvalues()[1]) ? 0 : 1;
  const Matrix2 left = eigen.eigenvectors().real().inverse();  // its rows are the left eigenvectors
  SaddleSide side{saddle.y0, left.row(u).transpose().normalized()};
  // Which way home: follow the unstable direction out of the saddle.
  State y = saddle.y0 + 1e-2 * eigen.eigenvectors().col(u).real().normalized();
  for (int p = 0; p < 3000 && !home.contains(y) && !away.contains(y[0], y[1]); ++p) y = flow(model, y, 0.0, 1, 256);
  const double sign = side.unstable_left.dot(eigen.eigenvectors().col(u).real());
  side.home_sign = home.contains(y) ? (sign > 0.0 ? 1.0 : -1.0) : (sign > 0.0 ? -1.0 : 1.0);
  return side;
}

}  // namespace

StartBasin start_basin(const Duffing& model, const PeriodicOrbit& start, const PeriodicOrbit& destination,
                       const PeriodicOrbit& saddle) {
  const CaptureEllipse home = safe_capture_ellipse(model, start, {destination.y0, saddle.y0});
  const CaptureBall away = safe_capture_ball_lanes(model, destination.y0, {start.y0, saddle.y0}, 0.0);
  const SaddleSide boundary = saddle_side(model, saddle, home, away);
  constexpr int steps = 128, max_periods = 3000;
  constexpr double bound = 10.0;
  // The forcing at the start, middle and end of every RK4 step of a period from phase 0: a check
  // may run hundreds of periods, and cos would otherwise be most of its cost.
  std::vector<double> forcing(3 * steps);
  for (int k = 0; k < steps; ++k)
    for (int j = 0; j < 3; ++j) forcing[std::size_t(3 * k + j)] = model.F * std::cos(2.0 * pi * (k + 0.5 * j) / steps);
  auto one_period = [model, forcing](State& y) {
    const double h = model.period() / steps;
    auto rate = [&](const State& z, double f) { return State(z[1], model.acceleration(z[0], z[1], f)); };
    for (int k = 0; k < steps; ++k) {
      const double* f = &forcing[std::size_t(3 * k)];
      const State k1 = rate(y, f[0]), k2 = rate(y + 0.5 * h * k1, f[1]), k3 = rate(y + 0.5 * h * k2, f[1]),
                  k4 = rate(y + h * k3, f[2]);
      y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  };
  return [model, home, away, boundary, one_period](double t, const State& y0) {
    const double period = model.period();
    // To the next phase-0 section (t itself when it lies on one, to rounding).
    const double sections = std::ceil(t / period - 1e-9);
    const double gap = std::max(0.0, sections * period - t);
    State y = y0;
    const int n = int(std::ceil(gap / period * steps));
    for (int k = 0; k < n; ++k) {
      const double h = gap / n, s = t + h * k;
      const State k1 = model.drift(s, y), k2 = model.drift(s + 0.5 * h, y + 0.5 * h * k1),
                  k3 = model.drift(s + 0.5 * h, y + 0.5 * h * k2), k4 = model.drift(s + h, y + h * k3);
      y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    for (int p = 0; p < max_periods; ++p) {
      if (home.contains(y)) return true;
      if (away.contains(y[0], y[1]) || !(std::fabs(y[0]) <= bound)) return false;
      if (boundary.near(y)) return boundary.home(y);
      one_period(y);
    }
    return true;  // still undecided: on the boundary to within what the flow resolves
  };
}

Quasipotential quasipotential(const Duffing& model, Direction direction, const QuasipotentialSettings& settings) {
  const auto attractors = bistable_attractors(continued_orbits(model));
  if (!attractors)
    throw std::invalid_argument("Omega = " + std::to_string(model.Omega) +
                                " has no bistability (two stable period-1 orbits and a saddle): no barrier between them");
  Quasipotential q;
  q.model = model;
  q.direction = direction;
  q.start = direction == Direction::high_to_low ? attractors->high : attractors->low;
  q.destination = direction == Direction::high_to_low ? attractors->low : attractors->high;
  q.saddle = attractors->saddle;
  if (settings.shooting) {
    q.shooting = action_plot(noisy_system(model), q.start.y0, start_basin(model, q.start, q.destination, q.saddle),
                             settings.action_plot);
    q.has_shooting = true;
  }
  if (settings.direct) {
    q.direct = minimum_action(oscillator(model), q.start.y0, q.saddle.y0, settings.minimum_action);
    q.has_direct = true;
  }
  return q;
}

QuasipotentialCurve quasipotential_curve(const Duffing& model, int count, const QuasipotentialSettings& settings,
                                         const std::function<void(int, int)>& progress) {
  if (count < 1) throw std::invalid_argument("the curve needs at least one frequency");
  if (!settings.shooting && !settings.direct) throw std::invalid_argument("pick a method: shooting or direct");
  const auto started = std::chrono::steady_clock::now();
  const FrequencyResponse response = continue_frequency_response(model);
  QuasipotentialCurve c;
  for (const SpecialPoint& f : response.folds) {
    if (f.name == "jump-down") c.jump_down = f.omega;
    if (f.name == "jump-up") c.jump_up = f.omega;
  }
  if (!(c.jump_down > 0.0 && c.jump_up > c.jump_down))
    throw std::invalid_argument("the frequency response has no bistable range (no jump-down and jump-up folds)");
  QuasipotentialSettings one = settings;
  if (one.direct) one.shooting = false;
  c.method = one.direct ? "direct" : "shooting";
  c.omega.resize(std::size_t(count));
  c.high_to_low.resize(std::size_t(count));
  c.low_to_high.resize(std::size_t(count));
  // The frequencies are independent: one per OpenMP thread. An exception may not leave the
  // parallel region, so the first is kept and rethrown after it.
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::atomic<int> done{0};
  std::mutex report;
#pragma omp parallel for schedule(dynamic, 1)
  for (int i = 0; i < count; ++i) {
    if (failed) continue;
    try {
      Duffing m = model;
      m.Omega = c.jump_down + (c.jump_up - c.jump_down) * (i + 1.0) / (count + 1.0);
      c.omega[std::size_t(i)] = m.Omega;
      c.high_to_low[std::size_t(i)] = quasipotential(m, Direction::high_to_low, one).barrier();
      c.low_to_high[std::size_t(i)] = quasipotential(m, Direction::low_to_high, one).barrier();
      const int finished = ++done;
      if (progress) {
        const std::lock_guard<std::mutex> lock(report);
        progress(finished, count);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(report);
      if (!failed.exchange(true)) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return c;
}

}  // namespace escapade
