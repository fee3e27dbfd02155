#pragma once
// Explicit Euler-Maruyama for dx = v dt, dv = a(t, x, v) dt + sigma dW (the paper's scheme):
//   x' = x + v dt,   v' = v + a(t, x, v) dt + sigma sqrt(dt) z.
// Strong order 1/2, weak order 1 (additive noise: strong order 1 as well). It adds about dt of
// anti-damping to the energy decay rate (eta), so dt = 1e-4 against eta = 0.009 is converged.
//
// A whole number of steps per forcing period, so that every phase-0 section crossing falls on a
// step: dt_eff = T / round(T / dt). Trials advance in lockstep blocks of `Lanes`; the forcing is
// tabulated once per step of the period and shared by the block.
#include "escapade/rng/normal_stream.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace escapade {

struct StepGrid {
  std::int64_t steps_per_period = 0;
  double dt = 0.0;  // the step actually used, dt_eff

  template <class Model>
  static StepGrid for_model(const Model& model, double dt_requested) {
    const double T = model.period();
    if (!(dt_requested > 0.0) || !(dt_requested <= T))
      throw std::invalid_argument("dt must be positive and no larger than the forcing period");
    StepGrid grid;
    grid.steps_per_period = std::max<std::int64_t>(1, std::llround(T / dt_requested));
    grid.dt = T / double(grid.steps_per_period);
    return grid;
  }
};

template <class Model>
struct EulerMaruyama {
  static constexpr double strong_order = 0.5;
  static constexpr double weak_order = 1.0;
  static constexpr const char* name = "euler-maruyama";

  Model model;
  StepGrid grid;
  double sigma = 0.0;
  std::vector<double> forcing_table;  // forcing at t = k dt, k = 0 .. steps_per_period-1

  EulerMaruyama(const Model& m, const StepGrid& g, double noise) : model(m), grid(g), sigma(noise) {
    forcing_table.resize(std::size_t(grid.steps_per_period));
    for (std::int64_t k = 0; k < grid.steps_per_period; ++k) forcing_table[std::size_t(k)] = model.forcing(double(k) * grid.dt);
  }

  // Advances every lane `count` steps from step index `step` (the global step count since t = 0),
  // with normals z[s * Lanes + lane] for s = 0 .. count-1.
  template <int Lanes>
  void advance(double (&x)[Lanes], double (&v)[Lanes], std::int64_t step, int count, const double* __restrict z) const {
    const double dt = grid.dt, noise = sigma * std::sqrt(grid.dt);
    std::int64_t phase = step % grid.steps_per_period;
    for (int s = 0; s < count; ++s) {
      const double f = forcing_table[std::size_t(phase)];
      if (++phase == grid.steps_per_period) phase = 0;
      const double* __restrict zs = z + std::size_t(s) * Lanes;
#pragma omp simd
      for (int l = 0; l < Lanes; ++l) {
        const double a = model.acceleration(x[l], v[l], f);
        x[l] += v[l] * dt;
        v[l] += a * dt + noise * zs[l];
      }
    }
  }
};

}  // namespace escapade
