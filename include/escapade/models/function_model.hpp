#pragma once
// A model whose accelerations are a function compiled or written elsewhere, called through a C
// function pointer: from Python, a numba cfunc (compiled, no GIL) or a ctypes callback into the
// interpreter (the slow path). Dof displacements q with velocities q', q' = v exactly and
//
//     v' = a(q, v, theta; p),   theta = Omega t,
//
// with additive noise sigma G dW on the velocities (G a constant Dof x Dof matrix). The Jacobian is
// a central difference of a, the linear part (which ou-strang and baoab solve exactly) the
// phase-averaged Jacobian at the origin; orbit guesses come from the phase-averaged system's rest
// states (models/rest_guesses.hpp) unless the user gives them.
#include "escapade/core/system.hpp"
#include "escapade/models/rest_guesses.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace escapade {

inline constexpr int function_model_max_parameters = 48;  // Omega included

// a(state[2 Dof], theta, parameters[count], acceleration[Dof]).
using AccelerationFunction = void (*)(const double* state, double theta, const double* parameters, double* acceleration);

// What defines a function model: its names, the function and what keeps it alive, the noise, the
// guesses; `record` is the "model" object of every output (its "parameters" replaced by the run's).
struct FunctionModelSpec {
  int dof = 1;
  std::vector<std::string> states;            // q..., q'...
  std::vector<std::string> parameters, help;  // Omega among them
  std::vector<double> defaults;
  int omega = 0;
  AccelerationFunction acceleration = nullptr;
  std::shared_ptr<const void> owner;           // whatever holds the function (a Python object)
  std::vector<double> noise;                   // G's velocity block, row-major Dof x Dof
  std::vector<std::vector<double>> guesses;    // phase-0 points the user gave, each 2 Dof long
  std::array<double, 2> response_range{{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()}};
  std::string record;                          // the record's model object, as JSON text
};

template <int Dof>
struct FunctionModelKind;
template <>
struct FunctionModelKind<1> {
  static constexpr const char* kind = "python";
};
template <>
struct FunctionModelKind<2> {
  static constexpr const char* kind = "python2";
};

template <int Dof>
struct FunctionModel {
  static constexpr const char* kind = FunctionModelKind<Dof>::kind;
  static constexpr const char* equation = "a model from a function: q' = v, v' = a(q, v, theta; parameters)";
  static constexpr int dof = Dof, dim = 2 * Dof, noise_dim = Dof, forcing_dim = 1;
  using State = Eigen::Matrix<double, dim, 1>;

  double Omega = 1.0;

  FunctionModel() = default;
  explicit FunctionModel(std::shared_ptr<const FunctionModelSpec> spec) : spec_(std::move(spec)) {
    if (!spec_ || spec_->dof != Dof || spec_->acceleration == nullptr)
      throw std::invalid_argument(std::string("a ") + kind + " model needs a function of " + std::to_string(Dof) +
                                  " coordinate(s)");
    if (spec_->parameters.size() > std::size_t(function_model_max_parameters))
      throw std::invalid_argument(std::string(kind) + ": at most " + std::to_string(function_model_max_parameters) +
                                  " parameters");
    for (std::size_t i = 0; i < spec_->defaults.size(); ++i) values_[i] = spec_->defaults[i];
    Omega = values_[std::size_t(spec_->omega)];
  }
  bool defined() const { return spec_ != nullptr; }
  const FunctionModelSpec& spec() const {
    if (!spec_) throw std::invalid_argument(std::string(kind) + " is a model from a Python function: build it with escapade.python_model()");
    return *spec_;
  }

  std::size_t parameter_count() const { return spec_ ? spec_->parameters.size() : 1; }
  ParameterInfo parameter_info(std::size_t i) const {
    if (!spec_) return {"Omega", "forcing frequency", true};
    return {spec_->parameters[i], spec_->help[i], true};
  }
  double parameter(std::size_t i) const { return !spec_ || int(i) == spec_->omega ? Omega : values_[i]; }
  void set_parameter(std::size_t i, double value) {
    if (!spec_ || int(i) == spec_->omega) {
      Omega = value;
      return;
    }
    values_[i] = value;
  }
  std::string state_name(int i) const {
    if (spec_) return spec_->states[std::size_t(i)];
    return i < Dof ? "q" + std::to_string(i + 1) : "v" + std::to_string(i - Dof + 1);
  }
  void validate() const { spec(); }

  void forcing(double theta, double* out) const { out[0] = theta; }

