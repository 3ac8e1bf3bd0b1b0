// The command line's side of an output folder (--out): its default path, the refusal printed,
// the "wrote OUT/{…}" names. The folder itself — created, locked for the whole run, checked
// against the command's inputs — is report/output_folder.h.
#ifndef INVOC_APP_OUTPUT_FOLDER_H_
#define INVOC_APP_OUTPUT_FOLDER_H_

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "report/output_folder.h"

namespace invoc::app {

using report::InputFilesOf;
using report::OutputFolder;
using report::OutputFolderError;

/// report::LockOutputFolder; on failure prints "invoc <command>: <reason>" on stderr and
/// returns null: the command then exits with status 2.
std::unique_ptr<OutputFolder> OpenOutputFolder(const std::string& command,
                                               const std::filesystem::path& dir,
                                               const std::vector<std::filesystem::path>& inputs,
                                               const std::vector<std::string>& outputs);

/// "a, b, c": the files a command wrote, for its "wrote OUT/{…}" line.
std::string JoinNames(const std::vector<std::string>& names);

/// `out` if given, else results/<stem of `file`> (the default of every command, docs/cli.md).
std::filesystem::path OutputPath(const std::string& out, const std::string& file);

}  // namespace invoc::app

#endif  // INVOC_APP_OUTPUT_FOLDER_H_
