#include "solvers/sweep.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include <dlfcn.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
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
  j["attempts"] = r.attempts;
  // A solver's message is a sentence; cut a runaway one so that a line stays far below the
  // journal's line limit (kMaxJournalLine).
  j["message"] = r.message.size() > 4096 ? r.message.substr(0, 4096) + "…" : r.message;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

namespace {

/// Weights: an array of finite numbers.
bool WeightArray(const nlohmann::json& j, std::vector<double>* out) {
  if (!j.is_array()) return false;
  out->clear();
  for (const auto& v : j) {
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
    out->push_back(v.get<double>());
  }
  return true;
}

}  // namespace

bool ParseSweepRunLine(const std::string& line, int runs, int weights, SweepRun* r,
                       std::string* error) {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return fail("not a JSON object (a damaged line?)");
  if (!j.is_object()) return fail("not a JSON object");
  for (const char* key : {"run", "status", "success", "initial_weights", "final_weights",
                          "iterations", "seconds"})
    if (!j.contains(key)) return fail(std::string("no '") + key + "'");
  SweepRun out;
  const auto& run = j["run"];
  if (!run.is_number_integer()) return fail("'run' is not an integer");
  const long long index = run.get<long long>();
  if (index < 0 || index > 2000000000LL || (runs >= 0 && index >= runs))
    return fail("run " + run.dump() + " is outside this sweep's runs 0…" +
                std::to_string(runs - 1));
  out.index = static_cast<int>(index);
  if (!j["status"].is_string()) return fail("'status' is not a string");
  out.status = j["status"].get<std::string>();
  if (!IsStatusWord(out.status)) return fail("'" + out.status + "' is not a status word");
  if (!j["success"].is_boolean()) return fail("'success' is not true or false");
  out.success = j["success"].get<bool>();
  if (!WeightArray(j["initial_weights"], &out.initial_weights))
    return fail("'initial_weights' is not a list of finite numbers");
  if (weights >= 0 && static_cast<int>(out.initial_weights.size()) != weights)
    return fail("'initial_weights' has " + std::to_string(out.initial_weights.size()) +
                " weights, this sweep " + std::to_string(weights));
  if (!WeightArray(j["final_weights"], &out.final_weights))
    return fail("'final_weights' is not a list of finite numbers");
  if (weights >= 0 && !out.final_weights.empty() &&
      static_cast<int>(out.final_weights.size()) != weights)
    return fail("'final_weights' has " + std::to_string(out.final_weights.size()) +
                " weights, this sweep " + std::to_string(weights));
  for (const char* key : {"objective", "rmsd_mm"}) {
    const auto it = j.find(key);
    if (it != j.end() && !it->is_null() && !it->is_number())
      return fail(std::string("'") + key + "' is not a number or null");
  }
  out.objective = Json(j, "objective");
  out.rmsd_mm = Json(j, "rmsd_mm");
  const auto& iterations = j["iterations"];
  if (!iterations.is_number_integer() || iterations.get<long long>() < 0 ||
      iterations.get<long long>() > 2000000000LL)
    return fail("'iterations' is not a count");
  out.iterations = iterations.get<int>();
  const auto& seconds = j["seconds"];
  if (!seconds.is_number() || !(seconds.get<double>() >= 0.0) ||
      !std::isfinite(seconds.get<double>()))
    return fail("'seconds' is not a duration");
  out.seconds = seconds.get<double>();
  if (j.contains("worker")) {
    if (!j["worker"].is_number_integer() || std::abs(j["worker"].get<long long>()) > 1000000000LL)
      return fail("'worker' is not an integer");
    out.worker = j["worker"].get<int>();
  }
  if (j.contains("attempts")) {
    if (!j["attempts"].is_number_integer() || j["attempts"].get<long long>() < 1 ||
        j["attempts"].get<long long>() > 1000)
      return fail("'attempts' is not a count of 1…1000");
    out.attempts = j["attempts"].get<int>();
  }
  if (j.contains("message")) {
    if (!j["message"].is_string()) return fail("'message' is not a string");
    out.message = j["message"].get<std::string>();
  }
  *r = std::move(out);
  return true;
}

