#include "solvers/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpJournalist.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <dlfcn.h>
#include <dmumps_c.h>
#if __has_include(<HSLLoader.h>) && __has_include(<PardisoLoader.h>)
#include <HSLLoader.h>
#include <PardisoLoader.h>
#define INVOC_IPOPT_HAS_LOADER 1
#else
#define INVOC_IPOPT_HAS_LOADER 0
#endif
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <exception>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "solvers/ipopt_statistics.h"

namespace invoc::solvers {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

thread_local IpoptStatisticsRecorder* current_recorder = nullptr;

/// Analyses shared so far by the current IpoptSession of this thread (0 without one).
long SessionShared();

/// Reads the MUMPS interface's J_DETAILED lines of J_LINEAR_ALGEBRA (ipopt_statistics.h):
/// "MUMPS used permuting_scaling %d and pivot_order %d." after each analysis and "Number of
/// doubles (integers) for MUMPS to hold factorization (INFO(9)) = %d" after each numeric
/// factorisation.
class MumpsJournal : public Ipopt::Journal {
 public:
  explicit MumpsJournal(IpoptSolveStatistics* out) : Ipopt::Journal("invoc-mumps", Ipopt::J_NONE),
                                                     out_(out) {
    SetAllPrintLevels(Ipopt::J_NONE);
    SetPrintLevel(Ipopt::J_LINEAR_ALGEBRA, Ipopt::J_MOREDETAILED);
  }

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    Parse(str);
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* pformat,
                  va_list ap) override {
    char line[512];
    std::vsnprintf(line, sizeof line, pformat, ap);
    Parse(line);
  }
  void FlushBufferImpl() override {}

 private:
  void Parse(const char* line) {
    const std::string s(line);
    auto value_after = [&s](const char* key, long* v) {
      const std::size_t at = s.find(key);
      if (at == std::string::npos) return false;
      *v = std::strtol(s.c_str() + at + std::char_traits<char>::length(key), nullptr, 10);
      return true;
    };
    long v = 0;
    // Ipopt 3.11's serial MUMPS interface does not start the LinearSystemFactorization timer;
    // the numeric factorisation (MUMPS job 2) is timed here, between its own log lines.
    if (s.find("Calling MUMPS-2") != std::string::npos) {
      numeric_wall_start_ = Clock::now();
      numeric_cpu_start_ = std::clock();
    } else if (s.find("Done with MUMPS-2") != std::string::npos) {
      out_->numeric_wall_s += Seconds(numeric_wall_start_);
      out_->numeric_cpu_s += double(std::clock() - numeric_cpu_start_) / CLOCKS_PER_SEC;
    } else if (value_after("and pivot_order ", &v)) {
      out_->pivot_order_used = static_cast<int>(v);
      ++out_->symbolic_count;
    } else if (s.find("Number of doubles for MUMPS") != std::string::npos &&
               value_after(") = ", &v)) {
      out_->factor_doubles = std::max(out_->factor_doubles, v);
      ++out_->numeric_count;
    } else if (s.find("Number of integers for MUMPS") != std::string::npos &&
               value_after(") = ", &v)) {
      out_->factor_integers = std::max(out_->factor_integers, v);
    }
  }
  IpoptSolveStatistics* out_;
  Clock::time_point numeric_wall_start_;
  std::clock_t numeric_cpu_start_ = 0;
};

