#include "models/xml_prescan.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>

namespace invoc::models {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// TinyXML's names: a letter, '_' or a byte ≥ 0x7F first, then also digits, '-', '.', ':'. A
/// name it would not read as one (it reads "<1x>" as unknown markup up to the first '>') is
/// refused rather than read differently.
bool StartsName(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return u >= 0x7F || std::isalpha(u) || c == '_';
}
bool ContinuesName(char c) {
  return StartsName(c) || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.' ||
         c == ':';
}

/// Decodes &lt; &gt; &amp; &quot; &apos; and ASCII character references (&#97; &#x61;) as
/// TinyXML does; any other '&' stays as it is (so does TinyXML's). Returns false, with the
/// reference in *bad, for a character reference TinyXML would read differently: malformed (it
/// fails) or beyond ASCII (outside UTF-8 documents it keeps only the low byte).
bool DecodeEntities(const char* s, std::size_t n, std::string* out, std::string* bad) {
  out->clear();
  out->reserve(n);
  static const struct {
    const char* name;
    char c;
  } kNamed[] = {{"lt;", '<'}, {"gt;", '>'}, {"amp;", '&'}, {"quot;", '"'}, {"apos;", '\''}};
  for (std::size_t i = 0; i < n;) {
    if (s[i] != '&') {
      out->push_back(s[i++]);
      continue;
    }
    bool done = false;
    for (const auto& e : kNamed) {
      const std::size_t len = std::strlen(e.name);
      if (n - i - 1 >= len && std::memcmp(s + i + 1, e.name, len) == 0) {
        out->push_back(e.c);
        i += 1 + len;
        done = true;
        break;
      }
    }
    if (done) continue;
    if (i + 1 < n && s[i + 1] == '#') {
      const bool hex = i + 2 < n && s[i + 2] == 'x';
      std::size_t k = i + (hex ? 3 : 2);
      unsigned code = 0;
      std::size_t digits = 0;
      for (; k < n && digits < 4; ++k, ++digits) {
        const unsigned char c = static_cast<unsigned char>(s[k]);
        if (hex ? !std::isxdigit(c) : !std::isdigit(c)) break;
        code = code * (hex ? 16 : 10) +
               static_cast<unsigned>(std::isdigit(c) ? c - '0' : std::tolower(c) - 'a' + 10);
      }
      if (digits == 0 || k >= n || s[k] != ';' || code == 0 || code > 0x7E) {
        std::size_t end = i + 1;
        while (end < n && end < i + 12 && s[end] != ';') ++end;
        *bad = std::string(s + i, std::min(n, end + 1) - i);
        return false;
      }
      out->push_back(static_cast<char>(code));
      i = k + 1;
      continue;
    }
    out->push_back(s[i++]);
  }
  return true;
}

class Scanner {
 public:
  Scanner(const std::string& text, const std::string& label, const XmlLimits& limits)
      : t_(text), label_(label), limits_(limits) {}

  XmlDocument Run() {
    const std::size_t n = t_.size();
    if (n > limits_.max_bytes)
      Fail(
          0, 0,
          std::to_string(n) + " bytes; URDF files are limited to " + FormatSize(limits_.max_bytes));
    if (const void* nul = std::memchr(t_.data(), '\0', n)) {
      MoveTo(static_cast<std::size_t>(static_cast<const char*>(nul) - t_.data()));
      Fail(line_, Column(), "NUL byte (binary data, not a URDF text file?)");
    }
    if (t_.compare(0, 3, "\xEF\xBB\xBF") == 0) MoveTo(3);
    while (p_ < n) {
      const std::size_t lt = t_.find('<', p_);
      if (lt == std::string::npos) {
        MoveTo(n);
        break;
      }
      MoveTo(lt);
      const int line = line_, column = Column();
      if (StartsWith("<!--")) {
        Skip("-->", 4, line, column, "comment");
      } else if (StartsWith("<![CDATA[")) {
        Skip("]]>", 9, line, column, "CDATA section");
      } else if (StartsWith("<?")) {
        // TinyXML ends it at the first '>', which must be that of "?>".
        const std::size_t gt = t_.find('>', p_);
        if (gt == std::string::npos || t_[gt - 1] != '?' || gt < p_ + 3)
          Fail(line, column,
               gt == std::string::npos ? "processing instruction never closed (no '?>')"
                                       : "'>' inside a processing instruction");
        MoveTo(gt + 1);
      } else if (StartsWith("<!DOCTYPE")) {
        // '[' looked for before the '>' only: a search to the end of the text for each of many
        // DOCTYPEs would be quadratic.
        const std::size_t gt = t_.find('>', p_);
        const std::size_t end = gt == std::string::npos ? t_.size() : gt;
        if (std::memchr(t_.data() + p_, '[', end - p_))
          Fail(line, column,
               "a DOCTYPE with an internal subset (entity declarations) is not supported: a "
               "URDF needs none");
        if (gt == std::string::npos) Fail(line, column, "DOCTYPE not closed (no '>')");
        MoveTo(gt + 1);
      } else if (StartsWith("<!")) {
        Fail(line, column, "unknown markup '<!' (only comments, CDATA and DOCTYPE start so)");
      } else if (StartsWith("</")) {
        EndTag(line, column);
      } else {
        StartTag(line, column);
      }
    }
    if (!open_.empty()) {
      const XmlElement& e = doc_.elements[open_.back()];
      Fail(e.line, e.column, "<" + QuoteName(e.name) + "> is never closed (the file ends)");
    }
    if (doc_.elements.empty()) Fail(0, 0, "no XML element (an empty file, or not XML?)");
    return std::move(doc_);
  }

