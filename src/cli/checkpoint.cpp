#include "checkpoint.hpp"

#include "escapade/io/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace escapade::cli {

namespace fs = std::filesystem;

namespace {
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  const fs::path pa = fs::weakly_canonical(fs::absolute(a), ec), pb = fs::weakly_canonical(fs::absolute(b), ec);
  return !ec && pa == pb;
}
}  // namespace

CheckpointFile::CheckpointFile(const std::string& path, const std::string& default_path, const std::string& resume,
                               const std::vector<std::string>& outputs, const std::vector<std::string>& labels,
                               const std::vector<std::string>& inputs)
    : path_(path.empty() ? default_path : path) {
  resumed_here_ = !resume.empty() && same_file(resume, path_);
  std::vector<std::string> paths = outputs, names = labels, read = inputs;
  paths.push_back(path_);
  names.push_back("--checkpoint");
  if (!resume.empty() && !resumed_here_) read.push_back(resume);
  check_outputs(paths, names, read);  // no output twice, none an input, none a link or device
  std::error_code ec;
  if (!resumed_here_ && fs::exists(fs::symlink_status(path_, ec)))
    throw std::invalid_argument("the checkpoint " + path_ + " exists and this run does not resume it (another run's " +
                                "checkpoint, or a file of yours): --resume " + path_ + " continues that run; " +
                                "or name another --checkpoint, or remove the file");
  AtomicFile probe(path_);  // its folder is writable now, not only at the first checkpoint; removed unused
}

void CheckpointFile::write(const nlohmann::json& checkpoint) {
  AtomicFile file(path_);
  file.stream() << checkpoint.dump() << "\n";
  file.commit();
  written_ = true;
}

void CheckpointFile::finish() {
  if (written_ || resumed_here_) std::remove(path_.c_str());
}

}  // namespace escapade::cli
