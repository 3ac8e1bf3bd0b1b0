// invoc sweep FILE --inits N [--seed S] [--jobs J] [--resume] [--init vertices|centre|random|grid]
// [--out DIR] [--cluster-tol T] [--stop-after K] [--quiet]: the identification of an identify
// file (the same problem `invoc identify` solves: app/identify_input.h) from N initial weight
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
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/command.h"
#include "core/atomic_file.h"
#include "core/work_budget.h"
#include "pipeline/identify_input.h"
#include "app/output_folder.h"
#include "report/result_files.h"
#include "app/solve_limits.h"
#include "report/svg_plot.h"
#include "formulation/identify_problem.h"
#include "solvers/bilevel_kkt.h"
#include "solvers/bilevel_nested.h"
#include "solvers/ipopt_solver.h"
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

/// One worker: its own IdentifyProblem and, for kkt, its own KKT NLP, built once and re-started
/// for every run. The KKT NLP's compiled blocks do not depend on the start; only its initial
/// point does, which Restart() sets exactly as IdentifyProblem::BuildKkt would (weights, the
/// lower-level solution and multipliers, and for the path distance the cumulative chord
/// lengths). So a run is a function of its start alone, as the sweep requires.
class IdentifySweepWorker : public solvers::SweepWorker {
 public:
  IdentifySweepWorker(const pipeline::IdentifyInput& input, solvers::IpoptSolverOptions options)
      : input_(input), options_(std::move(options)) {
    options_.progress = nullptr;
    problem_ = pipeline::MakeIdentifyProblem(input);
    if (input.identify.method == "kkt") {
      core::BlockNlp& llp = problem_->reaching().transcription().nlp();
      std::vector<double> x0(llp.num_variables());
      llp.InitialGuess(x0.data());
      kkt_ = problem_->BuildKkt(x0, std::vector<double>(llp.num_constraints(), 0.0));
    }
  }

  const core::BlockNlp* kkt() const { return kkt_.get(); }
  core::BlockNlp& llp() { return problem_->reaching().transcription().nlp(); }

  solvers::SweepRun Run(int index, const std::vector<double>& start) override {
    solvers::SweepRun run;
    run.index = index;
    formulation::ReachingProblem& reaching = problem_->reaching();
    reaching.SetWeights(start);
    std::vector<double> x;
    if (kkt_) {
      const auto result = solvers::SolveBilevelKkt(
          llp(),
          [&](const std::vector<double>& lx, const std::vector<double>& ll) {
            Restart(start, lx, ll);
            return std::static_pointer_cast<core::Nlp>(kkt_);
          },
          options_, options_);
      run.status = result.upper.status;
      run.message = result.upper.message;
      run.success = result.upper.solved();
      run.iterations = result.upper.iterations;
      run.objective = result.upper.objective;
      if (!result.upper.x.empty()) {
        run.final_weights = problem_->Weights(result.upper.x);
        x = problem_->LlpSolution(result.upper.x);
      }
    } else {
      solvers::NestedOptions nopts;
      nopts.use_gradient = input_.identify.method == "nested-gradient";
      nopts.algorithm = input_.identify.nlopt_algorithm;
      nopts.max_evaluations = input_.identify.max_evaluations;
      nopts.max_time_s = input_.identify.max_time > 0 ? input_.identify.max_time : 0.0;
      nopts.inner = options_;
      const solvers::NestedResult res = solvers::SolveNested(
          llp(),
          [&](const std::vector<double>& xv, std::vector<double>* g) {
            return problem_->Distance(xv, g);
          },
          start, nopts);
      run.status = res.status;
      run.message = res.message;
      run.success = res.status == "solved" && res.inner_failures == 0;
      run.iterations = res.evaluations;
      run.objective = res.objective;
      run.final_weights = res.weights;
      x = res.inner.x;
    }
    run.rmsd_mm = x.empty() ? std::nan("") : problem_->RmsdMm(reaching.Extract(x.data()));
    return run;
  }

