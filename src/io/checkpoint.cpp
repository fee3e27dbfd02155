#include "escapade/io/checkpoint.hpp"

#include "escapade/io/text.hpp"
#include "escapade/version.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace escapade {

namespace {
std::string checksum_of(const nlohmann::json& content) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : content.dump()) {
    h ^= std::uint8_t(c);
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h);
  return hex;
}
}  // namespace

nlohmann::json sealed(nlohmann::json c) {
  c.erase("checksum");
  c["checksum"] = checksum_of(c);
  return c;
}

nlohmann::json checkpoint_head(const std::string& command, const nlohmann::json& settings) {
  return {{"checkpoint", command}, {"version", version}, {"settings", settings}};
}

void check_checkpoint(const nlohmann::json& c, const std::string& command, const nlohmann::json& settings,
                      const std::string& source) {
  if (!c.is_object() || !c.contains("checkpoint") || !c["checkpoint"].is_string() || c["checkpoint"] != command ||
      !c.contains("settings"))
    throw std::invalid_argument(source + " is not an " + command + " checkpoint");
  if (!c.contains("version") || !c["version"].is_string())
    throw std::invalid_argument(source + " is not an " + command + " checkpoint");
  if (c.value("version", "") != std::string(version))
    throw std::invalid_argument(source + " was written by escapade " + quote_for_message(c["version"].get<std::string>()) +
                                ", not " + version +
                                ": resume it with that version, or start again");
  if (!c.contains("checksum") || sealed(c)["checksum"] != c["checksum"])
    throw std::invalid_argument(source + " is a damaged checkpoint: its checksum does not match its content "
                                "(a changed or cut file); start the run again");
  const nlohmann::json& theirs = c["settings"];
  for (auto it = settings.begin(); it != settings.end(); ++it)
    if (!theirs.contains(it.key()) || theirs[it.key()] != it.value())
      throw std::invalid_argument(source + " was made with other settings: " + it.key() + " is " +
                                  (theirs.contains(it.key()) ? quote_for_message(theirs[it.key()].dump(), 80) : "absent") +
                                  " there, " + quote_for_message(it.value().dump(), 80) + " here");
}

namespace {
nlohmann::json point_json(const SectionPoint& p) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < p.size(); ++i) j.push_back(p[i]);
  return j;
}
// A state of `dim` components (or none: a fresh trial, or a run-away at its first crossing), finite.
SectionPoint point_from(const nlohmann::json& j, int dim) {
  if (!j.is_array() || (j.size() != 0 && j.size() != std::size_t(dim)))
    throw std::invalid_argument("a state of " + std::to_string(j.size()) + " components, not " + std::to_string(dim));
  SectionPoint p(Eigen::Index(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) throw std::invalid_argument("a state component that is not a number");
    p[Eigen::Index(i)] = j[i].get<double>();
    if (!std::isfinite(p[Eigen::Index(i)])) throw std::invalid_argument("a state component that is not finite");
  }
  return p;
}
}  // namespace

nlohmann::json trial_checkpoint_json(const std::string& command, const nlohmann::json& settings,
                                     const std::vector<TrialResult>& finished, const std::vector<TrialStart>& pending) {
  nlohmann::json done = nlohmann::json::array(), rest = nlohmann::json::array();
  for (const TrialResult& r : finished) done.push_back({r.trial, to_string(r.outcome), r.periods, point_json(r.point)});
  for (const TrialStart& t : pending) rest.push_back({t.trial, t.periods, point_json(t.point)});
  nlohmann::json j = checkpoint_head(command, settings);
  j["finished"] = done;
  j["pending"] = rest;
  return sealed(j);
}

void read_trial_checkpoint(const nlohmann::json& c, const std::string& command, const nlohmann::json& settings,
                           const std::string& source, int dim, std::vector<TrialResult>& finished,
                           std::vector<TrialStart>& pending) {
  check_checkpoint(c, command, settings, source);
  try {
    finished.clear();
    pending.clear();
    const std::uint64_t first = settings.at("first_trial").get<std::uint64_t>();
    const std::uint64_t trials = settings.at("trials").get<std::uint64_t>();
    const std::int64_t horizon = settings.at("periods").get<std::int64_t>();
    std::vector<bool> seen(trials, false);
    const auto trial_of = [&](const nlohmann::json& r) {
      if (!r.is_array() || r.empty() || !r[0].is_number_integer() || r[0].get<std::int64_t>() < 0)
        throw std::invalid_argument("a trial without its index");
      const std::uint64_t i = r[0].get<std::uint64_t>();
      if (i < first || i >= first + trials || seen[i - first])
        throw std::invalid_argument("trial " + std::to_string(i) + " is outside the settings' trials, or there twice");
      seen[i - first] = true;
      return std::uint32_t(i);
    };
    const auto periods_of = [](const nlohmann::json& p) {
      if (!p.is_number_integer()) throw std::invalid_argument("periods that are not a whole number");
      return p.get<std::int64_t>();
    };
    for (const auto& r : c.at("finished")) {
      if (!r.is_array() || r.size() != 4) throw std::invalid_argument("a finished trial that is not [trial, outcome, periods, state]");
      TrialResult t{trial_of(r), outcome_named(r.at(1).get<std::string>()), periods_of(r.at(2)), point_from(r.at(3), dim)};
      const bool ok = t.outcome == Outcome::censored ? t.periods == horizon : (t.periods >= 1 && t.periods <= horizon);
      if (!ok)
        throw std::invalid_argument("trial " + std::to_string(t.trial) + " " + to_string(t.outcome) + " at period " +
                                    std::to_string(t.periods) + ", which a horizon of " + std::to_string(horizon) + " rules out");
      finished.push_back(t);
    }
    for (const auto& r : c.at("pending")) {
      if (!r.is_array() || r.size() != 3) throw std::invalid_argument("a pending trial that is not [trial, periods, state]");
      TrialStart t{trial_of(r), periods_of(r.at(1)), point_from(r.at(2), dim)};
      if (t.periods < 0 || t.periods >= horizon)
        throw std::invalid_argument("pending trial " + std::to_string(t.trial) + " at period " + std::to_string(t.periods) +
                                    ", outside [0, " + std::to_string(horizon) + ")");
      pending.push_back(t);
    }
    if (finished.size() + pending.size() != trials)
      throw std::invalid_argument(std::to_string(finished.size() + pending.size()) + " trials, not the settings' " +
                                  std::to_string(trials));
  } catch (const std::exception& e) {
    throw std::invalid_argument(source + " is a damaged checkpoint: " + quote_for_message(e.what(), 200));
  }
}

}  // namespace escapade
