#pragma once
// A command's run, one way for every command: the model the arguments name with any error as one
// line and exit 2; signals as a stop at the run's next safe point (or, for a command that cannot
// stop part-way, its temporaries removed); and one ticker thread that passes a signal on to the
// run, calls a periodic task (a checkpoint) and draws the progress line.
#include "escapade/core/progress.hpp"
#include "escapade/models/registry.hpp"
#include "options.hpp"

#include <atomic>
#include <cstdio>
#include <exception>
#include <functional>
#include <thread>

namespace escapade::cli {

// run(ModelTag<S>{}, model_file) for the system the arguments name; any exception is one line and exit 2.
template <class Run>
int main_for_system(int argc, char** argv, const char* name, Run&& run) {
  try {
    const ModelFile file = model_file(argc, argv);
    const std::string kind = system_kind(argc, argv, file);
    return with_model_kind<int>(kind, [&](auto tag) { return run(tag, file); });
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", name, e.what());
    return 2;
  }
}

// For a command that cannot stop part-way: on INT, TERM or HUP, remove every output's temporary
// and end with 128 + the signal's number (the default action, raised again). A signal the process
// was started with ignored (nohup) stays ignored.
void remove_temporaries_on_signals();

// Interrupt, termination and hang-up stop a run at its next safe point; the command then writes
// what was done and exits 128 + the signal's number (interrupted_exit_code). A signal the process
// was started with ignored (nohup) stays ignored.
void catch_stop_signals();
// The signal caught since catch_stop_signals (0: none).
int caught_signal();
// The exit of a run that stopped part-way: 128 + the signal that stopped it (130 when none did).
int interrupted_exit_code();

// How a run shows its progress on stderr: on a terminal a line redrawn twice a second; otherwise
// (a batch job's log, as under SLURM) a line of its own every `line_every` seconds.
struct ProgressDisplay {
  bool on = true;
  double line_every = 30.0;
  // This display where `shown` (the MPI rank that reports), none elsewhere.
  ProgressDisplay only_if(bool shown) const { return {on && shown, line_every}; }
};
// --no-progress and --progress-every SECONDS.
void add_progress_options(CLI::App& app, ProgressDisplay& display);

// A run's one polling thread, from construction to destruction: every 20 ms it passes a caught
// signal on to `progress` (cancel); every `every` seconds (0: never) it calls `task` (a failing
// call is reported once on stderr, prefixed by `command`, and the run goes on); it shows the
// progress as `display` says.
class Ticker {
 public:
  Ticker(const char* command, Progress* progress, const ProgressDisplay& display, double every = 0.0,
         std::function<void()> task = {});
  Ticker(const Ticker&) = delete;
  Ticker& operator=(const Ticker&) = delete;
  ~Ticker();

 private:
  void loop();
  const char* const command_;
  Progress* const progress_;
  const bool show_;         // the redrawn line, on a terminal
  const double line_every_;  // a line every so many seconds, off a terminal (0: none)
  const double every_;
  const std::function<void()> task_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it starts once the members it reads exist
};

// The task of a Ticker that stops the run (cancels `progress`) when its period has passed:
// escape_mc's checkpoints, written between rounds.
inline std::function<void()> stop_run(Progress& progress) {
  return [&progress] { progress.cancel = true; };
}

}  // namespace escapade::cli
