// The sweep use case in-process (pipeline/sweep.h): the test's own identification method
// (tests/pipeline/test_method.h, "simplex-search", registered at run time) reached through the
// registry by the sweep's forked workers, from several starts, against the single identify of
// the same input (pipeline::Identify); and the caller's journal protocol — each finished run a
// record (OnSweepRecord) and an event (OnRun), the runs given back as `finished` skipped.
#include "pipeline/sweep.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "pipeline/identify.h"
#include "solvers/sweep.h"
#include "tests/pipeline/test_method.h"

namespace invoc::pipeline {
namespace {

/// Keeps what a journal would: the records, in the order they came, and the events.
class RecordingObserver : public SweepObserver {
 public:
  std::vector<solvers::SweepRun> records;
  std::vector<RunEvent> events;
  int progress = 0;
  void OnSweepRecord(const solvers::SweepRun& run) override { records.push_back(run); }
  void OnSweepProgress(const solvers::SweepProgress&) override { ++progress; }
  void OnRun(const RunEvent& run) override {
    // The record comes first: a journal holds the run before anyone is told it finished.
    EXPECT_FALSE(records.empty());
    if (!records.empty()) {
      EXPECT_EQ(records.back().index, run.index);
    }
    events.push_back(run);
  }
};

// Starts: the three vertices and the centre. The search evaluates its start and then the whole
// 0.1 grid of the simplex (test_method.h), keeping a point only when it is strictly better; the
// vertices are grid points and the centre is the single identify's own start (equal initial
// weights), and none of them is better than the grid point nearest the truth — so every run
// continues the pattern search from the same point as the single identify, with the same
// forward solves in the same order (a solve depends only on its weights: Ipopt from the lower
// level's initial guess). Its weights are therefore the single identify's exactly, whichever
// worker process ran it (the search's moves are discrete, and the noise in D's last digits,
// below, does not change which trial is better); the truth is recovered to 2e-3 as in
// method_registry_test.cc.
TEST(PipelineSweep, ARegisteredMethodReachesTheSingleIdentifyWeightsFromEveryStart) {
  testing::RegisterSimplexSearchMethod();
  const std::vector<double> truth = {0.55, 0.27, 0.18};
  const IdentifyInput input = testing::SyntheticPlanarInput(truth, testing::kSimplexSearch);
  IdentifyOptions identify_options;
  identify_options.file = "synthetic-planar";
  const IdentifyResult single = Identify(input, identify_options, SilentObserver());
  ASSERT_TRUE(single.converged) << single.report.status << ": " << single.report.message;
  ASSERT_EQ(single.weights.size(), truth.size());

  std::vector<std::vector<double>> starts =
      solvers::SweepStarts(solvers::SweepInit::kVertices, 3, 3, 1);
  starts.push_back(input.initial_weights);
  SweepOptions options;
  options.workers = 2;  // forked worker processes, as `invoc sweep --jobs 2`
  RecordingObserver observer;
  const SweepResult r = Sweep(input, starts, options, observer);

  EXPECT_TRUE(r.root);
  EXPECT_EQ(r.status, "solved") << r.message;
  EXPECT_EQ(r.total, 4);
  EXPECT_EQ(r.done, 4);
  EXPECT_EQ(r.succeeded, 4);
  EXPECT_EQ(r.completed, 4);
  EXPECT_EQ(r.resumed, 0);
  EXPECT_EQ(r.workers, 2);
  EXPECT_EQ(r.terms.size(), truth.size());
  ASSERT_EQ(r.runs.size(), 4u);
  for (const solvers::SweepRun& run : r.runs) {
    SCOPED_TRACE("run " + std::to_string(run.index));
    EXPECT_EQ(run.status, "solved") << run.message;
    EXPECT_TRUE(run.success);
    EXPECT_EQ(run.attempts, 1);
    EXPECT_EQ(run.initial_weights, starts[run.index]);
    EXPECT_EQ(run.final_weights, single.weights);
    EXPECT_EQ(run.iterations, single.report.iterations);
    // D and the RMSD are those of the same weights' forward solve, which repeats only to its
    // last digits: three runs of the pre-re-cut CLI's sweep of examples/identify-reach.yaml
    // gave one start's D differing by up to 6e-12 relative. 1e-9 relative is the margin.
    EXPECT_NEAR(run.objective, single.report.objective, 1e-9 * single.report.objective);
    EXPECT_NEAR(run.rmsd_mm, single.rmsd_mm, 1e-9 * single.rmsd_mm);
    ASSERT_EQ(run.final_weights.size(), truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_NEAR(run.final_weights[i], truth[i], 2e-3);
  }
  // One solution, all four runs in it, its weights the single identify's.
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_EQ(r.solutions[0].runs, (std::vector<int>{0, 1, 2, 3}));
  for (std::size_t i = 0; i < truth.size(); ++i)
    EXPECT_NEAR(r.solutions[0].weights[i], single.weights[i], 1e-15);
  // The journal's side: one record and one event per run, nothing else.
  ASSERT_EQ(observer.records.size(), 4u);
  ASSERT_EQ(observer.events.size(), 4u);
  std::map<int, int> seen;
  for (const RunEvent& e : observer.events) {
    ++seen[e.index];
    EXPECT_EQ(e.total, 4);
    EXPECT_EQ(e.status, "solved");
    EXPECT_FALSE(e.detail.empty());
  }
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_GE(observer.progress, 1 + 4 + 4);  // the start, each run started, each run finished
  EXPECT_TRUE(r.has_nlp);
  EXPECT_GT(r.nlp.variables, 0);

  // Resumed: the first two records given back are skipped, the other two run again and reach
  // the same weights; the result holds all four.
  SweepOptions resume = options;
  for (const solvers::SweepRun& run : observer.records)
    if (run.index < 2) resume.finished.push_back(run);
  RecordingObserver again;
  const SweepResult r2 = Sweep(input, starts, resume, again);
  EXPECT_EQ(r2.status, "solved") << r2.message;
  EXPECT_EQ(r2.resumed, 2);
  EXPECT_EQ(r2.completed, 2);
  EXPECT_EQ(r2.done, 4);
  ASSERT_EQ(again.records.size(), 2u);
  for (const solvers::SweepRun& run : again.records) {
    EXPECT_GE(run.index, 2);
    EXPECT_EQ(run.final_weights, single.weights);
  }
}

// A finished run that is not of this sweep (another start at its index) is refused before
// anything runs; a bad method option is refused too.
TEST(PipelineSweep, FinishedRunsOfAnotherSweepAndBadOptionsAreRefused) {
  testing::RegisterSimplexSearchMethod();
  const IdentifyInput input = testing::SyntheticPlanarInput({0.55, 0.27, 0.18},
                                                            testing::kSimplexSearch);
  const std::vector<std::vector<double>> starts =
      solvers::SweepStarts(solvers::SweepInit::kVertices, 3, 2, 1);
  SweepOptions options;
  solvers::SweepRun foreign;
  foreign.index = 1;
  foreign.initial_weights = {0.2, 0.3, 0.5};
  foreign.status = "solved";
  foreign.success = true;
  options.finished = {foreign};
  RecordingObserver observer;
  EXPECT_THROW(Sweep(input, starts, options, observer), std::runtime_error);
  EXPECT_TRUE(observer.records.empty());

  SweepOptions bad;
  bad.method_options["min_step"] = 0.0;
  EXPECT_THROW(Sweep(input, starts, bad, observer), std::invalid_argument);
  EXPECT_TRUE(observer.records.empty());
}

}  // namespace
}  // namespace invoc::pipeline
