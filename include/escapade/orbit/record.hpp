#pragma once
// The record of a periodic orbit (its section point, monodromy, Floquet data, amplitude), of a
// model's landscape of orbits and of a capture set's safety check, as every output writes them.
#include "escapade/core/orbit/shooting.hpp"
#include "escapade/core/orbit/landscape.hpp"
#include "escapade/core/poincare/escape_detector.hpp"

#include <nlohmann/json.hpp>

namespace escapade {

template <class S>
nlohmann::json to_json(const PeriodicOrbit<S>& orbit);

nlohmann::json to_json(const CaptureCheck& check);

// {model, Omega, orbits: [{name, unstable_dimension, index, amplitudes (per displacement, by state
// name), and the orbit's record}], stable, index_sum, complete, completeness}.
template <class S>
nlohmann::json to_json(const Landscape<S>& landscape);

}  // namespace escapade
