// The status vocabulary of every solve (result.json's "status", docs/formats.md): one small set
// of words shared by the Ipopt adapter, the nested NLopt loop, the duration search and the sweep,
// so that a user or a script reads the same word for the same outcome whichever command ran.
//
// Ipopt's ApplicationReturnStatus and NLopt's nlopt_result are mapped onto it by
// IpoptStatusWord / NloptStatusWord (the raw codes are ints here, so that no Ipopt or NLopt
// header leaks out of solvers/). Every word is in StatusVocabulary(); a test checks that the
// mappings only produce words of it and that docs/formats.md lists them all.
#ifndef INVOC_SOLVERS_SOLVE_STATUS_H_
#define INVOC_SOLVERS_SOLVE_STATUS_H_

#include <string>
#include <utility>
#include <vector>

namespace invoc::solvers {

namespace status {
inline constexpr const char* kSolved = "solved";
inline constexpr const char* kAcceptable = "acceptable";
inline constexpr const char* kMaximumIterations = "maximum_iterations";
inline constexpr const char* kMaximumEvaluations = "maximum_evaluations";
inline constexpr const char* kMaximumCpuTime = "maximum_cpu_time";
inline constexpr const char* kMaximumTime = "maximum_time";
inline constexpr const char* kRestorationFailed = "restoration_failed";
inline constexpr const char* kInfeasible = "infeasible";
inline constexpr const char* kStepFailed = "step_failed";
inline constexpr const char* kDiverging = "diverging";
inline constexpr const char* kInvalidNumber = "invalid_number";
inline constexpr const char* kEvaluationError = "evaluation_error";
inline constexpr const char* kUserStop = "user_stop";
inline constexpr const char* kLowerLevelFailed = "lower_level_failed";
inline constexpr const char* kFailed = "failed";
inline constexpr const char* kInvalidProblem = "invalid_problem";
inline constexpr const char* kInvalidOption = "invalid_option";
inline constexpr const char* kInternalError = "internal_error";
inline constexpr const char* kWorkerCrashed = "worker_crashed";
inline constexpr const char* kInterrupted = "interrupted";
}  // namespace status

/// Every status word with one sentence on what it means, in the order docs/formats.md lists them.
const std::vector<std::pair<std::string, std::string>>& StatusVocabulary();

/// True for the words of StatusVocabulary().
bool IsStatusWord(const std::string& word);

/// solved or acceptable: the returned point is a local solution (to the desired or to the
/// acceptable tolerance). Every other word means the point is only the solver's last iterate.
bool Converged(const std::string& word);

/// Ipopt's ApplicationReturnStatus (as its int value) → a status word and a sentence.
std::string IpoptStatusWord(int application_return_status, std::string* message = nullptr);

/// NLopt's nlopt_result (as its int value) → a status word and a sentence.
std::string NloptStatusWord(int nlopt_result, std::string* message = nullptr);

/// Ctrl-C and SIGTERM. InstallInterruptHandlers makes the first SIGINT or SIGTERM only set a
/// flag (async-signal-safe: one store to a lock-free std::atomic<int>, which every thread may
/// read), which every solve checks — Ipopt's intermediate callback once per iteration, the
/// nested methods' NLopt objective once per evaluation, a sweep's coordinator between runs —
/// and then stops with status "interrupted",
/// so that the command writes its last iterate or its finished runs. A second signal of either
/// kind ends the process at once (the default action: a stuck command can still be stopped).
/// Commands exit with 128 + the signal (130 for SIGINT, 143 for SIGTERM; docs/cli.md).
void InstallInterruptHandlers();
/// The signal that interrupted this process (SIGINT, SIGTERM), or 0.
int InterruptSignal();
/// InterruptSignal() != 0.
inline bool Interrupted() { return InterruptSignal() != 0; }
/// "SIGINT (Ctrl-C)", "SIGTERM", for messages.
std::string InterruptName(int signal);

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_SOLVE_STATUS_H_
