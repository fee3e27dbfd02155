#pragma once
// Where the escapes went, when a trial may escape to one of several attractors (competing risks):
// per destination the escapes that reached it first, their share of all escapes with its exact
// (Clopper-Pearson) interval, the rate to it (the escapes to the others count as censored where
// they left, so the rates add up to the total rate over the same exposure) and its cumulative
// incidence, the probability of having escaped there by period t (Aalen-Johansen; the incidences
// and the Kaplan-Meier survival add up to 1).
#include "escapade/statistics/rate.hpp"

#include <limits>
#include <string>
#include <vector>

namespace escapade {

struct DestinationStatistics {
  std::string name;
  int escaped = 0;
  double share = std::numeric_limits<double>::quiet_NaN();  // of all escapes; NaN when none escaped
  double share_lower = std::numeric_limits<double>::quiet_NaN();
  double share_upper = std::numeric_limits<double>::quiet_NaN();
  RateEstimate rate;
  std::vector<double> time;       // the escape periods of any destination
  std::vector<double> incidence;  // P(escaped to this one by time[k])
};

// destination[i]: the index into `names` that trials[i] reached (escaped trials), -1 otherwise.
// Throws std::invalid_argument when the sizes differ, an escaped trial has no destination, or an
// index is out of range.
std::vector<DestinationStatistics> destination_statistics(const std::vector<TrialResult>& trials,
                                                          const std::vector<int>& destination,
                                                          const std::vector<std::string>& names, double tail_start,
                                                          double confidence = 0.95);

}  // namespace escapade
