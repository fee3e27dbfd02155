#include "escapade/io/model_json.hpp"

#include "escapade/io/text.hpp"
#include "escapade/models/registry.hpp"

#include <cmath>
#include <stdexcept>

namespace escapade {

template <class S>
nlohmann::json to_json(const S& m) {
  nlohmann::json j = {{"kind", S::kind}};
  for (const Parameter<S>& p : S::parameters) j[p.name] = m.*p.member;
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
    return m["kind"].get<std::string>();
  }
  return Duffing::kind;
}

template <class S>
S model_from_json(const nlohmann::json& record, const std::string& source, S model, bool every_parameter) {
  const nlohmann::json& m = model_object(record);
  if (!m.is_object()) throw std::invalid_argument(source + ": a model is a JSON object of its parameters");
  for (auto it = m.begin(); it != m.end(); ++it) {
    if (it.key() == "kind") {
      if (!it.value().is_string() || it.value().get<std::string>() != S::kind)
        throw std::invalid_argument(source + ": the model's kind is not " + S::kind);
      continue;
    }
    const Parameter<S>* p = find_parameter<S>(it.key());
    if (!p) {
      std::string known;
      for (const Parameter<S>& q : S::parameters) known += std::string(known.empty() ? "" : ", ") + q.name;
      throw std::invalid_argument(source + ": '" + quote_for_message(it.key()) + "' is not a parameter of " + S::kind + " (" +
                                  known + ")");
    }
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>()))
      throw std::invalid_argument(source + ": the model's " + quote_for_message(it.key()) + " must be a finite number");
    model.*(p->member) = it.value().get<double>();
  }
  std::string missing;
  for (const Parameter<S>& q : S::parameters)  // Omega is the run's (--Omega), and a sysid fit holds none
    if (every_parameter && std::string(q.name) != "Omega" && !m.contains(q.name))
      missing += std::string(missing.empty() ? "" : ", ") + q.name;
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
