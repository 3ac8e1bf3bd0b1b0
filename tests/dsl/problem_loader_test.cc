// Problem files: valid files parse to the expected spec; each kind of bad input is an InputError
// at the right FILE:LINE:COL (1-based, as yaml-cpp's 0-based marks + 1).
#include "dsl/problem_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dsl/problem_schema.h"

namespace invoc::dsl {
namespace {

const std::string kData = std::string(INVOC_SOURCE_DIR) + "/tests/data/problems/";

/// Parses `text` as "test.yaml" and returns the error it must raise.
InputError ParseError(const std::string& text) {
  try {
    ParseProblem(text, "test.yaml", kData);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, 0, "");
}

/// The error of parsing + checking against the model + making the ReachingSpec.
InputError BuildError(const std::string& text) {
  try {
    const ProblemSpec spec = ParseProblem(text, "test.yaml", kData);
    models::ArmModel model = LoadProblemModel(spec);
    CheckAgainstModel(spec, model);
    MakeReachingSpec(spec, model);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, 0, "");
}

void ExpectAt(const InputError& e, int line, int column, const std::string& fragment) {
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.column(), column) << e.what();
  EXPECT_NE(e.message().find(fragment), std::string::npos)
      << "'" << e.what() << "' lacks '" << fragment << "'";
  // what() is exactly what the CLI prints.
  EXPECT_EQ(std::string(e.what()), "test.yaml:" + std::to_string(line) + ":" +
                                       std::to_string(column) + ": " + e.message());
}

const char* const kPlanar = R"(model: planar-2link
discretization: { intervals: 10, duration: 1.0 }
task:
  start: { q: [0.3, 1.9] }
  goal:  { q: [0.9, 1.2] }
)";

TEST(ProblemLoader, FullFileParsesToTheExpectedSpec) {
  const ProblemSpec spec = LoadProblemFile(kData + "full.yaml");
  EXPECT_EQ(spec.model, "human-arm");
  EXPECT_NE(spec.model_path.find("human-arm.yaml"), std::string::npos);
  ASSERT_EQ(spec.parameters.count("body_mass"), 1u);
  EXPECT_EQ(spec.parameters.at("body_mass"), 80.0);
  EXPECT_EQ(spec.intervals, 30);
  EXPECT_EQ(spec.scheme, core::Scheme::kHermiteSimpson);
  ASSERT_TRUE(spec.duration.has_value());
  EXPECT_EQ(*spec.duration, 0.8);
  ASSERT_TRUE(spec.start && spec.goal);
  EXPECT_EQ(spec.start->q, (std::vector<double>{0.3, 0.2, 0.0, 1.4, 0.0}));
  EXPECT_TRUE(spec.goal->is_position());
  EXPECT_EQ(spec.goal->position, (std::vector<double>{0.40, -0.16, -0.05}));
  EXPECT_EQ(spec.goal->point, "hand");
  ASSERT_EQ(spec.costs.size(), 2u);
  EXPECT_EQ(spec.costs[0].name, "hand_jerk");
  EXPECT_EQ(spec.costs[1].name, "planar_hand_jerk");
  EXPECT_EQ(spec.costs[1].options.String("axes"), "xz");  // list form [x, z]
  EXPECT_EQ(spec.costs[1].options.String("point"), "hand");  // registry default filled in
  EXPECT_FALSE(spec.costs[0].reference.has_value());        // 'auto'
  ASSERT_TRUE(spec.costs[1].reference.has_value());
  EXPECT_EQ(*spec.costs[1].reference, 2.5);
  EXPECT_EQ(spec.Weights(), (std::vector<double>{0.7, 0.3}));
  EXPECT_EQ(spec.regularization, 1e-7);
  EXPECT_TRUE(spec.joint_bounds);
  EXPECT_FALSE(spec.velocity_bounds);
  EXPECT_EQ(spec.solver.ipopt.at("tol"), "1.0e-9");
  EXPECT_EQ(spec.solver.ipopt.at("mu_strategy"), "adaptive");
  EXPECT_EQ(spec.solver.max_iter, 200);
  EXPECT_EQ(spec.solver.max_cpu_time, 30.0);
  EXPECT_FALSE(spec.source.has_value());
  EXPECT_FALSE(spec.identify.has_value());

  // The ReachingSpec and solver options carry the same values.
  const models::ArmModel model = LoadProblemModel(spec);
  EXPECT_EQ(model.parameters.at("body_mass"), 80.0);  // the override reached the model
  CheckAgainstModel(spec, model);
  const formulation::ReachingSpec r = MakeReachingSpec(spec, model);
  EXPECT_EQ(r.model.name, "human-arm");
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_EQ(r.terms[0].weight, 0.7);
  EXPECT_EQ(r.terms[1].weight, 0.3);
  EXPECT_EQ(r.terms[1].options.String("axes"), "xz");
  EXPECT_EQ(r.terms[1].reference, std::optional<double>(2.5));
  EXPECT_EQ(r.start.q.size(), 5u);
  EXPECT_TRUE(r.goal.is_position());
  EXPECT_EQ(r.duration, 0.8);
  EXPECT_EQ(r.intervals, 30);
  EXPECT_EQ(r.scheme, core::Scheme::kHermiteSimpson);
  EXPECT_EQ(r.regularization, 1e-7);
  EXPECT_FALSE(r.velocity_bounds);
  const solvers::IpoptSolverOptions o = MakeSolverOptions(spec);
  EXPECT_EQ(o.max_iter, 200);
  EXPECT_EQ(o.max_cpu_time, 30.0);
  EXPECT_EQ(o.ipopt.at("tol"), "1.0e-9");
}

