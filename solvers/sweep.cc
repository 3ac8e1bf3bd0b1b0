#include "solvers/sweep.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <dlfcn.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "solvers/solve_status.h"
#include "solvers/sweep_ledger.h"

namespace invoc::solvers {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

/// splitmix64's finaliser: a bijective mix of 64 bits.
std::uint64_t Mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Uniform in [0, 1), a pure function of (seed, run, component).
double Uniform(std::uint64_t seed, int run, int component) {
  const std::uint64_t z = Mix(Mix(seed) ^ Mix(0x5157u + static_cast<std::uint64_t>(run)) ^
                              (static_cast<std::uint64_t>(component) << 40));
  return static_cast<double>(Mix(z) >> 11) * 0x1.0p-53;
}

double Binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

/// All k ∈ ℕⁿ with Σk = r, lexicographically descending in k₀, k₁, …
void Compositions(int n, int r, std::vector<int>* k, int at, std::vector<std::vector<int>>* out) {
  if (at == n - 1) {
    (*k)[at] = r;
    out->push_back(*k);
    return;
  }
  for (int v = r; v >= 0; --v) {
    (*k)[at] = v;
    Compositions(n, r - v, k, at + 1, out);
  }
}

double Json(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() || !it->is_number() ? std::nan("") : it->get<double>();
}

}  // namespace

SweepInit ParseSweepInit(const std::string& name) {
  if (name == "vertices") return SweepInit::kVertices;
  if (name == "centre" || name == "center") return SweepInit::kCentre;
  if (name == "random") return SweepInit::kRandom;
  if (name == "grid") return SweepInit::kGrid;
  throw std::invalid_argument("unknown initialisation '" + name +
                              "' (vertices, centre, random, grid)");
}

const char* SweepInitName(SweepInit init) {
  switch (init) {
    case SweepInit::kVertices: return "vertices";
    case SweepInit::kCentre: return "centre";
    case SweepInit::kRandom: return "random";
    case SweepInit::kGrid: return "grid";
  }
  return "?";
}

std::vector<std::vector<double>> SweepStarts(SweepInit init, int n, int count,
                                             std::uint64_t seed) {
  if (n < 1) throw std::invalid_argument("SweepStarts: no weights");
  if (count < 1) throw std::invalid_argument("SweepStarts: the number of runs must be ≥ 1");
  std::vector<std::vector<double>> starts;
  switch (init) {
    case SweepInit::kVertices:
      for (int i = 0; i < count; ++i) {
        std::vector<double> w(n, 0.0);
        w[i % n] = 1.0;
        starts.push_back(w);
      }
      break;
    case SweepInit::kCentre:
      starts.assign(count, std::vector<double>(n, 1.0 / n));
      break;
    case SweepInit::kRandom:
      for (int i = 0; i < count; ++i) {
        std::vector<double> w(n);
        double sum = 0.0;
        for (int j = 0; j < n; ++j) sum += w[j] = -std::log1p(-Uniform(seed, i, j));
        for (double& v : w) v /= sum;
        starts.push_back(w);
      }
      break;
    case SweepInit::kGrid: {
      int r = 1;
      while (Binomial(r + 1 + n - 1, n - 1) <= count) ++r;
      std::vector<std::vector<int>> ks;
      std::vector<int> k(n);
      Compositions(n, r, &k, 0, &ks);
      for (const auto& c : ks) {
        std::vector<double> w(n);
        for (int j = 0; j < n; ++j) w[j] = static_cast<double>(c[j]) / r;
        starts.push_back(w);
      }
      break;
    }
  }
  return starts;
}

