// The period map with SUNDIALS CVODES: Adams-Moulton with Newton iteration on a dense system of the
// state's dimension and forward sensitivities (staggered, error-controlled) for the monodromy and
// d y / d Omega, for any shipped model.
#include "escapade/orbit/cvodes_period_map.hpp"

#include "escapade/models/registry.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace escapade {
namespace {

// A failure inside CVode itself (step-size collapse, too much work): for shoot_cvodes a guess
// whose flow runs away, not a programming error.
class IntegrationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string flag_text(const char* call, long flag, char* name) {
  std::string text = std::string(call) + " failed with " + (name ? name : "unknown flag") + " (" +
                     std::to_string(flag) + ")";
  std::free(name);  // CVODES allocates the flag's name with malloc
  return text;
}

// detail: CVODES's own message for the failure, when its error handler caught one.
void throw_on_failure(int flag, const char* call, const std::string& detail = {}) {
  if (flag >= 0) return;
  throw std::runtime_error(flag_text(call, flag, CVodeGetReturnFlagName(flag)) + (detail.empty() ? "" : ": " + detail));
}

void check_linear_solver(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(flag_text(call, flag, CVodeGetLinReturnFlagName(flag)));
}

template <class Handle>
Handle require(Handle handle, const char* call) {
  if (!handle) throw std::runtime_error(std::string(call) + " returned null");
  return handle;
}

struct NVectorFree {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverFree {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeFree {
  void operator()(void* mem) const { CVodeFree(&mem); }
};
using NVectorPtr = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorFree>;
using MatrixPtr = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinearSolverPtr = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverFree>;
using CvodePtr = std::unique_ptr<void, CvodeFree>;

template <class S>
Eigen::Map<typename S::State> view(N_Vector v) {
  return Eigen::Map<typename S::State>(N_VGetArrayPointer(v));
}

// The ODE in an integration variable s with t = scale * s: dy/ds = scale f(scale s, y). scale = 1
// is physical time; scale = 1 / Omega is the phase tau = Omega t, where the forcing is F cos(tau).
template <class S>
struct Problem {
  using State = typename S::State;
  S model;
  double scale = 1.0;
  std::string last_message;  // CVODES's last error text, for the exception
  bool ran_away = false;     // the state passed runaway_bound

