// The parsers under the sanitizers: the fixed corpus of tests/data/fuzz, then seeded random
// mutations of a valid sweep CSV and of a valid model JSON. Every input is accepted with finite
// values or refused with one line (a crash, a leak or undefined behaviour fails the sanitizers).
#include "parsers.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace escapade;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A random edit of the text: bytes flipped, inserted or deleted, lines repeated or swapped, or a
// token that parsers trip on put in.
std::string mutate(std::string s, std::mt19937_64& rng) {
  static const std::vector<std::string> tokens = {
      ",", "\"", "\"\"", "\r", "\n", "\r\n", "\xef\xbb\xbf", "nan", "-nan", "inf", "1e999", "-1e999", "1e-999",
      "0x10", "-0", "", " ", "\t", "#", "f_hz", "amplitude", "branch", "direction", "order", "high", "low",
      "down", "up", "omega", "99999999999999999999", "{", "}", "[", "]", ":", "null", "true", "\"eta\"",
      "\"kind\"", "\"model\"", "\"settings\"", "\\u0000", "\xff", "\xc3\x28", std::string(1, '\0'),
      std::string(5000, '9')};
  const int edits = 1 + int(rng() % 4);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 6) {
      case 0:
        if (!s.empty() && at < s.size()) s[at] = char(rng() % 256);
        break;
      case 1:
        s.insert(at, 1, char(rng() % 256));
        break;
      case 2:
        if (at < s.size()) s.erase(at, 1 + rng() % 8);
        break;
      case 3: {  // repeat a line
        const std::size_t begin = s.rfind('\n', at == 0 ? 0 : at - 1), end = s.find('\n', at);
        const std::size_t b = begin == std::string::npos ? 0 : begin + 1;
        const std::string line = s.substr(b, end == std::string::npos ? std::string::npos : end - b + 1);
        s.insert(b, line);
        break;
      }
      case 4:
        s.insert(at, tokens[rng() % tokens.size()]);
        break;
      default:
        s = s.substr(0, at);  // cut short
        break;
    }
  }
  return s;
}

void check(const fuzz::Outcome& o, const std::string& input) {
  INFO("input (" << input.size() << " bytes): " << quote_for_message(input, 300));
  CHECK(o.problem == "");
}

}  // namespace

TEST_CASE("The fixed corpus: each malformed file is refused with one line, the valid ones read", "[fuzz]") {
  const std::filesystem::path dir = ESCAPADE_TEST_DATA "/fuzz";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
    if (ext != ".csv" && ext != ".json") continue;
    ++files;
    const std::string bytes = read(entry.path());
    const fuzz::Outcome o = ext == ".csv" ? fuzz::parse_sweep(bytes) : fuzz::parse_model(bytes);
    INFO(name);
    check(o, bytes);
    // The valid files read, and so does a model file with a byte-order mark or CRLF cells;
    // the others are refused.
    const bool valid = name.rfind("valid_", 0) == 0 || name == "bom_crlf.csv";
    CHECK(o.accepted == valid);
  }
  CHECK(files >= 15);
}

TEST_CASE("Seeded random mutations of a valid sweep and model never crash or print nonsense", "[fuzz]") {
  std::mt19937_64 rng(20261215);
  const std::string sweep = read(ESCAPADE_TEST_DATA "/fuzz/valid_sweep.csv");
  const std::string model = read(ESCAPADE_TEST_DATA "/fuzz/valid_model.json");
  int accepted_sweeps = 0, accepted_models = 0;
  for (int k = 0; k < 3000; ++k) {
    const std::string s = mutate(sweep, rng);
    const fuzz::Outcome a = fuzz::parse_sweep(s);
    accepted_sweeps += a.accepted;
    check(a, s);
    const std::string m = mutate(model, rng);
    const fuzz::Outcome b = fuzz::parse_model(m);
    accepted_models += b.accepted;
    check(b, m);
  }
  // Both outcomes occur: some mutations keep the input valid (a parser that refused everything
  // would pass the checks above), and some are refused.
  CHECK(accepted_sweeps > 0);
  CHECK(accepted_sweeps < 3000);
  CHECK(accepted_models > 0);
  CHECK(accepted_models < 3000);
}

TEST_CASE("A damaged checkpoint is refused: no mutation that changes its content is resumed", "[fuzz]") {
  const std::string valid = fuzz::valid_checkpoint();
  REQUIRE(fuzz::parse_checkpoint(valid).accepted);
  const nlohmann::json content = nlohmann::json::parse(valid);
  std::mt19937_64 rng(20261224);
  int refused = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::string m = mutate(valid, rng);
    const fuzz::Outcome o = fuzz::parse_checkpoint(m);
    check(o, m);
    if (o.accepted) {
      // Accepted only where the text still says the same (a changed number, trial or state is caught
      // by the checksum): whitespace, or nothing at all, was touched.
      INFO("accepted: " << quote_for_message(m, 300));
      CHECK(nlohmann::json::parse(m) == content);
    }
    refused += !o.accepted;
  }
  CHECK(refused > 1900);
}
