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
// Results stream to a JSON-lines file (the journal), one line per run as it finishes, written
// with one checked write(2) and fdatasync'd: a line is complete or absent (a failed write is cut
// off again; a torn last line from a killed process is dropped on resume), and `resume` skips
// the runs the file already holds. The journal's first line is a header naming the sweep it
// belongs to (run count, weight count, and the caller's identity: the problem's content hash and
// the options that determine the runs); resuming another sweep's journal is refused with what
// differs, and every line is validated when read (SweepJournal below).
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

/// One run's outcome. Solver outcomes are values: a failed run is a status.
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
  /// 1 for a first attempt; a run whose worker crashed is run again by --resume, up to
  /// SweepOptions::max_attempts in all, each attempt with the next number.
  int attempts = 1;
};

/// One line of results.jsonl (no newline), doubles with 17 significant digits.
std::string SweepRunJson(const SweepRun& run);
/// Parses a line; false for a torn or malformed line (a field of the wrong type included).
bool ParseSweepRunJson(const std::string& line, SweepRun* run);
/// The same, strictly, for a journal: every field of its type, `run` in [0, runs) and
/// `initial_weights` of `weights` finite numbers when those are ≥ 0, `status` a status word.
/// On failure returns false with the reason in *error.
bool ParseSweepRunLine(const std::string& line, int runs, int weights, SweepRun* run,
                       std::string* error);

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
  /// Without resume: replace a results file that holds runs. Without either, such a file is
  /// refused (std::runtime_error): a sweep started by mistake must not delete finished runs.
  bool overwrite = false;
  /// A JSON object (text) that determines the runs besides the starts — the problem's content
  /// hash, the method, the limits —, recorded in the journal's header; resume refuses a journal
  /// whose identity differs, naming the keys that differ. "" is {}.
  std::string identity;
  /// Attempts per run: a worker_crashed run with fewer is run again on resume.
  int max_attempts = 2;
  int stop_after = -1;       ///< ≥ 0: start at most this many new runs (to test resume)
  /// Without results_path: the runs finished earlier (a caller that keeps the journal itself,
  /// pipeline/sweep.h): skipped, except worker_crashed ones with fewer than max_attempts
  /// attempts, which run again. Each must be of this sweep (its index's start); else
  /// std::runtime_error.
  std::vector<SweepRun> finished;
  /// Called with every finished run's record (its attempt number set) when it is recorded, by
  /// the writer only (one call at a time: in the process and MPI sweeps, on the calling thread).
  /// An exception stops the sweep as a failed write of the results file does: no further runs,
  /// the running ones killed, and RunSweep rethrows it.
  std::function<void(const SweepRun&)> on_finished;
  /// Notes for the user (a torn last line dropped, crashed runs retried); may be empty.
  std::function<void(const std::string&)> note;
  /// Called after every finished run (and once at the start), from one thread at a time.
  std::function<void(const SweepProgress&)> progress;
};

struct SweepOutcome {
  std::vector<SweepRun> runs;  ///< every run of the results file, by index
  int resumed = 0;             ///< runs read back from the file
  int completed = 0;           ///< runs finished in this session
  bool stopped = false;        ///< stop_after cut the sweep short
  /// SIGINT or SIGTERM stopped it (solvers/solve_status.h): the runs that were running are not
  /// recorded (resume runs them), the finished ones are.
  int interrupt_signal = 0;
  int retried = 0;             ///< crashed runs given another attempt in this session
  bool root = true;            ///< false on MPI ranks other than 0 (they write nothing)
  /// MPI ranks other than 0: rank 0 refused the sweep before it began (RefuseSweepMpi) with this
  /// exit status, and nothing ran; 0 otherwise.
  int refused_status = 0;
  int workers = 1;
  double wall_s = 0.0;
};

