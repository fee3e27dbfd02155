// sysid: the model's parameters from a measured frequency sweep, in the paper's two steps: the
// analytic fit (Nayfeh's curve, eta = F0), then the refinement of (beta, F, eta) against the
// numerically continued response. Writes JSON whose "model" the other commands read (--model).
#include "common.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/records.hpp"
#include "escapade/sysid/fit.hpp"
#include "escapade/version.hpp"

#include <chrono>
#include <cstdio>

using namespace escapade;

namespace {

void print_fit(const FitResult& f) {
  std::printf("%s step (%s, %d evaluations, %s): ", f.step.c_str(), f.algorithm.c_str(), f.evaluations, f.stop_reason.c_str());
  for (std::size_t k = 0; k < f.names.size(); ++k)
    std::printf("%s = %.6g +- %.2g%s", f.names[k].c_str(), f.values[k], f.std_errors[k], k + 1 < f.names.size() ? ", " : "");
  std::printf("; cost %.4g, rms %.3g\n", f.cost, f.rms);
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, json_path = "sysid.json";
  SweepReadOptions read;
  bool analytic_only = false;
  CLI::App app{"sysid " + std::string(version) +
               ": identify x'' + eta x' + x + beta x^3 = F cos(Omega t) from a frequency sweep (CSV: f_hz or omega,\n"
               "amplitude, and branch or direction [+ order]; see include/escapade/sysid/sweep_data.hpp)."};
  app.option_defaults()->always_capture_default();
  app.add_option("sweep", input, "the sweep CSV")->required();
  app.add_option("--fn", read.f_n, "natural frequency in Hz (Omega = f / f_n)");
  app.add_option("--a-p", read.a_p, "amplitude scale a_p (A = a / a_p); 0: the largest amplitude");
  app.add_flag("--analytic-only", analytic_only, "stop after the analytic step");
  app.add_option("--json", json_path, "output: both fits and the fitted model");
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "sysid", exit_code)) return exit_code;
  try {
    const SweepData data = read_sweep_csv(input, read);
    AtomicFile json(json_path);
    const auto t0 = std::chrono::steady_clock::now();
    const FitResult analytic = fit_analytic(data);
    print_fit(analytic);
    nlohmann::json out = {{"version", version},
                          {"input", {{"path", input}, {"samples", data.omega.size()}, {"f_n", data.f_n}, {"a_p", data.a_p},
                                     {"branches_from_direction", data.branches_from_direction}}},
                          {"analytic", to_json(analytic)}};
    FitResult final_fit = analytic;
    if (!analytic_only) {
      final_fit = fit_numerical(data, analytic.model);
      print_fit(final_fit);
      out["numerical"] = to_json(final_fit);
    }
    out["model"] = to_json(final_fit.model);
    out["model"].erase("Omega");  // the identification says nothing about the forcing frequency
    out["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    json.stream() << out.dump(2) << "\n";
    json.commit();
    std::printf("wrote %s (its \"model\" is read by --model of escape_mc, frequency_response and basins)\n", json_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sysid: error: %s\n", e.what());
    return 2;
  }
}