std::string SweepRunJson(const SweepRun& r) {
  nlohmann::json j;
  j["run"] = r.index;
  j["status"] = r.status;
  j["success"] = r.success;
  j["initial_weights"] = r.initial_weights;
  j["final_weights"] = r.final_weights;
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  j["objective"] = num(r.objective);
  j["rmsd_mm"] = num(r.rmsd_mm);
  j["iterations"] = r.iterations;
  j["seconds"] = r.seconds;
  j["worker"] = r.worker;
  j["message"] = r.message;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool ParseSweepRunJson(const std::string& line, SweepRun* r) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
    if (!j.is_object() || !j.contains("run") || !j.contains("initial_weights") ||
        !j.contains("status"))
      return false;
    SweepRun out;
    out.index = j.at("run").get<int>();
    out.status = j.at("status").get<std::string>();
    out.success = j.value("success", false);
    out.initial_weights = j.at("initial_weights").get<std::vector<double>>();
    if (j.contains("final_weights") && j["final_weights"].is_array())
      out.final_weights = j["final_weights"].get<std::vector<double>>();
    out.objective = Json(j, "objective");
    out.rmsd_mm = Json(j, "rmsd_mm");
    out.iterations = j.value("iterations", 0);
    out.seconds = j.value("seconds", 0.0);
    out.worker = j.value("worker", -1);
    out.message = j.value("message", std::string());
    *r = std::move(out);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<SweepRun> ReadSweepResults(const std::string& path) {
  std::vector<SweepRun> runs;
  std::ifstream in(path);
  if (!in) return runs;
  std::string line;
  std::vector<bool> seen;
  while (std::getline(in, line)) {
    // A line without its newline is torn only if the file ends there; getline cannot tell, but
    // a torn line does not parse as a complete JSON object.
    SweepRun r;
    if (!ParseSweepRunJson(line, &r) || r.index < 0) continue;
    if (static_cast<std::size_t>(r.index) >= seen.size()) seen.resize(r.index + 1, false);
    if (seen[r.index]) continue;
    seen[r.index] = true;
    runs.push_back(std::move(r));
  }
  std::sort(runs.begin(), runs.end(),
            [](const SweepRun& a, const SweepRun& b) { return a.index < b.index; });
  return runs;
}

namespace internal {

SweepLedger::SweepLedger(const std::vector<std::vector<double>>& starts,
                         const SweepOptions& options, int parallel)
    : options_(options),
      total_(static_cast<int>(starts.size())),
      parallel_(std::max(1, parallel)),
      begin_(Clock::now()) {
  if (options.resume && !options.results_path.empty()) {
    for (SweepRun& r : ReadSweepResults(options.results_path)) {
      if (r.index >= total_)
        throw std::runtime_error(options.results_path + ": run " + std::to_string(r.index) +
                                 " is outside this sweep of " + std::to_string(total_) +
                                 " runs (another sweep's results?)");
      const auto& w = starts[r.index];
      bool same = r.initial_weights.size() == w.size();
      for (std::size_t j = 0; same && j < w.size(); ++j)
        same = std::abs(r.initial_weights[j] - w[j]) <= 1e-12;
      if (!same)
        throw std::runtime_error(options.results_path + ": run " + std::to_string(r.index) +
                                 " started from other weights than this sweep's (another "
                                 "sweep's results, or another --seed or --init?)");
      if (!r.success) ++failed_;
      runs_[r.index] = std::move(r);
    }
    resumed_ = static_cast<int>(runs_.size());
  }
  if (!options.results_path.empty()) {
    // Rewrite the kept lines (drops a torn tail and duplicates), then append.
    const std::string tmp = options.results_path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    for (const auto& [i, r] : runs_) std::fprintf(f, "%s\n", SweepRunJson(r).c_str());
    if (std::fclose(f) != 0 || std::rename(tmp.c_str(), options.results_path.c_str()) != 0)
      throw std::runtime_error("cannot write " + options.results_path);
    file_ = std::fopen(options.results_path.c_str(), "a");
    if (!file_) throw std::runtime_error("cannot append to " + options.results_path);
  }
  for (int i = 0; i < total_; ++i)
    if (!runs_.count(i)) pending_.push_back(i);
  if (options.stop_after >= 0 && options.stop_after < static_cast<int>(pending_.size())) {
    pending_.resize(options.stop_after);
    stopped_ = true;
  }
}

SweepLedger::~SweepLedger() {
  if (file_) std::fclose(file_);
}

void SweepLedger::Started() { ++running_; }

void SweepLedger::Finished(const SweepRun& run) {
  if (file_) {
    const std::string line = SweepRunJson(run) + "\n";
    // One fwrite of the whole line, then a flush: a reader (or a resume after a kill) sees the
    // line complete or not at all, except for a kill inside the write, which resume drops.
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fflush(file_);
  }
  --running_;
  ++completed_;
  run_seconds_ += run.seconds;
  if (!run.success) ++failed_;
  runs_[run.index] = run;
  Report();
}

void SweepLedger::Report() {
  if (!options_.progress) return;
  SweepProgress p;
  p.total = total_;
  p.done = static_cast<int>(runs_.size());
  p.resumed = resumed_;
  p.running = running_;
  p.failed = failed_;
  p.elapsed_s = Seconds(begin_);
  const int left = total_ - p.done;
  p.remaining_s =
      completed_ > 0 ? run_seconds_ / completed_ * left / std::min(parallel_, std::max(left, 1))
                     : std::nan("");
  options_.progress(p);
}

SweepOutcome SweepLedger::Outcome(int workers) const {
  SweepOutcome o;
  for (const auto& [i, r] : runs_) o.runs.push_back(r);
  o.resumed = resumed_;
  o.completed = completed_;
  o.stopped = stopped_;
  o.workers = workers;
  o.wall_s = Seconds(begin_);
  return o;
}

}  // namespace internal

namespace {

/// Runs one start on a worker, exceptions recorded as status "error".
SweepRun RunOne(SweepWorker& worker, int index, const std::vector<double>& start, int who) {
  const Clock::time_point t0 = Clock::now();
  SweepRun run;
  try {
    run = worker.Run(index, start);
  } catch (const std::exception& e) {
    run = SweepRun{};
    run.status = status::kInternalError;
    run.message = e.what();
  }
  run.index = index;
  run.initial_weights = start;
  run.worker = who;
  run.seconds = Seconds(t0);
  return run;
}

bool WriteAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t k = ::write(fd, s.data() + done, s.size() - done);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    done += static_cast<std::size_t>(k);
  }
  return true;
}

