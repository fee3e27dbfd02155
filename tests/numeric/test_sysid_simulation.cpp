// The simulated experiment: the quasi-static sweep against the continued orbits and their folds,
// its measurement noise against the requested statistics, its CSV against the system
// identification's reader, and the paper's trial protocol (ramp, hold, noise, escape) against
// the attractors at 18 Hz.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/rng/normal_stream.hpp"
#include "escapade/sysid/simulated_sweep.hpp"
#include "escapade/sysid/sweep_data.hpp"
#include "escapade/sysid/trial_protocol.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <vector>

using namespace escapade;

namespace {

std::vector<double> stable_amplitudes(const std::vector<PeriodicOrbit<Duffing>>& orbits) {
  std::vector<double> a;
  for (const PeriodicOrbit<Duffing>& o : orbits)
    if (o.stability == Stability::stable) a.push_back(o.amplitude);
  std::sort(a.begin(), a.end());
  return a;
}

}  // namespace

TEST_CASE("Noise-free sweep: the continued orbits' amplitudes, the branch switching at the folds", "[sysid][simulation]") {
  const Duffing model;  // the paper's identified model
  const SweepSettings settings;
  const std::vector<SweepSample> samples = simulate_sweep(model, settings);
  REQUIRE(samples.size() == std::size_t(2 * settings.frequencies));

  const FrequencyResponse<Duffing> response = continue_frequency_response(model, {});
  REQUIRE(response.folds.size() == 2);
  const double f_up = response.folds[0].value * settings.f_n, f_down = response.folds[1].value * settings.f_n;
  REQUIRE(response.folds[0].name == "jump-up");
  INFO("jump-down fold " << f_down << " Hz, jump-up fold " << f_up << " Hz");
  CHECK(f_down == Approx(16.65).margin(0.01));
  CHECK(f_up == Approx(19.51).margin(0.01));

  double worst = 0.0, last_high_down = 0.0, first_low_down = 0.0, last_low_up = 0.0, first_high_up = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const SweepSample& s = samples[i];
    const bool down = i < std::size_t(settings.frequencies);
    const int k = down ? int(i) : int(samples.size() - 1 - i);
    INFO("sample " << i << " (" << s.direction << ", " << s.f_hz << " Hz, " << s.branch << ")");
    CHECK(s.order == int(i));
    CHECK(s.direction == (down ? "down" : "up"));
    CHECK(s.f_hz == Approx(20.0 - 0.1 * k).margin(1e-12));
    CHECK(s.omega == Approx(s.f_hz / settings.f_n).epsilon(1e-15));

    const std::vector<PeriodicOrbit<Duffing>> orbits = orbits_at(response, s.omega);
    const std::vector<double> stable = stable_amplitudes(orbits);
    const bool bistable = s.f_hz > f_down && s.f_hz < f_up;
    REQUIRE(stable.size() == (bistable ? 2u : 1u));
    CHECK(s.stable_orbits == int(stable.size()));
    // The settle time: every stable orbit here is a focus whose multipliers have modulus
    // exp(-eta T / 2), so over the 500 periods at the frequency that follow its 100-period ramp
    // the deviation from the orbit shrinks by a factor below 1e-6 (5e-7 at 19.5 Hz, where it is
    // largest): 1e-3 is a loose tolerance; what remains is the sweep's RK4 grid (256 steps, ~1e-7).
    for (const PeriodicOrbit<Duffing>& o : orbits)
      if (o.stability == Stability::stable)
        CHECK(std::pow(std::abs(o.multipliers[0]), settings.settle_periods - settings.ramp_periods) < 1e-6);

    // The branch the state sits on: in the bistable range the high orbit is the larger of the two
    // stable ones; outside it the single orbit is the low branch below the jump-down fold and the
    // high branch above the jump-up fold.
    const std::string expected = down ? (s.f_hz > f_down ? "high" : "low") : (s.f_hz < f_up ? "low" : "high");
    CHECK(s.branch == expected);
    const double reference = s.branch == "high" ? stable.back() : stable.front();
    const double relative = std::fabs(s.amplitude / reference - 1.0);
    worst = std::max(worst, relative);
    CHECK(relative < 1e-3);

    if (down && s.branch == "high") last_high_down = s.f_hz;
    if (down && s.branch == "low" && first_low_down == 0.0) first_low_down = s.f_hz;
    if (!down && s.branch == "low") last_low_up = s.f_hz;
    if (!down && s.branch == "high" && first_high_up == 0.0) first_high_up = s.f_hz;
  }
  INFO("worst relative amplitude error " << worst << "; down: high to " << last_high_down << " Hz, low from "
                                         << first_low_down << " Hz; up: low to " << last_low_up << " Hz, high from "
                                         << first_high_up << " Hz");
  // The labels switch on the grid points beside the folds: 16.7 | 16.6 Hz down, 19.5 | 19.6 Hz up.
  CHECK(last_high_down == Approx(16.7));
  CHECK(first_low_down == Approx(16.6));
  CHECK(last_low_up == Approx(19.5));
  CHECK(first_high_up == Approx(19.6));
  // The jumps themselves, in the recorded amplitudes.
  const auto at = [&](const std::string& direction, double f) {
    for (const SweepSample& s : samples)
      if (s.direction == direction && std::fabs(s.f_hz - f) < 1e-9) return s.amplitude;
    return -1.0;
  };
  CHECK(at("down", 16.6) < 0.05 * at("down", 16.7));
  CHECK(at("up", 19.6) > 2.0 * at("up", 19.5));
  // Hysteresis: inside the bistable range the two directions record different branches.
  CHECK(at("down", 18.0) > 10.0 * at("up", 18.0));
  // Outside it they agree (to the transients' residue, 1e-8).
  CHECK(at("down", 15.5) == Approx(at("up", 15.5)).epsilon(1e-6));
  CHECK(at("down", 19.8) == Approx(at("up", 19.8)).epsilon(1e-6));
}

