// Outputs appear only when complete.
#include "escapade/io/atomic_file.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace fs = std::filesystem;

TEST_CASE("AtomicFile shows its content only after commit", "[io]") {
  const fs::path dir = fs::temp_directory_path() / ("escapade-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path target = dir / "out.csv";
  SECTION("committed") {
    {
      escapade::AtomicFile f(target.string());
      f.stream() << "a,b\n1,2\n";
      CHECK_FALSE(fs::exists(target));
      f.commit();
    }
    std::ifstream in(target);
    std::string all((std::istreambuf_iterator<char>(in)), {});
    CHECK(all == "a,b\n1,2\n");
  }
  SECTION("abandoned: nothing is left behind") {
    {
      escapade::AtomicFile f(target.string());
      f.stream() << "half";
    }
    CHECK_FALSE(fs::exists(target));
  }
  SECTION("an unwritable path fails at once") {
    CHECK_THROWS_AS(escapade::AtomicFile((dir / "missing" / "x.csv").string()), std::runtime_error);
    CHECK_THROWS_AS(escapade::AtomicFile(dir.string()), std::runtime_error);
  }
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  CHECK(entries <= 1);  // no temporaries
  fs::remove_all(dir);
}
