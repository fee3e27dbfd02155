#pragma once
// Large-step schemes that split the drift: f(t, X) = L X + N(t, X) with L the system's constant
// linear part (s.linear_part()), solved exactly with its noise, and N the rest (the nonlinear
// force and the forcing), applied as kicks at the right times.
//
// * OuStrang: half kick e^{0} N(t_n) h/2, the exact Ornstein-Uhlenbeck step of dX = L X dt +
//   sigma G dW over h (X <- E X + chol(Q) z, E = exp(L h), Q = int_0^h e^{L s} G G^T e^{L^T s} ds by
//   Van Loan's block exponential), half kick at t_{n+1}. Exact for linear systems at any step
//   (mean and covariance); weak order 2 when N depends on the displacements and time only.
//   It draws dim normals a step (the exact covariance couples position and velocity).
// * Baoab: Leimkuhler and Matthews' splitting of Langevin dynamics (2013), B A O A B: half kick by
//   the force without its linear friction, half drift of the displacements, the exact OU step of
//   the velocities under their linear friction and noise, half drift, half kick; one normal per
//   velocity a step, weak order 2. For systems X = (q, q') with white noise in q' and a diagonal
//   friction block of L.
#include "escapade/core/sde/steppers.hpp"
#include "escapade/core/system.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace escapade {

namespace detail {
template <class S, class = void>
struct has_linear_part : std::false_type {};
template <class S>
struct has_linear_part<S, void_t<decltype(std::declval<const S&>().linear_part())>> : std::true_type {};

template <class S>
Eigen::Matrix<double, S::dim, S::dim> linear_part_of(const S& s, const char* scheme) {
  if constexpr (has_linear_part<S>::value) {
    return s.linear_part();
  } else {
    throw std::invalid_argument(std::string("the ") + scheme + " scheme needs the system's linear part: " + S::kind +
                                " declares no linear_part()");
  }
}

// A square root C of a symmetric positive semi-definite Q (C C^T = Q), by its eigenvectors: Q of a
// lightly damped oscillator over a short step is nearly singular, where Cholesky fails.
template <int N>
Eigen::Matrix<double, N, N> psd_sqrt(const Eigen::Matrix<double, N, N>& q) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(0.5 * (q + q.transpose()));
  const Eigen::Matrix<double, N, 1> d = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return eig.eigenvectors() * d.asDiagonal();
}
}  // namespace detail

// The exact step of dX = L X dt + G dW over h: E = exp(L h) and the covariance Q it accumulates,
// from one exponential of [[-L, G G^T], [0, L^T]] h (Van Loan 1978).
template <int N>
struct LinearStep {
  Eigen::Matrix<double, N, N> E, Q;
};
template <int N, int M>
LinearStep<N> exact_linear_step(const Eigen::Matrix<double, N, N>& L, const Eigen::Matrix<double, N, M>& G, double h) {
  Eigen::Matrix<double, 2 * N, 2 * N> c = Eigen::Matrix<double, 2 * N, 2 * N>::Zero();
  c.template topLeftCorner<N, N>() = -L * h;
  c.template topRightCorner<N, N>() = G * G.transpose() * h;
  c.template bottomRightCorner<N, N>() = L.transpose() * h;
  const Eigen::Matrix<double, 2 * N, 2 * N> b = c.exp();
  LinearStep<N> s;
  s.E = b.template bottomRightCorner<N, N>().transpose();
  s.Q = s.E * b.template topRightCorner<N, N>();
  s.Q = 0.5 * (s.Q + s.Q.transpose());
  return s;
}

template <class S>
class OuStrang {
 public:
  using System = S;
  static constexpr const char* name = "ou-strang";
  static constexpr double strong_order = 1.0, weak_order = 2.0;
  static constexpr int normals_per_step = S::dim;
  using Matrix = Eigen::Matrix<double, S::dim, S::dim>;

  OuStrang(const S& s, double dt, double sigma) : s_(s), half_(0.5 * dt) {
    if constexpr (detail::has_linear_part<S>::value) {
      l_ = detail::linear_part_of(s, name);
      const LinearStep<S::dim> step = exact_linear_step<S::dim, S::noise_dim>(l_, s.diffusion(), dt);
      e_ = step.E;
      c_ = sigma * detail::psd_sqrt<S::dim>(step.Q);
    } else {
      detail::linear_part_of(s, name);  // throws, naming the system
    }
  }

