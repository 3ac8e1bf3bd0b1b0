// The error a user's input causes: what was wrong (a stable code), where (file, line, column)
// and which key (its dotted path, "task.goal"), as data; what() is the formatted line
// "FILE:LINE:COL: message" that the CLI prints. No YAML here: the layers above dsl/ (pipeline/,
// report/, app/, python/) catch and format InputError through this header alone; the YAML-node
// helpers that make one (ErrorAt, CheckMapKeys, ...) are dsl/yaml_error.h.
#ifndef INVOC_DSL_INPUT_ERROR_H_
#define INVOC_DSL_INPUT_ERROR_H_

#include <stdexcept>
#include <string>

namespace invoc::dsl {

/// What kind of mistake an InputError reports. The names (ErrorCodeName) are stable: scripts
/// and the Python module may compare them.
enum class ErrorCode {
  kInvalid,      ///< "invalid": any other check of a value or of values together
  kSyntax,       ///< "syntax": the file is no valid YAML
  kUnknownKey,   ///< "unknown-key": a key the section does not have
  kMissingKey,   ///< "missing-key": a required key is absent
  kBadType,      ///< "bad-type": a value of the wrong type (a string for a number, ...)
  kOutOfRange,   ///< "out-of-range": a number outside the key's range
  kUnknownName,  ///< "unknown-name": a value not among the allowed names (enumerations)
  kBuild,        ///< "build": the problem cannot be built from valid values (an unreachable goal)
};

/// The stable name of a code: "invalid", "syntax", "unknown-key", "missing-key", "bad-type",
/// "out-of-range", "unknown-name", "build".
const char* ErrorCodeName(ErrorCode code);

/// An error in an input file. line and column are 1-based; 0 means unknown (then omitted from
/// what(): "FILE: message"). `key` is the dotted path of the key concerned ("task.goal",
/// "discretization.intervals", "costs.hand_jerk"), "" when the error concerns no one key.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, int column, std::string message,
             ErrorCode code = ErrorCode::kInvalid, std::string key = std::string());

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  /// The message without the location.
  const std::string& message() const { return message_; }
  ErrorCode code() const { return code_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_, column_;
  std::string message_;
  ErrorCode code_;
  std::string key_;
};

}  // namespace invoc::dsl

#endif  // INVOC_DSL_INPUT_ERROR_H_
