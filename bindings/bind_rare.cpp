// Rare events: rare_event_rate, escape_rate's summary (adaptive multilevel splitting on the
// section-to-section chain) for every shipped model.
#include "bind.hpp"

#include "escapade/rare/record.hpp"
#include "escapade/rare/rare_event.hpp"

#include <pybind11/stl.h>

#include <string>

namespace escapade::bindings {

namespace {

template <class S>
py::dict rare(const S& model, double sigma, const std::string& score, int replicas, int kill, int runs, double dt,
              std::int64_t steps_per_period, const std::string& scheme, std::uint64_t seed, int threads, const std::string& start,
              const std::vector<std::string>& to, double start_level, std::int64_t burn_in, std::uint32_t first_run, std::int64_t max_iterations,
              std::int64_t max_periods, double capture_radius, double divergence_bound, const py::object& progress) {
  RareEventSettings s;
  s.sigma = sigma;
  s.score = score;
  s.dt = dt;
  s.steps_per_period = steps_per_period;
  s.scheme = scheme;
  s.start_level = start_level;
  s.burn_in = burn_in;
  s.ams.replicas = replicas;
  s.ams.kill = kill;
  s.ams.runs = runs;
  s.ams.seed = seed;
  s.ams.threads = threads;
  s.ams.first_run = first_run;
  s.ams.max_iterations = max_iterations;
  s.ams.max_steps = max_periods;
  validate(s, model);
  const EscapeSettings x{start, to, capture_radius, divergence_bound};
  Progress p;
  EscapeProblem<S> problem;
  RareEventResult<S> result;
  try {
    watched(
        [&] {
          problem = make_escape_problem(model, x);
          if (!p.cancelled()) result = rare_event_rate(problem, s, &p);
          return 0;
        },
        p, progress);
  } catch (py::error_already_set& e) {
    // Ctrl-C: the finished runs travel with the KeyboardInterrupt as its .result.
    if (e.matches(PyExc_KeyboardInterrupt) && !result.ams.runs.empty())
      e.value().attr("result") = to_python(rare_event_summary(problem, s, result));
    throw;
  }
  return to_python(rare_event_summary(problem, s, result));
}

template <class S>
void bind_for(py::module_& m) {
  const RareEventSettings r{};
  const EscapeSettings x{};
  m.def("rare_event_rate", &rare<S>, py::arg("model"), py::arg("sigma"), py::kw_only(), py::arg("score") = r.score,
        py::arg("replicas") = r.ams.replicas, py::arg("kill") = r.ams.kill, py::arg("runs") = r.ams.runs,
        py::arg("dt") = r.dt, py::arg("steps_per_period") = r.steps_per_period, py::arg("scheme") = r.scheme,
        py::arg("seed") = r.ams.seed, py::arg("threads") = r.ams.threads, py::arg("start") = x.from,
        py::arg("to") = x.to, py::arg("start_level") = r.start_level, py::arg("burn_in") = r.burn_in, py::arg("first_run") = r.ams.first_run,
        py::arg("max_iterations") = r.ams.max_iterations, py::arg("max_periods") = r.ams.max_steps,
        py::arg("capture_radius") = x.capture_radius, py::arg("divergence_bound") = x.divergence_bound,
        py::arg("progress") = py::none(),
        "Escape rate by adaptive multilevel splitting: escape_rate's summary. Releases the GIL; progress(done,\n"
        "total) counts runs; Ctrl-C raises KeyboardInterrupt carrying the finished runs' summary as its .result.\n\n"
        "Keys: settings {version, method, model, period, sigma, scheme, dt_requested,\n"
        "steps_per_period_requested, dt_eff, steps_per_period, seed, rng, start, score, start_level, replicas,\n"
        "kill, runs, first_run, burn_in, max_iterations, max_steps}, problem, start_set {rule, covariance,\n"
        "covariance_source, saddle_quasipotential}, rate {rate_per_period, value, standard_error, lower, upper,\n"
        "confidence, runs}, probability, excursion_rate (each {value, standard_error, lower, upper, confidence,\n"
        "runs}), iterations, trajectories, steps, steps_integrated, runs (the finished ones, one record each),\n"
        "interrupted, wall_seconds.");
}

}  // namespace

void bind_rare(py::module_& m) {
  const RareEventSettings r{};
  py::dict d = defaults(m, "rare_event");
  d["sigma"] = r.sigma;
  d["steps_per_period"] = r.steps_per_period;
  d["dt"] = r.dt;
  d["scheme"] = r.scheme;
  d["score"] = r.score;
  d["start_level"] = r.start_level;
  d["burn_in"] = r.burn_in;
  d["replicas"] = r.ams.replicas;
  d["kill"] = r.ams.kill;
  d["runs"] = r.ams.runs;
  d["seed"] = r.ams.seed;
  d["first_run"] = r.ams.first_run;
  d["max_iterations"] = r.ams.max_iterations;
  d["max_periods"] = r.ams.max_steps;  // the splitting's steps are periods (the section map)
  d["threads"] = r.ams.threads;
  for_models([&](auto tag) { bind_for<typename decltype(tag)::type>(m); });
}

}  // namespace escapade::bindings
