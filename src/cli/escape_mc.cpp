// escape_mc: Monte Carlo escape times of the noisy forced Duffing oscillator from one of its two
// coexisting periodic attractors to the other. Defaults are the paper's (Omega = 0.9,
// sigma = 0.0045, 200 trials, 5000 periods, dt = 1e-4, start on the high-amplitude attractor).
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/records.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/mc/statistics.hpp"
#include "escapade/version.hpp"
#include "model_options.hpp"
#include "progress.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <map>
#include <thread>

using namespace escapade;

namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted = true; }

struct Options {
  Duffing model;
  EnsembleSettings run;
  StartAttractor start = StartAttractor::high;
  double capture_radius = 0.0;
  double divergence_bound = 10.0;
  double tail_start = -1.0;
  std::string csv_path = "escape_mc_trials.csv", json_path = "escape_mc_summary.json";
  bool progress = true;
};

// The rate's tail starts after the start attractor's relaxation (three e-folding times of its
// slowest Floquet multiplier): before it the trials are still spreading into the
// quasi-stationary distribution, and the survival is not yet exponential.
double default_tail_start(const EscapeProblem& p, std::int64_t periods) {
  const double mu = std::abs(p.start_orbit().multipliers[0]);
  const double relaxation = mu < 1.0 ? -1.0 / std::log(mu) : double(periods);
  return std::min(std::ceil(3.0 * relaxation), 0.5 * double(periods));
}

std::string format_quantile(const QuantileEstimate& q) {
  if (!q.reached) return "not reached within the horizon";
  char b[160];
  std::snprintf(b, sizeof b, "%.0f [95%% CI %.0f, %s]", q.value, q.lower,
                std::isfinite(q.upper) ? std::to_string(std::llround(q.upper)).c_str() : "beyond the horizon");
  return b;
}

// Watches a running ensemble from its own thread: passes an interrupt on to the run (a signal
// handler may only set a flag) and, on a terminal, redraws a progress line twice a second.
class Watcher {
 public:
  Watcher(EnsembleProgress& p, bool show) : p_(p), show_(show), thread_([this] { loop(); }) {}
  ~Watcher() {
    stop_ = true;
    thread_.join();
    if (show_) cli::clear_progress();
  }

