#pragma once
// Machine-readable records of a run, one description each: the JSON the commands write is the
// schema, and Python receives the same keys (bindings convert these very objects). Tables (the
// per-trial rows, the points of a curve, a path) are Table values, written as CSV by the commands
// and handed to Python as numpy columns. Every record carries the model, the noise, the scheme,
// the seed and the version that made it.
#include "escapade/basins/basins.hpp"
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/mc/statistics.hpp"
#include "escapade/quasipotential/quasipotential.hpp"
#include "escapade/sysid/fit.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace escapade {

// A table of named columns, each of numbers (integers when `integer`) or of strings.
struct Column {
  std::string name;
  std::vector<double> numbers;
  std::vector<std::string> strings;
  bool integer = false;
  std::size_t size() const { return strings.empty() ? numbers.size() : strings.size(); }
};
struct Table {
  std::vector<Column> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

// '#' comment lines first (numpy and pandas skip them), then the header, then the rows; numbers
// with 17 significant digits (an exact round trip), integers as integers.
void write_csv(std::ostream& out, const Table& table, const std::vector<std::string>& comments);

// JSON has no inf or NaN: an unbounded or undefined number is null.
nlohmann::json number(double v);

// ---- models -------------------------------------------------------------------------------------

// {"kind": S::kind, and every parameter}.
template <class S>
nlohmann::json to_json(const S& model);

// The model of a record: the object itself, or its "model" (as every output of escapade has it,
// at the top or under "settings"). Every key must be a parameter of S (or its "kind", which must
// be S::kind), each a finite number; std::invalid_argument naming `source` and the key otherwise.
template <class S>
S model_from_json(const nlohmann::json& record, const std::string& source, S model = S{});

// The whole text as one JSON value (trailing content is an error); std::invalid_argument
// "source is not JSON: why", on one line, otherwise.
nlohmann::json parse_json(const std::string& text, const std::string& source);

// The kind of the model a record holds ("duffing" when it names none).
std::string model_kind(const nlohmann::json& record);

// ---- orbits, problems, statistics ---------------------------------------------------------------

template <class S>
nlohmann::json to_json(const PeriodicOrbit<S>& orbit);
template <class S>
nlohmann::json to_json(const EscapeProblem<S>& problem);
nlohmann::json to_json(const QuantileEstimate& q);
nlohmann::json to_json(const RateEstimate& r);
nlohmann::json to_json(const EscapeStatistics& s);

// The keys every noisy record (escape_mc's, escape_rate's) shares: version, model, period, sigma,
// scheme, the step asked for and the one taken, seed and start attractor.
template <class S>
nlohmann::json noise_settings(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const StepGrid& grid);

// Everything that determines a run's numbers: model, noise, scheme, grid, seed, trials, version.
template <class S>
nlohmann::json run_settings(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const StepGrid& grid,
                            double tail_start);

// The statistics of a finished run (escape_statistics with the problem's start multiplier).
template <class S>
EscapeStatistics run_statistics(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const EnsembleRun& run,
                                double tail_start = -1.0);

// escape_mc's summary: {"settings", "problem", "statistics", "interrupted", "wall_seconds"}.
template <class S>
nlohmann::json ensemble_summary(const EscapeProblem<S>& problem, const EnsembleSettings& settings, const EnsembleRun& run,
                                double tail_start, double wall_seconds);

// One row per trial: trial, outcome, periods and the section point's components by name.
template <class S>
Table trials_table(const std::vector<TrialResult>& trials);

// A checkpoint of a long run: its settings (a resume must match them, version included), the
// trials finished, and where each of the others stands (fresh, or stopped at a section crossing
// with its periods and state, to be resumed bit for bit).
nlohmann::json checkpoint_json(const nlohmann::json& settings, const std::vector<TrialResult>& finished,
                               const std::vector<TrialStart>& pending);
// A checkpoint's head, any command's: std::invalid_argument naming `source` unless it is `command`'s,
// made by this version with these settings (the first difference named).
void check_checkpoint(const nlohmann::json& checkpoint, const std::string& command, const nlohmann::json& settings,
                      const std::string& source);
// Reads one back; std::invalid_argument naming `source` when it is not a checkpoint or was made
// with other settings or another version (the difference named).
void read_checkpoint(const nlohmann::json& checkpoint, const nlohmann::json& settings, const std::string& source,
                     std::vector<TrialResult>& finished, std::vector<TrialStart>& pending);

// ---- frequency response -------------------------------------------------------------------------

// The response: settings, the folds as jump-up and jump-down values (and Hz for Omega), period
// doublings; response_table gives one row per point of the curve.
template <class S>
nlohmann::json to_json(const FrequencyResponse<S>& response);
template <class S>
Table response_table(const FrequencyResponse<S>& response);

// ---- basins -------------------------------------------------------------------------------------

// The sidecar of the labels: settings, axes, attractors with their capture balls, legend, fractions.
template <class S>
nlohmann::json to_json(const BasinResult<S>& basins, const std::vector<PeriodicOrbit<S>>& orbits);

// ---- quasipotential -----------------------------------------------------------------------------

nlohmann::json to_json(const QuasipotentialSettings& settings);
template <class S>
nlohmann::json to_json(const Quasipotential<S>& q);
nlohmann::json to_json(const BarrierFit& f);
Table path_table(const EscapePath& path);

// ---- system identification ----------------------------------------------------------------------

// One step's fit: its values, standard errors, cost and the fitted model.
nlohmann::json to_json(const FitResult& fit);

}  // namespace escapade
