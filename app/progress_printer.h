// The command line's pipeline::Observer: renders a use case's events as the terminal lines the
// commands have always printed.
//   OnStage      the detail text as it is (one or more lines); nothing when it is empty.
//                A nested method's "evaluation" lines ("%6d D weights") that repeat the
//                previous evaluation's D and weights exactly (NLopt re-evaluating its last point
//                as it stops) are held and printed as one line "  a–b   the same point as
//                evaluation k" before the next event or by Flush()
//   OnIteration  every `iteration_every`-th Ipopt iteration as
//                  "%6d%c %15.8e %11.3e %11.3e" (iteration, 'r' in restoration, objective,
//                  inf_pr, inf_du), and the solve's last iteration when it was not printed:
//                  that one is printed by the next event or by Flush()
//   OnRun        the run's detail line, when it has one
//   OnWarning    "warning: TEXT", unless `print_warnings` is off (a command whose summary
//                lists the result's warnings at its own place)
// Lines go to `out` (stdout by default) and are flushed at once.
#ifndef INVOC_APP_PROGRESS_PRINTER_H_
#define INVOC_APP_PROGRESS_PRINTER_H_

#include <cstdio>
#include <string>

#include "pipeline/observer.h"

namespace invoc::app {

class ProgressPrinter : public pipeline::Observer {
 public:
  struct Options {
    std::FILE* out = stdout;
    int iteration_every = 5;     ///< print iterations 0, k, 2k, ... (and the last); ≥ 1
    bool print_warnings = true;  ///< print OnWarning at once
  };

  ProgressPrinter();
  explicit ProgressPrinter(Options options);
  ~ProgressPrinter() override;

  void OnStage(const std::string& stage, const std::string& detail) override;
  bool OnIteration(const solvers::IterationInfo& info) override;
  void OnRun(const pipeline::RunEvent& run) override;
  void OnWarning(const std::string& text) override;

  /// Prints the last iteration received if it has not been printed (the end of a solve).
  void Flush();

 private:
  void Line(const std::string& text);
  void PrintIteration(const solvers::IterationInfo& info);
  void FlushRepeats();

  Options options_;
  solvers::IterationInfo last_;
  bool pending_ = false;  ///< last_ has not been printed
  // The last printed evaluation line's number and text after it; the held repeats of it.
  long evaluation_ = -1;
  std::string evaluation_text_;
  long repeat_first_ = -1, repeat_last_ = -1;
};

}  // namespace invoc::app

#endif  // INVOC_APP_PROGRESS_PRINTER_H_
