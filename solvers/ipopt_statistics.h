// Ipopt's own timing statistics and MUMPS's factor sizes, per solve, for benchmarks.
//
// Ipopt 3.11 times every phase of its algorithm whatever the options (TimingStatistics, the
// figures `print_timing_statistics yes` prints); MUMPS's interface reports, at Ipopt's
// J_DETAILED level of the J_LINEAR_ALGEBRA category, the ordering MUMPS actually used (INFOG(7):
// it falls back when the requested one is not built in) and after every numeric factorisation
// the space that holds the factors (INFO(9) doubles, INFO(10) integers), and at J_MOREDETAILED
// a line before and after each MUMPS call (numeric factorisations are timed from those). While an
// IpoptStatisticsRecorder lives on a thread, every IpoptSolver::Solve on that thread appends
// one IpoptSolveStatistics — through a method session, a homotopy or a bilevel loop alike —
// and listens to that journal category (only the category: the rest of Ipopt prints nothing).
#ifndef INVOC_SOLVERS_IPOPT_STATISTICS_H_
#define INVOC_SOLVERS_IPOPT_STATISTICS_H_

#include <string>
#include <vector>

namespace invoc::solvers {

/// One Ipopt solve, as Ipopt's TimingStatistics and the MUMPS interface saw it. Times are
/// seconds; CPU is the process's (user) CPU time, wall the elapsed time.
struct IpoptSolveStatistics {
  std::string status;
  int iterations = 0;
  double overall_cpu_s = 0.0, overall_wall_s = 0.0;        ///< OverallAlgorithm
  double initialize_cpu_s = 0.0, initialize_wall_s = 0.0;  ///< InitializeIterates (least-squares
                                                           ///< multipliers, first factorisation)
  double symbolic_cpu_s = 0.0, symbolic_wall_s = 0.0;      ///< LinearSystemSymbolicFactorization
  /// Numeric factorisations: LinearSystemFactorization where Ipopt times it; Ipopt 3.11's serial
  /// MUMPS interface does not (the timer stays 0), so invoc times MUMPS's job 2 between the
  /// interface's own J_MOREDETAILED lines "Calling/Done with MUMPS-2".
  double numeric_cpu_s = 0.0, numeric_wall_s = 0.0;
  double backsolve_cpu_s = 0.0, backsolve_wall_s = 0.0;    ///< LinearSystemBackSolve
  double function_wall_s = 0.0;  ///< invoc's callbacks (f, ∇f, g, J_g, ∇²L), measured by invoc
  int symbolic_count = 0;       ///< MUMPS analyses (journal lines), shared ones included
  /// Of those, analyses not run because a kept one of the same pattern was handed over
  /// (IpoptSession, solvers/ipopt_solver.h); their time is not in symbolic_*_s.
  int symbolic_shared = 0;
  int numeric_count = 0;        ///< MUMPS numeric factorisations (journal lines)
  int pivot_order_used = -1;    ///< INFOG(7) of the last analysis; −1: not reported (no MUMPS)
  long factor_doubles = 0;      ///< max over the factorisations of INFO(9)
  long factor_integers = 0;     ///< max over the factorisations of INFO(10)
  /// Bytes of the factors: 8 per double, 4 per integer (MUMPS's default 32-bit integers).
  double factor_bytes() const { return 8.0 * factor_doubles + 4.0 * factor_integers; }
};

/// Records every Ipopt solve of the calling thread while it lives (see the file comment).
/// Recorders nest: the innermost one records.
class IpoptStatisticsRecorder {
 public:
  IpoptStatisticsRecorder();
  ~IpoptStatisticsRecorder();
  IpoptStatisticsRecorder(const IpoptStatisticsRecorder&) = delete;
  IpoptStatisticsRecorder& operator=(const IpoptStatisticsRecorder&) = delete;

  const std::vector<IpoptSolveStatistics>& solves() const { return solves_; }
  /// The sum over the solves (times, counts, iterations); factor sizes are the maximum; the
  /// status and pivot order are the last solve's.
  IpoptSolveStatistics Total() const;

  /// The recorder of this thread (nullptr: none); for the Ipopt adapter.
  static IpoptStatisticsRecorder* Current();
  void Add(IpoptSolveStatistics s) { solves_.push_back(std::move(s)); }

 private:
  std::vector<IpoptSolveStatistics> solves_;
  IpoptStatisticsRecorder* outer_ = nullptr;
};

}  // namespace invoc::solvers

#endif  // INVOC_SOLVERS_IPOPT_STATISTICS_H_
