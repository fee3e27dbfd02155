#pragma once
// The records of the statistics, as escape_mc's summary holds them and Python receives them.
#include "escapade/statistics/barrier_fit.hpp"
#include "escapade/statistics/destinations.hpp"
#include "escapade/statistics/summary.hpp"

#include <nlohmann/json.hpp>

namespace escapade {

nlohmann::json to_json(const QuantileEstimate& q);
nlohmann::json to_json(const RateEstimate& r);
nlohmann::json to_json(const EscapeStatistics& s);
nlohmann::json to_json(const BarrierFit& f);
nlohmann::json to_json(const DestinationStatistics& d);

}  // namespace escapade
