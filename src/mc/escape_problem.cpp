#include "escapade/mc/escape_problem.hpp"

#include "escapade/continuation/frequency_response.hpp"
#include "escapade/models/registry.hpp"
#include "escapade/orbit/setup_bound.hpp"
#include "escapade/core/orbit/landscape.hpp"

#include <stdexcept>
#include <string>

namespace escapade {

StartAttractor start_named(const std::string& name) {
  if (name == "high") return StartAttractor::high;
  if (name == "low") return StartAttractor::low;
  throw std::invalid_argument("start must be 'high' or 'low', not '" + name + "'");
}

template <class S>
EscapeProblem<S> make_escape_problem(const S& model, StartAttractor start, double capture_radius,
                                     double divergence_bound) {
  validate_model(model);
  check_setup_work(model);
  if (!(capture_radius >= 0.0) || !std::isfinite(capture_radius))
    throw std::invalid_argument("capture radius must be finite and >= 0 (0 picks a safe one)");
  if (!(divergence_bound > 0.0) || !std::isfinite(divergence_bound))
    throw std::invalid_argument("divergence bound must be positive and finite");
  const std::vector<PeriodicOrbit<S>> orbits = continued_orbits(model);
  const auto attractors = bistable_attractors(orbits);
  if (!attractors) {
    // What the landscape holds instead, by name (an array's LL, HL, LH).
    const std::vector<std::string> stable = landscape_of(model, orbits).stable_names();
    std::string names;
    for (const std::string& n : stable) names += (names.empty() ? "" : ", ") + n;
    throw std::invalid_argument("Omega = " + std::to_string(model.Omega) + " has " + std::to_string(stable.size()) +
                                " stable period-1 orbit" + (stable.size() == 1 ? "" : "s") +
                                (names.empty() ? "" : " (" + names + ")") +
                                ": no bistability (two stable orbits and a saddle), no " +
                                to_string(start) + " attractor to escape from" +
                                (stable.size() > 2 ? "; escapes between more attractors are not supported yet" : ""));
  }
  EscapeProblem<S> p{model, *attractors, start, {}, {}};
  const PeriodicOrbit<S>& destination = p.destination_orbit();
  const std::vector<typename S::State> others = {p.attractors.saddle.y0, p.start_orbit().y0};
  if (capture_radius == 0.0) {
    p.detector.destination = safe_capture_ball(model, destination, others, &p.capture_check);
  } else {
    p.detector.destination = CaptureBall<S>{destination.y0, capture_radius};
    p.capture_check = check_capture(model, p.detector.destination);
  }
  p.detector.divergence_bound = divergence_bound;
  return p;
}

#define ESCAPADE_INSTANTIATE(M) \
  template EscapeProblem<M> make_escape_problem<M>(const M&, StartAttractor, double, double);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