TEST_CASE("Sweep CSV: the settings on the first comment line, and the identification's reader takes it", "[sysid][simulation]") {
  const Duffing model;
  SweepSettings settings;
  settings.frequencies = 11;
  settings.f_high_hz = 19.0;
  settings.f_low_hz = 16.0;
  settings.settle_periods = 300;
  const std::vector<SweepSample> samples = simulate_sweep(model, settings);
  std::ostringstream out;
  const std::string json = sweep_settings_json(model, settings);
  write_sweep_csv(out, samples, json);
  std::istringstream lines(out.str());
  std::string first, line;
  std::getline(lines, first);
  CHECK(first == "# " + json);
  CHECK(json.find("\"frequencies\": 11") != std::string::npos);
  while (std::getline(lines, line) && !line.empty() && line[0] == '#') {
  }
  CHECK(line == "order,direction,f_hz,omega,amplitude,branch");
  int rows = 0;
  while (std::getline(lines, line)) ++rows;
  CHECK(rows == int(samples.size()));

  std::istringstream in(out.str());
  const SweepData data = read_sweep_csv(in, "simulated");
  REQUIRE(data.omega.size() == samples.size());
  double largest = 0.0;
  for (const SweepSample& s : samples) largest = std::max(largest, s.amplitude);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    CHECK(data.omega[i] == samples[i].omega);  // 17 digits: exact
    CHECK(data.amplitude[i] == Approx(samples[i].amplitude / largest).epsilon(1e-15));
    CHECK(data.sign[i] == (samples[i].branch == "high" ? +1 : -1));
  }
}