bool AllFinite(const double* v, long n) {
  for (long i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

/// The TNLP over a core::Nlp. Every callback is timed, guarded against exceptions and checked
/// for non-finite results; returning false tells Ipopt the evaluation failed at that point.
class NlpAdapter : public Ipopt::TNLP {
 public:
  NlpAdapter(core::Nlp* nlp, const WarmStart* warm, const ProgressCallback* progress,
             double max_wall_time, SolveReport* report)
      : nlp_(nlp), warm_(warm), progress_(progress), max_wall_time_(max_wall_time),
        report_(report) {}

  double callback_seconds() const { return callback_s_; }
  int last_iteration() const { return last_iteration_; }
  std::vector<IterationInfo> TakeHistory() { return std::move(history_); }
  const std::string& callback_error() const { return callback_error_; }
  bool wall_time_exceeded() const { return wall_time_exceeded_; }
  bool interrupted() const { return interrupted_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = nlp_->num_variables();
    m = nlp_->num_constraints();
    nnz_jac_g = static_cast<Ipopt::Index>(nlp_->JacobianPattern().nnz());
    nnz_h_lag = static_cast<Ipopt::Index>(nlp_->HessianPattern().nnz());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    nlp_->Bounds(x_l, x_u, g_l, g_u);
    // The one translation of the core's infinite bounds (core::kInf, models::kNoLimit) to
    // Ipopt's convention: Ipopt reads ±1e19 and beyond (nlp_lower/upper_bound_inf) as none.
    auto clip = [](double* v, long k) {
      for (long i = 0; i < k; ++i) v[i] = std::clamp(v[i], -1e20, 1e20);
    };
    clip(x_l, n), clip(x_u, n), clip(g_l, m), clip(g_u, m);
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (init_x) {
      if (!warm_->x.empty())
        std::copy(warm_->x.begin(), warm_->x.end(), x);
      else
        nlp_->InitialGuess(x);
    }
    if (init_z) {
      for (Ipopt::Index i = 0; i < n; ++i) {
        z_L[i] = warm_->z_lower.empty() ? 0.0 : warm_->z_lower[i];
        z_U[i] = warm_->z_upper.empty() ? 0.0 : warm_->z_upper[i];
      }
    }
    if (init_lambda) {
      for (Ipopt::Index i = 0; i < m; ++i)
        lambda[i] = warm_->lambda.empty() ? 0.0 : warm_->lambda[i];
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    return Guard([&] {
      obj_value = nlp_->Objective(x);
      return std::isfinite(obj_value);
    });
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    return Guard([&] {
      nlp_->ObjectiveGradient(x, grad_f);
      return AllFinite(grad_f, n);
    });
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    return Guard([&] {
      nlp_->Constraints(x, g);
      return AllFinite(g, m);
    });
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index nele_jac,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      const auto& entries = nlp_->JacobianPattern().entries();
      for (Ipopt::Index k = 0; k < nele_jac; ++k)
        i_row[k] = entries[k].row, j_col[k] = entries[k].col;
      return true;
    }
    return Guard([&] {
      nlp_->JacobianValues(x, values);
      return AllFinite(values, nele_jac);
    });
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      const auto& entries = nlp_->HessianPattern().entries();  // lower triangle, row ≥ col
      for (Ipopt::Index k = 0; k < nele_hess; ++k)
        i_row[k] = entries[k].row, j_col[k] = entries[k].col;
      return true;
    }
    return Guard([&] {
      nlp_->HessianValues(x, obj_factor, lambda, values);
      return AllFinite(values, nele_hess);
    });
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    last_iteration_ = iter;
    IterationInfo info;
    info.iteration = iter;
    info.objective = obj_value;
    info.inf_pr = inf_pr;
    info.inf_du = inf_du;
    info.mu = mu;
    info.restoration = mode == Ipopt::RestorationPhaseMode;
    history_.push_back(info);
    // Ctrl-C or SIGTERM (solvers/solve_status.h): stop here, with this iterate.
    if (Interrupted()) {
      interrupted_ = true;
      return false;
    }
    if (max_wall_time_ > 0 && Seconds(started_) > max_wall_time_) {
      wall_time_exceeded_ = true;
      return false;
    }
    if (!progress_ || !*progress_) return true;
    // An exception must not unwind through Ipopt's frames: record it and stop the solve.
    try {
      return (*progress_)(info);
    } catch (const std::exception& e) {
      if (callback_error_.empty()) callback_error_ = std::string("progress callback: ") + e.what();
    } catch (...) {
      if (callback_error_.empty()) callback_error_ = "progress callback: unknown exception";
    }
    return false;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    report_->x.assign(x, x + n);
    report_->z_lower.assign(z_L, z_L + n);
    report_->z_upper.assign(z_U, z_U + n);
    report_->g.assign(g, g + m);
    report_->lambda.assign(lambda, lambda + m);
    report_->objective = obj_value;
    finalized_ = true;
  }

  bool finalized() const { return finalized_; }

 private:
  template <typename F>
  bool Guard(F&& evaluate) {
    const auto start = Clock::now();
    bool ok = false;
    try {
      ok = evaluate();
    } catch (const std::exception& e) {
      if (callback_error_.empty()) callback_error_ = e.what();
      ok = false;
    } catch (...) {
      if (callback_error_.empty()) callback_error_ = "unknown exception";
      ok = false;
    }
    callback_s_ += Seconds(start);
    return ok;
  }

  core::Nlp* nlp_;
  const WarmStart* warm_;
  const ProgressCallback* progress_;
  double max_wall_time_;
  Clock::time_point started_ = Clock::now();
  bool wall_time_exceeded_ = false;
  bool interrupted_ = false;
  SolveReport* report_;
  double callback_s_ = 0.0;
  int last_iteration_ = 0;
  std::vector<IterationInfo> history_;
  bool finalized_ = false;
  std::string callback_error_;
};

/// The registry of the installed Ipopt's options, built once, for checks outside a solve
/// (an IpoptApplication registers every option in its constructor). Ipopt's reference counts
/// are not atomic, so every use holds RegistryMutex(); a solve checks against its own app's.
Ipopt::RegisteredOptions& SharedRegistry() {
  static const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = [] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    a->Options()->SetStringValue("sb", "yes");
    return a;
  }();
  return *app->RegOptions();
}
std::mutex& RegistryMutex() {
  static std::mutex m;
  return m;
}

