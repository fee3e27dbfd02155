#pragma once
// The period map, its monodromy and its Omega-derivative from SUNDIALS CVODES (variable-order
// Adams with forward sensitivities): an adaptive, error-controlled counterpart of the core's
// fixed-grid RK4 flow_with_variations, for checking it and for continuation in Omega.
// For every shipped model (any System with a Jacobian), compiled in src/orbit/cvodes_period_map.cpp;
// the SUNDIALS headers stay out of this one.
#include "escapade/core/orbit/shooting.hpp"

#include <optional>

namespace escapade {

struct CvodesOptions {
  double rtol = 1e-12;         // relative tolerance, on the state and on every sensitivity
  double atol = 1e-14;         // absolute tolerance, likewise
  long max_steps = 2000000;    // internal steps allowed per call before CV_TOO_MUCH_WORK
};

template <class S>
struct CvodesFlow {
  typename S::State y;        // y(t0 + periods T)
  Matrix<S> phi;              // d y / d y0
  typename S::State d_omega;  // d y / d Omega with the start held as a phase; NaN unless asked for
};

// The map y0 -> y(t0 + periods T), T = 2 pi / Omega, t0 = phase / Omega: integrated in the phase
// tau = Omega t so that start and end move with Omega when d_omega is asked for. Throws
// std::runtime_error naming the CVODES flag when the solver fails.
template <class S>
CvodesFlow<S> cvodes_period_map(const S& model, const typename S::State& y0, double phase = 0.0, int periods = 1,
                                bool omega_sensitivity = false, const CvodesOptions& options = {});

// The state alone from t0 to t1 (either direction), integrated in physical time.
template <class S>
typename S::State cvodes_flow(const S& model, const typename S::State& y0, double t0, double t1,
                              const CvodesOptions& options = {});

// Newton on P(y0) - y0 with the CVODES monodromy (damped as in shoot). y0, monodromy,
// multipliers, stability and residual are CVODES values; amplitude and max_abs_x come from the
// RK4 describe_orbit. Empty when Newton does not converge or the flow runs away.
template <class S>
std::optional<PeriodicOrbit<S>> shoot_cvodes(const S& model, typename S::State guess, const CvodesOptions& options = {});

}  // namespace escapade
