#pragma once
// The System interface: what every part of escapade (steppers, orbits, continuation, basins,
// Monte Carlo, splitting) asks of a model. A system is the SDE
//
//     dX = f(t, X) dt + sigma G dW,    X = (q, q', w),
//
// with q the `dof` displacements, q' their velocities (f_q = q' exactly) and w any auxiliary
// states (a noise filter's), f periodic in t through the forcing phase theta = Omega t only, and
// G constant with zero rows for the displacements (noise drives velocities and auxiliary states).
// sigma is the run's noise intensity, not part of the model.
//
// Requirements on a system type S (s a const S, t and theta doubles, X an S::State):
//
// | expression                        | type / meaning                                                      |
// | --------------------------------- | ------------------------------------------------------------------- |
// | S::kind                           | const char*: the name the commands and the JSON use ("duffing")     |
// | S::dof, S::dim, S::noise_dim      | int constants: displacements, state dimension, noise dimension      |
// | S::forcing_dim                    | int constant: numbers tabulated per step for the time dependence    |
// | S::State                          | Eigen::Matrix<double, dim, 1>                                       |
// | S::state_names                    | std::array<const char*, dim>: column names in outputs ("x", "v")  |
// | S::parameters                     | std::array<Parameter<S>, k>: every parameter, Omega among them      |
// | s.Omega                           | double: the forcing frequency; the period is 2 pi / Omega           |
// | s.forcing(theta, out)             | writes the forcing_dim numbers of the time dependence at phase theta|
// | s.rates(forcing, y, dy)           | f at one state given forcing(theta): y, dy any indexable of dim    |
// |                                   | doubles (plain arrays in the lanes, S::State elsewhere)             |
// | s.jacobian(t, X)                  | Eigen::Matrix<double, dim, dim>: df/dX                              |
// | s.diffusion()                     | Eigen::Matrix<double, dim, noise_dim>: G                            |
// | s.orbit_guesses()                 | std::vector<S::State>: phase-0 points to shoot period-1 orbits from |
// | s.response_range()                | std::array<double, 2>: an Omega range holding the response's folds  |
// | s.linear_part() (optional)        | Eigen::Matrix<double, dim, dim>: a constant L with f = L X + N(t, X)|
// |                                   | (the splitting schemes solve L exactly; N holds the rest)           |
// | s.with_lanes(f) (optional)        | the lane fast path: calls f with the system the lockstep lanes step,|
// |                                   | a copy of s whose rates are fixed for its parameters (no branch in  |
// |                                   | the vectorised loop); without it the lanes step s itself            |
// | s.validate() (optional)           | throws std::invalid_argument on finite parameters the model has no  |
// |                                   | meaning for (a filter's time constant <= 0, a well that is absent)  |
// | s.orbit_names(points, guesses)    | std::vector<std::string>: the landscape's name of each orbit, given |
// |   (optional)                      | its section point and s.orbit_guesses() (an array's "HL")           |
//
// A model defined at run time (models/polynomial.hpp) names its parameters and states itself
// instead of S::parameters and S::state_names: s.parameter_count(), s.parameter_info(i) (a
// ParameterInfo), s.parameter(i), s.set_parameter(i, value) and s.state_name(i). The generic code
// reads every model through parameter_count(s), parameter_value(s, i), state_name(s, i) and the
// rest below, which take the static lists where a model has them.
//
// The core derives the rest: period(s), drift(s, t, X), the parameter accessors. `rates` is the
// one place a model writes its force law: the Monte Carlo lanes, RK4, the Jacobian checks and the
// quasipotential all evaluate it. check_system<S>() states each requirement as a static_assert.
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

// The hot kernels (the Monte Carlo's lanes, the basins' lanes): every call inside inlined, and in a
// portable x86-64 build compiled for the baseline, AVX2+FMA and AVX-512 with the one the CPU runs
// chosen when the library loads (GCC's function multi-versioning). Their arithmetic is the same in
// every version (the fused multiply-adds are written out), so the results are too.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) && !defined(__AVX512F__)
#define ESCAPADE_KERNEL __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4"), flatten))
#else
#define ESCAPADE_KERNEL __attribute__((flatten))
#endif