/// A whole-string integer within int, or false.
bool ParseInt(const std::string& text, int* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE || v < INT_MIN || v > INT_MAX)
    return false;
  *out = static_cast<int>(v);
  return true;
}

/// A whole-string finite number, or false.
bool ParseNumber(const std::string& text, double* out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

/// "a number, 0 < tol <= 1e+20"-style text of an option's range, for messages.
std::string RangeText(const Ipopt::RegisteredOption& o) {
  std::ostringstream os;
  if (o.Type() == Ipopt::OT_String) {
    os << "one of";
    for (const auto& s : o.GetValidStrings()) os << " " << s.value_;
    return os.str();
  }
  const bool integer = o.Type() == Ipopt::OT_Integer;
  os << (integer ? "an integer" : "a number");
  if (!o.HasLower() && !o.HasUpper()) return os.str();
  os << ", ";
  if (o.HasLower()) {
    if (integer)
      os << o.LowerInteger() << " <= ";
    else
      os << o.LowerNumber() << (o.LowerStrict() ? " < " : " <= ");
  }
  os << o.Name();
  if (o.HasUpper()) {
    if (integer)
      os << " <= " << o.UpperInteger();
    else
      os << (o.UpperStrict() ? " < " : " <= ") << o.UpperNumber();
  }
  return os.str();
}

/// Whether this Ipopt build can use `linear_solver`. The registry lists every solver Ipopt
/// knows (ma27, ma57, ma77, ma86, ma97, pardiso, wsmp, mumps, custom) whether or not it was
/// compiled in or can be loaded, and a solve cannot find out safely: Ipopt 3.11's stubs for a
/// missing HSL routine print "Abort..." and exit(1) from inside the solve. So the build's own
/// answers are asked instead: the linear-solver loader (HSLLoader.h, PardisoLoader.h) for the
/// HSL solvers and Pardiso, which it loads at run time from libhsl.so and libpardiso.so (the
/// loading Ipopt would do itself); the linked symbols for MUMPS and WSMP, which are compiled in
/// or absent. `custom` needs a solver object invoc never supplies.
bool LinearSolverWorks(const std::string& solver) {
#if INVOC_IPOPT_HAS_LOADER
  char message[512];
  if (solver == "ma27" || solver == "ma57" || solver == "ma77" || solver == "ma86" ||
      solver == "ma97") {
    if (!LSL_isHSLLoaded() && LSL_loadHSL(nullptr, message, sizeof message) != 0) return false;
    if (solver == "ma27") return LSL_isMA27available() != 0;
    if (solver == "ma57") return LSL_isMA57available() != 0;
    if (solver == "ma77") return LSL_isMA77available() != 0;
    if (solver == "ma86") return LSL_isMA86available() != 0;
    return LSL_isMA97available() != 0;
  }
  if (solver == "pardiso")
    return LSL_isPardisoLoaded() || LSL_loadPardisoLib(nullptr, message, sizeof message) == 0;
#else
  // Without the loader's headers (a later Ipopt): the HSL solvers and Pardiso are taken as
  // the registry lists them; Ipopt itself refuses a missing one at the solve.
  if (solver == "ma27" || solver == "ma57" || solver == "ma77" || solver == "ma86" ||
      solver == "ma97" || solver == "pardiso")
    return true;
#endif
  if (solver == "mumps") return dlsym(RTLD_DEFAULT, "dmumps_c") != nullptr;
  if (solver == "wsmp") return dlsym(RTLD_DEFAULT, "wssmp_") != nullptr;
  return false;  // custom, or a solver a later Ipopt adds
}

/// The linear solvers LinearSolverWorks accepts, in the registry's order. Asked once per
/// process; the set cannot change while it runs.
const std::vector<std::string>& AvailableLinearSolvers(Ipopt::RegisteredOptions& registry) {
  static const std::vector<std::string> available = [&registry] {
    std::vector<std::string> v;
    Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = registry.GetOption("linear_solver");
    if (!Ipopt::IsValid(o)) return v;
    for (const auto& s : o->GetValidStrings())
      if (LinearSolverWorks(s.value_)) v.push_back(s.value_);
    return v;
  }();
  return available;
}

/// "" when `solver` is available, else the error naming the option and the available ones.
std::string LinearSolverRefusal(Ipopt::RegisteredOptions& registry, const std::string& solver) {
  const std::vector<std::string>& available = AvailableLinearSolvers(registry);
  if (std::find(available.begin(), available.end(), solver) != available.end()) return "";
  std::string list;
  for (const std::string& a : available) list += (list.empty() ? "" : ", ") + a;
  return "invalid value '" + solver + "' for Ipopt option 'linear_solver': not available in " +
         "this Ipopt build (available: " + list + ")";
}

// Sets an option, typed by Ipopt's registry, after CheckIpoptOption (so that Ipopt never prints
// its own complaint). Returns false (and fills *error) when the option is refused.
std::string CheckOption(Ipopt::RegisteredOptions& registry, const std::string& name,
                        const std::string& value);

bool SetTypedOption(Ipopt::IpoptApplication* app, const std::string& name, const std::string& value,
                    std::string* error) {
  *error = CheckOption(*app->RegOptions(), name, value);
  if (!error->empty()) return false;
  bool ok = false;
  switch (app->RegOptions()->GetOption(name)->Type()) {
    case Ipopt::OT_Integer: {
      int v = 0;
      ok = ParseInt(value, &v) && app->Options()->SetIntegerValue(name, v);
      break;
    }
    case Ipopt::OT_Number: {
      double v = 0.0;
      ok = ParseNumber(value, &v) && app->Options()->SetNumericValue(name, v);
      break;
    }
    default:
      ok = app->Options()->SetStringValue(name, value);
      break;
  }
  if (!ok) *error = "invalid value '" + value + "' for Ipopt option '" + name + "'";
  return ok;
}

bool IsFileOption(Ipopt::RegisteredOptions& registry, const std::string& name) {
  static const char* const kFileOptions[] = {"output_file", "option_file_name", "hsllib",
                                             "pardisolib"};
  for (const char* f : kFileOptions)
    if (name == f) return true;
  // Any other string option that the registry describes as a file name or a library (none in
  // Ipopt 3.11; a later Ipopt may add some).
  Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = registry.GetOption(name);
  if (!Ipopt::IsValid(o) || o->Type() != Ipopt::OT_String) return false;
  std::string text = o->ShortDescription() + " " + o->LongDescription();
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text.find("file name") != std::string::npos || text.find("filename") != std::string::npos ||
         text.find("library") != std::string::npos;
}

std::string CheckOption(Ipopt::RegisteredOptions& registry, const std::string& name,
                        const std::string& value) {
  Ipopt::SmartPtr<const Ipopt::RegisteredOption> o = registry.GetOption(name);
  if (!Ipopt::IsValid(o)) return "unknown Ipopt option '" + name + "'";
  if (IsFileOption(registry, name))
    return "Ipopt option '" + name +
           "' names a file for Ipopt to open and is refused (a problem file may not make invoc "
           "read or write files the command line did not name); for Ipopt's log set "
           "solver.print_level (1..12) and redirect standard output";
  bool ok = false;
  switch (o->Type()) {
    case Ipopt::OT_Integer: {
      int v = 0;
      ok = ParseInt(value, &v) && o->IsValidIntegerSetting(v);
      break;
    }
    case Ipopt::OT_Number: {
      double v = 0.0;
      ok = ParseNumber(value, &v) && o->IsValidNumberSetting(v);
      break;
    }
    default:
      ok = o->IsValidStringSetting(value);
      break;
  }
  if (ok) return "";
  return "invalid value '" + value + "' for Ipopt option '" + name + "' (" + RangeText(*o) + ")";
}

}  // namespace

