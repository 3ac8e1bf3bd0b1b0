// One command's results never mixed with another's (issue 18): identify, sweep and sparsity of
// the same file all default to results/<stem>, so a command refuses a folder whose result.json
// another command wrote, with status 2 and a message naming it and a free folder, and leaves the
// other's files as they were; the same command may write over its own results.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using invoc::testing::CliRun;
using invoc::testing::Invoc;
using invoc::testing::kSourceDir;
using invoc::testing::Quote;
using invoc::testing::Slurp;
using invoc::testing::TestFolder;

/// Every file of a folder but its lock file, name → contents.
std::map<std::string, std::string> Files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != ".invoc.lock")
      files[e.path().filename().string()] = Slurp(e.path());
  return files;
}

TEST(OutputFolderCli, ACommandRefusesAnotherCommandsResultsAndRewritesItsOwn) {
  TestFolder dir;
  const fs::path out = dir / "results";
  const std::string file = Quote(fs::path(kSourceDir) / "examples" / "identify-planar.yaml");
  ASSERT_EQ(Invoc("identify " + file + " --quiet --out " + Quote(out), dir.path()).status, 0);
  ASSERT_NE(Slurp(out / "result.json").find("\"command\": \"identify\""), std::string::npos);
  const std::map<std::string, std::string> before = Files(out);

  const CliRun sweep =
      Invoc("sweep " + file + " --inits 2 --jobs 1 --quiet --out " + Quote(out), dir.path());
  EXPECT_EQ(sweep.status, 2);
  EXPECT_NE(sweep.err.find("holds the results of 'invoc identify'"), std::string::npos)
      << sweep.err;
  EXPECT_NE(sweep.err.find((out.string() + "-sweep")), std::string::npos) << sweep.err;
  EXPECT_EQ(Files(out), before);  // the identification's files as they were, nothing added

  // The same command again: allowed, and its report is there.
  EXPECT_EQ(Invoc("identify " + file + " --quiet --out " + Quote(out), dir.path()).status, 0);
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

TEST(OutputFolderCli, AResultJsonWithoutACommandKeyIsNotTakenForAnotherCommands) {
  TestFolder dir;
  const fs::path out = dir / "results";
  fs::create_directories(out);
  invoc::testing::WriteFile(out / "result.json", "{\"mine\": true}\n");
  const std::string file = Quote(fs::path(kSourceDir) / "examples" / "planar-reach.yaml");
  EXPECT_EQ(Invoc("solve " + file + " --quiet --out " + Quote(out), dir.path()).status, 0);
}

}  // namespace