 private:
  [[noreturn]] void Fail(int line, int column, const std::string& message) const {
    throw XmlError(label_, line, column, message);
  }

  static std::string QuoteName(const std::string& name) {
    const std::string q = QuoteForMessage(name);
    return q.substr(1, q.size() - 2);
  }

  bool StartsWith(const char* s) const { return t_.compare(p_, std::strlen(s), s) == 0; }
  int Column() const { return static_cast<int>(p_ - line_start_ + 1); }
  bool AtEnd() const { return p_ >= t_.size(); }

  /// Advances to `q`, counting lines on the way (each byte is counted once: linear).
  void MoveTo(std::size_t q) {
    for (const char* c = t_.data() + p_; c < t_.data() + q;) {
      const void* nl = std::memchr(c, '\n', static_cast<std::size_t>(t_.data() + q - c));
      if (!nl) break;
      c = static_cast<const char*>(nl) + 1;
      ++line_;
      line_start_ = static_cast<std::size_t>(c - t_.data());
    }
    p_ = q;
  }

  void SkipSpace() {
    std::size_t q = p_;
    while (q < t_.size() && IsSpace(t_[q])) ++q;
    MoveTo(q);
  }

  /// Skips a construct that ends at `end` (comment, CDATA, processing instruction).
  void Skip(const char* end, std::size_t open_length, int line, int column, const char* what) {
    const std::size_t e = t_.find(end, p_ + open_length);
    if (e == std::string::npos)
      Fail(line, column, std::string(what) + " never closed (no '" + end + "' before the end)");
    MoveTo(e + std::strlen(end));
  }

  /// A name (possibly empty, when the next byte cannot start one).
  std::string Name() {
    std::size_t q = p_;
    if (q < t_.size() && StartsName(t_[q]))
      while (q < t_.size() && ContinuesName(t_[q])) ++q;
    std::string name = t_.substr(p_, q - p_);
    MoveTo(q);
    return name;
  }

  void EndTag(int line, int column) {
    MoveTo(p_ + 2);
    const std::string name = Name();
    SkipSpace();
    if (AtEnd() || t_[p_] != '>')
      Fail(line, column, "closing tag </" + QuoteName(name) + " not ended by '>'");
    MoveTo(p_ + 1);
    if (open_.empty())
      Fail(line, column, "closing tag </" + QuoteName(name) + "> without an opening tag");
    const XmlElement& e = doc_.elements[open_.back()];
    if (e.name != name)
      Fail(line, column,
           "</" + QuoteName(name) + "> closes <" + QuoteName(e.name) + "> (opened at " +
               std::to_string(e.line) + ":" + std::to_string(e.column) + ")");
    open_.pop_back();
  }