/// A child: reads run indices (one per line) and answers each with its results line.
[[noreturn]] void ChildMain(SweepWorker& worker, const std::vector<std::vector<double>>& starts,
                            int who, int in, int out) {
  std::string buf;
  char chunk[256];
  for (;;) {
    const auto nl = buf.find('\n');
    if (nl == std::string::npos) {
      const ssize_t k = ::read(in, chunk, sizeof chunk);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) ::_exit(0);  // the parent is gone
      buf.append(chunk, static_cast<std::size_t>(k));
      continue;
    }
    const int index = std::atoi(buf.substr(0, nl).c_str());
    buf.erase(0, nl + 1);
    if (index < 0 || index >= static_cast<int>(starts.size())) ::_exit(0);
    const SweepRun run = RunOne(worker, index, starts[index], who);
    if (!WriteAll(out, SweepRunJson(run) + "\n")) ::_exit(1);
  }
}

void RunInProcesses(const std::vector<std::vector<double>>& starts, SweepWorker& worker,
                    internal::SweepLedger& ledger, int jobs) {
  const std::vector<int>& pending = ledger.pending();
  struct Child {
    pid_t pid = -1;
    int to = -1, from = -1;
    std::string buf;
    int running = -1;  // run index in progress, or −1
    bool open = true;
  };
  std::vector<Child> children(jobs);
  // Forks child t (also to replace one that died: the parent still holds the set-up worker).
  auto spawn = [&](int t) {
    std::fflush(stdout);
    std::fflush(stderr);
    int down[2], up[2];
    if (::pipe(down) != 0) throw std::runtime_error("sweep: pipe failed");
    if (::pipe(up) != 0) {
      ::close(down[0]), ::close(down[1]);
      throw std::runtime_error("sweep: pipe failed");
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
      throw std::runtime_error("sweep: fork failed");
    }
    if (pid == 0) {
      ::signal(SIGINT, SIG_DFL);
      ::close(down[1]);
      ::close(up[0]);
      for (int u = 0; u < jobs; ++u) {  // the other children's pipes are not this child's
        if (u == t) continue;
        if (children[u].to >= 0) ::close(children[u].to);
        if (children[u].open && children[u].from >= 0) ::close(children[u].from);
      }
      ChildMain(worker, starts, t, down[0], up[1]);
    }
    ::close(down[0]);
    ::close(up[1]);
    children[t] = Child{};
    children[t].pid = pid;
    children[t].to = down[1];
    children[t].from = up[0];
  };
  // A child that dies leaves a pipe without a reader: writing to it must fail with EPIPE (then
  // the run is recorded as crashed), not kill this process with SIGPIPE.
  struct sigaction ignore {}, previous {};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  for (int t = 0; t < jobs; ++t) {
    children[t].open = false;  // not yet forked: no pipes of its to close in the others
    spawn(t);
  }
  std::size_t next = 0;
  auto hand_out = [&](Child& c) {
    if (next < pending.size()) {
      c.running = pending[next++];
      ledger.Started();
      ledger.Report();
      if (WriteAll(c.to, std::to_string(c.running) + "\n")) return;
    }
    WriteAll(c.to, "-1\n");
    ::close(c.to);
    c.to = -1;
  };
  for (Child& c : children) hand_out(c);
  std::exception_ptr failure;
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<Child*> who;
    for (Child& c : children)
      if (c.open) {
        fds.push_back({c.from, POLLIN, 0});
        who.push_back(&c);
      }
    if (fds.empty()) break;
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("sweep: poll failed");
    }
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child& c = *who[k];
      char chunk[4096];
      const ssize_t got = ::read(c.from, chunk, sizeof chunk);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {  // the child has exited
        c.open = false;
        ::close(c.from);
        if (c.to >= 0) ::close(c.to);
        c.to = -1;
        int wstatus = 0;
        ::waitpid(c.pid, &wstatus, 0);
        c.pid = -1;
        if (c.running >= 0) {  // it died inside a run: record that run as failed
          SweepRun run;
          run.index = c.running;
          run.initial_weights = starts[c.running];
          run.status = status::kWorkerCrashed;
          run.message = WIFSIGNALED(wstatus)
                            ? "the worker process died (signal " +
                                  std::to_string(WTERMSIG(wstatus)) + ", " +
                                  strsignal(WTERMSIG(wstatus)) + ") during this run"
                            : "the worker process exited (status " +
                                  std::to_string(WEXITSTATUS(wstatus)) + ") during this run";
          run.worker = static_cast<int>(&c - children.data());
          c.running = -1;
          try {
            ledger.Finished(run);
          } catch (...) {
            if (!failure) failure = std::current_exception();
            next = pending.size();
          }
          // The other runs go on: a new child takes this one's place while runs are left.
          if (next < pending.size()) {
            const int t = static_cast<int>(&c - children.data());
            try {
              spawn(t);
              hand_out(children[t]);
            } catch (...) {
              if (!failure) failure = std::current_exception();
              next = pending.size();
            }
          }
        }
        continue;
      }
      c.buf.append(chunk, static_cast<std::size_t>(got));
      for (auto nl = c.buf.find('\n'); nl != std::string::npos; nl = c.buf.find('\n')) {
        SweepRun run;
        const bool ok = ParseSweepRunJson(c.buf.substr(0, nl), &run);
        c.buf.erase(0, nl + 1);
        if (!ok) continue;
        c.running = -1;
        try {
          ledger.Finished(run);
        } catch (...) {
          if (!failure) failure = std::current_exception();
          next = pending.size();
        }
        hand_out(c);
      }
    }
  }
  for (Child& c : children)
    if (c.pid > 0) ::waitpid(c.pid, nullptr, 0);
  ::sigaction(SIGPIPE, &previous, nullptr);
  if (failure) std::rethrow_exception(failure);
}

