#include "run.hpp"

#include "escapade/io/atomic_file.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>

namespace escapade::cli {

namespace {

std::atomic<int> last_signal{0};

extern "C" void remember_signal(int s) { last_signal = s; }

extern "C" void remove_temporaries_and_reraise(int s) {
  remove_temporaries();
  std::signal(s, SIG_DFL);
  std::raise(s);
}

// Installs `handler` for INT, TERM and HUP, except where the signal is ignored already.
void handle_stop_signals(void (*handler)(int)) {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    std::signal(s, handler);
  }
}

void draw_progress(double fraction, double seconds) {
  const int bar = int(30 * fraction);
  std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  %6.0f s elapsed, ~%.0f s left ", bar, "##############################",
               30 - bar, "", 100 * fraction, seconds, fraction > 0 ? seconds * (1 - fraction) / fraction : 0.0);
  std::fflush(stderr);
}
void clear_progress() { std::fprintf(stderr, "\r%80s\r", ""); }

void progress_line(const char* command, double fraction, double seconds) {
  std::fprintf(stderr, "%s: %.1f%% done, %.0f s elapsed, ~%.0f s left\n", command, 100 * fraction, seconds,
               fraction > 0 ? seconds * (1 - fraction) / fraction : 0.0);
  std::fflush(stderr);
}

}  // namespace

void remove_temporaries_on_signals() { handle_stop_signals(remove_temporaries_and_reraise); }
void catch_stop_signals() { handle_stop_signals(remember_signal); }
int caught_signal() { return last_signal; }
int interrupted_exit_code() { return last_signal ? 128 + last_signal : 130; }

void add_progress_options(CLI::App& app, ProgressDisplay& display) {
  app.add_flag("!--no-progress", display.on, "no progress on stderr");
  add_number(app, "--progress-every", display.line_every,
             "seconds between progress lines when stderr is not a terminal (a batch job's log)")
      ->check(CLI::PositiveNumber);
}

Ticker::Ticker(const char* command, Progress* progress, const ProgressDisplay& display, double every,
               std::function<void()> task)
    : command_(command),
      progress_(progress),
      show_(display.on && progress && ::isatty(STDERR_FILENO)),
      line_every_(display.on && progress && !::isatty(STDERR_FILENO) ? display.line_every : 0.0),
      every_(every),
      task_(std::move(task)),
      thread_([this] { loop(); }) {}

Ticker::~Ticker() {
  stop_ = true;
  thread_.join();
  if (caught_signal() && progress_) progress_->cancel = true;
  if (show_) clear_progress();
}

void Ticker::loop() {
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0, last_line = t0;
  bool warned = false;
  for (int tick = 1; !stop_; ++tick) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto now = std::chrono::steady_clock::now();
    if (caught_signal() && progress_) progress_->cancel = true;
    if (every_ > 0.0 && task_ && std::chrono::duration<double>(now - last).count() >= every_) {
      try {
        task_();
      } catch (const std::exception& e) {
        if (!warned) std::fprintf(stderr, "%s: warning: %s (the run goes on)\n", command_, e.what());
        warned = true;
      }
      last = std::chrono::steady_clock::now();
    }
    if (show_ && tick % 25 == 0) draw_progress(progress_->fraction(), std::chrono::duration<double>(now - t0).count());
    if (line_every_ > 0.0 && std::chrono::duration<double>(now - last_line).count() >= line_every_) {
      progress_line(command_, progress_->fraction(), std::chrono::duration<double>(now - t0).count());
      last_line = now;
    }
  }
}

}  // namespace escapade::cli
