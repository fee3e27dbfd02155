#pragma once
// A run-time model (models/polynomial.hpp) as JSON, both ways. The object a user writes:
//
//   {"kind": "polynomial",
//    "coordinates": ["x"],                       the displacements q
//    "velocities": ["v"],                        optional: v, v1 v2 .. for x, x1 x2 .., else q_dot
//    "auxiliary": ["w"],                         optional: further states (a noise filter's)
//    "parameters": {"eta": 0.009, ..., "Omega": 0.9},
//    "equations": {"v": "-eta*v - alpha*x - beta*x^3 + F*cos(theta)", "w": "..."},
//    "noise": {"v": "1"},                        optional: G's row of each state, a string (its own
//                                                noise column) or a list (every column); default 1
//                                                on each velocity
//    "help": {"eta": "damping"}, "response_range": [lo, hi], "guesses": [[...], ...]}  optional
//
// An equation is a sum of products of numbers, parameters, state components (integer powers,
// x^3 or x**3) and at most one forcing factor cos(h*theta) or sin(h*Omega*t), h = 1 .. 4;
// parameters may divide (1/tau), states may not. Every output's "model" is this object with the
// run's parameter values, so --model reads it back.
#include "escapade/models/polynomial.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace escapade {

// Whether a model object is a run-time model ({"kind": "polynomial", ...}).
bool is_polynomial_model(const nlohmann::json& model);

// The registered kind of its shape ("polynomial", "polynomial2", "polynomial1w"); std::invalid_argument
// naming `source` for a shape escapade does not instantiate.
std::string polynomial_kind(const nlohmann::json& model, const std::string& source);

// The parsed equations; std::invalid_argument naming `source` and the problem (an unknown name, a
// bad power, a product of two forcing factors, a noise row of the wrong length, ...).
std::shared_ptr<const PolynomialSpec> polynomial_spec(const nlohmann::json& model, const std::string& source);

// The object above with these parameter values (values[i] for spec.parameters[i]).
nlohmann::json polynomial_json(const PolynomialSpec& spec, const std::vector<double>& values);

}  // namespace escapade
