#pragma once
// A model as JSON, both ways: {"kind": S::kind, and every parameter}, as every output of escapade
// names the model that made it, and back from any such output.
#include <nlohmann/json.hpp>

#include <string>

namespace escapade {

// {"kind": S::kind, and every parameter}.
template <class S>
nlohmann::json to_json(const S& model);

// The model of a record: the object itself, or its "model" (as every output of escapade has it,
// at the top or under "settings"). Every key must be a parameter of S (or its "kind", which must
// be S::kind), each a finite number; with `every_parameter` (a model file) every parameter of S but
// Omega (the run's frequency, which a sysid fit does not hold) must be there, so that a partial
// file never runs on silent defaults. std::invalid_argument naming `source` and the key
// otherwise.
template <class S>
S model_from_json(const nlohmann::json& record, const std::string& source, S model = S{}, bool every_parameter = false);

// The kind of the model a record holds ("duffing" when it names none).
std::string model_kind(const nlohmann::json& record);

}  // namespace escapade
