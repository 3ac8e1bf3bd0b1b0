// The model loader: shipped files load with the numbers of docs/models.md, parameters override, and
// bad files give FILE:LINE:COL errors pointing at the offending node (1-based line and column,
// counted by hand in tests/data/models/*.yaml).
#include <cmath>

#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Core>

#include "dsl/model_loader.h"
#include "dsl/scalar_expression.h"
#include "dsl/yaml_error.h"

namespace invoc::dsl {
namespace {

const std::string kBad = std::string(INVOC_SOURCE_DIR) + "/tests/data/models/";

struct BadCase {
  const char* file;
  int line, column;
  const char* message_part;
};

class BadModelTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadModelTest, ErrorCarriesLocation) {
  const BadCase& c = GetParam();
  const std::string path = kBad + c.file;
  try {
    LoadModelFile(path);
    FAIL() << "no error for " << c.file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_NE(e.message().find(c.message_part), std::string::npos) << e.what();
    const std::string prefix = path + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadModelTest,
    ::testing::Values(
        BadCase{"missing-inertia.yaml", 15, 5, "bodies[1] (b2): missing 'inertia'"},
        BadCase{"zero-axis.yaml", 7, 11, "zero joint axis"},
        BadCase{"moment-arm-row.yaml", 11, 20, "3 entries, expected 2 (one per active joint)"},
        BadCase{"unknown-key.yaml", 10, 5,
                "unknown key 'intertia' in bodies[0]; did you mean 'inertia'?"},
        BadCase{"nonpositive-mass.yaml", 9, 11, "mass: must be positive"}));

TEST(ModelLoaderTest, ShippedModelsLoad) {
  const models::ArmModel human = LoadModel("human-arm");
  EXPECT_EQ(human.dof(), 5);
  EXPECT_EQ(human.muscles.size(), 7u);
  EXPECT_NEAR(human.TotalMass(), (0.0271 + 0.0162 + 0.0061) * 75, 1e-12);
  EXPECT_NEAR(human.joints[0].upper, M_PI, 1e-15);
  const models::ArmModel icub = LoadModel("icub-arm");
  EXPECT_EQ(icub.dof(), 4);
  EXPECT_EQ(icub.joints.size(), 10u);
  EXPECT_EQ(icub.ActiveJointNames(),
            (std::vector<std::string>{"shoulder_pitch", "shoulder_roll", "shoulder_yaw", "elbow"}));
  EXPECT_NEAR(icub.joints[5].offset, -105 * M_PI / 180, 1e-15);
  EXPECT_NEAR(icub.joints[3].velocity_limit, 50 * M_PI / 180, 1e-15);
  EXPECT_NEAR(icub.TotalMass(), 0.189 + 0.179 + 0.884 + 0.074 + 0.525 + 0.213, 1e-12);
  EXPECT_EQ(LoadModel("planar-2link").dof(), 2);
}

TEST(ModelLoaderTest, OverrideCulpritIsTheOverrideThatAloneBreaksTheModel) {
  const std::string path = ResolveModelPath("human-arm");
  // A negative body mass makes every segment's mass negative; the other values are plausible.
  EXPECT_EQ(OverrideCulprit(path, {{"body_mass", -75}, {"upper_arm_length", 0.30}}), "body_mass");
  EXPECT_EQ(OverrideCulprit(path, {{"body_mass", 80}, {"upper_arm_length", 0.30}}), "");
}

TEST(ModelLoaderTest, ParameterOverrides) {
  const models::ArmModel m =
      LoadModel("human-arm", {{"body_mass", 80}, {"upper_arm_length", 0.30}});
  EXPECT_NEAR(m.TotalMass(), 0.0494 * 80, 1e-12);
  EXPECT_NEAR(m.joints[3].pre.translation.z(), -0.30, 1e-15);
  EXPECT_NEAR(m.bodies[0].com.z(), -0.5772 * 0.30, 1e-15);
  EXPECT_DOUBLE_EQ(m.parameters.at("body_mass"), 80);
  try {
    LoadModel("human-arm", {{"body_mas", 80}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("did you mean 'body_mass'?"), std::string::npos) << e.what();
  }
}

TEST(ModelLoaderTest, UnknownModelNameSuggests) {
  try {
    LoadModel("human-amr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("did you mean 'human-arm'?"), std::string::npos) << e.what();
  }
}

TEST(ModelLoaderTest, ExpressionErrorsPointIntoTheText) {
  const std::string text =
      "name: x\nparameters: { len: 0.3 }\njoints:\n  - name: j\n    axis: [0, 0, 1]\n"
      "    origin: [0, 0, -lne]\n";
  try {
    ParseModel(text, "inline.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.column(), 21);  // the 'l' of 'lne'
    EXPECT_NE(e.message().find("did you mean 'len'?"), std::string::npos) << e.what();
  }
}

TEST(ModelLoaderTest, TransferDefaultsAreDataOfTheModelFile) {
  // The iCub's start posture and human-to-robot rotation, once constants of
  // problems/robot_source.cc and dsl/robot_source_loader.cc: the same doubles from the file
  // (written -30 * pi / 180 as the code computed them), so that transfers are unchanged.
  const models::ArmModel icub = LoadModel("icub-arm");
  const double pi = 3.14159265358979323846;
  EXPECT_EQ(icub.transfer.start_q,
            (std::vector<double>{-30 * pi / 180, 30 * pi / 180, 0.0, 45 * pi / 180}));
  ASSERT_TRUE(icub.transfer.has_human_rotation);
  EXPECT_EQ(icub.transfer.human_rotation, Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix());
  // Other arms declare none.
  EXPECT_TRUE(LoadModel("human-arm").transfer.start_q.empty());
  EXPECT_FALSE(LoadModel("human-arm").transfer.has_human_rotation);
}

TEST(ModelLoaderTest, TransferBlockErrorsArePlaced) {
  const std::string arm =
      "name: a\njoints:\n  - { name: j, axis: [0, 0, 1] }\npoints:\n  - { name: hand, joint: j, "
      "position: [1, 0, 0] }\n";
  auto error = [&](const std::string& transfer) {
    try {
      ParseModel(arm + transfer, "arm.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("transfer: { start_q: [0, 1] }\n").find("arm.yaml:6:22: transfer.start_q: "
                                                         "expected a list of 1 numbers"),
            std::string::npos)
      << error("transfer: { start_q: [0, 1] }\n");
  EXPECT_NE(error("transfer: { human_rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 2]] }\n")
                .find("transfer.human_rotation: not a rotation matrix"),
            std::string::npos);
  EXPECT_NE(error("transfer: { start: [0] }\n").find("unknown key 'start'"), std::string::npos)
      << error("transfer: { start: [0] }\n");
}

TEST(ScalarExpressionTest, Arithmetic) {
  const std::map<std::string, double> v = {{"L", 2.0}};
  EXPECT_DOUBLE_EQ(EvaluateScalarExpression("-105 deg", v), -105 * M_PI / 180);
  EXPECT_DOUBLE_EQ(EvaluateScalarExpression("pi/2", v), M_PI / 2);
  EXPECT_DOUBLE_EQ(EvaluateScalarExpression("0.5 * (0.25 * L)^2", v), 0.125);
  EXPECT_DOUBLE_EQ(EvaluateScalarExpression("-(L + 1) * 2^-1", v), -1.5);
  EXPECT_THROW(EvaluateScalarExpression("2 +", v), ExpressionError);
}

TEST(YamlErrorTest, DidYouMean) {
  EXPECT_EQ(DidYouMean("intertia", {"mass", "inertia", "com"}), "; did you mean 'inertia'?");
  EXPECT_EQ(DidYouMean("zzz", {"mass", "inertia"}), "");
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
  EXPECT_EQ(EditDistance("lne", "len"), 1);
}

}  // namespace
}  // namespace invoc::dsl
