#pragma once
// The one converter from the library's records to Python: a JSON value (the schema the commands
// write) becomes dicts, lists and numbers, numeric arrays becoming numpy arrays (null inside one:
// NaN); a Table becomes a dict of numpy columns. So Python sees the very keys the files hold.
#include "escapade/io/json.hpp"
#include "escapade/io/table.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace escapade::bindings {

namespace py = pybind11;

inline py::array_t<double> numpy(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

// A numpy array of strings (dtype str), so that `column == "stable"` compares elementwise.
inline py::object string_array(const std::vector<std::string>& v) {
  using namespace pybind11::literals;
  py::list l;
  for (const std::string& s : v) l.append(s);
  return py::module_::import("numpy").attr("array")(l, "dtype"_a = "str");
}

namespace detail {
inline bool numeric(const nlohmann::json& j) { return j.is_number() || j.is_null(); }
inline bool numeric_array(const nlohmann::json& j) {
  if (!j.is_array() || j.empty()) return false;
  bool any_number = false;
  for (const auto& e : j) {
    if (!numeric(e)) return false;
    any_number = any_number || e.is_number();
  }
  return any_number;
}
inline bool integer_array(const nlohmann::json& j) {
  for (const auto& e : j)
    if (!e.is_number_integer()) return false;
  return true;
}
inline double as_double(const nlohmann::json& e) {
  return e.is_null() ? std::numeric_limits<double>::quiet_NaN() : e.get<double>();
}
}  // namespace detail

inline py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return std::move(d);
    }
    default: break;
  }
  // Arrays: numbers become a numpy vector; rows of numbers of one length a numpy matrix.
  if (detail::numeric_array(j)) {
    if (detail::integer_array(j)) {
      py::array_t<std::int64_t> a(j.size());
      auto m = a.mutable_unchecked<1>();
      for (std::size_t i = 0; i < j.size(); ++i) m(py::ssize_t(i)) = j[i].get<std::int64_t>();
      return std::move(a);
    }
    py::array_t<double> a(j.size());
    auto m = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < j.size(); ++i) m(py::ssize_t(i)) = detail::as_double(j[i]);
    return std::move(a);
  }
  const bool matrix = !j.empty() && j[0].is_array() && std::all_of(j.begin(), j.end(), [&](const nlohmann::json& row) {
    return detail::numeric_array(row) && row.size() == j[0].size();
  });
  if (matrix) {
    py::array_t<double> a({py::ssize_t(j.size()), py::ssize_t(j[0].size())});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < j.size(); ++i)
      for (std::size_t k = 0; k < j[i].size(); ++k) m(py::ssize_t(i), py::ssize_t(k)) = detail::as_double(j[i][k]);
    return std::move(a);
  }
  py::list l;
  for (const auto& e : j) l.append(to_python(e));
  return std::move(l);
}

// The columns of a table, by name: numbers as float64 (int64 for integer columns), strings as str.
inline py::dict to_python(const Table& t) {
  py::dict d;
  for (const Column& c : t.columns) {
    if (!c.strings.empty()) {
      d[py::str(c.name)] = string_array(c.strings);
    } else if (c.integer) {
      py::array_t<std::int64_t> a(c.numbers.size());
      auto m = a.mutable_unchecked<1>();
      for (std::size_t i = 0; i < c.numbers.size(); ++i) m(py::ssize_t(i)) = std::llround(c.numbers[i]);
      d[py::str(c.name)] = a;
    } else {
      d[py::str(c.name)] = numpy(c.numbers);
    }
  }
  return d;
}

// A Python dict (the keyword arguments of a model) as JSON, for model_from_json.
inline nlohmann::json to_json_value(const py::handle& h) {
  if (py::isinstance<py::bool_>(h)) return h.cast<bool>();
  if (py::isinstance<py::int_>(h)) return h.cast<long long>();
  if (py::isinstance<py::float_>(h)) return h.cast<double>();
  if (py::isinstance<py::str>(h)) return h.cast<std::string>();
  if (py::isinstance<py::dict>(h)) {
    nlohmann::json j = nlohmann::json::object();
    for (auto item : h.cast<py::dict>()) j[py::str(item.first).cast<std::string>()] = to_json_value(item.second);
    return j;
  }
  if (py::isinstance<py::list>(h) || py::isinstance<py::tuple>(h)) {  // a run-time model's names and rows
    nlohmann::json j = nlohmann::json::array();
    for (const py::handle& item : h) j.push_back(to_json_value(item));
    return j;
  }
  if (h.is_none()) return nullptr;
  if (py::isinstance<py::array>(h)) return to_json_value(h.attr("tolist")());  // a record's rows, as results hold them
  if (py::hasattr(h, "__float__")) return h.cast<double>();  // numpy scalars
  throw std::invalid_argument("cannot read " + py::repr(h).cast<std::string>() + " as a number or a string");
}

}  // namespace escapade::bindings
