#include "pipeline/observer.h"

namespace invoc::pipeline {

Observer::~Observer() = default;
void Observer::OnStage(const std::string&, const std::string&) {}
bool Observer::OnIteration(const solvers::IterationInfo&) { return true; }
void Observer::OnRun(const RunEvent&) {}
void Observer::OnWarning(const std::string&) {}

Observer& SilentObserver() {
  static Observer silent;
  return silent;
}

}  // namespace invoc::pipeline
