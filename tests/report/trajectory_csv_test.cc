// trajectory.csv (report/result_files.h): the contract's columns under their names first, then
// every further quantity a motion has, each name carrying its unit; a motion without them (a
// recording) writes the contract's columns alone.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "report/result_files.h"

namespace invoc::report {
namespace {

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

/// Two nodes of a two-joint, one-pair motion with distinct values in every cell.
formulation::Motion TwoNodes() {
  formulation::Motion m;
  m.t = {0.0, 0.5};
  m.q = {{0.1, 0.2}, {0.3, 0.4}};
  m.points["hand"] = {{1, 2, 3}, {4, 5, 6}};
  m.points["elbow"] = {{7, 8, 9}, {10, 11, 12}};
  m.qd = {{1.1, 1.2}, {1.3, 1.4}};
  m.qdd = {{2.1, 2.2}, {2.3, 2.4}};
  m.qddd = {{3.1, 3.2}, {3.3, 3.4}};
  m.tau = {{4.1, 4.2}, {4.3, 4.4}};
  m.muscle_names = {"biceps"};
  m.forces = {{50.0}, {-25.0}};
  m.force_rates = {{6.5}, {-7.25}};
  m.point_velocities["hand"] = {{3, 4, 0}, {0, 0, 2}};
  m.point_velocities["elbow"] = {{1, 2, 2}, {0, 0, 0}};
  return m;
}

TEST(TrajectoryCsvTest, EveryQuantityFollowsTheContractColumnsWithItsUnit) {
  const auto lines = Split(TrajectoryCsv(TwoNodes(), {"sh", "el"}), '\n');
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0],
            "t,q_sh,q_el,hand_x,hand_y,hand_z,elbow_x,elbow_y,elbow_z,"
            "qd_sh[rad/s],qd_el[rad/s],qdd_sh[rad/s^2],qdd_el[rad/s^2],"
            "qddd_sh[rad/s^3],qddd_el[rad/s^3],tau_sh[Nm],tau_el[Nm],F_biceps[N],Fd_biceps[N/s],"
            "hand_vx[m/s],hand_vy[m/s],hand_vz[m/s],hand_speed[m/s],"
            "elbow_vx[m/s],elbow_vy[m/s],elbow_vz[m/s],elbow_speed[m/s]");
  // Speeds |(3, 4, 0)| = 5 and |(1, 2, 2)| = 3.
  EXPECT_EQ(lines[1], "0,0.10000000000000001,0.20000000000000001,1,2,3,7,8,9,1.1000000000000001,"
                      "1.2,2.1000000000000001,2.2000000000000002,3.1000000000000001,"
                      "3.2000000000000002,4.0999999999999996,4.2000000000000002,50,6.5,3,4,0,5,"
                      "1,2,2,3");
  EXPECT_EQ(Split(lines[2], ',').size(), Split(lines[0], ',').size());
}

TEST(TrajectoryCsvTest, ARecordedMotionWritesTheContractColumnsAlone) {
  formulation::Motion m = TwoNodes();
  m.qd.clear(), m.qdd.clear(), m.qddd.clear(), m.tau.clear(), m.forces.clear();
  m.force_rates.clear();
  m.muscle_names.clear(), m.point_velocities.clear();
  const auto lines = Split(TrajectoryCsv(m, {"sh", "el"}), '\n');
  EXPECT_EQ(lines[0], "t,q_sh,q_el,hand_x,hand_y,hand_z,elbow_x,elbow_y,elbow_z");
}

TEST(TrajectoryCsvTest, ABlockOfTheWrongShapeIsLeftOutRatherThanMisaligned) {
  formulation::Motion m = TwoNodes();
  m.tau.pop_back();               // one row short
  m.forces = {{1.0, 2.0}, {3.0}};  // a row longer than the pair names
  m.force_rates = {{1.0}};         // one row short
  const auto lines = Split(TrajectoryCsv(m, {"sh", "el"}), '\n');
  EXPECT_EQ(lines[0].find("tau_"), std::string::npos);
  EXPECT_EQ(lines[0].find("F_"), std::string::npos);
  EXPECT_EQ(lines[0].find("Fd_"), std::string::npos);
  EXPECT_EQ(Split(lines[1], ',').size(), Split(lines[0], ',').size());
}

}  // namespace
}  // namespace invoc::report
