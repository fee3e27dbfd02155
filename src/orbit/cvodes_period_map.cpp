// The period map with SUNDIALS CVODES: Adams-Moulton with Newton iteration on a dense 2x2 system
// and forward sensitivities (staggered, error-controlled) for the monodromy and d y / d Omega.
#include "escapade/orbit/cvodes_period_map.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.hpp>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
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

Eigen::Map<Vector2> view(N_Vector v) { return Eigen::Map<Vector2>(N_VGetArrayPointer(v)); }

// The ODE in an integration variable s with t = scale * s: dy/ds = scale f(scale s, y). scale = 1
// is physical time; scale = 1 / Omega is the phase tau = Omega t, where the forcing is F cos(tau).
struct Problem {
  Duffing model;
  double scale = 1.0;
  std::string last_message;  // CVODES's last error text, for the exception
  bool ran_away = false;     // the state passed runaway_bound

  Vector2 rate(double s, const Vector2& y) const { return scale * drift(model, scale * s, y); }
  Matrix2 jacobian(double s, const Vector2& y) const { return scale * model.jacobian(scale * s, y); }
};

// Beyond this |x| or |v| a trajectory has escaped: a softening oscillator blows up in finite time,
// and without a bound CVODES would take max_steps ever-shorter steps toward the singularity.
constexpr double runaway_bound = 1e6;

int rhs(sunrealtype s, N_Vector y, N_Vector ydot, void* data) {
  auto& p = *static_cast<Problem*>(data);
  const Vector2 state = view(y);
  if (!(state.cwiseAbs().maxCoeff() < runaway_bound)) {
    p.ran_away = true;
    return -1;  // unrecoverable: CVode returns CV_RHSFUNC_FAIL at once
  }
  view(ydot) = p.rate(s, state);
  return 0;
}

int jacobian(sunrealtype s, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  // Dense SUNMatrix storage is column-major, as Eigen's.
  Eigen::Map<Matrix2>(SUNDenseMatrix_Data(J)) = static_cast<const Problem*>(data)->jacobian(s, view(y));
  return 0;
}

// Parameters 0 and 1 are the initial conditions, s' = J s. Parameter 2 is Omega, used only in the
// phase variable (scale = 1 / Omega): g = f / Omega, f independent of Omega at fixed tau, so
// dg/dOmega = -g / Omega.
int sensitivity_rhs(int, sunrealtype s, N_Vector y, N_Vector, int parameter, N_Vector ys, N_Vector ysdot,
                    void* data, N_Vector, N_Vector) {
  const Problem& p = *static_cast<const Problem*>(data);
  const Vector2 state = view(y);
  view(ysdot) = p.jacobian(s, state) * view(ys);
  if (parameter == 2) view(ysdot) -= p.rate(s, state) / p.model.Omega;
  return 0;
}

void keep_message(int, const char*, const char* function, char* message, void* data) {
  static_cast<Problem*>(data)->last_message = std::string(function) + ": " + message;
}

// One CVODES integration from (s0, y0); owns every SUNDIALS object it creates. The member order
// makes the solver memory be freed first and the context last.
class Integrator {
 public:
  Integrator(const Duffing& model, double scale, const Vector2& y0, double s0, const CvodesOptions& options)
      : options_(options) {
    problem_.model = model;
    problem_.scale = scale;
    y_.reset(require(N_VNew_Serial(2, context_), "N_VNew_Serial"));
    view(y_.get()) = y0;
    matrix_.reset(require(SUNDenseMatrix(2, 2, context_), "SUNDenseMatrix"));
    solver_.reset(require(SUNLinSol_Dense(y_.get(), matrix_.get(), context_), "SUNLinSol_Dense"));
    memory_.reset(require(CVodeCreate(CV_ADAMS, context_), "CVodeCreate"));
    void* mem = memory_.get();
    check(CVodeSetErrHandlerFn(mem, keep_message, &problem_), "CVodeSetErrHandlerFn");
    check(CVodeInit(mem, rhs, s0, y_.get()), "CVodeInit");
    check(CVodeSetUserData(mem, &problem_), "CVodeSetUserData");
    check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem, options.max_steps), "CVodeSetMaxNumSteps");
    check_linear_solver(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver");
    check_linear_solver(CVodeSetJacFn(mem, jacobian), "CVodeSetJacFn");
  }
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  // Sensitivities to the two initial conditions (starting at the identity) and, with
  // count == 3, to Omega (starting at zero: y0 is given at a fixed phase).
  void add_sensitivities(int count) {
    for (int i = 0; i < count; ++i) {
      sensitivities_.emplace_back(require(N_VClone(y_.get()), "N_VClone"));
      raw_sensitivities_.push_back(sensitivities_.back().get());
      view(raw_sensitivities_.back()) = i < 2 ? Vector2(Vector2::Unit(i)) : Vector2(Vector2::Zero());
    }
    void* mem = memory_.get();
    check(CVodeSensInit1(mem, count, CV_STAGGERED, sensitivity_rhs, raw_sensitivities_.data()),
          "CVodeSensInit1");
    std::vector<sunrealtype> atol(count, options_.atol);
    check(CVodeSensSStolerances(mem, options_.rtol, atol.data()), "CVodeSensSStolerances");
    // The monodromy is what shooting needs accurately: let its error steer the step size too.
    check(CVodeSetSensErrCon(mem, SUNTRUE), "CVodeSetSensErrCon");
  }

  // Integrates to s1 exactly (a stop time, not interpolation) and returns the state there.
  Vector2 advance_to(double s1) {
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
    return view(y_.get());
  }

  Vector2 sensitivity(int i) const { return view(raw_sensitivities_.at(i)); }

 private:
  void check(int flag, const char* call) const { throw_on_failure(flag, call, problem_.last_message); }

  CvodesOptions options_;
  Problem problem_;
  sundials::Context context_;
  NVectorPtr y_;
  std::vector<NVectorPtr> sensitivities_;
  std::vector<N_Vector> raw_sensitivities_;  // the array CVODES reads and writes
  MatrixPtr matrix_;
  LinearSolverPtr solver_;
  CvodePtr memory_;
};

