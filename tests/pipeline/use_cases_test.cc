// The solve, cluster, sparsity and synthesize use cases called in-process (pipeline/): what a
// front end other than the command line sees — result structs and observer events, no output.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "dsl/source_loader.h"
#include "dsl/yaml_error.h"
#include "pipeline/cluster.h"
#include "pipeline/solve.h"
#include "pipeline/sparsity.h"
#include "problems/tracking_source.h"
#include "solvers/solve_status.h"

namespace invoc::pipeline {
namespace {

const std::string kRoot = INVOC_SOURCE_DIR;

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

struct Loaded {
  dsl::ProblemSpec spec;
  formulation::ReachingSpec reaching;
};

Loaded Load(const std::string& file) {
  Loaded l;
  l.spec = dsl::LoadProblemFile(file);
  models::ArmModel model = dsl::LoadProblemModel(l.spec);
  dsl::CheckAgainstModel(l.spec, model);
  l.reaching = dsl::MakeReachingSpec(l.spec, std::move(model));
  return l;
}

TEST(PipelineSolve, PlanarReachSolvesWithOneStageAndEveryIteration) {
  const Loaded l = Load(kRoot + "/examples/planar-reach.yaml");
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
  const Loaded l = Load(kRoot + "/examples/planar-reach.yaml");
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
    const Loaded l = Load(kRoot + "/tests/data/golden/inputs/goal-far.yaml");
    Solve(l.spec, l.reaching);
    FAIL() << "no error";
  } catch (const dsl::InputError& e) {
    EXPECT_GT(e.line(), 0) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
  }
}

TEST(PipelineSolve, LocateBuildErrorPlacesAMessageAtItsKey) {
  const Loaded l = Load(kRoot + "/examples/planar-reach.yaml");
  ASSERT_TRUE(l.spec.goal.has_value());
  const dsl::InputError at_goal = LocateBuildError(l.spec, "task.goal: out of reach");
  const dsl::InputError goal = l.spec.ErrorAt(l.spec.goal->where, "");
  const dsl::InputError root = l.spec.ErrorAt(l.spec.root_where, "");
  ASSERT_NE(goal.line(), root.line());  // the goal's map is not the file's first line
  EXPECT_EQ(at_goal.line(), goal.line());
  EXPECT_EQ(at_goal.column(), goal.column());
  EXPECT_EQ(at_goal.message(), "task.goal: out of reach");
  const dsl::InputError at_root = LocateBuildError(l.spec, "something else");
  EXPECT_EQ(at_root.line(), root.line());
  EXPECT_EQ(at_root.message(), "something else");
}

TEST(PipelineCluster, TheShippedSetGivesAPartitionAndOneRepresentativePerCluster) {
  const dsl::ClusterFileSpec spec =
      dsl::LoadClusterFile(kRoot + "/data/synthetic-kitchen/cluster.yaml");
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
  dsl::ClusterFileSpec spec = dsl::LoadClusterFile(kRoot + "/data/synthetic-kitchen/cluster.yaml");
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
  const std::string file = kRoot + "/examples/planar-reach.yaml";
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
  const Loaded l = Load(file);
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
}

}  // namespace
}  // namespace invoc::pipeline
