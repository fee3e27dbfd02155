#include "escapade/io/records.hpp"

#include "escapade/io/text.hpp"
#include "escapade/models/registry.hpp"
#include "escapade/version.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>

namespace escapade {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

namespace {
template <class Y>
nlohmann::json vector_json(const Y& y) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < int(y.size()); ++i) j.push_back(number(y[i]));
  return j;
}
}  // namespace

void write_csv(std::ostream& out, const Table& table, const std::vector<std::string>& comments) {
  for (const std::string& c : comments) out << "# " << c << '\n';
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << table.columns[c].name;
  out << '\n' << std::setprecision(17);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const Column& col = table.columns[c];
      if (c) out << ',';
      if (!col.strings.empty()) {
        out << col.strings[r];
      } else if (col.integer) {
        out << std::llround(col.numbers[r]);
      } else {
        out << col.numbers[r];
      }
    }
    out << '\n';
  }
}

// ---- models -------------------------------------------------------------------------------------

template <class S>
nlohmann::json to_json(const S& m) {
  nlohmann::json j = {{"kind", S::kind}};
  for (const Parameter<S>& p : S::parameters) j[p.name] = m.*p.member;
  return j;
}

namespace {
// The object holding the model in a record: "model" at the top, under "settings", or the record.
const nlohmann::json& model_object(const nlohmann::json& record) {
  if (record.is_object() && record.contains("model") && record["model"].is_object()) return record["model"];
  if (record.is_object() && record.contains("settings") && record["settings"].is_object() &&
      record["settings"].contains("model") && record["settings"]["model"].is_object())
    return record["settings"]["model"];
  return record;
}
}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(source + " is not JSON: " + quote_for_message(e.what(), 160));
  }
}

std::string model_kind(const nlohmann::json& record) {
  const nlohmann::json& m = model_object(record);
  if (m.is_object() && m.contains("kind")) {
    if (!m["kind"].is_string()) throw std::invalid_argument("the model's \"kind\" must be a string");
    return m["kind"].get<std::string>();
  }
  return Duffing::kind;
}

template <class S>
S model_from_json(const nlohmann::json& record, const std::string& source, S model) {
  const nlohmann::json& m = model_object(record);
  if (!m.is_object()) throw std::invalid_argument(source + ": a model is a JSON object of its parameters");
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (it.key() == "kind") {
      if (!it.value().is_string() || it.value().get<std::string>() != S::kind)
        throw std::invalid_argument(source + ": the model's kind is not " + S::kind);
      continue;
    }
    const Parameter<S>* p = find_parameter<S>(it.key());
    if (!p) {
      std::string known;
      for (const Parameter<S>& q : S::parameters) known += std::string(known.empty() ? "" : ", ") + q.name;
      throw std::invalid_argument(source + ": '" + quote_for_message(it.key()) + "' is not a parameter of " + S::kind + " (" +
                                  known + ")");
    }
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      throw std::invalid_argument(source + ": the model's " + quote_for_message(it.key()) + " must be a finite number");
    model.*(p->member) = it.value().get<double>();
  }
  return model;
}

// ---- orbits, problems, statistics ---------------------------------------------------------------

template <class S>
nlohmann::json to_json(const PeriodicOrbit<S>& o) {
  nlohmann::json mu = nlohmann::json::array();
  for (int i = 0; i < S::dim; ++i) mu.push_back({o.multipliers[i].real(), o.multipliers[i].imag()});
  nlohmann::json monodromy = nlohmann::json::array();
  for (int i = 0; i < S::dim; ++i) monodromy.push_back(vector_json(o.monodromy.row(i)));
  return {{"section_point", vector_json(o.y0)},
          {"monodromy", monodromy},
          {"stability", to_string(o.stability)},
          {"floquet_type", to_string(o.type)},
          {"floquet_multipliers", mu},
          {"first_harmonic_amplitude", o.amplitude},
          {"max_abs_x", o.max_abs_x},
          {"residual", o.residual}};
}