TEST(ProblemLoader, IdentifyFileWithListShorthand) {
  const ProblemSpec spec = LoadProblemFile(kData + "identify.yaml");
  ASSERT_EQ(spec.costs.size(), 4u);
  // A list of names: default options, equal weights 1/n.
  for (double w : spec.Weights()) EXPECT_EQ(w, 0.25);
  EXPECT_EQ(spec.costs[3].options.String("axes"), "xy");  // registry default
  EXPECT_EQ(spec.scheme, core::Scheme::kEuler);
  EXPECT_FALSE(spec.duration.has_value());
  EXPECT_FALSE(spec.start.has_value());
  ASSERT_TRUE(spec.source.has_value());
  EXPECT_EQ(spec.source->kind, "tracking");
  EXPECT_EQ(spec.source->format, "csv");
  // Relative to the problem file's folder.
  EXPECT_EQ(spec.source->file, kData + "recorded.csv");
  ASSERT_TRUE(spec.identify.has_value());
  EXPECT_EQ(spec.identify->method, "nested-gradient");
  EXPECT_EQ(spec.identify->distance, "time");
  // Without a task, it is not a forward problem: MakeReachingSpec names what is missing.
  try {
    MakeReachingSpec(spec, LoadProblemModel(spec));
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("missing 'task'"), std::string::npos) << e.what();
  }
}

TEST(ProblemLoader, DefaultsWhereKeysAreAbsent) {
  const ProblemSpec spec = ParseProblem(std::string(kPlanar) + "costs: [hand_jerk]\n",
                                        "test.yaml", kData);
  EXPECT_EQ(spec.intervals, 10);
  EXPECT_EQ(spec.scheme, core::Scheme::kTrapezoidal);
  EXPECT_EQ(spec.regularization, 1e-4);
  EXPECT_TRUE(spec.joint_bounds);
  EXPECT_TRUE(spec.velocity_bounds);
  EXPECT_EQ(spec.Weights(), std::vector<double>{1.0});
  EXPECT_EQ(spec.solver.max_iter, -1);
  EXPECT_TRUE(spec.solver.ipopt.empty());
}

TEST(ProblemLoader, AxesAsStringAndPointPosition) {
  const ProblemSpec spec = ParseProblem(
      "model: planar-2link\n"
      "discretization: { duration: 1.0 }\n"
      "task:\n"
      // MakeReachingSpec resolves the postures: the elbow (0.31 m from the shoulder) on its circle.
      "  start: { point: elbow, position: [0.31, 0.0, 0] }\n"
      "  goal: { hand: [0.3, 0.3, 0] }\n"
      "costs:\n"
      "  planar_hand_jerk: { axes: \"yx\", reference: auto }\n",
      "test.yaml", kData);
  EXPECT_EQ(spec.costs[0].options.String("axes"), "yx");
  EXPECT_FALSE(spec.costs[0].reference.has_value());
  EXPECT_EQ(spec.start->point, "elbow");
  EXPECT_EQ(spec.start->position, (std::vector<double>{0.31, 0.0, 0.0}));
  const formulation::ReachingSpec r = MakeReachingSpec(spec, LoadProblemModel(spec));
  EXPECT_EQ(r.start.point, "elbow");
}

