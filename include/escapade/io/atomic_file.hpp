#pragma once
// An output file that appears under its name only when complete: written to a temporary name
// beside it and renamed on commit. Opening it up front fails fast on an unwritable path; an
// uncommitted file (an error, an exception) is removed, and a killed run leaves only a
// temporary that no one mistakes for a result.
#include <fstream>
#include <string>

namespace escapade {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws std::runtime_error if it cannot be created
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  std::ofstream& stream() { return out_; }
  const std::string& path() const { return path_; }
  void commit();  // flush, close, rename into place; throws std::runtime_error on failure

 private:
  std::string path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace escapade
