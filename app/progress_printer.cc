// The command line's progress lines (see progress_printer.h).
#include "app/progress_printer.h"

#include <cstdlib>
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

void ProgressPrinter::FlushRepeats() {
  if (repeat_first_ < 0) return;
  char buf[96];
  if (repeat_first_ == repeat_last_)
    std::snprintf(buf, sizeof buf, "%6ld   the same point as evaluation %ld", repeat_first_, evaluation_);
  else
    std::snprintf(buf, sizeof buf, "%6ld–%ld   the same point as evaluation %ld", repeat_first_,
                  repeat_last_, evaluation_);
  repeat_first_ = repeat_last_ = -1;
  Line(buf);
}

void ProgressPrinter::Flush() {
  if (pending_) PrintIteration(last_);
  pending_ = false;
  FlushRepeats();
}

void ProgressPrinter::OnStage(const std::string& stage, const std::string& detail) {
  if (stage == "evaluation") {
    // "%6d %14.6e  w1 w2 …": the number, then D and the weights as printed.
    char* end = nullptr;
    const long k = std::strtol(detail.c_str(), &end, 10);
    const std::string text = end ? std::string(end) : detail;
    if (evaluation_ >= 0 && text == evaluation_text_) {
      if (repeat_first_ < 0) repeat_first_ = k;
      repeat_last_ = k;
      return;
    }
    Flush();
    evaluation_ = k;
    evaluation_text_ = text;
    Line(detail);
    return;
  }
  Flush();
  evaluation_ = -1;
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
