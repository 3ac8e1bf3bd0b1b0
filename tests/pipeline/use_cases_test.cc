// The solve, cluster, sparsity and synthesize use cases called in-process (pipeline/): what a
// front end other than the command line sees — result structs and observer events, no output.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/key_error.h"
#include "dsl/problem_loader.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"
#include "pipeline/cluster.h"
#include "pipeline/identify.h"
#include "pipeline/identify_input.h"
#include "pipeline/solve.h"
#include "pipeline/sparsity.h"
#include "problems/tracking_source.h"
#include "solvers/solve_status.h"
#include "tests/pipeline/load_problem.h"

namespace invoc::pipeline {
namespace {

/// Counts the events; stops the solve at iteration `stop_at` when ≥ 0.
class Recorder : public Observer {
 public:
  explicit Recorder(int stop_at = -1) : stop_at_(stop_at) {}
  void OnStage(const std::string& stage, const std::string& detail) override {
    stages.push_back(stage);
    details.push_back(detail);
  }
  bool OnIteration(const solvers::IterationInfo& info) override {
    iterations.push_back(info.iteration);
    return stop_at_ < 0 || info.iteration < stop_at_;
  }
  std::vector<std::string> stages, details;
  std::vector<int> iterations;

 private:
  int stop_at_;
};

using testing::LoadedProblem;
using testing::LoadForwardProblem;
using testing::SourcePath;

TEST(PipelineSolve, PlanarReachSolvesWithOneStageAndEveryIteration) {
  const LoadedProblem l = LoadForwardProblem(SourcePath("examples/planar-reach.yaml"));
  Recorder rec;
  const SolveResult r = Solve(l.spec, l.reaching, {}, rec);
  EXPECT_EQ(r.status, solvers::status::kSolved);
  EXPECT_TRUE(r.solved());
  ASSERT_EQ(rec.stages.size(), 1u);
  EXPECT_EQ(rec.stages[0], "solve");
  EXPECT_EQ(rec.details[0].rfind("model ", 0), 0u) << rec.details[0];
  // Ipopt reports iterations 0..n: one event each.
  ASSERT_EQ(static_cast<int>(rec.iterations.size()), r.iterations + 1);
  EXPECT_EQ(rec.iterations.back(), r.iterations);
  // One motion node per interval end, each with every active joint.
  EXPECT_EQ(static_cast<int>(r.motion.t.size()), r.intervals + 1);
  EXPECT_EQ(r.motion.q.front().size(), r.joint_names.size());
  EXPECT_EQ(r.terms.size(), r.weights.size());
  EXPECT_NEAR(std::accumulate(r.weights.begin(), r.weights.end(), 0.0), 1.0, 1e-12);
  EXPECT_EQ(r.term_values.size(), r.terms.size());
  EXPECT_GE(r.timing.total_s, r.timing.setup_s);
}

TEST(PipelineSolve, AnObserverStopsTheSolveAsAStatus) {
  const LoadedProblem l = LoadForwardProblem(SourcePath("examples/planar-reach.yaml"));
  Recorder rec(/*stop_at=*/2);
  const SolveResult r = Solve(l.spec, l.reaching, {}, rec);
  EXPECT_EQ(r.status, solvers::status::kUserStop);
  EXPECT_FALSE(r.solved());
  EXPECT_EQ(rec.iterations.back(), 2);
  // The last iterate's motion is there all the same.
  EXPECT_EQ(static_cast<int>(r.motion.t.size()), r.intervals + 1);
}

TEST(PipelineSolve, AnUnreachableGoalIsALocatedInputError) {
  // dsl::MakeReachingSpec resolves the postures while loading, Solve builds the problem: either
  // way the error is a dsl::InputError at a line of the file, never a bare invalid_argument.
  try {
    const LoadedProblem l = LoadForwardProblem(SourcePath("tests/data/golden/inputs/goal-far.yaml"));
    Solve(l.spec, l.reaching);
    FAIL() << "no error";
  } catch (const dsl::InputError& e) {
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
  }
}

TEST(PipelineSolve, LocateBuildErrorPlacesAMessageAtItsKey) {
  const LoadedProblem l = LoadForwardProblem(SourcePath("examples/planar-reach.yaml"));
  ASSERT_TRUE(l.spec.goal.has_value());
  const dsl::InputError at_goal =
      LocateBuildError(l.spec, core::KeyError("task.goal", "task.goal: out of reach"));
  const dsl::InputError goal = l.spec.ErrorAt(l.spec.goal->where, "");
  const dsl::InputError root = l.spec.ErrorAt(l.spec.root_where, "");
  ASSERT_NE(goal.line(), root.line());  // the goal's map is not the file's first line
  EXPECT_EQ(at_goal.line(), goal.line());
  EXPECT_EQ(at_goal.column(), goal.column());
  EXPECT_EQ(at_goal.message(), "task.goal: out of reach");
  const dsl::InputError at_root =
      LocateBuildError(l.spec, std::invalid_argument("something else"));
  EXPECT_EQ(at_root.line(), root.line());
  EXPECT_EQ(at_root.message(), "something else");
}

TEST(PipelineCluster, TheShippedSetGivesAPartitionAndOneRepresentativePerCluster) {
  const dsl::ClusterFileSpec spec =
      dsl::LoadClusterFile(SourcePath("data/synthetic-kitchen/cluster.yaml"));
  std::vector<problems::NamedRecording> motions = problems::LoadTrackingSource(spec.tracking);
  const std::size_t n = motions.size();
  ClusterOptions options;
  options.threads = 2;
  Recorder rec;
  const ClusterResult r = Cluster(spec, std::move(motions), options, rec);
  EXPECT_EQ(r.motions.size(), n);
  ASSERT_GE(r.k(), 2);
  EXPECT_EQ(r.k_chosen_by, "silhouette");
  EXPECT_EQ(r.clusters.labels.size(), n);
  EXPECT_EQ(std::accumulate(r.clusters.sizes.begin(), r.clusters.sizes.end(), 0),
            static_cast<int>(n));
  EXPECT_EQ(static_cast<int>(r.representatives.size()), r.k());
  EXPECT_EQ(r.options.threads, 2);
  EXPECT_EQ(rec.stages, (std::vector<std::string>{"dtw", "cluster"}));
  // The matrix is symmetric with a zero diagonal.
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(r.clusters.distances(i, i), 0.0);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_EQ(r.clusters.distances(i, j), r.clusters.distances(j, i));
  }
}

TEST(PipelineCluster, TooFewMotionsOrTooLargeAKAreInputErrorsBeforeAnyDtw) {
  dsl::ClusterFileSpec spec = dsl::LoadClusterFile(SourcePath("data/synthetic-kitchen/cluster.yaml"));
  std::vector<problems::NamedRecording> motions = problems::LoadTrackingSource(spec.tracking);
  Recorder rec;
  try {
    Cluster(spec, {motions.front()}, {}, rec);
    FAIL() << "no error";
  } catch (const dsl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clustering needs at least 2"), std::string::npos);
  }
  spec.cluster.k = static_cast<int>(motions.size()) + 1;
  EXPECT_THROW(Cluster(spec, motions, {}, rec), dsl::InputError);
  EXPECT_TRUE(rec.stages.empty());
}

TEST(PipelineSparsity, ASolveFileGivesTheForwardNlpOfTheSolve) {
  const std::string file = SourcePath("examples/planar-reach.yaml");
  const SparsityInput input = LoadSparsityInput(file);
  EXPECT_FALSE(input.identify_file);
  SparsityOptions options;
  options.orderings = false;
  options.solves = false;  // the solver settings: sparsity_settings_test.cc
  options.cases = {{10, core::Scheme::kTrapezoidal}, {20, core::Scheme::kTrapezoidal}};
  const SparsityResult r = Sparsity(input, options);
  ASSERT_EQ(r.cases.size(), 2u);
  EXPECT_EQ(r.cases[0].forward.name, "forward");
  EXPECT_EQ(r.cases[0].kkt.name, "kkt");
  // The forward NLP at the file's own intervals is the one the solve builds.
  const LoadedProblem l = LoadForwardProblem(file);
  SparsityOptions own;
  own.orderings = false;
  own.solves = false;
  const SparsityResult mine = Sparsity(input, own);
  ASSERT_EQ(mine.cases.size(), 1u);
  const SolveResult s = Solve(l.spec, l.reaching);
  EXPECT_EQ(mine.cases[0].forward.variables, s.report.nlp.variables);
  EXPECT_EQ(mine.cases[0].forward.constraints, s.report.nlp.constraints);
  // Twice the intervals, more variables; the KKT NLP is larger than the forward one.
  EXPECT_GT(r.cases[1].forward.variables, r.cases[0].forward.variables);
  EXPECT_GT(r.cases[0].kkt.variables, r.cases[0].forward.variables);
  // Kept per case: the patterns binned for the spy plots, not the patterns. At N = 10 every
  // side is under core::kSpyCells, so a cell is one entry: the Jacobian's cells are its nnz
  // entries, within its rows × cols; the full patterns are released.
  for (const SparsityCaseResult& c : r.cases) {
    const core::PatternCells& j = c.forward_spy.jacobian;
    EXPECT_EQ(j.span, 1);
    EXPECT_EQ(j.rows, c.forward.constraints);
    EXPECT_EQ(j.cols, c.forward.variables);
    EXPECT_EQ(static_cast<long>(j.nnz), c.forward.jacobian_nnz);
    EXPECT_EQ(static_cast<long>(j.cells.size()), c.forward.jacobian_nnz);
    for (const core::PatternCells::Cell& e : j.cells) {
      ASSERT_EQ(e.count, 1);
      ASSERT_LT(e.row, j.rows);
      ASSERT_LT(e.col, j.cols);
    }
    EXPECT_TRUE(c.kkt_spy.augmented.mirrored);
    EXPECT_EQ(c.kkt_spy.augmented.rows, c.kkt.kkt.dimension);
    EXPECT_EQ(c.forward.jacobian.nnz() + c.forward.hessian.nnz() + c.forward.kkt.pattern.nnz() +
                  c.kkt.jacobian.nnz() + c.kkt.hessian.nnz() + c.kkt.kkt.pattern.nnz(),
              0u);
  }
}

TEST(PipelineIdentify, ATumKitchenReachIsNamedByItsSegment) {
  // tests/data/sources/kitchen-reach.yaml takes reach 0 of data/synthetic-kitchen/poses.csv,
  // segmented by labels.csv: its first run of right-hand "Reaching" is instances 10 to 39
  // (rows 11–40 of labels.csv), a segment named "10-39" (problems/tum_kitchen.h).
  const IdentifyInput in = LoadIdentifyInput(SourcePath("tests/data/sources/kitchen-reach.yaml"));
  const std::string named = "data/synthetic-kitchen/poses.csv segment 10-39";
  ASSERT_GE(in.recording_name.size(), named.size()) << in.recording_name;
  EXPECT_EQ(in.recording_name.substr(in.recording_name.size() - named.size()), named);
  EXPECT_EQ(in.recording_name.rfind(in.spec.source->file, 0), 0u) << in.recording_name;
  // result.json's recording.file (report/identify_result.cc) is the result's recording_name.
  const IdentifyResult r = Identify(in, {});
  EXPECT_EQ(r.recording_name, in.recording_name);
  // A trajectory CSV is one recording: its name is the file alone.
  const IdentifyInput csv = LoadIdentifyInput(SourcePath("examples/identify-planar.yaml"));
  EXPECT_EQ(csv.recording_name, csv.spec.source->file);
}

}  // namespace
}  // namespace invoc::pipeline
