#include "app/output_folder.h"

#include <iostream>

namespace invoc::app {

namespace fs = std::filesystem;

std::unique_ptr<OutputFolder> OpenOutputFolder(const std::string& command, const fs::path& dir,
                                               const std::vector<fs::path>& inputs,
                                               const std::vector<std::string>& outputs) {
  try {
    return report::LockOutputFolder(command, dir, inputs, outputs);
  } catch (const OutputFolderError& e) {
    std::cerr << "invoc " << command << ": " << e.what() << "\n";
    return nullptr;
  }
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

fs::path OutputPath(const std::string& out, const std::string& file) {
  return out.empty() ? fs::path("results") / fs::path(file).stem() : fs::path(out);
}

}  // namespace invoc::app
