// Philox against Random123's published known-answer vectors, and the vectorised rounds against
// Random123's own implementation.
#include "escapade/core/rng/normal_stream.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Kat {
  int rounds;
  std::uint32_t ctr[4], key[2], expected[4];
};

std::vector<Kat> philox4x32_vectors() {
  std::ifstream in(std::string(ESCAPADE_TEST_DATA) + "/philox-kat-vectors.txt");
  REQUIRE(in.good());
  std::vector<Kat> kats;
  std::string line;
  while (std::getline(in, line)) {
    // '#' lines are comments (the file's provenance and its column layout).
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream s(line);
    std::string name;
    if (!(s >> name) || name != "philox4x32") continue;
    Kat k;
    s >> k.rounds >> std::hex;
    for (auto& w : k.ctr) s >> w;
    for (auto& w : k.key) s >> w;
    for (auto& w : k.expected) s >> w;
    REQUIRE(s);
    kats.push_back(k);
  }
  return kats;
}

}  // namespace

TEST_CASE("Philox4x32-10 reproduces Random123's known-answer vectors", "[rng]") {
  const auto kats = philox4x32_vectors();
  int ten_round = 0;
  for (const Kat& k : kats) {
    if (k.rounds != 10) continue;
    ++ten_round;
    SECTION("portable rounds, vector " + std::to_string(ten_round)) {
      std::uint32_t c0 = k.ctr[0], c1 = k.ctr[1], c2 = k.ctr[2], c3 = k.ctr[3];
      escapade::philox4x32_10(c0, c1, c2, c3, k.key[0], k.key[1]);
      CHECK(c0 == k.expected[0]);
      CHECK(c1 == k.expected[1]);
      CHECK(c2 == k.expected[2]);
      CHECK(c3 == k.expected[3]);
    }
    SECTION("Random123 itself, vector " + std::to_string(ten_round)) {
      const r123::Philox4x32::ctr_type ctr = {{k.ctr[0], k.ctr[1], k.ctr[2], k.ctr[3]}};
      const r123::Philox4x32::key_type key = {{k.key[0], k.key[1]}};
      const auto w = r123::Philox4x32()(ctr, key);
      for (int i = 0; i < 4; ++i) CHECK(w.v[i] == k.expected[i]);
    }
  }
  CHECK(ten_round == 3);
}

TEST_CASE("The lane kernel draws the words of r123::Philox4x32 for each (seed, trial, period, step)", "[rng]") {
  constexpr int lanes = escapade::noise_lanes;
  std::uint32_t trial[lanes], period[lanes];
  for (int l = 0; l < lanes; ++l) {
    trial[l] = 1000003u * std::uint32_t(l) + 7u;
    period[l] = 4000000000u - 977u * std::uint32_t(l);  // each lane at its own period
  }
  for (std::uint64_t seed : {std::uint64_t(0), std::uint64_t(1), std::uint64_t(0xfedcba9876543210ULL)}) {
    const std::uint32_t first_group = 17453;
    std::uint32_t words[2][4][lanes];
    escapade::philox_words<lanes, 2>(seed, trial, period, escapade::Stream::sde, first_group, words);
    for (int g = 0; g < 2; ++g)
      for (int l = 0; l < lanes; ++l) {
        const std::uint64_t counter = (std::uint64_t(period[l]) << 32) | (first_group + g);
        const auto w = escapade::philox_block(seed, trial[l], escapade::Stream::sde, counter);
        for (int k = 0; k < 4; ++k) REQUIRE(words[g][k][l] == w.v[k]);
      }
  }
}