/// A sweep's journal (results.jsonl): the writer's side of the format above. Used by RunSweep
/// itself when SweepOptions::results_path is set, and by callers that keep the journal
/// themselves (app/cmd_sweep.cc, around pipeline::Sweep).
class SweepJournalWriter {
 public:
  /// Opens the journal at `path` for a sweep over `starts`, with options.resume, overwrite,
  /// identity, max_attempts and note: with `resume`, reads and validates it (ReadSweepJournal),
  /// checks that it belongs to this sweep (header, identity, starts) and rewrites it without a
  /// torn tail; without, refuses a file with runs unless `overwrite`, then starts a new one.
  /// Throws std::runtime_error (nothing changed when refused).
  SweepJournalWriter(const std::string& path, const std::vector<std::vector<double>>& starts,
                     const SweepOptions& options);
  ~SweepJournalWriter();
  SweepJournalWriter(const SweepJournalWriter&) = delete;
  SweepJournalWriter& operator=(const SweepJournalWriter&) = delete;

  /// The runs read back (resume): the last line of each index, ascending; empty otherwise.
  const std::vector<SweepRun>& runs() const { return runs_; }
  /// Appends the run's line: one checked write, fdatasync'd. On a failed write the file is cut
  /// back to its last complete line and std::runtime_error is thrown ("cannot write PATH: …;
  /// the sweep stopped …"); every later call throws too.
  void Append(const SweepRun& run);

 private:
  std::string path_;
  std::vector<SweepRun> runs_;
  int fd_ = -1;
  long long size_ = 0;        ///< bytes of complete lines in the file
  long saved_ = 0;            ///< runs saved that will not run again
  std::string write_error_;   ///< set by the first failed write
};

/// The sweep on this machine (J processes or threads; J = 1 runs in this process). Throws
/// std::runtime_error when the results file cannot be written (the sweep stops at the first
/// failed write, killing its workers; the journal keeps every line written before), holds runs
/// and neither resume nor overwrite is set, is damaged, or belongs to another sweep. Worker
/// processes die with this one (PR_SET_PDEATHSIG) and ignore SIGINT: the coordinator handles
/// Ctrl-C, kills them and returns the finished runs with interrupt_signal set.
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
/// Rank 0's side of a sweep it refuses before it begins (its output folder or journal, checked
/// on rank 0 alone), in place of RunSweepMpi: every rank still passes MPI_Init and MPI_Finalize
/// — a rank that exits without them makes Open MPI kill the job, other launchers hang — and
/// the other ranks' RunSweepMpi return at once with refused_status = `status` (> 0), running
/// nothing, so that every rank exits with it; rank 0 alone says why. The first thing every
/// RunSweepMpi does is that word from rank 0 (an MPI_Bcast of 0, or of the refusal's status).
/// Does nothing without MPI or with one rank.
void RefuseSweepMpi(int status);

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

/// A journal as read: bounded (lines of at most kMaxJournalLine bytes, at most max_lines lines)
/// and validated line by line. A torn last line (no newline: a kill inside a write) is dropped
/// and noted; anything else wrong — a line that is not a run, a field of the wrong type, an index
/// out of range, an index twice (except a worker_crashed run followed by a later attempt), a
/// missing or foreign header — throws std::runtime_error "FILE:LINE: reason", since resuming
/// past it would silently lose or repeat runs.
struct SweepJournal {
  bool exists = false;
  bool has_header = false;
  int header_runs = -1, header_weights = -1;
  std::string identity;         ///< the header's identity object, as JSON text
  std::vector<SweepRun> runs;   ///< the last line of each index, ascending
  std::vector<std::string> notes;
  long lines = 0;               ///< run lines read
};
inline constexpr std::size_t kMaxJournalLine = 1u << 20;
/// `runs`, `weights` < 0: not checked; max_lines < 0: 10⁸.
SweepJournal ReadSweepJournal(const std::string& path, int runs = -1, int weights = -1,
                              long max_lines = -1);

/// The runs of a results file (ReadSweepJournal's). A missing file gives no runs.
std::vector<SweepRun> ReadSweepResults(const std::string& path);

/// The rank of this process under mpirun (from the launcher's environment), 0 otherwise.
int SweepMpiRank();

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_SWEEP_H_
