#pragma once
// Escape rates between the periodic attractors of a forced oscillator at small noise, by adaptive
// multilevel splitting (escapade/rare/ams.hpp states the estimator and its references) on the
// phase-0 section-to-section chain: one chain step is one forcing period of the run's scheme
// (the Monte Carlo's LaneStepper and LaneBlock, the same noise generator), so escapes are decided
// as escape_mc decides them (first section point in the destination's capture ball) and the rate
// is per forcing period, comparable with escape_mc's.
//
// The start set A = {x : 1/2 (x - x_A)^T Sigma^-1 (x - x_A) < start_level sigma^2} on the section,
// Sigma the covariance per unit sigma^2 of the linearised noise around the start orbit at phase 0:
// the quadratic quasipotential's matrix. For a plane model with velocity noise it is the periodic
// Lyapunov solution (orbit_frame); for any other model the covariance of section points of a
// direct run, keyed by the seed. The target B is the destination's capture ball.
// Scores on the section: "distance", 1 - |x - x_B| / |x_A - x_B| (Euclidean distance to the
// destination, the default); "quasipotential", the quadratic quasipotential over sigma^2 (unbiased
// too, but its levels follow the start orbit's ellipses, not the way out: a far larger variance).
#include "escapade/core/progress.hpp"
#include "escapade/core/sde/steppers.hpp"
#include "escapade/mc/ensemble.hpp"
#include "escapade/rare/ams.hpp"

#include <limits>
#include <string>

namespace escapade {

struct RareEventSettings {
  double sigma = 0.003;
  std::int64_t steps_per_period = 128;
  double dt = 0.0;  // > 0: instead, dt_eff = T / round(T / dt)
  std::string scheme = "ou-strang";
  std::string score = "distance";  // or "quasipotential"
  double start_level = 1.0;  // A's level of the quadratic quasipotential, in units of sigma^2
  std::int64_t burn_in = -1;  // periods of the direct run before exits count (-1: three relaxation times)
  AmsSettings ams;  // its burn_in is set from the one above
};

// "quasipotential, distance"; std::invalid_argument unless `name` is one of them.
const char* score_names();
void check_score(const std::string& name);

template <class S>
struct RareEventResult {
  AmsResult ams;                     // rates and excursion rates per forcing period
  StepGrid grid;
  Eigen::Matrix<double, S::dim, S::dim> covariance;  // Sigma at phase 0, per unit sigma^2
  std::string covariance_source;     // "periodic-lyapunov" or "direct-run"
  double saddle_quasipotential = std::numeric_limits<double>::quiet_NaN();  // 1/2 dx^T Sigma^-1 dx at the saddle's section point (an estimate of U; NaN: no saddle)
  std::int64_t burn_in = 0;          // periods
  double seconds = 0.0;
};

// Throws std::invalid_argument on settings no run could use (sigma not positive, an unknown scheme
// or score, a level not positive, bad splitting settings).
template <class S>
void validate(const RareEventSettings& settings, const S& model);

// `progress` counts finished runs; cancelled, the runs stop at their next iteration (result.ams.cancelled).
// `schedule` (escape_rate's checkpoints and MPI processes): which runs, and each one as it ends;
// result.ams then holds the runs finished in this call.
template <class S>
RareEventResult<S> rare_event_rate(const EscapeProblem<S>& problem, const RareEventSettings& settings,
                                   Progress* progress = nullptr, const AmsSchedule* schedule = nullptr);

// The run's step grid, scheme and seed as the Monte Carlo takes them.
EnsembleSettings ensemble_settings(const RareEventSettings& settings);
// The direct run's periods before exits count: burn_in, or three relaxation times of the start orbit.
template <class S>
std::int64_t burn_in_periods(const EscapeProblem<S>& problem, const RareEventSettings& settings);

}  // namespace escapade
