// The output folder (--out) of a command that writes one: created, locked for the whole run, and
// checked against the command's input files, so that
//   - two commands writing the same folder at once cannot interleave: the second is refused
//     with the folder and the pid of the first (a sweep's journal renamed under a running sweep
//     lost its runs), and
//   - no output overwrites a file the command read (identify --out at the recording's folder
//     replaced the recording with the identified trajectory.csv).
//
// The lock is an advisory flock(2) on DIR/.invoc.lock, held by an open descriptor: the kernel
// releases it when the process ends, however it ends (SIGKILL included), so a stale lock file
// never blocks the next run. The file holds the holder's pid, for the refusal message only.
// Forked sweep workers inherit the descriptor and with it the lock (one open file description),
// which is right: they die with the parent (solvers/sweep.cc).
#ifndef INVOC_REPORT_OUTPUT_FOLDER_H_
#define INVOC_REPORT_OUTPUT_FOLDER_H_

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/problem_loader.h"
#include "problems/tracking_source.h"

namespace invoc::report {

/// A folder that cannot be made, locked or written, or that would overwrite an input. The
/// message is complete (folder, reason); commands print it after "invoc <command>: " and exit
/// with status 2.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The name of the lock file inside an output folder.
inline constexpr const char* kLockFileName = ".invoc.lock";

class OutputFolder {
 public:
  /// Creates `path` (and its parents) and takes its lock, without waiting. Throws
  /// OutputFolderError: "cannot create folder DIR: …", or "DIR is in use by another invoc
  /// (pid N); wait for it to finish or choose another --out".
  explicit OutputFolder(std::filesystem::path path);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

/// Refuses (OutputFolderError) when one of `outputs` — names of files a command writes in
/// `dir`, or paths relative to it — is one of `inputs` (a folder among them stands for the files
/// directly in it; std::filesystem::equivalent: the same file by any name, hard links and
/// symlinks included). Creates and changes nothing. Also registers `inputs` with
/// WriteFileAtomically (report/result_files.h), which refuses to replace any of them whatever the
/// name it is given — the net under outputs whose names are known only when written.
void ProtectInputs(const std::filesystem::path& dir,
                   const std::vector<std::filesystem::path>& inputs,
                   const std::vector<std::string>& outputs);

/// Refuses (OutputFolderError) when `dir` holds a result.json that another command wrote (its
/// "command" key names another command): identify, sweep and sparsity all default to
/// results/<stem>, and one's result.json beside the other's companions would be a mixed set.
/// The same command may write over its own results (a re-run, a resumed sweep).
void CheckNotAnotherCommandsResults(const std::string& command, const std::filesystem::path& dir);

/// The output folder of every writing command: ProtectInputs first — so that a refused command
/// leaves nothing behind, not even a folder or a lock file in the user's input folder — then
/// the folder created and locked (OutputFolder), then CheckNotAnotherCommandsResults under the
/// lock. Throws OutputFolderError (app/output_folder.h prints it: "invoc <command>: <reason>").
std::unique_ptr<OutputFolder> LockOutputFolder(const std::string& command,
                                               const std::filesystem::path& dir,
                                               const std::vector<std::filesystem::path>& inputs,
                                               const std::vector<std::string>& outputs);

/// The files a problem file makes a command read: the file itself, its model file, its
/// recording (`source: tracking:`) and a transfer's weights file, where present.
std::vector<std::filesystem::path> InputFilesOf(const dsl::ProblemSpec& spec);
/// The files and folder (TUM Kitchen) of a tracking source.
std::vector<std::filesystem::path> InputFilesOf(const problems::TrackingSourceOptions& source);

}  // namespace invoc::report

#endif  // INVOC_REPORT_OUTPUT_FOLDER_H_
