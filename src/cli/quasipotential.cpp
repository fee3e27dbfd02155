// quasipotential: the barriers U between the high- and low-amplitude attractors of the forced
// Duffing oscillator, by the action plot (shooting along characteristics) and by direct
// minimisation of the action, with the most probable escape paths; across the bistable range with
// --curve; beside the Monte Carlo estimate from escape_mc summaries with --mc-summary.
//
// Convention: dv = f dt + sigma dW, S = 1/2 int (v' - f)^2 dt, escape rate ~ C exp(-U / sigma^2).
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/records.hpp"
#include "escapade/mc/statistics.hpp"
#include "escapade/quasipotential/quasipotential.hpp"
#include "escapade/version.hpp"
#include "model_options.hpp"
#include "progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <vector>

using namespace escapade;

namespace {

// (sigma, rate) from escape_mc's JSON summary.
std::pair<double, RateEstimate> read_mc_summary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read " + path);
  nlohmann::json j;
  try {
    in >> j;
    RateEstimate r;
    const nlohmann::json& rate = j.at("statistics").at("escape_rate");
    r.rate = rate.at("rate_per_period").is_number() ? double(rate.at("rate_per_period")) : 0.0;
    r.events = rate.at("events");
    return {double(j.at("settings").at("sigma")), r};
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + " is not an escape_mc summary: " + e.what());
  }
}

}  // namespace

