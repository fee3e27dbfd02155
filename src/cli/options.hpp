#pragma once
// The command line's options, one way for every command: numbers checked in --help's words
// (decimal, finite, not empty), the --model file and the system kind it names, the frequency in Hz,
// and CLI11's errors as the one line and exit code 2 every command gives bad input.
#include "escapade/models/units.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <limits>
#include <string>
#include <type_traits>
#include <vector>

namespace escapade::cli {

// A value quoted in a message: at most 40 characters, control characters escaped.
std::string quote_value(const std::string& s);

// An integer written in decimal (no octal or hex prefix, no '+', '-' only where negative values
// mean something), not empty, within [-max - 1, max] (never saturated to the type's bound).
CLI::Validator decimal_integer(bool allow_sign, unsigned long long max);

// A finite real number in decimal notation, not empty.
CLI::Validator finite_number();

// A file path, not empty ("" would name no file, or a hidden one in the working folder).
CLI::Validator file_path();

// An option holding a number, checked as above before CLI11 converts it.
template <class T>
CLI::Option* add_number(CLI::App& app, const std::string& name, T& value, const std::string& help) {
  CLI::Option* o = app.add_option(name, value, help);
  if constexpr (std::is_integral_v<T>) {
    o->transform(decimal_integer(std::is_signed_v<T>, (unsigned long long)std::numeric_limits<T>::max()));  // strips leading zeros
  } else {
    o->check(finite_number());
  }
  return o;
}

// A JSON file read whole; CLI::ValidationError naming `option` when it cannot be read or parsed.
nlohmann::json read_json_file(const std::string& path, const std::string& option);

// The --model file, read once (a pipe can be read only once) before the options are set up: its
// JSON, or why it could not be read, which the option reports when it is parsed.
struct ModelFile {
  std::string path;  // "": no --model
  nlohmann::json json;
  std::string error;
  // The JSON of the file the option names: this one's, or (another path) read now.
  nlohmann::json read(const std::string& path) const;
};
ModelFile model_file(int argc, char** argv);

// The system's kind from the arguments: --system KIND, else the kind of the --model file, else
// "duffing". Read before the options are set up, since they are the chosen model's parameters.
std::string system_kind(int argc, char** argv, const ModelFile& file);

// The files a run reads: the --model file when given (an output must not overwrite it).
std::vector<std::string> model_inputs(const CLI::App& app);

// --frequency-hz and --fn: when given, Omega = f / f_n (after parsing, see apply_frequency).
struct Frequency {
  double hz = 0.0;
  double fn = default_f_n;
  CLI::Option* option = nullptr;
};
void add_frequency_options(CLI::App& app, Frequency& f);
// Omega = hz / fn when --frequency-hz was given; std::invalid_argument on a frequency not positive.
void apply_frequency(const Frequency& f, double& Omega);

// Parses; false with exit_code set on --help, --version (0) or an error (one line, 2).
bool parse(CLI::App& app, int argc, char** argv, const char* name, int& exit_code);

}  // namespace escapade::cli
