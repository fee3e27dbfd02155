#pragma once
// What every escapade command shares: the model by kind (--system, or the kind of --model FILE)
// with its parameters as options, the frequency in Hz, parsing with one-line errors, and the
// watcher that draws progress and turns a signal into a stop at the run's next safe point.
#include "escapade/core/progress.hpp"
#include "escapade/io/atomic_file.hpp"
#include "escapade/io/records.hpp"
#include "escapade/io/text.hpp"
#include "escapade/models/registry.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace escapade::cli {

// ---- numbers --------------------------------------------------------------------------------------

// A value quoted in a message: at most 40 characters, control characters escaped.
inline std::string quote_value(const std::string& s) { return "'" + quote_for_message(s) + "'"; }

// An integer written in decimal (no octal or hex prefix, no sign for a count), not empty.
inline CLI::Validator decimal_integer(bool allow_sign) {
  return CLI::Validator(
      [allow_sign](std::string& s) -> std::string {
        std::size_t i = (allow_sign && !s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
        if (s.size() <= i) return "needs an integer, not " + quote_value(s);
        for (std::size_t k = i; k < s.size(); ++k)
          if (s[k] < '0' || s[k] > '9')
            return std::string("needs a decimal integer") + (allow_sign ? "" : " >= 0") + ", not " + quote_value(s);
        while (s.size() > i + 1 && s[i] == '0') s.erase(i, 1);  // 010 is ten, not eight
        return "";
      },
      "INT");
}

// A finite real number, not empty.
inline CLI::Validator finite_number() {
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

// An option holding a number, checked as above before CLI11 converts it.
template <class T>
CLI::Option* add_number(CLI::App& app, const std::string& name, T& value, const std::string& help) {
  CLI::Option* o = app.add_option(name, value, help);
  if constexpr (std::is_integral_v<T>) {
    o->transform(decimal_integer(std::is_signed_v<T>));  // transform: it strips leading zeros
  } else {
    o->check(finite_number());
  }
  return o;
}

// ---- the model ----------------------------------------------------------------------------------

inline nlohmann::json read_json_file(const std::string& path, const std::string& option) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CLI::ValidationError(option, "cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parse_json(text.str(), path);  // the whole file: trailing content is an error
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError(option, e.what());
  }
}

// The system's kind from the arguments: --system KIND, else the kind of the --model file, else
// "duffing". Read before the options are set up, since they are the chosen model's parameters.
inline std::string system_kind(int argc, char** argv) {
  std::string kind, model;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name, std::string& out) {
      const std::string flag = name, eq = flag + "=";
      if (a == flag && i + 1 < argc) out = argv[i + 1];
      if (a.rfind(eq, 0) == 0) out = a.substr(eq.size());
    };
    value("--system", kind);
    value("--model", model);
  }
  if (!kind.empty()) return kind;
  if (!model.empty()) {
    try {
      return model_kind(read_json_file(model, "--model"));
    } catch (const std::exception&) {
      return Duffing::kind;  // the option itself reports the problem when it is parsed
    }
  }
  return Duffing::kind;
}

// --system, --model FILE and one option per parameter of S; the single options override the file.
template <class S>
void add_model_options(CLI::App& app, S& model) {
  app.add_option("--system")
      ->description("the model: " + model_kinds() + " (default duffing)")
      ->check(CLI::IsMember([] {
        std::vector<std::string> kinds;
        for_each_model([&](auto tag) { kinds.push_back(decltype(tag)::type::kind); });
        return kinds;
      }()));
  // First, so that the file's values are set before the single-parameter options override them.
  app.add_option_function<std::string>(
         "--model",
         [&model](const std::string& path) {
           try {
             model = model_from_json<S>(read_json_file(path, "--model"), path, model);
           } catch (const std::invalid_argument& e) {
             throw CLI::ValidationError("--model", e.what());
           }
         },
         "JSON with the model (any escapade output, or sysid's); the options below override it");
  for (const Parameter<S>& p : S::parameters) {
    const std::string name = p.name;
    add_number(app, name == "F" ? "-F,--forcing,--F" : "--" + name, model.*p.member, p.help);
  }
}

// "kind: eta = 0.009, alpha = 1, ..." for the first line of a command's report.
template <class S>
std::string describe(const S& model) {
  std::string out = std::string(S::kind) + ":";
  for (std::size_t i = 0; i < S::parameters.size(); ++i) {
    char value[64];
    std::snprintf(value, sizeof value, "%s %s = %g", i ? "," : "", S::parameters[i].name, model.*S::parameters[i].member);
    out += value;
  }
  return out;
}

// The files a run reads: the --model file when given (an output must not overwrite it).
inline std::vector<std::string> model_inputs(const CLI::App& app) {
  const CLI::Option* o = app.get_option_no_throw("--model");
  if (!o || o->count() == 0) return {};
  return {o->results().back()};
}

