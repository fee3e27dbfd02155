// The run-time model's cost beside the compiled one's: the paper's problem (Omega = 0.9, sigma =
// 0.0045, 2048 steps a period, where the explicit schemes are stable too, from the high attractor)
// as Duffing and as the same equation written at run time (models/polynomial.hpp), every scheme,
// 1 and 2 threads, alternated in one process; and whether the two runs' trials have the same
// outcomes and escape periods. Prints JSON lines with the ratio.
#include "escapade/io/model_json.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/models/registry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace escapade;

namespace {

template <class S>
double ns_per_step(const EscapeProblem<S>& problem, const EnsembleSettings& s, std::vector<TrialResult>& trials) {
  const auto t0 = std::chrono::steady_clock::now();
  const EnsembleRun run = run_ensemble(problem, s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::int64_t steps = 0;
  for (const TrialResult& t : run.trials) steps += t.periods * run.grid.steps_per_period;
  trials = run.trials;
  return 1e9 * seconds / double(steps);
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint32_t trials = argc > 1 ? std::uint32_t(std::atoi(argv[1])) : 128;
  const std::int64_t periods = argc > 2 ? std::atoll(argv[2]) : 50;
  const nlohmann::json spec = nlohmann::json::parse(R"JSON({
    "kind": "polynomial", "coordinates": ["x"],
    "parameters": {"eta": 0.009, "alpha": 1.0, "beta": -0.48, "F": 0.007, "Omega": 0.9},
    "equations": {"v": "F*cos(theta) - eta*v - alpha*x - beta*x^3"}})JSON");
  const EscapeProblem<Duffing> compiled = make_escape_problem(Duffing{});
  const EscapeProblem<Polynomial1> runtime = make_escape_problem(model_from_json<Polynomial1>(spec, "bench"));
  for (int threads : {1, 2}) {
    for (const char* scheme : {"euler-maruyama", "semi-implicit-euler-maruyama", "ou-strang", "baoab"}) {
      EnsembleSettings s;
      s.sigma = 0.0045;
      s.dt = period(Duffing{}) / 2048.0;
      s.scheme = scheme;
      s.trials = trials;
      s.periods = periods;
      s.threads = threads;
      s.seed = 11;
      std::vector<double> a, b;
      bool same = true;
      for (int round = 0; round < 3; ++round) {  // alternated: the machine's load falls on both
        std::vector<TrialResult> ta, tb;
        a.push_back(ns_per_step(compiled, s, ta));
        b.push_back(ns_per_step(runtime, s, tb));
        for (std::size_t i = 0; i < ta.size(); ++i)
          same = same && ta[i].outcome == tb[i].outcome && ta[i].periods == tb[i].periods;
      }
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      std::printf("{\"what\": \"polynomial_step\", \"scheme\": \"%s\", \"threads\": %d, \"compiled_ns\": %.4f, "
                  "\"runtime_ns\": %.4f, \"ratio\": %.3f, \"same_outcomes\": %s}\n",
                  scheme, threads, a[1], b[1], b[1] / a[1], same ? "true" : "false");
    }
  }
  return 0;
}
