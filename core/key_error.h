// An invalid_argument about one key of the user's input, named by its dotted path ("task.goal",
// "costs.hand_jerk"): thrown where a problem is built from valid-looking values that do not fit
// (an unreachable goal, a term's reference), so that the layer that read the input (dsl/, through
// ProblemSpec::WhereOf) places the message at that key without reading the message's text.
// The message itself is the whole text the user sees after the location.
#ifndef INVOC_CORE_KEY_ERROR_H_
#define INVOC_CORE_KEY_ERROR_H_

#include <stdexcept>
#include <string>

namespace invoc::core {

class KeyError : public std::invalid_argument {
 public:
  KeyError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  /// The dotted path of the key the error concerns.
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

}  // namespace invoc::core

#endif  // INVOC_CORE_KEY_ERROR_H_
