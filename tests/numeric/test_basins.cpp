// Basins of attraction: labels against a second, error-controlled integrator (CVODES), the
// oscillator's point symmetry, the paper's picture at Omega = 0.9, independence of the thread
// count, the lane capture check against the detector's own, and the .npy writer.
#include "escapade/basins/basins.hpp"
#include "escapade/io/npy.hpp"
#include "escapade/core/orbit/attractors.hpp"
#include "escapade/orbit/cvodes_period_map.hpp"
#include "escapade/models/duffing_array.hpp"
#include "escapade/core/rng/normal_stream.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace escapade;

using State = Duffing::State;
using Orbit = PeriodicOrbit<Duffing>;
using Basins = BasinResult<Duffing>;

namespace {

std::vector<Orbit> stable_orbits(const Duffing& m) {
  std::vector<Orbit> stable;
  for (const Orbit& o : find_period_one_orbits(m))
    if (o.stability == Stability::stable) stable.push_back(o);
  return stable;
}

BasinSettings grid101(double phase = 0.0, int threads = 0) {
  BasinSettings s;
  s.nx = s.nv = 101;
  s.phase = phase;
  s.threads = threads;
  return s;
}

// The paper's model at Omega = 0.9 on a 101 x 101 grid of the default (symmetric) box at
// phase 0, computed once for the cases that share it.
const Basins& basins_0_9() {
  static const Basins r = compute_basins(Duffing{}, stable_orbits(Duffing{}), grid101());
  return r;
}

// True when a grid point has a differently labelled neighbour (of its 8) in `r`.
bool on_boundary(const Basins& r, int i, int j) {
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      const int a = i + di, b = j + dj;
      if (a >= 0 && b >= 0 && a < r.settings.nv && b < r.settings.nx && r.label(a, b) != r.label(i, j)) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("Basin labels agree with an error-controlled CVODES integration of the same points", "[basins]") {
  const Duffing m;
  const Basins& r = basins_0_9();
  const std::size_t n = r.labels.size();
  const double T = period(m);
  // 200 grid points drawn by Philox words (fixed seed; duplicates are harmless).
  std::vector<std::size_t> sample;
  for (std::uint64_t c = 0; c < 200; ++c) sample.push_back(philox_block(20240611, 0, Stream::resampling, c)[0] % n);
  std::vector<int> reference(sample.size(), -1);
#pragma omp parallel for schedule(dynamic)
  for (std::size_t s = 0; s < sample.size(); ++s) {
    const std::size_t p = sample[s];
    if (r.labels[p] == r.undetermined_label()) continue;
    State y(r.x[p % std::size_t(r.settings.nx)], r.v[p / std::size_t(r.settings.nx)]);
    int label = -1;
    for (int period = 0; label < 0; ++period) {
      for (std::size_t a = 0; a < r.attractors.size() && label < 0; ++a)
        if ((y - r.attractors[a].section_point).norm() < r.attractors[a].capture_radius) label = int(a);
      if (label >= 0) break;
      if (!(std::fabs(y[0]) <= r.settings.divergence_bound)) {
        label = r.diverged_label();
        break;
      }
      if (period == r.settings.max_periods) {
        label = r.undetermined_label();
        break;
      }
      try {
        y = cvodes_flow(m, y, period * T, (period + 1) * T);  // rtol 1e-12, atol 1e-14
      } catch (const std::runtime_error&) {
        // The only way CVODES fails from this box: the state ran away past 1e6 within the period
        // (finite-time blow-up beyond the softening barrier), the grid's non-finite case.
        label = r.diverged_label();
      }
    }
    reference[s] = label;
  }
  int compared = 0, captured = 0, diverged = 0;
  for (std::size_t s = 0; s < sample.size(); ++s) {
    const int grid = r.labels[sample[s]];
    if (grid == r.undetermined_label() || reference[s] == r.undetermined_label()) continue;
    ++compared;
    captured += grid < int(r.attractors.size());
    diverged += grid == r.diverged_label();
    INFO("grid point " << sample[s] << " (x " << r.x[sample[s] % 101] << ", v " << r.v[sample[s] / 101] << ")");
    CHECK(grid == reference[s]);
  }
  CHECK(compared >= 195);
  // The sample exercises every outcome.
  CHECK(captured > 40);
  CHECK(diverged > 40);
}

TEST_CASE("Basins respect the symmetry (x, v, t) -> (-x, -v, t + T/2)", "[basins]") {
  // If x(t) solves x'' + eta x' + alpha x + beta x^3 = F cos(Omega t), so does -x(t - T/2):
  // the phase-pi section is the point mirror of the phase-0 one, each attractor's phase-pi point
  // the mirror of its own phase-0 point or of another's, and on a box symmetric about 0 (whose
  // axes are exact mirrors) the phase-pi labels are the mirrored phase-0 labels relabelled.
  const Duffing m;
  const Basins& b0 = basins_0_9();
  const Basins bpi = compute_basins(m, stable_orbits(m), grid101(pi));
  REQUIRE(b0.attractors.size() == bpi.attractors.size());
  const int na = int(b0.attractors.size()), nx = b0.settings.nx, nv = b0.settings.nv;
  for (int j = 0; j < nx; ++j) REQUIRE(b0.x[std::size_t(nx - 1 - j)] == -b0.x[std::size_t(j)]);
  std::vector<int> map(std::size_t(na + 2), -1);
  for (int a = 0; a < na; ++a)
    for (int b = 0; b < na; ++b)
      if ((bpi.attractors[std::size_t(b)].section_point + b0.attractors[std::size_t(a)].section_point).norm() < 1e-8)
        map[std::size_t(a)] = b;
  map[std::size_t(na)] = bpi.diverged_label();
  map[std::size_t(na + 1)] = bpi.undetermined_label();
  for (int a = 0; a < na; ++a) {
    INFO("attractor " << b0.attractors[std::size_t(a)].name);
    REQUIRE(map[std::size_t(a)] >= 0);
    // The mirror image keeps the capture radius (the same search on the mirrored samples).
    CHECK(bpi.attractors[std::size_t(map[std::size_t(a)])].capture_radius ==
          Approx(b0.attractors[std::size_t(a)].capture_radius).epsilon(1e-9));
  }
  // Exact arithmetic would give no mismatch. The two runs differ only by rounding: the forcing
  // tables F cos(pi + 2 pi k/n) and -F cos(2 pi k/n) may differ in the last bit, and the
  // attractor points at phase pi come from their own half-period integration (1e-13). Such a
  // perturbation flips a label only where the point lies within that distance, times the
  // stretching of its transient near the saddle, of a basin boundary: in practice no grid point
  // 0.03 apart, never an interior one. Allowed: 0.1% of the grid, each on a boundary.
  int mismatches = 0;
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nx; ++j) {
      const int expected = map[b0.label(i, j)], got = bpi.label(nv - 1 - i, nx - 1 - j);
      if (expected == got) continue;
      ++mismatches;
      INFO("phase-0 grid point (" << i << ", " << j << ")");
      CHECK(on_boundary(b0, i, j));
    }
  CHECK(mismatches <= int(b0.labels.size()) / 1000);
}

TEST_CASE("At Omega = 0.9 the high basin is smaller than the low one, and diverged points exist", "[basins]") {
  const Basins& r = basins_0_9();
  REQUIRE(r.attractors.size() == 2);
  const auto stable = stable_orbits(Duffing{});
  REQUIRE(stable.size() == 2);
  // find_period_one_orbits sorts by amplitude: label 0 is the low orbit, label 1 the high.
  CHECK(r.attractors[0].name == "low");
  CHECK(r.attractors[1].name == "high");
  CHECK(stable[1].amplitude > stable[0].amplitude);
  for (const BasinAttractor<Duffing>& a : r.attractors) CHECK(a.capture_check.safe);
  const double low = r.fractions[0], high = r.fractions[1], diverged = r.fractions[2];
  CHECK(high > 0.01);
  CHECK(high < low);
  CHECK(diverged > 0.1);
  CHECK(r.undetermined() == 0);
  double sum = 0.0;
  for (double f : r.fractions) sum += f;
  CHECK(sum == Approx(1.0));
  // The grid point nearest each attractor belongs to it.
  for (std::size_t a = 0; a < r.attractors.size(); ++a) {
    const State& p = r.attractors[a].section_point;
    const int j = int(std::lround((p[0] - r.settings.x_min) / (r.x[1] - r.x[0])));
    const int i = int(std::lround((p[1] - r.settings.v_min) / (r.v[1] - r.v[0])));
    CHECK(std::size_t(r.label(i, j)) == a);
  }
  // The high basin grows with the forcing frequency (the paper's Fig. of 17.5 ... 19 Hz).
  Duffing faster;
  faster.Omega = 0.95;
  const Basins r95 = compute_basins(faster, stable_orbits(faster), grid101());
  REQUIRE(r95.attractors.size() == 2);
  CHECK(r95.fractions[1] > high);
}

TEST_CASE("The thread count does not change the labels", "[basins]") {
  const Duffing m;
  const auto stable = stable_orbits(m);
  const Basins& any = basins_0_9();  // all threads
  for (int threads : {1, 3}) {
    const Basins r = compute_basins(m, stable, grid101(0.0, threads));
    CHECK(r.labels == any.labels);
  }
  // Also at a phase off the section of the orbits' phase-0 points.
  const Basins one = compute_basins(m, stable, grid101(2.0, 1)), two = compute_basins(m, stable, grid101(2.0, 2));
  CHECK(one.labels == two.labels);
}

TEST_CASE("The lane capture check reproduces the detector's check_capture", "[basins]") {
  const Duffing m;
  const auto stable = stable_orbits(m);
  const Orbit& high = stable[1];
  for (double phase : {0.0, 2.0}) {
    const double t0 = phase / m.Omega;
    const State centre = orbit_point_at(m, high.y0, t0);
    for (double radius : {0.05, 0.3}) {  // safe, and reaching across the saddle to the low basin
      const CaptureBall<Duffing> ball{centre, radius};
      const CaptureCheck lanes = check_capture_lanes(m, ball, phase, 40, 1e-3, 256);
      const CaptureCheck reference = check_capture(m, ball, 40, 1e-3, 256, t0);
      INFO("phase " << phase << ", radius " << radius);
      CHECK(lanes.samples == reference.samples);
      CHECK(lanes.worst_distance == Approx(reference.worst_distance).epsilon(1e-8).margin(1e-12));
    }
  }
  // t0 = 0 keeps check_capture as it was: the phase-0 flow.
  const CaptureBall<Duffing> ball{high.y0, 0.05};
  const CaptureCheck plain = check_capture(m, ball, 20), at_zero = check_capture(m, ball, 20, 1e-3, 256, 0.0);
  CHECK(plain.worst_distance == at_zero.worst_distance);
}

TEST_CASE("compute_basins rejects bad settings and orbit lists", "[basins]") {
  const Duffing m;
  const auto stable = stable_orbits(m);
  BasinSettings s = grid101();
  s.nx = 1;
  CHECK_THROWS_AS(compute_basins(m, stable, s), std::invalid_argument);
  s = grid101();
  s.x_min = 2.0;
  CHECK_THROWS_AS(compute_basins(m, stable, s), std::invalid_argument);
  s = grid101();
  s.max_periods = 0;
  CHECK_THROWS_AS(compute_basins(m, stable, s), std::invalid_argument);
  CHECK_THROWS_AS(compute_basins(m, {}, grid101()), std::invalid_argument);
  std::vector<Orbit> with_saddle = find_period_one_orbits(m);  // low, saddle, high
  CHECK_THROWS_AS(compute_basins(m, with_saddle, grid101()), std::invalid_argument);
}

namespace {

struct ParsedNpy {
  std::string descr, fortran_order;
  std::vector<std::size_t> shape;
  std::size_t data_offset = 0;
};

// An independent reader of the version-1.0 header: magic, version, length, the dict's entries.
ParsedNpy parse_npy(const std::string& bytes) {
  ParsedNpy p;
  REQUIRE(bytes.size() >= 10);
  REQUIRE(bytes.compare(0, 6, "\x93NUMPY") == 0);
  REQUIRE(bytes[6] == 1);
  REQUIRE(bytes[7] == 0);
  const std::size_t len = std::size_t(std::uint8_t(bytes[8])) | (std::size_t(std::uint8_t(bytes[9])) << 8);
  p.data_offset = 10 + len;
  REQUIRE(bytes.size() >= p.data_offset);
  const std::string dict = bytes.substr(10, len);
  REQUIRE(dict.back() == '\n');
  auto value = [&](const std::string& key) {
    const std::size_t k = dict.find("'" + key + "': ");
    REQUIRE(k != std::string::npos);
    return dict.substr(k + key.size() + 4);
  };
  const std::string d = value("descr");
  p.descr = d.substr(1, d.find('\'', 1) - 1);
  const std::string f = value("fortran_order");
  p.fortran_order = f.substr(0, f.find(','));
  const std::string s = value("shape");
  REQUIRE(s[0] == '(');
  std::istringstream in(s.substr(1, s.find(')') - 1));
  std::string item;
  while (std::getline(in, item, ','))
    if (item.find_first_not_of(' ') != std::string::npos) p.shape.push_back(std::stoul(item));
  return p;
}

}  // namespace

TEST_CASE("npy: the header parses back and the payload has the array's length", "[basins][npy]") {
  SECTION("2-D uint8") {
    std::vector<std::uint8_t> labels(7 * 5);
    for (std::size_t k = 0; k < labels.size(); ++k) labels[k] = std::uint8_t(k % 4);
    std::ostringstream out;
    write_npy(out, labels, {7, 5});
    const std::string bytes = out.str();
    const ParsedNpy p = parse_npy(bytes);
    CHECK(p.descr == "|u1");
    CHECK(p.fortran_order == "False");
    CHECK(p.shape == std::vector<std::size_t>{7, 5});
    CHECK(p.data_offset % 64 == 0);
    REQUIRE(bytes.size() - p.data_offset == labels.size());
    CHECK(std::memcmp(bytes.data() + p.data_offset, labels.data(), labels.size()) == 0);
  }
  SECTION("1-D double, little-endian") {
    const std::vector<double> axis = {-1.5, 0.0, 0.75, 1.5};
    std::ostringstream out;
    write_npy(out, axis, {4});
    const std::string bytes = out.str();
    const ParsedNpy p = parse_npy(bytes);
    CHECK(p.descr == "<f8");
    CHECK(p.shape == std::vector<std::size_t>{4});
    CHECK(bytes.find("(4,)") != std::string::npos);  // Python's one-element tuple
    REQUIRE(bytes.size() - p.data_offset == 8 * axis.size());
    for (std::size_t k = 0; k < axis.size(); ++k) {
      std::uint64_t bits = 0;
      for (int b = 7; b >= 0; --b) bits = (bits << 8) | std::uint8_t(bytes[p.data_offset + 8 * k + std::size_t(b)]);
      double value;
      std::memcpy(&value, &bits, sizeof value);
      CHECK(value == axis[k]);
    }
  }
  SECTION("a basin's labels") {
    const Basins& r = basins_0_9();
    std::ostringstream out;
    write_npy(out, r.labels, {std::size_t(r.settings.nv), std::size_t(r.settings.nx)});
    const ParsedNpy p = parse_npy(out.str());
    CHECK(p.shape == std::vector<std::size_t>{101, 101});
    CHECK(out.str().size() - p.data_offset == 101u * 101u);
  }
  SECTION("a count that does not fill the shape writes nothing") {
    std::ostringstream out;
    CHECK_THROWS_AS(write_npy(out, std::vector<std::uint8_t>(6), {2, 4}), std::invalid_argument);
    CHECK(out.str().empty());
  }
}

TEST_CASE("Two uncoupled beams' slice through LH is the single beam's basins, beam by beam", "[basins][array]") {
  // Beam 1 held on the low orbit and kappa = 0: a point (x2, v2) of the slice goes where the single
  // beam from (x, v) goes (high -> LH, low -> LL), the same RK4 on the same grid.
  BasinSettings s;
  s.nx = s.nv = 41;
  s.max_periods = 4000;
  const Basins one = compute_basins(Duffing{}, s);
  DuffingArray2 pair;
  pair.kappa = 0.0;
  BasinSettings slice = s;
  slice.x_axis = "x2";
  slice.v_axis = "v2";
  slice.through = "LH";
  const BasinResult<DuffingArray2> two = compute_basins(pair, slice);
  CHECK(two.x_index == 1);
  CHECK(two.v_index == 3);
  std::map<std::string, std::string> as = {{"high", "LH"}, {"low", "LL"}, {"diverged", "diverged"}};
  auto name = [](const auto& r, std::uint8_t label) {
    return label < r.attractors.size() ? r.attractors[label].name
                                        : std::string(label == r.diverged_label() ? "diverged" : "undetermined");
  };
  int compared = 0;
  for (int i = 0; i < s.nv; ++i)
    for (int j = 0; j < s.nx; ++j) {
      const std::string a = name(one, one.label(i, j)), b = name(two, two.label(i, j));
      if (a == "undetermined" || b == "undetermined") continue;
      INFO("point (" << i << ", " << j << "): single beam " << a << ", pair " << b);
      CHECK(as.at(a) == b);
      ++compared;
    }
  CHECK(compared > 41 * 41 * 95 / 100);
  // A coordinate the model lacks is named with the ones it has.
  slice.x_axis = "x3";
  CHECK_THROWS_WITH(compute_basins(pair, slice), Catch::Contains("no coordinate 'x3' (duffing_array2 has x1, x2, v1, v2)"));
}
