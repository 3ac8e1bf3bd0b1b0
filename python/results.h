// The result objects of the Python module: each holds the pipeline's result struct (and what its
// report/ writer needs besides) and shows it as plain attributes and numpy arrays; write(folder)
// writes the same files as the command line. use_cases.cc fills them, results.cc binds them.
#ifndef INVOC_PYTHON_RESULTS_H_
#define INVOC_PYTHON_RESULTS_H_

#include <memory>
#include <string>
#include <vector>

#include "dsl/pipeline_loader.h"
#include "dsl/source_loader.h"
#include "pipeline/cluster.h"
#include "pipeline/identify.h"
#include "pipeline/kitchen_pipeline.h"
#include "pipeline/solve.h"
#include "pipeline/sparsity.h"
#include "pipeline/sweep.h"
#include "pipeline/synthesize.h"
#include "pipeline/transfer.h"
#include "python/common.h"
#include "python/progress.h"
#include "report/sweep_result.h"

namespace invoc::python {

/// What every solving result carries besides its struct: the exception that stopped it.
struct Stoppable {
  py::object stopped_by = py::none();
};

struct MotionOut {
  formulation::Motion motion;
  std::vector<std::string> joints;
};

struct SolveOut : Stoppable {
  pipeline::SolveResult r;
  std::string file;
};

struct IdentifyOut : Stoppable {
  std::shared_ptr<const pipeline::IdentifyInput> input;
  pipeline::IdentifyResult r;
};

struct SweepOut : Stoppable {
  std::shared_ptr<const pipeline::IdentifyInput> input;
  pipeline::SweepResult r;
  report::SweepReportInfo info;
  std::vector<std::vector<double>> starts;
};

struct TransferOut : Stoppable {
  pipeline::TransferInput input;
  pipeline::TransferResult r;
  std::string file;
  double total_s = 0.0;
};

struct ClusterOut : Stoppable {
  pipeline::ClusterResult r;
  std::string file, title;
};

struct SynthOut : Stoppable {
  dsl::SynthFileSpec spec;
  pipeline::SynthesizeResult r;
  std::string file;
};

struct SparsityOut {
  pipeline::SparsityResult r;
  std::string file;
};

struct KitchenOut : Stoppable {
  dsl::PipelineFileSpec spec;
  pipeline::KitchenPipelineResult r;
  std::string file;
  std::vector<KitchenClusterFiles> files;
};

}  // namespace invoc::python

#endif  // INVOC_PYTHON_RESULTS_H_