// --frequency-hz and --fn: when given, Omega = f / f_n (after parsing, see apply_frequency).
struct Frequency {
  double hz = 0.0;
  double fn = 20.0;
  CLI::Option* option = nullptr;
};
inline void add_frequency_options(CLI::App& app, Frequency& f) {
  f.option = add_number(app, "--frequency-hz", f.hz, "forcing frequency in Hz: Omega = f / fn (instead of --Omega)")
                 ->excludes(app.get_option("--Omega"));
  add_number(app, "--fn", f.fn, "natural frequency in Hz (f = Omega fn)");
}
template <class S>
void apply_frequency(const Frequency& f, S& model) {
  if (!(f.fn > 0.0) || !std::isfinite(f.fn)) throw std::invalid_argument("--fn must be a positive number of Hz");
  if (f.option && f.option->count() > 0) {
    if (!(f.hz > 0.0) || !std::isfinite(f.hz)) throw std::invalid_argument("--frequency-hz must be a positive number of Hz");
    model.Omega = f.hz / f.fn;
  }
}

// ---- parsing and the run ------------------------------------------------------------------------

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

// run(ModelTag<S>{}) for the system the arguments name; any exception is one line and exit 2.
template <class Run>
int main_for_system(int argc, char** argv, const char* name, Run&& run) {
  try {
    const std::string kind = system_kind(argc, argv);
    return with_model_kind<int>(kind, run);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return 2;
  }
}

// ---- progress and signals -----------------------------------------------------------------------

// For a command that cannot stop part-way: on INT, TERM or HUP, remove every output's temporary
// and end with 128 + the signal's number (the default action, raised again).
extern "C" inline void remove_temporaries_and_reraise(int s) {
  remove_temporaries();
  std::signal(s, SIG_DFL);
  std::raise(s);
}
inline void remove_temporaries_on_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, remove_temporaries_and_reraise);
}

inline std::atomic<int>& caught_signal() {
  static std::atomic<int> signal{0};
  return signal;
}
extern "C" inline void remember_signal(int s) { caught_signal() = s; }

// Interrupt, termination and hang-up stop a run at its next safe point; the command then writes
// what was done and exits 128 + the signal's number (interrupted_exit_code).
inline void catch_stop_signals() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, remember_signal);
}
// The exit of a run that stopped part-way: 128 + the signal that stopped it (130 when none did).
inline int interrupted_exit_code() { return caught_signal() ? 128 + caught_signal() : 130; }

inline void draw_progress(double fraction, double seconds) {
  const int bar = int(30 * fraction);
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  %6.0f s elapsed, ~%.0f s left ", bar, "##############################",
               30 - bar, "", 100 * fraction, seconds, fraction > 0 ? seconds * (1 - fraction) / fraction : 0.0);
  std::fflush(stderr);
}
inline void clear_progress() { std::fprintf(stderr, "\r%80s\r", ""); }

// Watches a run from its own thread: passes a caught signal on to the run (a handler may only set
// a flag), stops it for a checkpoint every `stop_every` seconds (0: never) and, on a terminal,
// redraws the progress line twice a second.
class Watcher {
 public:
  Watcher(Progress& p, bool show, double stop_every = 0.0)
      : p_(p), show_(show && ::isatty(STDERR_FILENO)), stop_every_(stop_every), thread_([this] { loop(); }) {}
  Watcher(const Watcher&) = delete;
  Watcher& operator=(const Watcher&) = delete;
  ~Watcher() {
    stop_ = true;
    thread_.join();
    if (caught_signal()) p_.cancel = true;
    if (show_) clear_progress();
  }

 private:
  void loop() {
    const auto t0 = std::chrono::steady_clock::now();
    for (int tick = 1; !stop_; ++tick) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (caught_signal() || (stop_every_ > 0.0 && elapsed >= stop_every_)) p_.cancel = true;
      if (!show_ || tick % 25 != 0) continue;
      draw_progress(p_.fraction(), elapsed);
    }
  }
  Progress& p_;
  const bool show_;
  const double stop_every_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it starts once the members it reads exist
};

// Calls `f` every `seconds` (0: never) on its own thread until destroyed: escape_rate's checkpoints,
// written while the runs go on. A failing call is reported once on stderr; the run goes on.
class Every {
 public:
  Every(const char* command, double seconds, std::function<void()> f)
      : command_(command), seconds_(seconds), f_(std::move(f)), thread_([this] { loop(); }) {}
  Every(const Every&) = delete;
  Every& operator=(const Every&) = delete;
  ~Every() {
    stop_ = true;
    thread_.join();
  }

 private:
  void loop() {
    if (!(seconds_ > 0.0)) return;
    auto last = std::chrono::steady_clock::now();
    bool warned = false;
    while (!stop_) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() < seconds_) continue;
      try {
        f_();
      } catch (const std::exception& e) {
        if (!warned) std::fprintf(stderr, "%s: warning: %s (the run goes on)\n", command_, e.what());
        warned = true;
      }
      last = std::chrono::steady_clock::now();
    }
  }
  const char* const command_;
  const double seconds_;
  const std::function<void()> f_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it starts once the members it reads exist
};

}  // namespace escapade::cli