TEST_CASE("Measurement noise: the requested relative std, drawn per seed from Philox", "[sysid][simulation]") {
  const Duffing model;
  SweepSettings settings;  // a cheap sweep below the bistable range: the noise is all that is tested
  settings.f_high_hz = 16.0;
  settings.f_low_hz = 15.0;
  settings.frequencies = 200;
  settings.settle_periods = 20;
  settings.ramp_periods = 10;
  settings.measure_periods = 2;
  settings.steps_per_period = 64;
  const std::vector<SweepSample> clean = simulate_sweep(model, settings);
  settings.measurement_noise = 0.02;
  settings.seed = 7;
  const std::vector<SweepSample> noisy = simulate_sweep(model, settings);
  const std::vector<SweepSample> again = simulate_sweep(model, settings);
  settings.seed = 8;
  const std::vector<SweepSample> other = simulate_sweep(model, settings);
  REQUIRE(noisy.size() == 400);

  // The noise multiplies the recorded amplitude only: the dynamics, hence a / a_clean - 1, is
  // measurement_noise times the documented normal of the sample.
  double sum = 0.0, sum2 = 0.0;
  int differ = 0;
  for (std::size_t i = 0; i < noisy.size(); ++i) {
    const double d = noisy[i].amplitude / clean[i].amplitude - 1.0;
    double z = 0.0;
    normals_for_trial(7, 0, Stream::resampling, 1, std::uint64_t(i), 1, &z);
    CHECK(d == Approx(0.02 * z).margin(1e-12));
    CHECK(noisy[i].branch == clean[i].branch);
    CHECK(again[i].amplitude == noisy[i].amplitude);  // reproducible per seed, bit for bit
    differ += other[i].amplitude != noisy[i].amplitude;
    sum += d;
    sum2 += d * d;
  }
  CHECK(differ == int(noisy.size()));  // another seed, other draws
  const double n = double(noisy.size()), mean = sum / n, sd = std::sqrt((sum2 - n * mean * mean) / (n - 1));
  INFO("mean " << mean << ", std " << sd << " for 0.02 requested");
  // Standard errors: the mean 0.02 / sqrt(n) = 0.001, the std 0.02 / sqrt(2 (n - 1)) = 7.1e-4.
  CHECK(std::fabs(mean) < 4.0 * 0.02 / std::sqrt(n));
  CHECK(std::fabs(sd - 0.02) < 4.0 * 0.02 / std::sqrt(2.0 * (n - 1.0)));
}

TEST_CASE("NormalSequence draws what normals_for_trial draws", "[sysid][simulation]") {
  for (std::uint64_t steps_per_period : {1u, 7u, 256u, 1024u}) {
    NormalSequence sequence(42, 5, Stream::sde, steps_per_period);
    const std::uint64_t first = 3 * steps_per_period + 2, count = 40 * steps_per_period + 9;
    std::vector<double> expected(static_cast<std::size_t>(count));
    normals_for_trial(42, 5, Stream::sde, steps_per_period, first, std::size_t(count), expected.data());
    sequence.seek(first);
    std::uint64_t mismatches = 0;
    for (std::uint64_t i = 0; i < count; ++i) mismatches += sequence.next() != expected[std::size_t(i)];
    INFO("steps_per_period " << steps_per_period);
    CHECK(mismatches == 0);
    CHECK(sequence(first + 17) == expected[17]);  // random access too
  }
  CHECK_THROWS_AS(NormalSequence(1, 0, Stream::sde, 0), std::invalid_argument);
}

TEST_CASE("Sweep with model noise: reproducible per seed, close to the noise-free response for weak noise", "[sysid][simulation]") {
  const Duffing model;
  SweepSettings settings;
  settings.f_high_hz = 18.2;
  settings.f_low_hz = 18.0;
  settings.frequencies = 2;
  settings.settle_periods = 200;
  settings.ramp_periods = 20;
  settings.steps_per_period = 4096;  // dt = 1.7e-3 at 18 Hz
  const std::vector<SweepSample> clean = simulate_sweep(model, settings);
  settings.sigma = 2e-4;
  const std::vector<SweepSample> a = simulate_sweep(model, settings), b = simulate_sweep(model, settings);
  settings.seed = 2;
  const std::vector<SweepSample> c = simulate_sweep(model, settings);
  REQUIRE(a.size() == 4);
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("sample " << i);
    CHECK(a[i].amplitude == b[i].amplitude);
    CHECK(a[i].amplitude != c[i].amplitude);
    CHECK(a[i].branch == clean[i].branch);  // from rest at 18.2 Hz: the low branch throughout
    CHECK(a[i].branch == "low");
    // The noise's response, sigma / sqrt(2 eta) = 1.5e-3 in x over a broad band around Omega = 1,
    // mostly averages out of the 20-period harmonic at 18 Hz: the deviations seen are 0.5% of the
    // low amplitude 0.037 (seeds 1 to 3); 3% is far outside them, far inside the branches' gap.
    CHECK(a[i].amplitude == Approx(clean[i].amplitude).epsilon(0.03));
  }
}

