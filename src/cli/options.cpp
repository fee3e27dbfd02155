#include "options.hpp"

#include "escapade/io/input_file.hpp"
#include "escapade/io/json.hpp"
#include "escapade/io/model_json.hpp"
#include "escapade/io/text.hpp"
#include "escapade/models/duffing.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace escapade::cli {

std::string quote_value(const std::string& s) { return "'" + quote_for_message(s) + "'"; }

CLI::Validator decimal_integer(bool allow_sign, unsigned long long max) {
  return CLI::Validator(
      [allow_sign, max](std::string& s) -> std::string {
        const std::size_t i = (allow_sign && !s.empty() && s[0] == '-') ? 1 : 0;
        if (s.size() <= i) return "needs an integer, not " + quote_value(s);
        for (std::size_t k = i; k < s.size(); ++k)
          if (s[k] < '0' || s[k] > '9')
            return std::string("needs a decimal integer") + (allow_sign ? "" : " >= 0") + ", not " + quote_value(s);
        while (s.size() > i + 1 && s[i] == '0') s.erase(i, 1);  // 010 is ten, not eight
        const std::string bound = std::to_string(max), digits = s.substr(i);
        // Compared as digit strings: -max - 1 has the digits of max + 1, which only a signed type allows.
        const bool over = digits.size() > bound.size() || (digits.size() == bound.size() && digits > bound);
        const std::string next = std::to_string(max + 1);
        const bool lowest = i == 1 && digits == next;
        if (over && !lowest) return "needs an integer of at most " + bound + ", not " + quote_value(s);
        return "";
      },
      "INT");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty()) return "needs a number, not an empty value";
        // Decimal notation only (strtod would also take hex, "0x10", and "infinity").
        if (s.find_first_not_of("0123456789+-.eE") != std::string::npos) {
          const bool inf_or_nan = s.find_first_of("iInN") != std::string::npos;
          return std::string(inf_or_nan ? "needs a finite number" : "needs a decimal number") + ", not " + quote_value(s);
        }
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(s.c_str(), &end);
        if (end == s.c_str() || *end != '\0') return "needs a number, not " + quote_value(s);
        if (!std::isfinite(v) || errno == ERANGE) return "needs a finite number, not " + quote_value(s);
        return "";
      },
      "NUMBER");
}

CLI::Validator file_path() {
  return CLI::Validator([](std::string& s) -> std::string { return s.empty() ? "needs a file path, not an empty value" : ""; },
                        "PATH");
}

nlohmann::json read_json_file(const std::string& path, const std::string& option) {
  try {
    return parse_json(read_input_file(path), quote_for_message(path, 200));  // the whole file: trailing content is an error
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

namespace {
// The value the arguments give an option (--name VALUE or --name=VALUE; the last one), or "".
std::string option_value(int argc, char** argv, const std::string& name) {
  std::string value;
  const std::string eq = name + "=";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == name && i + 1 < argc) value = argv[i + 1];
    if (a.rfind(eq, 0) == 0) value = a.substr(eq.size());
  }
  return value;
}
}  // namespace

ModelFile model_file(int argc, char** argv) {
  ModelFile file;
  file.path = option_value(argc, argv, "--model");
  if (file.path.empty()) return file;
  try {
    file.json = read_json_file(file.path, "--model");
  } catch (const CLI::ValidationError& e) {
    file.error = e.what();
  }
  return file;
}

nlohmann::json ModelFile::read(const std::string& path_given) const {
  if (path_given != path) return read_json_file(path_given, "--model");
  if (!error.empty()) throw CLI::ValidationError(error);
  return json;
}

std::string system_kind(int argc, char** argv, const ModelFile& file) {
  const std::string kind = option_value(argc, argv, "--system");
  if (!kind.empty()) return kind;
  if (!file.path.empty() && file.error.empty()) {
    try {
      return model_kind(file.json);
    } catch (const std::exception&) {
      return Duffing::kind;  // the option itself reports the problem when it is parsed
    }
  }
  return Duffing::kind;
}

std::vector<std::string> model_inputs(const CLI::App& app) {
  const CLI::Option* o = app.get_option_no_throw("--model");
  if (!o || o->count() == 0) return {};
  return {o->results().back()};
}

void add_frequency_options(CLI::App& app, Frequency& f) {
  f.option = add_number(app, "--frequency-hz", f.hz, "forcing frequency in Hz: Omega = f / fn (instead of --Omega)")
                 ->excludes(app.get_option("--Omega"));
  add_number(app, "--fn", f.fn, "natural frequency in Hz (f = Omega fn)");
}

void apply_frequency(const Frequency& f, double& Omega) {
  if (!(f.fn > 0.0) || !std::isfinite(f.fn)) throw std::invalid_argument("--fn must be a positive number of Hz");
  if (f.option && f.option->count() > 0) {
    if (!(f.hz > 0.0) || !std::isfinite(f.hz)) throw std::invalid_argument("--frequency-hz must be a positive number of Hz");
    Omega = f.hz / f.fn;
  }
}

bool parse(CLI::App& app, int argc, char** argv, const char* name, int& exit_code) {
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
