// The work budget of one invoc process: how much memory (bytes) and how many elementary steps
// (DTW cells, simulated samples × joints, ...) a workload computed from user numbers may plan
// for. Every size a user sets (intervals, rates, counts, windows, iterations) is turned into an
// estimate and checked here *before* anything is allocated, so that `settle: 3e7` or
// `--inits 2000000000` ends in a message, not in a crash or in swapping.
//
// The estimates are computed in double: a product of user numbers cannot overflow there (and
// 2^53 is far beyond any budget), so checking the estimate first also guards the size_t
// arithmetic of the allocation that follows. Where a size_t product is still needed, CheckedMul
// and CheckedAdd refuse to wrap.
//
// The limits are process-wide (set once by `invoc --max-memory` / `--max-work`, read by loaders
// and use cases); core knows nothing of what the work is, the caller names it in `what` and says
// how else to shrink it in `remedy` (a DTW window, a lower rate, fewer runs).
#ifndef INVOC_CORE_WORK_BUDGET_H_
#define INVOC_CORE_WORK_BUDGET_H_

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace invoc::core {

/// 2 GiB: the memory a workload may plan for unless `--max-memory` says otherwise. The
/// hostile-input tests run invoc under a 2 GiB address-space limit; real workloads of the
/// shipped examples stay below 300 MB.
inline constexpr double kDefaultMaxMemory = 2.0 * (1 << 30);
/// 2·10^11 elementary steps (DTW cells, controller samples × joints): at ~1 ns a step a few
/// minutes of one core. `--max-work` raises it.
inline constexpr double kDefaultMaxWork = 2e11;

/// The current limits (the defaults until set).
double MaxMemory();
double MaxWork();
/// Sets the limits (> 0); std::invalid_argument otherwise.
void SetMaxMemory(double bytes);
void SetMaxWork(double steps);

/// Parses a memory size: a number with an optional unit K, M, G, T (powers of 1024; "KiB",
/// "GB", "g" are accepted too) or B; "8G", "512M", "1.5GiB", "3000000000". Throws
/// std::invalid_argument with the reason for anything else (negative, zero, not finite).
double ParseMemorySize(const std::string& text);

/// "1.5 GiB", "300 MiB", "12 KiB", "100 B".
std::string FormatBytes(double bytes);

/// A workload beyond the budget. A std::length_error, so that code that already treats
/// "too large" as bad input (Resample, the fuzz targets) treats this the same.
class WorkBudgetError : public std::length_error {
 public:
  explicit WorkBudgetError(const std::string& message) : std::length_error(message) {}
};

/// Throws WorkBudgetError unless `bytes` ≤ MaxMemory():
///   "<what> needs about 3.1 GiB of memory (limit 2 GiB); <remedy>, or raise the limit with
///    --max-memory 4G"
/// `remedy` may be empty. A NaN or infinite estimate (an overflow of the user's numbers) is
/// beyond any limit: the message says so and gives the remedy, no --max-memory value.
void CheckMemory(double bytes, const std::string& what, const std::string& remedy = "");

/// The same for elementary steps against MaxWork() (the flag named is --max-work).
void CheckWork(double steps, const std::string& what, const std::string& remedy = "");

/// The message CheckMemory would throw, or "" when `bytes` is within the limit (for callers that
/// throw their own located error type).
std::string MemoryExcess(double bytes, const std::string& what, const std::string& remedy = "");
std::string WorkExcess(double steps, const std::string& what, const std::string& remedy = "");

/// a·b and a + b in size_t, or WorkBudgetError("<what>: size overflow") when they wrap.
std::size_t CheckedMul(std::size_t a, std::size_t b, const char* what);
std::size_t CheckedAdd(std::size_t a, std::size_t b, const char* what);

/// Bytes of a std::vector<double> of n elements as a heap block (malloc rounds to 16 and adds a
/// header); the unit of most estimates.
inline double VectorBytes(double n, double element_bytes = 8.0) {
  return n > 0 ? n * element_bytes + 32.0 : 0.0;
}

/// Bytes of a std::vector<std::vector<double>> of `outer` vectors of `inner` doubles filled by
/// push_back: each inner block, and the outer array with up to 2× slack from its doubling.
inline double NestedVectorBytes(double outer, double inner) {
  return outer * (2.0 * 24.0 + VectorBytes(inner)) + 32.0;
}

}  // namespace invoc::core

#endif  // INVOC_CORE_WORK_BUDGET_H_
