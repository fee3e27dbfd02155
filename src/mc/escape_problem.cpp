#include "escapade/mc/escape_problem.hpp"

#include "escapade/continuation/frequency_response.hpp"
#include "escapade/models/registry.hpp"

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
  if (!(capture_radius >= 0.0) || !std::isfinite(capture_radius))
    throw std::invalid_argument("capture radius must be finite and >= 0 (0 picks a safe one)");
  if (!(divergence_bound > 0.0) || !std::isfinite(divergence_bound))
    throw std::invalid_argument("divergence bound must be positive and finite");
  const auto attractors = bistable_attractors(continued_orbits(model));
  if (!attractors)
    throw std::invalid_argument("Omega = " + std::to_string(model.Omega) +
                                " has no bistability (two stable period-1 orbits and a saddle); no " +
                                to_string(start) + " attractor to escape from");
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
