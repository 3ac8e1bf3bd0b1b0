// The command line's progress lines (see progress_printer.h).
#include "app/progress_printer.h"

#include <utility>

namespace invoc::app {

ProgressPrinter::ProgressPrinter() : ProgressPrinter(Options{}) {}
ProgressPrinter::ProgressPrinter(Options options) : options_(std::move(options)) {
  if (options_.iteration_every < 1) options_.iteration_every = 1;
}
ProgressPrinter::~ProgressPrinter() = default;

void ProgressPrinter::Line(const std::string& text) {
  std::fprintf(options_.out, "%s\n", text.c_str());
  std::fflush(options_.out);
}

void ProgressPrinter::PrintIteration(const solvers::IterationInfo& it) {
  std::fprintf(options_.out, "%6d%c %15.8e %11.3e %11.3e\n", it.iteration,
               it.restoration ? 'r' : ' ', it.objective, it.inf_pr, it.inf_du);
  std::fflush(options_.out);
}

void ProgressPrinter::Flush() {
  if (pending_) PrintIteration(last_);
  pending_ = false;
}

void ProgressPrinter::OnStage(const std::string&, const std::string& detail) {
  Flush();
  if (!detail.empty()) Line(detail);
}

bool ProgressPrinter::OnIteration(const solvers::IterationInfo& info) {
  last_ = info;
  pending_ = info.iteration % options_.iteration_every != 0;
  if (!pending_) PrintIteration(info);
  return true;
}

void ProgressPrinter::OnRun(const pipeline::RunEvent& run) {
  Flush();
  if (!run.detail.empty()) Line(run.detail);
}

void ProgressPrinter::OnWarning(const std::string& text) {
  if (!options_.print_warnings) return;
  Flush();
  Line("warning: " + text);
}

}  // namespace invoc::app
