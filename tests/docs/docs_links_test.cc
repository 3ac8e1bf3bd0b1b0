// The project explains itself: its Markdown links resolve, its references to docs pages and their
// sections name pages and headings that exist, docs/models.md documents every key the model
// loader accepts, and no file points at material outside the project (the developers' own notes,
// a machine's absolute paths). Each failure names FILE:LINE and what to change.
//
// The source tree is walked as git would list it: .git, the root .gitignore's patterns (build*/,
// results/, …) and binary files are skipped, so a fresh checkout and a working tree with build
// folders give the same answer.
#include <fnmatch.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace invoc {
namespace {

namespace fs = std::filesystem;

const fs::path& Root() {
  static const fs::path root = fs::path(INVOC_SOURCE_DIR).lexically_normal();
  return root;
}

std::string Rel(const fs::path& p) { return p.lexically_relative(Root()).generic_string(); }

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

/// The root .gitignore's patterns: "/x" anchored at the root, "x/" folders only, globs as git's
/// (fnmatch; no negations, which the project does not use).
struct IgnoreRule {
  std::string pattern;
  bool anchored = false, folder_only = false;
};

std::vector<IgnoreRule> ReadGitignore() {
  std::vector<IgnoreRule> rules;
  for (std::string line : Lines(ReadFile(Root() / ".gitignore"))) {
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r')) line.pop_back();
    if (line.empty() || line[0] == '#' || line[0] == '!') continue;
    IgnoreRule r;
    if (line.back() == '/') {
      r.folder_only = true;
      line.pop_back();
    }
    if (line[0] == '/') {
      r.anchored = true;
      line.erase(0, 1);
    }
    r.anchored = r.anchored || line.find('/') != std::string::npos;
    r.pattern = line;
    rules.push_back(r);
  }
  return rules;
}

bool Ignored(const std::vector<IgnoreRule>& rules, const std::string& rel, bool folder) {
  const std::string name = fs::path(rel).filename().string();
  for (const IgnoreRule& r : rules) {
    if (r.folder_only && !folder) continue;
    const std::string& subject = r.anchored ? rel : name;
    if (fnmatch(r.pattern.c_str(), subject.c_str(), FNM_PATHNAME) == 0) return true;
  }
  return false;
}

/// Every text file of the project (no NUL byte in its first 8 KiB), sorted.
const std::vector<fs::path>& ProjectFiles() {
  static const std::vector<fs::path> files = [] {
    const std::vector<IgnoreRule> rules = ReadGitignore();
    std::vector<fs::path> out;
    for (auto it = fs::recursive_directory_iterator(Root()); it != fs::recursive_directory_iterator();
         ++it) {
      const std::string rel = Rel(it->path());
      const bool folder = it->is_directory();
      if (it->path().filename() == ".git" || Ignored(rules, rel, folder)) {
        if (folder) it.disable_recursion_pending();
        continue;
      }
      if (!it->is_regular_file()) continue;
      std::ifstream in(it->path(), std::ios::binary);
      std::string head(8192, '\0');
      in.read(head.data(), static_cast<std::streamsize>(head.size()));
      head.resize(static_cast<std::size_t>(in.gcount()));
      if (head.find('\0') == std::string::npos) out.push_back(it->path());
    }
    std::sort(out.begin(), out.end());
    return out;
  }();
  return files;
}

std::vector<fs::path> MarkdownFiles() {
  std::vector<fs::path> md;
  for (const fs::path& p : ProjectFiles())
    if (p.extension() == ".md") md.push_back(p);
  return md;
}

/// One code point of UTF-8 text at `i` (advanced past it); malformed bytes are returned as is.
char32_t NextCodePoint(const std::string& s, std::size_t* i) {
  const unsigned char c = static_cast<unsigned char>(s[*i]);
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  char32_t cp = extra == 3 ? c & 0x07 : extra == 2 ? c & 0x0F : extra == 1 ? c & 0x1F : c;
  ++*i;
  while (extra-- > 0 && *i < s.size()) cp = (cp << 6) | (static_cast<unsigned char>(s[(*i)++]) & 0x3F);
  return cp;
}

void AppendUtf8(char32_t cp, std::string* out) {
  if (cp < 0x80) {
    *out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    *out += static_cast<char>(0xC0 | (cp >> 6));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    *out += static_cast<char>(0xE0 | (cp >> 12));
    *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    *out += static_cast<char>(0xF0 | (cp >> 18));
    *out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    *out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    *out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

/// Drops Markdown link targets and emphasis from heading text: "[a](b)" → "a".
std::string HeadingText(const std::string& raw) {
  static const std::regex link(R"(!?\[([^\]]*)\]\([^)]*\))");
  return std::regex_replace(raw, link, "$1");
}

/// GitHub's anchor of a heading: lowercase; letters, digits, '_' and '-' kept; each space a '-';
/// everything else dropped. Non-ASCII: punctuation and symbol blocks (dashes, quotes, arrows,
/// mathematical operators, ×, ÷, Latin-1 punctuation) are dropped, other characters kept, Latin-1
/// and Greek capitals lowered — what the project's headings need.
std::string Slug(const std::string& heading) {
  const std::string text = HeadingText(heading);
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    char32_t c = NextCodePoint(text, &i);
    if (c < 0x80) {
      if (std::isalnum(static_cast<int>(c)) || c == '_' || c == '-') {
        out += static_cast<char>(std::tolower(static_cast<int>(c)));
      } else if (c == ' ') {
        out += '-';
      }
      continue;
    }
    const bool symbol = (c >= 0xA0 && c <= 0xBF) || c == 0xD7 || c == 0xF7 ||
                        (c >= 0x2000 && c <= 0x206F) || (c >= 0x2190 && c <= 0x23FF) ||
                        (c >= 0x25A0 && c <= 0x27BF) || (c >= 0x2E00 && c <= 0x2E7F) ||
                        (c >= 0x3000 && c <= 0x303F);
    if (symbol) continue;
    if ((c >= 0xC0 && c <= 0xDE) || (c >= 0x391 && c <= 0x3A9)) c += 0x20;
    AppendUtf8(c, &out);
  }
  return out;
}

struct Heading {
  std::string text;  ///< as written, backticks removed
  std::string slug;  ///< with GitHub's "-1", "-2" suffixes for repeats
};

/// The ATX headings of a Markdown text outside fenced code blocks, and explicit anchors
/// (<a id="…"> / <a name="…">).
std::vector<Heading> Headings(const std::string& markdown) {
  static const std::regex atx(R"(^\s{0,3}#{1,6}\s+(.*?)\s*#*\s*$)");
  static const std::regex anchor(R"re(<a\s+(?:id|name)="([^"]+)")re");
  std::vector<Heading> out;
  std::map<std::string, int> seen;
  bool fenced = false;
  for (const std::string& line : Lines(markdown)) {
    if (line.rfind("```", 0) == 0 || line.rfind("~~~", 0) == 0) fenced = !fenced;
    if (fenced) continue;
    std::smatch m;
    if (std::regex_match(line, m, atx)) {
      std::string text = m[1].str();
      text.erase(std::remove(text.begin(), text.end(), '`'), text.end());
      std::string slug = Slug(m[1].str());
      const int n = seen[slug]++;
      if (n > 0) slug += "-" + std::to_string(n);
      out.push_back({text, slug});
    }
    for (auto it = std::sregex_iterator(line.begin(), line.end(), anchor);
         it != std::sregex_iterator(); ++it)
      out.push_back({(*it)[1].str(), (*it)[1].str()});
  }
  return out;
}

/// Bold paragraph leads ("**Regularisation.**"), which prose cites like headings.
std::set<std::string> BoldLeads(const std::string& markdown) {
  static const std::regex bold(R"(\*\*([^*]+?)\.?\*\*)");
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(markdown.begin(), markdown.end(), bold);
       it != std::sregex_iterator(); ++it)
    out.insert((*it)[1].str());
  return out;
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string AnchorList(const std::vector<Heading>& hs) {
  std::string list;
  for (const Heading& h : hs) list += (list.empty() ? "#" : ", #") + h.slug;
  return list;
}

/// A line with inline code spans blanked, so that `[a](b)` shown as code is not a link.
std::string WithoutCodeSpans(const std::string& line) {
  std::string out = line;
  bool in_code = false;
  for (char& c : out) {
    if (c == '`') {
      in_code = !in_code;
    } else if (in_code) {
      c = ' ';
    }
  }
  return out;
}

std::string PercentDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

TEST(DocsLinks, EveryRelativeMarkdownLinkResolves) {
  static const std::regex inline_link(R"(\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\))");
  static const std::regex reference_def(R"(^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$)");
  static const std::regex scheme(R"(^[A-Za-z][A-Za-z0-9+.-]*:)");
  const std::vector<fs::path> md = MarkdownFiles();
  ASSERT_FALSE(md.empty()) << "no Markdown files under " << Root();
  int links = 0;
  for (const fs::path& file : md) {
    const std::vector<std::string> lines = Lines(ReadFile(file));
    bool fenced = false;
    for (std::size_t n = 0; n < lines.size(); ++n) {
      if (lines[n].rfind("```", 0) == 0 || lines[n].rfind("~~~", 0) == 0) fenced = !fenced;
      if (fenced) continue;
      const std::string line = WithoutCodeSpans(lines[n]);
      std::vector<std::string> targets;
      for (auto it = std::sregex_iterator(line.begin(), line.end(), inline_link);
           it != std::sregex_iterator(); ++it)
        targets.push_back((*it)[1].str());
      std::smatch def;
      if (std::regex_match(line, def, reference_def)) targets.push_back(def[1].str());
      const std::string where = Rel(file) + ":" + std::to_string(n + 1);
      for (const std::string& target : targets) {
        if (std::regex_search(target, scheme)) continue;  // https:, mailto: …
        ++links;
        const std::size_t hash = target.find('#');
        const std::string path = PercentDecode(target.substr(0, hash));
        const std::string fragment = hash == std::string::npos ? "" : target.substr(hash + 1);
        if (!path.empty() && path[0] == '/') {
          ADD_FAILURE() << where << ": link '" << target
                        << "' is an absolute path; link relative to " << Rel(file.parent_path())
                        << "/ instead";
          continue;
        }
        const fs::path resolved =
            path.empty() ? file : (file.parent_path() / path).lexically_normal();
        if (!fs::exists(resolved)) {
          ADD_FAILURE() << where << ": link '" << target << "' points at " << Rel(resolved)
                        << ", which does not exist; fix the path (relative to "
                        << Rel(file.parent_path()) << "/) or add the file";
          continue;
        }
        if (fragment.empty()) continue;
        if (resolved.extension() != ".md") {
          ADD_FAILURE() << where << ": link '" << target << "' has an anchor into "
                        << Rel(resolved) << ", which is not a Markdown file";
          continue;
        }
        const std::vector<Heading> hs = Headings(ReadFile(resolved));
        const bool found = std::any_of(hs.begin(), hs.end(),
                                       [&](const Heading& h) { return h.slug == fragment; });
        EXPECT_TRUE(found) << where << ": link '" << target << "': " << Rel(resolved)
                           << " has no heading with the anchor #" << fragment
                           << " (GitHub's rule: lowercase, spaces to '-', punctuation dropped); its "
                              "anchors: "
                           << AnchorList(hs);
      }
    }
  }
  EXPECT_GT(links, 10) << "the link scan found almost no links: is the pattern broken?";
}

/// A Markdown page and the quoted section names cited after it, in any text file:
/// `docs/method.md, "Noisy recordings"` or `docs/models.md ("human-arm")`, also across a line
/// break inside a comment.
TEST(DocsLinks, EveryCitedDocsPageAndSectionExists) {
  static const std::regex cite(
      R"re(((?:\.\./)?docs/[A-Za-z0-9_.-]+\.md)(?:(?:,|'s)?(?:\s|//+|#)*\(?"([^"\n]+)")?)re");
  std::map<fs::path, std::vector<Heading>> headings;
  std::map<fs::path, std::set<std::string>> bold;
  int citations = 0;
  for (const fs::path& file : ProjectFiles()) {
    const std::string text = ReadFile(file);
    if (text.find("docs/") == std::string::npos) continue;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), cite);
         it != std::sregex_iterator(); ++it) {
      const std::smatch& m = *it;
      const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                       text.begin(), text.begin() + m.position(0), '\n'));
      const std::string where = Rel(file) + ":" + std::to_string(line);
      std::string page = m[1].str();
      if (page.rfind("../", 0) == 0) page.erase(0, 3);
      const fs::path target = Root() / page;
      ++citations;
      if (!fs::exists(target)) {
        ADD_FAILURE() << where << ": cites " << page
                      << ", which does not exist; name one of the pages in docs/";
        continue;
      }
      if (!m[2].matched) continue;
      if (!headings.count(target)) {
        const std::string md = ReadFile(target);
        headings[target] = Headings(md);
        bold[target] = BoldLeads(md);
      }
      const std::string section = m[2].str();
      const std::vector<Heading>& hs = headings[target];
      const bool found =
          bold[target].count(section) > 0 ||
          std::any_of(hs.begin(), hs.end(), [&](const Heading& h) {
            return Lower(h.text).rfind(Lower(section), 0) == 0;
          });
      std::string list;
      for (const Heading& h : hs) list += (list.empty() ? "\"" : "\", \"") + h.text;
      EXPECT_TRUE(found) << where << ": cites " << page << ", \"" << section
                         << "\", but that page has no heading starting so (nor a bold "
                            "paragraph lead of that name); its headings: "
                         << list << "\"";
    }
  }
  EXPECT_GT(citations, 10) << "the citation scan found almost nothing: is the pattern broken?";
}

