#pragma once
// The process's place in a run: one process (the serial commands), or an MPI rank (the *_mpi
// builds, ESCAPADE_WITH_MPI), and the main of a command that runs either way.
#include "common.hpp"
#include "escapade/io/atomic_file.hpp"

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
using Session = mpi::Session;
#else
struct Session {  // one process
  Session(int&, char**&) {}
  bool root() const { return true; }
  bool working() const { return false; }
  void start_work() {}
};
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
#ifdef ESCAPADE_WITH_MPI
  if (mpi::any(!error.empty())) {
    if (session.root()) throw std::runtime_error(error);
    return false;
  }
#else
  if (!error.empty()) throw std::runtime_error(error);
#endif
  session.start_work();
  return true;
}

// main_for_system with a Session; under MPI an error once the ranks work together would leave the
// others waiting, so it ends the whole job, and only the first rank to fail says why (an error
// every rank meets, such as a run's settings, is one line).
template <class Run>
int main_with_session(int argc, char** argv, const char* name, Run&& run) {
  Session session(argc, argv);
  const int code = main_for_system(argc, argv, name, [&](auto tag) {
#ifdef ESCAPADE_WITH_MPI
    try {
      return run(tag, session);
    } catch (...) {
      if (session.working() && !session.first_error()) return 2;
      throw;
    }
#else
    return run(tag, session);
#endif
  });
#ifdef ESCAPADE_WITH_MPI
  if (session.working() && code != 0 && code < 128) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  return code;
}

}  // namespace escapade::cli
