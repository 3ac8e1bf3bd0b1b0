#include "dsl/yaml_guard.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include "dsl/yaml_error.h"
#include "problems/path_checks.h"

namespace invoc::dsl {
namespace {

std::string Where(const YAML::Mark& m) {
  return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

std::string Count(double n) {
  std::ostringstream os;
  os.precision(3);
  os << n;
  return os.str();
}

/// The event pass of CheckYamlText. `count_` is the running number of nodes with aliases
/// expanded; a collection's expanded size is the growth of count_ between its start and end.
class Guard : public YAML::EventHandler {
 public:
  explicit Guard(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnAnchor(const YAML::Mark&, const std::string& name) override { anchor_name_ = name; }

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Leaf(mark, anchor, 1.0, nullptr);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    Leaf(mark, anchor, 1.0, &value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto it = size_.find(anchor);
    if (it == size_.end() || it->second < 0)
      throw ErrorAt(file_, mark,
                    "alias *" + Name(anchor) + " refers to a node that contains it (a cycle)");
    if (count_ + it->second > kMaxExpandedNodes)
      throw ErrorAt(file_, mark,
                    "alias *" + Name(anchor) + " expands the document beyond " +
                        Count(kMaxExpandedNodes) + " nodes (" + Count(count_ + it->second) +
                        "; nested aliases multiply: a 'billion laughs'?)");
    Leaf(mark, YAML::NullAnchor, it->second, nullptr);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Open(mark, anchor, false);
  }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Open(mark, anchor, true);
  }
  void OnSequenceEnd() override { Close(); }
  void OnMapEnd() override { Close(); }

 private:
  struct Collection {
    bool is_map;
    bool at_key = true;  ///< maps: the next node is a key
    YAML::anchor_t anchor;
    double start;        ///< count_ before the collection
    YAML::Mark mark;
    std::unordered_map<std::string, YAML::Mark> keys;
  };

  std::string Name(YAML::anchor_t a) const {
    const auto it = names_.find(a);
    return it == names_.end() ? std::to_string(a) : it->second;
  }
  void Anchor(YAML::anchor_t anchor, double size) {
    if (anchor == YAML::NullAnchor) return;
    size_[anchor] = size;
    names_[anchor] = anchor_name_;
  }
  /// A complete node as a child of the innermost open collection; `key` is the scalar's text
  /// (nullptr for a null, an alias or a collection).
  void Child(const YAML::Mark& mark, const std::string* key) {
    if (stack_.empty() || !stack_.back().is_map) return;
    Collection& c = stack_.back();
    // Every key of every schema is a name; a list, map, null or alias in a key's place (`? [a]`,
    // `~: 1`) would make the loaders' key.as<std::string>() throw yaml-cpp's bad conversion.
    if (c.at_key && !key)
      throw ErrorAt(file_, mark, "a key must be a name, not a list, map, alias or null");
    if (c.at_key) {
      const auto [it, inserted] = c.keys.emplace(*key, mark);
      if (!inserted)
        throw ErrorAt(file_, mark,
                      "duplicate key '" + *key + "' (first at " + Where(it->second) + ")");
    }
    c.at_key = !c.at_key;
  }
  void Leaf(const YAML::Mark& mark, YAML::anchor_t anchor, double size, const std::string* key) {
    count_ += size;
    Anchor(anchor, size);
    Child(mark, key);
  }
  void Open(const YAML::Mark& mark, YAML::anchor_t anchor, bool is_map) {
    if (static_cast<int>(stack_.size()) >= kMaxNesting)
      throw ErrorAt(file_, mark,
                    "maps and lists nested deeper than " + std::to_string(kMaxNesting) +
                        " levels");
    if (anchor != YAML::NullAnchor) {
      size_[anchor] = -1.0;  // open: an alias to it is a cycle
      names_[anchor] = anchor_name_;
    }
    stack_.push_back({is_map, true, anchor, count_, mark, {}});
    count_ += 1.0;
    if (count_ > kMaxExpandedNodes)
      throw ErrorAt(file_, mark, "more than " + Count(kMaxExpandedNodes) + " nodes");
  }
  void Close() {
    Collection c = std::move(stack_.back());
    stack_.pop_back();
    Anchor(c.anchor, count_ - c.start);
    // In a key's place a collection is an error (Child), in a value's place a child.
    Child(c.mark, nullptr);
  }

  const std::string& file_;
  std::vector<Collection> stack_;
  std::map<YAML::anchor_t, double> size_;  ///< expanded size; −1 while the node is open
  std::map<YAML::anchor_t, std::string> names_;
  std::string anchor_name_;
  double count_ = 0.0;
};

}  // namespace

void CheckYamlText(const std::string& text, const std::string& file_label) {
  if (text.size() > kMaxInputFileBytes)
    throw InputError(file_label, 0, 0,
                     std::to_string(text.size()) + " bytes; input files are limited to " +
                         std::to_string(kMaxInputFileBytes >> 20) + " MiB");
  std::istringstream in(text);
  Guard guard(file_label);
  try {
    YAML::Parser parser(in);
    parser.HandleNextDocument(guard);
  } catch (const YAML::Exception& e) {
    throw ErrorAt(file_label, e.mark, e.msg, ErrorCode::kSyntax);
  }
}

std::string ReadInputFile(const std::string& path) {
  // Opened without blocking and checked (problems/path_checks.h): a FIFO would block the open
  // until a writer appears, so it is refused rather than waited on.
  std::string reason;
  const int fd = problems::OpenInputFile(path, &reason);
  if (fd < 0) throw InputError(path, 0, 0, reason);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) &&
      static_cast<std::uintmax_t>(st.st_size) > kMaxInputFileBytes) {
    ::close(fd);
    throw InputError(path, 0, 0,
                     std::to_string(st.st_size) + " bytes; input files are limited to " +
                         std::to_string(kMaxInputFileBytes >> 20) + " MiB");
  }
  // Read at most one chunk beyond the limit: /dev/zero or a growing file have no size to check
  // beforehand.
  std::string text;
  char chunk[1 << 16];
  while (text.size() <= kMaxInputFileBytes) {
    const ssize_t got = ::read(fd, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      throw InputError(path, 0, 0, "cannot read the file: " + why);
    }
    if (got == 0) break;
    text.append(chunk, static_cast<std::size_t>(got));
  }
  ::close(fd);
  if (text.size() > kMaxInputFileBytes)
    throw InputError(path, 0, 0,
                     "more than " + std::to_string(kMaxInputFileBytes >> 20) +
                         " MiB; input files are limited to " +
                         std::to_string(kMaxInputFileBytes >> 20) + " MiB");
  return text;
}

}  // namespace invoc::dsl
