#include "escapade/statistics/destinations.hpp"

#include "escapade/statistics/distributions.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace escapade {

std::vector<DestinationStatistics> destination_statistics(const std::vector<TrialResult>& trials,
                                                          const std::vector<int>& destination,
                                                          const std::vector<std::string>& names, double tail_start,
                                                          double confidence) {
  if (destination.size() != trials.size())
    throw std::invalid_argument("destination_statistics: one destination per trial");
  const int m = int(names.size());
  int escaped = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const bool out = trials[i].outcome == Outcome::escaped;
    if (out != (destination[i] >= 0) || destination[i] >= m)
      throw std::invalid_argument("destination_statistics: trial " + std::to_string(trials[i].trial) +
                                  (out ? " escaped to no known destination" : " did not escape but has a destination"));
    escaped += out;
  }
  std::vector<DestinationStatistics> out(static_cast<std::size_t>(m));
  const double alpha = 1.0 - confidence;
  for (int j = 0; j < m; ++j) {
    DestinationStatistics& d = out[std::size_t(j)];
    d.name = names[std::size_t(j)];
    d.escaped = int(std::count(destination.begin(), destination.end(), j));
    if (escaped > 0) {
      const double k = d.escaped, n = escaped;
      d.share = k / n;
      d.share_lower = k == 0 ? 0.0 : beta_quantile(alpha / 2.0, k, n - k + 1.0);
      d.share_upper = k == n ? 1.0 : beta_quantile(1.0 - alpha / 2.0, k + 1.0, n - k);
    }
    // The cause-specific rate: an escape elsewhere ends the trial's exposure, as censoring does.
    std::vector<TrialResult> own = trials;
    for (std::size_t i = 0; i < own.size(); ++i)
      if (own[i].outcome == Outcome::escaped && destination[i] != j) own[i].outcome = Outcome::censored;
    d.rate = exponential_tail_rate(own, tail_start, confidence);
  }
  // Aalen-Johansen: at each escape period, F_j += S(t-) d_j / n, S *= 1 - d / n, n the trials still
  // running (a censored or diverged trial leaves the risk set after its period).
  std::vector<std::size_t> order(trials.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return trials[a].periods < trials[b].periods; });
  double survival = 1.0;
  std::vector<double> incidence(std::size_t(m), 0.0);
  std::size_t at_risk = trials.size();
  for (std::size_t k = 0; k < order.size();) {
    const std::int64_t t = trials[order[k]].periods;
    std::vector<int> events(std::size_t(m), 0);
    int total = 0;
    std::size_t leaving = 0;
    for (; k < order.size() && trials[order[k]].periods == t; ++k, ++leaving) {
      const int j = destination[order[k]];
      if (j >= 0) {
        ++events[std::size_t(j)];
        ++total;
      }
    }
    if (total > 0) {
      for (int j = 0; j < m; ++j) {
        incidence[std::size_t(j)] += survival * events[std::size_t(j)] / double(at_risk);
        out[std::size_t(j)].time.push_back(double(t));
        out[std::size_t(j)].incidence.push_back(incidence[std::size_t(j)]);
      }
      survival *= 1.0 - total / double(at_risk);
    }
    at_risk -= leaving;
  }
  return out;
}

}  // namespace escapade