TEST_CASE("Trial protocol without noise: the ramp carries the response up the high branch to 18 Hz, no escape", "[sysid][simulation]") {
  const Duffing model;
  ProtocolSettings settings;
  settings.sigma = 0.0;
  const ProtocolRun run = simulate_trial_protocol(model, settings);
  CHECK_FALSE(run.diverged);
  CHECK(std::isnan(run.escape_time_s));
  CHECK(std::isnan(run.escape_periods_after_noise));

  Duffing hold = model;
  hold.Omega = 0.9;
  const std::vector<double> stable = stable_amplitudes(continued_orbits(hold));
  REQUIRE(stable.size() == 2);
  CHECK(run.high_amplitude == Approx(stable.back()).epsilon(1e-9));
  CHECK(run.low_amplitude == Approx(stable.front()).epsilon(1e-9));
  CHECK(run.threshold == Approx(0.5 * (stable.front() + stable.back())));

  // The decimated series: 200 samples a second from 0 to 225 s, f ramping 20 -> 18 Hz over 40 s.
  REQUIRE(run.t_s.size() == 45001);
  REQUIRE(run.x.size() == run.t_s.size());
  CHECK(run.t_s.front() == 0.0);
  CHECK(run.t_s.back() == Approx(225.0).margin(1e-5));  // the step nearest: within dt / 2 = 4e-6 s
  CHECK(run.t_s[200] == Approx(1.0).margin(1e-5));
  CHECK(run.f_hz.front() == Approx(20.0));
  CHECK(run.f_hz[4000] == Approx(19.0).margin(1e-4));  // 20 s
  CHECK(run.f_hz[8000] == Approx(18.0).margin(1e-4));  // 40 s
  CHECK(run.f_hz.back() == Approx(18.0));
  CHECK(*std::max_element(run.sigma.begin(), run.sigma.end()) == 0.0);

  // The envelope: one value per forcing period, 18 of them a second in the hold.
  REQUIRE(run.envelope.size() == run.envelope_t_s.size());
  const double periods = 0.5 * (20.0 + 18.0) * 40.0 + 18.0 * 185.0;  // the phase at 225 s over 2 pi
  CHECK(std::fabs(double(run.envelope.size()) - periods) <= 1.0);
  // The hold's 30 s (540 periods, |mu|^540 = 1e-7) settle the response on the high attractor; the
  // harmonic of a period is the trapezoid rule on dt = 1e-3, O(dt^2).
  std::size_t end_of_hold = 0;
  while (run.envelope_t_s[end_of_hold + 1] < settings.noise_on_s) ++end_of_hold;
  INFO("envelope at " << run.envelope_t_s[end_of_hold] << " s: " << run.envelope[end_of_hold] << ", high attractor "
                      << stable.back());
  CHECK(run.envelope[end_of_hold] == Approx(stable.back()).epsilon(1e-6));
  CHECK(run.envelope.back() == Approx(stable.back()).epsilon(1e-6));
  // On the ramp, the response is on the high branch: at 19 Hz (20 s) above the midpoint of the two
  // attractors there, lagging the quasi-static orbit by about 2 / eta time units (0.1 Hz).
  Duffing mid = model;
  mid.Omega = 0.95;
  const std::vector<double> at19 = stable_amplitudes(continued_orbits(mid));
  REQUIRE(at19.size() == 2);
  std::size_t i20 = 0;
  while (run.envelope_t_s[i20] < 20.0) ++i20;
  CHECK(run.envelope[i20] > 0.5 * (at19.front() + at19.back()));
  CHECK(run.envelope[i20] == Approx(at19.back()).epsilon(0.05));
}