bool ParseSweepRunJson(const std::string& line, SweepRun* r) {
  return ParseSweepRunLine(line, -1, -1, r, nullptr);
}

namespace {

constexpr const char* kJournalMagic = "invoc sweep results";
constexpr int kJournalVersion = 1;

std::string JournalHeader(int runs, int weights, const std::string& identity) {
  nlohmann::json id = identity.empty() ? nlohmann::json::object()
                                       : nlohmann::json::parse(identity);
  nlohmann::json j = {{"journal", kJournalMagic},
                      {"version", kJournalVersion},
                      {"runs", runs},
                      {"weights", weights},
                      {"identity", id}};
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// Reads one line of at most `limit` bytes (without its newline) into *line. Returns false at
/// the end of the file. *newline says whether the line ended in one (false: the file's torn
/// last line); *too_long that it exceeded the limit (the rest of the line is not read).
bool ReadBoundedLine(std::FILE* f, std::size_t limit, std::string* line, bool* newline,
                     bool* too_long) {
  line->clear();
  *newline = false;
  *too_long = false;
  int c;
  while ((c = std::getc(f)) != EOF) {
    if (c == '\n') {
      *newline = true;
      return true;
    }
    if (line->size() >= limit) {
      *too_long = true;
      return true;
    }
    line->push_back(static_cast<char>(c));
  }
  return !line->empty();
}

}  // namespace

SweepJournal ReadSweepJournal(const std::string& path, int runs, int weights, long max_lines) {
  SweepJournal journal;
  if (max_lines < 0) max_lines = 100000000L;
  std::FILE* f = std::fopen(path.c_str(), "rbe");
  if (!f) {
    if (errno == ENOENT) return journal;
    throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  }
  journal.exists = true;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(f, std::fclose);
  std::map<int, std::pair<SweepRun, long>> seen;  // index → last line of it, its line number
  std::string line;
  bool newline = false, too_long = false;
  long number = 0;
  auto where = [&](long n) { return path + ":" + std::to_string(n) + ": "; };
  while (ReadBoundedLine(f, kMaxJournalLine, &line, &newline, &too_long)) {
    ++number;
    if (too_long)
      throw std::runtime_error(where(number) + "a line longer than " +
                               std::to_string(kMaxJournalLine >> 20) +
                               " MiB: this is not a sweep journal (or it is damaged)");
    if (!newline) {
      // A kill inside a write: the run is not saved and will run again.
      journal.notes.push_back(where(number) + "a torn last line (a write cut short) dropped; "
                              "its run will run again");
      break;
    }
    if (number == 1) {
      const nlohmann::json h = nlohmann::json::parse(line, nullptr, false);
      if (h.is_object() && h.contains("journal")) {
        if (h["journal"] != kJournalMagic || h.value("version", 0) != kJournalVersion ||
            !h.contains("runs") || !h["runs"].is_number_integer() || !h.contains("weights") ||
            !h["weights"].is_number_integer() || !h.contains("identity") ||
            !h["identity"].is_object())
          throw std::runtime_error(where(1) + "not a header of this invoc's sweep journals "
                                   "(journal '" + kJournalMagic + "', version " +
                                   std::to_string(kJournalVersion) + ")");
        journal.has_header = true;
        journal.header_runs = h["runs"].get<int>();
        journal.header_weights = h["weights"].get<int>();
        journal.identity = h["identity"].dump();
        continue;
      }
      throw std::runtime_error(where(1) + "no journal header (a file of an older invoc, or not "
                               "a sweep journal); --overwrite starts the sweep again");
    }
    if (journal.lines >= max_lines)
      throw std::runtime_error(where(number) + "more than " + std::to_string(max_lines) +
                               " run lines, more than this sweep can have written");
    ++journal.lines;
    SweepRun r;
    std::string error;
    if (!ParseSweepRunLine(line, runs, weights, &r, &error))
      throw std::runtime_error(where(number) + error);
    const auto it = seen.find(r.index);
    if (it != seen.end()) {
      const SweepRun& first = it->second.first;
      // The one legal repetition: a crashed run, then a later attempt of it (resume).
      if (first.status != status::kWorkerCrashed || r.attempts <= first.attempts)
        throw std::runtime_error(where(number) + "run " + std::to_string(r.index) +
                                 " again (also at line " + std::to_string(it->second.second) +
                                 ")");
    }
    seen[r.index] = {std::move(r), number};
  }
  if (std::ferror(f))
    throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  for (auto& [i, r] : seen) journal.runs.push_back(std::move(r.first));
  return journal;
}

std::vector<SweepRun> ReadSweepResults(const std::string& path) {
  return ReadSweepJournal(path).runs;
}

int SweepMpiRank() {
  for (const char* var : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}) {
    const char* v = std::getenv(var);
    if (v && *v) return std::atoi(v);
  }
  return 0;
}

