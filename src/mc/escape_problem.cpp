#include "escapade/mc/escape_problem.hpp"

#include "escapade/continuation/frequency_response.hpp"

#include <stdexcept>
#include <string>

namespace escapade {

EscapeProblem make_escape_problem(const Duffing& model, StartAttractor start, double capture_radius,
                                  double divergence_bound) {
  if (!(capture_radius >= 0.0)) throw std::invalid_argument("capture radius must be >= 0 (0 picks a safe one)");
  if (!(divergence_bound > 0.0)) throw std::invalid_argument("divergence bound must be positive");
  const auto attractors = bistable_attractors(continued_orbits(model));
  if (!attractors)
    throw std::invalid_argument("Omega = " + std::to_string(model.Omega) +
                                " has no bistability (two stable period-1 orbits and a saddle); no " +
                                to_string(start) + " attractor to escape from");
  EscapeProblem p{model, *attractors, start, {}, {}};
  const PeriodicOrbit& destination = p.destination_orbit();
  const std::vector<State> others = {p.attractors.saddle.y0, p.start_orbit().y0};
  if (capture_radius == 0.0) {
    p.detector.destination = safe_capture_ball(model, destination, others, &p.capture_check);
  } else {
    p.detector.destination = CaptureBall{destination.y0, capture_radius};
    p.capture_check = check_capture(model, p.detector.destination);
  }
  p.detector.divergence_bound = divergence_bound;
  return p;
}

}  // namespace escapade
