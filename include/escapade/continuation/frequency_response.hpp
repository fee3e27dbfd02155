#pragma once
// The frequency response of the period-1 orbits: pseudo-arclength continuation in Omega of the
// phase-0 fixed points of the period map, G(y0, Omega) = P(y0; Omega) - y0 = 0, through its folds.
// One connected curve over [omega_min, omega_max]: for the softening oscillator the low branch,
// the saddle branch and the high branch, with the folds (jump-up and jump-down frequencies) and
// any period doubling refined on the curve.
#include "escapade/orbit/shooting.hpp"

#include <string>
#include <vector>

namespace escapade {

struct ContinuationSettings {
  double omega_min = 0.75, omega_max = 1.05;
  double initial_step = 0.005;        // arclength in (x0, v0, Omega)
  double min_step = 1e-7, max_step = 0.02;
  int max_points = 20000;
  int steps_per_period = 1024;        // RK4 steps of the period map
  double tolerance = 1e-11;           // on |P(y0) - y0|
  double special_tolerance = 1e-10;   // on Omega at folds and period doublings
  double f_n = 20.0;                  // natural frequency in Hz: f = Omega f_n
};

struct ResponsePoint {
  double omega = 0.0;
  PeriodicOrbit orbit;
  std::string branch;  // "low", "saddle", "high" for a curve with two folds, else "single" or "segment-k"
};

struct SpecialPoint {
  enum class Kind { fold, period_doubling } kind = Kind::fold;
  double omega = 0.0;
  PeriodicOrbit orbit;
  std::string name;  // "jump-up", "jump-down", "fold", "period-doubling"
};

struct FrequencyResponse {
  Duffing model;
  ContinuationSettings settings;
  std::vector<ResponsePoint> points;     // in order along the curve
  std::vector<SpecialPoint> folds;       // in order along the curve
  std::vector<SpecialPoint> period_doublings;
  int period_map_evaluations = 0;
  // False when the curve did not leave [omega_min, omega_max] within max_points (a closed curve,
  // or one that turns back and forth): the points are then not the whole response.
  bool complete = false;
};

// Starts from the lowest-amplitude orbit at omega_min. Throws std::runtime_error when no orbit is
// found there or the continuation cannot proceed (the step falls below min_step).
FrequencyResponse continue_frequency_response(const Duffing& model, const ContinuationSettings& settings = {});

// The orbits where the curve crosses `omega`, each refined by shooting at that Omega; sorted by
// amplitude.
std::vector<PeriodicOrbit> orbits_at(const FrequencyResponse& response, double omega, const ShootingOptions& options = {});

// Every period-1 orbit at model.Omega, found by continuing from a quarter of the way below the
// lower of Omega and the linear resonance, past the harmonic-balance folds, then shooting at each
// crossing: unlike guesses, it does not miss an orbit near a fold.
std::vector<PeriodicOrbit> continued_orbits(const Duffing& model, const ShootingOptions& options = {});

}  // namespace escapade
