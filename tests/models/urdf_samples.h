// Generated URDF text for the importer's tests (tests/models/urdf_import_test.cc) and the
// hostile CLI cases (tests/hostile/graph_hostile_test.cc): a serial chain of any length, and a
// one-place edit of it.
#ifndef INVOC_TESTS_MODELS_URDF_SAMPLES_H_
#define INVOC_TESTS_MODELS_URDF_SAMPLES_H_

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace invoc::testing {

/// A serial chain l0 → l1 → … → ln of joints j1…jn, one link and its parent joint a line after
/// the first two, each child link 1 kg; joint ji is revolute when (i − 1) is a multiple of
/// `active_every`, fixed otherwise.
inline std::string ChainUrdf(int n, int active_every = 1) {
  std::ostringstream s;
  s << "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
  for (int i = 1; i <= n; ++i) {
    s << "<link name=\"l" << i << "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" "
      << "ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n"
      << "<joint name=\"j" << i << "\" type=\""
      << ((i - 1) % active_every == 0 ? "revolute" : "fixed") << "\"><parent link=\"l" << i - 1
      << "\"/><child link=\"l" << i << "\"/><origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/>"
      << "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>\n";
  }
  s << "</robot>\n";
  return s.str();
}

/// `text` with the first `from` replaced by `to` (a test failure if `from` is not there).
inline std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace invoc::testing

#endif  // INVOC_TESTS_MODELS_URDF_SAMPLES_H_
