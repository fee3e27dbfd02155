// basins: basins of attraction of the noise-free forced Duffing oscillator on a Poincare section
// (phase 0 by default), as in the paper's basin figures: every point of an nx x nv grid in (x, v)
// is labelled by the stable period-1 orbit it settles on, or as diverged (run away over the
// softening barrier) or undetermined (undecided after --max-periods). Writes PREFIX.npy (uint8
// labels, nv rows x nx columns, row i = v[i]) and PREFIX.json (settings, model, attractors,
// legend, fractions), each only when complete.
#include "escapade/basins/basins.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/npy.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/orbit/attractors.hpp"
#include "escapade/version.hpp"
#include "model_options.hpp"
#include "progress.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

using namespace escapade;

namespace {

struct Options {
  Duffing model;
  BasinSettings settings;
  bool by_frequency = false;  // --frequency-hz given: it and --fn set Omega
  double frequency_hz = 18.0;
  double fn = 20.0;
  std::string out_prefix = "basins";
  bool progress = true;
};

// A progress line on stderr, redrawn twice a second, while the grid runs.
class ProgressLine {
 public:
  ProgressLine(const std::atomic<std::int64_t>& done, std::int64_t total, bool show)
      : done_(done), total_(total), show_(show) {
    if (show_) thread_ = std::thread([this] { loop(); });
  }
  ~ProgressLine() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (show_) cli::clear_progress();
  }