namespace {
nlohmann::json check_json(const CaptureCheck& c) {
  return {{"safe", c.safe}, {"samples", c.samples}, {"periods", c.periods}, {"worst_distance", number(c.worst_distance)}};
}
}  // namespace

template <class S>
nlohmann::json to_json(const EscapeProblem<S>& p) {
  return {{"start", to_string(p.start)},
          {"attractors", {{"high", to_json(p.attractors.high)}, {"low", to_json(p.attractors.low)}, {"saddle", to_json(p.attractors.saddle)}}},
          {"escape_criterion",
           {{"rule", "first phase-0 section point inside the destination's capture ball (Euclidean, full state)"},
            {"destination", to_string(p.start == StartAttractor::high ? StartAttractor::low : StartAttractor::high)},
            {"capture_center", vector_json(p.detector.destination.center)},
            {"capture_radius", p.detector.destination.radius},
            {"capture_check", check_json(p.capture_check)},
            {"divergence_bound", p.detector.divergence_bound}}}};
}

nlohmann::json to_json(const QuantileEstimate& q) {
  return {{"probability", q.probability}, {"reached", q.reached}, {"value", number(q.value)},
          {"lower", number(q.lower)}, {"upper", number(q.upper)}};
}

nlohmann::json to_json(const RateEstimate& r) {
  nlohmann::json j = {{"rate_per_period", number(r.rate)}, {"lower", number(r.lower)}, {"upper", number(r.upper)},
                      {"confidence", r.confidence}, {"tail_start", r.tail_start}, {"events", r.events},
                      {"exposure", r.exposure}};
  if (!(r.exposure > 0.0))
    j["undefined"] = "no trial at risk after period " + std::to_string(std::llround(r.tail_start));
  return j;
}

nlohmann::json to_json(const EscapeStatistics& s) {
  const SurvivalCurve& km = s.survival;
  const ResampledSurvival& rs = s.resampled;
  nlohmann::json resampled_std = nlohmann::json::array();
  for (double d : rs.std_dev) resampled_std.push_back(number(d));
  return {{"trials", s.trials},
          {"escaped", s.escaped},
          {"censored", s.censored},
          {"diverged", s.diverged},
          {"median_escape_period", to_json(s.median)},
          {"lower_quartile", to_json(s.lower_quartile)},
          {"upper_quartile", to_json(s.upper_quartile)},
          {"escape_rate", to_json(s.rate)},
          {"survival_kaplan_meier",
           {{"time", km.time}, {"survival", km.survival}, {"std_error", km.std_error}, {"at_risk", km.at_risk},
            {"events", km.events}}},
          {"survival_resampled",
           {{"time", rs.time}, {"mean", rs.mean}, {"std_dev", resampled_std}, {"bin_size", rs.bin_size},
            {"draws", rs.draws}}}};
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
          {"start", to_string(p.start)}};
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
EscapeStatistics run_statistics(const EscapeProblem<S>& p, const EnsembleSettings& s, const EnsembleRun& run,
                                double tail_start) {
  StatisticsSettings o;
  o.horizon = s.periods;
  o.tail_start = tail_start;
  o.slowest_multiplier = std::abs(p.start_orbit().multipliers[0]);
  o.seed = s.seed;
  return escape_statistics(run.trials, o);
}

template <class S>
nlohmann::json ensemble_summary(const EscapeProblem<S>& p, const EnsembleSettings& s, const EnsembleRun& run,
                                double tail_start, double wall_seconds) {
  const EscapeStatistics stats = run_statistics(p, s, run, tail_start);
  return {{"settings", run_settings(p, s, run.grid, stats.rate.tail_start)},
          {"problem", to_json(p)},
          {"statistics", to_json(stats)},
          {"interrupted", run.cancelled},
          {"wall_seconds", wall_seconds}};
}

