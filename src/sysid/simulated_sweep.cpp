#include "escapade/sysid/simulated_sweep.hpp"

#include "escapade/models/duffing_analytic.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/ode/rk4.hpp"
#include "escapade/core/sde/steppers.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace escapade {

// ---------------------------------------------------------------------------------------------
// NormalSequence

NormalSequence::NormalSequence(std::uint64_t seed, std::uint32_t trial, Stream stream, std::uint64_t steps_per_period)
    : seed_(seed), steps_per_period_(steps_per_period), trial_(trial), stream_(stream) {
  if (steps_per_period == 0 || steps_per_period > max_steps_per_period)
    throw std::invalid_argument("NormalSequence: steps_per_period must be in 1 .. 65536");
  const std::uint64_t groups = (steps_per_period + 3) / 4;
  buffer_.resize(std::size_t(groups * 4 * noise_lanes));
}

void NormalSequence::fill(std::uint64_t first_period) {
  if (first_period + noise_lanes - 1 > std::uint64_t(0xffffffffu))
    throw std::out_of_range("NormalSequence: the period count passed 2^32");
  std::uint32_t trials[noise_lanes], periods[noise_lanes];
  for (int l = 0; l < noise_lanes; ++l) {
    trials[l] = trial_;
    periods[l] = std::uint32_t(first_period + std::uint64_t(l));
  }
  const int groups = int((steps_per_period_ + 3) / 4);
  fill_normals<noise_lanes>(seed_, trials, periods, stream_, 0, groups, buffer_.data());
  first_period_ = first_period;
}

void NormalSequence::seek(std::uint64_t step) {
  period_ = step / steps_per_period_;
  step_in_period_ = step % steps_per_period_;
}

double NormalSequence::next() {
  if (first_period_ == ~std::uint64_t(0) || period_ < first_period_ || period_ >= first_period_ + noise_lanes)
    fill(period_ - period_ % noise_lanes);
  const double z = buffer_[std::size_t(step_in_period_ * noise_lanes + (period_ - first_period_))];
  if (++step_in_period_ == steps_per_period_) {
    step_in_period_ = 0;
    ++period_;
  }
  return z;
}

// ---------------------------------------------------------------------------------------------
// The sweep

namespace {

void validate(const SweepSettings& s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("simulate_sweep: " + what); };
  if (s.frequencies < 2) bad("frequencies must be at least 2");
  if (!(s.f_low_hz > 0.0) || !std::isfinite(s.f_high_hz)) bad("the frequencies must be positive and finite");
  if (!(s.f_low_hz < s.f_high_hz)) bad("f_low_hz must be below f_high_hz");
  if (!(s.f_n > 0.0) || !std::isfinite(s.f_n)) bad("f_n must be positive");
  if (s.settle_periods < 1) bad("settle_periods must be positive");
  if (s.ramp_periods < 0 || s.ramp_periods > s.settle_periods) bad("ramp_periods must be in 0 .. settle_periods");
  if (s.measure_periods < 1) bad("measure_periods must be positive");
  if (s.steps_per_period < 4) bad("steps_per_period must be at least 4");
  if (s.sigma > 0.0 && std::uint64_t(s.steps_per_period) > NormalSequence::max_steps_per_period)
    bad("steps_per_period must be at most 65536 with model noise");
  if (!(s.sigma >= 0.0) || !std::isfinite(s.sigma)) bad("sigma must be non-negative and finite");
  if (!(s.measurement_noise >= 0.0) || !std::isfinite(s.measurement_noise))
    bad("measurement_noise must be non-negative and finite");
}

struct LabelledOrbit {
  PeriodicOrbit<Duffing> orbit;
  std::string branch;
};

