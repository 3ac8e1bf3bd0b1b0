// Limits in the lower level as a user meets them (examples/limits/): a recording whose elbow runs
// at its velocity limit, identified by every method with the limit in the lower level, and by
// kkt without it. The weights, the limits report and the warnings are the properties asserted;
// the truth (0.6, 0.3, 0.1) is that of the solve file the recording came from.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "pipeline/identify.h"
#include "pipeline/identify_input.h"
#include "tests/pipeline/load_problem.h"

namespace invoc::pipeline {
namespace {

const std::string kExamples = testing::SourcePath("examples/limits/");
const std::vector<double> kTruth = {0.6, 0.3, 0.1};

double L1(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - b[i]);
  return s;
}

const formulation::LimitUse* ElbowVelocity(const IdentifyResult& r) {
  for (const formulation::LimitUse& u : r.limits.limits)
    if (u.kind == "velocity" && u.name == "elbow") return &u;
  return nullptr;
}

IdentifyResult IdentifyExample(const std::string& file, const std::string& method) {
  const IdentifyInput in = LoadIdentifyInput(kExamples + file, method);
  IdentifyOptions options;
  options.file = file;
  return Identify(in, options);
}

class LimitsEveryMethod : public ::testing::TestWithParam<std::string> {};

TEST_P(LimitsEveryMethod, RecoversTheWeightsWithTheLimitActive) {
  const IdentifyResult r = IdentifyExample("identify-elbow-velocity.yaml", GetParam());
  ASSERT_TRUE(r.converged) << r.report.status << ": " << r.report.message;
  // N = 40 against the recording's N = 60: the limit is kept at the nodes only, which costs
  // ~0.01 in L1 here; 0.05 is the recovery the issue asks for.
  EXPECT_LE(L1(r.weights, kTruth), 0.05);
  EXPECT_LT(r.rmsd_mm, 0.1);
  const formulation::LimitUse* elbow = ElbowVelocity(r);
  ASSERT_NE(elbow, nullptr);
  EXPECT_TRUE(elbow->in_lower_level);
  EXPECT_GT(elbow->active_nodes, 0);
  EXPECT_EQ(elbow->violated_nodes, 0);
  EXPECT_EQ(r.limits.num_violated(), 0);
  if (GetParam() == "nested-gradient") {
    // The elbow limit binds with a multiplier far from 0 (kkt's S-stationary point has no
    // biactive pair): strict complementarity holds at the result, the hypergradient there is
    // the implicit function's derivative, and no fallback was needed.
    const MethodFigure* at = r.method_figures.Find("hypergradient.at_result");
    ASSERT_NE(at, nullptr);
    EXPECT_EQ(at->text, "two-sided");
    const MethodFigure* fallback = r.method_figures.Find("hypergradient.fallback");
    ASSERT_NE(fallback, nullptr);
    EXPECT_EQ(fallback->kind, MethodFigure::Kind::kNull);
    EXPECT_TRUE(r.method_warnings.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, LimitsEveryMethod,
                         ::testing::Values("kkt", "nested", "nested-gradient"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(LimitsUseCase, TheMethodsAgree) {
  const IdentifyResult kkt = IdentifyExample("identify-elbow-velocity.yaml", "kkt");
  const IdentifyResult nested = IdentifyExample("identify-elbow-velocity.yaml", "nested");
  // Both solve the same bilevel problem to Ipopt's and NLopt's tolerances (1e-10, ftol 1e-8).
  EXPECT_LE(L1(kkt.weights, nested.weights), 1e-3);
}

TEST(LimitsUseCase, KktReportsTheRelaxationAndConfirmsItsPoint) {
  const IdentifyResult r = IdentifyExample("identify-elbow-velocity.yaml", "kkt");
  ASSERT_TRUE(r.converged);
  const MethodFigure* tau = r.method_figures.Find("mpcc.final_relaxation");
  ASSERT_NE(tau, nullptr);
  const MethodFigure* biactive = r.method_figures.Find("mpcc.biactive_pairs");
  ASSERT_NE(biactive, nullptr);
  EXPECT_EQ(biactive->integer, 0);
  const MethodFigure* type = r.method_figures.Find("mpcc.stationarity_type");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->text, "S");  // no biactive pair: S-stationary by definition
  const MethodFigure* moved = r.method_figures.Find("verification.hand_rmsd_mm");
  ASSERT_NE(moved, nullptr);
  // The forward re-solve at the identified weights lands on the KKT point's motion: far below
  // the 0.1 mm at which it would warn.
  EXPECT_LT(moved->number, 0.01);
  EXPECT_TRUE(r.method_warnings.empty());
}

TEST(LimitsUseCase, WithoutTheLimitInTheLowerLevelTheAnswerIsWrongAndSaysSo) {
  const IdentifyResult r = IdentifyExample("identify-elbow-velocity-unbounded.yaml", "kkt");
  ASSERT_TRUE(r.converged);
  // Today's answer: four times the recovery tolerance away from the truth, a plateau the
  // unconstrained motion cannot make (RMSD of millimetres instead of hundredths).
  EXPECT_GT(L1(r.weights, kTruth), 0.2);
  EXPECT_GT(r.rmsd_mm, 1.0);
  const formulation::LimitUse* elbow = ElbowVelocity(r);
  ASSERT_NE(elbow, nullptr);
  EXPECT_FALSE(elbow->in_lower_level);
  EXPECT_GT(elbow->violated_nodes, 0);
  bool warned = false;
  for (const std::string& w : r.warnings)
    warned |= w.find("elbow exceeds its velocity limit 1.05 rad/s") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace invoc::pipeline
