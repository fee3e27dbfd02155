#include "escapade/sysid/trial_protocol.hpp"

#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/ode/rk4.hpp"
#include "escapade/core/sde/steppers.hpp"
#include "escapade/sysid/simulated_sweep.hpp"  // NormalSequence

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace escapade {

namespace {

constexpr std::uint64_t noise_block = 1024;  // steps to a Philox "period" of the trial's noise

void validate(const ProtocolSettings& s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("simulate_trial_protocol: " + what); };
  auto finite = [](double v) { return std::isfinite(v); };
  if (!(s.f_start_hz > 0.0) || !(s.f_hold_hz > 0.0) || !finite(s.f_start_hz) || !finite(s.f_hold_hz))
    bad("the frequencies must be positive and finite");
  if (!(s.f_n > 0.0) || !finite(s.f_n)) bad("f_n must be positive");
  if (!(s.end_s > 0.0) || !finite(s.end_s)) bad("end_s must be positive");
  if (!(s.ramp_end_s >= 0.0) || !(s.ramp_end_s <= s.end_s)) bad("need 0 <= ramp_end_s <= end_s");
  if (!(s.noise_on_s >= 0.0) || !finite(s.noise_on_s)) bad("noise_on_s must be non-negative");
  if (!(s.sigma >= 0.0) || !finite(s.sigma)) bad("sigma must be non-negative and finite");
  if (!(s.dt > 0.0)) bad("dt must be positive");
  const double shortest_period = 2.0 * pi * s.f_n / std::max(s.f_start_hz, s.f_hold_hz);
  if (!(s.dt <= shortest_period / 16.0)) bad("dt must be at most 1/16 of the shortest forcing period");
  if (s.samples_per_second < 1) bad("samples_per_second must be positive");
  if (s.escape_hold_periods < 1) bad("escape_hold_periods must be positive");
  if (!(2.0 * pi * s.f_n * s.end_s / s.dt < 1e12)) bad("too many steps (end_s / dt)");
}

// The forcing phase phi(tau): quadratic over the ramp, linear in the hold.
struct Schedule {
  double omega0, omega1, tau_ramp, c;  // c = dOmega/dtau on the ramp

  double phase(double tau) const {
    if (tau <= tau_ramp) return omega0 * tau + 0.5 * c * tau * tau;
    return 0.5 * (omega0 + omega1) * tau_ramp + omega1 * (tau - tau_ramp);
  }
  double omega(double tau) const { return tau <= tau_ramp ? omega0 + c * tau : omega1; }
};

// exp(i phi(m delta)) on the grid m = 0, 1, 2, ... (of half steps for RK4, of steps for
// Euler-Maruyama), from a start index: a rotation recurrence (the increment's own rotation
// carries the ramp's constant second difference), set from the closed form every `resync` points
// and at the end of the ramp, so that it never crosses the kink. Error: a few ulps times `resync`.
// Plain doubles: std::complex's multiply checks for NaN on every product.
class PhaseClock {
 public:
  PhaseClock(const Schedule& s, double delta, std::int64_t start) : s_(s), delta_(delta) {
    kink_ = std::int64_t(std::floor(s.tau_ramp / delta));
    sync(start);
  }
  double cos() const { return zr_; }
  double sin() const { return zi_; }
  void advance() {
    const double zr = zr_ * ur_ - zi_ * ui_, zi = zr_ * ui_ + zi_ * ur_;
    zr_ = zr;
    zi_ = zi;
    if (ramp_) {
      const double ur = ur_ * rr_ - ui_ * ri_, ui = ur_ * ri_ + ui_ * rr_;
      ur_ = ur;
      ui_ = ui;
    }
    if (++m_ == next_) sync(m_);
  }

 private:
  static void unit(double angle, double& c, double& s) {
    c = std::cos(angle);
    s = std::sin(angle);
  }
  void sync(std::int64_t m) {
    static constexpr std::int64_t resync = 64;
    m_ = m;
    const double tau = double(m) * delta_;
    unit(s_.phase(tau), zr_, zi_);
    ramp_ = m + 1 <= kink_;
    if (ramp_) {  // the increments m .. next-1 all lie on the ramp
      unit(s_.omega0 * delta_ + s_.c * delta_ * delta_ * (double(m) + 0.5), ur_, ui_);
      unit(s_.c * delta_ * delta_, rr_, ri_);
      next_ = std::min(m + resync, kink_);
    } else if (tau >= s_.tau_ramp) {  // the hold
      unit(s_.omega1 * delta_, ur_, ui_);
      next_ = m + resync;
    } else {  // the one increment across the kink
      unit(s_.phase(tau + delta_) - s_.phase(tau), ur_, ui_);
      next_ = m + 1;
    }
  }
  Schedule s_;
  double delta_;
  std::int64_t kink_ = 0, m_ = 0, next_ = 0;
  bool ramp_ = false;
  double zr_ = 1, zi_ = 0, ur_ = 1, ui_ = 0, rr_ = 1, ri_ = 0;
};

}  // namespace