std::vector<std::string> IpoptLinearSolvers() {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  return AvailableLinearSolvers(SharedRegistry());
}

bool IsFileIpoptOption(const std::string& name) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  return IsFileOption(SharedRegistry(), name);
}

std::string CheckIpoptOption(const std::string& name, const std::string& value) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  const std::string error = CheckOption(SharedRegistry(), name, value);
  // A value the registry knows may still be missing from this build (the HSL solvers, pardiso,
  // wsmp): checked here, where a file's options are, and not on every solve's default mumps.
  if (error.empty() && name == "linear_solver") return LinearSolverRefusal(SharedRegistry(), value);
  return error;
}

const std::vector<std::string>& IpoptOptionNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    std::lock_guard<std::mutex> lock(RegistryMutex());
    for (const auto& kv : SharedRegistry().RegisteredOptionsList()) v.push_back(kv.first);
    return v;  // a std::map: already sorted
  }();
  return names;
}

const std::map<std::string, std::string>& IpoptSolver::Defaults() {
  static const std::map<std::string, std::string> defaults = {
      {"hessian_approximation", "exact"}, {"linear_solver", "mumps"}, {"mumps_scaling", "0"},
      {"mumps_permuting_scaling", "0"},   {"mumps_pivot_order", "3"}, {"mumps_mem_percent", "100"},
  };
  return defaults;
}

IpoptSolver::IpoptSolver(IpoptSolverOptions options) : options_(std::move(options)) {}

std::string SolveReport::Summary() const {
  std::ostringstream os;
  os.precision(10);
  os << "status: " << status << " (" << message << ")\n"
     << "iterations: " << iterations << "\n"
     << "objective: " << objective << "\n";
  os.precision(3);
  os << "constraint violation: " << constraint_violation << "\n"
     << "nlp: " << nlp.variables << " variables, " << nlp.constraints << " constraints, "
     << nlp.jacobian_nnz << " Jacobian and " << nlp.hessian_nnz << " Hessian non-zeros\n"
     << "time: " << timing.total_s << " s total, " << timing.solver_s << " s in Ipopt, "
     << timing.function_evaluations_s << " s in function evaluations\n";
  return os.str();
}