template <class S>
Table trials_table(const std::vector<TrialResult>& trials) {
  Table t;
  t.columns.push_back({"trial", {}, {}, true});
  t.columns.push_back({"outcome", {}, {}, false});
  t.columns.push_back({"periods", {}, {}, true});
  for (const char* name : S::state_names) t.columns.push_back({name, {}, {}, false});
  for (const TrialResult& r : trials) {
    t.columns[0].numbers.push_back(r.trial);
    t.columns[1].strings.push_back(to_string(r.outcome));
    t.columns[2].numbers.push_back(double(r.periods));
    for (int i = 0; i < S::dim; ++i) t.columns[std::size_t(3 + i)].numbers.push_back(i < r.point.size() ? r.point[i] : 0.0);
  }
  return t;
}

namespace {
nlohmann::json point_json(const SectionPoint& p) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < p.size(); ++i) j.push_back(p[i]);
  return j;
}
SectionPoint point_from(const nlohmann::json& j) {
  if (j.size() > std::size_t(max_state_dim)) throw std::invalid_argument("a state with too many components");
  SectionPoint p(Eigen::Index(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) p[Eigen::Index(i)] = j[i].get<double>();
  return p;
}
}  // namespace

nlohmann::json checkpoint_json(const nlohmann::json& settings, const std::vector<TrialResult>& finished,
                               const std::vector<TrialStart>& pending) {
  nlohmann::json done = nlohmann::json::array(), rest = nlohmann::json::array();
  for (const TrialResult& r : finished) done.push_back({r.trial, to_string(r.outcome), r.periods, point_json(r.point)});
  for (const TrialStart& t : pending) rest.push_back({t.trial, t.periods, point_json(t.point)});
  return {{"checkpoint", "escape_mc"}, {"version", version}, {"settings", settings}, {"finished", done}, {"pending", rest}};
}

void check_checkpoint(const nlohmann::json& c, const std::string& command, const nlohmann::json& settings,
                      const std::string& source) {
  if (!c.is_object() || c.value("checkpoint", "") != command || !c.contains("settings"))
    throw std::invalid_argument(source + " is not an " + command + " checkpoint");
  if (c.value("version", "") != std::string(version))
    throw std::invalid_argument(source + " was written by escapade " + c.value("version", "?") + ", not " + version +
                                ": resume it with that version, or start again");
  const nlohmann::json& theirs = c["settings"];
  for (auto it = settings.begin(); it != settings.end(); ++it)
    if (!theirs.contains(it.key()) || theirs[it.key()] != it.value())
      throw std::invalid_argument(source + " was made with other settings: " + it.key() + " is " +
                                  (theirs.contains(it.key()) ? theirs[it.key()].dump() : "absent") + " there, " +
                                  it.value().dump() + " here");
}

void read_checkpoint(const nlohmann::json& c, const nlohmann::json& settings, const std::string& source,
                     std::vector<TrialResult>& finished, std::vector<TrialStart>& pending) {
  check_checkpoint(c, "escape_mc", settings, source);
  try {
    finished.clear();
    pending.clear();
    for (const auto& r : c.at("finished"))
      finished.push_back(TrialResult{r.at(0).get<std::uint32_t>(), outcome_named(r.at(1).get<std::string>()),
                                     r.at(2).get<std::int64_t>(), point_from(r.at(3))});
    for (const auto& t : c.at("pending"))
      pending.push_back(TrialStart{t.at(0).get<std::uint32_t>(), t.at(1).get<std::int64_t>(), point_from(t.at(2))});
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + " is a damaged checkpoint: " + e.what());
  }
}

// ---- frequency response -------------------------------------------------------------------------

namespace {
template <class S>
nlohmann::json special(const SpecialPoint<S>& p, const ContinuationSettings& s) {
  nlohmann::json j = to_json(p.orbit);
  j["name"] = p.name;
  j[s.parameter] = p.value;
  if (s.parameter == "Omega") j["f_hz"] = p.value * s.f_n;
  return j;
}
}  // namespace

