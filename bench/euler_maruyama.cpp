// Throughput of the Monte Carlo kernel on the paper's problem (Omega = 0.9, sigma = 0.0045,
// dt = 1e-4, from the high attractor): nanoseconds per Euler-Maruyama step per trajectory with 1
// and 2 threads, and the normal generation alone. Prints JSON lines for bench/compare.py.
#include "escapade/mc/ensemble.hpp"
#include "escapade/models/duffing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace escapade;

namespace {

template <class F>
double median_seconds(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint32_t trials = argc > 1 ? std::uint32_t(std::atoi(argv[1])) : 64;
  const std::int64_t periods = argc > 2 ? std::atoll(argv[2]) : 10;
  const int repeats = 5;
  const EscapeProblem<Duffing> problem = make_escape_problem(Duffing{});
  for (int threads : {1, 2}) {
    EnsembleSettings s;
    s.sigma = 0.0045;
    s.scheme = "euler-maruyama";
    s.dt = 1e-4;
    s.trials = trials;
    s.periods = periods;
    s.threads = threads;
    std::int64_t steps = 0;
    const double seconds = median_seconds(repeats, [&] {
      const EnsembleRun run = run_ensemble(problem, s);
      steps = 0;
      for (const TrialResult& t : run.trials) steps += t.periods * run.grid.steps_per_period;
    });
    std::printf("{\"method\": \"escapade\", \"what\": \"em_step\", \"threads\": %d, \"ns\": %.4f, \"trajectories\": %u, \"steps\": %lld}\n",
                threads, 1e9 * seconds / double(steps), trials, (long long)steps);
  }
  // Every scheme's cost per step per trajectory on the same work (the paper's dt, 64 trials), beside
  // the explicit scheme's: the normals a step draws are most of it.
  for (int threads : {1, 2}) {
    for (const char* scheme : {"euler-maruyama", "semi-implicit-euler-maruyama", "ou-strang", "baoab"}) {
      EnsembleSettings s;
      s.sigma = 0.0045;
      s.dt = 1e-4;
      s.scheme = scheme;
      s.trials = trials;
      s.periods = periods;
      s.threads = threads;
      std::int64_t steps = 0;
      const double seconds = median_seconds(repeats, [&] {
        const EnsembleRun run = run_ensemble(problem, s);
        steps = 0;
        for (const TrialResult& t : run.trials) steps += t.periods * run.grid.steps_per_period;
      });
      std::printf("{\"method\": \"escapade\", \"what\": \"scheme_step\", \"scheme\": \"%s\", \"threads\": %d, \"ns\": %.4f}\n",
                  scheme, threads, 1e9 * seconds / double(steps));
    }
  }
  // The normals alone, in the kernel's blocks of noise_lanes trials and 256 steps.
  constexpr int lanes = noise_lanes;
  const int blocks = 64, chunks = 2000;
  for (int threads : {1, 2}) {
    const double seconds = median_seconds(repeats, [&] {
#pragma omp parallel for num_threads(threads) schedule(static)
      for (int b = 0; b < blocks; ++b) {
        std::uint32_t trial[lanes], period[lanes] = {};
        for (int l = 0; l < lanes; ++l) trial[l] = std::uint32_t(b * lanes + l);
        alignas(64) static thread_local double z[256 * lanes];
        double sink = 0;
        for (int c = 0; c < chunks; ++c) {
          fill_normals<lanes>(1, trial, period, Stream::sde, std::uint32_t(c) * 64, 64, z);
          sink += z[c % (256 * lanes)];
        }
        if (sink == 12345.678) std::printf("%g", sink);  // keeps the work observable
      }
    });
    const double normals = double(blocks) * chunks * 256 * lanes;
    std::printf("{\"method\": \"escapade\", \"what\": \"normal\", \"threads\": %d, \"ns\": %.4f}\n", threads,
                1e9 * seconds / normals);
  }
  return 0;
}
