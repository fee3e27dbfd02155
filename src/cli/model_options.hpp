#pragma once
// The model's parameters as command-line options, the same in every escapade command.
#include "escapade/model/duffing.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace escapade::cli {

inline void add_model_options(CLI::App& app, Duffing& model) {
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