template <class S>
nlohmann::json to_json(const FrequencyResponse<S>& r) {
  const ContinuationSettings& s = r.settings;
  nlohmann::json folds = nlohmann::json::array(), doublings = nlohmann::json::array();
  for (const SpecialPoint<S>& p : r.folds) folds.push_back(special(p, s));
  for (const SpecialPoint<S>& p : r.period_doublings) doublings.push_back(special(p, s));
  nlohmann::json j = {{"version", version},
                      {"model", to_json(r.model)},
                      {"method", "pseudo-arclength continuation of the phase-0 period map (RK4 with variational equations)"},
                      {"settings", {{"parameter", s.parameter}, {"lower", s.lower}, {"upper", s.upper},
                                    {"initial_step", s.initial_step}, {"min_step", s.min_step}, {"max_step", s.max_step},
                                    {"steps_per_period", s.steps_per_period}, {"tolerance", s.tolerance},
                                    {"special_tolerance", s.special_tolerance}, {"f_n", s.f_n}}},
                      {"points", r.points.size()},
                      {"complete", r.complete},
                      {"cut_off", r.cut_off},
                      {"covered", {r.covered[0], r.covered[1]}},
                      {"period_map_evaluations", r.period_map_evaluations},
                      {"folds", folds},
                      {"period_doublings", doublings}};
  if (r.folds.size() == 2) {
    const double lo = std::min(r.folds[0].value, r.folds[1].value), hi = std::max(r.folds[0].value, r.folds[1].value);
    j["bistable_range"] = {{s.parameter, {lo, hi}}};
    if (s.parameter == "Omega") j["bistable_range"]["f_hz"] = {lo * s.f_n, hi * s.f_n};
  }
  return j;
}

template <class S>
Table response_table(const FrequencyResponse<S>& r) {
  const bool omega = r.settings.parameter == "Omega";
  Table t;
  auto add = [&](const std::string& name) {
    t.columns.push_back({name, {}, {}, false});
    return t.columns.size() - 1;
  };
  const std::size_t value = add(r.settings.parameter), hz = omega ? add("f_hz") : 0;
  std::vector<std::size_t> point, mu_re, mu_im;
  for (const char* name : S::state_names) point.push_back(add(std::string(name) + "0"));
  const std::size_t amplitude = add("amplitude"), max_abs_x = add("max_abs_x");
  for (int i = 0; i < S::dim; ++i) {
    mu_re.push_back(add("mu" + std::to_string(i + 1) + "_re"));
    mu_im.push_back(add("mu" + std::to_string(i + 1) + "_im"));
  }
  const std::size_t stability = add("stability"), type = add("floquet_type"), branch = add("branch");
  for (const ResponsePoint<S>& p : r.points) {
    const PeriodicOrbit<S>& o = p.orbit;
    t.columns[value].numbers.push_back(p.value);
    if (omega) t.columns[hz].numbers.push_back(p.value * r.settings.f_n);
    for (int i = 0; i < S::dim; ++i) {
      t.columns[point[std::size_t(i)]].numbers.push_back(o.y0[i]);
      t.columns[mu_re[std::size_t(i)]].numbers.push_back(o.multipliers[i].real());
      t.columns[mu_im[std::size_t(i)]].numbers.push_back(o.multipliers[i].imag());
    }
    t.columns[amplitude].numbers.push_back(o.amplitude);
    t.columns[max_abs_x].numbers.push_back(o.max_abs_x);
    t.columns[stability].strings.push_back(to_string(o.stability));
    t.columns[type].strings.push_back(to_string(o.type));
    t.columns[branch].strings.push_back(p.branch);
  }
  return t;
}

// ---- basins -------------------------------------------------------------------------------------