void RunInThreads(const std::vector<std::vector<double>>& starts,
                  const SweepWorkerFactory& factory, internal::SweepLedger& ledger, int jobs) {
  const std::vector<int>& pending = ledger.pending();
  std::mutex mutex;          // the ledger, the results file, the progress callback
  std::mutex factory_mutex;  // workers are made one at a time
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto thread_main = [&](int t) {
    std::unique_ptr<SweepWorker> worker;
    try {
      std::lock_guard<std::mutex> lock(factory_mutex);
      worker = factory(t);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next = pending.size();  // nobody takes further runs
      return;
    }
    for (;;) {
      const std::size_t k = next++;
      if (k >= pending.size()) break;
      const int index = pending[k];
      {
        std::lock_guard<std::mutex> lock(mutex);
        ledger.Started();
        ledger.Report();
      }
      const SweepRun run = RunOne(*worker, index, starts[index], t);
      std::lock_guard<std::mutex> lock(mutex);
      try {
        ledger.Finished(run);
      } catch (...) {
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < jobs; ++t) threads.emplace_back(thread_main, t);
  for (std::thread& th : threads) th.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

SweepOutcome RunSweep(const std::vector<std::vector<double>>& starts,
                      const SweepWorkerFactory& factory, const SweepOptions& options) {
  internal::SweepLedger ledger(starts, options, options.jobs);
  const int jobs = std::max(
      1, std::min(options.jobs, static_cast<int>(std::max<std::size_t>(ledger.pending().size(), 1))));
  ledger.Report();
  if (ledger.pending().empty()) return ledger.Outcome(jobs);
  if (jobs > 1 && options.parallelism == SweepParallelism::kThreads) {
    RunInThreads(starts, factory, ledger, jobs);
    return ledger.Outcome(jobs);
  }
  const std::unique_ptr<SweepWorker> worker = factory(0);
  if (jobs > 1) {
    RunInProcesses(starts, *worker, ledger, jobs);
  } else {
    for (int index : ledger.pending()) {
      ledger.Started();
      ledger.Report();
      ledger.Finished(RunOne(*worker, index, starts[index], 0));
    }
  }
  return ledger.Outcome(jobs);
}

std::vector<SweepSolution> ClusterSweepSolutions(const std::vector<SweepRun>& runs,
                                                 double tolerance) {
  std::vector<const SweepRun*> ok;
  for (const SweepRun& r : runs)
    if (r.success && !r.final_weights.empty()) ok.push_back(&r);
  std::sort(ok.begin(), ok.end(), [](const SweepRun* a, const SweepRun* b) {
    const double fa = std::isfinite(a->objective) ? a->objective : HUGE_VAL;
    const double fb = std::isfinite(b->objective) ? b->objective : HUGE_VAL;
    return fa != fb ? fa < fb : a->index < b->index;
  });
  std::vector<std::vector<const SweepRun*>> members;
  for (const SweepRun* r : ok) {
    bool placed = false;
    for (auto& m : members) {
      const auto& w0 = m.front()->final_weights;
      double d = 0.0;
      for (std::size_t j = 0; j < w0.size() && j < r->final_weights.size(); ++j)
        d = std::max(d, std::abs(w0[j] - r->final_weights[j]));
      if (d <= tolerance) {
        m.push_back(r);
        placed = true;
        break;
      }
    }
    if (!placed) members.push_back({r});
  }
  std::vector<SweepSolution> out;
  for (const auto& m : members) {
    SweepSolution s;
    const std::size_t n = m.front()->final_weights.size();
    s.weights.assign(n, 0.0);
    s.spread.assign(n, 0.0);
    for (const SweepRun* r : m)
      for (std::size_t j = 0; j < n; ++j) s.weights[j] += r->final_weights[j] / m.size();
    for (const SweepRun* r : m) {
      for (std::size_t j = 0; j < n; ++j)
        s.spread[j] = std::max(s.spread[j], std::abs(r->final_weights[j] - s.weights[j]));
      s.runs.push_back(r->index);
    }
    std::sort(s.runs.begin(), s.runs.end());
    s.objective = m.front()->objective;
    s.rmsd_mm = m.front()->rmsd_mm;
    out.push_back(std::move(s));
  }
  return out;
}

bool SweepMpiLaunched() {
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    const char* v = std::getenv(var);
    if (v && std::atoi(v) > 1) return true;
  }
  return false;
}

#if defined(INVOC_SWEEP_MPI_PLUGIN_BUILD)
// The plugin itself (solvers/sweep_mpi.cc) defines SweepMpiBuilt and RunSweepMpi.
#elif defined(INVOC_SWEEP_MPI_PLUGIN)
bool SweepMpiBuilt() { return true; }

SweepOutcome RunSweepMpi(const std::vector<std::vector<double>>& starts,
                         const SweepWorkerFactory& factory, const SweepOptions& options) {
  // RTLD_DEEPBIND: the plugin and its libmpi resolve MPI_* among themselves before the global
  // scope, where Ipopt's MUMPS has put its stub MPI; RTLD_LOCAL keeps OpenMPI's symbols out of
  // MUMPS's way. Never closed: MPI cannot be initialised twice in a process anyway.
  void* plugin = dlopen(INVOC_SWEEP_MPI_PLUGIN, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
  if (!plugin)
    throw std::runtime_error(std::string("cannot load the MPI sweep plugin: ") + dlerror());
  using Entry = void (*)(const std::vector<std::vector<double>>*, const SweepWorkerFactory*,
                         const SweepOptions*, SweepOutcome*, std::string*);
  const auto entry = reinterpret_cast<Entry>(dlsym(plugin, "invoc_sweep_mpi_run"));
  if (!entry) throw std::runtime_error(std::string("MPI sweep plugin: ") + dlerror());
  SweepOutcome outcome;
  std::string error;
  entry(&starts, &factory, &options, &outcome, &error);
  if (!error.empty()) throw std::runtime_error(error);
  return outcome;
}
#else
bool SweepMpiBuilt() { return false; }

SweepOutcome RunSweepMpi(const std::vector<std::vector<double>>&, const SweepWorkerFactory&,
                         const SweepOptions&) {
  throw std::runtime_error("this invoc was built without MPI (INVOC_WITH_MPI, libopenmpi-dev)");
}
#endif

}  // namespace invoc::solvers
