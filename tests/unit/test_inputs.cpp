// The inputs a user's files reach, refused when damaged or hostile: checkpoints whose records no run
// could have written (resealed, so that only the record checks can catch them), JSON nested too
// deep, with a NUL or a key twice, and input files that are not regular files or pipes.
#include "escapade/io/checkpoint.hpp"
#include "escapade/io/input_file.hpp"
#include "escapade/io/json.hpp"
#include "escapade/rare/record.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace escapade;

namespace {

const nlohmann::json settings = {{"trials", 4}, {"first_trial", 10}, {"periods", 10}, {"sigma", 0.004}};

nlohmann::json valid() {
  SectionPoint a(2), b(2);
  a << 0.1, -0.2;
  b << 0.3, 0.4;
  return trial_checkpoint_json("escape_mc", settings, {{10, Outcome::escaped, 3, a}, {12, Outcome::censored, 10, b}},
                               {{11, 0, {}}, {13, 7, a}});
}

// The checkpoint after `edit`, sealed again: a damage the checksum does not see.
std::string refusal(void (*edit)(nlohmann::json&)) {
  nlohmann::json c = valid();
  edit(c);
  std::vector<TrialResult> finished;
  std::vector<TrialStart> pending;
  try {
    read_trial_checkpoint(sealed(c), "escape_mc", settings, "c.json", 2, finished, pending);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A valid checkpoint reads back every trial as written", "[io][checkpoint]") {
  std::vector<TrialResult> finished;
  std::vector<TrialStart> pending;
  read_trial_checkpoint(valid(), "escape_mc", settings, "c.json", 2, finished, pending);
  REQUIRE(finished.size() == 2);
  REQUIRE(pending.size() == 2);
  CHECK(finished[0].trial == 10);
  CHECK(finished[0].outcome == Outcome::escaped);
  CHECK(finished[0].periods == 3);
  CHECK(finished[0].point[1] == -0.2);
  CHECK(pending[0].point.size() == 0);
  CHECK(pending[1].periods == 7);
}

TEST_CASE("A checkpoint changed by one character is refused by its checksum", "[io][checkpoint]") {
  std::string text = valid().dump();
  const std::size_t at = text.find("0.3");
  REQUIRE(at != std::string::npos);
  text[at + 2] = '4';  // 0.3 -> 0.4: still valid JSON, still a plausible state
  std::vector<TrialResult> finished;
  std::vector<TrialStart> pending;
  CHECK_THROWS_WITH(read_trial_checkpoint(parse_json(text, "c.json"), "escape_mc", settings, "c.json", 2, finished, pending),
                    Catch::Contains("checksum"));
}

TEST_CASE("Records no run could have written are refused, even sealed again", "[io][checkpoint]") {
  CHECK(refusal([](nlohmann::json&) {}) == "");  // the resealing itself changes nothing
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"].push_back(c["finished"][0]); }), Catch::Contains("twice"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["pending"].erase(0); }), Catch::Contains("3 trials, not the settings' 4"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["pending"][0][0] = 14; }), Catch::Contains("outside"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["pending"][1][2] = {0.1, 0.2, 0.3}; }), Catch::Contains("3 components"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"][0][2] = 0; }), Catch::Contains("rules out"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"][0][2] = 11; }), Catch::Contains("rules out"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"][1][2] = 9; }), Catch::Contains("rules out"));  // censored early
  CHECK_THAT(refusal([](nlohmann::json& c) { c["pending"][1][1] = 10; }), Catch::Contains("outside [0, 10)"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["pending"][1][1] = 2.5; }), Catch::Contains("whole number"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"][0][3][0] = nullptr; }), Catch::Contains("not a number"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"][0][1] = "vanished"; }), Catch::Contains("outcome"));
  CHECK_THAT(refusal([](nlohmann::json& c) { c["finished"] = 3; }), Catch::Contains("damaged"));
}

TEST_CASE("A splitting checkpoint's impossible runs are refused", "[io][checkpoint]") {
  const nlohmann::json s = {{"runs", 3}, {"first_run", 0}, {"replicas", 100}, {"sigma", 0.002}};
  AmsRun r;
  r.run = 1;
  r.probability = 1e-6;
  r.excursion_rate = 0.01;
  r.rate = 1e-8;
  r.reached = 40;
  const auto read = [&](const AmsRun& x) { return read_rare_checkpoint(rare_checkpoint_json(s, {x}), s, "r.json"); };
  CHECK(read(r).size() == 1);
  AmsRun negative = r;
  negative.rate = -1e-8;
  CHECK_THROWS_WITH(read(negative), Catch::Contains("no run can have"));
  AmsRun certain = r;
  certain.probability = 1.5;
  CHECK_THROWS_WITH(read(certain), Catch::Contains("no run can have"));
  AmsRun crowded = r;
  crowded.reached = 101;
  CHECK_THROWS_WITH(read(crowded), Catch::Contains("no run can have"));
  AmsRun outside = r;
  outside.run = 3;
  CHECK_THROWS_WITH(read(outside), Catch::Contains("outside"));
}

TEST_CASE("JSON nested too deep, with a NUL or with a key twice is refused in one line", "[io][json]") {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  CHECK_THROWS_WITH(parse_json(deep, "d.json"), Catch::Contains("nested deeper than 64"));
  std::string nested = "1";
  for (int i = 0; i < max_json_depth; ++i) nested = "[" + nested + "]";
  CHECK(parse_json(nested, "n.json").is_array());  // the bound itself is allowed
  CHECK_THROWS_WITH(parse_json(std::string("{\"eta\": 1}") + '\0', "z.json"), Catch::Contains("NUL byte at offset 10"));
  CHECK_THROWS_WITH(parse_json("{\"a\": {\"eta\": 1, \"eta\": 2}}", "k.json"), Catch::Contains("'eta' twice"));
  CHECK(parse_json("[{\"eta\": 1}, {\"eta\": 2}]", "k.json").size() == 2);  // one key in each of two objects
  CHECK(parse_json("{\"s\": \"[[[[\\\"{{\"}", "s.json")["s"] == "[[[[\"{{");  // brackets inside a string
}

TEST_CASE("Input files: regular files and pipes read whole, devices and FIFOs without a writer refused", "[io]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("escapade-inputs-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "m.json") << "{\"eta\": 1}";
  CHECK(read_input_file((dir / "m.json").string()) == "{\"eta\": 1}");
  CHECK_THROWS_WITH(read_input_file((dir / "m.json").string(), 4), Catch::Contains("more than the 4 allowed"));
  CHECK_THROWS_WITH(read_input_file("/dev/zero"), Catch::Contains("not a regular file or a pipe"));
  CHECK_THROWS_WITH(read_input_file(dir.string()), Catch::Contains("directory"));
  CHECK_THROWS_WITH(read_input_file((dir / "absent.json").string()), Catch::Contains("No such file"));
  const fs::path fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(read_input_file(fifo.string(), max_input_bytes, 0.2), Catch::Contains("no data from the pipe"));
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  REQUIRE(::write(fds[1], "[1, 2]", 6) == 6);
  ::close(fds[1]);
  CHECK(read_input_file("/dev/fd/" + std::to_string(fds[0])) == "[1, 2]");  // as --model <(...) passes one
  ::close(fds[0]);
  fs::remove_all(dir);
}
