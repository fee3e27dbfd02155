#pragma once
// Where a run takes its work items from (the ensemble's trials, the basins' grid points, the
// splitting's runs): source(n) hands out the n consecutive items from the one it returns (at or
// past the end: none left). Called from any thread. An empty source: the run counts its items
// itself; the *_mpi commands give one counter that their processes share.
#include <atomic>
#include <cstdint>
#include <functional>

namespace escapade {

using WorkSource = std::function<std::int64_t(std::int64_t n)>;

// The most OpenMP threads a run takes over its items: more than the machine's cores only
// oversubscribe it, and thousands of stacks can exhaust a memory limit part-way (results do not
// depend on the count).
inline constexpr int max_threads = 256;

// The first of the next n items: from `source` when given, else from `local`.
inline std::int64_t claim(const WorkSource& source, std::atomic<std::int64_t>& local, std::int64_t n = 1) {
  return source ? source(n) : local.fetch_add(n, std::memory_order_relaxed);
}

}  // namespace escapade
