// Header-only use: the high attractor at the paper's Omega, and Liouville's det(M) = exp(-eta T).
#include <escapade/core/orbit/attractors.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const escapade::Duffing model;
  const auto attractors = escapade::bistable_attractors(model);
  if (!attractors) return 1;
  const double det = attractors->high.monodromy.determinant();
  const double liouville = std::exp(-model.eta * model.period());
  std::printf("det M = %.12f, exp(-eta T) = %.12f\n", det, liouville);
  return std::fabs(det - liouville) < 1e-10 ? 0 : 1;
}
