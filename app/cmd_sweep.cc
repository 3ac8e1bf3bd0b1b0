// invoc sweep FILE --inits N [--seed S] [--jobs J] [--resume] [--init vertices|centre|random|grid]
// [--out DIR] [--cluster-tol T] [--stop-after K] [--quiet]: the identification of an identify
// file (the same problem `invoc identify` solves: pipeline/identify_input.h) from N initial weight
// vectors, on J worker processes forked after the set-up (Ipopt's MUMPS is not thread-safe:
// solvers/sweep.h) — or, under `mpirun -np K`, on K − 1 worker ranks with rank 0 handing out
// runs and writing the results (solvers/sweep.h).
//
// Writes into DIR (default results/<FILE stem>/): results.jsonl (one line per run, as it
// finishes; --resume skips the runs it holds), result.json (the distinct local solutions with
// their spread, success rate, time per run, and the contract keys for the best solution) and
// weights.svg (final against initial weights, one panel per weight).
// Exit status 0 all runs solved, 1 some did not converge (files written), 2 bad input, an
// output that cannot be written or a journal that is not this sweep's, 128 + the signal after
// Ctrl-C (130) or SIGTERM (143), with the finished runs summarised.
//
// DIR is locked for the whole run (app/output_folder.h). A DIR whose results.jsonl holds runs
// is refused unless --resume (continue it: the journal's header must name the same problem
// content and run-determining options) or --overwrite (discard it).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/command.h"
#include "app/output_folder.h"
#include "app/solve_limits.h"
#include "pipeline/identify_input.h"
#include "pipeline/sweep.h"
#include "pipeline/sweep_plan.h"
#include "report/sweep_result.h"
#include "solvers/solve_status.h"
#include "solvers/sweep.h"

namespace invoc::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct SweepCommandOptions {
  std::string file;
  std::string out;
  int inits = 0;
  std::uint64_t seed = 1;
  int jobs = 0;  ///< 0: the number of cores
  bool resume = false;
  bool overwrite = false;
  std::string init = "random";
  double cluster_tolerance = 1e-3;
  int stop_after = -1;
  bool quiet = false;
  SolveLimits limits;
};

/// Attempts per run whose worker crashed (--resume runs it again while it has attempts left).
constexpr int kMaxAttempts = 2;

std::string Duration(double s) {
  char buf[32];
  if (!std::isfinite(s)) return "?";
  if (s < 120) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60,
                     static_cast<int>(s) % 60);
  return buf;
}

/// The command's side of a sweep: each finished run's record appended to the journal
/// (results.jsonl), the progress line on stderr (unless --quiet; redrawn in place on a
/// terminal), notes on stderr.
class SweepPrinter : public pipeline::SweepObserver {
 public:
  SweepPrinter(bool quiet, solvers::SweepJournalWriter* journal)
      : quiet_(quiet), tty_(isatty(fileno(stderr))), journal_(journal) {}

  bool tty() const { return tty_; }

  void OnSweepRecord(const solvers::SweepRun& run) override {
    if (journal_) journal_->Append(run);  // throws on a failed write: the sweep stops
  }
  void OnSweepProgress(const solvers::SweepProgress& p) override {
    if (quiet_) return;
    // Piped: a line when a run has finished (and the first), not also when one starts — the
    // terminal's line is redrawn in place and may change with every event.
    if (!tty_ && p.done == last_done_ && p.failed == last_failed_) return;
    last_done_ = p.done, last_failed_ = p.failed;
    std::fprintf(stderr, "%ssweep: %d/%d done", tty_ ? "\r\033[K" : "", p.done, p.total);
    if (p.resumed > 0) std::fprintf(stderr, " (%d resumed)", p.resumed);
    std::fprintf(stderr, ", %d running, %d failed, %s elapsed, %s left%s", p.running, p.failed,
                 Duration(p.elapsed_s).c_str(),
                 p.done == p.total ? "0 s" : Duration(p.remaining_s).c_str(), tty_ ? "" : "\n");
    std::fflush(stderr);
  }
  void OnWarning(const std::string& text) override { Note(text); }

  static void Note(const std::string& text) {
    std::fprintf(stderr, "invoc sweep: %s\n", text.c_str());
  }

 private:
  bool quiet_, tty_;
  int last_done_ = -1, last_failed_ = -1;  ///< of the last line printed (piped)
  solvers::SweepJournalWriter* journal_;
};

/// The input, the limits of the command line and the plan (the starts); exit status 2 printed
/// on failure.
bool LoadSweep(const SweepCommandOptions& opts, pipeline::IdentifyInput* input,
               pipeline::SweepPlan* plan) {
  try {
    const solvers::SweepInit init = solvers::ParseSweepInit(opts.init);
    *input = pipeline::LoadIdentifyInput(opts.file);
    ApplySolveLimits(opts.limits, &input->spec);
    ApplySolveLimits(opts.limits, &input->identify);
    *plan = pipeline::PlanSweep(*input, init, opts.inits, opts.seed);
    return true;
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
  } catch (const problems::DataError& e) {
    std::cerr << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << "invoc sweep: " << e.what() << "\n";
  }
  return false;
}