SolveReport IpoptSolver::Solve(core::Nlp& nlp, const WarmStart& warm) const {
  const auto start = Clock::now();
  SolveReport report;
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  report.nlp.variables = n;
  report.nlp.constraints = m;
  report.nlp.jacobian_nnz = static_cast<long>(nlp.JacobianPattern().nnz());
  report.nlp.hessian_nnz = static_cast<long>(nlp.HessianPattern().nnz());

  // Failures before Ipopt runs return the starting point, so that callers always have a point.
  auto fail = [&](const std::string& status, const std::string& message) {
    report.status = status;
    report.message = message;
    report.x.assign(n, 0.0);
    nlp.InitialGuess(report.x.data());
    report.objective = std::nan("");
    report.timing.total_s = Seconds(start);
    return report;
  };
  if (!warm.x.empty() && static_cast<int>(warm.x.size()) != n)
    return fail(status::kInvalidProblem, "warm start x has the wrong length");
  if (!warm.lambda.empty() && static_cast<int>(warm.lambda.size()) != m)
    return fail(status::kInvalidProblem, "warm start lambda has the wrong length");
  if ((!warm.z_lower.empty() && static_cast<int>(warm.z_lower.size()) != n) ||
      (!warm.z_upper.empty() && static_cast<int>(warm.z_upper.size()) != n))
    return fail(status::kInvalidProblem, "warm start z has the wrong length");

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  // Silence Ipopt before Initialize() so that not even the banner prints unless asked.
  app->Options()->SetIntegerValue("print_level", options_.print_level);
  if (options_.print_level <= 0) app->Options()->SetStringValue("sb", "yes");
  std::string error;
  for (const auto& [name, value] : Defaults())
    if (!SetTypedOption(GetRawPtr(app), name, value, &error))
      return fail(status::kInvalidOption, error);
  if (options_.max_iter >= 0) app->Options()->SetIntegerValue("max_iter", options_.max_iter);
  if (options_.max_cpu_time > 0)
    app->Options()->SetNumericValue("max_cpu_time", options_.max_cpu_time);
  for (const auto& [name, value] : options_.ipopt) {
    if (!SetTypedOption(GetRawPtr(app), name, value, &error))
      return fail(status::kInvalidOption, error);
    // A missing HSL solver would end the process inside Ipopt (LinearSolverWorks).
    if (name == "linear_solver") {
      error = LinearSolverRefusal(*app->RegOptions(), value);
      if (!error.empty()) return fail(status::kInvalidOption, error);
    }
  }
  if (!warm.lambda.empty()) app->Options()->SetStringValue("warm_start_init_point", "yes");
  if (!options_.log_file.empty()) app->Options()->SetStringValue("output_file", options_.log_file);

  // No options file: Initialize() would read ./ipopt.opt, so a file planted in the current
  // folder could change the result or name an output_file. An empty option_file_name and an
  // empty file name both disable reading (Ipopt 3.11.9, tested: a planted `max_iter 1` is
  // ignored).
  app->Options()->SetStringValue("option_file_name", "");
  if (app->Initialize(std::string()) != Ipopt::Solve_Succeeded)
    return fail(status::kInvalidOption, "Ipopt could not be initialised");

  Ipopt::SmartPtr<NlpAdapter> adapter =
      new NlpAdapter(&nlp, &warm, &options_.progress, options_.max_wall_time, &report);
  IpoptStatisticsRecorder* recorder = IpoptStatisticsRecorder::Current();
  IpoptSolveStatistics statistics;
  if (recorder) app->Jnlst()->AddJournal(new MumpsJournal(&statistics));
  const long shared_before = SessionShared();
  const auto ipopt_start = Clock::now();
  Ipopt::ApplicationReturnStatus code;
  try {
    code = app->OptimizeTNLP(GetRawPtr(adapter));
  } catch (const std::exception& e) {
    code = Ipopt::NonIpopt_Exception_Thrown;
    error = e.what();
  } catch (...) {
    code = Ipopt::NonIpopt_Exception_Thrown;
    error = "unknown exception";
  }
  const double ipopt_s = Seconds(ipopt_start);
  report.status = IpoptStatusWord(code, &report.message);
  if (adapter->interrupted()) {
    report.status = status::kInterrupted;
    report.message = "interrupted by " + InterruptName(InterruptSignal()) + " at iteration " +
                     std::to_string(adapter->last_iteration());
  } else if (adapter->wall_time_exceeded()) {
    report.status = status::kMaximumTime;
    report.message = "the wall-clock limit (" + std::to_string(options_.max_wall_time) +
                     " s) was reached";
  } else if (!adapter->callback_error().empty() && !Converged(report.status)) {
    // A callback threw: that, not Ipopt's reaction to the failed evaluation, is the cause.
    report.status = status::kEvaluationError;
    report.message = "an exception in a callback ended the solve (Ipopt: " + report.message +
                     "): " + adapter->callback_error();
  } else if (!adapter->callback_error().empty()) {
    report.message += "; an evaluation threw at a trial point (Ipopt cut the step): " +
                      adapter->callback_error();
  } else if (!error.empty()) {
    report.message += ": " + error;
  }

  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  report.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : adapter->last_iteration();
  report.last_iterate = adapter->finalized();
  report.history = adapter->TakeHistory();
  if (!adapter->finalized()) {
    // Ipopt stopped before having a point (e.g. NaN at the initial guess): report the start.
    report.x.assign(n, 0.0);
    if (!warm.x.empty())
      report.x = warm.x;
    else
      nlp.InitialGuess(report.x.data());
    report.objective = std::nan("");
  }

  // Violation of bounds and constraints at the returned point, from our own g(x).
  std::vector<double> xl(n), xu(n), gl(m), gu(m);
  nlp.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
  // The largest violation and where it is (a bound of variable i, or constraint row i).
  double violation = 0.0;
  int worst = -1;
  bool worst_is_constraint = false;
  auto track = [&](double v, int i, bool constraint) {
    if (v > violation) violation = v, worst = i, worst_is_constraint = constraint;
  };
  for (int i = 0; i < n; ++i) track(std::max(xl[i] - report.x[i], report.x[i] - xu[i]), i, false);
  if (report.g.size() == static_cast<std::size_t>(m)) {
    for (int i = 0; i < m; ++i)
      track(std::max(gl[i] - report.g[i], report.g[i] - gu[i]), i, true);
  }
  report.constraint_violation = violation;
  // An infeasible end names what could not be met: at Ipopt's last iterate (the restoration
  // phase's point when it gave up), the bound or constraint violated most, in the NLP's names.
  if (worst >= 0 && (report.status == status::kInfeasible ||
                     report.status == status::kRestorationFailed)) {
    std::ostringstream os;
    os.precision(4);
    if (worst_is_constraint)
      os << "; the largest violation at the last iterate is constraint '"
         << nlp.ConstraintName(worst) << "' = " << report.g[worst] << " outside ["
         << gl[worst] << ", " << gu[worst] << "] by " << violation;
    else
      os << "; the largest violation at the last iterate is the bound of '"
         << nlp.VariableName(worst) << "' = " << report.x[worst] << " outside [" << xl[worst]
         << ", " << xu[worst] << "] by " << violation;
    report.message += os.str();
  }

  report.timing.function_evaluations_s = adapter->callback_seconds();
  report.timing.solver_s = std::max(0.0, ipopt_s - adapter->callback_seconds());
  report.timing.total_s = Seconds(start);
  if (recorder) {
    statistics.status = report.status;
    statistics.iterations = report.iterations;
    statistics.function_wall_s = adapter->callback_seconds();
    statistics.symbolic_shared = static_cast<int>(SessionShared() - shared_before);
    Ipopt::SmartPtr<Ipopt::IpoptData> data = app->IpoptDataObject();
    if (Ipopt::IsValid(data)) {
      Ipopt::TimingStatistics& t = data->TimingStats();
      statistics.overall_cpu_s = t.OverallAlgorithm().TotalCpuTime();
      statistics.overall_wall_s = t.OverallAlgorithm().TotalWallclockTime();
      statistics.initialize_cpu_s = t.InitializeIterates().TotalCpuTime();
      statistics.initialize_wall_s = t.InitializeIterates().TotalWallclockTime();
      statistics.symbolic_cpu_s = t.LinearSystemSymbolicFactorization().TotalCpuTime();
      statistics.symbolic_wall_s = t.LinearSystemSymbolicFactorization().TotalWallclockTime();
      // Ipopt's figure where its MUMPS interface times job 2, else the journal's (MumpsJournal).
      if (t.LinearSystemFactorization().TotalWallclockTime() > 0) {
        statistics.numeric_cpu_s = t.LinearSystemFactorization().TotalCpuTime();
        statistics.numeric_wall_s = t.LinearSystemFactorization().TotalWallclockTime();
      }
      statistics.backsolve_cpu_s = t.LinearSystemBackSolve().TotalCpuTime();
      statistics.backsolve_wall_s = t.LinearSystemBackSolve().TotalWallclockTime();
    }
    recorder->Add(std::move(statistics));
  }
  return report;
}

