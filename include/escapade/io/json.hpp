#pragma once
// The JSON mechanisms every record uses: one convention for numbers that are not (null), vectors
// and matrices as arrays, and the one parser of a whole text with one-line errors.
#include <nlohmann/json.hpp>

#include <string>

namespace escapade {

// JSON has no inf or NaN: an unbounded or undefined number is null.
nlohmann::json number(double v);

// The components of any indexable vector (an Eigen vector or row), each through number().
template <class Y>
nlohmann::json vector_json(const Y& y) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < int(y.size()); ++i) j.push_back(number(y[i]));
  return j;
}

// The rows of a matrix, each through vector_json.
template <class M>
nlohmann::json matrix_json(const M& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < int(m.rows()); ++i) j.push_back(vector_json(m.row(i)));
  return j;
}

// The deepest nesting of arrays and objects a parsed text may have (every record is far shallower).
inline constexpr int max_json_depth = 64;

// The whole text as one JSON value (trailing content, a NUL byte, a key twice in one object or a
// nesting deeper than max_json_depth is an error); std::invalid_argument "source is not JSON:
// why", on one line, otherwise.
nlohmann::json parse_json(const std::string& text, const std::string& source);

}  // namespace escapade