 private:
  /// The KKT NLP's initial point for a start (IdentifyProblem::BuildKkt's, without rebuilding).
  void Restart(const std::vector<double>& w, const std::vector<double>& x,
               const std::vector<double>& lambda) {
    const core::KktLayout& l = problem_->layout();
    auto& x0 = kkt_->x0();
    std::copy(w.begin(), w.end(), x0.begin() + l.weight_offset());
    std::copy(x.begin(), x.end(), x0.begin() + l.x_offset());
    std::copy(lambda.begin(), lambda.end(), x0.begin() + l.lambda_offset());
    if (problem_->spec().distance != formulation::Distance::kPath) return;
    constexpr double kChordSmoothing = 1e-6;  // m, formulation/identify_problem.h
    const formulation::Motion m = problem_->reaching().Extract(x.data());
    const int n = problem_->reaching().transcription().intervals();
    const std::vector<std::string> names = {"hand", "elbow"};
    const int points = problem_->spec().use_elbow ? 2 : 1;
    for (int p = 0; p < points; ++p) {
      const auto& path = m.points.at(names[p]);
      double s = 0.0;
      for (int k = 0; k <= n; ++k) {
        if (k > 0) {
          double d2 = 0.0;
          for (int a = 0; a < 3; ++a) d2 += std::pow(path[k][a] - path[k - 1][a], 2);
          s += std::sqrt(d2 + kChordSmoothing * kChordSmoothing);
        }
        x0[l.extra_offset() + p * (n + 1) + k] = s;
      }
    }
  }

  const pipeline::IdentifyInput& input_;
  solvers::IpoptSolverOptions options_;
  std::unique_ptr<formulation::IdentifyProblem> problem_;
  std::shared_ptr<core::BlockNlp> kkt_;
};

std::string Duration(double s) {
  char buf[32];
  if (!std::isfinite(s)) return "?";
  if (s < 120) std::snprintf(buf, sizeof buf, "%.1f s", s);
  else std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s) / 60,
                     static_cast<int>(s) % 60);
  return buf;
}

nlohmann::json Stats(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  double sum = 0.0;
  for (double x : v) sum += x;
  const std::size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {{"mean", sum / n}, {"median", median}, {"min", v.front()}, {"max", v.back()}};
}

/// A file's content fingerprint for the journal's identity, read in chunks ("" when it cannot be
/// read: then it is not compared by content — the loaders have read it, so this is rare).
std::string ContentHash(const std::string& path) { return core::Fnv1a64HexOfFile(path); }

/// What determines the runs besides their starts (solvers::SweepOptions::identity): the content
/// of every file the problem reads, and the options that change a run's result. Not --jobs,
/// --quiet or --stop-after, which do not.
std::string SweepIdentity(const pipeline::IdentifyInput& input, const SweepCommandOptions& opts) {
  nlohmann::json id;
  id["problem_file"] = ContentHash(input.spec.file);
  id["model_file"] = ContentHash(input.spec.model_path);
  if (input.spec.source) id["recording_file"] = ContentHash(input.spec.source->file);
  id["inits"] = opts.inits;
  id["init"] = solvers::SweepInitName(solvers::ParseSweepInit(opts.init));
  id["seed"] = opts.seed;
  id["method"] = input.identify.method;
  id["max_iter"] = input.spec.solver.max_iter;
  id["max_wall_time"] = input.spec.solver.max_wall_time;
  id["max_evaluations"] = input.identify.max_evaluations;
  id["max_time"] = input.identify.max_time;
  return id.dump();
}

nlohmann::json TermMap(const std::vector<std::string>& names, const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < names.size() && i < v.size(); ++i) j[names[i]] = v[i];
  return j;
}

