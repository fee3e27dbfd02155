#include "escapade/mc/record.hpp"

#include "escapade/io/json.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/models/registry.hpp"
#include "escapade/orbit/record.hpp"
#include "escapade/statistics/record.hpp"
#include "escapade/version.hpp"

#include <stdexcept>
#include <string>

namespace escapade {

template <class S>
nlohmann::json to_json(const EscapeProblem<S>& p) {
  nlohmann::json orbits = nlohmann::json::object();
  for (const LandscapeOrbit<S>& o : p.landscape.orbits) orbits[o.name] = to_json(o.orbit);
  nlohmann::json destinations = nlohmann::json::array();
  for (std::size_t i = 0; i < p.to.size(); ++i)
  {
    const CaptureBall<S>& ball = p.detector.destinations[i];
    nlohmann::json d = {{"name", p.to[i]},
                        {"capture_center", vector_json(ball.center)},
                        {"capture_radius", ball.radius},
                        {"capture_check", to_json(p.capture_checks[i])}};
    if (ball.per_plane()) {  // a disc in every (q_i, q_i') plane, by the displacement's name
      nlohmann::json radii = nlohmann::json::object();
      for (int q = 0; q < S::dof; ++q) radii[state_name(p.landscape.model, q)] = ball.radii[std::size_t(q)];
      d["capture_radii"] = radii;
    }
    destinations.push_back(d);
  }
  return {{"start", p.from},
          {"to", p.to},
          {"attractors", orbits},
          {"landscape", to_json(p.landscape)},
          {"escape_criterion",
           {{"rule", S::dof == 1 ? "first phase-0 section point inside a destination's capture ball (Euclidean, full state)"
                             : "first phase-0 section point inside a destination's capture set (every (q_i, q_i') "
                               "plane within its capture_radii of the destination's section point)"},
            {"destination", p.to.front()},
            {"capture_center", vector_json(p.detector.destinations.front().center)},
            {"capture_radius", p.detector.destinations.front().radius},
            {"capture_check", to_json(p.capture_check)},
            {"destinations", destinations},
            {"divergence_bound", p.detector.divergence_bound}}}};
}

template <class S>
nlohmann::json noise_settings(const EscapeProblem<S>& p, const EnsembleSettings& s, const StepGrid& grid) {
  return {{"version", version},
          {"model", to_json(p.model)},
          {"period", period(p.model)},
          {"sigma", s.sigma},
          {"scheme", s.scheme},
          {"dt_requested", s.dt},
          {"steps_per_period_requested", s.steps_per_period},
          {"dt_eff", grid.dt},
          {"steps_per_period", grid.steps_per_period},
          {"seed", s.seed},
          {"start", p.from},
          {"to", p.to}};
}

template <class S>
nlohmann::json run_settings(const EscapeProblem<S>& p, const EnsembleSettings& s, const StepGrid& grid, double tail_start) {
  nlohmann::json j = noise_settings(p, s, grid);
  j["periods"] = s.periods;
  j["trials"] = s.trials;
  j["first_trial"] = s.first_trial;
  j["rng"] = "philox4x32-10, key (trial, seed lo), counter (draw in period / 4, period, seed hi, stream 0), box-muller";
  j["tail_start"] = tail_start;
  return j;
}

template <class S>
nlohmann::json ensemble_summary(const EscapeProblem<S>& p, const EnsembleSettings& s, const EnsembleRun& run,
                                double tail_start, double wall_seconds) {
  const EscapeStatistics stats = run_statistics(p, s, run, tail_start);
  nlohmann::json destinations = nlohmann::json::array();
  for (const DestinationStatistics& d : run_destinations(p, run, stats.rate.tail_start)) destinations.push_back(to_json(d));
  return {{"settings", run_settings(p, s, run.grid, stats.rate.tail_start)},
          {"problem", to_json(p)},
          {"statistics", to_json(stats)},
          {"destinations", destinations},
          {"interrupted", run.cancelled},
          {"wall_seconds", wall_seconds}};
}

template <class S>
Table trials_table(const EscapeProblem<S>& p, const std::vector<TrialResult>& trials) {
  Table t;
  t.columns.push_back({"trial", {}, {}, true});
  t.columns.push_back({"outcome", {}, {}, false});
  t.columns.push_back({"periods", {}, {}, true});
  t.columns.push_back({"destination", {}, {}, false});
  for (const std::string& name : state_names(p.landscape.model)) t.columns.push_back({name, {}, {}, false});
  for (const TrialResult& r : trials) {
    t.columns[0].numbers.push_back(r.trial);
    t.columns[1].strings.push_back(to_string(r.outcome));
    t.columns[2].numbers.push_back(double(r.periods));
    t.columns[3].strings.push_back(r.outcome == Outcome::escaped ? p.destination_of(r.point) : "");
    for (int i = 0; i < S::dim; ++i) t.columns[std::size_t(4 + i)].numbers.push_back(i < r.point.size() ? r.point[i] : 0.0);
  }
  return t;
}

void pack(const TrialResult& r, double* out) {
  out[0] = double(int(r.outcome));
  out[1] = double(r.periods);
  out[2] = double(r.point.size());
  for (int k = 0; k < max_state_dim; ++k) out[3 + k] = k < r.point.size() ? r.point[k] : 0.0;
}

TrialResult unpack_trial(std::uint32_t trial, const double* v) {
  const int size = int(v[2]);
  if (!(v[0] >= 0.0 && v[0] <= 2.0) || !(size >= 0 && size <= max_state_dim))
    throw std::invalid_argument("a packed trial with an unknown outcome or state size");
  TrialResult r{trial, Outcome(int(v[0])), std::int64_t(v[1]), SectionPoint(size)};
  for (int d = 0; d < size; ++d) r.point[d] = v[3 + d];
  return r;
}

template <class S>
nlohmann::json to_json(const TrialReplay<S>& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const typename S::State& y : r.section_points) points.push_back(vector_json(y));
  return {{"trial", r.result.trial},
          {"outcome", to_string(r.result.outcome)},
          {"periods", r.result.periods},
          {"state_names", r.state_names},
          {"section_points", points}};
}

#define ESCAPADE_INSTANTIATE(M)                                                                                      \
  template nlohmann::json to_json<M>(const EscapeProblem<M>&);                                                       \
  template nlohmann::json noise_settings<M>(const EscapeProblem<M>&, const EnsembleSettings&, const StepGrid&);       \
  template nlohmann::json run_settings<M>(const EscapeProblem<M>&, const EnsembleSettings&, const StepGrid&, double); \
  template nlohmann::json ensemble_summary<M>(const EscapeProblem<M>&, const EnsembleSettings&, const EnsembleRun&,   \
                                              double, double);                                                       \
  template Table trials_table<M>(const EscapeProblem<M>&, const std::vector<TrialResult>&);                                                   \
  template nlohmann::json to_json<M>(const TrialReplay<M>&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