  template <class Y>
  void step(const double* f_now, const double* f_next, Y& y, const double* z, int stride) const {
    constexpr int n = S::dim;
    kick(f_now, y);
    double w[n];
    for (int i = 0; i < n; ++i)
      w[i] = detail::row_dot(e_, i, [&](int j) { return y[j]; }) + detail::row_dot(c_, i, [&](int j) { return z[j * stride]; });
    for (int i = 0; i < n; ++i) y[i] = w[i];
    kick(f_next, y);
  }

  const S& system() const { return s_; }

 private:
  // y += h/2 N(t, y), N = f - L y: only the rows the nonlinear force and the forcing act on move.
  template <class Y>
  void kick(const double* f, Y& y) const {
    constexpr int n = S::dim;
    double r[n];
    s_.rates(f, y, r);
    double k[n];
    for (int i = 0; i < n; ++i) k[i] = r[i] - detail::row_dot(l_, i, [&](int j) { return y[j]; });
    for (int i = 0; i < n; ++i) y[i] += half_ * k[i];
  }

  S s_;
  double half_;
  Matrix l_ = Matrix::Zero(), e_ = Matrix::Identity(), c_ = Matrix::Zero();
};

template <class S>
class Baoab {
 public:
  using System = S;
  static constexpr const char* name = "baoab";
  static constexpr double strong_order = 1.0, weak_order = 2.0;
  static constexpr int normals_per_step = S::dof;
  static constexpr int dof = S::dof;

  Baoab(const S& s, double dt, double sigma) : s_(s), half_(0.5 * dt) {
    if constexpr (S::dim != 2 * S::dof) {
      throw std::invalid_argument(std::string("the baoab scheme needs a state (q, q') with white noise in q': ") +
                                  S::kind + " has auxiliary states (use ou-strang)");
    } else if constexpr (detail::has_linear_part<S>::value) {
      const auto l = detail::linear_part_of(s, name);
      const auto g = s.diffusion();
      for (int i = 0; i < dof; ++i) {
        for (int j = 0; j < S::dim; ++j) {
          if (j != dof + i && l(dof + i, j) != 0.0 && j >= dof)
            throw std::invalid_argument("the baoab scheme needs a diagonal friction block in the linear part");
        }
        for (int k = 0; k < S::noise_dim; ++k)
          if (g(i, k) != 0.0) throw std::invalid_argument("the baoab scheme needs noise in the velocities only");
        const double gamma = -l(dof + i, dof + i);  // the linear friction of velocity i
        double g2 = 0.0;
        for (int k = 0; k < S::noise_dim; ++k) g2 += g(dof + i, k) * g(dof + i, k);
        friction_[i] = -gamma;
        decay_[i] = std::exp(-gamma * dt);
        noise_[i] = sigma * std::sqrt(g2 * (gamma != 0.0 ? -std::expm1(-2.0 * gamma * dt) / (2.0 * gamma) : dt));
      }
    } else {
      detail::linear_part_of(s, name);  // throws, naming the system
    }
  }

  template <class Y>
  void step(const double* f_now, const double* f_next, Y& y, const double* z, int stride) const {
    kick(f_now, y);
    for (int i = 0; i < dof; ++i) y[i] += half_ * y[dof + i];
    for (int i = 0; i < dof; ++i) y[dof + i] = decay_[i] * y[dof + i] + noise_[i] * z[i * stride];
    for (int i = 0; i < dof; ++i) y[i] += half_ * y[dof + i];
    kick(f_next, y);
  }

  const S& system() const { return s_; }

 private:
  // The velocities' half kick by the force less its linear friction.
  template <class Y>
  void kick(const double* f, Y& y) const {
    double r[S::dim];
    s_.rates(f, y, r);
    for (int i = 0; i < dof; ++i) y[dof + i] += half_ * (r[dof + i] - friction_[i] * y[dof + i]);
  }

  S s_;
  double half_;
  double friction_[S::dof] = {}, decay_[S::dof] = {}, noise_[S::dof] = {};
};

}  // namespace escapade