TEST_CASE("Trial protocol with noise: escapes after noise on, to the low attractor", "[sysid][simulation]") {
  const Duffing model;
  ProtocolSettings settings;  // sigma = 0.0045 from 70 s, dt = 1e-3
  const int trials = 5;
  int escaped = 0;
  std::complex<double> low_sum = 0.0;
  long low_periods = 0;
  std::vector<double> times;
  std::uint32_t first_escaped = 0;
  for (int t = 0; t < trials; ++t) {
    settings.trial = std::uint32_t(t);
    const ProtocolRun run = simulate_trial_protocol(model, settings);
    INFO("trial " << t << ": escape at " << run.escape_time_s << " s, " << run.escape_periods_after_noise
                  << " periods after noise on");
    CHECK_FALSE(run.diverged);
    // The noise is on from 70 s only, and the response was on the high attractor until then.
    for (std::size_t i = 0; i < run.t_s.size(); ++i)
      if (run.sigma[i] != (run.t_s[i] >= settings.noise_on_s ? settings.sigma : 0.0)) FAIL("sigma at " << run.t_s[i]);
    std::size_t i = 0;
    while (run.envelope_t_s[i + 1] < settings.noise_on_s) ++i;
    CHECK(run.envelope[i] == Approx(run.high_amplitude).epsilon(1e-6));
    if (std::isnan(run.escape_time_s)) continue;
    if (escaped++ == 0) first_escaped = std::uint32_t(t);
    times.push_back(run.escape_time_s);
    CHECK(run.escape_time_s > settings.noise_on_s);
    CHECK(run.escape_periods_after_noise == Approx((run.escape_time_s - settings.noise_on_s) * 18.0).margin(1e-6));
    // From 50 periods after the escape
    // (the ring-down to the low attractor takes about 2 / eta = 220 time units, 30 periods) to the
    // end the envelope stays below the threshold: no return to the high branch, as in the experiment.
    std::size_t e = 0;
    while (run.envelope_t_s[e] < run.escape_time_s) ++e;
    for (std::size_t k = e + 50; k < run.envelope.size(); ++k) {
      if (!(run.envelope[k] < run.threshold)) FAIL("back above the threshold at " << run.envelope_t_s[k] << " s");
      low_sum += run.harmonic[k];
      ++low_periods;
    }
  }
  INFO(escaped << " of " << trials << " trials escaped");
  // The paper's sigma = 0.0045 at 18 Hz: escapes within the 155 s (2790 periods) of noise in most
  // trials (64 of 64 trials in a longer run; median 344 periods).
  CHECK(escaped >= 4);
  // After the escape the response is the low attractor's plus the noise's: the noise part is not
  // phase-locked to the forcing, so the mean of the complex harmonic over the low periods of all
  // trials is the low attractor's harmonic (0.03725 against 0.03690 here: 1%). A pessimistic
  // standard error, 0.05 / sqrt(periods / 30) (a noise amplitude of 0.05 with a correlation time
  // of 30 periods), is 2.6e-3, 7% of the amplitude.
  REQUIRE(low_periods > 2000);
  const double low = std::abs(low_sum / double(low_periods));
  INFO("mean low-branch harmonic " << low << " over " << low_periods << " periods");
  Duffing hold = model;
  hold.Omega = 0.9;
  const std::vector<double> stable = stable_amplitudes(continued_orbits(hold));
  REQUIRE(stable.size() == 2);
  CHECK(low == Approx(stable.front()).epsilon(0.1));

  // Reproducible per (seed, trial): a rerun of the first escaped trial, cut short 5 s after its
  // escape, gives the same escape time; another seed another one.
  REQUIRE(!times.empty());
  settings.trial = first_escaped;
  settings.end_s = times.front() + 5.0;
  CHECK(simulate_trial_protocol(model, settings).escape_time_s == times.front());
  settings.seed = 2;
  CHECK(simulate_trial_protocol(model, settings).escape_time_s != times.front());
}

TEST_CASE("Bad simulation settings throw", "[sysid][simulation]") {
  const Duffing model;
  auto sweep = [&](auto change) {
    SweepSettings s;
    s.settle_periods = 2;
    s.ramp_periods = 1;
    change(s);
    return simulate_sweep(model, s);
  };
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.frequencies = 1; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.f_low_hz = s.f_high_hz; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.f_low_hz = 21.0; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.f_low_hz = 0.0; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.f_n = 0.0; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.settle_periods = 0; s.ramp_periods = 0; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.measure_periods = 0; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.ramp_periods = 3; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.ramp_periods = -1; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.steps_per_period = 3; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.sigma = -1e-3; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.sigma = 1e-3; s.steps_per_period = 1 << 17; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.measurement_noise = -0.1; }), std::invalid_argument);
  CHECK_THROWS_AS(sweep([](SweepSettings& s) { s.measurement_noise = std::nan(""); }), std::invalid_argument);

  auto trial = [&](auto change) {
    ProtocolSettings s;
    change(s);
    return simulate_trial_protocol(model, s);
  };
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.dt = 0.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.dt = 1.0; }), std::invalid_argument);  // > T / 16
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.f_hold_hz = 0.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.f_start_hz = -20.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.f_n = 0.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.end_s = 0.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.ramp_end_s = 300.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.ramp_end_s = -1.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.noise_on_s = -1.0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.sigma = -0.1; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.samples_per_second = 0; }), std::invalid_argument);
  CHECK_THROWS_AS(trial([](ProtocolSettings& s) { s.escape_hold_periods = 0; }), std::invalid_argument);
}
