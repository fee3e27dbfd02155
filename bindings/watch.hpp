#pragma once
// A long C++ run from Python: the work runs on its own thread without the GIL, while the calling
// thread waits in short slices, taking the GIL only between them to run Python's signal handlers
// (Ctrl-C can only be seen there: CPython runs handlers in the main thread, with the GIL) and to
// report progress. On an exception from a handler (KeyboardInterrupt) the run is asked to stop
// through its cancel flag, finished, and the exception raised.
#include "escapade/core/progress.hpp"

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

namespace escapade::bindings {

namespace py = pybind11;

// Runs work() and returns its value. The work reports into `watch` (done of total, the library's
// one progress mechanism) and stops when its cancel flag is set; `progress`, when not None, is
// called as progress(done, total) a few times a second and once at the end. Call with the GIL held.
template <class Work>
auto watched(Work&& work, Progress& watch, const py::object& progress) -> decltype(work()) {
  using Result = decltype(work());
  Result result{};
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable cv;
  bool finished = false;
  std::optional<py::error_already_set> interrupt;  // what a signal handler (or the callback) raised
  auto report = [&] {
    if (!progress.is_none()) progress(watch.done.load(), watch.total.load());
  };
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        result = work();
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(m);
      finished = true;
      cv.notify_one();
    });
    std::unique_lock<std::mutex> lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return finished; })) {
      lock.unlock();
      {
        py::gil_scoped_acquire gil;
        if (!interrupt && PyErr_CheckSignals() != 0) {
          interrupt.emplace();  // takes the pending Python exception
          watch.cancel = true;
        }
        if (!interrupt) {
          try {
            report();
          } catch (py::error_already_set& e) {  // a failing callback stops the run like Ctrl-C
            interrupt.emplace(std::move(e));
            watch.cancel = true;
          }
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (interrupt) throw std::move(*interrupt);
  if (failure) std::rethrow_exception(failure);
  report();
  return result;
}

}  // namespace escapade::bindings

namespace escapade::bindings {
// A run with nothing to report but Ctrl-C to heed: shorter runs finish before they stop.
template <class Work>
auto watched(Work&& work) -> decltype(work()) {
  Progress p;
  return watched(std::forward<Work>(work), p, pybind11::none());
}
}  // namespace escapade::bindings