namespace escapade {

inline constexpr double pi = 3.14159265358979323846;

// The plane (x, v) of one degree of freedom, where the two-dimensional tools work.
using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

// One parameter of a model: its name (the option --name, the JSON key, the Python keyword), the
// member it sets, a line of help, and whether continuation may vary it.
template <class S>
struct Parameter {
  const char* name;
  double S::*member;
  const char* help;
  bool continuable = true;
};

// Two parameter lists as one (a model built on another's parameters adds its own).
template <class S, std::size_t N, std::size_t M>
constexpr std::array<Parameter<S>, N + M> join(const std::array<Parameter<S>, N>& a, const std::array<Parameter<S>, M>& b) {
  std::array<Parameter<S>, N + M> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = a[i];
  for (std::size_t i = 0; i < M; ++i) out[N + i] = b[i];
  return out;
}

namespace detail {
template <class...>
using void_t = void;

template <class S, class = void>
struct has_kind : std::false_type {};
template <class S>
struct has_kind<S, void_t<decltype(static_cast<const char*>(S::kind))>> : std::true_type {};

template <class S, class = void>
struct has_dimensions : std::false_type {};
template <class S>
struct has_dimensions<S, void_t<decltype(int(S::dof) + int(S::dim) + int(S::noise_dim) + int(S::forcing_dim))>>
    : std::true_type {};

template <class S, class = void>
struct has_state : std::false_type {};
template <class S>
struct has_state<S, void_t<typename S::State>>
    : std::is_same<typename S::State, Eigen::Matrix<double, S::dim, 1>> {};

template <class S, class = void>
struct has_rates : std::false_type {};
template <class S>
struct has_rates<S, void_t<decltype(std::declval<const S&>().rates(
                        static_cast<const double*>(nullptr), std::declval<const typename S::State&>(),
                        std::declval<typename S::State&>()))>> : std::true_type {};

template <class S, class = void>
struct has_forcing : std::false_type {};
template <class S>
struct has_forcing<S, void_t<decltype(std::declval<const S&>().forcing(0.0, static_cast<double*>(nullptr)))>>
    : std::true_type {};

template <class S, class = void>
struct has_jacobian : std::false_type {};
template <class S>
struct has_jacobian<S, void_t<decltype(std::declval<const S&>().jacobian(0.0, std::declval<const typename S::State&>()))>>
    : std::is_same<decltype(std::declval<const S&>().jacobian(0.0, std::declval<const typename S::State&>())),
                   Eigen::Matrix<double, S::dim, S::dim>> {};

template <class S, class = void>
struct has_diffusion : std::false_type {};
template <class S>
struct has_diffusion<S, void_t<decltype(std::declval<const S&>().diffusion())>>
    : std::is_same<decltype(std::declval<const S&>().diffusion()), Eigen::Matrix<double, S::dim, S::noise_dim>> {};

template <class S, class = void>
struct has_parameters : std::false_type {};
template <class S>
struct has_parameters<S, void_t<decltype(S::parameters.size()), decltype(S::parameters[0].member)>> : std::true_type {};

template <class S, class = void>
struct has_runtime_parameters : std::false_type {};
template <class S>
struct has_runtime_parameters<S, void_t<decltype(std::declval<const S&>().parameter_count()),
                                        decltype(std::declval<S&>().set_parameter(std::size_t(0), 0.0)),
                                        decltype(std::declval<const S&>().state_name(0))>> : std::true_type {};

template <class S, class = void>
struct has_omega : std::false_type {};
template <class S>
struct has_omega<S, void_t<decltype(std::declval<const S&>().Omega + 0.0)>> : std::true_type {};

template <class S, class = void>
struct has_guesses : std::false_type {};
template <class S>
struct has_guesses<S, void_t<decltype(std::declval<const S&>().orbit_guesses())>>
    : std::is_same<decltype(std::declval<const S&>().orbit_guesses()), std::vector<typename S::State>> {};

template <class S, class = void>
struct has_validate : std::false_type {};
template <class S>
struct has_validate<S, void_t<decltype(std::declval<const S&>().validate())>> : std::true_type {};

template <class S, class = void>
struct has_range : std::false_type {};
template <class S>
struct has_range<S, void_t<decltype(std::declval<const S&>().response_range())>>
    : std::is_same<decltype(std::declval<const S&>().response_range()), std::array<double, 2>> {};
}  // namespace detail

// Every requirement of the table above, each failing with its own message.
template <class S>
constexpr bool check_system() {
  static_assert(detail::has_kind<S>::value, "a System needs `static constexpr const char* kind`");
  static_assert(detail::has_dimensions<S>::value, "a System needs int constants dof, dim, noise_dim, forcing_dim");
  static_assert(detail::has_state<S>::value, "a System needs `using State = Eigen::Matrix<double, dim, 1>`");
  static_assert(detail::has_omega<S>::value, "a System needs a double member Omega (the period is 2 pi / Omega)");
  static_assert(detail::has_forcing<S>::value, "a System needs `void forcing(double theta, double* out) const`");
  static_assert(detail::has_rates<S>::value,
                "a System needs `template <class Y, class DY> void rates(const double* forcing, const Y& y, DY& dy) const`");
  static_assert(detail::has_jacobian<S>::value,
                "a System needs `Eigen::Matrix<double, dim, dim> jacobian(double t, const State& X) const`");
  static_assert(detail::has_diffusion<S>::value,
                "a System needs `Eigen::Matrix<double, dim, noise_dim> diffusion() const`");
  static_assert(detail::has_parameters<S>::value || detail::has_runtime_parameters<S>::value,
                "a System needs `static constexpr std::array<Parameter<S>, k> parameters` (or run-time ones)");
  static_assert(detail::has_guesses<S>::value, "a System needs `std::vector<State> orbit_guesses() const`");
  static_assert(detail::has_range<S>::value, "a System needs `std::array<double, 2> response_range() const`");
  static_assert(2 * S::dof <= S::dim && S::dof >= 1, "a System's state is (q, q', w): 2 dof <= dim");
  return true;
}

// ---- what the core derives from the requirements -------------------------------------------------

template <class S>
double period(const S& s) {
  return 2.0 * pi / s.Omega;
}

template <class S>
typename S::State drift(const S& s, double t, const typename S::State& y) {
  double forcing[S::forcing_dim];
  s.forcing(s.Omega * t, forcing);
  typename S::State dy;
  s.rates(forcing, y, dy);
  return dy;
}

template <class S, class = void>
struct has_with_lanes : std::false_type {};
template <class S>
struct has_with_lanes<S, detail::void_t<decltype(std::declval<const S&>().with_lanes(std::declval<void (*)(const S&)>()))>>
    : std::true_type {};

// f(the system the lanes step): the lane fast path when S has one, else s itself.
template <class S, class F>
void with_lanes(const S& s, F&& f) {
  if constexpr (has_with_lanes<S>::value) {
    s.with_lanes(f);
  } else {
    f(s);
  }
}

// Whether S names its parameters and states at run time (a run-time model).
template <class S>
inline constexpr bool is_runtime_model = detail::has_runtime_parameters<S>::value;

// A parameter as the generic code sees it, from a static list or a run-time model.
struct ParameterInfo {
  std::string name, help;
  bool continuable = true;
};

// The parameters of s, in order: S::parameters, or a run-time model's own.
template <class S>
std::size_t parameter_count(const S& s) {
  if constexpr (detail::has_runtime_parameters<S>::value) {
    return s.parameter_count();
  } else {
    (void)s;
    return S::parameters.size();
  }
}
template <class S>
ParameterInfo parameter_info(const S& s, std::size_t i) {
  if constexpr (detail::has_runtime_parameters<S>::value) {
    return s.parameter_info(i);
  } else {
    (void)s;
    return {S::parameters[i].name, S::parameters[i].help, S::parameters[i].continuable};
  }
}
template <class S>
double parameter_value(const S& s, std::size_t i) {
  if constexpr (detail::has_runtime_parameters<S>::value) {
    return s.parameter(i);
  } else {
    return s.*S::parameters[i].member;
  }
}
template <class S>
void set_parameter_value(S& s, std::size_t i, double value) {
  if constexpr (detail::has_runtime_parameters<S>::value) {
    s.set_parameter(i, value);
  } else {
    s.*S::parameters[i].member = value;
  }
}
// The state's component i by name ("x", "v"): S::state_names, or a run-time model's own.
template <class S>
std::string state_name(const S& s, int i) {
  if constexpr (detail::has_runtime_parameters<S>::value) {
    return s.state_name(i);
  } else {
    (void)s;
    return S::state_names[std::size_t(i)];
  }
}
template <class S>
std::vector<std::string> state_names(const S& s) {
  std::vector<std::string> out;
  for (int i = 0; i < S::dim; ++i) out.push_back(state_name(s, i));
  return out;
}

// The index of the parameter called `name`, or -1.
template <class S>
int find_parameter(const S& s, const std::string& name) {
  for (std::size_t i = 0; i < parameter_count(s); ++i)
    if (name == parameter_info(s, i).name) return int(i);
  return -1;
}
// The parameters' names, comma-separated, for errors and help.
template <class S>
std::string parameter_list(const S& s) {
  std::string known;
  for (std::size_t i = 0; i < parameter_count(s); ++i) known += (i ? ", " : "") + parameter_info(s, i).name;
  return known;
}
// The index of the parameter called `name`; std::invalid_argument listing them if there is none.
template <class S>
std::size_t parameter_index(const S& s, const std::string& name) {
  const int i = find_parameter(s, name);
  if (i < 0) throw std::invalid_argument(std::string(S::kind) + " has no parameter '" + name + "' (it has " + parameter_list(s) + ")");
  return std::size_t(i);
}

template <class S>
double get_parameter(const S& s, const std::string& name) {
  return parameter_value(s, parameter_index(s, name));
}

template <class S>
void set_parameter(S& s, const std::string& name, double value) {
  set_parameter_value(s, parameter_index(s, name), value);
}

// The fastest rate of the system's linear modes at rest: max |eigenvalue| of df/dX at X = 0, t = 0.
template <class S>
double fastest_linear_rate(const S& s) {
  const auto lambda = Eigen::EigenSolver<Eigen::Matrix<double, S::dim, S::dim>>(s.jacobian(0.0, S::State::Zero()), false)
                          .eigenvalues();
  double fastest = 0.0;
  for (int i = 0; i < S::dim; ++i) fastest = std::max(fastest, std::abs(lambda[i]));
  return fastest;
}

// The most RK4 steps a period the noise-free set-up (orbits, basins, continuation) may need: its
// searches are bounded by work, so a model stiffer than this is refused, not integrated for hours.
inline constexpr double max_rk4_steps_per_period = double(1 << 20);

// Every parameter finite, Omega positive, the model's own checks (s.validate()), and linear modes at
// rest slow enough for the set-up's RK4 at most max_rk4_steps_per_period steps a forcing period:
// std::invalid_argument naming the first problem.
template <class S>
void validate_model(const S& s) {
  for (std::size_t i = 0; i < parameter_count(s); ++i)
    if (!std::isfinite(parameter_value(s, i)))
      throw std::invalid_argument(std::string(S::kind) + " parameter " + parameter_info(s, i).name + " must be a finite number");
  if (!(s.Omega > 0.0)) throw std::invalid_argument("Omega must be positive (the forcing frequency)");
  if constexpr (detail::has_validate<S>::value) s.validate();
  const double T = 2.0 * 3.14159265358979323846 / s.Omega, fastest = fastest_linear_rate(s);
  const double steps = T * fastest / 2.5;  // RK4 stable for |h lambda| <= 2.5
  if (!std::isfinite(fastest) || !(steps <= max_rk4_steps_per_period)) {
    char b[200];
    std::snprintf(b, sizeof b, "its fastest linear mode (rate %.3g) against the forcing period (%.3g) needs %.3g RK4 steps "
                  "a period, more than 2^20: check the parameters' scale", fastest, T, steps);
    throw std::invalid_argument(std::string(S::kind) + " is too stiff for the orbit search: " + b);
  }
}

// Whether any displacement has run past `bound` or any component is not finite.
template <class S, class Y>
bool outside(const Y& y, double bound) {
  for (int i = 0; i < S::dim; ++i)
    if (!std::isfinite(y[i])) return true;
  for (int i = 0; i < S::dof; ++i)
    if (!(std::fabs(y[i]) <= bound)) return true;
  return false;
}

}  // namespace escapade
