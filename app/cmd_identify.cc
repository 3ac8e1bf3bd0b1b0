// invoc identify FILE [--out DIR] [--method M] [--quiet]: the inverse problem — the convex
// combination of the file's candidate cost terms whose optimal motion reproduces the recorded
// motion of `source:` best (docs/method.md, "The upper level"). Duration, start and goal come from the
// recording: the first and last rows of its q_<joint> columns where it has them, else inverse
// kinematics of its first and last hand (and elbow) positions. Methods: kkt (the paper's
// single-level reformulation), nested, nested-gradient.
//
// Writes into DIR (default results/<FILE stem>/): result.json (the contract keys plus weights,
// rmsd_mm, initial_weights, single-term RMSDs, the identifiability report, for kkt the
// stationarity residual and the lower-level range check), trajectory.csv of the identified
// motion, paths.svg (recorded vs computed paths, Fig. 6) and single_terms.svg (Fig. 7).
// Exit status 0 solved, 1 not converged (files written, from the last iterate), 2 bad input.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>

#include "app/command.h"
#include "pipeline/identify_input.h"
#include "app/identify_run.h"
#include "app/output_folder.h"
#include "app/solve_limits.h"
#include "dsl/initial_guess.h"
#include "dsl/yaml_error.h"
#include "problems/trajectory_csv.h"
#include "solvers/solve_status.h"
#include "solvers/sweep.h"

