// Multi-start sweeps: the same identification from many initial weight vectors, on J threads or
// across MPI ranks, streaming one result line per finished run.
//
// The bilevel problem is non-convex in general, so one start finds one local solution. A sweep
// runs N starts w⁽⁰⁾ ∈ Δ = {w ≥ 0, Σw = 1}, each an independent run: run i's start depends only
// on (init, seed, i), and a worker holds no state from one run to the next that changes its
// result, so the results do not depend on J, on the order the runs finish in, or on whether the
// sweep was interrupted and resumed.
//
// Workers own their problem objects. Compiled functions are immutable and could be shared, but
// an Nlp keeps its evaluation workspaces inside (core/nlp.h), and Ipopt's MUMPS is not
// thread-safe (SweepParallelism), so a worker — one per process, thread or rank — has its own
// problem, built once, and reuses it for all its runs.
//
// Results stream to a JSON-lines file, one line per run as it finishes, written and flushed
// under a mutex: a line is complete or absent (a torn last line from a killed process is dropped
// on resume), and `resume` skips the runs the file already holds.
#ifndef INVOC_SOLVERS_SWEEP_H_
#define INVOC_SOLVERS_SWEEP_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace invoc::solvers {

/// How the starts are chosen.
///   vertices: e_(i mod n) — each term alone;
///   centre:   (1/n, …, 1/n) for every run (a repeatability check);
///   random:   uniform on the simplex, Dirichlet(1): w_j = E_j / Σ E, E_j = −log U_j with U_j from
///             a counter-based generator of (seed, i, j) — run i's start is the same whatever J;
///   grid:     the simplex lattice {k / r : k ∈ ℕⁿ, Σk = r} for the largest r whose C(r+n−1, n−1)
///             points do not exceed N (r ≥ 1: at least the vertices); the run count is the
///             lattice size.
enum class SweepInit { kVertices, kCentre, kRandom, kGrid };

/// "vertices", "centre" (also "center"), "random", "grid"; std::invalid_argument otherwise.
SweepInit ParseSweepInit(const std::string& name);
const char* SweepInitName(SweepInit init);

/// The starts of a sweep of `count` runs over `num_weights` weights.
std::vector<std::vector<double>> SweepStarts(SweepInit init, int num_weights, int count,
                                             std::uint64_t seed);

/// One run's outcome. Solver outcomes are values (STYLE.md 8): a failed run is a status.
struct SweepRun {
  int index = -1;
  std::vector<double> initial_weights;
  std::vector<double> final_weights;  ///< empty when the run produced no point
  /// A word of solvers/solve_status.h: the solver's, "internal_error" (the worker threw), or
  /// "worker_crashed" (its process died during the run; the other runs go on).
  std::string status;
  std::string message;
  bool success = false;
  int iterations = 0;
  double objective = 0.0;  ///< upper-level objective D (mm²)
  double rmsd_mm = 0.0;
  double seconds = 0.0;    ///< wall time of the run
  int worker = -1;         ///< thread index, or MPI rank
};

/// One line of results.jsonl (no newline), doubles with 17 significant digits.
std::string SweepRunJson(const SweepRun& run);
/// Parses a line; false for a torn or malformed line.
bool ParseSweepRunJson(const std::string& line, SweepRun* run);

/// Runs identifications. One worker per thread (or rank), made by the factory.
class SweepWorker {
 public:
  virtual ~SweepWorker() = default;
  /// Identification from `start`. Should not throw for solver outcomes; an exception is
  /// recorded as status "internal_error" with its message.
  virtual SweepRun Run(int index, const std::vector<double>& start) = 0;
};
/// Makes the worker of thread (or rank) `worker`. Called one at a time (under a lock): workers
/// build symbolic expressions, and building them serially keeps that set-up reproducible.
using SweepWorkerFactory = std::function<std::unique_ptr<SweepWorker>(int worker)>;