namespace {

/// The keys of two identity objects that differ, "key: journal A, now B; …".
std::string IdentityDifferences(const std::string& recorded, const std::string& now) {
  const nlohmann::json a = recorded.empty() ? nlohmann::json::object()
                                            : nlohmann::json::parse(recorded);
  const nlohmann::json b = now.empty() ? nlohmann::json::object() : nlohmann::json::parse(now);
  std::string out;
  auto value = [](const nlohmann::json& j, const std::string& k) {
    return j.contains(k) ? j[k].dump() : std::string("(none)");
  };
  std::set<std::string> keys;
  for (auto it = a.begin(); it != a.end(); ++it) keys.insert(it.key());
  for (auto it = b.begin(); it != b.end(); ++it) keys.insert(it.key());
  for (const std::string& k : keys) {
    if (a.contains(k) && b.contains(k) && a[k] == b[k]) continue;
    if (!out.empty()) out += "; ";
    out += k + ": journal " + value(a, k) + ", now " + value(b, k);
  }
  return out;
}

}  // namespace

SweepJournalWriter::SweepJournalWriter(const std::string& path,
                                       const std::vector<std::vector<double>>& starts,
                                       const SweepOptions& options)
    : path_(path) {
  const int total = static_cast<int>(starts.size());
  const int weights = starts.empty() ? 0 : static_cast<int>(starts.front().size());
  if (!options.resume) {
    // Refuse to delete finished runs by accident; the file is read leniently here (counting
    // lines), since it is going to be replaced anyway with --overwrite.
    std::FILE* f = std::fopen(path.c_str(), "rbe");
    if (f) {
      long lines = 0, number = 0;
      std::string line;
      bool newline = false, too_long = false;
      while (number < 1000000 &&
             ReadBoundedLine(f, kMaxJournalLine, &line, &newline, &too_long)) {
        ++number;
        if (number == 1 && line.find("\"journal\"") != std::string::npos) continue;
        if (!line.empty()) ++lines;
      }
      std::fclose(f);
      if (lines > 0 && !options.overwrite)
        throw std::runtime_error(
            path + " holds " + std::to_string(lines) + " run" + (lines == 1 ? "" : "s") +
            " of an earlier sweep: --resume continues that sweep, --overwrite discards its "
            "runs (nothing was changed)");
    }
  }
  if (options.resume) {
    const long max_lines = static_cast<long>(total) * std::max(1, options.max_attempts);
    SweepJournal journal = ReadSweepJournal(path, total, weights, max_lines);
    for (const std::string& n : journal.notes)
      if (options.note) options.note(n);
    if (journal.exists && journal.has_header) {
      if (journal.header_runs != total || journal.header_weights != weights)
        throw std::runtime_error(path + ": the journal is of a sweep of " +
                                 std::to_string(journal.header_runs) + " runs over " +
                                 std::to_string(journal.header_weights) + " weights, this one " +
                                 std::to_string(total) + " over " + std::to_string(weights) +
                                 " (another --inits or --init, or another problem?)");
      const std::string differ = IdentityDifferences(journal.identity, options.identity);
      if (!differ.empty())
        throw std::runtime_error(path + ": the journal belongs to another sweep — " + differ +
                                 "; resume with the journal's problem and options, or "
                                 "--overwrite to start again");
    } else if (journal.exists && !journal.runs.empty()) {
      throw std::runtime_error(path + ": no journal header");
    }
    for (const SweepRun& r : journal.runs) {
      if (!internal::SameStart(r, starts))
        throw std::runtime_error(path + ": run " + std::to_string(r.index) +
                                 " started from other weights than this sweep's (another "
                                 "sweep's results, or another --seed or --init?)");
      // Saved: those that will not run again (SweepLedger's partition).
      if (!(r.status == status::kWorkerCrashed && r.attempts < options.max_attempts)) ++saved_;
    }
    runs_ = std::move(journal.runs);
  }
  // Rewrite the header and the kept lines (drops a torn tail), then append.
  std::string text = JournalHeader(total, weights, options.identity) + "\n";
  for (const SweepRun& r : runs_) text += SweepRunJson(r) + "\n";
  core::ReplaceFileAtomically(path, text);
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd_ < 0)
    throw std::runtime_error("cannot append to " + path + ": " + std::strerror(errno));
  size_ = static_cast<long long>(text.size());
}