template <class S>
nlohmann::json to_json(const BasinResult<S>& r, const std::vector<PeriodicOrbit<S>>& orbits) {
  const BasinSettings& s = r.settings;
  nlohmann::json attractors = nlohmann::json::array(), legend = nlohmann::json::array(), fractions, counts;
  for (std::size_t a = 0; a < r.attractors.size(); ++a) {
    const BasinAttractor<S>& b = r.attractors[a];
    attractors.push_back({{"label", a},
                          {"name", b.name},
                          {"phase0_point", vector_json(b.phase0_point)},
                          {"section_point", vector_json(b.section_point)},
                          {"capture_radius", b.capture_radius},
                          {"capture_check", check_json(b.capture_check)}});
    legend.push_back(b.name);
  }
  legend.push_back("diverged");
  legend.push_back("undetermined");
  for (std::size_t l = 0; l < r.fractions.size() && l < legend.size(); ++l) {
    fractions[legend[l].get<std::string>()] = r.fractions[l];
    counts[legend[l].get<std::string>()] = r.counts[l];
  }
  nlohmann::json all = nlohmann::json::array();
  for (const PeriodicOrbit<S>& o : orbits) all.push_back(to_json(o));
  auto axis = [](double lo, double hi, int n) {
    return nlohmann::json{{"min", lo}, {"max", hi}, {"n", n}, {"step", (hi - lo) / (n - 1)}};
  };
  return {{"version", version},
          {"model", to_json(r.model)},
          {"settings",
           {{"x_min", s.x_min}, {"x_max", s.x_max}, {"v_min", s.v_min}, {"v_max", s.v_max}, {"nx", s.nx}, {"nv", s.nv},
            {"phase", s.phase}, {"section_phase", r.section_phase}, {"section_time", r.section_phase / r.model.Omega},
            {"max_periods", s.max_periods}, {"steps_per_period", s.steps_per_period},
            {"divergence_bound", s.divergence_bound}, {"threads", s.threads}, {"threads_used", r.threads},
            {"slice", std::string("(") + S::state_names[0] + ", " + S::state_names[S::dof] + "), every other component 0"},
            {"integrator", "classical RK4, fixed step, forcing tabulated per stage"}}},
          {"labels", {{"dtype", "uint8"}, {"shape", {s.nv, s.nx}}, {"layout", "C order: row i is v[i], column j is x[j]"}}},
          {"axes", {{"x", axis(s.x_min, s.x_max, s.nx)}, {"v", axis(s.v_min, s.v_max, s.nv)},
                    {"formula", "x[j] = ((nx-1-j) x_min + j x_max) / (nx-1), likewise v[i]"}}},
          {"attractors", attractors},
          {"period_one_orbits", all},
          {"legend", legend},
          {"fractions", fractions},
          {"counts", counts},
          {"undetermined", r.undetermined()},
          {"interrupted", r.cancelled},
          {"seconds", r.seconds}};
}

// ---- quasipotential -----------------------------------------------------------------------------

nlohmann::json to_json(const QuasipotentialSettings& s) {
  const ActionPlotSettings& a = s.action_plot;
  const MinimumActionSettings& d = s.minimum_action;
  return {{"convention", "dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt, rate ~ C exp(-U / sigma^2)"},
          {"shooting", {{"run", s.shooting}, {"scheme", "RK4 on Hamilton's equations"}, {"steps_per_period", a.steps_per_period},
                        {"launch_level", a.launch_level}, {"angles", a.angles}, {"phases", a.phases},
                        {"phase_range", a.phase_range},
                        {"refine_seeds", a.refine_seeds}, {"refine_evaluations", a.refine_evaluations},
                        {"max_periods", a.max_periods}, {"bisections", a.bisections}}},
          {"direct", {{"run", s.direct}, {"scheme", "central differences in x, damped Newton, Richardson in h"},
                      {"coarse_steps_per_period", d.coarse_steps_per_period}, {"steps_per_period", d.steps_per_period},
                      {"initial_periods", d.initial_periods}, {"max_periods", d.max_periods},
                      {"horizon_tolerance", d.horizon_tolerance}}}};
}