  template <class Y, class DY>
  void rates(const double* f, const Y& y, DY& dy) const {
    double x[dim], a[Dof], p[function_model_max_parameters];
    for (int i = 0; i < dim; ++i) x[i] = y[i];
    const std::size_t n = spec_->parameters.size();
    for (std::size_t i = 0; i < n; ++i) p[i] = values_[i];
    p[spec_->omega] = Omega;  // the member, which the generic code may set directly
    spec_->acceleration(x, f[0], p, a);
    for (int i = 0; i < Dof; ++i) {
      dy[i] = y[Dof + i];
      dy[Dof + i] = a[i];
    }
  }

  // Central differences of the accelerations (the velocity rows are exact).
  Eigen::Matrix<double, dim, dim> jacobian(double t, const State& y) const { return jacobian_at(Omega * t, y); }

  Eigen::Matrix<double, dim, noise_dim> diffusion() const {
    Eigen::Matrix<double, dim, noise_dim> g = Eigen::Matrix<double, dim, noise_dim>::Zero();
    if (!spec_) return g;
    for (int r = 0; r < Dof; ++r)
      for (int c = 0; c < Dof; ++c) g(Dof + r, c) = spec_->noise[std::size_t(r * Dof + c)];
    return g;
  }

  // The phase-averaged Jacobian at the origin: f = L X + (the rest) for any L, and this one makes
  // the rest small about the origin.
  Eigen::Matrix<double, dim, dim> linear_part() const { return averaged_jacobian(State::Zero()); }

  std::vector<State> orbit_guesses() const {
    std::vector<State> out;
    if (!spec_) return out;
    for (const std::vector<double>& g : spec_->guesses) out.push_back(Eigen::Map<const State>(g.data()));
    if (!out.empty()) return out;  // the user's guesses replace the rest-state ones
    out = rest_state_guesses<Dof, dim>([&](const State& x) { return averaged_rates(x); },
                                       [&](const State& x) { return averaged_jacobian(x); },
                                       [&](const State& e) { return first_harmonic(e); }, Omega);
    for (const State& g : settled_guesses(*this, out)) out.push_back(g);
    return out;
  }

  std::array<double, 2> response_range() const {
    if (spec_ && std::isfinite(spec_->response_range[0])) return spec_->response_range;
    return rest_frequency_range<Dof, dim>([&](const State& x) { return averaged_rates(x); },
                                          [&](const State& x) { return averaged_jacobian(x); }, Omega);
  }

 private:
  static constexpr int phases = 8;  // averages exact for harmonics 1 .. 7, the first harmonic up to the 6th

  State rates_at(double theta, const State& x) const {
    State dy;
    rates(&theta, x, dy);
    return dy;
  }
  Eigen::Matrix<double, dim, dim> jacobian_at(double theta, const State& y) const {
    Eigen::Matrix<double, dim, dim> j = Eigen::Matrix<double, dim, dim>::Zero();
    for (int i = 0; i < Dof; ++i) j(i, Dof + i) = 1.0;
    for (int c = 0; c < dim; ++c) {
      const double h = 1e-6 * (1.0 + std::abs(y[c]));
      State up = y, down = y;
      up[c] += h;
      down[c] -= h;
      const State d = (rates_at(theta, up) - rates_at(theta, down)) / ((up[c] - down[c]));
      for (int r = Dof; r < dim; ++r) j(r, c) = d[r];
    }
    return j;
  }
  State averaged_rates(const State& x) const {
    State sum = State::Zero();
    for (int k = 0; k < phases; ++k) sum += rates_at(2.0 * pi * k / phases, x);
    return sum / phases;
  }
  Eigen::Matrix<double, dim, dim> averaged_jacobian(const State& x) const {
    Eigen::Matrix<double, dim, dim> sum = Eigen::Matrix<double, dim, dim>::Zero();
    for (int k = 0; k < phases; ++k) sum += jacobian_at(2.0 * pi * k / phases, x);
    return sum / phases;
  }
  // (2 / n) sum_k f(e, theta_k) e^{-i theta_k}: c_cos - i c_sin for f = c_cos cos theta + c_sin sin theta + ...
  Eigen::Matrix<std::complex<double>, dim, 1> first_harmonic(const State& e) const {
    Eigen::Matrix<std::complex<double>, dim, 1> b = Eigen::Matrix<std::complex<double>, dim, 1>::Zero();
    for (int k = 0; k < phases; ++k) {
      const double theta = 2.0 * pi * k / phases;
      const State f = rates_at(theta, e);
      for (int i = 0; i < dim; ++i) b[i] += f[i] * std::complex<double>(std::cos(theta), -std::sin(theta)) * (2.0 / phases);
    }
    return b;
  }

  std::shared_ptr<const FunctionModelSpec> spec_;
  std::array<double, function_model_max_parameters> values_{};
};

template <class S>
struct is_function_model : std::false_type {};
template <int Dof>
struct is_function_model<FunctionModel<Dof>> : std::true_type {};

}  // namespace escapade
