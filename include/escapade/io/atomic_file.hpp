#pragma once
// An output file that appears under its name only when complete: written to a temporary name
// beside it and renamed on commit. Opening it up front fails fast on an unwritable path and
// refuses a path that exists but is not a regular file (a symbolic link, a directory, a device:
// renaming over it would replace what the link or device stands for). An uncommitted file (an
// error, an exception) is removed; so is every temporary when a command is stopped by a signal
// (remove_temporaries, from its handler); and a temporary that a killed run left beside the
// output (".NAME.tmp-PID" of a process no longer alive) is removed when the output is next opened.
#include <fstream>
#include <string>
#include <vector>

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
  int slot_ = -1;  // in the table remove_temporaries reads
};

// Every AtomicFile's temporary still open, unlinked: async-signal-safe, for a signal handler.
void remove_temporaries() noexcept;

// The checks a command makes on its outputs before it starts: no two outputs with the same path,
// no output that is one of the inputs, and no existing output that is not a regular file.
// std::invalid_argument naming the option (labels[i] for paths[i]) otherwise. Then removes the
// temporaries of these outputs that killed runs left.
void check_outputs(const std::vector<std::string>& paths, const std::vector<std::string>& labels,
                   const std::vector<std::string>& inputs = {});

}  // namespace escapade