/// weights.svg: final against initial weight, one panel per term; solved runs blue, the others
/// red; the diagonal (final = initial) dashed.
std::string WeightsSvg(const std::vector<solvers::SweepRun>& runs,
                       const std::vector<std::string>& names, const std::string& title) {
  report::SvgFigure fig(std::min<int>(3, std::max<std::size_t>(1, names.size())), 360, 320);
  fig.set_title(title);
  for (std::size_t j = 0; j < names.size(); ++j) {
    report::LinePlot plot(names[j], "initial weight", "final weight");
    report::PlotSeries diag{"final = initial", {0.0, 1.0}, {0.0, 1.0}, "#999999", true, false};
    plot.AddSeries(diag);
    for (const solvers::SweepRun& r : runs) {
      if (r.final_weights.size() <= j || r.initial_weights.size() <= j) continue;
      report::PlotSeries p{"", {r.initial_weights[j]}, {r.final_weights[j]},
                   r.success ? "#1f77b4" : "#d62728", false, true};
      plot.AddSeries(p);
    }
    fig.Add(plot);
  }
  return fig.Render();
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
  solvers::SweepInit init;
  std::vector<std::vector<double>> starts;
  try {
    init = solvers::ParseSweepInit(opts.init);
    input = pipeline::LoadIdentifyInput(opts.file);
    ApplySolveLimits(opts.limits, &input.spec);
    ApplySolveLimits(opts.limits, &input.identify);
    // --inits sizes the starts and one result record (~1 KiB) per run: checked before any
    // allocation (core/work_budget.h).
    const std::string excess = core::MemoryExcess(
        core::NestedVectorBytes(opts.inits, input.spec.costs.size()) + 1024.0 * opts.inits,
        "--inits " + std::to_string(opts.inits) + " (the runs' starts and results)",
        "give fewer --inits");
    if (!excess.empty()) throw std::invalid_argument(excess);
    starts = solvers::SweepStarts(init, static_cast<int>(input.spec.costs.size()), opts.inits,
                                  opts.seed);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const problems::DataError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "invoc sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  const fs::path out = OutputPath(opts.out, opts.file);
  if (opts.resume && opts.overwrite) {
    std::cerr << "invoc sweep: --resume and --overwrite contradict each other\n";
    return kExitBadInput;
  }
  // Only the writer locks: under mpirun every rank runs this, and rank 0 writes.
  std::unique_ptr<OutputFolder> folder;
  if (solvers::SweepMpiRank() == 0) {
    folder = OpenOutputFolder("sweep", out, InputFilesOf(input.spec),
                              {"results.jsonl", "result.json", "weights.svg"});
    if (!folder) return kExitBadInput;
  }
  const solvers::IpoptSolverOptions solver_options = dsl::MakeSolverOptions(input.spec);
  const std::vector<std::string> names = [&] {
    std::vector<std::string> v;
    for (const auto& c : input.spec.costs) v.push_back(c.name);
    return v;
  }();

  // Workers; the first one's set-up time and NLP size go into result.json.
  std::mutex info_mutex;
  double setup_s = -1.0;
  nlohmann::json nlp_json;
  auto factory = [&](int w) -> std::unique_ptr<solvers::SweepWorker> {
    const Clock::time_point t0 = Clock::now();
    auto worker = std::make_unique<IdentifySweepWorker>(input, solver_options);
    std::lock_guard<std::mutex> lock(info_mutex);
    if (setup_s < 0.0 || w == 0) {
      setup_s = std::chrono::duration<double>(Clock::now() - t0).count();
      const core::Nlp& nlp = worker->kkt() ? static_cast<const core::Nlp&>(*worker->kkt())
                                           : static_cast<const core::Nlp&>(worker->llp());
      nlp_json = {{"variables", nlp.num_variables()},
                  {"constraints", nlp.num_constraints()},
                  {"jacobian_nnz", static_cast<long>(nlp.JacobianPattern().nnz())},
                  {"hessian_nnz", static_cast<long>(nlp.HessianPattern().nnz())}};
    }
    return worker;
  };

  solvers::SweepOptions sopts;
  sopts.jobs = opts.jobs > 0 ? opts.jobs
                             : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  sopts.results_path = (out / "results.jsonl").string();
  sopts.resume = opts.resume;
  sopts.overwrite = opts.overwrite;
  sopts.identity = SweepIdentity(input, opts);
  sopts.stop_after = opts.stop_after;
  sopts.note = [](const std::string& note) {
    std::fprintf(stderr, "invoc sweep: %s\n", note.c_str());
  };
  const bool tty = isatty(fileno(stderr));
  if (!opts.quiet) {
    sopts.progress = [tty](const solvers::SweepProgress& p) {
      std::fprintf(stderr, "%ssweep: %d/%d done", tty ? "\r\033[K" : "", p.done, p.total);
      if (p.resumed > 0) std::fprintf(stderr, " (%d resumed)", p.resumed);
      std::fprintf(stderr, ", %d running, %d failed, %s elapsed, %s left%s", p.running, p.failed,
                   Duration(p.elapsed_s).c_str(),
                   p.done == p.total ? "0 s" : Duration(p.remaining_s).c_str(), tty ? "" : "\n");
      std::fflush(stderr);
    };
  }
  if (!opts.quiet && !mpi)
    std::printf("invoc sweep %s: model %s, %d intervals, method %s, %zu runs (%s, seed %llu) on "
                "%d worker process%s\n",
                opts.file.c_str(), input.model.name.c_str(), input.problem.llp.intervals,
                input.identify.method.c_str(), starts.size(), solvers::SweepInitName(init),
                static_cast<unsigned long long>(opts.seed), sopts.jobs,
                sopts.jobs == 1 ? "" : "es");

  solvers::SweepOutcome outcome;
  try {
    outcome = mpi ? solvers::RunSweepMpi(starts, factory, sopts)
                  : solvers::RunSweep(starts, factory, sopts);
  } catch (const dsl::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "invoc sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!outcome.root) return kExitSuccess;  // MPI ranks ≠ 0 write nothing
  // Under MPI, rank 0 only hands out runs and builds no problem: build one worker here (set-up
  // only, no solve) so that result.json has the NLP's sizes and a set-up time in every mode.
  if (nlp_json.is_null()) {
    try {
      factory(0);
    } catch (const std::exception& e) {
      std::cerr << "invoc sweep: the NLP's sizes are not in result.json: " << e.what() << "\n";
    }
  }
  if (!opts.quiet && tty) std::fprintf(stderr, "\n");

  // Summary.
  const auto solutions = solvers::ClusterSweepSolutions(outcome.runs, opts.cluster_tolerance);
  int succeeded = 0;
  long iterations = 0;
  int crashed = 0;
  std::vector<double> seconds, seconds_ok;
  for (const auto& r : outcome.runs) {
    succeeded += r.success;
    iterations += r.iterations;
    // A crashed run's time is how long it ran until it died, not a time per run.
    if (r.status == solvers::status::kWorkerCrashed) {
      ++crashed;
      continue;
    }
    seconds.push_back(r.seconds);
    if (r.success) seconds_ok.push_back(r.seconds);
  }
  const int total = static_cast<int>(starts.size());
  const int done = static_cast<int>(outcome.runs.size());
  nlohmann::json result;
  result["status"] = done == total && succeeded == done ? "solved"
                     : succeeded > 0                    ? "partially_solved"
                                                        : "failed";
  const int signal = outcome.interrupt_signal;
  result["message"] = std::to_string(succeeded) + " of " + std::to_string(done) +
                      " runs solved, " + std::to_string(solutions.size()) +
                      " distinct solution" + (solutions.size() == 1 ? "" : "s") +
                      (signal != 0 ? "; interrupted by " + solvers::InterruptName(signal) : "") +
                      (done < total ? "; the sweep is incomplete (--resume continues it)" : "");
  if (!solutions.empty()) {
    result["objective"] = solutions.front().objective;
    result["weights"] = TermMap(names, solutions.front().weights);
    result["rmsd_mm"] = solutions.front().rmsd_mm;
  } else {
    result["objective"] = nullptr;
    result["weights"] = nlohmann::json::object();
  }
  result["iterations"] = iterations;
  double solver_s = 0.0;
  for (const auto& r : outcome.runs)
    if (r.status != solvers::status::kWorkerCrashed) solver_s += r.seconds;
  result["timing"] = {{"total_s", std::chrono::duration<double>(Clock::now() - t_begin).count()},
                      {"setup_s", std::max(0.0, setup_s)},
                      {"solver_s", solver_s},
                      {"wall_s", outcome.wall_s},
                      {"per_run_s", Stats(seconds)},
                      {"per_solved_run_s", Stats(seconds_ok)}};
  result["nlp"] = nlp_json;
  result["command"] = "sweep";
  result["file"] = opts.file;
  result["method"] = input.identify.method;
  result["distance"] = input.identify.distance;
  result["terms"] = names;
  result["init"] = solvers::SweepInitName(init);
  result["seed"] = opts.seed;
  result["runs"] = total;
  result["runs_done"] = done;
  result["complete"] = done == total;
  result["resumed"] = outcome.resumed;
  result["succeeded"] = succeeded;
  result["failed"] = done - succeeded;
  result["crashed"] = crashed;
  result["interrupted"] = signal != 0;
  result["success_rate"] = done > 0 ? static_cast<double>(succeeded) / done : 0.0;
  result["parallel"] = {{"mode", mpi ? "mpi" : "threads"}, {"workers", outcome.workers}};
  result["cluster_tolerance"] = opts.cluster_tolerance;
  nlohmann::json jsol = nlohmann::json::array();
  for (const auto& s : solutions)
    jsol.push_back({{"weights", TermMap(names, s.weights)},
                    {"spread", TermMap(names, s.spread)},
                    {"objective", s.objective},
                    {"rmsd_mm", s.rmsd_mm},
                    {"count", s.runs.size()},
                    {"runs", s.runs}});
  result["solutions"] = jsol;
  const std::string label = fs::path(opts.file).filename().string();
  try {
    std::vector<std::pair<std::string, std::string>> files = {
        {"weights.svg", WeightsSvg(outcome.runs, names,
                                   label + ": final against initial weights (" +
                                       std::to_string(succeeded) + "/" + std::to_string(done) +
                                       " solved; red: not solved)")}};
    report::WriteResultSet(out, std::move(files), result);
  } catch (const std::exception& e) {
    std::cerr << "invoc sweep: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opts.quiet) {
    std::printf("%s\n", result["message"].get<std::string>().c_str());
    for (std::size_t k = 0; k < solutions.size(); ++k) {
      const auto& s = solutions[k];
      std::printf("solution %zu (%zu runs): D = %.6g mm², RMSD %.4g mm, weights", k + 1,
                  s.runs.size(), s.objective, s.rmsd_mm);
      for (std::size_t j = 0; j < names.size(); ++j)
        std::printf(" %s %.6f±%.1e", names[j].c_str(), s.weights[j], s.spread[j]);
      std::printf("\n");
    }
    const auto per = Stats(seconds);
    if (!per.is_null())
      std::printf("time per run: median %.4f s (%.4f–%.4f), wall %.3f s on %d %s\n",
                  per["median"].get<double>(), per["min"].get<double>(),
                  per["max"].get<double>(), outcome.wall_s, outcome.workers,
                  mpi ? "worker ranks" : "processes");
    std::printf("wrote %s/{results.jsonl, result.json, weights.svg}\n", out.string().c_str());
  }
  if (signal != 0) {
    std::fprintf(stderr,
                 "invoc sweep: interrupted by %s: %d of %d runs finished and saved in %s; "
                 "continue with the same command and --resume\n",
                 solvers::InterruptName(signal).c_str(), done, total,
                 (out / "results.jsonl").string().c_str());
    return 128 + signal;
  }
  return succeeded == done ? kExitSuccess : kExitNotConverged;
}

}  // namespace

void RegisterSweepCommand(CommandRegistry& registry) {
  SweepCommandOptions& opts = registry.Options<SweepCommandOptions>();
  CLI::App* cmd = registry.Add(
      "sweep",
      "identification from many initial weight vectors, in parallel (threads; MPI under mpirun)",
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
      "files; the results equal the threaded run's. A run whose worker process dies is recorded "
      "with status worker_crashed and the sweep goes on (--resume runs it again). Ctrl-C writes the "
      "summary of the finished runs. Exit status: 0 all runs solved, 1 some did not converge or "
      "crashed (files written), 2 bad input, an unwritable or busy DIR, or another sweep's "
      "journal, 130/143 interrupted by SIGINT/SIGTERM (--resume continues).");
}

}  // namespace invoc::app