TEST(ProblemLoader, ResolvedPosturesAreKeptAndReusedOnlyWhileTheyFit) {
  const ProblemSpec spec = ParseProblem(
      "model: planar-2link\n"
      "discretization: { duration: 1.0, intervals: 10 }\n"
      "task:\n"
      "  start: { q: [0.3, 1.9] }\n"
      "  goal: { hand: [0.3, 0.3, 0] }\n"
      "costs: [hand_jerk]\n",
      "test.yaml", kData);
  formulation::ReachingSpec r = MakeReachingSpec(spec, LoadProblemModel(spec));
  ASSERT_TRUE(r.postures.has_value());
  EXPECT_EQ(r.postures->start_q, (std::vector<double>{0.3, 1.9}));
  // 0.1 mm: the acceptance of the goal's inverse kinematics (formulation/reaching_ik.h).
  const double reach = 1e-4;
  auto distance = [](const std::vector<double>& a, const std::vector<double>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  {
    // Postures that fit (the goal's moved by 1e-6 rad, the hand by about a micrometre) but
    // differ from what inverse kinematics finds are used as given: the search is not repeated.
    formulation::ReachingSpec planted = r;
    for (double& q : planted.postures->goal_q) q += 1e-6;
    planted.postures->reference_goal_q = planted.postures->goal_q;
    const formulation::ReachingProblem p(planted);
    EXPECT_EQ(p.goal_q(), planted.postures->goal_q);
    EXPECT_LT(distance(p.arm().PointPosition("hand", p.goal_q()), r.goal.position), reach);
  }
  {
    // A goal changed after the postures were resolved: they no longer fit, and are found again.
    formulation::ReachingSpec moved = r;
    moved.goal.position = {0.25, 0.35, 0.0};
    const formulation::ReachingProblem p(moved);
    EXPECT_LT(distance(p.arm().PointPosition("hand", p.goal_q()), moved.goal.position), reach);
    EXPECT_GT(distance(p.arm().PointPosition("hand", r.postures->goal_q), moved.goal.position),
              10 * reach);
  }
  {
    // So does a changed start.
    formulation::ReachingSpec restarted = r;
    restarted.start.q = {0.2, 1.7};
    const formulation::ReachingProblem p(restarted);
    EXPECT_EQ(p.start_q(), restarted.start.q);
    EXPECT_LT(distance(p.arm().PointPosition("hand", p.goal_q()), r.goal.position), reach);
  }
}

TEST(ProblemLoader, ModelPathRelativeToTheProblemFile) {
  const ProblemSpec spec = LoadProblemFile(kData + "model-relative.yaml");
  EXPECT_NE(spec.model_path.find("three-link.yaml"), std::string::npos);
  EXPECT_EQ(LoadProblemModel(spec).name, "three-link");
}

TEST(ProblemLoaderErrors, UnknownOptionKeyWithSuggestion) {
  // tests/data/problems/bad-key.yaml line 7: "  hand_jerk: { wieght: 1.0 }", key at column 16.
  try {
    LoadProblemFile(kData + "bad-key.yaml");
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.column(), 16);
    EXPECT_EQ(e.message(), "unknown key 'wieght' in costs.hand_jerk; did you mean 'weight'?");
    EXPECT_EQ(std::string(e.what()).rfind(kData + "bad-key.yaml:7:16: ", 0), 0u) << e.what();
  }
}

TEST(ProblemLoaderErrors, UnknownSectionWithSuggestion) {
  ExpectAt(ParseError("model: planar-2link\ndiscretisation: { intervals: 10 }\ncosts: [hand_jerk]\n"),
           2, 1, "unknown key 'discretisation' in the problem file; did you mean 'discretization'?");
  ExpectAt(ParseError(std::string(kPlanar) + "costs: [hand_jerk]\nbounds: { joint: false }\n"),
           7, 11, "unknown key 'joint' in bounds; did you mean 'joints'?");
  ExpectAt(ParseError(std::string(kPlanar) + "costs: [hand_jerk]\nsolver: { ipopt: {}, maxiter: 3 }\n"),
           7, 22, "did you mean 'max_iter'?");
}