/// results.jsonl opened for this sweep (solvers::SweepJournalWriter: refused with finished runs
/// unless --resume or --overwrite; checked on --resume). On failure prints the reason and
/// returns null (exit status 2) — under mpirun as rank 0's, as when the coordinating rank opened
/// it.
std::unique_ptr<solvers::SweepJournalWriter> OpenJournal(
    const SweepCommandOptions& opts, const pipeline::IdentifyInput& input,
    const pipeline::SweepPlan& plan, const fs::path& out, bool mpi) {
  solvers::SweepOptions jopts;
  jopts.resume = opts.resume;
  jopts.overwrite = opts.overwrite;
  jopts.identity = pipeline::SweepIdentity(input, plan);
  jopts.max_attempts = kMaxAttempts;
  jopts.note = SweepPrinter::Note;
  try {
    return std::make_unique<solvers::SweepJournalWriter>((out / "results.jsonl").string(),
                                                         plan.starts, jopts);
  } catch (const std::exception& e) {
    std::cerr << "invoc sweep" << (mpi ? " (rank 0)" : "") << ": " << e.what() << "\n";
    return nullptr;
  }
}

/// The summary lines on stdout.
void PrintSummary(const pipeline::SweepResult& r, const fs::path& out, bool mpi) {
  std::printf("%s\n", r.message.c_str());
  for (std::size_t k = 0; k < r.solutions.size(); ++k) {
    const auto& s = r.solutions[k];
    std::printf("solution %zu (%zu runs): D = %.6g mm², RMSD %.4g mm, weights", k + 1,
                s.runs.size(), s.objective, s.rmsd_mm);
    for (std::size_t j = 0; j < r.terms.size(); ++j)
      std::printf(" %s %.6f±%.1e", r.terms[j].c_str(), s.weights[j], s.spread[j]);
    std::printf("\n");
  }
  const pipeline::TimeStats& per = r.timing.per_run;
  if (per.count > 0)
    std::printf("time per run: median %.4f s (%.4f–%.4f), wall %.3f s on %d %s\n", per.median,
                per.min, per.max, r.timing.wall_s, r.workers,
                mpi ? "worker ranks" : "processes");
  std::printf("wrote %s/{results.jsonl, result.json, weights.svg}\n", out.string().c_str());
}

/// result.json and weights.svg, the summary, and the exit status: 0 all runs solved, 1 not,
/// 2 the files cannot be written, 128 + the signal when interrupted.
int Finish(const SweepCommandOptions& opts, const pipeline::IdentifyInput& input,
           const pipeline::SweepPlan& plan, const pipeline::SweepResult& result,
           const fs::path& out, bool mpi, double total_s) {
  report::SweepReportInfo info;
  info.file = opts.file;
  info.init = solvers::SweepInitName(plan.init);
  info.seed = opts.seed;
  info.cluster_tolerance = opts.cluster_tolerance;
  info.total_s = total_s;
  try {
    report::WriteSweepResult(out, input, result, info);
  } catch (const std::exception& e) {
    std::cerr << "invoc sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet) PrintSummary(result, out, mpi);
  if (result.interrupted()) {
    std::fprintf(stderr,
                 "invoc sweep: interrupted by %s: %d of %d runs finished and saved in %s; "
                 "continue with the same command and --resume\n",
                 solvers::InterruptName(result.interrupt_signal).c_str(), result.done,
                 result.total, (out / "results.jsonl").string().c_str());
    return 128 + result.interrupt_signal;
  }
  return result.succeeded == result.done ? kExitSuccess : kExitNotConverged;
}

int RunSweepCommand(const SweepCommandOptions& opts) {
  const Clock::time_point t_begin = Clock::now();
  const bool mpi = solvers::SweepMpiLaunched();
  // Ctrl-C: the coordinator stops handing out runs and writes the summary (not under MPI,
  // where mpirun forwards signals to every rank and aborts the job). First thing, so that a
  // Ctrl-C while the input loads or the folder is locked is seen, not the default action.
  if (!mpi) solvers::InstallInterruptHandlers();
  if (mpi && !solvers::SweepMpiBuilt()) {
    std::cerr << "invoc sweep: started by mpirun, but this invoc was built without MPI "
                 "(install libopenmpi-dev and rebuild with INVOC_WITH_MPI=ON)\n";
    return kExitBadInput;
  }
  pipeline::IdentifyInput input;
  pipeline::SweepPlan plan;
  if (!LoadSweep(opts, &input, &plan)) return kExitBadInput;
  const fs::path out = OutputPath(opts.out, opts.file);
  if (opts.resume && opts.overwrite) {
    std::cerr << "invoc sweep: --resume and --overwrite contradict each other\n";
    return kExitBadInput;
  }
  // Only the writer locks and keeps the journal: under mpirun every rank runs this, and rank 0
  // writes.
  const bool writer = solvers::SweepMpiRank() == 0;
  std::unique_ptr<OutputFolder> folder;
  if (writer) {
    folder = OpenOutputFolder("sweep", out, InputFilesOf(input.spec),
                              {"results.jsonl", "result.json", "weights.svg", "report.html"});
    if (!folder) {
      if (mpi) solvers::RefuseSweepMpi(kExitBadInput);  // the other ranks wait in the sweep
      return kExitBadInput;
    }
  }
  pipeline::SweepOptions sweep;
  sweep.workers = opts.jobs > 0 ? opts.jobs
                                : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  sweep.max_attempts = kMaxAttempts;
  sweep.stop_after = opts.stop_after;
  sweep.mpi = mpi;
  sweep.cluster_tolerance = opts.cluster_tolerance;
  if (!opts.quiet && !mpi)
    std::printf("invoc sweep %s: model %s, %d intervals, method %s, %zu runs (%s, seed %llu) on "
                "%d worker process%s\n",
                opts.file.c_str(), input.model.name.c_str(), input.problem.llp.intervals,
                input.identify.method.c_str(), plan.starts.size(),
                solvers::SweepInitName(plan.init),
                static_cast<unsigned long long>(opts.seed), sweep.workers,
                sweep.workers == 1 ? "" : "es");

  pipeline::SweepResult result;
  try {
    std::unique_ptr<solvers::SweepJournalWriter> journal;
    if (writer) {
      journal = OpenJournal(opts, input, plan, out, mpi);
      if (!journal) {
        if (mpi) solvers::RefuseSweepMpi(kExitBadInput);  // the other ranks wait in the sweep
        return kExitBadInput;
      }
      sweep.finished = journal->runs();
    }
    SweepPrinter printer(opts.quiet, journal.get());
    result = pipeline::Sweep(input, plan.starts, sweep, printer);
    // MPI ranks ≠ 0 write nothing; rank 0's refusal is their exit status too.
    if (!result.root) return result.refused_status != 0 ? result.refused_status : kExitSuccess;
    if (!opts.quiet && printer.tty()) std::fprintf(stderr, "\n");
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "invoc sweep: " << e.what() << "\n";
    return kExitBadInput;
  }

  return Finish(opts, input, plan, result, out, mpi,
                std::chrono::duration<double>(Clock::now() - t_begin).count());
}

}  // namespace

