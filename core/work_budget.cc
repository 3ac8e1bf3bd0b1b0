#include "core/work_budget.h"

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace invoc::core {
namespace {

// Set once by the command line before any work starts; atomics so that a sweep's threads may
// read them without a data race.
std::atomic<double> g_max_memory{kDefaultMaxMemory};
std::atomic<double> g_max_work{kDefaultMaxWork};

/// The smallest whole number of GiB (or MiB below 1 GiB) ≥ bytes, as a --max-memory value.
std::string SuggestedLimit(double bytes) {
  const double gib = double(1 << 30), mib = double(1 << 20);
  char buf[64];
  if (bytes < gib)
    std::snprintf(buf, sizeof buf, "%.0fM", std::ceil(bytes / mib));
  else if (bytes < 1e6 * gib)
    std::snprintf(buf, sizeof buf, "%.0fG", std::ceil(bytes / gib));
  else
    std::snprintf(buf, sizeof buf, "%.3gG", bytes / gib);
  return buf;
}

std::string Steps(double steps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", steps);
  return buf;
}

}  // namespace

double MaxMemory() { return g_max_memory.load(std::memory_order_relaxed); }
double MaxWork() { return g_max_work.load(std::memory_order_relaxed); }

void SetMaxMemory(double bytes) {
  if (!(bytes > 0) || !std::isfinite(bytes))
    throw std::invalid_argument("the memory limit must be a positive size");
  g_max_memory.store(bytes, std::memory_order_relaxed);
}

void SetMaxWork(double steps) {
  if (!(steps > 0) || !std::isfinite(steps))
    throw std::invalid_argument("the work limit must be a positive number");
  g_max_work.store(steps, std::memory_order_relaxed);
}

double ParseMemorySize(const std::string& text) {
  const char* s = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s) throw std::invalid_argument("'" + text + "' is not a size (e.g. 8G, 512M)");
  std::string unit;
  for (; *end; ++end)
    if (!std::isspace(static_cast<unsigned char>(*end)))
      unit += static_cast<char>(std::toupper(static_cast<unsigned char>(*end)));
  double scale = 0;
  if (unit.empty() || unit == "B") scale = 1;
  else if (unit == "K" || unit == "KB" || unit == "KIB") scale = 1024.0;
  else if (unit == "M" || unit == "MB" || unit == "MIB") scale = 1024.0 * 1024;
  else if (unit == "G" || unit == "GB" || unit == "GIB") scale = 1024.0 * 1024 * 1024;
  else if (unit == "T" || unit == "TB" || unit == "TIB") scale = 1024.0 * 1024 * 1024 * 1024;
  else
    throw std::invalid_argument("'" + text + "': unknown unit '" + unit +
                                "' (allowed: B, K, M, G, T)");
  const double bytes = v * scale;
  if (!(bytes >= 1) || !std::isfinite(bytes))
    throw std::invalid_argument("'" + text + "' is not a positive size");
  return bytes;
}

std::string FormatBytes(double bytes) {
  static const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  double v = bytes;
  while (v >= 1024 && u < 6) v /= 1024, ++u;
  char buf[48];
  if (!std::isfinite(bytes) || v >= 1024)
    std::snprintf(buf, sizeof buf, "%.3g B", bytes);
  else
    std::snprintf(buf, sizeof buf, v < 10 && u > 0 ? "%.1f %s" : "%.0f %s", v, kUnits[u]);
  return buf;
}

namespace {

/// An estimate that is NaN or infinite came from user numbers whose product overflowed (or from
/// an infinite one): no limit would do, so the message says what to shrink, not what to raise.
std::string OverflowExcess(const std::string& what, const char* kind, const std::string& remedy) {
  return what + " needs an amount of " + kind +
         " that overflows the numbers given (the estimate is not finite)" +
         (remedy.empty() ? "" : "; " + remedy);
}

}  // namespace

std::string MemoryExcess(double bytes, const std::string& what, const std::string& remedy) {
  const double limit = MaxMemory();
  if (bytes <= limit) return "";
  if (!std::isfinite(bytes)) return OverflowExcess(what, "memory", remedy);
  return what + " needs about " + FormatBytes(bytes) + " of memory (limit " +
         FormatBytes(limit) + "); " + (remedy.empty() ? "" : remedy + ", or ") +
         "raise the limit with --max-memory " + SuggestedLimit(bytes);
}

std::string WorkExcess(double steps, const std::string& what, const std::string& remedy) {
  const double limit = MaxWork();
  if (steps <= limit) return "";
  if (!std::isfinite(steps)) return OverflowExcess(what, "work", remedy);
  return what + " needs about " + Steps(steps) + " steps (limit " + Steps(limit) + ", --max-work); " +
         (remedy.empty() ? "" : remedy + ", or ") + "raise the limit with --max-work " +
         Steps(std::ceil(steps));
}

void CheckMemory(double bytes, const std::string& what, const std::string& remedy) {
  const std::string m = MemoryExcess(bytes, what, remedy);
  if (!m.empty()) throw WorkBudgetError(m);
}

void CheckWork(double steps, const std::string& what, const std::string& remedy) {
  const std::string m = WorkExcess(steps, what, remedy);
  if (!m.empty()) throw WorkBudgetError(m);
}

std::size_t CheckedMul(std::size_t a, std::size_t b, const char* what) {
  std::size_t r = 0;
  if (__builtin_mul_overflow(a, b, &r)) throw WorkBudgetError(std::string(what) + ": size overflow");
  return r;
}

std::size_t CheckedAdd(std::size_t a, std::size_t b, const char* what) {
  std::size_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) throw WorkBudgetError(std::string(what) + ": size overflow");
  return r;
}

}  // namespace invoc::core
