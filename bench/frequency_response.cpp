// The full frequency response of the paper's model over Omega in [0.75, 1.05], both folds refined,
// on one core: median wall time over repeats, with the number of points and period-map
// evaluations. Prints one JSON line for bench/continuation.py.
#include "escapade/continuation/frequency_response.hpp"
#include "escapade/models/duffing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

int main() {
  const escapade::Duffing model;
  std::vector<double> seconds;
  escapade::FrequencyResponse<escapade::Duffing> r;
  for (int repeat = 0; repeat < 7; ++repeat) {
    const auto t0 = std::chrono::steady_clock::now();
    r = escapade::continue_frequency_response(model, {});
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(seconds.begin(), seconds.end());
  std::printf("{\"method\": \"escapade\", \"seconds\": %.4f, \"points\": %zu, \"evaluations\": %d, \"folds\": [%.10f, %.10f]}\n",
              seconds[seconds.size() / 2], r.points.size(), r.period_map_evaluations, r.folds.at(0).value,
              r.folds.at(1).value);
  return 0;
}
