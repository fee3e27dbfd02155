#pragma once
// The process's place in a run: one process (the serial commands), or an MPI rank (the *_mpi
// builds, ESCAPADE_WITH_MPI), and the main of a command that runs either way.
#include "common.hpp"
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
};
#endif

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
