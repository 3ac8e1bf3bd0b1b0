// The sparsity use case: where the non-zeros of the forward NLP and of its KKT single-level
// reformulation come from (per block kind and per block of rows and variables), the augmented
// system Ipopt factorises and its fill-in and flop count under the AMD, COLAMD, SYMAMD, METIS and
// nested-dissection orderings (solvers/sparsity_report.h), for each case (intervals, scheme).
//
// An identify file gives both problems as `invoc identify` builds them. A solve file gives its
// forward problem, and the KKT problem of identifying its own reference motion (the distance of
// its identify block, else path): the patterns do not depend on the data. Never prints, never
// writes files: report/sparsity_result.h writes result.json, sparsity.csv and the spy plots.
#ifndef INVOC_PIPELINE_SPARSITY_H_
#define INVOC_PIPELINE_SPARSITY_H_

#include <chrono>
#include <string>
#include <vector>

#include "core/transcription.h"
#include "pipeline/identify_input.h"
#include "pipeline/observer.h"
#include "solvers/sparsity_report.h"

namespace invoc::pipeline {

/// What a sparsity analysis starts from: an identify file's input, or a solve file's forward
/// problem with the distance and fit of its identify block (defaults where absent).
struct SparsityInput {
  IdentifyInput input;
  bool identify_file = false;  ///< the file has a `source:`
};

/// Loads an identify file (pipeline::LoadIdentifyInput) or a solve file. Throws dsl::InputError
/// (FILE:LINE:COL) and problems::DataError (a recording).
SparsityInput LoadSparsityInput(const std::string& file);

struct SparsityCase {
  int intervals = 50;
  core::Scheme scheme = core::Scheme::kTrapezoidal;
};

struct SparsityOptions {
  std::vector<SparsityCase> cases;  ///< empty: the file's own intervals and scheme
  bool orderings = true;            ///< false: count non-zeros only, no symbolic factorisations
  /// Start of the whole job (loading included), for SparsityResult::total_s.
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

struct SparsityCaseResult {
  SparsityCase c;
  solvers::SparsityReport forward;  ///< name "forward"
  solvers::SparsityReport kkt;      ///< name "kkt"
};

struct SparsityResult {
  std::string status = "ok";  ///< an analysis has no solver to fail
  std::string model;          ///< the model's name
  bool identify_file = false;
  formulation::Distance distance = formulation::Distance::kPath;
  std::vector<SparsityCaseResult> cases;  ///< in the order of SparsityOptions::cases
  double total_s = 0.0;  ///< from SparsityOptions::started to the end of Sparsity()
  std::vector<std::string> warnings;  ///< none today; also sent to Observer::OnWarning
};

/// An observer of a sparsity analysis: the events of every observer, and each case as it is done.
class SparsityObserver : public Observer {
 public:
  virtual void OnSparsityCase(const SparsityCaseResult& c);
};

/// Analyses `input` for every case. Events: OnSparsityCase per case, in order. Throws
/// dsl::InputError at the file's root when a case's problem cannot be built (the cases before it
/// have been reported).
SparsityResult Sparsity(const SparsityInput& input, const SparsityOptions& options,
                        SparsityObserver& observer);
SparsityResult Sparsity(const SparsityInput& input, const SparsityOptions& options = {});

}  // namespace invoc::pipeline

#endif  // INVOC_PIPELINE_SPARSITY_H_
