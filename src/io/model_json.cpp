#include "escapade/io/model_json.hpp"

#include "escapade/io/polynomial_json.hpp"
#include "escapade/io/text.hpp"
#include "escapade/models/registry.hpp"

#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace escapade {

template <class S>
nlohmann::json to_json(const S& m) {
  if constexpr (is_function_model<S>::value) {
    // The record the Python side made (the function's name, its source, the jit), with the run's values.
    nlohmann::json j = nlohmann::json::parse(m.spec().record);
    j["parameters"] = nlohmann::json::object();
    for (std::size_t i = 0; i < parameter_count(m); ++i) j["parameters"][parameter_info(m, i).name] = parameter_value(m, i);
    return j;
  } else if constexpr (is_runtime_model<S>) {
    std::vector<double> values;
    for (std::size_t i = 0; i < parameter_count(m); ++i) values.push_back(parameter_value(m, i));
    return polynomial_json(m.spec(), values);
  }
  nlohmann::json j = {{"kind", S::kind}};
  for (std::size_t i = 0; i < parameter_count(m); ++i) j[parameter_info(m, i).name] = parameter_value(m, i);
  return j;
}

namespace {
// The object holding the model in a record: "model" at the top, under "settings", or the record.
const nlohmann::json& model_object(const nlohmann::json& record) {
  if (record.is_object() && record.contains("model") && record["model"].is_object()) return record["model"];
  if (record.is_object() && record.contains("settings") && record["settings"].is_object() &&
      record["settings"].contains("model") && record["settings"]["model"].is_object())
    return record["settings"]["model"];
  return record;
}
}  // namespace

std::string model_kind(const nlohmann::json& record) {
  const nlohmann::json& m = model_object(record);
  if (m.is_object() && m.contains("kind")) {
    if (!m["kind"].is_string()) throw std::invalid_argument("the model's \"kind\" must be a string");
    if (is_polynomial_model(m)) return polynomial_kind(m, "the model");
    return m["kind"].get<std::string>();
  }
  return Duffing::kind;
}

template <class S>
S model_from_json(const nlohmann::json& record, const std::string& source, S model, bool every_parameter) {
  const nlohmann::json& m = model_object(record);
  if (!m.is_object()) throw std::invalid_argument(source + ": a model is a JSON object of its parameters");
  if constexpr (is_function_model<S>::value) {
    // A function model is rebuilt from its function; a dict here only changes parameter values.
    if (m.contains("kind"))
      throw std::invalid_argument(source + ": a " + S::kind + " model is a Python function; rebuild it with "
                                  "escapade.python_model(function, **record['model'])");
    (void)every_parameter;
  } else if constexpr (is_runtime_model<S>) {
    // The equations with their parameters, or (no "kind") parameter values for the model given.
    if (m.contains("kind")) {
      if (!is_polynomial_model(m) || polynomial_kind(m, source) != S::kind)
        throw std::invalid_argument(source + ": the model is not a " + S::kind + " model");
      return S(polynomial_spec(m, source));
    }
    (void)every_parameter;
  }
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (it.key() == "kind") {
      if (!it.value().is_string() || it.value().get<std::string>() != S::kind)
        throw std::invalid_argument(source + ": the model's kind is not " + S::kind);
      continue;
    }
    const int p = find_parameter(model, it.key());
    if (p < 0)
      throw std::invalid_argument(source + ": '" + quote_for_message(it.key()) + "' is not a parameter of " + S::kind + " (" +
                                  parameter_list(model) + ")");
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      throw std::invalid_argument(source + ": the model's " + quote_for_message(it.key()) + " must be a finite number");
    set_parameter_value(model, std::size_t(p), it.value().get<double>());
  }
  std::string missing;
  for (std::size_t i = 0; i < parameter_count(model); ++i) {  // Omega is the run's (--Omega), and a sysid fit holds none
    const std::string name = parameter_info(model, i).name;
    if (every_parameter && name != "Omega" && !m.contains(name)) missing += (missing.empty() ? "" : ", ") + name;
  }
  if (!missing.empty())
    throw std::invalid_argument(source + ": the model lacks " + missing + " (a model file names every parameter of " +
                                S::kind + "; any escapade output's \"model\" does)");
  return model;
}

#define ESCAPADE_INSTANTIATE(M)                                  \
  template nlohmann::json to_json<M>(const M&);                  \
  template M model_from_json<M>(const nlohmann::json&, const std::string&, M, bool);
ESCAPADE_MODELS(ESCAPADE_INSTANTIATE)
#undef ESCAPADE_INSTANTIATE

}  // namespace escapade
