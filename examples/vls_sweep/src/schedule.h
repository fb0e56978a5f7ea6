#pragma once
// Running the sweep's points over the warm-start tree (grid.h), on one
// process or on MPI ranks.
//
// One process: the points in number order (a topological order of the tree).
//
// MPI (N ranks): dynamic load balancing over the tree, every rank solving.
// Rank 0 holds the ledger: its main thread is the dispatcher (it only
// polls messages, a few microseconds per poll, and sleeps 2 ms when idle)
// and a second thread of rank 0 solves points like every other rank.
// A point is ready once its fixed parent is done; ready points go out
// spine first (the first altitude of each inclination unlocks a whole
// chain), then by number. A worker sends its result, which is also its
// request for the next point; the task carries the parent's solution
// text, so workers keep no state. Because each point's inputs are fixed
// by the tree, the records do not depend on N or on the order of arrival.
//
// Never call MPI_Init, MPI_Comm_rank, MPI_Finalize or MPI_Wtime here: the
// sequential MUMPS that Ipopt links (libdmumps_seq) exports stubs of those
// four, which the dynamic linker may bind instead of OpenMPI's. Use
// MPI_Init_thread and the PMPI_ names.
#include <functional>
#include <string>

#include "ledger.h"
#include "point.h"

namespace vls_sweep {

struct RunOptions {
  int max_points = -1;  // stop after this many new points (≥ 0); −1: all
  std::function<void(const std::string&)> say;
};

struct RunStats {
  int solved_here = 0;  // points solved by this run
  int ranks = 1;
  double wall_time_s = 0.0;
  bool complete = false;  // every point of the grid has a record
};

// One process. Returns on every rank of an MPI job only via run_mpi.
RunStats run_serial(const SweepSettings& settings, Ledger& ledger, const RunOptions& options);

#ifdef LIBOPT_SWEEP_MPI
// Call on every rank after MPI_Init_thread (MPI_THREAD_FUNNELED or more);
// `ledger` is used on rank 0 only (null elsewhere).
RunStats run_mpi(const SweepSettings& settings, Ledger* ledger, const RunOptions& options);
#endif

// The progress line of a finished point.
std::string progress_line(const PointRecord& r, int done, int total);

}  // namespace vls_sweep
