#pragma once
// A model defined at run time, without a rebuild: Dof displacements q with velocities q', Aux
// auxiliary states w (a noise filter's), and the rate of each velocity and auxiliary state a
// polynomial in the state whose coefficients are products of the user's named parameters, with
// harmonic forcing cos(h theta), sin(h theta) (theta = Omega t, h = 1 .. 4) as factors of terms:
//
//     v_i' = sum_k c_k(p) prod_j X_j^e_kj [cos or sin(h_k theta)],   w' = the same form,
//
// and additive noise sigma G dW, G constant (its entries products of parameters too). The equations
// are text ("-eta*v - alpha*x - beta*x^3 + F*cos(theta)"), parsed once into a PolynomialSpec
// (polynomial_spec in io/polynomial_json.hpp); the rates evaluate its expanded terms in the order
// written, the Jacobian and the linear part are derived from the same terms.
//
// One type per state shape (Polynomial<Dof, Aux>, registered in models/registry.hpp); each holds
// its parameters' values and the terms' coefficients for them, and shares the parsed spec.
#include "escapade/core/system.hpp"
#include "escapade/models/rest_guesses.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace escapade {

inline constexpr int polynomial_max_terms = 96;       // terms over all rates
inline constexpr int polynomial_max_degree = 8;       // state factors of one term
inline constexpr int polynomial_max_parameters = 48;  // Omega included
inline constexpr int polynomial_max_harmonics = 4;    // cos(h theta), sin(h theta), h <= 4

// One expanded term: number * prod_i p_i^parameter_powers[i] * prod_j X_j^state_powers[j] * harmonic.
struct PolynomialTerm {
  double number = 1.0;
  std::vector<int> parameter_powers;  // one per parameter (Omega's is always 0)
  std::vector<int> state_powers;      // one per state component
  int harmonic = -1;                  // 2 (h - 1): cos(h theta), 2 (h - 1) + 1: sin(h theta); -1: none
};

// The parsed equations of a run-time model.
struct PolynomialSpec {
  int dof = 1, aux = 0;
  std::vector<std::string> states;               // q..., q'..., w...
  std::vector<std::string> parameters, help;     // names (Omega among them) and a line each
  std::vector<double> defaults;                  // the values the file gave
  int omega = 0;                                 // the index of Omega
  std::vector<std::string> rate_text;            // the rate of each state dof .. dim-1, as written
  std::vector<std::vector<PolynomialTerm>> rates;
  std::vector<std::vector<std::string>> noise_text;  // G's rows dof .. dim-1, as written ("" is 0)
  std::vector<std::vector<std::vector<PolynomialTerm>>> noise;
  std::array<double, 2> response_range{{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()}};
  std::vector<std::vector<double>> guesses;      // phase-0 points the user gave, each dim long
  int harmonics = 0;                             // the highest h used
};

// The kind of each shape (what --system and the registry call it; a file says "polynomial").
template <int Dof, int Aux>
struct PolynomialKind;
template <>
struct PolynomialKind<1, 0> {
  static constexpr const char* kind = "polynomial";
};
template <>
struct PolynomialKind<2, 0> {
  static constexpr const char* kind = "polynomial2";
};
template <>
struct PolynomialKind<1, 1> {
  static constexpr const char* kind = "polynomial1w";
};

// A term's coefficient at the parameters' values: the number first, then each power in order.
inline double polynomial_coefficient(const PolynomialTerm& t, const std::vector<double>& p) {
  double c = t.number;
  for (std::size_t i = 0; i < t.parameter_powers.size(); ++i) {
    for (int e = 0; e < t.parameter_powers[i]; ++e) c *= p[i];
    for (int e = 0; e > t.parameter_powers[i]; --e) c /= p[i];
  }
  return c;
}

template <int Dof, int Aux>
struct Polynomial {
  static constexpr const char* kind = PolynomialKind<Dof, Aux>::kind;
  static constexpr const char* equation =
      "a run-time model: each velocity's and auxiliary state's rate a polynomial in the state, with coefficients from "
      "named parameters and harmonic forcing cos/sin(h Omega t)";
  static constexpr int dof = Dof, dim = 2 * Dof + Aux, noise_dim = Dof + Aux, forcing_dim = 2 * polynomial_max_harmonics;
  static constexpr int rows = Dof + Aux;
  using State = Eigen::Matrix<double, dim, 1>;

