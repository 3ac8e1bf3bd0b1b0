// The identification-method registry (pipeline/method_registry.h): the built-in methods and
// their option tables, option validation, and a method registered by the test itself
// (tests/pipeline/test_method.h: a pattern search over the simplex around the real forward
// solve) run in-process through pipeline::Identify on a synthetic planar problem.
#include "pipeline/method_registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "pipeline/identify.h"
#include "tests/pipeline/test_method.h"

namespace invoc::pipeline {
namespace {

/// The message of the std::invalid_argument `f` throws ("" when it throws none).
template <class F>
std::string InvalidArgument(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool Contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(MethodRegistry, BuiltinMethodsAndTheirOptionTables) {
  const std::vector<std::string> names = MethodNames();
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(names[0], "kkt");
  EXPECT_EQ(names[1], "nested");
  EXPECT_EQ(names[2], "nested-gradient");
  const MethodInfo* kkt = FindMethod("kkt");
  ASSERT_NE(kkt, nullptr);
  EXPECT_TRUE(kkt->options.empty());
  EXPECT_EQ(kkt->count_word, "iterations");
  EXPECT_FALSE(kkt->solves_lower_level);
  const MethodInfo* nested = FindMethod("nested");
  ASSERT_NE(nested, nullptr);
  EXPECT_EQ(nested->count_word, "evaluations");
  EXPECT_TRUE(nested->solves_lower_level);
  ASSERT_EQ(nested->options.size(), 3u);
  const MethodOption& evaluations = nested->options[1];
  EXPECT_EQ(evaluations.name, "max_evaluations");
  EXPECT_EQ(evaluations.type, OptionType::kInteger);
  EXPECT_EQ(evaluations.default_value.number, 300);  // identify.max_evaluations' default
  EXPECT_EQ(evaluations.min, 1);
  EXPECT_EQ(evaluations.max, 1000000);
  EXPECT_EQ(FindMethod("no-such-method"), nullptr);
}

TEST(MethodRegistry, ResolveFillsDefaultsAndKeepsGivenValues) {
  const MethodOptions o = ResolveMethodOptions("nested-gradient", {{"max_evaluations", 40}});
  EXPECT_EQ(OptionInteger(o, "max_evaluations"), 40);
  EXPECT_EQ(OptionText(o, "nlopt_algorithm"), "");
  EXPECT_EQ(OptionNumber(o, "max_time"), 0.0);
  EXPECT_TRUE(ResolveMethodOptions("kkt", {}).empty());
  // From an identify block: max_time < 0 (absent) is passed as 0, "none".
  dsl::IdentifySpec id;
  id.nlopt_algorithm = "LN_COBYLA";
  id.max_evaluations = 12;
  const MethodOptions from_spec = MethodOptionsFromSpec("nested", id);
  EXPECT_EQ(OptionText(from_spec, "nlopt_algorithm"), "LN_COBYLA");
  EXPECT_EQ(OptionInteger(from_spec, "max_evaluations"), 12);
  EXPECT_EQ(OptionNumber(from_spec, "max_time"), 0.0);
  EXPECT_TRUE(MethodOptionsFromSpec("kkt", id).empty());
}

TEST(MethodRegistry, OptionValidation) {
  std::string e = InvalidArgument([] { ResolveMethodOptions("nested", {{"no_such", 1}}); });
  EXPECT_TRUE(Contains(e, "unknown option 'no_such'")) << e;
  EXPECT_TRUE(Contains(e, "max_evaluations")) << e;  // the known ones are listed
  e = InvalidArgument([] { ResolveMethodOptions("kkt", {{"max_evaluations", 5}}); });
  EXPECT_TRUE(Contains(e, "unknown option 'max_evaluations'")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"max_evaluations", 0}}); });
  EXPECT_TRUE(Contains(e, "0 is out of range [1, 1000000]")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"max_evaluations", 1000001}}); });
  EXPECT_TRUE(Contains(e, "out of range")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"max_evaluations", 2.5}}); });
  EXPECT_TRUE(Contains(e, "whole number")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"max_time", -1.0}}); });
  EXPECT_TRUE(Contains(e, "out of range")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"max_time", "ten"}}); });
  EXPECT_TRUE(Contains(e, "must be a number")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"nlopt_algorithm", 3.0}}); });
  EXPECT_TRUE(Contains(e, "must be a text")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("nested", {{"nlopt_algorithm", "LN_NOPE"}}); });
  EXPECT_TRUE(Contains(e, "'LN_NOPE' is not one of")) << e;
  e = InvalidArgument([] { ResolveMethodOptions("bogus", {}); });
  EXPECT_TRUE(Contains(e, "unknown identification method 'bogus'")) << e;
  EXPECT_TRUE(Contains(e, "kkt, nested, nested-gradient")) << e;
}