TEST(ProblemLoaderErrors, WrongTypes) {
  ExpectAt(ParseError("model: planar-2link\ndiscretization:\n  intervals: many\ncosts: [hand_jerk]\n"),
           3, 14, "discretization.intervals: expected an integer, got 'many'");
  ExpectAt(ParseError("model: planar-2link\ndiscretization:\n  intervals: 2.5\ncosts: [hand_jerk]\n"),
           3, 14, "expected an integer");
  ExpectAt(ParseError(std::string(kPlanar) + "costs:\n  hand_jerk: { weight: heavy }\n"),
           7, 24, "costs.hand_jerk.weight: expected a number, got 'heavy'");
  ExpectAt(ParseError(std::string(kPlanar) + "costs: [hand_jerk]\nbounds: { joints: maybe }\n"),
           7, 19, "bounds.joints: expected true or false");
  ExpectAt(ParseError("model: planar-2link\ntask:\n  start: { q: 0.3 }\n  goal: { q: [1, 2] }\n"
                      "costs: [hand_jerk]\n"),
           3, 15, "task.start.q: expected a list of numbers");
  ExpectAt(ParseError("model: planar-2link\ntask:\n  start: { q: [1, 2] }\n  goal: { hand: [1, 2] }\n"
                      "costs: [hand_jerk]\n"),
           4, 17, "task.goal.hand: expected a list of 3 numbers, got 2");
  ExpectAt(ParseError(std::string(kPlanar) + "costs:\n  planar_hand_jerk: { axes: [x, w] }\n"),
           7, 29, "unknown axis 'w' (allowed: x, y, z)");
  ExpectAt(ParseError(std::string(kPlanar) + "costs:\n  hand_jerk: { weight: -0.5 }\n"),
           7, 24, "must be >= 0");
  ExpectAt(ParseError(std::string(kPlanar) + "costs:\n  hand_jerk: { reference: 0 }\n"),
           7, 27, "must be positive or 'auto'");
}

TEST(ProblemLoaderErrors, UnknownTermListsTheKnownOnes) {
  const InputError e = ParseError(std::string(kPlanar) + "costs:\n  hand_jrek: { weight: 1 }\n");
  ExpectAt(e, 7, 3, "unknown cost term 'hand_jrek'; did you mean 'hand_jerk'?");
  for (const std::string& name : costs::CostRegistry::Builtin().Names())
    EXPECT_NE(e.message().find(name), std::string::npos) << name;
  // In the list form, at the list entry.
  ExpectAt(ParseError(std::string(kPlanar) + "costs: [hand_jerk, jont_jerk]\n"), 6, 20,
           "unknown cost term 'jont_jerk'; did you mean 'joint_jerk'?");
}

TEST(ProblemLoaderErrors, EnumerationsListTheAllowedValues) {
  ExpectAt(ParseError("model: planar-2link\ndiscretization: { scheme: rk4 }\ncosts: [hand_jerk]\n"),
           2, 27,
           "discretization.scheme: unknown value 'rk4' (allowed: trapezoidal | euler | "
           "hermite-simpson)");
  ExpectAt(ParseError("model: planar-2link\ndiscretization: { scheme: trapezoid }\ncosts: [hand_jerk]\n"),
           2, 27, "did you mean 'trapezoidal'?");
  ExpectAt(ParseError("model: planar-2link\ncosts: [hand_jerk]\nidentify:\n  method: bilevel\n"), 4,
           11, "identify.method: unknown value 'bilevel' (allowed: kkt | nested | nested-gradient)");
  ExpectAt(ParseError("model: planar-2link\ncosts: [hand_jerk]\nidentify: { distance: space }\n"),
           3, 23, "(allowed: path | time)");
  ExpectAt(ParseError("model: planar-2link\ncosts: [hand_jerk]\nsource: { trackng: { file: x } }\n"),
           3, 11, "source: unknown kind 'trackng' (allowed: tracking | robot | icub); did you mean 'tracking'?");
  ExpectAt(ParseError("model: planar-2lnk\ncosts: [hand_jerk]\n"), 1, 8,
           "model: unknown model 'planar-2lnk'; did you mean 'planar-2link'?");
}

