// The joint identification of several recordings (see joint_identify_run.h).
#include "app/joint_identify_run.h"

#include <chrono>

#include "pipeline/joint_identify.h"
#include "report/identify_result.h"

namespace invoc::app {

IdentifyRunSummary RunJointIdentification(const std::vector<pipeline::IdentifyInput>& inputs,
                                          const std::vector<std::string>& names,
                                          int representative, const IdentifyRunOptions& ro) {
  pipeline::JointIdentifyOptions options;
  options.file = ro.file;
  options.names = names;
  options.representative = representative;
  options.started = ro.started;
  const pipeline::JointIdentifyResult r = pipeline::JointIdentify(inputs, options);
  report::WriteJointIdentifyResult(ro.out, inputs, r);

  IdentifyRunSummary summary;
  summary.status = r.report.status;
  summary.converged = r.converged;
  summary.terms = r.terms;
  summary.weights = r.weights;
  summary.rmsd_mm = r.rmsd_mm;
  summary.iterations = r.report.iterations;
  summary.total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - ro.started).count();
  summary.result = report::JointIdentifyResultJson(inputs, r);
  return summary;
}

}  // namespace invoc::app
