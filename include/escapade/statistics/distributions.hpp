#pragma once
// The quantiles the intervals need, from Boost.Math: the standard normal, the chi-square (exact
// Poisson intervals), Student's t (the mean of independent runs) and the beta (exact binomial intervals). Each is -inf/0 and +inf at the
// ends of [0, 1] and throws std::invalid_argument outside it.
namespace escapade {

double normal_quantile(double p);
// dof > 0, not necessarily an integer.
double chi_square_quantile(double p, double dof);
// dof > 0.
double student_t_quantile(double p, double dof);
// The Beta(a, b) quantile, a, b > 0 (Clopper-Pearson intervals of a binomial proportion).
double beta_quantile(double p, double a, double b);

}  // namespace escapade