  State rate(double s, const State& y) const { return scale * drift(model, scale * s, y); }
  Matrix<S> jacobian(double s, const State& y) const { return scale * model.jacobian(scale * s, y); }
};

// Beyond this |x| or |v| a trajectory has escaped: a softening oscillator blows up in finite time,
// and without a bound CVODES would take max_steps ever-shorter steps toward the singularity.
constexpr double runaway_bound = 1e6;

template <class S>
int rhs(sunrealtype s, N_Vector y, N_Vector ydot, void* data) {
  auto& p = *static_cast<Problem<S>*>(data);
  const typename S::State state = view<S>(y);
  if (!(state.cwiseAbs().maxCoeff() < runaway_bound)) {
    p.ran_away = true;
    return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL at once
  }
  view<S>(ydot) = p.rate(s, state);
  return 0;
}

template <class S>
int jacobian(sunrealtype s, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  // Dense SUNMatrix storage is column-major, as Eigen's.
  Eigen::Map<Matrix<S>>(SUNDenseMatrix_Data(J)) = static_cast<const Problem<S>*>(data)->jacobian(s, view<S>(y));
  return 0;
}

// Parameters 0 .. dim - 1 are the initial conditions, s' = J s. Parameter dim is Omega, used only
// in the phase variable (scale = 1 / Omega): g = f / Omega, f independent of Omega at fixed tau (the
// time enters only through the forcing's phase), so dg/dOmega = -g / Omega.
template <class S>
int sensitivity_rhs(int, sunrealtype s, N_Vector y, N_Vector, int parameter, N_Vector ys, N_Vector ysdot,
                    void* data, N_Vector, N_Vector) {
  const Problem<S>& p = *static_cast<const Problem<S>*>(data);
  const typename S::State state = view<S>(y);
  view<S>(ysdot) = p.jacobian(s, state) * view<S>(ys);
  if (parameter == S::dim) view<S>(ysdot) -= p.rate(s, state) / p.model.Omega;
  return 0;
}

template <class S>
void keep_message(int, const char*, const char* function, char* message, void* data) {
  static_cast<Problem<S>*>(data)->last_message = std::string(function) + ": " + message;
}

// One CVODES integration from (s0, y0); owns every SUNDIALS object it creates. The member order
// makes the solver memory be freed first and the context last.
template <class S>
class Integrator {
 public:
  using State = typename S::State;
  Integrator(const S& model, double scale, const State& y0, double s0, const CvodesOptions& options)
      : options_(options) {
    problem_.model = model;
    problem_.scale = scale;
    y_.reset(require(N_VNew_Serial(S::dim, context_), "N_VNew_Serial"));
    view<S>(y_.get()) = y0;
    matrix_.reset(require(SUNDenseMatrix(S::dim, S::dim, context_), "SUNDenseMatrix"));
    solver_.reset(require(SUNLinSol_Dense(y_.get(), matrix_.get(), context_), "SUNLinSol_Dense"));
    memory_.reset(require(CVodeCreate(CV_ADAMS, context_), "CVodeCreate"));
    void* mem = memory_.get();
    check(CVodeSetErrHandlerFn(mem, keep_message<S>, &problem_), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, rhs<S>, s0, y_.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &problem_), "CVodeSetUserData");
    check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps");
    check_linear_solver(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check_linear_solver(CVodeSetJacFn(mem, jacobian<S>), "CVodeSetJacFn");
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Sensitivities to the initial conditions (starting at the identity) and, with count == dim + 1,
  // to Omega (starting at zero: y0 is given at a fixed phase).
  void add_sensitivities(int count) {
    for (int i = 0; i < count; ++i) {
      sensitivities_.emplace_back(require(N_VClone(y_.get()), "N_VClone"));
      raw_sensitivities_.push_back(sensitivities_.back().get());
      view<S>(raw_sensitivities_.back()) = i < S::dim ? State(State::Unit(i)) : State(State::Zero());
    }
    void* mem = memory_.get();
    check(CVodeSensInit1(mem, count, CV_STAGGERED, sensitivity_rhs<S>, raw_sensitivities_.data()),
          "CVodeSensInit1");
    std::vector<sunrealtype> atol(count, options_.atol);
    check(CVodeSensSStolerances(mem, options_.rtol, atol.data()), "CVodeSensSStolerances");
    // The monodromy is what shooting needs accurately: let its error steer the step size too.
    check(CVodeSetSensErrCon(mem, SUNTRUE), "CVodeSetSensErrCon");
  }

  // Integrates to s1 exactly (a stop time, not interpolation) and returns the state there.
  State advance_to(double s1) {
    void* mem = memory_.get();
    check(CVodeSetStopTime(mem, s1), "CVodeSetStopTime");
    sunrealtype reached = 0.0;
    const int flag = CVode(mem, s1, y_.get(), &reached, CV_NORMAL);
    if (flag < 0) {
      const char* why = problem_.ran_away ? " (the state ran away past |x| or |v| = 1e6)" : "";
      throw IntegrationFailure(flag_text("CVode", flag, CVodeGetReturnFlagName(flag)) + ": " +
                               problem_.last_message + why);
    }
    if (!sensitivities_.empty())
      check(CVodeGetSens(mem, &reached, raw_sensitivities_.data()), "CVodeGetSens");
    return view<S>(y_.get());
  }

  State sensitivity(int i) const { return view<S>(raw_sensitivities_.at(std::size_t(i))); }

 private:
  void check(int flag, const char* call) const { throw_on_failure(flag, call, problem_.last_message); }

  CvodesOptions options_;
  Problem<S> problem_;
  sundials::Context context_;
  NVectorPtr y_;
  std::vector<NVectorPtr> sensitivities_;
  std::vector<N_Vector> raw_sensitivities_;  // the array CVODES reads and writes
  MatrixPtr matrix_;
  LinearSolverPtr solver_;
  CvodePtr memory_;
};

// The orbit through y0 as the CVODES map sees it: its monodromy, multipliers (largest modulus
// first, a complex pair with the positive imaginary part first) and residual.
template <class S>
PeriodicOrbit<S> describe_cvodes_orbit(const S& model, const typename S::State& y0, const CvodesFlow<S>& map) {
  PeriodicOrbit<S> orbit = describe_orbit(model, y0);  // RK4, for amplitude and max_abs_x only
  orbit.monodromy = map.phi;
  typename PeriodicOrbit<S>::Multipliers mu = Eigen::EigenSolver<Matrix<S>>(map.phi, false).eigenvalues();
  std::stable_sort(mu.data(), mu.data() + mu.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    const double x = std::abs(a), y = std::abs(b);
    return std::fabs(x - y) <= 1e-14 * std::max(x, y) ? a.imag() > b.imag() : x > y;
  });
  orbit.multipliers = mu;
  orbit.stability = classify(mu);
  orbit.type = floquet_type(mu);
  orbit.residual = (map.y - y0).norm();
  return orbit;
}

// Step-size selection jitters the adaptive period map at about rtol |y|, so Newton may stall
// above the RK4 shooter's tolerance; below this floor a stalled iterate is as good as it gets.
template <class V>
double noise_floor(const CvodesOptions& options, const V& y) {
  return 10.0 * options.rtol * std::max(1.0, y.norm());
}

// The smallest-residual iterate at the noise floor, returned if Newton stalls there.
template <class S>
struct BestIterate {
  typename S::State y;
  CvodesFlow<S> map;
  double residual = std::numeric_limits<double>::infinity();
  int visits = 0;  // iterations that reached the floor
};

}  // namespace

template <class S>
CvodesFlow<S> cvodes_period_map(const S& model, const typename S::State& y0, double phase, int periods,
                                bool omega_sensitivity, const CvodesOptions& options) {
  if (periods < 1) throw std::invalid_argument("cvodes_period_map: periods must be at least 1");
  Integrator<S> integrator(model, 1.0 / model.Omega, y0, phase, options);
  integrator.add_sensitivities(omega_sensitivity ? S::dim + 1 : S::dim);
  CvodesFlow<S> result;
  result.y = integrator.advance_to(phase + 2.0 * pi * periods);
  for (int i = 0; i < S::dim; ++i) result.phi.col(i) = integrator.sensitivity(i);
  result.d_omega = omega_sensitivity ? integrator.sensitivity(S::dim)
                                     : S::State::Constant(std::numeric_limits<double>::quiet_NaN());
  return result;
}

template <class S>
typename S::State cvodes_flow(const S& model, const typename S::State& y0, double t0, double t1,
                              const CvodesOptions& options) {
  if (t1 == t0) return y0;  // CVODES refuses a zero-length interval
  Integrator<S> integrator(model, 1.0, y0, t0, options);
  return integrator.advance_to(t1);
}

template <class S>
std::optional<PeriodicOrbit<S>> shoot_cvodes(const S& model, typename S::State y, const CvodesOptions& options) {
  using State = typename S::State;
  const ShootingOptions newton;  // the RK4 shooter's iteration limit and residual tolerance
  constexpr int stalled = 3;     // iterations at the noise floor without reaching the tolerance
  BestIterate<S> best;
  auto orbit_at = [&](const State& y0, const CvodesFlow<S>& map, int it) {
    PeriodicOrbit<S> orbit = describe_cvodes_orbit(model, y0, map);
    orbit.newton_iterations = it;
    return orbit;
  };
  for (int it = 1; it <= newton.max_iterations; ++it) {
    CvodesFlow<S> map;
    try {
      map = cvodes_period_map(model, y, 0.0, 1, false, options);
    } catch (const IntegrationFailure&) {
      return std::nullopt;  // the guess lies beyond the barrier and the flow blows up
    }
    const State g = map.y - y;
    if (!g.allFinite()) return std::nullopt;
    if (g.norm() < newton.tolerance) return orbit_at(y, map, it);
    if (g.norm() < noise_floor(options, y)) {
      if (g.norm() < best.residual) best = BestIterate<S>{y, map, g.norm(), best.visits};
      if (++best.visits == stalled) return orbit_at(best.y, best.map, it);
    }
    const State dy = (map.phi - Matrix<S>::Identity()).fullPivLu().solve(-g);
    // Damped step, as in shoot: the softening oscillator's period map is steep far from an orbit.
    y += std::min(1.0, 0.5 / std::max(dy.norm(), 1e-300)) * dy;
  }
  if (best.visits > 0) return orbit_at(best.y, best.map, newton.max_iterations);
  return std::nullopt;
}

#define ESCAPADE_INSTANTIATE(M)                                                                                 \
  template CvodesFlow<M> cvodes_period_map<M>(const M&, const M::State&, double, int, bool, const CvodesOptions&); \
  template M::State cvodes_flow<M>(const M&, const M::State&, double, double, const CvodesOptions&);               \
  template std::optional<PeriodicOrbit<M>> shoot_cvodes<M>(const M&, M::State, const CvodesOptions&);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