namespace invoc::app {
namespace {

namespace fs = std::filesystem;

struct IdentifyOptions {
  std::string file;
  std::string out;
  std::string method;  ///< "" : identify.method of the file
  bool quiet = false;
  double resample_dt = 0.0;  ///< --resample: > 0 also trajectory_uniform.csv
  int bootstrap = 0;         ///< --bootstrap R (0: none)
  unsigned long long bootstrap_seed = 1;
  int bootstrap_jobs = 0;  ///< 0: the machine's hardware threads
  bool bootstrap_resume = false;
  bool no_single_terms = false;  ///< --no-single-terms
  std::string warm_start;        ///< --warm-start RESULT: the lower level's initial guess
  SolveLimits limits;
};

int RunIdentify(const IdentifyOptions& opts) {
  // First thing: a Ctrl-C that comes while the input loads or the folder is locked must set the
  // flag (the solve then stops at its first iteration and writes its files), not kill the
  // process with the default action.
  // Under mpirun (a bootstrap on the MPI ranks, as invoc sweep runs): Ctrl-C is mpirun's, and
  // only rank 0 locks the folder, prints and writes; every rank identifies, ranks 1…K−1 then
  // identify replicas.
  const bool mpi = opts.bootstrap > 0 && solvers::SweepMpiLaunched();
  if (!mpi) solvers::InstallInterruptHandlers();
  if (mpi && !solvers::SweepMpiBuilt()) {
    std::cerr << "invoc identify: started by mpirun, but this invoc was built without MPI "
                 "(install libopenmpi-dev and rebuild with INVOC_WITH_MPI=ON)\n";
    return kExitBadInput;
  }
  const bool writer = !mpi || solvers::SweepMpiRank() == 0;
  IdentifyRunOptions ro;
  ro.started = std::chrono::steady_clock::now();
  ro.file = opts.file;
  ro.quiet = opts.quiet || !writer;
  ro.resample_dt = opts.resample_dt;
  ro.out = OutputPath(opts.out, opts.file);
  if (opts.bootstrap > 0) {
    pipeline::BootstrapOptions b;
    b.replicas = opts.bootstrap;
    b.seed = opts.bootstrap_seed;
    b.jobs = opts.bootstrap_jobs > 0
                    ? opts.bootstrap_jobs
                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    b.journal = (ro.out / "bootstrap.jsonl").string();
    b.resume = opts.bootstrap_resume;
    b.mpi = mpi;
    ro.bootstrap = b;
  }
  std::unique_ptr<OutputFolder> folder;
  try {
    pipeline::IdentifyInput input = pipeline::LoadIdentifyInput(opts.file, opts.method);
    ApplySolveLimits(opts.limits, &input.spec);
    ApplySolveLimits(opts.limits, &input.identify);
    if (opts.no_single_terms) input.identify.single_terms = false;
    if (!opts.warm_start.empty()) {
      // The lower level's start (every lower-level solve, the KKT primal start), on the grid of
      // the recording's duration; read in full before the output folder is opened.
      dsl::ProblemSpec from = input.spec;
      from.initial_guess = opts.warm_start;
      from.initial_guess_where = {};
      from.initial_guess_from = "--warm-start " + opts.warm_start;
      input.problem.llp.initial_guess = dsl::LoadInitialGuess(from, input.problem.llp);
    }
    ro.recording_name = input.recording_name;  // the file (and a TUM reach's segment)
    // Locked until the command ends, and never over one of its inputs: --out at the
    // recording's folder would replace the recording with the identified trajectory.csv.
    if (writer) {
      folder = OpenOutputFolder("identify", ro.out, InputFilesOf(input.spec),
                                {"result.json", "trajectory.csv", "trajectory_uniform.csv",
                                 "paths.svg", "single_terms.svg", "weights.svg",
                                 "convergence.svg", "report.html", "bootstrap.jsonl"});
      if (!folder) return kExitBadInput;
    }
    const IdentifyRunSummary s = RunIdentification(input, ro);
    if (!writer) return kExitSuccess;
    if (s.status == solvers::status::kInterrupted) {
      std::fprintf(stderr, "invoc identify: interrupted by %s; the last iterate is in %s\n",
                   solvers::InterruptName(solvers::InterruptSignal()).c_str(),
                   ro.out.string().c_str());
      return 128 + solvers::InterruptSignal();
    }
    return s.converged ? kExitSuccess : kExitNotConverged;
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const problems::DataError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::runtime_error& e) {
    std::cerr << "invoc identify: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void RegisterIdentifyCommand(CommandRegistry& registry) {
  IdentifyOptions& opts = registry.Options<IdentifyOptions>();
  CLI::App* cmd = registry.Add("identify",
                               "solve the inverse problem: the convex combination of cost terms "
                               "that reproduces a recorded motion",
                               [&opts] { return RunIdentify(opts); });
  cmd->add_option("FILE", opts.file, "problem file (YAML) with costs, source and identify")
      ->required();
  cmd->add_option("--out", opts.out,
                  "output folder for result.json, trajectory.csv, paths.svg and single_terms.svg "
                  "(default: results/<FILE stem>)");
  cmd->add_option("--method", opts.method,
                  "bilevel method: kkt | nested | nested-gradient (overrides identify.method)")
      ->check(CLI::IsMember({"kkt", "nested", "nested-gradient"}));
  AddSolveLimitOptions(cmd, &opts.limits, true);
  AddResampleOption(cmd, &opts.resample_dt);
  cmd->add_option("--bootstrap", opts.bootstrap,
                  "after the identification, re-identify R replicas of the identified motion "
                  "with fresh tracker noise and report their spread beside the linearised "
                  "region (result.json weight_bootstrap; docs/method.md)")
      ->check(CLI::Range(2, 100000))
      ->type_name("R");
  cmd->add_option("--bootstrap-seed", opts.bootstrap_seed,
                  "replica r draws its noise from seed + r (default 1)");
  cmd->add_option("--bootstrap-jobs", opts.bootstrap_jobs,
                  "worker processes for the replicas (default: the machine's hardware threads)")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--bootstrap-resume", opts.bootstrap_resume,
                "keep the replicas of OUT/bootstrap.jsonl (an interrupted bootstrap of the same "
                "identification) and run the rest");
  cmd->add_flag("--no-single-terms", opts.no_single_terms,
                "skip the single-term forward solves (identify.single_terms: false): no "
                "single-term RMSDs, K forward solves fewer");
  cmd->add_option("--warm-start", opts.warm_start,
                  "start the lower level from an earlier result (its folder or trajectory.csv), "
                  "interpolated onto the grid (docs/dsl.md, \"Initial guesses\")");
  cmd->add_flag("--quiet,-q", opts.quiet, "print nothing but errors");
  cmd->footer(
      "Writes result.json (weights, rmsd_mm, initial_weights, single_term_rmsd_mm, "
      "identifiability, ...), trajectory.csv, paths.svg and single_terms.svg into --out. Exit "
      "status: 0 solved, 1 not converged (results still written), 2 bad input.");
}

}  // namespace invoc::app
