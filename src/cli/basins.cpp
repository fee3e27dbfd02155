// basins: basins of attraction of a noise-free forced oscillator on a Poincare section (phase 0
// by default), as in the paper's basin figures: every point of an nx x nv grid in (x, v) is
// labelled by the stable period-1 orbit it settles on, or as diverged (run away over the
// softening barrier) or undetermined (undecided after --max-periods). Writes PREFIX.npy (uint8
// labels, nv rows x nx columns, row i = v[i]) and PREFIX.json (settings, model, attractors,
// legend, fractions), each only when complete.
#include "model_options.hpp"
#include "run.hpp"
#include "escapade/basins/basins.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/core/orbit/landscape.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/npy.hpp"
#include "escapade/basins/record.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/version.hpp"
#include "escapade/orbit/setup_bound.hpp"
#include "session.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <optional>
#include <string>

using namespace escapade;

namespace {

using cli::Session;

template <class S>
int run(int argc, char** argv, Session& session, const cli::ModelFile& file) {
  S model;
  BasinSettings s;
  cli::Frequency frequency;
  std::string out_prefix = "basins";
  cli::ProgressDisplay display;
  CLI::App app{"basins " + std::string(version) + ": basins of attraction of " + S::equation +
               " (noise-free)\non a slice of the Poincare section at phase Omega t mod 2 pi (RK4; --axes, --through). "
               "Labels 0.. are the stable period-1 orbits\n(\"high\"/\"low\" by amplitude when there are two; an "
               "array's by its landscape names), then diverged, then undetermined; see PREFIX.json."};
  app.option_defaults()->always_capture_default();
  cli::add_model_options(app, model, file);
  cli::add_frequency_options(app, frequency);
  cli::add_number(app, "--x-min", s.x_min, "box: smallest x");
  cli::add_number(app, "--x-max", s.x_max, "box: largest x");
  cli::add_number(app, "--v-min", s.v_min, "box: smallest v");
  cli::add_number(app, "--v-max", s.v_max, "box: largest v");
  cli::add_number(app, "--nx", s.nx, "grid points in x (>= 2)");
  cli::add_number(app, "--nv", s.nv, "grid points in v (>= 2)");
  cli::add_number(app, "--phase", s.phase, "section phase Omega t mod 2 pi, radians");
  cli::add_number(app, "--max-periods", s.max_periods, "periods after which an undecided point is undetermined");
  cli::add_number(app, "--steps-per-period", s.steps_per_period, "fixed RK4 steps per forcing period");
  cli::add_number(app, "--divergence-bound", s.divergence_bound, "|x| at a section crossing past which a point diverged");
  cli::add_number(app, "--threads", s.threads, "OpenMP threads (0: all)");
  std::vector<std::string> axes, at;
  app.add_option("--axes", axes, "the slice's two coordinates by name (default: " + state_name(model, 0) + " " +
                                     state_name(model, S::dof) + "; --x-min .. --v-max are their box)")
      ->expected(2);
  app.add_option("--through", s.through, "the orbit whose section point the slice passes through, by its landscape "
                                         "name (default: none, the other coordinates 0; several beams: the first "
                                         "stable orbit)");
  app.add_option("--at", at, "NAME=VALUE: a coordinate off the slice set to VALUE (after --through)");
  app.add_option("--out-prefix", out_prefix, "writes PATH.npy (labels) and PATH.json (sidecar)")->check(cli::file_path());
  cli::add_progress_options(app, display);
  app.set_version_flag("--version", std::string(version));
  int exit_code = 0;
  if (!cli::parse(app, argc, argv, "basins", exit_code)) return exit_code;

  cli::apply_frequency(frequency, model.Omega);
  validate_model(model);
  check_setup_work(model);
  if (!axes.empty()) {
    s.x_axis = axes[0];
    s.v_axis = axes[1];
  }
  for (const std::string& a : at) {
    const std::size_t eq = a.find('=');
    double value = 0.0;
    std::size_t used = 0;
    try {
      value = eq == std::string::npos ? 0.0 : std::stod(a.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || eq == 0 || used == 0 || used != a.size() - eq - 1 || !std::isfinite(value))
      throw std::invalid_argument("--at takes NAME=VALUE with a finite number, not '" + cli::quote_value(a) + "'");
    s.at.emplace_back(a.substr(0, eq), value);
  }
  validate(s);
  check_slice(s, model);
  if (out_prefix.empty() || out_prefix.back() == '/' || std::filesystem::is_directory(out_prefix))
    throw std::invalid_argument("--out-prefix must name a file prefix (PATH gives PATH.npy and PATH.json), not a directory");
  // The attractors are the landscape's stable orbits at this Omega, computed once.
  const Landscape<S> landscape = continued_landscape(model);
  std::vector<PeriodicOrbit<S>> orbits;
  for (const LandscapeOrbit<S>& o : landscape.orbits) orbits.push_back(o.orbit);
  if (landscape.stable_names().empty()) {
    char omega[32];
    std::snprintf(omega, sizeof omega, "%.6g", model.Omega);
    throw std::invalid_argument(std::string("no stable period-1 orbit found at Omega = ") + omega);
  }
  if (!s.through.empty()) (void)landscape.at(s.through);  // names the orbits when it is none
  if (!landscape.complete)
    std::fprintf(stderr, "basins: warning: the landscape at Omega = %g may lack orbits (attractors, or neighbours "
                 "the capture balls must avoid): %s\n", model.Omega, landscape.completeness.c_str());
  // Both outputs open before the run: an unwritable path fails now, and leaves nothing.
  const std::string npy_path = out_prefix + ".npy", json_path = out_prefix + ".json";
  check_outputs({npy_path, json_path}, {"--out-prefix's .npy", "--out-prefix's .json"}, cli::model_inputs(app));
  cli::catch_stop_signals();
  std::optional<AtomicFile> npy, json;
  if (!cli::open_outputs(session, {{&npy, npy_path}, {&json, json_path}})) return 2;
  Progress p;
  BasinResult<S> r;
  {
    // Under MPI, chunks of grid points from rank 0's counter; then each point's label is the one
    // rank that decided it.
    cli::Round round(p);
    const cli::Ticker ticker("basins", &round.shown(), display.only_if(session.root()));
    r = compute_basins(landscape, s, &p, round.source());
  }
  cli::reduce_labels(r.labels);
  r.cancelled = session.any(r.cancelled);
  if (!session.root()) return r.cancelled ? cli::interrupted_exit_code() : 0;
  r.recount();  // this process's counts, or under MPI every rank's
  write_npy(npy->stream(), r.labels, {std::size_t(s.nv), std::size_t(s.nx)});
  nlohmann::json summary = to_json(r, orbits);
  summary["labels"]["file"] = std::filesystem::path(npy_path).filename().string();
  if (frequency.option->count() > 0) summary["settings"]["frequency_hz"] = frequency.hz;
  summary["settings"]["fn_hz"] = frequency.fn;
  if (const nlohmann::json d = session.distributed(); !d.is_null()) summary["distributed"] = d;
  json->stream() << summary.dump(2) << "\n";
  npy->commit();
  try {
    json->commit();
  } catch (...) {
    std::remove(npy_path.c_str());  // the labels without their sidecar would be half a result
    throw;
  }

  const double theta = r.section_phase;
  const std::string x_name = state_name(model, r.x_index), v_name = state_name(model, r.v_index);
  const char *xa = x_name.c_str(), *va = v_name.c_str();
  std::printf("basins %s: %s, Omega = %g, %d x %d grid, %s in [%g, %g], %s in [%g, %g], section phase %g%s\n", version,
              S::kind, model.Omega, s.nx, s.nv, xa, s.x_min, s.x_max, va, s.v_min, s.v_max, theta,
              r.through.empty() ? "" : (", through " + r.through).c_str());
  for (std::size_t a = 0; a < r.attractors.size(); ++a) {
    const BasinAttractor<S>& b = r.attractors[a];
    std::printf("label %zu %-12s section point (%.5f, %.5f), capture radius %.4g%s: %.4f\n", a, b.name.c_str(),
                b.section_point[r.x_index], b.section_point[r.v_index], b.capture_radius, b.capture_check.safe ? "" : " (NOT safe)",
                r.fractions[a]);
    if (!b.capture_check.safe)
      std::fprintf(stderr, "basins: warning: the capture ball of %s is not safe: a sampled point ended %.3g away\n",
                   b.name.c_str(), b.capture_check.worst_distance);
  }
  std::printf("label %d diverged: %.4f, label %d undetermined: %lld points\n", int(r.diverged_label()),
              r.fractions[r.diverged_label()], int(r.undetermined_label()), (long long)r.undetermined());
  std::printf("wrote %s and %s in %.2f s\n", npy_path.c_str(), json_path.c_str(), r.seconds);
  return r.cancelled ? cli::interrupted_exit_code() : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return cli::main_with_session(argc, argv, "basins", [&](auto tag, Session& session, const cli::ModelFile& file) {
    return run<typename decltype(tag)::type>(argc, argv, session, file);
  });
}
