#include "solvers/solve_status.h"

#include <IpReturnCodes.hpp>
#include <nlopt.h>

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <csignal>

namespace invoc::solvers {

const std::vector<std::pair<std::string, std::string>>& StatusVocabulary() {
  namespace s = status;
  static const std::vector<std::pair<std::string, std::string>> words = {
      {s::kSolved, "converged to the desired tolerance"},
      {s::kAcceptable,
       "converged to the acceptable (not the desired) tolerance, or NLopt stopped by round-off"},
      {s::kMaximumIterations, "the iteration limit (max_iter, --max-iter) was reached"},
      {s::kMaximumEvaluations,
       "the nested methods' limit of outer evaluations (identify.max_evaluations) was reached"},
      {s::kMaximumCpuTime, "the CPU-time limit of a solve (solver.max_cpu_time) was reached"},
      {s::kMaximumTime,
       "the wall-clock limit (solver.max_wall_time, identify.max_time, --max-time) was reached"},
      {s::kRestorationFailed, "Ipopt's feasibility restoration phase failed"},
      {s::kInfeasible, "the problem appears locally infeasible"},
      {s::kStepFailed, "no usable step: the search direction became too small, or the step "
                       "computation failed"},
      {s::kDiverging, "the iterates diverge"},
      {s::kInvalidNumber, "a function returned NaN or inf where Ipopt could not recover (e.g. "
                          "at the starting point)"},
      {s::kEvaluationError,
       "a function evaluation or a callback threw an exception (its text is in message)"},
      {s::kUserStop, "the progress callback asked to stop"},
      {s::kLowerLevelFailed, "bilevel methods: the lower-level problem did not converge"},
      {s::kFailed, "NLopt gave up without a more specific reason"},
      {s::kInvalidProblem, "the problem is malformed (sizes, too few degrees of freedom)"},
      {s::kInvalidOption, "an Ipopt option is unknown or its value is invalid"},
      {s::kInternalError, "the solver failed internally (an exception inside it, out of memory)"},
      {s::kWorkerCrashed,
       "sweeps: the worker process died (a signal, or exited) while it ran this start"},
      {s::kInterrupted,
       "stopped by SIGINT (Ctrl-C) or SIGTERM; the files show the last iterate"},
  };
  return words;
}

bool IsStatusWord(const std::string& word) {
  const auto& v = StatusVocabulary();
  return std::any_of(v.begin(), v.end(), [&](const auto& p) { return p.first == word; });
}

bool Converged(const std::string& word) {
  return word == status::kSolved || word == status::kAcceptable;
}

std::string IpoptStatusWord(int code, std::string* message) {
  using A = Ipopt::ApplicationReturnStatus;
  namespace s = status;
  std::string word, text;
  switch (static_cast<A>(code)) {
    case A::Solve_Succeeded: word = s::kSolved, text = "optimal solution found"; break;
    case A::Solved_To_Acceptable_Level:
      word = s::kAcceptable, text = "solved to the acceptable (not the desired) tolerance";
      break;
    case A::Feasible_Point_Found:
      word = s::kAcceptable, text = "a feasible point was found (square problem)";
      break;
    case A::Infeasible_Problem_Detected:
      word = s::kInfeasible, text = "the problem appears locally infeasible";
      break;
    case A::Search_Direction_Becomes_Too_Small:
      word = s::kStepFailed, text = "the search direction became too small";
      break;
    case A::Error_In_Step_Computation:
      word = s::kStepFailed, text = "error in the step computation (singular KKT system?)";
      break;
    case A::Diverging_Iterates: word = s::kDiverging, text = "the iterates diverge"; break;
    case A::User_Requested_Stop: word = s::kUserStop, text = "stopped by the progress callback"; break;
    case A::Maximum_Iterations_Exceeded:
      word = s::kMaximumIterations, text = "the iteration limit (max_iter) was reached";
      break;
    case A::Maximum_CpuTime_Exceeded:
      word = s::kMaximumCpuTime, text = "the CPU-time limit (max_cpu_time) was reached";
      break;
    case A::Restoration_Failed:
      word = s::kRestorationFailed, text = "the feasibility restoration phase failed";
      break;
    case A::Not_Enough_Degrees_Of_Freedom:
      word = s::kInvalidProblem, text = "more equality constraints than variables";
      break;
    case A::Invalid_Problem_Definition:
      word = s::kInvalidProblem, text = "the problem definition is invalid";
      break;
    case A::Invalid_Option: word = s::kInvalidOption, text = "an Ipopt option is invalid"; break;
    case A::Invalid_Number_Detected:
      word = s::kInvalidNumber,
      text = "a function returned NaN or inf where Ipopt could not recover";
      break;
    case A::Unrecoverable_Exception:
      word = s::kInternalError, text = "Ipopt raised an unrecoverable exception";
      break;
    case A::NonIpopt_Exception_Thrown:
      word = s::kInternalError, text = "an exception was thrown inside Ipopt";
      break;
    case A::Insufficient_Memory: word = s::kInternalError, text = "not enough memory"; break;
    case A::Internal_Error: word = s::kInternalError, text = "Ipopt internal error"; break;
    default:
      word = s::kInternalError, text = "unknown Ipopt status " + std::to_string(code);
      break;
  }
  if (message) *message = text;
  return word;
}

std::string NloptStatusWord(int code, std::string* message) {
  namespace s = status;
  std::string word, text;
  switch (static_cast<nlopt_result>(code)) {
    case NLOPT_SUCCESS: word = s::kSolved, text = "converged"; break;
    case NLOPT_STOPVAL_REACHED: word = s::kSolved, text = "the stop value was reached"; break;
    case NLOPT_FTOL_REACHED: word = s::kSolved, text = "converged (ftol_abs)"; break;
    case NLOPT_XTOL_REACHED: word = s::kSolved, text = "converged (xtol_rel)"; break;
    case NLOPT_MAXEVAL_REACHED:
      word = s::kMaximumEvaluations, text = "the evaluation limit was reached";
      break;
    case NLOPT_MAXTIME_REACHED: word = s::kMaximumTime, text = "the time limit was reached"; break;
    case NLOPT_ROUNDOFF_LIMITED:
      word = s::kAcceptable, text = "round-off errors limited progress";
      break;
    case NLOPT_FORCED_STOP: word = s::kUserStop, text = "forced stop"; break;
    case NLOPT_OUT_OF_MEMORY: word = s::kInternalError, text = "out of memory"; break;
    case NLOPT_INVALID_ARGS: word = s::kInvalidProblem, text = "invalid arguments"; break;
    case NLOPT_FAILURE: word = s::kFailed, text = "generic failure"; break;
    default: word = s::kFailed, text = "unknown NLopt result " + std::to_string(code); break;
  }
  if (message) *message = text;
  return word;
}

namespace {

/// Read by every solving thread (sweep threads, NLopt and Ipopt callbacks) and written by the
/// handler: a volatile sig_atomic_t is only safe between a handler and its own thread; a
/// lock-free atomic is both race-free across threads and async-signal-safe.
std::atomic<int> interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the interrupt flag is set in a signal handler: it must be lock-free");

extern "C" void OnInterrupt(int sig) {
  if (interrupt_signal.load() != 0) {
    // The second signal: the default action, now (signal() and raise() are async-signal-safe).
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  interrupt_signal.store(sig);
}

}  // namespace

void InstallInterruptHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnInterrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // reads and writes go on; poll() still returns EINTR
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

int InterruptSignal() { return interrupt_signal.load(); }

std::string InterruptName(int signal) {
  if (signal == SIGINT) return "SIGINT (Ctrl-C)";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

}  // namespace invoc::solvers