// The orbits where the continued curve crosses omega, with the curve's branch label, shot at
// omega (a cheaper grid than the default: the labels need the section points only).
std::vector<LabelledOrbit> labelled_orbits(const FrequencyResponse<Duffing>& curve, double omega) {
  Duffing at = curve.model;
  at.Omega = omega;
  ShootingOptions options;
  options.steps_per_period = 1024;
  options.tolerance = 1e-10;
  std::vector<LabelledOrbit> found;
  for (std::size_t i = 1; i < curve.points.size(); ++i) {
    const ResponsePoint<Duffing> &a = curve.points[i - 1], &b = curve.points[i];
    if ((a.value - omega) * (b.value - omega) > 0.0 || a.value == b.value) continue;
    const double w = (omega - a.value) / (b.value - a.value);
    const auto orbit = shoot(at, Vector2((1 - w) * a.orbit.y0 + w * b.orbit.y0), options);
    if (!orbit) continue;
    if (std::any_of(found.begin(), found.end(), [&](const LabelledOrbit& o) { return (o.orbit.y0 - orbit->y0).norm() < 1e-7; }))
      continue;
    std::string label = a.branch;
    if (a.branch != b.branch) {  // the segment through a fold: the label of the stable or unstable side it matches
      const bool stable = orbit->stability == Stability::stable;
      const ResponsePoint<Duffing>& pick = (a.branch == "saddle") == stable ? b : a;
      label = pick.branch;
    }
    found.push_back({*orbit, label});
  }
  return found;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::vector<SweepSample> simulate_sweep(const Duffing& model, const SweepSettings& s) {
  validate(s);
  const int n = s.frequencies, spp = s.steps_per_period;
  std::vector<double> f_down(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) f_down[std::size_t(i)] = s.f_high_hz - (s.f_high_hz - s.f_low_hz) * i / (n - 1);
  f_down.back() = s.f_low_hz;

  // One continuation over the sweep's range, as continued_orbits does for one frequency: from a
  // quarter below the lower of f_low and the linear resonance, past the harmonic-balance folds.
  ContinuationSettings cs;
  const double resonance = std::sqrt(std::max(model.alpha, 1e-12));
  const double omega_low = s.f_low_hz / s.f_n, omega_high = s.f_high_hz / s.f_n;
  cs.lower = 0.75 * std::min(omega_low, resonance);
  double top = std::max(omega_high, resonance);
  if (model.beta != 0.0 && model.alpha > 0.0 && model.eta > 0.0)
    for (double f : harmonic_balance_folds(model, cs.lower, 3.0 * top).omega) top = std::max(top, f);
  cs.upper = 1.1 * top;
  cs.steps_per_period = 256;
  cs.tolerance = 1e-9;
  cs.f_n = s.f_n;
  Duffing start = model;
  start.Omega = omega_low;
  const FrequencyResponse<Duffing> curve = continue_frequency_response(start, cs);
  std::vector<std::vector<LabelledOrbit>> orbits(static_cast<std::size_t>(n));
  std::vector<bool> have(static_cast<std::size_t>(n), false);

  NormalSequence model_noise(s.seed, 0, Stream::sde, s.sigma > 0.0 ? std::uint64_t(spp) : 1);
  std::uint64_t period_count = 0;  // periods run so far, over the whole sweep: the noise counter
  Vector2 y = Vector2::Zero();
  double previous_omega = 0.0;
  std::vector<SweepSample> samples;
  samples.reserve(std::size_t(2 * n));
  for (int order = 0; order < 2 * n; ++order) {
    const bool down = order < n;
    const int index = down ? order : 2 * n - 1 - order;  // into f_down
    const double f = f_down[std::size_t(index)];
    Duffing m = model;
    m.Omega = f / s.f_n;
    // Integration in the forcing phase phi (dx/dphi = v / Omega(phi), dv/dphi = a / Omega(phi)),
    // Omega moving linearly in phi from the previous frequency's value over the first ramp_periods
    // periods, then constant (where RK4 in phi is RK4 in t with h = T / steps_per_period).
    const double omega_from = order == 0 ? m.Omega : previous_omega, omega_to = m.Omega;
    const double hphi = 2.0 * pi / spp;
    const int ramp = omega_from == omega_to ? 0 : s.ramp_periods;
    const double ramp_rate = ramp > 0 ? (omega_to - omega_from) / (2.0 * pi * ramp) : 0.0;  // dOmega/dphi
    std::complex<double> harmonic = 0.0;
    for (int p = 0; p < s.settle_periods + s.measure_periods; ++p, ++period_count) {
      const bool measure = p >= s.settle_periods, ramping = p < ramp;
      const double phi0 = 2.0 * pi * p;
      auto inverse_omega = [&](double phi) { return ramping ? 1.0 / (omega_from + ramp_rate * phi) : 1.0 / omega_to; };
      // The drift in phi at the phase `local` within the period.
      auto rate = [&](double local, const Vector2& z) {
        double forcing;
        m.forcing(local, &forcing);
        Vector2 dz;
        m.rates(&forcing, z, dz);
        return Vector2(dz * inverse_omega(phi0 + local));
      };
      for (int k = 0; k < spp; ++k) {
        if (measure) harmonic += y[0] * std::polar(1.0, -2.0 * pi * k / spp);
        const double local = hphi * k;
        if (s.sigma > 0.0) {
          const double z = model_noise.next();  // step k of period period_count: the draws run in order
          double forcing;
          m.forcing(local, &forcing);
          SemiImplicitEulerMaruyama<Duffing>(m, hphi * inverse_omega(phi0 + local), s.sigma).step(&forcing, &forcing, y, &z, 1);
        } else {
          y = rk4_step(rate, local, y, hphi);
        }
      }
      if (!y.allFinite() || std::fabs(y[0]) > 10.0 * std::max(1.0, std::min(model.barrier(), 1e300)))
        throw std::runtime_error("simulate_sweep: the response ran away at f = " + number(f) + " Hz");
    }
    previous_omega = m.Omega;
    const double amplitude = std::abs(harmonic) * 2.0 / (double(spp) * s.measure_periods);

    if (!have[std::size_t(index)]) {
      orbits[std::size_t(index)] = labelled_orbits(curve, m.Omega);
      have[std::size_t(index)] = true;
    }
    const Vector2& here = y;
    const LabelledOrbit* nearest = nullptr;
    int stable = 0;
    for (const LabelledOrbit& o : orbits[std::size_t(index)])
      if (o.orbit.stability == Stability::stable) {
        ++stable;
        if (!nearest || (o.orbit.y0 - here).norm() < (nearest->orbit.y0 - here).norm()) nearest = &o;
      }
    if (!nearest)  // no stable orbit on the curve: label by the nearest of any
      for (const LabelledOrbit& o : orbits[std::size_t(index)])
        if (!nearest || (o.orbit.y0 - here).norm() < (nearest->orbit.y0 - here).norm()) nearest = &o;

    SweepSample sample;
    sample.order = order;
    sample.direction = down ? "down" : "up";
    sample.f_hz = f;
    sample.omega = m.Omega;
    sample.amplitude = amplitude;
    if (s.measurement_noise > 0.0) {
      double z = 0.0;
      normals_for_trial(s.seed, 0, Stream::resampling, 1, std::uint64_t(order), 1, &z);
      sample.amplitude *= 1.0 + s.measurement_noise * z;
    }
    sample.branch = nearest ? nearest->branch : "none";
    sample.stable_orbits = stable;
    samples.push_back(sample);
  }
  return samples;
}

std::string sweep_settings_json(const Duffing& model, const SweepSettings& s) {
  std::ostringstream o;
  o << "{\"model\": {\"eta\": " << number(model.eta) << ", \"alpha\": " << number(model.alpha)
    << ", \"beta\": " << number(model.beta) << ", \"F\": " << number(model.F) << "}"
    << ", \"f_high_hz\": " << number(s.f_high_hz) << ", \"f_low_hz\": " << number(s.f_low_hz)
    << ", \"frequencies\": " << s.frequencies << ", \"f_n\": " << number(s.f_n)
    << ", \"settle_periods\": " << s.settle_periods << ", \"measure_periods\": " << s.measure_periods
    << ", \"steps_per_period\": " << s.steps_per_period << ", \"sigma\": " << number(s.sigma)
    << ", \"scheme\": \"" << (s.sigma > 0.0 ? "semi-implicit-euler-maruyama" : "rk4") << "\""
    << ", \"measurement_noise\": " << number(s.measurement_noise) << ", \"seed\": " << s.seed << "}";
  return o.str();
}

void write_sweep_csv(std::ostream& out, const std::vector<SweepSample>& samples, const std::string& settings_json) {
  // The settings on the first line; a JSON with line breaks stays a comment line by line.
  std::istringstream json(settings_json);
  std::string line;
  bool any = false;
  while (std::getline(json, line)) {
    out << "# " << line << '\n';
    any = true;
  }
  if (!any) out << "# {}\n";
  out << "# simulated quasi-static sweep: order = position in time, direction = down|up, f_hz = forcing frequency (Hz),"
         " omega = f_hz / f_n, amplitude = first-harmonic amplitude of x, branch = true branch (high|low)\n";
  out << "order,direction,f_hz,omega,amplitude,branch\n";
  for (const SweepSample& s : samples)
    out << s.order << ',' << s.direction << ',' << number(s.f_hz) << ',' << number(s.omega) << ',' << number(s.amplitude)
        << ',' << s.branch << '\n';
}

}  // namespace escapade