/// Every key of the model file that dsl/model_loader.cc accepts is documented in docs/models.md
/// (as `key` or as the last component of a dotted path such as `dh.a` or `muscles.pairs[].role`).
TEST(DocsLinks, EveryModelFileKeyIsDocumented) {
  const std::string loader = ReadFile(Root() / "dsl" / "model_loader.cc");
  const std::string docs = ReadFile(Root() / "docs" / "models.md");
  ASSERT_FALSE(docs.empty()) << "docs/models.md is missing";
  static const std::regex table(R"(const std::vector<std::string> (k\w+Keys) = \{([^}]*)\};)");
  static const std::regex literal(R"re("([^"]+)")re");
  static const std::regex code(R"(`([^`\n]+)`)");
  std::set<std::string> documented;
  for (auto it = std::sregex_iterator(docs.begin(), docs.end(), code); it != std::sregex_iterator();
       ++it) {
    std::string span = (*it)[1].str();
    for (std::size_t p; (p = span.find("[]")) != std::string::npos;) span.erase(p, 2);
    documented.insert(span);
    documented.insert(span.substr(span.rfind('.') + 1));
  }
  int keys = 0;
  for (auto t = std::sregex_iterator(loader.begin(), loader.end(), table);
       t != std::sregex_iterator(); ++t) {
    const std::string list = (*t)[2].str();
    for (auto k = std::sregex_iterator(list.begin(), list.end(), literal);
         k != std::sregex_iterator(); ++k) {
      ++keys;
      EXPECT_TRUE(documented.count((*k)[1].str()))
          << "docs/models.md does not document the model-file key `" << (*k)[1].str() << "` ("
          << (*t)[1].str() << " in dsl/model_loader.cc): add it to the key tables there";
    }
  }
  EXPECT_GT(keys, 20) << "found no key tables (const std::vector<std::string> k…Keys = {…}) in "
                         "dsl/model_loader.cc: update this test to where the keys now live";
}

TEST(DocsLinks, NothingPointsOutsideTheProject) {
  // Spelt in pieces, so that this file does not match itself.
  const std::vector<std::string> forbidden = {"../" "shared", "DESIGN" ".md", "BENCHMARKS" ".md",
                                              "MODELS" ".md", "STYLE" ".md", "/wo" "rk/"};
  const std::string docs =
      "docs/architecture.md, docs/method.md, docs/formats.md, docs/cli.md, docs/benchmarks.md, "
      "docs/models.md or docs/dsl.md";
  const std::vector<fs::path>& files = ProjectFiles();
  ASSERT_GT(files.size(), 50u) << "the walk of " << Root() << " found almost no files";
  for (const fs::path& file : files) {
    const std::vector<std::string> lines = Lines(ReadFile(file));
    for (std::size_t n = 0; n < lines.size(); ++n) {
      for (const std::string& f : forbidden) {
        if (lines[n].find(f) == std::string::npos) continue;
        const bool path = f == forbidden.back();
        ADD_FAILURE() << Rel(file) << ":" << (n + 1) << ": mentions '" << f << "', "
                      << (path ? "an absolute path of one machine; write a path relative to the "
                                 "project (or to the file's folder)"
                               : "a file that is not part of the project; point at the page "
                                 "of the project's docs that holds the content (" +
                                     docs + "), adding it there if it is missing");
      }
    }
  }
}

}  // namespace
}  // namespace invoc
