// escape_mc: Monte Carlo escape times of a noisy periodically forced oscillator from one of its
// periodic attractors to the first of the others it reaches (--from, --to). Defaults are the paper's study (the Duffing
// model, Omega = 0.9, sigma = 0.0045, 200 trials, 5000 periods, start on the high-amplitude
// attractor) with the validated large-step scheme; the paper's own is --scheme euler-maruyama --dt 1e-4.
#include "checkpoint.hpp"
#include "escape_options.hpp"
#include "model_options.hpp"
#include "run.hpp"
#include "escapade/core/sde/schemes.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/checkpoint.hpp"
#include "escapade/mc/record.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/version.hpp"
#include "session.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

using namespace escapade;

namespace {

using cli::Session;

std::string format_quantile(const QuantileEstimate& q) {
  if (!q.reached) return "not reached within the horizon";
  char b[160];
  std::snprintf(b, sizeof b, "%.0f [95%% CI %.0f, %s]", q.value, q.lower,
                std::isfinite(q.upper) ? std::to_string(std::llround(q.upper)).c_str() : "beyond the horizon");
  return b;
}

std::string format_rate(const RateEstimate& r) {
  char b[200];
  if (!(r.exposure > 0.0)) {
    std::snprintf(b, sizeof b, "undefined: no trial at risk after period %.0f", r.tail_start);
  } else {
    std::snprintf(b, sizeof b, "%.4g per period [95%% CI %.4g, %.4g] from %d escapes after period %.0f", r.rate, r.lower,
                  r.upper, r.events, r.tail_start);
  }
  return b;
}

std::string format_share(const DestinationStatistics& d) {
  if (!std::isfinite(d.share)) return "undefined (no escapes)";
  char b[120];
  std::snprintf(b, sizeof b, "%.3f [95%% CI %.3f, %.3f]", d.share, d.share_lower, d.share_upper);
  return b;
}

// The landscape's orbits on the section, each with its components.
template <class S>
std::string orbits_line(const EscapeProblem<S>& p) {
  auto components = [](auto&& get) {
    std::string out;
    char b[40];
    for (int i = 0; i < S::dim; ++i) {
      std::snprintf(b, sizeof b, "%.5f", get(i));
      out += (i ? ", " : "") + std::string(b);
    }
    return out;
  };
  std::string line = "orbits (";
  for (int i = 0; i < S::dim; ++i) line += (i ? ", " : "") + state_name(p.landscape.model, i);
  line += ") on the phase-0 section:";
  bool first = true;
  for (const LandscapeOrbit<S>& o : p.landscape.orbits) {
    line += std::string(first ? " " : ", ") + o.name + " (" + components([&](int i) { return o.orbit.y0[i]; }) + ")";
    first = false;
  }
  return line;
}

template <class S>
std::string destinations_line(const EscapeProblem<S>& p) {
  std::string out = "section point within";
  for (std::size_t i = 0; i < p.to.size(); ++i) {
    const CaptureBall<S>& ball = p.detector.destinations[i];
    std::string radius;
    char b[80];
    for (int q = 0; q < (ball.per_plane() ? S::dof : 1); ++q) {  // a set's disc in every beam's plane
      std::snprintf(b, sizeof b, "%s%.4g", q ? ", " : "", ball.per_plane() ? ball.radii[std::size_t(q)] : ball.radius);
      radius += b;
    }
    out += std::string(i ? (i + 1 == p.to.size() ? " or" : ",") : "") + " " + (ball.per_plane() ? "(" + radius + ")" : radius) +
           " of the " + p.to[i] + " attractor";
  }
  if (!p.detector.destinations.empty() && p.detector.destinations.front().per_plane())
    out += " (a disc in each (q_i, q_i') plane)";
  return out;
}

template <class S>
int run(int argc, char** argv, Session& session, const cli::ModelFile& file) {
  S model;
  EnsembleSettings settings;
  EscapeSettings escape;
  double tail_start = -1.0;
  std::string csv_path = "escape_mc_trials.csv", json_path = "escape_mc_summary.json";
  std::string checkpoint_path, resume_path;
  double checkpoint_every = 300.0;
  cli::ProgressDisplay display;
  cli::Frequency frequency;

  CLI::App app{"escape_mc " + std::string(version) + ": Monte Carlo escape times of " + S::equation +
               "\nfrom one periodic attractor to the first of the others it reaches (--from, --to; the paper's: high and "
               "low)\n(Philox noise; schemes: " + scheme_names() + ")."};
  app.option_defaults()->always_capture_default();
  cli::add_model_options(app, model, file);
  cli::add_frequency_options(app, frequency);
  cli::add_number(app, "--sigma", settings.sigma, "noise intensity");
  app.add_option("--scheme", settings.scheme, "SDE scheme: " + scheme_names());
  cli::add_number(app, "--trials", settings.trials, "number of trials");
  cli::add_number(app, "--first-trial", settings.first_trial, "index of the first trial (to split a study over machines)");
  cli::add_number(app, "--periods", settings.periods, "horizon in forcing periods");
  auto* steps = cli::add_number(app, "--steps-per-period", settings.steps_per_period, "steps per forcing period");
  auto* dt = cli::add_number(app, "--dt", settings.dt, "time step instead, rounded to a whole number of steps per period "
                                      "(the paper's: --scheme euler-maruyama --dt 1e-4)")
      ->excludes(steps);
  cli::add_number(app, "--seed", settings.seed, "seed of the counter-based noise");
  cli::add_number(app, "--threads", settings.threads, "OpenMP threads (0: all)");
  cli::add_escape_options(app, escape);
  cli::add_number(app, "--tail-start", tail_start, "period from which the escape rate is fitted (-1: three relaxation times)");
  app.add_option("--csv", csv_path, "per-trial CSV output")->check(cli::file_path());
  app.add_option("--json", json_path, "JSON summary output")->check(cli::file_path());
  app.add_option("--checkpoint", checkpoint_path, "checkpoint file (default: the --json path + .checkpoint)")->check(cli::file_path());
  cli::add_number(app, "--checkpoint-every", checkpoint_every, "seconds between checkpoints (0: none)");
  app.add_option("--resume", resume_path, "continue the run a checkpoint holds (the same settings)")->check(cli::file_path());
  cli::add_progress_options(app, display);
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "escape_mc", exit_code)) return exit_code;
  if (dt->count() > 0) settings.steps_per_period = 0;  // the grid is the step's

  cli::apply_frequency(frequency, model.Omega);
  validate(settings, model);
  if (!(checkpoint_every >= 0.0)) throw std::invalid_argument("--checkpoint-every must be >= 0 seconds");
  // Every output, the checkpoint too, checked before the set-up and the work.
  cli::CheckpointFile checkpoint(checkpoint_path, json_path + ".checkpoint", resume_path, {csv_path, json_path},
                                 {"--csv", "--json"}, cli::model_inputs(app));
  const EscapeProblem<S> problem = make_escape_problem(model, escape);
  cli::warn_setup("escape_mc", problem);

  // The trials: all fresh, or where a checkpoint left them.
  nlohmann::json settings_record = run_settings(problem, settings, step_grid(settings, model), tail_start);
  cli::record_escape_criterion(settings_record, problem);
  std::vector<TrialResult> finished;
  std::vector<TrialStart> pending;
  if (!resume_path.empty()) {
    read_trial_checkpoint(cli::read_json_file(resume_path, "--resume"), "escape_mc", settings_record, resume_path, S::dim,
                          finished, pending);
  } else {
    for (std::uint32_t i = 0; i < settings.trials; ++i) pending.push_back(TrialStart{settings.first_trial + i, 0, {}});
  }
  std::optional<AtomicFile> csv, json;
  // From here a signal stops the run at its next safe point (the outputs, once open, are what a
  // signal test waits for: caught before they are opened, it never meets the default action).
  cli::catch_stop_signals();
  if (!cli::open_outputs(session, {{&csv, csv_path}, {&json, json_path}})) return 2;
  std::vector<std::int64_t> items_per_rank(std::size_t(session.size()), 0);
  session.announce("escape_mc", "the trials");

  const auto t0 = std::chrono::steady_clock::now();
  EnsembleRun result;
  result.grid = step_grid(settings, model);
  // Runs until every trial is finished, stopping every checkpoint_every seconds to write where
  // each stands (a stopped trial resumes bit for bit), and at a signal.
  while (!pending.empty()) {
    Progress p;
    EnsembleRun part;
    {
      // Under MPI the round's progress shows every rank's work on rank 0, whose timer (and any
      // rank's signal) stops the round on all of them.
      cli::Round round(p);
      const cli::Ticker ticker("escape_mc", &round.shown(), display.only_if(session.root()),
                               session.root() ? checkpoint_every : 0.0, cli::stop_run(round.shown()));
      part = run_ensemble(problem, settings, &p, &pending, round.source());
    }
    const std::vector<std::int64_t> items = cli::share_results(part);
    for (std::size_t r = 0; r < items.size(); ++r) items_per_rank[r] += items[r];
    const bool signalled = session.any(cli::caught_signal() != 0);
    pending.clear();
    for (const TrialResult& r : part.trials) {
      const bool stopped = r.outcome == Outcome::censored && r.periods < settings.periods;
      if (stopped) {
        pending.push_back(TrialStart{r.trial, r.periods, r.point});
      } else {
        finished.push_back(r);
      }
    }
    if (session.root() && !pending.empty() && (checkpoint_every > 0.0 || signalled))
      checkpoint.write(trial_checkpoint_json("escape_mc", settings_record, finished, pending));
    if (signalled) break;
  }
  // Every trial in its place: the finished ones, then (interrupted) the stopped ones censored where they stand.
  result.cancelled = !pending.empty();
  result.trials = finished;
  for (const TrialStart& t : pending) result.trials.push_back(TrialResult{t.trial, Outcome::censored, t.periods, t.point});
  std::sort(result.trials.begin(), result.trials.end(),
            [](const TrialResult& a, const TrialResult& b) { return a.trial < b.trial; });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!session.root()) return result.cancelled ? cli::interrupted_exit_code() : 0;

  nlohmann::json summary = ensemble_summary(problem, settings, result, tail_start, seconds);
  if (const nlohmann::json d = session.distributed(items_per_rank); !d.is_null()) summary["distributed"] = d;
  write_csv(csv->stream(), trials_table(problem, result.trials),
            {"escape_mc trials; settings: " + summary["settings"].dump(),
             "periods: escape period (escaped), divergence period (diverged) or horizon (censored); the state: the "
             "section point then (diverged: the last one inside the bound)"});
  json->stream() << summary.dump(2) << "\n";
  csv->commit();
  json->commit();
  if (!result.cancelled) checkpoint.finish();  // done: the outputs hold it all

  const EscapeStatistics stats = run_statistics(problem, settings, result, tail_start);
  std::printf("escape_mc %s: %s, Omega = %g, sigma = %g, %u trials x %lld periods, %s, dt_eff = %.8g (%lld steps/period), seed %llu\n",
              version, S::kind, model.Omega, settings.sigma, settings.trials, (long long)settings.periods,
              settings.scheme.c_str(), result.grid.dt, (long long)result.grid.steps_per_period,
              (unsigned long long)settings.seed);
  std::printf("%s\n", orbits_line(problem).c_str());
  std::printf("start %s; escape: %s (capture check %s)\n", problem.from.c_str(), destinations_line(problem).c_str(),
              problem.capture_check.safe ? "safe" : "NOT safe");
  std::printf("escaped %d, censored %d, diverged %d%s\n", stats.escaped, stats.censored, stats.diverged,
              result.cancelled ? " (interrupted: running trials censored where they stopped)" : "");
  std::printf("median escape period %s\n", format_quantile(stats.median).c_str());
  std::printf("quartiles %s and %s\n", format_quantile(stats.lower_quartile).c_str(),
              format_quantile(stats.upper_quartile).c_str());
  std::printf("escape rate %s\n", format_rate(stats.rate).c_str());
  if (problem.to.size() > 1)
    for (const DestinationStatistics& d : run_destinations(problem, result, stats.rate.tail_start))
      std::printf("  to %s: %d escapes, share %s, rate %s\n", d.name.c_str(), d.escaped, format_share(d).c_str(),
                  format_rate(d.rate).c_str());
  std::printf("wrote %s and %s in %.1f s\n", csv_path.c_str(), json_path.c_str(), seconds);
  if (result.cancelled) std::printf("the checkpoint %s holds the run: --resume %s continues it\n", checkpoint.path().c_str(),
                                    checkpoint.path().c_str());
  return result.cancelled ? cli::interrupted_exit_code() : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::main_with_session(argc, argv, "escape_mc", [&](auto tag, Session& session, const cli::ModelFile& file) {
    return run<typename decltype(tag)::type>(argc, argv, session, file);
  });
}