ProtocolRun simulate_trial_protocol(const Duffing& model, const ProtocolSettings& settings) {
  validate(settings);
  const ProtocolSettings& s = settings;
  const double w = 2.0 * pi * s.f_n;  // model time per second
  Schedule schedule;
  schedule.omega0 = s.f_start_hz / s.f_n;
  schedule.omega1 = s.f_hold_hz / s.f_n;
  schedule.tau_ramp = w * s.ramp_end_s;
  schedule.c = schedule.tau_ramp > 0.0 ? (schedule.omega1 - schedule.omega0) / schedule.tau_ramp : 0.0;
  const double dt = s.dt, tau_on = w * s.noise_on_s;
  const std::int64_t steps = std::llround(w * s.end_s / dt);
  const std::int64_t first_noisy = s.sigma > 0.0 ? std::int64_t(std::ceil(tau_on / dt - 1e-9)) : steps + 1;
  const double runaway = 10.0 * std::max(1.0, std::min(model.barrier(), 1e300));

  ProtocolRun run;
  // The attractors at f_hold and the escape threshold.
  {
    Duffing hold = model;
    hold.Omega = schedule.omega1;
    std::vector<double> stable;
    for (const PeriodicOrbit<Duffing>& o : continued_orbits(hold))
      if (o.stability == Stability::stable) stable.push_back(o.amplitude);
    std::sort(stable.begin(), stable.end());
    if (stable.size() >= 2) {
      run.low_amplitude = stable.front();
      run.high_amplitude = stable.back();
      run.threshold = 0.5 * (run.low_amplitude + run.high_amplitude);
    }
  }

  const std::int64_t samples = std::int64_t(std::floor(s.end_s * s.samples_per_second + 1e-9)) + 1;
  run.t_s.reserve(std::size_t(samples));
  run.x.reserve(std::size_t(samples));
  run.f_hz.reserve(std::size_t(samples));
  run.sigma.reserve(std::size_t(samples));
  std::int64_t sample = 0, sample_step = 0;
  auto record = [&](std::int64_t n, double x) {
    const double tau = double(n) * dt;
    run.t_s.push_back(tau / w);
    run.x.push_back(x);
    run.f_hz.push_back(schedule.omega(tau) * s.f_n);
    run.sigma.push_back(n >= first_noisy ? s.sigma : 0.0);
    ++sample;
    sample_step = sample < samples ? std::min<std::int64_t>(steps, std::llround(double(sample) / s.samples_per_second * w / dt)) : -1;
  };

  NormalSequence normals(s.seed, s.trial, Stream::sde, noise_block);
  if (first_noisy <= steps) normals.seek(std::uint64_t(first_noisy));

  double x = 0.0, v = 0.0, phi = 0.0;
  std::int64_t period = 0;         // the forcing period in progress: phi in [2 pi period, 2 pi (period+1))
  double integral_re = 0.0, integral_im = 0.0;  // int x exp(-i phi) dphi over it so far
  double g_re = 0.0, g_im = 0.0;   // x exp(-i phi) at the current step
  const double h = dt, half = 0.5 * dt, F = model.F;
  while (sample_step == 0) record(0, x);
  std::int64_t n = 0;
  bool stop = false;
  // The harmonic integral, trapezoid rule in phi, split at the period boundary; then the
  // decimated samples. Called after each step with the new state's phase clock values.
  auto after_step = [&](double c, double sn) {
    const double phi_next = schedule.phase(double(n + 1) * dt), dphi = phi_next - phi;
    const double gn_re = x * c, gn_im = -x * sn;
    const double boundary = 2.0 * pi * double(period + 1);
    if (phi_next >= boundary) {
      const double theta = (boundary - phi) / dphi;
      const double gc_re = g_re + theta * (gn_re - g_re), gc_im = g_im + theta * (gn_im - g_im);
      integral_re += 0.5 * (g_re + gc_re) * (theta * dphi);
      integral_im += 0.5 * (g_im + gc_im) * (theta * dphi);
      const std::complex<double> harmonic(integral_re / pi, integral_im / pi);
      run.harmonic.push_back(harmonic);
      run.envelope.push_back(std::abs(harmonic));
      run.envelope_t_s.push_back((double(n) + theta) * dt / w);
      ++period;
      integral_re = 0.5 * (gc_re + gn_re) * ((1.0 - theta) * dphi);
      integral_im = 0.5 * (gc_im + gn_im) * ((1.0 - theta) * dphi);
      stop = !(std::fabs(x) <= runaway) || !std::isfinite(v);
    } else {
      integral_re += 0.5 * (g_re + gn_re) * dphi;
      integral_im += 0.5 * (g_im + gn_im) * dphi;
    }
    g_re = gn_re;
    g_im = gn_im;
    phi = phi_next;
    while (n + 1 == sample_step) record(n + 1, x);
  };

  // Noise-free steps: RK4 on the half-step phase grid, its stages at local times 0, h/2, h.
  Vector2 y(x, v);
  auto sync = [&] {
    x = y[0];
    v = y[1];
  };
  {
    PhaseClock clock(schedule, half, 0);
    const std::int64_t end = std::min(steps, first_noisy);
    for (; n < end && !stop; ++n) {
      const double f0 = F * clock.cos();
      clock.advance();
      const double fh = F * clock.cos();
      clock.advance();
      const double f1 = F * clock.cos();
      auto rate = [&](double local, const Vector2& z) {
        const double forcing = local == 0.0 ? f0 : local < 0.75 * h ? fh : f1;
        Vector2 dz;
        model.rates(&forcing, z, dz);
        return dz;
      };
      y = rk4_step(rate, 0.0, y, h);
      sync();
      after_step(clock.cos(), clock.sin());
    }
  }
  // Noisy steps: semi-implicit Euler-Maruyama on the step grid.
  if (n < steps && !stop) {
    PhaseClock clock(schedule, h, n);
    const SemiImplicitEulerMaruyama<Duffing> scheme(model, h, s.sigma);
    for (; n < steps && !stop; ++n) {
      const double f0 = F * clock.cos(), z = normals.next();
      scheme.step(&f0, &f0, y, &z, 1);
      sync();
      clock.advance();
      after_step(clock.cos(), clock.sin());
    }
  }
  run.diverged = stop;
  run.steps = n;

  // Escape: the first period ending after noise on, and after the envelope has been above the
  // threshold (the response has reached the high branch), that starts a run of
  // escape_hold_periods periods below the threshold.
  if (std::isfinite(run.threshold)) {
    const std::size_t hold = std::size_t(s.escape_hold_periods);
    std::size_t below = 0;
    bool was_high = false;
    for (std::size_t i = 0; i < run.envelope.size(); ++i) {
      const bool low = run.envelope[i] < run.threshold;
      was_high = was_high || !low;
      if (!(run.envelope_t_s[i] > s.noise_on_s) || !was_high) continue;
      below = low ? below + 1 : 0;
      if (below == hold) {
        const std::size_t first = i + 1 - hold;
        run.escape_time_s = run.envelope_t_s[first];
        run.escape_periods_after_noise = (schedule.phase(run.escape_time_s * w) - schedule.phase(tau_on)) / (2.0 * pi);
        break;
      }
    }
  }
  return run;
}

}  // namespace escapade
