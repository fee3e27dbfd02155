// sysid: the model's parameters from a measured frequency sweep, in the paper's two steps: the
// analytic fit (Nayfeh's curve, eta = F0), then the refinement of (beta, F, eta) against the
// numerically continued response. Writes JSON whose "model" the other commands read (--model),
// in units of the amplitude scale a_p ("amplitude_scale"), and the same model for the physical
// amplitude x = a_p x_model ("physical"). A fit that does not identify a parameter (a singular or
// ill-conditioned curvature matrix) is an error (exit 2) unless --allow-unidentified.
#include "model_options.hpp"
#include "run.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/sysid/record.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/io/table.hpp"
#include "escapade/sysid/fit.hpp"
#include "escapade/version.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

using namespace escapade;

namespace {

void print_fit(const FitResult& f) {
  std::printf("%s step (%s, %d evaluations", f.step.c_str(), f.algorithm.c_str(), f.evaluations);
  if (f.starts.size() > 1) std::printf(" from %zu starts", f.starts.size());
  std::printf(", %s): ", f.stop_reason.c_str());
  for (std::size_t k = 0; k < f.names.size(); ++k) {
    std::printf("%s = %.6g +- ", f.names[k].c_str(), f.values[k]);
    if (std::isfinite(f.std_errors[k])) std::printf("%.2g", f.std_errors[k]);
    else std::printf("(not identified)");
    std::printf("%s", k + 1 < f.names.size() ? ", " : "");
  }
  std::printf("; cost %.4g, rms %.3g\n", f.cost, f.rms);
  if (f.at_precision) std::printf("  note: %s\n", precision_note(f).c_str());
}

// The fit's parameters not identified: an error (false) unless allowed, then a warning.
bool check_identified(const FitResult& f, bool allow, nlohmann::json& warnings) {
  if (f.all_identified()) return true;
  if (!allow) {
    std::fprintf(stderr, "sysid: error: the %s step: %s (give --allow-unidentified to go on)\n", f.step.c_str(),
                 f.identification.c_str());
    return false;
  }
  const std::string w = "the " + f.step + " step: " + f.identification + "; going on (--allow-unidentified), " +
                        "their standard errors are null";
  std::fprintf(stderr, "sysid: warning: %s\n", w.c_str());
  warnings.push_back(w);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, json_path = "sysid.json";
  SweepReadOptions read;
  bool analytic_only = false, allow_unidentified = false;
  CLI::App app{"sysid " + std::string(version) +
               ": identify x'' + eta x' + x + beta x^3 = F cos(Omega t) from a frequency sweep (CSV: f_hz or omega,\n"
               "amplitude, and branch or direction [+ order], or the columns named below; see\n"
               "include/escapade/sysid/sweep_data.hpp). The model is fitted in units of a_p (x_model = a / a_p) and\n"
               "time tau = 2 pi f_n t; the output's \"physical\" gives it for x = a_p x_model, with\n"
               "sigma_physical = a_p sigma_model."};
  app.option_defaults()->always_capture_default();
  app.add_option("sweep", input, "the sweep CSV")->required();
  cli::add_number(app, "--fn", read.f_n, "natural frequency in Hz (Omega = f / f_n)");
  cli::add_number(app, "--a-p", read.a_p, "amplitude scale a_p (A = a / a_p); 0: the largest amplitude");
  app.add_option("--frequency-column", read.frequency_column,
                 "the frequency's column (default: omega, else f_hz)");
  app.add_option("--frequency-unit", read.frequency_unit,
                 "hz (Omega = f / f_n), omega (nondimensional) or rad/s (Omega = w / (2 pi f_n)); default: from the "
                 "column's name (omega; a name ending in hz or rad_s)")
      ->check(CLI::IsMember({"hz", "omega", "rad/s"}, CLI::ignore_case));
  app.add_option("--amplitude-column", read.amplitude_column, "the amplitude's column (default: amplitude)");
  app.add_option("--amplitude-unit", read.amplitude_unit,
                 "the amplitude's unit, a label (V, mm) recorded with a_p and the physical model");
  app.add_option("--branch-column", read.branch_column, "the column of branch labels high/low (default: branch)");
  app.add_option("--direction-column", read.direction_column,
                 "the column of sweep directions down/up, used without a branch column (default: direction)");
  app.add_option("--order-column", read.order_column, "the column of the samples' time order, with direction (default: order)");
  app.add_flag("--analytic-only", analytic_only, "stop after the analytic step");
  app.add_flag("--allow-unidentified", allow_unidentified,
               "go on (exit 0, with a warning) when a fit does not identify a parameter; its standard error is null");
  app.add_option("--json", json_path, "output: both fits, the fitted model, its amplitude scale and physical form")->check(cli::file_path());
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "sysid", exit_code)) return exit_code;
  try {
    const SweepData data = read_sweep_csv(input, read);
    check_outputs({json_path}, {"--json"}, {input});
    cli::remove_temporaries_on_signals();
    AtomicFile json(json_path);
    const auto t0 = std::chrono::steady_clock::now();
    nlohmann::json warnings = nlohmann::json::array();
    const FitResult analytic = fit_analytic(data);
    print_fit(analytic);
    if (!check_identified(analytic, allow_unidentified, warnings)) return 2;
    nlohmann::json out = {{"version", version},
                          {"input", {{"path", input}, {"samples", data.omega.size()}, {"f_n", data.f_n}, {"a_p", data.a_p},
                                     {"frequency_column", data.frequency_column}, {"frequency_unit", data.frequency_unit},
                                     {"amplitude_column", data.amplitude_column},
                                     {"amplitude_unit", data.amplitude_unit.empty() ? nlohmann::json(nullptr)
                                                                                     : nlohmann::json(data.amplitude_unit)},
                                     {"branches_from_direction", data.branches_from_direction}}},
                          {"amplitude_scale", amplitude_scale_record(data)},
                          {"analytic", fit_record(analytic)}};
    FitResult final_fit = analytic;
    if (!analytic_only) {
      final_fit = fit_numerical(data, analytic.model);
      print_fit(final_fit);
      if (!check_identified(final_fit, allow_unidentified, warnings)) return 2;
      out["numerical"] = fit_record(final_fit);
    }
    out["model"] = to_json(final_fit.model);
    out["model"].erase("Omega");  // the identification says nothing about the forcing frequency
    out["physical"] = physical_record(data, final_fit.model);
    out["identified"] = analytic.all_identified() && final_fit.all_identified();
    out["warnings"] = warnings;
    out["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    json.stream() << out.dump(2) << "\n";
    json.commit();

    const Duffing physical = rescale_amplitude(final_fit.model, data.a_p);
    const std::string unit = data.amplitude_unit.empty() ? "the data's unit" : data.amplitude_unit;
    std::printf("amplitude scale: a_p = %.6g%s%s (%s); the model is in units of a_p, x_model = a / a_p, time tau = 2 pi f_n t\n",
                data.a_p, data.amplitude_unit.empty() ? "" : " ", data.amplitude_unit.c_str(),
                data.a_p_from_data ? "the largest amplitude" : "given");
    std::printf("physical model (x = a_p x_model, in %s): beta = %.6g, F = %.6g, eta = %.6g, alpha = %.6g; "
                "sigma_physical = a_p sigma_model\n",
                unit.c_str(), physical.beta, physical.F, physical.eta, physical.alpha);
    std::printf("wrote %s (its \"model\" is read by --model of escape_mc, frequency_response and basins)\n", json_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sysid: error: %s\n", e.what());
    return 2;
  }
}
