#pragma once
// The process's place in a run: one process (the serial commands), or an MPI rank (the *_mpi
// builds, ESCAPADE_WITH_MPI). Both have one interface, so a command is written once: a Session,
// a Round of shared work (its work source and progress), a Ledger of finished records, and the
// collective steps (share_results, reduce_labels), each trivial for one process.
#include "run.hpp"

#include "escapade/io/atomic_file.hpp"
#include "escapade/mc/ensemble.hpp"

#include <nlohmann/json.hpp>

#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#ifdef ESCAPADE_WITH_MPI
#include "distributed.hpp"
#endif

namespace escapade::cli {

#ifdef ESCAPADE_WITH_MPI
using mpi::Ledger;
using mpi::reduce_labels;
using mpi::Round;
using mpi::Session;
using mpi::share_results;
#else
class Session {  // one process
 public:
  Session(int&, char**&) {}
  bool root() const { return true; }
  int size() const { return 1; }
  bool working() const { return false; }
  void start_work() {}
  bool first_error() { return true; }
  bool any(bool flag) const { return flag; }
  void announce(const char*, const std::string&) const {}
  nlohmann::json distributed(const std::vector<std::int64_t>& = {}) const { return nullptr; }
};

// One process's round: the run counts its own items and shows its own progress.
class Round {
 public:
  explicit Round(Progress& run) : run_(run) {}
  WorkSource source() const { return {}; }
  Progress& shown() { return run_; }
  void barrier() {}
  bool broadcast(bool value) { return value; }
  std::vector<std::int64_t> gather(std::int64_t mine) { return {mine}; }

 private:
  Progress& run_;
};

// Finished records by slot, put from any thread, read at any moment.
class Ledger {
 public:
  Ledger(Round&, std::size_t slots, int width) : records_(slots), width_(width) {}
  void put(std::size_t slot, const std::vector<double>& record) {
    if (slot >= records_.size() || int(record.size()) != width_)
      throw std::logic_error("a ledger record of the wrong slot or size");
    const std::lock_guard<std::mutex> lock(mutex_);
    records_[slot] = record;
  }
  std::vector<std::pair<std::size_t, std::vector<double>>> filled() {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<std::size_t, std::vector<double>>> out;
    for (std::size_t i = 0; i < records_.size(); ++i)
      if (!records_[i].empty()) out.emplace_back(i, records_[i]);
    return out;
  }

 private:
  std::vector<std::vector<double>> records_;
  const int width_;
  std::mutex mutex_;
};

// One process ran every item of the round.
inline std::vector<std::int64_t> share_results(EnsembleRun&) { return {}; }
inline void reduce_labels(std::vector<std::uint8_t>&) {}
#endif

// Opens, on rank 0, the outputs it writes, before the long run (an unwritable path fails now and
// leaves nothing), then starts the work. Under MPI every rank learns of a failure: rank 0 throws
// its reason, the others return false (and the command ends with exit 2).
inline bool open_outputs(Session& session, const std::vector<std::pair<std::optional<AtomicFile>*, std::string>>& outputs) {
  std::string error;
  if (session.root()) try {
      for (const auto& [file, path] : outputs) file->emplace(path);
    } catch (const std::exception& e) {
      error = e.what();
    }
  if (session.any(!error.empty())) {
    if (session.root()) throw std::runtime_error(error);
    return false;
  }
  session.start_work();
  return true;
}

// main_for_system with a Session; under MPI an error once the ranks work together would leave the
// others waiting, so it ends the whole job, and only the first rank to fail says why (an error
// every rank meets, such as a run's settings, is one line).
template <class Run>
int main_with_session(int argc, char** argv, const char* name, Run&& run) {
  Session session(argc, argv);
  const int code = main_for_system(argc, argv, name, [&](auto tag, const ModelFile& file) {
    try {
      return run(tag, session, file);
    } catch (...) {
      if (session.working() && !session.first_error()) return 2;
      throw;
    }
  });
#ifdef ESCAPADE_WITH_MPI
  if (session.working() && code != 0 && code < 128) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  return code;
}

}  // namespace escapade::cli