int main(int argc, char** argv) {
  Duffing model;
  QuasipotentialSettings s;
  std::string direction = "both", method = "both", out = "quasipotential";
  int curve = 0;
  std::vector<std::string> mc_summaries;
  CLI::App app{"quasipotential " + std::string(version) +
               ": the least action U from each attractor of x'' + eta x' + alpha x + beta x^3 = F cos(Omega t)\n"
               "+ sigma xi to the saddle orbit (rate ~ C exp(-U / sigma^2)), by the action plot and by direct\n"
               "minimisation, with the most probable escape paths."};
  app.option_defaults()->always_capture_default();
  cli::add_model_options(app, model);
  app.add_option("--direction", direction, "high-to-low, low-to-high or both")
      ->check(CLI::IsMember({"high-to-low", "low-to-high", "both"}));
  app.add_option("--method", method, "shooting (the action plot), direct, or both (they must agree)")
      ->check(CLI::IsMember({"shooting", "direct", "both"}));
  app.add_option("--curve", curve, "also both barriers at this many frequencies inside the bistable range (direct, unless --method shooting)");
  app.add_option("--mc-summary", mc_summaries, "escape_mc JSON summaries at several sigma: the fit of log lambda "
                                               "against 1/sigma^2 beside the minimum-action barrier");
  app.add_option("--out", out, "output prefix: PREFIX.json, PREFIX_path_<direction>.csv, PREFIX_curve.csv");
  app.add_option("--steps-per-period", s.action_plot.steps_per_period, "RK4 steps of the characteristics");
  app.add_option("--launch-level", s.action_plot.launch_level, "quadratic quasipotential of the launch points");
  app.add_option("--grid", s.minimum_action.steps_per_period, "direct method's finest grid points per period");
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "quasipotential", exit_code)) return exit_code;
  try {
    if (curve < 0) throw std::invalid_argument("--curve must be >= 0");
    if (mc_summaries.size() == 1) throw std::invalid_argument("--mc-summary needs at least two runs (two sigma)");
    s.shooting = method != "direct";
    s.direct = method != "shooting";
    std::vector<double> mc_sigma;
    std::vector<RateEstimate> mc_rates;
    for (const std::string& path : mc_summaries) {
      const auto [sigma, rate] = read_mc_summary(path);
      mc_sigma.push_back(sigma);
      mc_rates.push_back(rate);
    }
    const BarrierFit fit = mc_summaries.empty() ? BarrierFit{} : fit_barrier(mc_sigma, mc_rates);
    AtomicFile json(out + ".json");
    nlohmann::json summary = {{"version", version}, {"model", to_json(model)}, {"settings", to_json(s)}};
    std::printf("quasipotential %s: eta = %g, alpha = %g, beta = %g, F = %g, Omega = %g\n", version, model.eta,
                model.alpha, model.beta, model.F, model.Omega);
    std::vector<std::unique_ptr<AtomicFile>> paths;
    std::vector<Direction> directions;
    if (direction != "low-to-high") directions.push_back(Direction::high_to_low);
    if (direction != "high-to-low") directions.push_back(Direction::low_to_high);
    for (Direction d : directions) {
      const Quasipotential q = quasipotential(model, d, s);
      const std::string name = d == Direction::high_to_low ? "high_to_low" : "low_to_high";
      summary[name] = to_json(q);
      std::printf("%s: U = %.8g", to_string(d), q.barrier());
      if (q.has_shooting) std::printf("  shooting %.8g (%.1f s)", q.shooting.barrier, q.shooting.seconds);
      if (q.has_direct) std::printf("  direct %.8g (%.1f s, horizon %d periods)", q.direct.barrier, q.direct.seconds,
                                    q.direct.horizon_periods);
      std::printf("\n");
      for (const char* m : {"shooting", "direct"}) {
        const bool has = std::string(m) == "shooting" ? q.has_shooting : q.has_direct;
        if (!has) continue;
        const std::string file = out + "_path_" + name + "_" + m + ".csv";
        AtomicFile& f = *paths.emplace_back(std::make_unique<AtomicFile>(file));
        write_path_csv(f.stream(), std::string(m) == "shooting" ? q.shooting.path : q.direct.path,
                       {{"version", version}, {"model", to_json(model)}, {"direction", to_string(d)}, {"method", m},
                        {"settings", summary["settings"][m]}});
        summary[name]["path_csv"][m] = file;
      }
    }
    if (!mc_summaries.empty()) {
      summary["monte_carlo_fit"] = to_json(fit);
      summary["monte_carlo_fit"]["summaries"] = mc_summaries;
      std::printf("Monte Carlo fit over sigma in [%g, %g]: U = %.4g (%.0f%% interval %.4g to %.4g), chi2 %.2f on %d dof\n",
                  fit.sigma_min, fit.sigma_max, fit.barrier, 100 * fit.confidence, fit.lower, fit.upper, fit.chi_square,
                  fit.dof);
    }
    if (curve > 0) {
      const bool tty = isatty(2);
      const auto t0 = std::chrono::steady_clock::now();
      const QuasipotentialCurve c = quasipotential_curve(model, curve, s, [&](int done, int count) {
        if (tty) cli::draw_progress(double(done) / count,
                                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      });
      if (tty) cli::clear_progress();
      AtomicFile csv(out + "_curve.csv");
      csv.stream() << "# quasipotential curve; settings: "
                   << nlohmann::json{{"version", version}, {"model", to_json(model)}, {"method", c.method},
                                     {"settings", summary["settings"][c.method == "shooting" ? "shooting" : "direct"]}}
                          .dump()
                   << "\nOmega,high_to_low,low_to_high\n";
      csv.stream().precision(17);
      for (std::size_t i = 0; i < c.omega.size(); ++i)
        csv.stream() << c.omega[i] << ',' << c.high_to_low[i] << ',' << c.low_to_high[i] << '\n';
      csv.commit();
      summary["curve"] = {{"csv", out + "_curve.csv"}, {"method", c.method}, {"jump_down", c.jump_down},
                          {"jump_up", c.jump_up}, {"seconds", c.seconds}, {"Omega", c.omega},
                          {"high_to_low", c.high_to_low}, {"low_to_high", c.low_to_high}};
      std::printf("curve: %zu frequencies in (%.6f, %.6f), %.1f s\n", c.omega.size(), c.jump_down, c.jump_up, c.seconds);
    }
    json.stream() << summary.dump(2) << "\n";
    for (auto& f : paths) f->commit();
    json.commit();
    std::printf("wrote %s.json%s\n", out.c_str(), curve > 0 ? (" and " + out + "_curve.csv").c_str() : "");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quasipotential: error: %s\n", e.what());
    return 2;
  }
}
