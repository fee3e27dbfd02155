#pragma once
// The model's parameters as command-line options, the same in every escapade command.
#include "escapade/model/duffing.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

namespace escapade::cli {

// Reads eta, alpha, beta, F (and Omega when present) from a JSON file: its "model" object (as
// sysid and every escapade output write it) or the top level.
inline void load_model_json(const std::string& path, Duffing& model) {
  std::ifstream in(path);
  if (!in) throw CLI::ValidationError("--model", "cannot read " + path);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    throw CLI::ValidationError("--model", path + " is not JSON: " + e.what());
  }
  const nlohmann::json& m = j.contains("model") ? j["model"] : j;
  for (const char* key : {"eta", "alpha", "beta", "F"})
    if (!m.contains(key) || !m[key].is_number())
      throw CLI::ValidationError("--model", path + " has no number '" + key + "'");
  model.eta = m["eta"];
  model.alpha = m["alpha"];
  model.beta = m["beta"];
  model.F = m["F"];
  if (m.contains("Omega") && m["Omega"].is_number()) model.Omega = m["Omega"];
}

inline void add_model_options(CLI::App& app, Duffing& model) {
  // First, so that the file's values are set before the single-parameter options override them.
  app.add_option_function<std::string>(
      "--model", [&model](const std::string& path) { load_model_json(path, model); },
      "JSON with the model's parameters (e.g. sysid's output); the options below override it");
  app.add_option("--eta", model.eta, "damping");
  app.add_option("--alpha", model.alpha, "linear stiffness");
  app.add_option("--beta", model.beta, "cubic stiffness (negative: softening)");
  app.add_option("-F,--forcing", model.F, "forcing amplitude F");
  app.add_option("--Omega", model.Omega, "forcing frequency (nondimensional; 0.9 is 18 Hz for f_n = 20 Hz)");
}

// CLI11's own errors as the one line and exit code 2 that every escapade command gives bad input.
inline bool parse(CLI::App& app, int argc, char** argv, const char* name, int& exit_code) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    exit_code = app.exit(e);
    return false;
  } catch (const CLI::CallForVersion& e) {
    exit_code = app.exit(e);
    return false;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    exit_code = 2;
    return false;
  }
  return true;
}

}  // namespace escapade::cli