// Largest modulus first; a complex pair (equal moduli) with the positive imaginary part first.
Eigen::Vector2cd sorted_multipliers(const Matrix2& monodromy) {
  Eigen::Vector2cd mu = Eigen::EigenSolver<Matrix2>(monodromy, false).eigenvalues();
  const double a = std::abs(mu[0]), b = std::abs(mu[1]);
  const bool tie = std::fabs(a - b) <= 1e-14 * std::max(a, b);
  if (tie ? mu[1].imag() > mu[0].imag() : b > a) std::swap(mu[0], mu[1]);
  return mu;
}

PeriodicOrbit<Duffing> describe_cvodes_orbit(const Duffing& model, const Vector2& y0, const CvodesFlow& map) {
  PeriodicOrbit<Duffing> orbit = describe_orbit(model, y0);  // RK4, for amplitude and max_abs_x only
  orbit.monodromy = map.phi;
  orbit.multipliers = sorted_multipliers(map.phi);
  orbit.stability = classify(orbit.multipliers);
  orbit.residual = (map.y - y0).norm();
  return orbit;
}

// Step-size selection jitters the adaptive period map at about rtol |y|, so Newton may stall
// above the RK4 shooter's tolerance; below this floor a stalled iterate is as good as it gets.
double noise_floor(const CvodesOptions& options, const Vector2& y) {
  return 10.0 * options.rtol * std::max(1.0, y.norm());
}

// The smallest-residual iterate at the noise floor, returned if Newton stalls there.
struct BestIterate {
  Vector2 y;
  CvodesFlow map;
  double residual = std::numeric_limits<double>::infinity();
  int visits = 0;  // iterations that reached the floor
};

}  // namespace

CvodesFlow cvodes_period_map(const Duffing& model, const Vector2& y0, double phase, int periods,
                             bool omega_sensitivity, const CvodesOptions& options) {
  if (periods < 1) throw std::invalid_argument("cvodes_period_map: periods must be at least 1");
  Integrator integrator(model, 1.0 / model.Omega, y0, phase, options);
  integrator.add_sensitivities(omega_sensitivity ? 3 : 2);
  CvodesFlow result;
  result.y = integrator.advance_to(phase + 2.0 * pi * periods);
  result.phi.col(0) = integrator.sensitivity(0);
  result.phi.col(1) = integrator.sensitivity(1);
  result.d_omega = omega_sensitivity ? integrator.sensitivity(2)
                                     : Vector2::Constant(std::numeric_limits<double>::quiet_NaN());
  return result;
}

Vector2 cvodes_flow(const Duffing& model, const Vector2& y0, double t0, double t1, const CvodesOptions& options) {
  if (t1 == t0) return y0;  // CVODES refuses a zero-length interval
  Integrator integrator(model, 1.0, y0, t0, options);
  return integrator.advance_to(t1);
}

std::optional<PeriodicOrbit<Duffing>> shoot_cvodes(const Duffing& model, Vector2 y, const CvodesOptions& options) {
  const ShootingOptions newton;  // the RK4 shooter's iteration limit and residual tolerance
  constexpr int stalled = 3;     // iterations at the noise floor without reaching the tolerance
  BestIterate best;
  auto orbit_at = [&](const Vector2& y0, const CvodesFlow& map, int it) {
    PeriodicOrbit<Duffing> orbit = describe_cvodes_orbit(model, y0, map);
    orbit.newton_iterations = it;
    return orbit;
  };
  for (int it = 1; it <= newton.max_iterations; ++it) {
    CvodesFlow map;
    try {
      map = cvodes_period_map(model, y, 0.0, 1, false, options);
    } catch (const IntegrationFailure&) {
      return std::nullopt;  // the guess lies beyond the barrier and the flow blows up
    }
    const Vector2 g = map.y - y;
    if (!g.allFinite()) return std::nullopt;
    if (g.norm() < newton.tolerance) return orbit_at(y, map, it);
    if (g.norm() < noise_floor(options, y)) {
      if (g.norm() < best.residual) best = BestIterate{y, map, g.norm(), best.visits};
      if (++best.visits == stalled) return orbit_at(best.y, best.map, it);
    }
    const Vector2 dy = (map.phi - Matrix2::Identity()).fullPivLu().solve(-g);
    // Damped step, as in shoot: the softening oscillator's period map is steep far from an orbit.
    y += std::min(1.0, 0.5 / std::max(dy.norm(), 1e-300)) * dy;
  }
  if (best.visits > 0) return orbit_at(best.y, best.map, newton.max_iterations);
  return std::nullopt;
}

}  // namespace escapade
