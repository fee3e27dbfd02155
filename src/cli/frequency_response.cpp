// frequency_response: the period-1 frequency response of the forced Duffing oscillator by
// pseudo-arclength continuation through its folds, with Floquet stability, the jump-up and
// jump-down frequencies, and any period doubling.
#include "escapade/continuation/analytic.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/records.hpp"
#include "escapade/version.hpp"
#include "model_options.hpp"

#include <chrono>
#include <cstdio>

using namespace escapade;

int main(int argc, char** argv) {
  Duffing model;
  ContinuationSettings s;
  std::string csv_path = "frequency_response.csv", json_path = "frequency_response.json";
  CLI::App app{"frequency_response " + std::string(version) +
               ": period-1 orbits of x'' + eta x' + alpha x + beta x^3 = F cos(Omega t) continued in Omega\n"
               "through their folds (pseudo-arclength, shooting on the phase-0 period map), with Floquet stability."};
  app.option_defaults()->always_capture_default();
  cli::add_model_options(app, model);
  app.add_option("--omega-min", s.omega_min, "lower end of the Omega range (the curve starts there)");
  app.add_option("--omega-max", s.omega_max, "upper end of the Omega range");
  app.add_option("--fn", s.f_n, "natural frequency in Hz (f = Omega f_n)");
  app.add_option("--max-step", s.max_step, "largest arclength step");
  app.add_option("--steps-per-period", s.steps_per_period, "RK4 steps of the period map");
  app.add_option("--csv", csv_path, "one row per point of the curve");
  app.add_option("--json", json_path, "folds, period doublings and settings");
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "frequency_response", exit_code)) return exit_code;
  try {
    if (s.steps_per_period < 16) throw std::invalid_argument("steps-per-period must be at least 16");
    AtomicFile csv(csv_path), json(json_path);
    const auto t0 = std::chrono::steady_clock::now();
    const FrequencyResponse r = continue_frequency_response(model, s);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    nlohmann::json summary = to_json(r);
    summary["wall_seconds"] = seconds;
    // The analytic approximations of the same model, beside the numerical curve.
    if (model.alpha > 0.0 && model.beta != 0.0) {
      const AnalyticFolds hb = harmonic_balance_folds(model, s.omega_min, s.omega_max);
      const AnalyticFolds nayfeh = nayfeh_folds(model);
      summary["analytic_folds"] = {
          {"harmonic_balance", {{"Omega", hb.omega}, {"amplitude", hb.amplitude}}},
          {"nayfeh_first_order", {{"Omega", nayfeh.omega}, {"amplitude", nayfeh.amplitude}}}};
    }
    write_response_csv(csv.stream(), r, summary["settings"]);
    json.stream() << summary.dump(2) << "\n";
    csv.commit();
    json.commit();
    std::printf("frequency_response %s: eta = %g, alpha = %g, beta = %g, F = %g, Omega in [%g, %g]\n", version,
                model.eta, model.alpha, model.beta, model.F, s.omega_min, s.omega_max);
    std::printf("%zu points, %d period-map evaluations, %.3f s\n", r.points.size(), r.period_map_evaluations, seconds);
    for (const SpecialPoint& f : r.folds)
      std::printf("%-9s Omega = %.10f (%.4f Hz), amplitude %.5f\n", f.name.c_str(), f.omega, f.omega * s.f_n, f.orbit.amplitude);
    for (const SpecialPoint& p : r.period_doublings)
      std::printf("period doubling at Omega = %.10f (%.4f Hz)\n", p.omega, p.omega * s.f_n);
    if (r.period_doublings.empty()) std::printf("no period doubling in the range\n");
    if (!r.complete)
      std::fprintf(stderr, "frequency_response: warning: the curve did not leave the Omega range within %d points; "
                           "it may be closed or turn back and forth\n", s.max_points);
    std::printf("wrote %s and %s\n", csv_path.c_str(), json_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frequency_response: error: %s\n", e.what());
    return 2;
  }
}