TEST(ProblemLoaderErrors, WrongNumberOfJointAngles) {
  const InputError e = BuildError(
      "model: human-arm\ndiscretization: { duration: 1.0 }\ntask:\n"
      "  start: { q: [0.3, 0.2, 0.0, 1.4] }\n  goal: { hand: [0.4, -0.16, -0.05] }\n"
      "costs: [hand_jerk]\n");
  ExpectAt(e, 4, 15, "task.start.q: expected 5 joint angles (model human-arm: ");
  EXPECT_NE(e.message().find("got 4"), std::string::npos) << e.what();
}

TEST(ProblemLoaderErrors, MissingRequiredKeys) {
  ExpectAt(ParseError("discretization: { intervals: 10 }\ncosts: [hand_jerk]\n"), 1, 1,
           "missing 'model'");
  ExpectAt(ParseError("model: planar-2link\n"), 1, 1, "missing 'costs'");
  ExpectAt(ParseError("model: planar-2link\ntask:\n  start: { q: [1, 2] }\ncosts: [hand_jerk]\n"),
           3, 3, "task: missing 'goal'");
  ExpectAt(ParseError("model: planar-2link\ncosts: [hand_jerk]\nsource: { tracking: { format: csv } }\n"),
           3, 21, "source.tracking: missing 'file'");
  // solve needs the duration.
  ExpectAt(BuildError("model: planar-2link\ndiscretization: { intervals: 10 }\ntask:\n"
                      "  start: { q: [1, 2] }\n  goal: { q: [2, 1] }\ncosts: [hand_jerk]\n"),
           2, 17, "discretization: missing 'duration'");
}

TEST(ProblemLoaderErrors, EndpointNeedsExactlyOneForm) {
  ExpectAt(ParseError("model: planar-2link\ntask:\n  start: { q: [1, 2], hand: [0, 0, 0] }\n"
                      "  goal: { q: [1, 2] }\ncosts: [hand_jerk]\n"),
           3, 10, "give exactly one of 'q'");
}

TEST(ProblemLoaderErrors, BadYamlSyntax) {
  // bad-syntax.yaml line 3: "  start: { q: [0.3, 1.9 }" — the flow sequence is closed by '}'.
  try {
    LoadProblemFile(kData + "bad-syntax.yaml");
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_GE(e.column(), 1);
    EXPECT_EQ(std::string(e.what()).rfind(kData + "bad-syntax.yaml:3:", 0), 0u) << e.what();
  }
}

TEST(ProblemLoaderErrors, TermOptionsCheckedAgainstTheModel) {
  // planar-2link has no muscles: muscle_force is reported at its key.
  ExpectAt(BuildError(std::string(kPlanar) + "costs:\n  hand_jerk: {}\n  muscle_force: {}\n"), 8,
           3, "has no muscles");
  ExpectAt(BuildError(std::string(kPlanar) + "costs:\n  elbow_jerk: { point: wrist }\n"), 7, 3,
           "costs.elbow_jerk");
}

TEST(ProblemLoaderErrors, UnknownParameterOverride) {
  ExpectAt(BuildError(std::string(kPlanar) + "parameters: { l1: 0.3, m3: 2 }\ncosts: [hand_jerk]\n"),
           6, 24, "model planar-2link has no parameter 'm3'");
  ExpectAt(BuildError(std::string(kPlanar) + "parameters: { l11: 0.3 }\ncosts: [hand_jerk]\n"), 6,
           15, "did you mean 'l1'?");
}

TEST(ProblemLoaderErrors, UnknownEndpointPoint) {
  ExpectAt(BuildError("model: planar-2link\ndiscretization: { duration: 1 }\ntask:\n"
                      "  start: { q: [1, 2] }\n  goal: { point: wrist, position: [0.3, 0.3, 0] }\n"
                      "costs: [hand_jerk]\n"),
           5, 9, "model planar-2link has no point 'wrist'");
}

TEST(ProblemSchema, SectionKeys) {
  EXPECT_EQ(SectionKeys("discretization"),
            (std::vector<std::string>{"intervals", "scheme", "duration"}));
  EXPECT_EQ(SectionKeys("task.start"),
            (std::vector<std::string>{"q", "hand", "point", "position"}));
  const auto root = SectionKeys("");
  for (const char* k : {"model", "parameters", "discretization", "task", "costs", "solver",
                        "source", "identify", "regularization", "bounds"})
    EXPECT_NE(std::find(root.begin(), root.end(), k), root.end()) << k;
}

}  // namespace
}  // namespace invoc::dsl
