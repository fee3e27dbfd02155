#pragma once
// What a long run shares with whoever watches it (a command's progress line, Python's bar and
// Ctrl-C): work done out of a total, in the run's own unit, and a flag that asks the run to stop
// at its next safe point. The one progress mechanism of escapade: every long run takes a Progress*.
#include <algorithm>
#include <atomic>
#include <cstdint>

namespace escapade {

struct Progress {
  std::atomic<std::int64_t> done{0};
  std::atomic<std::int64_t> total{0};  // 0: not known yet
  std::atomic<bool> cancel{false};

  bool cancelled() const { return cancel.load(std::memory_order_relaxed); }
  void add(std::int64_t n) { done.fetch_add(n, std::memory_order_relaxed); }
  double fraction() const {
    const std::int64_t t = total.load();
    return t > 0 ? std::min(1.0, double(done.load()) / double(t)) : 0.0;
  }
};

}  // namespace escapade
