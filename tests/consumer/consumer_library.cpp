// Library use: a small ensemble, which must give the same escape periods with 1 and 2 threads.
#include <escapade/mc/ensemble.hpp>
#include <escapade/models/duffing.hpp>
#include <escapade/version.hpp>

#include <cstdio>

int main() {
  const escapade::EscapeProblem<escapade::Duffing> problem =
      escapade::make_escape_problem(escapade::Duffing{});
  escapade::EnsembleSettings s;
  s.sigma = 0.02;
  s.dt = 1e-3;
  s.periods = 50;
  s.trials = 20;
  s.threads = 1;
  const auto one = escapade::run_ensemble(problem, s);
  s.threads = 2;
  const auto two = escapade::run_ensemble(problem, s);
  for (std::size_t i = 0; i < one.trials.size(); ++i)
    if (one.trials[i].periods != two.trials[i].periods || one.trials[i].point.size() != two.trials[i].point.size() ||
        one.trials[i].point != two.trials[i].point)
      return 1;
  std::printf("escapade %s: %zu trials agree\n", escapade::version, one.trials.size());
  return 0;
}
