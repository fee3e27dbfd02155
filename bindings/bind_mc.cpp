// The Monte Carlo: run_ensemble (escape_mc's summary with its per-trial table), replay_trial, the
// attractors and capture ball, the statistics of given trials, and the noise itself.
#include "bind.hpp"

#include "escapade/core/rng/normal_stream.hpp"
#include "escapade/mc/record.hpp"
#include "escapade/statistics/record.hpp"
#include "escapade/mc/ensemble.hpp"

#include <pybind11/stl.h>

#include <chrono>
#include <string>

namespace escapade::bindings {

namespace {

EnsembleSettings settings(double sigma, std::uint32_t trials, std::int64_t periods, double dt, std::int64_t steps,
                          const std::string& scheme, std::uint64_t seed, int threads, std::uint32_t first_trial) {
  EnsembleSettings s;
  s.steps_per_period = steps;
  s.sigma = sigma;
  s.trials = trials;
  s.periods = periods;
  s.dt = dt;
  s.scheme = scheme;
  s.seed = seed;
  s.threads = threads;
  s.first_trial = first_trial;
  return s;
}

EscapeSettings escape_settings(const std::string& start, const std::vector<std::string>& to, double capture_radius,
                               double divergence_bound) {
  return EscapeSettings{start, to, capture_radius, divergence_bound};
}

template <class S>
py::dict ensemble_dict(const EscapeProblem<S>& problem, const EnsembleSettings& s, const EnsembleRun& run, double tail,
                       double seconds) {
  py::dict d = to_python(ensemble_summary(problem, s, run, tail, seconds));
  d["trials"] = to_python(trials_table(problem, run.trials));
  return d;
}

template <class S>
py::dict ensemble(const S& model, double sigma, std::uint32_t trials, std::int64_t periods, double dt,
                  std::int64_t steps_per_period, const std::string& scheme, std::uint64_t seed, int threads, const std::string& start,
                  const std::vector<std::string>& to, double capture_radius, double divergence_bound, std::uint32_t first_trial, double tail_start,
                  const py::object& progress) {
  const EnsembleSettings s = settings(sigma, trials, periods, dt, steps_per_period, scheme, seed, threads, first_trial);
  validate(s, model);
  const EscapeSettings x = escape_settings(start, to, capture_radius, divergence_bound);
  EscapeProblem<S> problem;
  EnsembleRun run;
  Progress p;
  p.total = std::int64_t(trials) * periods;  // known now, so the bar has its length from the start
  // wall_seconds is the run's, after the set-up, as escape_mc reports it.
  std::chrono::steady_clock::time_point t0;
  double wall = 0.0;
  auto seconds = [&] { return wall > 0.0 ? wall : std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  try {
    watched(
        [&] {
          problem = make_escape_problem(model, x);
          t0 = std::chrono::steady_clock::now();
          if (!p.cancelled()) run = run_ensemble(problem, s, &p);  // the set-up (about a second) does not poll
          wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          return 0;
        },
        p, progress);
  } catch (py::error_already_set& e) {
    // Ctrl-C: the trials done so far travel with the KeyboardInterrupt, as the command keeps them.
    if (e.matches(PyExc_KeyboardInterrupt) && !run.trials.empty())
      e.value().attr("result") = ensemble_dict(problem, s, run, tail_start, seconds());
    throw;
  }
  return ensemble_dict(problem, s, run, tail_start, seconds());
}

template <class S>
py::dict replay(const S& model, double sigma, std::uint32_t trial, std::int64_t periods, double dt,
                std::int64_t steps_per_period, const std::string& scheme, std::uint64_t seed, const std::string& start,
                const std::vector<std::string>& to, double capture_radius, double divergence_bound) {
  const EnsembleSettings s = settings(sigma, 1, periods, dt, steps_per_period, scheme, seed, 1, trial);
  validate(s, model);
  const EscapeSettings x = escape_settings(start, to, capture_radius, divergence_bound);
  const TrialReplay<S> r = watched([&] { return replay_trial(make_escape_problem(model, x), s, trial); });
  return to_python(to_json(r));
}

template <class S>
void bind_for(py::module_& m) {
  const EnsembleSettings e{};
  const EscapeSettings x{};
  const StatisticsSettings st{};
  m.def("run_ensemble", &ensemble<S>, py::arg("model"), py::arg("sigma"), py::kw_only(), py::arg("trials") = e.trials,
        py::arg("periods") = e.periods, py::arg("dt") = e.dt, py::arg("steps_per_period") = e.steps_per_period,
        py::arg("scheme") = e.scheme, py::arg("seed") = e.seed, py::arg("threads") = e.threads,
        py::arg("start") = x.from, py::arg("to") = x.to, py::arg("capture_radius") = x.capture_radius,
        py::arg("divergence_bound") = x.divergence_bound, py::arg("first_trial") = e.first_trial,
        py::arg("tail_start") = st.tail_start, py::arg("progress") = py::none(),
        "Monte Carlo escape trials: escape_mc's summary and its per-trial table under 'trials'. Releases the\n"
        "GIL; progress(done, total) is called in trial-periods a few times a second; Ctrl-C stops the run and\n"
        "raises KeyboardInterrupt carrying the partial result as its .result.\n\n"
        "Keys: settings {version, model, period, sigma, scheme, dt_requested, dt_eff, steps_per_period,\n"
        "periods, trials, first_trial, seed, rng, start, to, tail_start}, problem {start, to, attractors\n"
        "{<orbit name>: orbit}, landscape, escape_criterion {rule, destination, capture_center,\n"
        "capture_radius, capture_check, destinations [{name, capture_center, capture_radius,\n"
        "capture_check}], divergence_bound}}, statistics {trials, escaped, censored, diverged, median_escape_period,\n"
        "lower_quartile, upper_quartile (each {probability, reached, value, lower, upper}), escape_rate\n"
        "{rate_per_period, lower, upper, confidence, tail_start, events, exposure[, undefined]},\n"
        "survival_kaplan_meier {time, survival, std_error, at_risk, events}, survival_resampled {time, mean,\n"
        "std_dev, bin_size, draws}}, destinations [{name, escaped, share, share_lower, share_upper,\n"
        "escape_rate, cumulative_incidence {time, incidence}}], interrupted, wall_seconds; and trials\n"
        "{trial, outcome, periods, destination, <state names>} (escape_mc's CSV). start and to name\n"
        "attractors of the landscape (to: default every other stable orbit).");
  m.def("replay_trial", &replay<S>, py::arg("model"), py::arg("sigma"), py::arg("trial"), py::kw_only(),
        py::arg("periods") = e.periods, py::arg("dt") = e.dt, py::arg("steps_per_period") = e.steps_per_period,
        py::arg("scheme") = e.scheme, py::arg("seed") = e.seed, py::arg("start") = x.from, py::arg("to") = x.to,
        py::arg("capture_radius") = x.capture_radius, py::arg("divergence_bound") = x.divergence_bound,
        "One trial alone, bit for bit as in run_ensemble, with its section point after every period:\n"
        "{trial, outcome, periods, section_points (periods x dim), state_names}.");
  m.def(
      "attractors",
      [](const S& model, const std::string& start, const std::vector<std::string>& to, double capture_radius,
         double divergence_bound) {
        const EscapeSettings x = escape_settings(start, to, capture_radius, divergence_bound);
        return to_python(to_json(watched([&] { return make_escape_problem(model, x); })));
      },
      py::arg("model"), py::kw_only(), py::arg("start") = x.from, py::arg("to") = x.to,
      py::arg("capture_radius") = x.capture_radius, py::arg("divergence_bound") = x.divergence_bound,
      "The escape problem: every orbit at Omega by name, the start attractor, the destinations and their\n"
      "capture balls: escape_mc's 'problem' {start, to, attractors {<name>: orbit}, landscape,\n"
      "escape_criterion}; ValueError when start or a destination names no stable orbit.");
}

}  // namespace

void bind_mc(py::module_& m) {
  const EnsembleSettings e{};
  py::dict d = defaults(m, "ensemble");
  d["sigma"] = e.sigma;
  d["steps_per_period"] = e.steps_per_period;
  d["dt"] = e.dt;
  d["scheme"] = e.scheme;
  d["periods"] = e.periods;
  d["trials"] = e.trials;
  d["first_trial"] = e.first_trial;
  d["seed"] = e.seed;
  d["threads"] = e.threads;
  const EscapeSettings x{};
  d = defaults(m, "escape");
  d["start"] = x.from;
  d["to"] = x.to;
  d["capture_radius"] = x.capture_radius;
  d["divergence_bound"] = x.divergence_bound;
  const StatisticsSettings st{};
  d = defaults(m, "statistics");
  d["horizon"] = st.horizon;
  d["tail_start"] = st.tail_start;
  d["slowest_multiplier"] = st.slowest_multiplier;
  d["confidence"] = st.confidence;
  d["bin_size"] = st.bin_size;
  d["draws"] = st.draws;
  d["seed"] = st.seed;

  for_models([&](auto tag) { bind_for<typename decltype(tag)::type>(m); });

  m.def(
      "escape_statistics",
      [](const std::vector<std::string>& outcome, const std::vector<std::int64_t>& periods, double tail_start,
         double slowest_multiplier, std::int64_t horizon, double confidence, int bin_size, int draws, std::uint64_t seed) {
        if (outcome.size() != periods.size()) throw std::invalid_argument("outcome and periods must have the same length");
        std::vector<TrialResult> t(outcome.size());
        std::int64_t longest = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
          if (periods[i] < 0) throw std::invalid_argument("periods must be >= 0");
          t[i] = TrialResult{std::uint32_t(i), outcome_named(outcome[i]), periods[i], {}};
          longest = std::max(longest, periods[i]);
        }
        StatisticsSettings o;
        o.horizon = horizon > 0 ? horizon : longest;
        o.tail_start = tail_start;
        o.slowest_multiplier = slowest_multiplier;
        o.confidence = confidence;
        o.bin_size = bin_size;
        o.draws = draws;
        o.seed = seed;
        return to_python(to_json(escape_statistics(t, o)));
      },
      py::arg("outcome"), py::arg("periods"), py::kw_only(), py::arg("tail_start") = st.tail_start,
      py::arg("slowest_multiplier") = st.slowest_multiplier, py::arg("horizon") = st.horizon,
      py::arg("confidence") = st.confidence, py::arg("bin_size") = st.bin_size, py::arg("draws") = st.draws,
      py::arg("seed") = st.seed,
      "escape_mc's statistics of trials given as outcomes ('escaped', 'censored', 'diverged') and periods:\n"
      "counts, median and quartiles (Brookmeyer-Crowley intervals), the escape rate from the exponential\n"
      "tail after tail_start (< 0: three relaxation times of slowest_multiplier; Poisson interval), the\n"
      "Kaplan-Meier survival and the paper's resampled P_H(t) over [0, horizon] (0: the longest trial).");

  m.def(
      "normals",
      [](std::uint64_t seed, std::uint32_t trial, std::uint64_t steps_per_period, std::uint64_t first_step,
         std::size_t count) {
        if (steps_per_period == 0) throw std::invalid_argument("steps_per_period must be positive");
        py::array_t<double> out(count);
        normals_for_trial(seed, trial, Stream::sde, steps_per_period, first_step, count, out.mutable_data());
        return out;
      },
      py::arg("seed"), py::arg("trial"), py::arg("steps_per_period"), py::arg("first_step"), py::arg("count"),
      "The standard normals that trial `trial` draws at its draws first_step .. first_step+count-1, on a grid\n"
      "of steps_per_period draws per forcing period (steps times the scheme's normals per step).");
}

}  // namespace escapade::bindings
