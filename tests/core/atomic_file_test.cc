// core/atomic_file.h: FNV-1a against the published test vectors (Noll's FNV page: "", "a",
// "foobar"; recomputed by the five-line definition h ← (h ⊕ byte) · 0x100000001b3 mod 2⁶⁴), and
// the atomic replacement's observable contract: the whole new content, no temporary left, a
// symlink at the target replaced rather than followed, a missing folder a located error.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"

namespace invoc::core {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh folder under the test's temporary directory.
fs::path Folder(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("invoc_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Fnv1a64, PublishedVectors) {
  EXPECT_EQ(Fnv1a64Hex(""), "cbf29ce484222325");  // the offset basis
  EXPECT_EQ(Fnv1a64Hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(Fnv1a64Hex("foobar"), "85944171f73967e8");
  // Fed in pieces, the same hash: the state is the running h alone.
  Fnv1a64 h;
  h.Update("foo", 3);
  h.Update("", 0);
  h.Update("bar", 3);
  EXPECT_EQ(h.Hex(), "85944171f73967e8");
}

TEST(Fnv1a64, OfAFileIsOfItsContentAndEmptyWhenUnreadable) {
  const fs::path d = Folder("hash");
  // Larger than any plausible read chunk, with a NUL: the file is hashed as bytes.
  std::string content(200000, 'x');
  content[123] = '\0';
  {
    std::ofstream(d / "f.bin", std::ios::binary) << content;
  }
  EXPECT_EQ(Fnv1a64HexOfFile(d / "f.bin"), Fnv1a64Hex(content));
  EXPECT_EQ(Fnv1a64HexOfFile(d / "missing"), "");
  fs::remove_all(d);
}

TEST(AtomicFile, ReplacesWithTheWholeContentAndLeavesNoTemporary) {
  const fs::path d = Folder("replace");
  const fs::path target = d / "result.json";
  ReplaceFileAtomically(target, "old");
  ReplaceFileAtomically(target, "new content\n");
  EXPECT_EQ(Read(target), "new content\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d)) ++entries, (void)e;
  EXPECT_EQ(entries, 1);  // the temporaries were renamed, none is left beside it
  fs::remove_all(d);
}

TEST(AtomicFile, ASymlinkAtTheTargetIsReplacedNotFollowed) {
  const fs::path d = Folder("symlink");
  {
    std::ofstream(d / "elsewhere") << "keep";
  }
  fs::create_symlink(d / "elsewhere", d / "target");
  ReplaceFileAtomically(d / "target", "written");
  EXPECT_FALSE(fs::is_symlink(d / "target"));
  EXPECT_EQ(Read(d / "target"), "written");
  EXPECT_EQ(Read(d / "elsewhere"), "keep");
  fs::remove_all(d);
}

TEST(AtomicFile, AMissingFolderIsAnErrorNamingThePath) {
  const fs::path d = Folder("missing");
  const fs::path target = d / "no-such-folder" / "result.json";
  try {
    ReplaceFileAtomically(target, "x");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "no-such-folder"));
  fs::remove_all(d);
}

TEST(AtomicFile, WriteFullyWritesAllAndReportsTheErrno) {
  const fs::path d = Folder("write");
  const std::string data(1 << 20, 'q');
  const int fd = ::open((d / "out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(WriteFully(fd, data), 0);
  ::close(fd);
  EXPECT_EQ(fs::file_size(d / "out"), data.size());
  // A closed descriptor: the errno of the failure, not a crash or a silent 0.
  EXPECT_EQ(WriteFully(fd, "x"), EBADF);
  fs::remove_all(d);
}

}  // namespace
}  // namespace invoc::core
