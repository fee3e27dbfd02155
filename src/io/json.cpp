#include "escapade/io/json.hpp"

#include "escapade/io/text.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

namespace escapade {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

namespace {
// The deepest nesting of arrays and objects outside strings; the first NUL byte's offset, if any.
int nesting(const std::string& text, std::size_t& nul) {
  int depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  nul = std::string::npos;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0' && nul == std::string::npos) nul = i;
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}
}  // namespace

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  const auto refuse = [&](const std::string& why) { return std::invalid_argument(source + " is not JSON: " + why); };
  std::size_t nul = 0;
  if (nesting(text, nul) > max_json_depth)
    throw refuse("nested deeper than " + std::to_string(max_json_depth) + " levels");
  if (nul != std::string::npos) throw refuse("a NUL byte at offset " + std::to_string(nul));
  // Each object's keys, to refuse a key given twice (which of the two would count is arbitrary).
  std::vector<std::set<std::string>> keys;
  std::string duplicate;
  const nlohmann::json::parser_callback_t each = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using E = nlohmann::json::parse_event_t;
    if (event == E::object_start) keys.emplace_back();
    if (event == E::object_end && !keys.empty()) keys.pop_back();
    if (event == E::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second && duplicate.empty())
      duplicate = parsed.get<std::string>();
    return true;
  };
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text, each);
  } catch (const nlohmann::json::exception& e) {
    throw refuse(quote_for_message(e.what(), 160));
  }
  if (!duplicate.empty()) throw refuse("the key '" + quote_for_message(duplicate) + "' twice in one object");
  return j;
}

}  // namespace escapade