SweepJournalWriter::~SweepJournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepJournalWriter::Append(const SweepRun& run) {
  if (!write_error_.empty()) throw std::runtime_error(write_error_);
  const std::string line = SweepRunJson(run) + "\n";
  // One write of the whole line (O_APPEND), then fdatasync: the line is on disk before the run
  // counts as saved. A short or failed write (a full disk, a file-size limit) is cut off again,
  // so that the file ends in a complete line and resume finds every saved run.
  int error = core::WriteFully(fd_, line);
  if (error == 0 && ::fdatasync(fd_) != 0) error = errno;
  if (error != 0) {
    const int cut = ::ftruncate(fd_, static_cast<off_t>(size_));
    write_error_ = "cannot write " + path_ + ": " + std::strerror(error) +
                   "; the sweep stopped. The journal keeps the " + std::to_string(saved_) +
                   " runs saved before" +
                   (cut == 0 ? "" : " (and a cut-off line, which --resume drops)") +
                   "; make room and continue with --resume";
    throw std::runtime_error(write_error_);
  }
  size_ += static_cast<long long>(line.size());
  ++saved_;
}

namespace internal {

bool SameStart(const SweepRun& r, const std::vector<std::vector<double>>& starts) {
  if (r.index < 0 || r.index >= static_cast<int>(starts.size())) return false;
  const auto& w = starts[r.index];
  bool same = r.initial_weights.size() == w.size();
  for (std::size_t j = 0; same && j < w.size(); ++j)
    same = std::abs(r.initial_weights[j] - w[j]) <= 1e-12;
  return same;
}

SweepLedger::SweepLedger(const std::vector<std::vector<double>>& starts,
                         const SweepOptions& options, int parallel)
    : options_(options),
      total_(static_cast<int>(starts.size())),
      parallel_(std::max(1, parallel)),
      begin_(Clock::now()) {
  // The runs finished earlier: from the results file (resume), or given by a caller that keeps
  // the journal itself (SweepOptions::finished).
  std::vector<SweepRun> previous;
  if (!options.results_path.empty()) {
    journal_ = std::make_unique<SweepJournalWriter>(options.results_path, starts, options);
    previous = journal_->runs();
  } else {
    previous = options.finished;
    std::sort(previous.begin(), previous.end(),
              [](const SweepRun& a, const SweepRun& b) { return a.index < b.index; });
    for (std::size_t k = 0; k < previous.size(); ++k) {
      if (!SameStart(previous[k], starts))
        throw std::runtime_error("finished run " + std::to_string(previous[k].index) +
                                 " is not of this sweep (another start, or an index outside "
                                 "its runs)");
      if (k > 0 && previous[k].index == previous[k - 1].index)
        throw std::runtime_error("finished run " + std::to_string(previous[k].index) +
                                 " given twice");
    }
  }
  if (options.resume || options.results_path.empty()) {
    int retried = 0;
    for (SweepRun& r : previous) {
      if (r.status == status::kWorkerCrashed && r.attempts < options.max_attempts) {
        attempts_[r.index] = r.attempts + 1;
        retry_[r.index] = std::move(r);
        ++retried;
        continue;
      }
      if (!r.success) ++failed_;
      runs_[r.index] = std::move(r);
    }
    resumed_ = static_cast<int>(runs_.size());
    if (retried > 0 && options.note)
      options.note("running again " + std::to_string(retried) + " run" +
                   (retried == 1 ? "" : "s") + " whose worker crashed (" +
                   std::to_string(options.max_attempts) + " attempts per run)");
  }
  for (int i = 0; i < total_; ++i)
    if (!runs_.count(i)) pending_.push_back(i);
  if (options.stop_after >= 0 && options.stop_after < static_cast<int>(pending_.size())) {
    pending_.resize(options.stop_after);
    stopped_ = true;
  }
}

SweepLedger::~SweepLedger() = default;

void SweepLedger::Started() { ++running_; }

void SweepLedger::Abandoned() { --running_; }

void SweepLedger::Finished(const SweepRun& given) {
  SweepRun run = given;
  const auto at = attempts_.find(run.index);
  run.attempts = at == attempts_.end() ? 1 : at->second;
  if (journal_) journal_->Append(run);
  if (options_.on_finished) options_.on_finished(run);
  --running_;
  ++completed_;
  // A crashed run's time is how long it ran until it died: not a time per run.
  if (run.status != status::kWorkerCrashed) {
    run_seconds_ += run.seconds;
    ++timed_;
  }
  if (!run.success) ++failed_;
  retry_.erase(run.index);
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
      timed_ > 0 ? run_seconds_ / timed_ * left / std::min(parallel_, std::max(left, 1))
                 : std::nan("");
  options_.progress(p);
}

SweepOutcome SweepLedger::Outcome(int workers) const {
  SweepOutcome o;
  std::map<int, SweepRun> all = runs_;
  for (const auto& [i, r] : retry_) all.emplace(i, r);  // a retry that did not run
  for (const auto& [i, r] : all) o.runs.push_back(r);
  o.resumed = resumed_;
  o.completed = completed_;
  o.stopped = stopped_;
  o.workers = workers;
  o.wall_s = Seconds(begin_);
  o.retried = static_cast<int>(attempts_.size());
  return o;
}

}  // namespace internal