// ---- IpoptSession: MUMPS's analyses shared across solves (ipopt_solver.h) -----------------

namespace {

using DmumpsFn = void (*)(DMUMPS_STRUC_C*);

/// MUMPS's own dmumps_c: the next definition after invoc's in the lookup order.
DmumpsFn RealDmumps() {
  static const DmumpsFn real = [] {
    void* f = dlsym(RTLD_NEXT, "dmumps_c");
    if (!f) {
      std::fprintf(stderr, "invoc: MUMPS's dmumps_c not found (%s)\n", dlerror());
      std::abort();
    }
    return reinterpret_cast<DmumpsFn>(f);
  }();
  return real;
}

thread_local IpoptSession::State* current_session = nullptr;

}  // namespace

struct IpoptSession::State {
  /// What identifies an analysis: the pattern and every control MUMPS reads at job 1.
  struct AnalysisKey {
    MUMPS_INT sym = 0, par = 0, n = 0, nz = 0;
    std::vector<MUMPS_INT> irn, jcn;
    std::vector<MUMPS_INT> icntl;
    std::vector<double> cntl;
    bool operator==(const AnalysisKey& o) const {
      return sym == o.sym && par == o.par && n == o.n && nz == o.nz && icntl == o.icntl &&
             cntl == o.cntl && irn == o.irn && jcn == o.jcn;
    }
  };

