#pragma once
// One input through the parsers a user's files reach (the sweep CSV of sysid, the model JSON of
// --model, escape_mc's checkpoint of --resume): accepted with finite values, or refused with one
// clean line. Shared by the seeded
// fuzz test in the suite and the libFuzzer target for longer runs.
#include "escapade/io/checkpoint.hpp"
#include "escapade/io/json.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/models/duffing.hpp"
#include "escapade/sysid/sweep_data.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace escapade::fuzz {

struct Outcome {
  bool accepted = false;
  std::string problem;  // empty when the outcome is a correct one
};

// A refusal is correct when it is one line of reasonable length.
inline std::string check_message(const std::string& what) {
  if (what.empty()) return "an empty error message";
  if (what.find_first_of("\n\r") != std::string::npos) return "a message over several lines: " + what.substr(0, 200);
  if (what.size() > 600) return "a message of " + std::to_string(what.size()) + " characters";
  return "";
}

inline Outcome parse_sweep(const std::string& bytes) {
  std::istringstream in(bytes);
  try {
    const SweepData d = read_sweep_csv(in, "fuzz.csv");
    const std::size_t n = d.omega.size();
    if (d.amplitude.size() != n || d.sign.size() != n) return {true, "columns of different lengths"};
    for (std::size_t i = 0; i < n; ++i) {
      if (!(std::isfinite(d.omega[i]) && d.omega[i] > 0.0)) return {true, "a frequency not finite and positive"};
      if (!(std::isfinite(d.amplitude[i]) && d.amplitude[i] >= 0.0)) return {true, "an amplitude not finite and >= 0"};
      if (d.sign[i] != 1 && d.sign[i] != -1) return {true, "a branch sign not +-1"};
    }
    if (!(std::isfinite(d.a_p) && d.a_p > 0.0)) return {true, "a_p not finite and positive"};
    return {true, ""};
  } catch (const std::invalid_argument& e) {
    return {false, check_message(e.what())};
  } catch (const std::exception& e) {
    return {false, std::string("not an invalid_argument: ") + e.what()};
  }
}

inline Outcome parse_model(const std::string& bytes) {
  try {
    const nlohmann::json record = parse_json(bytes, "fuzz.json");  // as --model reads its file
    const Duffing m = model_from_json<Duffing>(record, "fuzz.json", Duffing{}, true);
    for (double v : {m.eta, m.alpha, m.beta, m.F, m.Omega, m.gamma, m.delta})
      if (!std::isfinite(v)) return {true, "a parameter not finite"};
    return {true, ""};
  } catch (const std::invalid_argument& e) {
    return {false, check_message(e.what())};
  } catch (const std::exception& e) {
    return {false, std::string("not an invalid_argument: ") + e.what()};
  }
}

// The settings of the checkpoint below: 4 trials of a 10-period horizon, two-dimensional states.
inline nlohmann::json checkpoint_settings() {
  return {{"trials", 4}, {"first_trial", 0}, {"periods", 10}, {"sigma", 0.004}, {"scheme", "ou-strang"}};
}

// A valid escape_mc checkpoint of those settings: two trials finished, two to run (one fresh).
inline std::string valid_checkpoint() {
  SectionPoint a(2), b(2), c(2);
  a << 0.1, -0.2;
  b << 0.4, 0.05;
  c << -0.3, 0.25;
  const std::vector<TrialResult> finished = {{0, escapade::Outcome::escaped, 3, a}, {2, escapade::Outcome::censored, 10, b}};
  const std::vector<TrialStart> pending = {{1, 0, {}}, {3, 7, c}};
  return trial_checkpoint_json("escape_mc", checkpoint_settings(), finished, pending).dump();
}

// A checkpoint as --resume reads it; accepted only with every trial once and finite states.
inline Outcome parse_checkpoint(const std::string& bytes) {
  try {
    const nlohmann::json record = parse_json(bytes, "fuzz.checkpoint");
    std::vector<TrialResult> finished;
    std::vector<TrialStart> pending;
    read_trial_checkpoint(record, "escape_mc", checkpoint_settings(), "fuzz.checkpoint", 2, finished, pending);
    if (finished.size() + pending.size() != 4) return {true, "not every trial once"};
    for (const TrialResult& r : finished)
      for (int i = 0; i < r.point.size(); ++i)
        if (!std::isfinite(r.point[i])) return {true, "a state not finite"};
    return {true, ""};
  } catch (const std::invalid_argument& e) {
    return {false, check_message(e.what())};
  } catch (const std::exception& e) {
    return {false, std::string("not an invalid_argument: ") + e.what()};
  }
}

}  // namespace escapade::fuzz
