#include "escapade/statistics/distributions.hpp"

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <limits>
#include <stdexcept>
#include <string>

namespace escapade {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();

void require_probability(double p, const char* who) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument(std::string(who) + ": p must lie in [0, 1]");
}
void require_dof(double dof, const char* who) {
  if (!(dof > 0.0) || dof == infinity) throw std::invalid_argument(std::string(who) + ": dof must be > 0 and finite");
}
}  // namespace

double normal_quantile(double p) {
  require_probability(p, "normal_quantile");
  if (p == 0.0) return -infinity;
  if (p == 1.0) return infinity;
  return boost::math::quantile(boost::math::normal_distribution<double>(), p);
}

double chi_square_quantile(double p, double dof) {
  require_probability(p, "chi_square_quantile");
  require_dof(dof, "chi_square_quantile");
  if (p == 0.0) return 0.0;
  if (p == 1.0) return infinity;
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dof), p);
}

double student_t_quantile(double p, double dof) {
  require_probability(p, "student_t_quantile");
  require_dof(dof, "student_t_quantile");
  if (p == 0.0) return -infinity;
  if (p == 1.0) return infinity;
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

double beta_quantile(double p, double a, double b) {
  require_probability(p, "beta_quantile");
  require_dof(a, "beta_quantile");
  require_dof(b, "beta_quantile");
  if (p == 0.0) return 0.0;
  if (p == 1.0) return 1.0;
  return boost::math::quantile(boost::math::beta_distribution<double>(a, b), p);
}

}  // namespace escapade