  /// The outputs of job 1, handed back when an analysis is shared.
  struct AnalysisOutputs {
    MUMPS_INT info[80], infog[80];
    double rinfo[40], rinfog[40];
    explicit AnalysisOutputs(const DMUMPS_STRUC_C& id) {
      std::memcpy(info, id.info, sizeof info);
      std::memcpy(infog, id.infog, sizeof infog);
      std::memcpy(rinfo, id.rinfo, sizeof rinfo);
      std::memcpy(rinfog, id.rinfog, sizeof rinfog);
    }
    void RestoreInto(DMUMPS_STRUC_C* id) const {
      std::memcpy(id->info, info, sizeof info);
      std::memcpy(id->infog, infog, sizeof infog);
      std::memcpy(id->rinfo, rinfo, sizeof rinfo);
      std::memcpy(id->rinfog, rinfog, sizeof rinfog);
    }
  };

  struct Analysed {
    AnalysisKey key;
    AnalysisOutputs outputs;
  };
  struct Kept {
    DMUMPS_STRUC_C id;  ///< the instance (MUMPS's Fortran side is keyed by id.instance_number)
    Analysed analysis;
  };
  int max_kept = 4;
  long analyses = 0, shared = 0;
  std::unordered_map<DMUMPS_STRUC_C*, Analysed> live;  ///< Ipopt's instances with an analysis
  std::deque<Kept> kept;                                ///< oldest first

  /// An analysis that reads the pattern alone (ipopt_solver.h): ICNTL(6) = 0, ICNTL(8) = 0,
  /// ICNTL(7) ≠ 1, ICNTL(12) ≤ 1, ICNTL(5) = 0 (assembled), ICNTL(18) = 0 (centralised),
  /// ICNTL(19) = 0 (no Schur complement), ICNTL(22) = 0 (in core), PAR = 1, no PERM_IN.
  static bool Shareable(const DMUMPS_STRUC_C& id) {
    const MUMPS_INT* c = id.icntl;
    return id.par == 1 && id.perm_in == nullptr && id.irn != nullptr && id.jcn != nullptr &&
           id.n > 0 && id.nz > 0 && c[5] == 0 && c[7] == 0 && c[6] != 1 && c[11] >= 0 &&
           c[11] <= 1 && c[4] == 0 && c[17] == 0 && c[18] == 0 && c[21] == 0;
  }
  static AnalysisKey KeyOf(const DMUMPS_STRUC_C& id) {
    AnalysisKey k;
    k.sym = id.sym, k.par = id.par, k.n = id.n, k.nz = id.nz;
    k.irn.assign(id.irn, id.irn + id.nz);
    k.jcn.assign(id.jcn, id.jcn + id.nz);
    k.icntl.assign(id.icntl, id.icntl + 60);
    k.cntl.assign(id.cntl, id.cntl + 15);
    return k;
  }
  static void End(DMUMPS_STRUC_C* id) {
    id->job = -2;
    id->irn = id->jcn = nullptr;
    id->a = id->rhs = nullptr;
    RealDmumps()(id);
  }
  /// Ipopt is done with `id` (job −2, or it is about to be replaced): keep it when it holds an
  /// analysis, else end it.
  void Release(DMUMPS_STRUC_C* id) {
    const auto it = live.find(id);
    if (it == live.end()) {
      id->job = -2;
      RealDmumps()(id);
      return;
    }
    Kept k{*id, std::move(it->second)};
    live.erase(it);
    k.id.irn = k.id.jcn = nullptr;  // Ipopt's arrays: about to be freed
    k.id.a = k.id.rhs = nullptr;
    kept.push_back(std::move(k));
    while (static_cast<int>(kept.size()) > max_kept) {
      End(&kept.front().id);
      kept.pop_front();
    }
  }
  void Call(DMUMPS_STRUC_C* id) {
    switch (id->job) {
      case -1:
        live.erase(id);
        RealDmumps()(id);
        return;
      case -2:
        Release(id);
        return;
      case 1:
        Analyse(id);
        return;
      case 2:
      case 3:
      case 5:
        RealDmumps()(id);
        return;
      default:  // jobs that analyse among other things (4, 6), or others: not shared
        live.erase(id);
        RealDmumps()(id);
        return;
    }
  }
  void Analyse(DMUMPS_STRUC_C* id) {
    if (!Shareable(*id)) {
      live.erase(id);
      ++analyses;
      RealDmumps()(id);
      return;
    }
    AnalysisKey key = KeyOf(*id);
    const auto it = live.find(id);
    if (it != live.end() && it->second.key == key) {  // the same instance, the same pattern
      it->second.outputs.RestoreInto(id);
      ++shared;
      return;
    }
    for (auto k = kept.begin(); k != kept.end(); ++k) {
      if (!(k->analysis.key == key)) continue;
      // Hand Ipopt the kept instance with Ipopt's own inputs; Ipopt's fresh one is released.
      const DMUMPS_STRUC_C mine = *id;
      Kept adopted = std::move(*k);
      kept.erase(k);
      Release(id);
      *id = adopted.id;
      id->job = mine.job, id->sym = mine.sym, id->par = mine.par;
      id->comm_fortran = mine.comm_fortran;
      std::memcpy(id->icntl, mine.icntl, sizeof id->icntl);
      std::memcpy(id->cntl, mine.cntl, sizeof id->cntl);
      id->n = mine.n, id->nz = mine.nz, id->nnz = mine.nnz;
      id->irn = mine.irn, id->jcn = mine.jcn, id->a = mine.a, id->rhs = mine.rhs;
      id->nrhs = mine.nrhs, id->lrhs = mine.lrhs;
      adopted.analysis.outputs.RestoreInto(id);
      live.insert_or_assign(id, std::move(adopted.analysis));
      ++shared;
      return;
    }
    ++analyses;
    RealDmumps()(id);
    if (id->info[0] >= 0)
      live.insert_or_assign(id, Analysed{std::move(key), AnalysisOutputs(*id)});
    else
      live.erase(id);
  }
};

