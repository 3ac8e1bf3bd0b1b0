// Every `invoc …` command that README.md and docs/*.md show in a code block runs as shown and
// exits 0 — or its block is marked illustrative by an `<!-- illustrative -->` line just before
// the fence (synopses with FILE and [options], commands that need MPI or minutes). The commands
// run in one scratch folder, in the order the files show them (a `--resume` follows its sweep),
// with examples/, data/, models/ and tests/ linked from the source tree, so that the relative
// paths mean what they mean in a checkout and the outputs (results/…) stay out of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace invoc::testing {
namespace {

struct ShownCommand {
  std::string where;  ///< FILE:LINE
  std::string args;   ///< the words after `invoc`, as typed
};

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

bool StartsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

/// The commands shown in the code blocks of `relative` (a Markdown file of the source tree).
std::vector<ShownCommand> CommandsOf(const std::string& relative) {
  std::vector<ShownCommand> out;
  std::ifstream in(kSourceDir + "/" + relative);
  std::string line, last;  // `last`: the last non-blank line outside a block
  bool in_block = false, illustrative = false;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string t = Trim(line);
    if (StartsWith(t, "```")) {
      if (!in_block) illustrative = last == "<!-- illustrative -->";
      in_block = !in_block;
      continue;
    }
    if (!in_block) {
      if (!t.empty()) last = t;
      continue;
    }
    if (illustrative) continue;
    std::string c = StartsWith(t, "$ ") ? t.substr(2) : t;
    std::string args;
    if (StartsWith(c, "./build/app/invoc "))
      args = c.substr(18);
    else if (StartsWith(c, "invoc "))
      args = c.substr(6);
    else
      continue;
    const std::size_t comment = args.find(" #");
    if (comment != std::string::npos) args = args.substr(0, comment);
    args = Trim(args);
    // "invoc sweep: …" is a message the program prints, not a command.
    const std::string first = args.substr(0, args.find(' '));
    if (first.empty() || first.back() == ':') continue;
    out.push_back({relative + ":" + std::to_string(number), args});
  }
  return out;
}

std::vector<ShownCommand> AllShownCommands() {
  std::vector<std::string> files = {"README.md"};
  std::vector<std::string> docs;
  for (const auto& e : fs::directory_iterator(kSourceDir + "/docs"))
    if (e.path().extension() == ".md") docs.push_back("docs/" + e.path().filename().string());
  std::sort(docs.begin(), docs.end());
  files.insert(files.end(), docs.begin(), docs.end());
  std::vector<ShownCommand> all;
  for (const std::string& f : files) {
    const std::vector<ShownCommand> c = CommandsOf(f);
    all.insert(all.end(), c.begin(), c.end());
  }
  return all;
}

TEST(DocsCommands, TheReadmesCommandsAreFound) {
  // The README's first-steps block shows at least solve, validate, list, model, check and
  // identify: a parser that finds fewer has stopped seeing them.
  const std::vector<ShownCommand> readme = CommandsOf("README.md");
  std::vector<std::string> verbs;
  for (const ShownCommand& c : readme) verbs.push_back(c.args.substr(0, c.args.find(' ')));
  for (const char* verb : {"solve", "validate", "list", "model", "check", "identify"})
    EXPECT_NE(std::find(verbs.begin(), verbs.end(), verb), verbs.end()) << verb;
}

TEST(DocsCommands, EveryShownCommandRuns) {
  TestFolder dir;
  for (const char* d : {"examples", "data", "models", "tests"})
    fs::create_directory_symlink(kSourceDir + "/" + d, dir / d);
  const std::vector<ShownCommand> commands = AllShownCommands();
  ASSERT_FALSE(commands.empty());
  for (const ShownCommand& c : commands) {
    const CliRun r =
        Shell("cd " + Quote(dir.path()) + " && " + InvocCommand(c.args), dir.path());
    EXPECT_EQ(r.status, 0) << c.where << ": invoc " << c.args << "\n"
                           << r.err.substr(0, 1000)
                           << "(mark the block illustrative if it is not meant to run: "
                              "<!-- illustrative --> before its fence)";
  }
}

}  // namespace
}  // namespace invoc::testing
