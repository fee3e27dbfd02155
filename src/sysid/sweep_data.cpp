#include "escapade/sysid/sweep_data.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

namespace escapade {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

struct Row {
  int line;
  double frequency, amplitude, order;
  std::string branch, direction;
};

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw SweepFormatError(source_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + reason);
  }

  double number(const std::string& cell, int line, const std::string& column) const {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (cell.empty() || used != cell.size() || !std::isfinite(v))
      fail(line, "column '" + column + "' holds '" + cell + "', not a finite number");
    return v;
  }

 private:
  std::string source_;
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
  if (!(options.f_n > 0.0)) reader.fail(0, "f_n must be positive");
  if (!(options.a_p >= 0.0)) reader.fail(0, "a_p must be positive (or 0 for the largest amplitude)");
  std::map<std::string, std::size_t> column;
  std::vector<Row> rows;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const std::string t = trim(text);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (column.empty()) {
      for (std::size_t i = 0; i < cells.size(); ++i) column[lower(cells[i])] = i;
      if (!column.count("amplitude")) reader.fail(line, "the header has no 'amplitude' column");
      if (!column.count("f_hz") && !column.count("omega")) reader.fail(line, "the header has no 'f_hz' or 'omega' column");
      if (!column.count("branch") && !column.count("direction"))
        reader.fail(line, "the header has neither a 'branch' nor a 'direction' column");
      continue;
    }
    if (cells.size() < column.size()) reader.fail(line, "expected " + std::to_string(column.size()) + " cells, found " + std::to_string(cells.size()));
    auto cell = [&](const std::string& name) { return cells[column.at(name)]; };
    Row r{line, 0.0, 0.0, double(rows.size()), "", ""};
    r.frequency = column.count("omega") ? reader.number(cell("omega"), line, "omega")
                                        : reader.number(cell("f_hz"), line, "f_hz") / options.f_n;
    if (!(r.frequency > 0.0)) reader.fail(line, "the frequency must be positive");
    r.amplitude = reader.number(cell("amplitude"), line, "amplitude");
    if (r.amplitude < 0.0) reader.fail(line, "negative amplitude " + cell("amplitude"));
    if (column.count("branch")) {
      r.branch = lower(cell("branch"));
      if (r.branch != "high" && r.branch != "low") reader.fail(line, "branch must be 'high' or 'low', not '" + cell("branch") + "'");
    } else {
      r.direction = lower(cell("direction"));
      if (r.direction != "down" && r.direction != "up")
        reader.fail(line, "direction must be 'down' or 'up', not '" + cell("direction") + "'");
      if (column.count("order")) r.order = reader.number(cell("order"), line, "order");
    }
    rows.push_back(r);
  }
  if (column.empty()) reader.fail(0, "no header line (the file is empty or all comments)");
  if (int(rows.size()) < options.minimum_samples)
    reader.fail(0, std::to_string(rows.size()) + " samples, fewer than the " + std::to_string(options.minimum_samples) +
                       " the fit needs");

  SweepData d;
  d.source = source;
  d.f_n = options.f_n;
  d.a_p = options.a_p;
  if (d.a_p == 0.0)
    for (const Row& r : rows) d.a_p = std::max(d.a_p, r.amplitude);
  if (!(d.a_p > 0.0)) reader.fail(0, "every amplitude is zero");
  for (const Row& r : rows) {
    d.omega.push_back(r.frequency);
    d.amplitude.push_back(r.amplitude / d.a_p);
    d.sign.push_back(r.branch == "high" ? +1 : -1);
  }
  if (!column.count("branch")) {  // assign branches sweep by sweep, in time order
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
  std::ifstream in(path);
  if (!in) throw SweepFormatError(path + ": cannot be read");
  return read_sweep_csv(in, path, options);
}

}  // namespace escapade