  void StartTag(int line, int column) {
    MoveTo(p_ + 1);
    XmlElement e;
    e.name = Name();
    e.line = line;
    e.column = column;
    e.depth = static_cast<int>(open_.size());
    e.parent = open_.empty() ? -1 : open_.back();
    if (e.name.empty()) Fail(line, column, "'<' not followed by an element name");
    if (!AtEnd() && !IsSpace(t_[p_]) && t_[p_] != '/' && t_[p_] != '>')
      Fail(line_, Column(),
           "unexpected " + QuoteForMessage(std::string(1, t_[p_])) + " in the name of <" +
               QuoteName(e.name) + ">");
    if (e.depth >= limits_.max_depth)
      Fail(line, column,
           "elements nested deeper than " + std::to_string(limits_.max_depth) +
               " levels (a robot description needs a handful)");
    if (doc_.elements.size() >= limits_.max_elements)
      Fail(line, column,
           "more than " + std::to_string(limits_.max_elements) +
               " elements (far beyond any robot description)");
    bool self_closing = false;
    for (;;) {
      SkipSpace();
      if (AtEnd()) Fail(line, column, "tag <" + QuoteName(e.name) + " not ended by '>'");
      if (t_[p_] == '>') {
        MoveTo(p_ + 1);
        break;
      }
      if (t_[p_] == '/') {
        if (p_ + 1 >= t_.size() || t_[p_ + 1] != '>')
          Fail(line_, Column(), "'/' in a tag not followed by '>'");
        MoveTo(p_ + 2);
        self_closing = true;
        break;
      }
      Attribute(line, column, &e);
    }
    doc_.elements.push_back(std::move(e));
    if (!self_closing) open_.push_back(static_cast<int>(doc_.elements.size()) - 1);
  }

  void Attribute(int line, int column, XmlElement* e) {
    const int aline = line_, acolumn = Column();
    XmlAttribute a;
    a.name = Name();
    if (a.name.empty())
      Fail(aline, acolumn,
           "unexpected " + QuoteForMessage(std::string(1, t_[p_])) + " in tag <" +
               QuoteName(e->name) + "> (started at " + std::to_string(line) + ":" +
               std::to_string(column) + ")");
    SkipSpace();
    if (AtEnd() || t_[p_] != '=')
      Fail(aline, acolumn, "attribute " + QuoteForMessage(a.name) + " without '=\"value\"'");
    MoveTo(p_ + 1);
    SkipSpace();
    if (AtEnd() || (t_[p_] != '"' && t_[p_] != '\''))
      Fail(aline, acolumn, "attribute " + QuoteForMessage(a.name) + ": value not in quotes");
    const std::size_t close = t_.find(t_[p_], p_ + 1);
    if (close == std::string::npos)
      Fail(aline, acolumn, "attribute " + QuoteForMessage(a.name) + ": value never closed");
    // The text as written is checked (decoding only shortens it): a huge value is not copied.
    if (close - p_ - 1 > limits_.max_attribute_bytes)
      Fail(aline, acolumn,
           "attribute " + QuoteForMessage(a.name) + ": value longer than " +
               FormatSize(limits_.max_attribute_bytes));
    std::string bad;
    if (!DecodeEntities(t_.data() + p_ + 1, close - p_ - 1, &a.value, &bad))
      Fail(aline, acolumn,
           "attribute " + QuoteForMessage(a.name) + ": character reference " +
               QuoteForMessage(bad) + " (only &#1; to &#126; are read alike by every parser)");
    for (const XmlAttribute& b : e->attributes)  // at most max_attributes: bounded
      if (b.name == a.name)
        Fail(aline, acolumn, "attribute " + QuoteForMessage(a.name) + " given twice");
    if (e->attributes.size() >= limits_.max_attributes)
      Fail(aline, acolumn,
           "more than " + std::to_string(limits_.max_attributes) + " attributes in <" +
               QuoteName(e->name) + ">");
    MoveTo(close + 1);
    e->attributes.push_back(std::move(a));
  }

  const std::string& t_;
  const std::string& label_;
  const XmlLimits& limits_;
  std::size_t p_ = 0, line_start_ = 0;
  int line_ = 1;
  XmlDocument doc_;
  std::vector<int> open_;
};

}  // namespace

const std::string* XmlElement::Attribute(const std::string& attribute) const {
  for (const XmlAttribute& a : attributes)
    if (a.name == attribute) return &a.value;
  return nullptr;
}

std::string FormatSize(std::size_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (1u << 10) && bytes % (1u << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

std::string LocatedMessage(const std::string& label, int line, int column,
                           const std::string& message) {
  std::string out = label;
  if (line > 0) out += ":" + std::to_string(line);
  if (line > 0 && column > 0) out += ":" + std::to_string(column);
  return out + ": " + message;
}

XmlError::XmlError(const std::string& label, int line, int column, const std::string& message)
    : std::invalid_argument(LocatedMessage(label, line, column, message)),
      line_(line),
      column_(column) {}

std::string QuoteForMessage(const std::string& text) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7F) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    } else {
      out.push_back(static_cast<char>(c));
    }
  }
  if (text.size() > kMax) out += "…";
  return out + "'";
}

XmlDocument ScanXml(const std::string& text, const std::string& label, const XmlLimits& limits) {
  return Scanner(text, label, limits).Run();
}

}  // namespace invoc::models
