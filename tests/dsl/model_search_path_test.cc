// The model search path (dsl/model_catalog.h ModelSearchPath): environment folders first, then
// an installation's share/invoc/models beside the executable, then the build's source folder —
// each of the last two only when it exists.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "dsl/model_catalog.h"

namespace invoc::dsl {
namespace {

namespace fs = std::filesystem;

class ModelSearchPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("model-search-path-" + std::to_string(::getpid()));
    fs::create_directories(root_ / "prefix" / "bin");
    fs::create_directories(root_ / "prefix" / "share" / "invoc" / "models");
    fs::create_directories(root_ / "source" / "models" / "data");
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string P(const std::string& relative) const { return (root_ / relative).string(); }
  fs::path root_;
};

TEST_F(ModelSearchPathTest, EnvironmentThenInstallationThenSourceTree) {
  const std::vector<std::string> path =
      ModelSearchPath("/a:/b", "/c", P("prefix/bin/invoc"), P("source/models/data"));
  const std::vector<std::string> want = {"/a", "/b", "/c", P("prefix/share/invoc/models"),
                                         P("source/models/data")};
  EXPECT_EQ(path, want);
}

TEST_F(ModelSearchPathTest, AnInstallationNeedsNoSourceTree) {
  // The build tree removed: the compiled-in folder does not exist and is not searched.
  const std::vector<std::string> path =
      ModelSearchPath("", "", P("prefix/bin/invoc"), P("removed/models/data"));
  EXPECT_EQ(path, std::vector<std::string>{P("prefix/share/invoc/models")});
}

TEST_F(ModelSearchPathTest, ABuildTreeUsesItsSourceFolder) {
  // build/app/invoc has no ../share/invoc/models beside it.
  const std::vector<std::string> path =
      ModelSearchPath("", "", P("source/build/app/invoc"), P("source/models/data"));
  EXPECT_EQ(path, std::vector<std::string>{P("source/models/data")});
}

TEST_F(ModelSearchPathTest, EmptyEntriesAndRepeatsAreSkipped) {
  const std::vector<std::string> path = ModelSearchPath("::/a::/a:", "/a", "", "");
  EXPECT_EQ(path, std::vector<std::string>{"/a"});
}

}  // namespace
}  // namespace invoc::dsl
