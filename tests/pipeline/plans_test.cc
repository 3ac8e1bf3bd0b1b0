// What `invoc sparsity` and `invoc sweep` decide before they solve anything: the cases of
// --vary (pipeline/sparsity_cases.h) and a sweep's starts and journal identity
// (pipeline/sweep_plan.h). Expected values from the definitions: the cartesian product in
// scheme-major order, the simplex's vertices, FNV-1a of each file's bytes read here.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "pipeline/identify_input.h"
#include "pipeline/sparsity_cases.h"
#include "pipeline/sweep_plan.h"
#include "tests/pipeline/load_problem.h"

namespace invoc::pipeline {
namespace {

using core::Scheme;

TEST(SparsityCases, WithoutVaryTheFilesOwnCase) {
  const std::vector<SparsityCase> c = SparsityCasesFromVary({}, 50, Scheme::kEuler);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].intervals, 50);
  EXPECT_EQ(c[0].scheme, Scheme::kEuler);
}

TEST(SparsityCases, TheProductInSchemeMajorOrderTheLastVaryOfAKeyWinning) {
  const std::vector<SparsityCase> c = SparsityCasesFromVary(
      {"intervals=5,6", "scheme=euler,hermite-simpson", "intervals=10,20,30"}, 50,
      Scheme::kTrapezoidal);
  ASSERT_EQ(c.size(), 6u);  // 2 schemes × 3 interval counts (the first intervals= replaced)
  const int n[] = {10, 20, 30, 10, 20, 30};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(c[i].intervals, n[i]) << i;
    EXPECT_EQ(c[i].scheme, i < 3 ? Scheme::kEuler : Scheme::kHermiteSimpson) << i;
  }
  // Empty items of a list are skipped; the file's scheme stays without scheme=.
  const std::vector<SparsityCase> d = SparsityCasesFromVary({"intervals=,7,"}, 50, Scheme::kEuler);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].intervals, 7);
  EXPECT_EQ(d[0].scheme, Scheme::kEuler);
}

TEST(SparsityCases, ABadVaryIsRefusedWithWhatIsWrong) {
  auto message = [](const std::vector<std::string>& vary) {
    try {
      SparsityCasesFromVary(vary, 50, Scheme::kTrapezoidal);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({"intervals"}).find("expected KEY=V1,V2"), std::string::npos);
  EXPECT_NE(message({"intervals="}).find("no values"), std::string::npos);
  EXPECT_NE(message({"nodes=5"}).find("unknown key 'nodes'"), std::string::npos);
  for (const char* bad : {"intervals=0", "intervals=-3", "intervals=2.5", "intervals=x",
                          "intervals=99999999999"})
    EXPECT_NE(message({bad}).find("is not an integer ≥ 1"), std::string::npos) << bad;
  EXPECT_NE(message({"scheme=rk4"}), "no error");
}

std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return core::Fnv1a64Hex(s.str());
}

TEST(SweepPlan, VerticesAndTheIdentityOfWhatDeterminesTheRuns) {
  const IdentifyInput input = LoadIdentifyInput(testing::SourcePath("examples/identify-planar.yaml"));
  const int k = static_cast<int>(input.spec.costs.size());
  ASSERT_GE(k, 2);
  // Vertices: e_1, …, e_k, then again from e_1.
  const SweepPlan v = PlanSweep(input, solvers::SweepInit::kVertices, k + 1, 1);
  ASSERT_EQ(v.starts.size(), static_cast<std::size_t>(k + 1));
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j < k; ++j) EXPECT_EQ(v.starts[i][j], j == i % k ? 1.0 : 0.0) << i << j;

  const SweepPlan a = PlanSweep(input, solvers::SweepInit::kRandom, 4, 5);
  const nlohmann::json id = nlohmann::json::parse(SweepIdentity(input, a));
  EXPECT_EQ(id["problem_file"], FileHash(input.spec.file));
  EXPECT_EQ(id["recording_file"], FileHash(input.spec.source->file));
  EXPECT_EQ(id["model_file"], FileHash(input.spec.model_path));
  EXPECT_EQ(id["seed"], 5);
  EXPECT_EQ(id["init"], "random");
  EXPECT_FALSE(id.contains("labels_file"));  // a CSV recording has none
  // Determined by the plan: the same plan, the same identity; another seed, another one.
  EXPECT_EQ(SweepIdentity(input, PlanSweep(input, solvers::SweepInit::kRandom, 4, 5)),
            id.dump());
  EXPECT_NE(SweepIdentity(input, PlanSweep(input, solvers::SweepInit::kRandom, 4, 6)),
            id.dump());
  // --inits beyond the memory budget: refused before anything is allocated.
  try {
    PlanSweep(input, solvers::SweepInit::kRandom, 2000000000, 1);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("give fewer --inits"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace invoc::pipeline
