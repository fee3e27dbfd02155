#pragma once
// A measured (or simulated) frequency sweep, the input of system identification.
//
// The CSV: lines starting with '#' are comments; the first other line is a header naming the
// columns (any order, case-insensitive, extra columns ignored):
//   f_hz or omega     the forcing frequency, in Hz (divided by f_n) or nondimensional
//   amplitude         the first-harmonic amplitude, in any unit (divided by a_p)
//   branch            "high" or "low": the response branch of the sample, or else
//   direction         "down" or "up": the sweep the sample belongs to, with an optional
//   order             the sample's position in time (default: the row order)
// With direction, each sweep of a softening oscillator starts on its natural branch (down: high,
// up: low) and changes branch at its largest jump between consecutive samples, when that jump is
// at least a quarter of the amplitude range. Every row must give every column it names; a
// malformed file is rejected whole, with its name, the line and the reason.
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace escapade {

struct SweepReadOptions {
  double f_n = 20.0;  // Hz: Omega = f / f_n
  double a_p = 0.0;   // amplitude scale: A = a / a_p; 0 takes the largest amplitude (the paper's choice)
  int minimum_samples = 3;  // fewer than the parameters to fit is an error
};

// A branch change seen between two consecutive samples of one sweep: the model's fold must lie
// between their frequencies.
struct SweepJump {
  double omega_before = 0.0, omega_after = 0.0;
  int from_sign = +1;  // +1: off the high branch (a down sweep's jump-down), -1: off the low one
};

struct SweepData {
  std::vector<double> omega;       // nondimensional frequency
  std::vector<double> amplitude;   // A = a / a_p
  std::vector<int> sign;           // the paper's s_i: +1 high branch, -1 low branch
  double a_p = 0.0;
  double f_n = 20.0;
  std::string source;
  bool branches_from_direction = false;
  std::vector<SweepJump> jumps;  // known only when the branches come from the sweep direction
};

struct SweepFormatError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

SweepData read_sweep_csv(std::istream& in, const std::string& source, const SweepReadOptions& options = {});
SweepData read_sweep_csv(const std::string& path, const SweepReadOptions& options = {});

// The branch signs of samples of one softening sweep in time order ("down" starts high, "up" low).
std::vector<int> branches_from_sweep(const std::vector<double>& amplitude, const std::string& direction);

}  // namespace escapade