TEST(MethodRegistry, RegistrationIsChecked) {
  MethodInfo twice = FindMethod("kkt") ? *FindMethod("kkt") : MethodInfo{};
  std::string e = InvalidArgument([&] { RegisterMethod(twice); });
  EXPECT_TRUE(Contains(e, "already registered")) << e;
  MethodInfo bad;
  bad.name = "bad-default";
  bad.make = FindMethod("kkt")->make;
  MethodOption o;
  o.name = "steps";
  o.type = OptionType::kInteger;
  o.default_value = 0;
  o.min = 1;
  bad.options = {o};
  e = InvalidArgument([&] { RegisterMethod(bad); });
  EXPECT_TRUE(Contains(e, "the default of option steps")) << e;
  EXPECT_EQ(FindMethod("bad-default"), nullptr);
  MethodInfo nameless;
  nameless.make = bad.make;
  EXPECT_FALSE(InvalidArgument([&] { RegisterMethod(nameless); }).empty());
}

/// Counts the events Identify sends.
class CountingObserver : public Observer {
 public:
  int iterations = 0, stages = 0;
  bool OnIteration(const solvers::IterationInfo&) override {
    ++iterations;
    return true;
  }
  void OnStage(const std::string&, const std::string&) override { ++stages; }
};

// The test's own method, registered at run time and reached through the one dispatch point
// that `invoc identify` uses, recovers the weights of a synthetic planar reach (the recording is
// the forward optimum at known weights, on the problem's own grid, compared at equal times).
// Tolerance: the search ends when no move ±h(e_i − e_j) with h = min_step = 1e-4 lowers D. D is
// smooth with its minimum 0 at the true weights, and on this problem the simplex condition
// number of the identifiability report is ~2 (examples/identify-planar.yaml prints 2.02), so a
// point where no step of 1e-4 improves is within a few 1e-4 of the minimum; 2e-3 is a margin of
// ten over that, and far below the grid's spacing 0.1 that the first phase alone would give.
TEST(MethodRegistry, ARegisteredMethodRecoversKnownWeightsThroughIdentify) {
  testing::RegisterSimplexSearchMethod();
  ASSERT_NE(FindMethod(testing::kSimplexSearch), nullptr);
  const std::vector<double> truth = {0.55, 0.27, 0.18};  // off the 0.1 grid
  const IdentifyInput input = testing::SyntheticPlanarInput(truth, testing::kSimplexSearch);
  IdentifyOptions options;
  options.file = "synthetic-planar";
  CountingObserver observer;
  const IdentifyResult r = Identify(input, options, observer);
  EXPECT_EQ(r.method, testing::kSimplexSearch);
  EXPECT_EQ(r.count_word, "evaluations");
  EXPECT_EQ(r.report.status, "solved") << r.report.message;
  EXPECT_TRUE(r.converged);
  ASSERT_EQ(r.weights.size(), truth.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR(r.weights[i], truth[i], 2e-3) << r.terms[i];
    sum += r.weights[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);  // the search stays on the simplex
  // The motion at those weights reproduces the recording to well under a millimetre (the grid
  // point nearest the truth is ~1 mm off: single terms are several mm off, identify-planar.yaml).
  EXPECT_LT(r.rmsd_mm, 0.1);
  const MethodFigure* evaluations = r.method_figures.Find("evaluations");
  ASSERT_NE(evaluations, nullptr);
  EXPECT_EQ(evaluations->integer, r.report.iterations);
  EXPECT_GT(evaluations->integer, 66);  // the 66 points of the 0.1 grid over 3 terms, then more
  EXPECT_EQ(observer.iterations, evaluations->integer - 1);  // every trial after the start
  EXPECT_GE(observer.stages, 3);  // the header lines
  EXPECT_EQ(r.single_term_rmsd_mm.size(), truth.size());

  // A bad option of the caller's is refused before anything is solved.
  IdentifyOptions bad = options;
  bad.method_options["min_step"] = 0.0;
  const std::string e = InvalidArgument([&] { Identify(input, bad); });
  EXPECT_TRUE(Contains(e, "method simplex-search: option min_step 0 is out of range")) << e;
}

}  // namespace
}  // namespace invoc::pipeline