struct SweepProgress {
  int total = 0;    ///< runs in the sweep
  int done = 0;     ///< finished, this session and resumed
  int resumed = 0;  ///< of those, read back from the results file
  int running = 0;
  int failed = 0;
  double elapsed_s = 0.0;
  double remaining_s = 0.0;  ///< estimate: mean time per run × runs left / parallel workers
};

/// How RunSweep runs J workers in parallel.
///   processes: the factory makes one worker in this process, which then forks J children that
///     inherit it (copy-on-write: the set-up is paid once, and no memory is shared). The parent
///     hands out run indices through pipes and writes the results. The default, and the only
///     safe choice with Ipopt: Debian's sequential MUMPS 5.5 keeps module-global state in its
///     load-balancing module (dmumps_load) and crashes when two threads factorise at once —
///     Ipopt 3.14 serialises its MUMPS calls with a mutex for the same reason.
///   threads: one worker per thread, made by the factory one at a time; for thread-safe workers.
enum class SweepParallelism { kProcesses, kThreads };

struct SweepOptions {
  int jobs = 1;              ///< parallel workers (ignored by the MPI sweep: one per rank ≠ 0)
  SweepParallelism parallelism = SweepParallelism::kProcesses;
  std::string results_path;  ///< results.jsonl; empty: nothing written
  bool resume = false;       ///< keep the runs of an existing results file and skip them
  int stop_after = -1;       ///< ≥ 0: start at most this many new runs (to test resume)
  /// Called after every finished run (and once at the start), from one thread at a time.
  std::function<void(const SweepProgress&)> progress;
};

struct SweepOutcome {
  std::vector<SweepRun> runs;  ///< every run of the results file, by index
  int resumed = 0;             ///< runs read back from the file
  int completed = 0;           ///< runs finished in this session
  bool stopped = false;        ///< stop_after cut the sweep short
  bool root = true;            ///< false on MPI ranks other than 0 (they write nothing)
  int workers = 1;
  double wall_s = 0.0;
};

/// The sweep on this machine (J processes or threads; J = 1 runs in this process). Throws std::runtime_error when the results file cannot be written, or
/// when resuming from a file whose runs started from other weights (another sweep's file).
SweepOutcome RunSweep(const std::vector<std::vector<double>>& starts,
                      const SweepWorkerFactory& factory, const SweepOptions& options);

/// True when this build has the MPI sweep (the invoc_sweep_mpi plugin; solvers/CMakeLists.txt).
bool SweepMpiBuilt();
/// True when the process was started by mpirun/mpiexec with more than one rank (from the
/// launcher's environment, before MPI_Init).
bool SweepMpiLaunched();
/// The MPI sweep: rank 0 hands out run indices on request and writes the results file; ranks
/// 1…K−1 each make one worker and run what they are given, sending each result back. Results
/// equal the threaded sweep's. Initialises and finalises MPI. Throws std::runtime_error when MPI
/// is not built.
SweepOutcome RunSweepMpi(const std::vector<std::vector<double>>& starts,
                         const SweepWorkerFactory& factory, const SweepOptions& options);

/// Distinct local solutions: successful runs grouped by their final weights (greedy, runs taken
/// in order of objective then index; a run joins the first cluster whose first member is within
/// `tolerance` in the max norm).
struct SweepSolution {
  std::vector<double> weights;   ///< mean final weights of the members
  std::vector<double> spread;    ///< per weight: max |w − mean| over the members
  double objective = 0.0;        ///< best member's
  double rmsd_mm = 0.0;          ///< best member's
  std::vector<int> runs;         ///< member run indices, ascending
};
std::vector<SweepSolution> ClusterSweepSolutions(const std::vector<SweepRun>& runs,
                                                 double tolerance);

/// Reads the runs of a results file (torn or malformed lines skipped; the first line of an
/// index wins). A missing file gives no runs.
std::vector<SweepRun> ReadSweepResults(const std::string& path);

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_SWEEP_H_
