// A URDF written for the test imports to the same kinematics and dynamics as its YAML twin.
#include <random>

#include <gtest/gtest.h>

#include "dsl/model_loader.h"
#include "models/arm_functions.h"
#include "models/urdf_import.h"
#include "tests/models/test_util.h"

namespace invoc::models {
namespace {

const std::string kData = std::string(INVOC_SOURCE_DIR) + "/tests/data/models/";

TEST(UrdfImportTest, MatchesYamlTwin) {
  UrdfImportOptions opt;
  opt.base_link = "base";
  opt.tip_link = "hand";
  const ArmModel urdf = ImportUrdfFile(kData + "three-link.urdf", opt);
  const ArmModel yaml = dsl::LoadModelFile(kData + "three-link.yaml");
  ASSERT_EQ(urdf.dof(), 3);
  ASSERT_EQ(urdf.joints.size(), 4u);
  EXPECT_FALSE(urdf.joints[1].active);
  EXPECT_DOUBLE_EQ(urdf.joints[0].torque_limit, 40);
  EXPECT_DOUBLE_EQ(urdf.joints[0].upper, 2.5);
  const ArmFunctions fu(urdf), fy(yaml);
  std::mt19937 rng(9);
  double worst = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const auto q = testing::RandomVector(3, 1.5, &rng), qd = testing::RandomVector(3, 2, &rng),
               qdd = testing::RandomVector(3, 5, &rng);
    worst = std::max(worst, testing::MaxRelativeError(fu.InverseDynamics(q, qd, qdd),
                                                      fy.InverseDynamics(q, qd, qdd)));
    worst = std::max(worst, testing::MaxRelativeError(fu.PointPositions(q), fy.PointPositions(q)));
  }
  // Same maths on numbers parsed two ways (URDF quaternion vs rpy → matrix): rounding only.
  EXPECT_LT(worst, 1e-12);
}

TEST(UrdfImportTest, BadChainIsAnError) {
  UrdfImportOptions opt;
  opt.base_link = "hand";
  opt.tip_link = "base";
  EXPECT_THROW(ImportUrdfFile(kData + "three-link.urdf", opt), std::invalid_argument);
  opt.base_link = "base";
  opt.tip_link = "hnad";
  EXPECT_THROW(ImportUrdfFile(kData + "three-link.urdf", opt), std::invalid_argument);
}

}  // namespace
}  // namespace invoc::models
