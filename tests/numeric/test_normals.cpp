// The normal draws: moments and a Kolmogorov-Smirnov test, with tolerances from the sampling
// distribution at a fixed seed; and replay of one trial's draws bit for bit.
#include "escapade/core/rng/normal_stream.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {
constexpr int lanes = escapade::noise_lanes;

std::vector<double> draws(std::uint64_t seed, int blocks, int groups) {
  std::vector<double> all;
  std::vector<double> buffer(std::size_t(groups) * 4 * lanes);
  for (int b = 0; b < blocks; ++b) {
    std::uint32_t trial[lanes], period[lanes];
    for (int l = 0; l < lanes; ++l) {
      trial[l] = std::uint32_t(b * lanes + l);
      period[l] = std::uint32_t(l);
    }
    escapade::fill_normals<lanes>(seed, trial, period, escapade::Stream::sde, 12345, groups, buffer.data());
    all.insert(all.end(), buffer.begin(), buffer.end());
  }
  return all;
}
}  // namespace

TEST_CASE("Normal draws have the moments of N(0, 1)", "[rng]") {
  const auto z = draws(2024, 64, 1024);  // 2^22 draws
  const double n = double(z.size());
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0, largest = 0;
  for (double v : z) {
    m1 += v;
    m2 += v * v;
    m3 += v * v * v;
    m4 += v * v * v * v;
    largest = std::max(largest, std::fabs(v));
  }
  m1 /= n, m2 /= n, m3 /= n, m4 /= n;
  // Standard errors of the sample moments of N(0, 1): 1, sqrt(2), sqrt(15), sqrt(96) over sqrt(n).
  CHECK(std::fabs(m1) < 4 * 1 / std::sqrt(n));
  CHECK(std::fabs(m2 - 1) < 4 * std::sqrt(2 / n));
  CHECK(std::fabs(m3) < 4 * std::sqrt(15 / n));
  CHECK(std::fabs(m4 - 3) < 4 * std::sqrt(96 / n));
  // The radius of Box-Muller from a 32-bit word: |z| <= sqrt(-2 ln 2^-33) = 6.66.
  CHECK(largest <= std::sqrt(2 * 33 * std::log(2.0)) + 1e-6);
  CHECK(largest > 4.5);  // 2^22 normal draws reach past 4.5 sigma with probability 1 - 1e-6
}

TEST_CASE("Normal draws pass a Kolmogorov-Smirnov test", "[rng]") {
  auto z = draws(7, 16, 1024);  // 2^18 draws
  std::sort(z.begin(), z.end());
  const double n = double(z.size());
  double d = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double cdf = 0.5 * std::erfc(-z[i] / std::sqrt(2.0));
    d = std::max({d, std::fabs(cdf - double(i) / n), std::fabs(double(i + 1) / n - cdf)});
  }
  // Kolmogorov's limit distribution: P(sqrt(n) D > 1.949) = 0.001.
  CHECK(std::sqrt(n) * d < 1.949);
}

TEST_CASE("One trial's normals, replayed alone, equal its lane in a block", "[rng]") {
  // Lanes at different periods of a grid of 70 steps per period (not a multiple of 4: the last
  // group of a period is cut short and the next period starts a fresh group).
  constexpr std::uint64_t steps_per_period = 70;
  std::uint32_t trial[lanes], period[lanes];
  for (int l = 0; l < lanes; ++l) {
    trial[l] = std::uint32_t(100 + 3 * l);
    period[l] = std::uint32_t(5 + l);
  }
  constexpr int groups = 18;  // one whole period: ceil(70 / 4)
  std::vector<double> block(groups * 4 * lanes);
  escapade::fill_normals<lanes>(99, trial, period, escapade::Stream::sde, 0, groups, block.data());
  for (int l : {0, 5, lanes - 1}) {
    // Steps 3 .. 69 of period[l], then the first step of the next period.
    std::vector<double> alone(steps_per_period - 3 + 1);
    escapade::normals_for_trial(99, trial[l], escapade::Stream::sde, steps_per_period,
                                period[l] * steps_per_period + 3, alone.size(), alone.data());
    for (std::size_t s = 0; s + 1 < alone.size(); ++s) REQUIRE(alone[s] == block[(s + 3) * lanes + l]);
    std::uint32_t next_period[lanes];
    for (auto& p : next_period) p = period[l] + 1;
    std::uint32_t same[lanes];
    for (auto& t : same) t = trial[l];
    std::vector<double> next(4 * lanes);
    escapade::fill_normals<lanes>(99, same, next_period, escapade::Stream::sde, 0, 1, next.data());
    CHECK(alone.back() == next[0]);
  }
  // Another stream gives other draws.
  std::vector<double> other(groups * 4 * lanes);
  escapade::fill_normals<lanes>(99, trial, period, escapade::Stream::resampling, 0, groups, other.data());
  CHECK(other != block);
}