 private:
  void loop() {
    const auto t0 = std::chrono::steady_clock::now();
    for (int tick = 1; !stop_; ++tick) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (interrupted) p_.cancel = true;
      if (!show_ || tick % 5 != 0) continue;
      const double f = p_.total > 0 ? double(p_.done.load()) / double(p_.total) : 0.0;
      cli::draw_progress(std::min(f, 1.0), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  EnsembleProgress& p_;
  const bool show_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it starts once the members it reads exist
};

int run(const Options& o) {
  validate(o.run, o.model);
  const EscapeProblem problem = make_escape_problem(o.model, o.start, o.capture_radius, o.divergence_bound);
  if (!problem.capture_check.safe)
    std::fprintf(stderr, "escape_mc: warning: capture radius %g is not safe: a sampled point ended %.3g from the destination\n",
                 problem.detector.destination.radius, problem.capture_check.worst_distance);
  // Open both outputs before the long run: an unwritable path fails now, and leaves nothing.
  AtomicFile csv(o.csv_path), json(o.json_path);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  EnsembleProgress progress;
  const auto t0 = std::chrono::steady_clock::now();
  EnsembleRun result;
  {
    const Watcher watcher(progress, o.progress && ::isatty(STDERR_FILENO));
    result = run_ensemble(problem, o.run, &progress);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const nlohmann::json settings = run_settings(problem, o.run, result.grid);
  const double tail = o.tail_start >= 0.0 ? o.tail_start : default_tail_start(problem, o.run.periods);
  const EscapeStatistics stats = summarize(result.trials, tail);
  const SurvivalCurve km = kaplan_meier(result.trials);
  std::vector<double> grid;
  for (int i = 0; i <= 100; ++i) grid.push_back(double(o.run.periods) * i / 100.0);
  const int bin = int(std::min<std::uint32_t>(50, o.run.trials));
  const ResampledSurvival resampled = resampled_survival(result.trials, grid, bin, 10, o.run.seed);

  write_trials_csv(csv.stream(), result.trials, settings);
  nlohmann::json summary = {{"settings", settings},
                            {"problem", to_json(problem)},
                            {"statistics", to_json(stats)},
                            {"survival_kaplan_meier", {{"time", km.time}, {"survival", km.survival}, {"std_error", km.std_error}}},
                            {"survival_resampled", {{"time", resampled.time}, {"mean", resampled.mean}, {"std_dev", resampled.std_dev},
                                                    {"bin_size", resampled.bin_size}, {"draws", resampled.draws}}},
                            {"interrupted", result.cancelled},
                            {"wall_seconds", seconds}};
  json.stream() << summary.dump(2) << "\n";
  csv.commit();
  json.commit();

  const auto& a = problem.attractors;
  std::printf("escape_mc %s: Omega = %g, sigma = %g, %u trials x %lld periods, dt_eff = %.8g (%lld steps/period), seed %llu\n",
              version, o.model.Omega, o.run.sigma, o.run.trials, (long long)o.run.periods, result.grid.dt,
              (long long)result.grid.steps_per_period, (unsigned long long)o.run.seed);
  std::printf("attractors (x, v) on the phase-0 section: high (%.5f, %.5f), low (%.5f, %.5f), saddle (%.5f, %.5f)\n",
              a.high.y0[0], a.high.y0[1], a.low.y0[0], a.low.y0[1], a.saddle.y0[0], a.saddle.y0[1]);
  std::printf("start %s; escape: section point within %.4g of the %s attractor (capture check %s)\n", to_string(o.start),
              problem.detector.destination.radius, o.start == StartAttractor::high ? "low" : "high",
              problem.capture_check.safe ? "safe" : "NOT safe");
  std::printf("escaped %d, censored %d, diverged %d%s\n", stats.escaped, stats.censored, stats.diverged,
              result.cancelled ? " (interrupted: running trials censored where they stopped)" : "");
  std::printf("median escape period %s\n", format_quantile(stats.median).c_str());
  std::printf("quartiles %s and %s\n", format_quantile(stats.lower_quartile).c_str(), format_quantile(stats.upper_quartile).c_str());
  std::printf("escape rate %.4g per period [95%% CI %.4g, %.4g] from %d escapes after period %.0f\n", stats.rate.rate,
              stats.rate.lower, stats.rate.upper, stats.rate.events, stats.rate.tail_start);
  std::printf("wrote %s and %s in %.1f s\n", o.csv_path.c_str(), o.json_path.c_str(), seconds);
  return result.cancelled ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"escape_mc " + std::string(version) +
               ": Monte Carlo escape times of x'' + eta x' + alpha x + beta x^3 = F cos(Omega t) + sigma xi\n"
               "between its high- and low-amplitude periodic attractors (Euler-Maruyama, Philox noise)."};
  app.option_defaults()->always_capture_default();
  cli::add_model_options(app, o.model);
  app.add_option("--sigma", o.run.sigma, "noise intensity");
  app.add_option("--trials", o.run.trials, "number of trials");
  app.add_option("--first-trial", o.run.first_trial, "index of the first trial (to split a study over machines)");
  app.add_option("--periods", o.run.periods, "horizon in forcing periods");
  app.add_option("--dt", o.run.dt, "time step (rounded to a whole number of steps per period)");
  app.add_option("--seed", o.run.seed, "seed of the counter-based noise");
  app.add_option("--threads", o.run.threads, "OpenMP threads (0: all)");
  std::map<std::string, StartAttractor> starts{{"high", StartAttractor::high}, {"low", StartAttractor::low}};
  app.add_option("--start", o.start, "start attractor")->transform(CLI::CheckedTransformer(starts, CLI::ignore_case));
  app.add_option("--capture-radius", o.capture_radius, "radius of the destination's capture ball (0: the largest safe one)");
  app.add_option("--divergence-bound", o.divergence_bound, "|x| at a section crossing past which a trial has diverged");
  app.add_option("--tail-start", o.tail_start, "period from which the escape rate is fitted (-1: three relaxation times)");
  app.add_option("--csv", o.csv_path, "per-trial CSV output");
  app.add_option("--json", o.json_path, "JSON summary output");
  app.add_flag("!--no-progress", o.progress, "no progress line on stderr");
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "escape_mc", exit_code)) return exit_code;
  try {
    return run(o);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "escape_mc: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "escape_mc: error: %s\n", e.what());
    return 2;
  }
}
