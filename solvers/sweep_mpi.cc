// The MPI sweep: the plugin invoc_sweep_mpi (built only when CMake finds MPI; the only file that
// includes mpi.h), loaded by solvers/sweep.cc under mpirun — see solvers/CMakeLists.txt for why
// it is a plugin (Ipopt's sequential MUMPS carries a stub MPI).
//
// Rank 0 is the coordinator and the only writer: it holds the ledger (resume, results.jsonl,
// progress) and hands out run indices on request. Ranks 1…K−1 each make one worker, ask for a
// run, and send back each result as its results.jsonl line, which is also the next request.
// Run i's result depends only on its start (solvers/sweep.h), so the results equal the threaded
// sweep's whatever K is and whichever rank ran what.
#include <mpi.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "solvers/solve_status.h"
#include "solvers/sweep.h"
#include "solvers/sweep_ledger.h"

namespace invoc::solvers {
namespace {

constexpr int kTagRequest = 1;  // worker → 0: empty, the first request
constexpr int kTagResult = 2;   // worker → 0: a results line (also the next request)
constexpr int kTagWork = 3;     // 0 → worker: a run index, or −1 for "no more"

using Clock = std::chrono::steady_clock;

void SendIndex(int index, int rank) {
  MPI_Send(&index, 1, MPI_INT, rank, kTagWork, MPI_COMM_WORLD);
}

SweepOutcome Coordinate(const std::vector<std::vector<double>>& starts,
                        const SweepOptions& options, int size) {
  internal::SweepLedger ledger(starts, options, size - 1);
  const std::vector<int>& pending = ledger.pending();
  std::size_t next = 0;
  int active = size - 1;  // workers not yet told to stop
  ledger.Report();
  while (active > 0) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kTagResult) {
      SweepRun run;
      if (!ParseSweepRunJson(text, &run))
        throw std::runtime_error("MPI sweep: rank " + std::to_string(status.MPI_SOURCE) +
                                 " sent an unreadable result");
      run.worker = status.MPI_SOURCE;
      ledger.Finished(run);
    }
    if (next < pending.size()) {
      ledger.Started();
      ledger.Report();
      SendIndex(pending[next++], status.MPI_SOURCE);
    } else {
      SendIndex(-1, status.MPI_SOURCE);
      --active;
    }
  }
  return ledger.Outcome(size - 1);
}

void Work(const std::vector<std::vector<double>>& starts, const SweepWorkerFactory& factory,
          int rank) {
  std::unique_ptr<SweepWorker> worker = factory(rank);
  char empty = 0;
  MPI_Send(&empty, 0, MPI_CHAR, 0, kTagRequest, MPI_COMM_WORLD);
  for (;;) {
    int index = -1;
    MPI_Recv(&index, 1, MPI_INT, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) break;
    const Clock::time_point t0 = Clock::now();
    SweepRun run;
    try {
      run = worker->Run(index, starts[index]);
    } catch (const std::exception& e) {
      run = SweepRun{};
      run.status = status::kInternalError;
      run.message = e.what();
    }
    run.index = index;
    run.initial_weights = starts[index];
    run.worker = rank;
    run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const std::string line = SweepRunJson(run);
    MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kTagResult,
             MPI_COMM_WORLD);
  }
}

/// MPI_Init unless done; the number of ranks.
int InitMpi() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) MPI_Init(nullptr, nullptr);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

}  // namespace

bool SweepMpiBuilt() { return true; }

SweepOutcome RunSweepMpi(const std::vector<std::vector<double>>& starts,
                         const SweepWorkerFactory& factory, const SweepOptions& options) {
  const int size = InitMpi();
  SweepOutcome outcome;
  if (size < 2) {
    MPI_Finalize();
    return RunSweep(starts, factory, options);  // one rank: the threaded sweep
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // Rank 0's word first (RefuseSweepMpi): 0 to go, else the status of its refusal.
  int refused = 0;
  MPI_Bcast(&refused, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (refused != 0) {
    MPI_Finalize();
    outcome.root = false;
    outcome.refused_status = refused;
    return outcome;
  }
  try {
    if (rank == 0) {
      outcome = Coordinate(starts, options, size);
    } else {
      Work(starts, factory, rank);
      outcome.root = false;
    }
  } catch (const std::exception& e) {
    // A failing rank cannot leave the others waiting for it.
    std::fprintf(stderr, "invoc sweep (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  MPI_Finalize();
  return outcome;
}

void RefuseSweepMpi(int status) {
  // Rank 0's word to the others waiting in RunSweepMpi's first MPI_Bcast.
  if (InitMpi() >= 2) MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  MPI_Finalize();
}

}  // namespace invoc::solvers

/// The plugin's entry point (dlsym'd by solvers/sweep.cc): RunSweepMpi, with an exception's
/// message handed back in `error` rather than thrown across the dlopen boundary.
extern "C" __attribute__((visibility("default"))) void invoc_sweep_mpi_run(
    const std::vector<std::vector<double>>* starts,
    const invoc::solvers::SweepWorkerFactory* factory,
    const invoc::solvers::SweepOptions* options, invoc::solvers::SweepOutcome* outcome,
    std::string* error) {
  try {
    *outcome = invoc::solvers::RunSweepMpi(*starts, *factory, *options);
  } catch (const std::exception& e) {
    *error = e.what();
  }
}

/// The refusal's entry point (dlsym'd by solvers/sweep.cc): RefuseSweepMpi.
extern "C" __attribute__((visibility("default"))) void invoc_sweep_mpi_refuse(int status) {
  invoc::solvers::RefuseSweepMpi(status);
}