namespace {
long SessionShared() { return current_session ? current_session->shared : 0; }
}  // namespace

IpoptSession::IpoptSession(int max_kept) : state_(new State) {
  state_->max_kept = std::max(1, max_kept);
}

IpoptSession::~IpoptSession() {
  for (State::Kept& k : state_->kept) State::End(&k.id);
  delete state_;
}

IpoptSession::Scope::Scope(IpoptSession& session) : outer_(current_session) {
  current_session = session.state_;
}

IpoptSession::Scope::~Scope() { current_session = outer_; }

long IpoptSession::analyses() const { return state_->analyses; }
long IpoptSession::shared() const { return state_->shared; }

IpoptStatisticsRecorder::IpoptStatisticsRecorder() : outer_(current_recorder) {
  current_recorder = this;
}

IpoptStatisticsRecorder::~IpoptStatisticsRecorder() { current_recorder = outer_; }

IpoptStatisticsRecorder* IpoptStatisticsRecorder::Current() { return current_recorder; }

IpoptSolveStatistics IpoptStatisticsRecorder::Total() const {
  IpoptSolveStatistics t;
  for (const IpoptSolveStatistics& s : solves_) {
    t.status = s.status;
    t.iterations += s.iterations;
    t.overall_cpu_s += s.overall_cpu_s, t.overall_wall_s += s.overall_wall_s;
    t.initialize_cpu_s += s.initialize_cpu_s, t.initialize_wall_s += s.initialize_wall_s;
    t.symbolic_cpu_s += s.symbolic_cpu_s, t.symbolic_wall_s += s.symbolic_wall_s;
    t.numeric_cpu_s += s.numeric_cpu_s, t.numeric_wall_s += s.numeric_wall_s;
    t.backsolve_cpu_s += s.backsolve_cpu_s, t.backsolve_wall_s += s.backsolve_wall_s;
    t.function_wall_s += s.function_wall_s;
    t.symbolic_count += s.symbolic_count, t.numeric_count += s.numeric_count;
    t.symbolic_shared += s.symbolic_shared;
    if (s.pivot_order_used >= 0) t.pivot_order_used = s.pivot_order_used;
    t.factor_doubles = std::max(t.factor_doubles, s.factor_doubles);
    t.factor_integers = std::max(t.factor_integers, s.factor_integers);
  }
  return t;
}

}  // namespace invoc::solvers

// invoc's dmumps_c (IpoptSession, ipopt_solver.h): Ipopt's calls to MUMPS come here when the
// executable exports this definition; without a current session they go straight to MUMPS.
extern "C" void dmumps_c(DMUMPS_STRUC_C* id) {
  invoc::solvers::IpoptSession::State* s = invoc::solvers::current_session;
  if (!s) {
    invoc::solvers::RealDmumps()(id);
    return;
  }
  s->Call(id);
}

bool invoc::solvers::IpoptSession::Active() {
  return dlsym(RTLD_DEFAULT, "dmumps_c") == reinterpret_cast<void*>(&dmumps_c);
}