  double Omega = 1.0;

  Polynomial() = default;
  explicit Polynomial(std::shared_ptr<const PolynomialSpec> spec) : spec_(std::move(spec)) {
    if (!spec_ || spec_->dof != Dof || spec_->aux != Aux)
      throw std::invalid_argument(std::string("a ") + kind + " model needs " + std::to_string(Dof) + " coordinates and " +
                                  std::to_string(Aux) + " auxiliary states");
    values_ = spec_->defaults;
    Omega = values_[std::size_t(spec_->omega)];
    compile();
  }
  bool defined() const { return spec_ != nullptr; }
  const PolynomialSpec& spec() const {
    if (!spec_) throw std::invalid_argument(std::string(kind) + " has no equations: give them with --model FILE");
    return *spec_;
  }

  // The run-time parameters (system.hpp): the spec's, Omega the member.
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
    compile();
  }
  std::string state_name(int i) const {
    if (spec_) return spec_->states[std::size_t(i)];
    return i < Dof ? "q" + std::to_string(i + 1) : i < 2 * Dof ? "v" + std::to_string(i - Dof + 1) : "w" + std::to_string(i - 2 * Dof + 1);
  }

  void validate() const {
    spec();
    for (int k = 0; k < terms_; ++k)
      if (!std::isfinite(coef_[k]))
        throw std::invalid_argument(std::string(kind) + ": a coefficient is not finite at these parameters (a parameter "
                                    "a term divides by is 0?)");
  }

  void forcing(double theta, double* out) const {
    for (int h = 0; h < polynomial_max_harmonics; ++h) {
      out[2 * h] = h < harmonics_ ? std::cos(double(h + 1) * theta) : 0.0;
      out[2 * h + 1] = h < harmonics_ ? std::sin(double(h + 1) * theta) : 0.0;
    }
  }

  // The terms of each rate in the order written: the coefficient, times the forcing factor, times
  // each state factor but the last, fused with the last into the sum (x^3 as ((c x) x) x).
  template <class Y, class DY>
  void rates(const double* f, const Y& y, DY& dy) const {
    for (int i = 0; i < Dof; ++i) dy[i] = y[Dof + i];
    for (int r = 0; r < rows; ++r) {
      double acc = 0.0;
      for (int k = begin_[r]; k < begin_[r + 1]; ++k) {
        double m = coef_[k];
        if (slot_[k] >= 0) m *= f[slot_[k]];
        const int n = count_[k];
        if (n == 0) {
          acc += m;
        } else {
          for (int j = 0; j < n - 1; ++j) m *= y[factor_[k][j]];
          acc = __builtin_fma(m, y[factor_[k][n - 1]], acc);
        }
      }
      dy[Dof + r] = acc;
    }
  }

  Eigen::Matrix<double, dim, dim> jacobian(double t, const State& y) const {
    double f[forcing_dim];
    forcing(Omega * t, f);
    Eigen::Matrix<double, dim, dim> j = Eigen::Matrix<double, dim, dim>::Zero();
    for (int i = 0; i < Dof; ++i) j(i, Dof + i) = 1.0;
    for (int r = 0; r < rows; ++r)
      for (int k = begin_[r]; k < begin_[r + 1]; ++k) {
        const double base = coef_[k] * (slot_[k] >= 0 ? f[slot_[k]] : 1.0);
        for (int d = 0; d < dim; ++d) {  // d/dX_d of the term: drop one of its X_d factors
          int times = 0;
          double rest = base;
          bool dropped = false;
          for (int q = 0; q < count_[k]; ++q) {
            if (factor_[k][q] == d) {
              ++times;
              if (!dropped) {
                dropped = true;
                continue;
              }
            }
            rest *= y[factor_[k][q]];
          }
          if (times) j(Dof + r, d) += times * rest;
        }
      }
    return j;
  }

  Eigen::Matrix<double, dim, noise_dim> diffusion() const {
    Eigen::Matrix<double, dim, noise_dim> g = Eigen::Matrix<double, dim, noise_dim>::Zero();
    if (!spec_) return g;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < noise_dim; ++c)
        for (const PolynomialTerm& t : spec_->noise[std::size_t(r)][std::size_t(c)]) g(Dof + r, c) += polynomial_coefficient(t, values_);
    return g;
  }

  // The terms of degree one without forcing (the splitting schemes solve them exactly).
  Eigen::Matrix<double, dim, dim> linear_part() const {
    Eigen::Matrix<double, dim, dim> l = Eigen::Matrix<double, dim, dim>::Zero();
    for (int i = 0; i < Dof; ++i) l(i, Dof + i) = 1.0;
    for (int r = 0; r < rows; ++r)
      for (int k = begin_[r]; k < begin_[r + 1]; ++k)
        if (count_[k] == 1 && slot_[k] < 0) l(Dof + r, factor_[k][0]) += coef_[k];
    return l;
  }

  // The file's guesses, then those from the rest states of the unforced system (models/rest_guesses.hpp).
  std::vector<State> orbit_guesses() const {
    std::vector<State> out;
    if (!spec_) return out;
    for (const std::vector<double>& g : spec_->guesses) out.push_back(Eigen::Map<const State>(g.data()));
    const Polynomial off = unforced();
    const std::vector<State> rest = rest_state_guesses<Dof, dim>(
        [&](const State& x) { return off.rates_at(x); }, [&](const State& x) { return off.jacobian(0.0, x); },
        [&](const State& e) { return first_harmonic(off, e); }, Omega);
    out.insert(out.end(), rest.begin(), rest.end());
    for (const State& g : settled_guesses(*this, rest)) out.push_back(g);
    return out;
  }

  // The file's range, else from the rest states' linear frequencies (models/rest_guesses.hpp).
  std::array<double, 2> response_range() const {
    if (spec_ && std::isfinite(spec_->response_range[0])) return spec_->response_range;
    const Polynomial off = unforced();
    return rest_frequency_range<Dof, dim>([&](const State& x) { return off.rates_at(x); },
                                          [&](const State& x) { return off.jacobian(0.0, x); }, Omega);
  }

 private:
  Polynomial unforced() const {
    Polynomial off = *this;
    off.harmonics_ = 0;
    return off;
  }
  State rates_at(const State& x) const {
    double f[forcing_dim] = {};
    State dy;
    rates(f, x, dy);
    return dy;
  }
  // The forcing's first harmonic at e: the rates with cos theta = 1, and with sin theta = 1, less
  // the unforced ones (b = c_cos - i c_sin).
  Eigen::Matrix<std::complex<double>, dim, 1> first_harmonic(const Polynomial& off, const State& e) const {
    double fc[forcing_dim] = {}, fs[forcing_dim] = {};
    fc[0] = 1.0;
    fs[1] = 1.0;
    State bc, bs;
    rates(fc, e, bc);
    rates(fs, e, bs);
    const State b0 = off.rates_at(e);
    Eigen::Matrix<std::complex<double>, dim, 1> b;
    for (int i = 0; i < dim; ++i) b[i] = std::complex<double>(bc[i] - b0[i], -(bs[i] - b0[i]));
    return b;
  }

  // The spec's terms as flat tables at the parameters' values (what rates reads).
  void compile() {
    terms_ = 0;
    harmonics_ = spec_->harmonics;
    for (int r = 0; r < rows; ++r) {
      begin_[r] = terms_;
      for (const PolynomialTerm& t : spec_->rates[std::size_t(r)]) {
        const int k = terms_++;
        coef_[k] = polynomial_coefficient(t, values_);
        slot_[k] = t.harmonic;
        count_[k] = 0;
        for (int d = 0; d < dim; ++d)
          for (int e = 0; e < t.state_powers[std::size_t(d)]; ++e) factor_[k][count_[k]++] = d;
      }
    }
    begin_[rows] = terms_;
  }

  std::shared_ptr<const PolynomialSpec> spec_;
  std::vector<double> values_;
  int terms_ = 0, harmonics_ = 0;
  std::array<int, rows + 1> begin_{};
  std::array<double, polynomial_max_terms> coef_{};
  std::array<int, polynomial_max_terms> slot_{}, count_{};
  std::array<std::array<int, polynomial_max_degree>, polynomial_max_terms> factor_{};
};

}  // namespace escapade
