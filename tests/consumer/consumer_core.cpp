// Header-only use: the high attractor at the paper's Omega, and Liouville's det(M) = exp(-eta T).
#include <escapade/core/orbit/attractors.hpp>
#include <escapade/models/duffing.hpp>

#include <cmath>
#include <cstdio>

int main() {
  static_assert(escapade::check_system<escapade::Duffing>());
  const escapade::Duffing model;
  const auto attractors = escapade::bistable_attractors(escapade::find_period_one_orbits(model));
  if (!attractors) return 1;
  const double det = attractors->high.monodromy.determinant();
  const double liouville = std::exp(-model.eta * escapade::period(model));
  std::printf("det M = %.12f, exp(-eta T) = %.12f\n", det, liouville);
  return std::fabs(det - liouville) < 1e-10 ? 0 : 1;
}