template <class S>
nlohmann::json to_json(const Quasipotential<S>& q) {
  nlohmann::json j = {{"direction", to_string(q.direction)},
                      {"Omega", q.model.Omega},
                      {"barrier", q.barrier()},
                      {"start", to_json(q.start)},
                      {"destination", to_json(q.destination)},
                      {"saddle", to_json(q.saddle)}};
  if (q.has_shooting) {
    const ActionPlotResult& r = q.shooting;
    j["shooting"] = {{"barrier", r.barrier}, {"launch_angle", r.launch_angle}, {"launch_phase", r.launch_phase},
                     {"scan_barrier", r.scan_barrier}, {"evaluations", r.evaluations}, {"seconds", r.seconds},
                     {"crossing_time", r.path.crossing_time},
                     {"crossing_point", {r.path.crossing_point[0], r.path.crossing_point[1]}}};
  }
  if (q.has_direct) {
    const MinimumActionResult& r = q.direct;
    j["direct"] = {{"barrier", r.barrier}, {"action_fine", r.action_fine}, {"action_half_step", r.action_half_step},
                   {"start_phase", r.start_phase}, {"horizon_periods", r.horizon_periods}, {"horizons", r.horizons},
                   {"actions", r.actions}, {"converged", r.converged}, {"newton_iterations", r.newton_iterations},
                   {"phase_evaluations", r.phase_evaluations}, {"seconds", r.seconds}};
  }
  if (q.has_shooting && q.has_direct)
    j["relative_difference"] = std::fabs(q.shooting.barrier - q.direct.barrier) / q.direct.barrier;
  return j;
}

nlohmann::json to_json(const BarrierFit& f) {
  return {{"barrier", f.barrier}, {"lower", f.lower}, {"upper", f.upper}, {"standard_error", f.standard_error},
          {"confidence", f.confidence}, {"log_prefactor", f.log_prefactor}, {"chi_square", f.chi_square},
          {"dof", f.dof}, {"sigma_window", {f.sigma_min, f.sigma_max}},
          {"fit", "weighted least squares of log lambda = log C - U / sigma^2, se(log lambda) = 1 / sqrt(events)"}};
}

Table path_table(const EscapePath& path) {
  Table t;
  t.columns = {{"t", path.t, {}, false}, {"x", path.x, {}, false}, {"v", path.v, {}, false},
               {"u", path.u, {}, false}, {"action", path.action, {}, false}};
  return t;
}

nlohmann::json to_json(const FitResult& f) {
  nlohmann::json values, errors;
  for (std::size_t k = 0; k < f.names.size(); ++k) {
    values[f.names[k]] = f.values[k];
    errors[f.names[k]] = number(f.std_errors[k]);
  }
  return {{"step", f.step},     {"algorithm", f.algorithm}, {"values", values}, {"std_errors", errors},
          {"cost", f.cost},     {"rms", f.rms},             {"evaluations", f.evaluations},
          {"stop_reason", f.stop_reason}, {"model", to_json(f.model)}};
}

#define ESCAPADE_INSTANTIATE(M)                                                                                 \
  template nlohmann::json to_json<M>(const M&);                                                                \
  template M model_from_json<M>(const nlohmann::json&, const std::string&, M);                                  \
  template nlohmann::json to_json<M>(const PeriodicOrbit<M>&);                                                 \
  template nlohmann::json to_json<M>(const EscapeProblem<M>&);                                                 \
  template nlohmann::json noise_settings<M>(const EscapeProblem<M>&, const EnsembleSettings&, const StepGrid&);      \
  template nlohmann::json run_settings<M>(const EscapeProblem<M>&, const EnsembleSettings&, const StepGrid&, double); \
  template EscapeStatistics run_statistics<M>(const EscapeProblem<M>&, const EnsembleSettings&, const EnsembleRun&,   \
                                              double);                                                        \
  template nlohmann::json ensemble_summary<M>(const EscapeProblem<M>&, const EnsembleSettings&, const EnsembleRun&,   \
                                              double, double);                                                \
  template Table trials_table<M>(const std::vector<TrialResult>&);                                             \
  template nlohmann::json to_json<M>(const FrequencyResponse<M>&);                                             \
  template Table response_table<M>(const FrequencyResponse<M>&);                                               \
  template nlohmann::json to_json<M>(const BasinResult<M>&, const std::vector<PeriodicOrbit<M>>&);             \
  template nlohmann::json to_json<M>(const Quasipotential<M>&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