namespace {

/// Runs one start on a worker, exceptions recorded as status "internal_error".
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

/// A run cut short by Ctrl-C is not a result: it is left for resume. Its status need not say
/// "interrupted" (a KKT run whose lower level was stopped says lower_level_failed), so any run
/// that did not succeed once the signal came is left: run again, it gives its own result.
bool InterruptedRun(const SweepRun& run) { return Interrupted() && !run.success; }

bool WriteAll(int fd, const std::string& s) { return core::WriteFully(fd, s) == 0; }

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
      if (k <= 0) ::_exit(0);  // the parent is gone, or has no more runs
      buf.append(chunk, static_cast<std::size_t>(k));
      if (buf.size() > 64) ::_exit(1);  // not the parent's protocol
      continue;
    }
    const int index = std::atoi(buf.substr(0, nl).c_str());
    buf.erase(0, nl + 1);
    if (index < 0 || index >= static_cast<int>(starts.size())) ::_exit(0);
    const SweepRun run = RunOne(worker, index, starts[index], who);
    if (!WriteAll(out, SweepRunJson(run) + "\n")) ::_exit(1);  // EPIPE: the parent is gone
  }
}

void RunInProcesses(const std::vector<std::vector<double>>& starts, SweepWorker& worker,
                    internal::SweepLedger& ledger, int jobs, int* interrupted) {
  const std::vector<int>& pending = ledger.pending();
  struct Child {
    pid_t pid = -1;
    int to = -1, from = -1;
    std::string buf;
    int running = -1;  // run index in progress, or −1
    bool open = true;
  };
  std::vector<Child> children(jobs);
  const pid_t parent = ::getpid();
  // Forks child t (also to replace one that died: the parent still holds the set-up worker).
  auto spawn = [&](int t) {
    std::fflush(stdout);
    std::fflush(stderr);
    int down[2], up[2];
    if (::pipe2(down, O_CLOEXEC) != 0) throw std::runtime_error("sweep: pipe failed");
    if (::pipe2(up, O_CLOEXEC) != 0) {
      ::close(down[0]), ::close(down[1]);
      throw std::runtime_error("sweep: pipe failed");
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {down[0], down[1], up[0], up[1]}) ::close(fd);
      throw std::runtime_error("sweep: fork failed");
    }
    if (pid == 0) {
      // Die with the parent, whatever kills it (SIGKILL included): a worker must not go on
      // computing for a sweep that is gone. The parent may have died before prctl took
      // effect: then this child was already re-parented, and leaves.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(0);
      // Ctrl-C goes to the whole foreground process group: the parent handles it (it kills
      // the workers and writes the summary); a worker interrupted on its own would only turn
      // its run into a crash. SIGTERM keeps its default: `kill PID` of a worker still works.
      ::signal(SIGINT, SIG_IGN);
      ::signal(SIGTERM, SIG_DFL);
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
  std::size_t next = 0;
  std::exception_ptr failure;
  bool stopping = false;  // interrupted, or a journal write failed: no run is recorded any more
  // Stops the sweep now: no further runs, the running ones killed (they are not recorded, so
  // resume runs them).
  auto stop = [&] {
    if (stopping) return;
    stopping = true;
    next = pending.size();
    for (Child& c : children)
      if (c.pid > 0) ::kill(c.pid, SIGKILL);
  };
  try {
    for (int t = 0; t < jobs; ++t) {
      children[t].open = false;  // not yet forked: no pipes of its to close in the others
      spawn(t);
    }
  } catch (...) {
    failure = std::current_exception();
    stop();
  }
  auto hand_out = [&](Child& c) {
    if (c.to < 0) return;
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
  for (;;) {
    if (Interrupted() && !stopping) {
      *interrupted = InterruptSignal();
      stop();
    }
    std::vector<pollfd> fds;
    std::vector<Child*> who;
    for (Child& c : children)
      if (c.open && c.from >= 0) {
        fds.push_back({c.from, POLLIN, 0});
        who.push_back(&c);
      }
    if (fds.empty()) break;
    // A timeout, so that a signal arriving just before poll() is seen within 0.2 s.
    const int ready = ::poll(fds.data(), fds.size(), 200);
    if (ready < 0 && errno != EINTR) {
      failure = std::make_exception_ptr(std::runtime_error("sweep: poll failed"));
      stop();
    }
    if (ready <= 0) continue;
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child& c = *who[k];
      char chunk[4096];
      const ssize_t got = ::read(c.from, chunk, sizeof chunk);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) {  // the child has exited
        c.open = false;
        ::close(c.from);
        c.from = -1;
        if (c.to >= 0) ::close(c.to);
        c.to = -1;
        int wstatus = 0;
        ::waitpid(c.pid, &wstatus, 0);
        c.pid = -1;
        // SIGTERM to the process group reaches the workers too (they keep its default action)
        // and may kill them before this loop's next Interrupted() check: a worker that died
        // once an interrupt came is the interrupt's, not a crash of its run.
        if (Interrupted() && !stopping) {
          *interrupted = InterruptSignal();
          stop();
        }
        if (c.running >= 0 && stopping) {  // killed by stop() or the interrupt: not a result
          ledger.Abandoned();
          c.running = -1;
        } else if (c.running >= 0) {  // it died inside a run: record that run as failed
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
            stop();
          }
          // The other runs go on: a new child takes this one's place while runs are left.
          if (next < pending.size()) {
            const int t = static_cast<int>(&c - children.data());
            try {
              spawn(t);
              hand_out(children[t]);
            } catch (...) {
              if (!failure) failure = std::current_exception();
              stop();
            }
          }
        }
        continue;
      }
      c.buf.append(chunk, static_cast<std::size_t>(got));
      if (c.buf.size() > 2 * kMaxJournalLine) {  // not a worker's line: treat it as a crash
        ::kill(c.pid, SIGKILL);
        c.buf.clear();
        continue;
      }
      for (auto nl = c.buf.find('\n'); nl != std::string::npos; nl = c.buf.find('\n')) {
        SweepRun run;
        const bool ok = ParseSweepRunJson(c.buf.substr(0, nl), &run);
        c.buf.erase(0, nl + 1);
        if (!ok) continue;
        c.running = -1;
        if (stopping) {
          ledger.Abandoned();
          continue;
        }
        try {
          ledger.Finished(run);
        } catch (...) {
          if (!failure) failure = std::current_exception();
          stop();
          continue;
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
      if (Interrupted()) break;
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
      if (failure || InterruptedRun(run)) {
        ledger.Abandoned();
        continue;
      }
      try {
        ledger.Finished(run);
      } catch (...) {
        if (!failure) failure = std::current_exception();
        next = pending.size();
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
  int interrupted = 0;
  if (jobs > 1 && options.parallelism == SweepParallelism::kThreads) {
    RunInThreads(starts, factory, ledger, jobs);
  } else {
    const std::unique_ptr<SweepWorker> worker = factory(0);
    if (jobs > 1) {
      RunInProcesses(starts, *worker, ledger, jobs, &interrupted);
    } else {
      for (int index : ledger.pending()) {
        if (Interrupted()) break;
        ledger.Started();
        ledger.Report();
        const SweepRun run = RunOne(*worker, index, starts[index], 0);
        if (InterruptedRun(run)) {
          ledger.Abandoned();
          break;
        }
        ledger.Finished(run);
      }
    }
  }
  SweepOutcome outcome = ledger.Outcome(jobs);
  if (interrupted == 0) interrupted = InterruptSignal();
  if (interrupted != 0 && static_cast<int>(outcome.runs.size()) < static_cast<int>(starts.size()))
    outcome.interrupt_signal = interrupted;
  return outcome;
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

void RefuseSweepMpi(int status) {
  void* plugin = dlopen(INVOC_SWEEP_MPI_PLUGIN, RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
  if (!plugin)
    throw std::runtime_error(std::string("cannot load the MPI sweep plugin: ") + dlerror());
  const auto entry = reinterpret_cast<void (*)(int)>(dlsym(plugin, "invoc_sweep_mpi_refuse"));
  if (!entry) throw std::runtime_error(std::string("MPI sweep plugin: ") + dlerror());
  entry(status);
}
#else
bool SweepMpiBuilt() { return false; }

SweepOutcome RunSweepMpi(const std::vector<std::vector<double>>&, const SweepWorkerFactory&,
                         const SweepOptions&) {
  throw std::runtime_error("this invoc was built without MPI (INVOC_WITH_MPI, libopenmpi-dev)");
}

void RefuseSweepMpi(int) {}
#endif

}  // namespace invoc::solvers
