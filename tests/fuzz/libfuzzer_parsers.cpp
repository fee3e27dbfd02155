// libFuzzer target for longer runs by hand (README: "Fuzzing"): the first byte picks the parser.
#include "parsers.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstdio>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  const int which = data[0] % 3;
  const escapade::fuzz::Outcome o = which == 0   ? escapade::fuzz::parse_sweep(bytes)
                                    : which == 1 ? escapade::fuzz::parse_model(bytes)
                                                 : escapade::fuzz::parse_checkpoint(bytes);
  if (!o.problem.empty()) {
    std::fprintf(stderr, "fuzz: %s\n", o.problem.c_str());
    std::abort();
  }
  return 0;
}
