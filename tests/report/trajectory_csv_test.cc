// trajectory.csv (report/result_files.h): the contract's columns under their names first, then
// every further quantity a motion has, each name carrying its unit; a motion without them (a
// recording) writes the contract's columns alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "formulation/reaching_problem.h"
#include "report/result_files.h"
#include "solvers/ipopt_solver.h"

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

TEST(TrajectoryCsvTest, TheForceRatesOfAMuscleModelAreTheSolutionsOwn) {
  // examples/reach-minjerk.yaml (human arm, 7 muscle pairs) on N = 10: the Fd_ columns are the
  // controls Ḟ of the solution, so they satisfy the trapezoidal defects of F with the F_ columns,
  // F_{k+1} − F_k = h/2 (Ḟ_k + Ḟ_{k+1}), to the solver's constraint tolerance (read back from the
  // file's text, 17 digits).
  dsl::ProblemSpec spec = dsl::ParseProblem(
      "model: human-arm\n"
      "discretization: {intervals: 10, scheme: trapezoidal, duration: 0.9}\n"
      "task: {start: {q: [0.3, 0.2, 0.0, 1.4, 0.0]}, goal: {hand: [0.40, -0.16, -0.05]}}\n"
      "costs: {hand_jerk: {weight: 1.0}}\n",
      "test.yaml", ".");
  models::ArmModel model = dsl::LoadProblemModel(spec);
  formulation::ReachingProblem problem(dsl::MakeReachingSpec(spec, std::move(model)));
  solvers::IpoptSolverOptions o;
  o.ipopt["tol"] = "1e-10";
  const auto r = solvers::IpoptSolver(o).Solve(problem.transcription().nlp());
  ASSERT_TRUE(r.solved()) << r.Summary();
  const formulation::Motion motion = problem.Extract(r.x.data());
  const auto lines = Split(TrajectoryCsv(motion, problem.spec().model.ActiveJointNames()), '\n');
  const auto header = Split(lines[0], ',');
  std::vector<std::size_t> f, fd;
  for (const auto& m : motion.muscle_names)
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == "F_" + m + "[N]") f.push_back(c);
      if (header[c] == "Fd_" + m + "[N/s]") fd.push_back(c);
    }
  ASSERT_EQ(f.size(), 7u);
  ASSERT_EQ(fd.size(), 7u);
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> row;
    for (const auto& cell : Split(lines[k], ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 11u);
  double worst = 0.0, scale = 0.0;
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const double h = rows[k + 1][0] - rows[k][0];
    for (std::size_t j = 0; j < f.size(); ++j) {
      worst = std::max(worst, std::abs(rows[k + 1][f[j]] - rows[k][f[j]] -
                                       h / 2 * (rows[k][fd[j]] + rows[k + 1][fd[j]])));
      scale = std::max(scale, std::abs(rows[k][f[j]]));
    }
  }
  EXPECT_GT(scale, 1.0);  // the forces are not all zero (N)
  EXPECT_LT(worst, 1e-8) << "largest defect " << worst << " N";
}

}  // namespace
}  // namespace invoc::report
