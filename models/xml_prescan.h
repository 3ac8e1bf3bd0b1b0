// A bounded, iterative, linear-time scan of XML text into a flat list of elements, run on a URDF
// before it reaches liburdfdom. urdfdom parses with TinyXML, which recurses once per nesting
// level (a 60 000-deep file overflows the stack) and is quadratic in nesting depth and in the
// attributes of one element (each new attribute is compared with all before it); the scan
// refuses such input with a located message, so that TinyXML only ever sees small, shallow,
// well-formed text.
//
// The scan knows what TinyXML knows of XML: elements with single- or double-quoted attributes,
// self-closing tags, comments, CDATA sections, processing instructions (the XML declaration) and
// a DOCTYPE without an internal subset. Entity references in attribute values are decoded (the
// five predefined ones and ASCII character references) as TinyXML decodes them; entity
// declarations are refused — TinyXML would not expand them either, and a URDF needs none. What
// TinyXML would read differently from the scan (a name it does not take for one, '>' inside a
// processing instruction, a non-ASCII character reference) is refused too, so that the checks
// made on the scan hold for what urdfdom builds.
#ifndef INVOC_MODELS_XML_PRESCAN_H_
#define INVOC_MODELS_XML_PRESCAN_H_

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace invoc::models {

/// Limits of the scan. The defaults are far beyond any robot description (docs/robustness.md):
/// URDF nests robot > link > visual > geometry > mesh, 5 levels, and Gazebo or transmission
/// extensions a few more; the largest robot descriptions in use (full humanoids with visual and
/// collision meshes) have a few thousand elements and well under a megabyte.
struct XmlLimits {
  std::size_t max_bytes = std::size_t{16} << 20;  ///< as for YAML input files
  int max_depth = 64;                             ///< nesting levels of elements
  std::size_t max_elements = 100000;
  std::size_t max_attributes = 64;                          ///< per element
  std::size_t max_attribute_bytes = std::size_t{64} << 10;  ///< per value, as written
};

struct XmlAttribute {
  std::string name, value;
};

struct XmlElement {
  std::string name;
  int line = 0, column = 0;  ///< of the '<', 1-based (column in bytes)
  int depth = 0;             ///< 0 for a top-level element
  int parent = -1;           ///< index into XmlDocument::elements, -1 at the top
  std::vector<XmlAttribute> attributes;
  /// The value of attribute `name`, or nullptr.
  const std::string* Attribute(const std::string& name) const;
};

/// Elements in document order (a parent before its children).
struct XmlDocument {
  std::vector<XmlElement> elements;
};

/// A malformed or over-limit document: what() is "LABEL:LINE:COL: message" (LABEL alone when
/// the place is the whole file, e.g. its size).
class XmlError : public std::invalid_argument {
 public:
  XmlError(const std::string& label, int line, int column, const std::string& message);
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_, column_;
};

/// "LABEL:LINE:COL: message", "LABEL:LINE: message" (column 0) or "LABEL: message" (line 0).
std::string LocatedMessage(const std::string& label, int line, int column,
                           const std::string& message);

/// "16 MiB", "64 KiB", "100 bytes".
std::string FormatSize(std::size_t bytes);

/// `text` in single quotes for a message: at most 60 bytes of it (then "…"), control bytes and
/// bytes ≥ 0x80 as \xNN, so that binary junk or a megabyte-long name gives a one-line message.
std::string QuoteForMessage(const std::string& text);

/// Scans `text`; `label` names it in messages (a file path). Throws XmlError.
XmlDocument ScanXml(const std::string& text, const std::string& label,
                    const XmlLimits& limits = {});

}  // namespace invoc::models

#endif  // INVOC_MODELS_XML_PRESCAN_H_
