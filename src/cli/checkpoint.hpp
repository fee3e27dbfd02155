#pragma once
// A long run's checkpoint, an output like the others: checked with them before the work starts (not
// another output's path nor an input's, its folder writable), refused where a file exists that this
// run does not resume, written atomically, and removed at the end only when this run wrote it or
// resumed from it (never a file the run did not make).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace escapade::cli {

class CheckpointFile {
 public:
  // path: --checkpoint ("": default_path); resume: --resume ("": a fresh run); outputs and labels:
  // the run's other outputs; inputs: the files it reads besides the resumed one (the model).
  // std::invalid_argument with the reason, before any work, when it cannot be this run's checkpoint.
  CheckpointFile(const std::string& path, const std::string& default_path, const std::string& resume,
                 const std::vector<std::string>& outputs, const std::vector<std::string>& labels,
                 const std::vector<std::string>& inputs);

  const std::string& path() const { return path_; }
  void write(const nlohmann::json& checkpoint);  // atomically; std::runtime_error when it cannot
  void finish();                                 // the run is complete: the checkpoint goes, if it is ours

 private:
  std::string path_;
  bool resumed_here_ = false;  // --resume names this file
  bool written_ = false;
};

}  // namespace escapade::cli