 private:
  void loop() {
    const auto t0 = std::chrono::steady_clock::now();
    for (int tick = 1; !stop_; ++tick) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (tick % 5 != 0) continue;
      cli::draw_progress(double(done_.load()) / double(total_),
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  const std::atomic<std::int64_t>& done_;
  const std::int64_t total_;
  const bool show_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

nlohmann::json point(const State& p) { return {p[0], p[1]}; }

nlohmann::json orbit_json(const PeriodicOrbit& o) {
  return {{"phase0_point", point(o.y0)},
          {"stability", to_string(o.stability)},
          {"multipliers", {{o.multipliers[0].real(), o.multipliers[0].imag()}, {o.multipliers[1].real(), o.multipliers[1].imag()}}},
          {"multiplier_moduli", {std::abs(o.multipliers[0]), std::abs(o.multipliers[1])}},
          {"amplitude", o.amplitude},
          {"max_abs_x", o.max_abs_x}};
}

void check_model(const Options& o) {
  const Duffing& m = o.model;
  for (double p : {m.eta, m.alpha, m.beta, m.F, m.Omega})
    if (!std::isfinite(p)) throw std::invalid_argument("model parameters must be finite");
  if (!(m.Omega > 0.0)) throw std::invalid_argument("the forcing frequency must be positive");
}

int run(Options o) {
  if (o.by_frequency) {
    if (!(o.fn > 0.0) || !std::isfinite(o.fn)) throw std::invalid_argument("--fn must be positive");
    if (!(o.frequency_hz > 0.0) || !std::isfinite(o.frequency_hz))
      throw std::invalid_argument("--frequency-hz must be positive");
    o.model.Omega = o.frequency_hz / o.fn;
  }
  check_model(o);
  validate(o.settings);
  // The attractors are the stable orbits on the continued curve at this Omega.
  const std::vector<PeriodicOrbit> orbits = continued_orbits(o.model);
  std::vector<PeriodicOrbit> stable;
  for (const PeriodicOrbit& p : orbits)
    if (p.stability == Stability::stable) stable.push_back(p);
  if (stable.empty()) {
    char omega[32];
    std::snprintf(omega, sizeof omega, "%.6g", o.model.Omega);
    throw std::invalid_argument(std::string("no stable period-1 orbit found at Omega = ") + omega);
  }
  if (o.out_prefix.empty() || o.out_prefix.back() == '/' || std::filesystem::is_directory(o.out_prefix))
    throw std::invalid_argument("--out-prefix must name a file prefix (PATH gives PATH.npy and PATH.json), not a directory");
  // Both outputs open before the run: an unwritable path fails now, and leaves nothing.
  const std::string npy_path = o.out_prefix + ".npy", json_path = o.out_prefix + ".json";
  AtomicFile npy(npy_path), json(json_path);

  const BasinSettings& s = o.settings;
  const std::int64_t total = std::int64_t(s.nx) * s.nv;
  std::atomic<std::int64_t> done{0};
  BasinResult r;
  {
    const ProgressLine line(done, total, o.progress && ::isatty(STDERR_FILENO));
    r = compute_basins(o.model, stable, s, &done);
  }

  write_npy(npy.stream(), r.labels, {std::size_t(s.nv), std::size_t(s.nx)});

  const double theta = r.section_phase;
  nlohmann::json attractors = nlohmann::json::array(), legend, fractions, counts;
  for (std::size_t a = 0; a < r.attractors.size(); ++a) {
    const BasinAttractor& b = r.attractors[a];
    nlohmann::json j = orbit_json(stable[a]);
    j["label"] = a;
    j["name"] = b.name;
    j["section_point"] = point(b.section_point);
    j["capture_radius"] = b.capture_radius;
    j["capture_check"] = {{"safe", b.capture_check.safe},
                          {"samples", b.capture_check.samples},
                          {"periods", b.capture_check.periods},
                          {"worst_distance", b.capture_check.worst_distance}};
    attractors.push_back(j);
    legend[std::to_string(a)] = b.name;
  }
  legend[std::to_string(r.diverged_label())] = "diverged";
  legend[std::to_string(r.undetermined_label())] = "undetermined";
  for (std::size_t l = 0; l < r.fractions.size(); ++l) {
    const std::string name = legend[std::to_string(l)];
    fractions[name] = r.fractions[l];
    counts[name] = r.counts[l];
  }
  nlohmann::json all_orbits = nlohmann::json::array();
  for (const PeriodicOrbit& p : orbits) all_orbits.push_back(orbit_json(p));
  nlohmann::json model = {{"eta", o.model.eta}, {"alpha", o.model.alpha}, {"beta", o.model.beta},
                          {"F", o.model.F},     {"Omega", o.model.Omega}, {"period", o.model.period()}};
  if (o.by_frequency) {
    model["frequency_hz"] = o.frequency_hz;
    model["fn_hz"] = o.fn;
  }
  auto axis = [](double lo, double hi, int n) {
    return nlohmann::json{{"min", lo}, {"max", hi}, {"n", n}, {"step", (hi - lo) / (n - 1)}};
  };
  const nlohmann::json summary = {
      {"program", "basins"},
      {"version", version},
      {"model", model},
      {"settings",
       {{"x_min", s.x_min}, {"x_max", s.x_max}, {"v_min", s.v_min}, {"v_max", s.v_max}, {"nx", s.nx}, {"nv", s.nv},
        {"phase", s.phase}, {"phase_mod_2pi", theta}, {"section_time", theta / o.model.Omega},
        {"max_periods", s.max_periods}, {"steps_per_period", s.steps_per_period},
        {"divergence_bound", s.divergence_bound}, {"threads", s.threads}, {"threads_used", r.threads},
        {"integrator", "classical RK4, fixed step, forcing tabulated per stage"}}},
      {"labels",
       {{"file", std::filesystem::path(npy_path).filename().string()}, {"dtype", "uint8"}, {"shape", {s.nv, s.nx}},
        {"layout", "C order: row i is v[i], column j is x[j]"}}},
      {"axes",
       {{"x", axis(s.x_min, s.x_max, s.nx)}, {"v", axis(s.v_min, s.v_max, s.nv)},
        {"formula", "x[j] = ((nx-1-j) x_min + j x_max) / (nx-1), likewise v[i]"}}},
      {"attractors", attractors},
      {"period_one_orbits", all_orbits},
      {"legend", legend},
      {"fractions", fractions},
      {"counts", counts},
      {"undetermined", r.undetermined()},
      {"seconds", r.seconds}};
  json.stream() << summary.dump(2) << "\n";
  npy.commit();
  try {
    json.commit();
  } catch (...) {
    std::remove(npy_path.c_str());  // the labels without their sidecar would be half a result
    throw;
  }

  std::printf("basins %s: Omega = %g, %d x %d grid, x in [%g, %g], v in [%g, %g], section phase %g\n", version,
              o.model.Omega, s.nx, s.nv, s.x_min, s.x_max, s.v_min, s.v_max, theta);
  for (std::size_t a = 0; a < r.attractors.size(); ++a) {
    const BasinAttractor& b = r.attractors[a];
    std::printf("label %zu %-12s section point (%.5f, %.5f), capture radius %.4g%s: %.4f\n", a, b.name.c_str(),
                b.section_point[0], b.section_point[1], b.capture_radius, b.capture_check.safe ? "" : " (NOT safe)",
                r.fractions[a]);
    if (!b.capture_check.safe)
      std::fprintf(stderr, "basins: warning: the capture ball of %s is not safe: a sampled point ended %.3g away\n",
                   b.name.c_str(), b.capture_check.worst_distance);
  }
  std::printf("label %d diverged: %.4f, label %d undetermined: %lld points\n", int(r.diverged_label()),
              r.fractions[r.diverged_label()], int(r.undetermined_label()), (long long)r.undetermined());
  std::printf("wrote %s and %s in %.2f s\n", npy_path.c_str(), json_path.c_str(), r.seconds);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"basins " + std::string(version) +
               ": basins of attraction of x'' + eta x' + alpha x + beta x^3 = F cos(Omega t) on the Poincare\n"
               "section at phase Omega t mod 2 pi (noise-free RK4). Labels 0.. are the stable period-1 orbits\n"
               "(\"high\"/\"low\" by amplitude when there are two), then diverged, then undetermined; see PREFIX.json."};
  app.option_defaults()->always_capture_default();
  BasinSettings& s = o.settings;
  cli::add_model_options(app, o.model);
  CLI::Option* omega = app.get_option("--Omega");
  auto* hz = app.add_option("--frequency-hz", o.frequency_hz, "forcing frequency in Hz: Omega = f / fn");
  app.add_option("--fn", o.fn, "natural frequency in Hz, for --frequency-hz")->needs(hz);
  hz->excludes(omega);
  app.add_option("--x-min", s.x_min, "box: smallest x");
  app.add_option("--x-max", s.x_max, "box: largest x");
  app.add_option("--v-min", s.v_min, "box: smallest v");
  app.add_option("--v-max", s.v_max, "box: largest v");
  app.add_option("--nx", s.nx, "grid points in x (>= 2)");
  app.add_option("--nv", s.nv, "grid points in v (>= 2)");
  app.add_option("--phase", s.phase, "section phase Omega t mod 2 pi, radians");
  app.add_option("--max-periods", s.max_periods, "periods after which an undecided point is undetermined");
  app.add_option("--steps-per-period", s.steps_per_period, "fixed RK4 steps per forcing period");
  app.add_option("--divergence-bound", s.divergence_bound, "|x| at a section crossing past which a point diverged");
  app.add_option("--threads", s.threads, "OpenMP threads (0: all)");
  app.add_option("--out-prefix", o.out_prefix, "writes PATH.npy (labels) and PATH.json (sidecar)");
  app.add_flag("!--no-progress", o.progress, "no progress line on stderr");
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "basins", exit_code)) return exit_code;
  o.by_frequency = hz->count() > 0;
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "basins: error: %s\n", e.what());
    return 2;
  }
}
