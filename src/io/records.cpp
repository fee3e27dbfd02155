#include "escapade/io/records.hpp"

#include "escapade/version.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

namespace escapade {

namespace {
// JSON has no inf or NaN: an unbounded or undefined number is null.
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
nlohmann::json state(const State& y) { return {y[0], y[1]}; }
}  // namespace

nlohmann::json to_json(const Duffing& m) {
  return {{"eta", m.eta}, {"alpha", m.alpha}, {"beta", m.beta}, {"F", m.F}, {"Omega", m.Omega}, {"period", m.period()}};
}

nlohmann::json to_json(const PeriodicOrbit& o) {
  nlohmann::json mu = nlohmann::json::array();
  for (int i = 0; i < 2; ++i) mu.push_back({o.multipliers[i].real(), o.multipliers[i].imag()});
  return {{"section_point", state(o.y0)},
          {"stability", to_string(o.stability)},
          {"floquet_type", to_string(o.type)},
          {"floquet_multipliers", mu},
          {"first_harmonic_amplitude", o.amplitude},
          {"max_abs_x", o.max_abs_x},
          {"residual", o.residual}};
}

nlohmann::json to_json(const EscapeProblem& p) {
  return {{"start", to_string(p.start)},
          {"attractors", {{"high", to_json(p.attractors.high)}, {"low", to_json(p.attractors.low)}, {"saddle", to_json(p.attractors.saddle)}}},
          {"escape_criterion",
           {{"rule", "first phase-0 section point inside the destination's capture ball"},
            {"destination", to_string(p.start == StartAttractor::high ? StartAttractor::low : StartAttractor::high)},
            {"capture_center", state(p.detector.destination.center)},
            {"capture_radius", p.detector.destination.radius},
            {"capture_check", {{"safe", p.capture_check.safe}, {"samples", p.capture_check.samples},
                               {"periods", p.capture_check.periods}, {"worst_distance", number(p.capture_check.worst_distance)}}},
            {"divergence_bound", p.detector.divergence_bound}}}};
}

nlohmann::json to_json(const QuantileEstimate& q) {
  return {{"probability", q.probability}, {"reached", q.reached}, {"value", number(q.value)},
          {"lower", number(q.lower)}, {"upper", number(q.upper)}};
}

nlohmann::json to_json(const RateEstimate& r) {
  return {{"rate_per_period", number(r.rate)}, {"lower", number(r.lower)}, {"upper", number(r.upper)},
          {"confidence", r.confidence}, {"tail_start", r.tail_start}, {"events", r.events}, {"exposure", r.exposure}};
}

nlohmann::json to_json(const EscapeStatistics& s) {
  return {{"trials", s.trials}, {"escaped", s.escaped}, {"censored", s.censored}, {"diverged", s.diverged},
          {"median_escape_period", to_json(s.median)}, {"lower_quartile", to_json(s.lower_quartile)},
          {"upper_quartile", to_json(s.upper_quartile)}, {"escape_rate", to_json(s.rate)}};
}

nlohmann::json run_settings(const EscapeProblem& p, const EnsembleSettings& s, const StepGrid& grid) {
  return {{"version", version},
          {"model", to_json(p.model)},
          {"sigma", s.sigma},
          {"scheme", EulerMaruyama<Duffing>::name},
          {"dt_requested", s.dt},
          {"dt_eff", grid.dt},
          {"steps_per_period", grid.steps_per_period},
          {"periods", s.periods},
          {"trials", s.trials},
          {"first_trial", s.first_trial},
          {"seed", s.seed},
          {"rng", "philox4x32-10, key (trial, seed lo), counter (step in period / 4, period, seed hi, stream 0), box-muller"},
          {"start", to_string(p.start)}};
}

namespace {
nlohmann::json special(const SpecialPoint& p, double f_n) {
  nlohmann::json j = to_json(p.orbit);
  j["name"] = p.name;
  j["Omega"] = p.omega;
  j["f_hz"] = p.omega * f_n;
  return j;
}
}  // namespace

nlohmann::json to_json(const FrequencyResponse& r) {
  const ContinuationSettings& s = r.settings;
  nlohmann::json folds = nlohmann::json::array(), doublings = nlohmann::json::array();
  for (const SpecialPoint& p : r.folds) folds.push_back(special(p, s.f_n));
  for (const SpecialPoint& p : r.period_doublings) doublings.push_back(special(p, s.f_n));
  nlohmann::json j = {{"version", version},
                      {"model", to_json(r.model)},
                      {"method", "pseudo-arclength continuation of the phase-0 period map (RK4 with variational equations)"},
                      {"settings", {{"omega_min", s.omega_min}, {"omega_max", s.omega_max}, {"initial_step", s.initial_step},
                                    {"min_step", s.min_step}, {"max_step", s.max_step}, {"steps_per_period", s.steps_per_period},
                                    {"tolerance", s.tolerance}, {"special_tolerance", s.special_tolerance}, {"f_n", s.f_n}}},
                      {"points", r.points.size()},
                      {"complete", r.complete},
                      {"period_map_evaluations", r.period_map_evaluations},
                      {"folds", folds},
                      {"period_doublings", doublings}};
  if (r.folds.size() == 2) {
    const double lo = std::min(r.folds[0].omega, r.folds[1].omega), hi = std::max(r.folds[0].omega, r.folds[1].omega);
    j["bistable_range"] = {{"Omega", {lo, hi}}, {"f_hz", {lo * s.f_n, hi * s.f_n}}};
  }
  return j;
}

void write_response_csv(std::ostream& out, const FrequencyResponse& r, const nlohmann::json& settings) {
  out << "# frequency_response; settings: " << settings.dump() << "\n";
  out << "Omega,f_hz,x0,v0,amplitude,max_abs_x,mu1_re,mu1_im,mu2_re,mu2_im,stability,floquet_type,branch\n";
  out << std::setprecision(17);
  for (const ResponsePoint& p : r.points) {
    const PeriodicOrbit& o = p.orbit;
    out << p.omega << ',' << p.omega * r.settings.f_n << ',' << o.y0[0] << ',' << o.y0[1] << ',' << o.amplitude << ','
        << o.max_abs_x << ',' << o.multipliers[0].real() << ',' << o.multipliers[0].imag() << ','
        << o.multipliers[1].real() << ',' << o.multipliers[1].imag() << ',' << to_string(o.stability) << ','
        << to_string(o.type) << ',' << p.branch << '\n';
  }
}

void write_trials_csv(std::ostream& out, const std::vector<TrialResult>& trials, const nlohmann::json& settings) {
  out << "# escape_mc trials; settings: " << settings.dump() << "\n";
  out << "# periods: escape period (escaped), divergence period (diverged) or horizon (censored); x,v: section point then (diverged: the last one inside the bound)\n";
  out << "trial,outcome,periods,x,v\n";
  out << std::setprecision(17);
  for (const TrialResult& t : trials)
    out << t.trial << ',' << to_string(t.outcome) << ',' << t.periods << ',' << t.x << ',' << t.v << '\n';
}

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

nlohmann::json to_json(const Quasipotential& q) {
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

void write_path_csv(std::ostream& out, const EscapePath& path, const nlohmann::json& settings) {
  out << "# quasipotential path; settings: " << settings.dump() << "\n";
  out << "t,x,v,u,action\n" << std::setprecision(17);
  for (std::size_t i = 0; i < path.t.size(); ++i)
    out << path.t[i] << ',' << path.x[i] << ',' << path.v[i] << ',' << path.u[i] << ',' << path.action[i] << '\n';
}

}  // namespace escapade
