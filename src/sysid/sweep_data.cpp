#include "escapade/sysid/sweep_data.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <optional>
#include <sstream>

namespace escapade {

namespace {

constexpr double two_pi = 6.283185307179586476925286766559;

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// One record of the CSV: its cells and the line it starts on.
struct Record {
  int line = 0;
  std::vector<std::string> cells;
};

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw SweepFormatError(source_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + reason);
  }

  // The records of the whole text (RFC 4180, with comments and blank lines skipped).
  std::vector<Record> records(const std::string& text) const {
    std::vector<Record> out;
    std::size_t i = 0;
    int line = 1;
    const std::size_t n = text.size();
    auto blank = [&](std::size_t k) { return k < n && (text[k] == ' ' || text[k] == '\t'); };
    auto line_end = [&](std::size_t k) { return k < n && (text[k] == '\n' || text[k] == '\r'); };
    auto skip_line_end = [&]() {  // at a line end: past it (CRLF, LF or CR), one line further
      if (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') ++i;
      ++i;
      ++line;
    };
    while (i < n) {
      while (blank(i)) ++i;
      if (i >= n) break;
      if (line_end(i)) {  // a blank line
        skip_line_end();
        continue;
      }
      if (text[i] == '#') {  // a comment line
        while (i < n && !line_end(i)) ++i;
        if (i < n) skip_line_end();
        continue;
      }
      Record r;
      r.line = line;
      while (true) {  // one cell per pass
        while (blank(i)) ++i;
        std::string cell;
        const std::size_t number = r.cells.size() + 1;
        if (i < n && text[i] == '"') {
          const int opened = line;
          ++i;
          while (true) {
            if (i >= n)
              fail(opened, "unterminated quote: the quoted cell " + std::to_string(number) +
                               " that starts on this line runs to the end of the file");
            if (text[i] == '"') {
              if (i + 1 < n && text[i + 1] == '"') {  // a doubled quote: one quote in the cell
                cell += '"';
                i += 2;
                continue;
              }
              ++i;
              break;
            }
            if (text[i] == '\r' || text[i] == '\n') {  // a line end inside the quotes is part of the cell
              if (text[i] == '\r' && i + 1 < n && text[i + 1] == '\n') cell += text[i++];
              cell += text[i++];
              ++line;
              continue;
            }
            cell += text[i++];
          }
          while (blank(i)) ++i;
          if (i < n && text[i] != ',' && !line_end(i))
            fail(line, "text after the closing quote of cell " + std::to_string(number) + " ('" +
                           quote_for_message(text.substr(i, 41)) + "'); a quote inside a cell is written twice");
        } else {
          const std::size_t start = i;
          while (i < n && text[i] != ',' && !line_end(i)) {
            if (text[i] == '"')
              fail(line, "a quote inside the unquoted cell " + std::to_string(number) + " ('" +
                             quote_for_message(text.substr(start, std::min<std::size_t>(i - start + 1, 41))) +
                             "'): quote the whole cell and write each quote in it twice");
            ++i;
          }
          std::size_t end = i;
          while (end > start && (text[end - 1] == ' ' || text[end - 1] == '\t')) --end;
          cell.assign(text, start, end - start);
        }
        r.cells.push_back(std::move(cell));
        if (i < n && text[i] == ',') {
          ++i;
          continue;
        }
        if (i < n) skip_line_end();  // at a line end (or the end of the text)
        break;
      }
      out.push_back(std::move(r));
    }
    return out;
  }

  // A cell of a numeric column as a finite double: plain decimal notation only (no hex, no inf or
  // nan, independent of the locale).
  double number(const std::string& cell, int line, const std::string& column) const {
    const std::string where = "column '" + quote_for_message(column) + "'";
    if (cell.empty()) fail(line, where + " is empty");
    const bool plain = std::all_of(cell.begin(), cell.end(), [](char c) {
      return (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
    });
    char* end = nullptr;
    errno = 0;
    const double v = plain ? std::strtod(cell.c_str(), &end) : 0.0;
    if (!plain || end != cell.c_str() + cell.size()) {
      const bool comma = cell.find(',') != std::string::npos;
      fail(line, where + " holds '" + quote_for_message(cell) + "', not a finite number" +
                     (comma ? " (the decimal separator is '.')" : ""));
    }
    if (!std::isfinite(v)) fail(line, where + " holds '" + quote_for_message(cell) + "', not a finite number (it overflows a double)");
    return v;
  }

 private:
  std::string source_;
};

std::string list_of(const std::vector<std::string>& names) {
  std::string out;
  std::size_t k = 0;
  for (; k < names.size() && k < 8; ++k) out += (k ? ", " : "") + quote_for_message(names[k], 20);
  if (k < names.size()) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out.empty() ? "no names" : out;
}

struct Row {
  int line;
  double frequency, amplitude, order;
  std::string branch, direction;
};

}  // namespace


std::vector<int> branches_from_sweep(const std::vector<double>& amplitude, const std::string& direction) {
  const int start = direction == "down" ? +1 : -1;
  std::vector<int> sign(amplitude.size(), start);
  if (amplitude.size() < 2) return sign;
  const auto [lo, hi] = std::minmax_element(amplitude.begin(), amplitude.end());
  std::size_t jump = 0;
  double largest = 0.0;
  for (std::size_t i = 1; i < amplitude.size(); ++i) {
    const double d = std::fabs(amplitude[i] - amplitude[i - 1]);
    if (d > largest) largest = d, jump = i;
  }
  if (largest >= 0.25 * (*hi - *lo) && largest > 0.0)
    for (std::size_t i = jump; i < sign.size(); ++i) sign[i] = -start;
  return sign;
}

SweepData read_sweep_csv(std::istream& in, const std::string& source, const SweepReadOptions& options) {
  const Reader reader(source);
  if (!(options.f_n > 0.0) || !std::isfinite(options.f_n)) reader.fail(0, "f_n must be a positive number of Hz");
  if (!(options.a_p >= 0.0) || !std::isfinite(options.a_p))
    reader.fail(0, "a_p must be positive (or 0 for the largest amplitude)");
  std::string unit = lower(options.frequency_unit);
  if (!unit.empty() && unit != "hz" && unit != "omega" && unit != "rad/s")
    reader.fail(0, "the frequency unit must be hz, omega or rad/s, not '" + quote_for_message(options.frequency_unit) + "'");

  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) reader.fail(0, "cannot be read");
  if (text.empty()) reader.fail(0, "the file is empty");
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);  // UTF-8's byte-order mark
  if (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0)
    reader.fail(1, "the file is UTF-16 (its byte-order mark says so): save it as UTF-8 or ASCII");
  const std::vector<Record> records = reader.records(text);
  if (records.empty()) reader.fail(0, "no header line (the file has only comments and blank lines)");

  // The header: each name once (case-insensitive); the columns asked for, else the defaults.
  const Record& header = records.front();
  std::vector<std::string> names;
  for (const std::string& c : header.cells) names.push_back(lower(c));
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (!names[i].empty() && names[i] == names[j])
        reader.fail(header.line, "the header names column '" + quote_for_message(header.cells[i]) + "' twice (cells " +
                                     std::to_string(j + 1) + " and " + std::to_string(i + 1) + ")");
  auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(names.begin(), names.end(), lower(name));
    if (name.empty() || it == names.end()) return std::nullopt;
    return std::size_t(it - names.begin());
  };
  const std::string has = " (it has " + list_of(header.cells) + ")";
  auto hint = [](const std::string& has, const char* what) {  // "(it has ...; name yours with --X-column)"
    return has.substr(0, has.size() - 1) + "; name yours with --" + what + "-column)";
  };
  auto asked = [&](const std::string& name, const char* what) {
    const auto k = find(name);
    if (!k)
      reader.fail(header.line, "the header has no column '" + quote_for_message(name) + "' (asked for as the " + what +
                                   " column)" + has);
    return *k;
  };

  std::size_t frequency_index = 0;
  if (!options.frequency_column.empty()) {
    frequency_index = asked(options.frequency_column, "frequency");
  } else if (const auto k = find("omega")) {
    frequency_index = *k;
  } else if (const auto k2 = find("f_hz")) {
    frequency_index = *k2;
  } else {
    reader.fail(header.line, "the header has no 'f_hz' or 'omega' column" + hint(has, "frequency"));
  }
  const std::string frequency_name = names[frequency_index];
  if (unit.empty()) {
    if (frequency_name == "omega") unit = "omega";
    else if (ends_with(frequency_name, "hz")) unit = "hz";
    else if (ends_with(frequency_name, "rad/s") || ends_with(frequency_name, "rad_s") || ends_with(frequency_name, "rads"))
      unit = "rad/s";
    else
      reader.fail(header.line, "the unit of the frequency column '" + quote_for_message(header.cells[frequency_index]) +
                                   "' is not in its name: give it (hz, omega or rad/s)");
  }

  std::size_t amplitude_index = 0;
  if (!options.amplitude_column.empty()) {
    amplitude_index = asked(options.amplitude_column, "amplitude");
  } else if (const auto k = find("amplitude")) {
    amplitude_index = *k;
  } else {
    reader.fail(header.line, "the header has no 'amplitude' column" + hint(has, "amplitude"));
  }
  if (amplitude_index == frequency_index)
    reader.fail(header.line, "column '" + quote_for_message(header.cells[amplitude_index]) +
                                 "' cannot be both the frequency and the amplitude");

  std::optional<std::size_t> branch_index, direction_index, order_index;
  if (!options.branch_column.empty()) branch_index = asked(options.branch_column, "branch");
  if (!options.direction_column.empty()) direction_index = asked(options.direction_column, "direction");
  if (branch_index && direction_index) {
    direction_index.reset();  // the branches given win over the sweep's direction
  } else if (!branch_index && !direction_index) {
    branch_index = find("branch");
    if (!branch_index) direction_index = find("direction");
  }
  if (!branch_index && !direction_index)
    reader.fail(header.line, "the header has neither a 'branch' nor a 'direction' column" + has);
  if (direction_index) {
    if (!options.order_column.empty()) order_index = asked(options.order_column, "order");
    else order_index = find("order");
  }
  for (const auto& k : {branch_index, direction_index, order_index})
    if (k && (*k == frequency_index || *k == amplitude_index))
      reader.fail(header.line, "column '" + quote_for_message(header.cells[*k]) + "' is asked for twice");
  if (order_index && direction_index && *order_index == *direction_index)
    reader.fail(header.line, "column '" + quote_for_message(header.cells[*order_index]) + "' is asked for twice");

  const double frequency_scale = unit == "omega" ? 1.0 : unit == "hz" ? options.f_n : two_pi * options.f_n;
  const std::string& frequency_label = header.cells[frequency_index];
  const std::string& amplitude_label = header.cells[amplitude_index];
  std::vector<Row> rows;
  for (std::size_t k = 1; k < records.size(); ++k) {
    const Record& rec = records[k];
    const int line = rec.line;
    if (rec.cells.size() != names.size())
      reader.fail(line, "expected " + std::to_string(names.size()) + " cells (as the header has), found " +
                            std::to_string(rec.cells.size()));
    Row r{line, 0.0, 0.0, double(rows.size()), "", ""};
    const double f = reader.number(rec.cells[frequency_index], line, frequency_label);
    r.frequency = f / frequency_scale;
    if (!(f > 0.0)) reader.fail(line, "the frequency must be positive, not " + quote_for_message(rec.cells[frequency_index]));
    if (!(r.frequency > 0.0) || !std::isfinite(r.frequency))
      reader.fail(line, "the frequency " + quote_for_message(rec.cells[frequency_index]) + " " + unit +
                            " is not a finite positive Omega with f_n = " + std::to_string(options.f_n));
    r.amplitude = reader.number(rec.cells[amplitude_index], line, amplitude_label);
    if (r.amplitude < 0.0) reader.fail(line, "negative amplitude " + quote_for_message(rec.cells[amplitude_index]));
    if (branch_index) {
      const std::string& cell = rec.cells[*branch_index];
      r.branch = lower(cell);
      if (r.branch != "high" && r.branch != "low")
        reader.fail(line, "branch must be 'high' or 'low', not '" + quote_for_message(cell) + "'");
    } else {
      const std::string& cell = rec.cells[*direction_index];
      r.direction = lower(cell);
      if (r.direction != "down" && r.direction != "up")
        reader.fail(line, "direction must be 'down' or 'up', not '" + quote_for_message(cell) + "'");
      if (order_index) r.order = reader.number(rec.cells[*order_index], line, header.cells[*order_index]);
    }
    rows.push_back(r);
  }
  if (rows.empty()) reader.fail(header.line, "the header is followed by no data rows");
  if (int(rows.size()) < options.minimum_samples)
    reader.fail(0, std::to_string(rows.size()) + " samples, fewer than the " + std::to_string(options.minimum_samples) +
                       " the fit needs");

  SweepData d;
  d.source = source;
  d.f_n = options.f_n;
  d.a_p = options.a_p;
  d.frequency_column = frequency_label;
  d.amplitude_column = amplitude_label;
  d.frequency_unit = unit;
  d.amplitude_unit = options.amplitude_unit;
  if (d.a_p == 0.0) {
    d.a_p_from_data = true;
    for (const Row& r : rows) d.a_p = std::max(d.a_p, r.amplitude);
    if (!(d.a_p > 0.0)) reader.fail(0, "every amplitude is zero");
  }
  for (const Row& r : rows) {
    const double A = r.amplitude / d.a_p;
    if (!std::isfinite(A)) reader.fail(r.line, "the amplitude over a_p is not a finite number");
    d.omega.push_back(r.frequency);
    d.amplitude.push_back(A);
    d.sign.push_back(r.branch == "high" ? +1 : -1);
  }
  if (!branch_index) {  // assign branches sweep by sweep, in time order
    d.branches_from_direction = true;
    for (const std::string direction : {"down", "up"}) {
      std::vector<std::size_t> index;
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (rows[i].direction == direction) index.push_back(i);
      std::stable_sort(index.begin(), index.end(), [&](std::size_t a, std::size_t b) { return rows[a].order < rows[b].order; });
      std::vector<double> a;
      for (std::size_t i : index) a.push_back(rows[i].amplitude);
      const std::vector<int> sign = branches_from_sweep(a, direction);
      for (std::size_t k = 0; k < index.size(); ++k) d.sign[index[k]] = sign[k];
      for (std::size_t k = 1; k < index.size(); ++k)
        if (sign[k] != sign[k - 1]) d.jumps.push_back({d.omega[index[k - 1]], d.omega[index[k]], sign[k - 1]});
    }
  }
  return d;
}

SweepData read_sweep_csv(const std::string& path, const SweepReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw SweepFormatError(path + ": is a directory, not a sweep file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SweepFormatError(path + ": cannot be read");
  return read_sweep_csv(in, path, options);
}

}  // namespace escapade