void RegisterSweepCommand(CommandRegistry& registry) {
  SweepCommandOptions& opts = registry.Options<SweepCommandOptions>();
  CLI::App* cmd = registry.Add(
      "sweep",
      "identification from many initial weight vectors, in parallel (forked worker processes; MPI ranks under mpirun)",
      [&opts] { return RunSweepCommand(opts); });
  cmd->add_option("FILE", opts.file, "identify file (YAML) with costs, source and identify")
      ->required();
  cmd->add_option("--inits", opts.inits, "number of runs (initial weight vectors)")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--init", opts.init,
                  "vertices | centre | random (uniform on the simplex) | grid (the simplex "
                  "lattice with at most --inits points)")
      ->check(CLI::IsMember({"vertices", "centre", "center", "random", "grid"}));
  cmd->add_option("--seed", opts.seed, "seed of the random starts (run i's start depends only "
                                       "on the seed and i)");
  cmd->add_option("--jobs,-j", opts.jobs,
                  "parallel workers (forked processes sharing the set-up; default: the number "
                  "of cores; at most 256)")
      ->check(CLI::Range(0, 256));
  cmd->add_flag("--resume", opts.resume,
                "keep the runs already in DIR/results.jsonl and run only the missing ones (and "
                "those whose worker crashed, up to 2 attempts per run); the journal must be of "
                "the same problem content and options");
  cmd->add_flag("--overwrite", opts.overwrite,
                "discard the runs of an earlier sweep in DIR (without --resume or --overwrite, "
                "a DIR with finished runs is refused)");
  cmd->add_option("--out", opts.out,
                  "output folder for results.jsonl, result.json and weights.svg (default: "
                  "results/<FILE stem>)");
  cmd->add_option("--cluster-tol", opts.cluster_tolerance,
                  "final weights within this (max norm) are one solution (default 1e-3)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--stop-after", opts.stop_after,
                  "start at most K new runs, then stop (testing --resume)")
      ->check(CLI::NonNegativeNumber);
  AddSolveLimitOptions(cmd, &opts.limits, true);
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Under `mpirun -np K invoc sweep …` rank 0 hands out runs to ranks 1…K−1 and writes the "
      "files; the results equal those of forked workers. A run whose worker process dies is recorded "
      "with status worker_crashed and the sweep goes on (--resume runs it again). Ctrl-C writes the "
      "summary of the finished runs. Exit status: 0 all runs solved, 1 some did not converge or "
      "crashed (files written), 2 bad input, an unwritable or busy DIR, or another sweep's "
      "journal, 130/143 interrupted by SIGINT/SIGTERM (--resume continues).");
}

}  // namespace invoc::app
