// The files the solving commands write (docs/cli.md, "Contracts"): result.json, trajectory.csv and
// the hand-path figure, each written atomically (a temporary file in the same folder, then a
// rename), so a reader never sees half a file and an interrupted run leaves the previous one.
#ifndef INVOC_REPORT_RESULT_FILES_H_
#define INVOC_REPORT_RESULT_FILES_H_

#include <array>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "formulation/identify_problem.h"
#include "formulation/reaching_problem.h"
#include "solvers/ipopt_solver.h"

namespace invoc::report {

/// Writes `contents` to `path` via a temporary `path.tmp.<pid>.<random>` in the same folder
/// (written, fsync'd) and a rename, so that a reader — or the next run after a kill — finds the
/// previous complete file or the new complete one, never a part. The temporary is created with
/// O_CREAT|O_EXCL|O_NOFOLLOW: a file or symlink planted at its name is never opened, let alone
/// followed (another random name is tried); the rename replaces a symlink at `path` itself, not
/// its target. Creates the folder. Removes the temporaries of `path` that killed writers left
/// (their pid no longer runs). Refuses to replace a file registered with ProtectInputFile.
/// Throws std::runtime_error naming the path and the system's reason on failure (every write,
/// fsync and close is checked; the temporary is removed).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

/// Writes several files of one run into `dir` so that they appear together: every file is first
/// written to its temporary (checked, fsync'd); only when all are on disk are they renamed into
/// place, the last of `files` last. A failed write (a full disk, a file-size limit) thus leaves
/// the folder as it was — never one run's result.json beside another run's trajectory.csv.
///
/// Why temporaries and renames rather than a fresh folder renamed into place: --out itself is
/// the folder users name and hold (it carries the lock and, for sweeps, the journal), so it
/// cannot be swapped. Once the temporaries are written, the renames rarely fail, but can: a
/// rename over a new name adds a directory entry, which may need a block (ENOSPC). A failed
/// rename removes the files of the set already renamed (and the remaining temporaries), so the
/// folder holds the previous last file and no newer companions beside it. For a kill between
/// renames (a window of microseconds) the last file is the commit point: pass result.json last,
/// after AddFileManifest put the others' sizes and hashes into it (WriteResultSet does both),
/// and a reader can tell a complete set from newer companions beside an older result.json.
/// Throws std::runtime_error.
void WriteFilesTogether(const std::filesystem::path& dir,
                        const std::vector<std::pair<std::string, std::string>>& files);

/// The files of one run of a command: `companions`, then `result` with their manifest
/// (AddFileManifest) as `name`, the commit point, all written together (WriteFilesTogether).
void WriteResultSet(const std::filesystem::path& dir,
                    std::vector<std::pair<std::string, std::string>> companions,
                    const nlohmann::json& result, const std::string& name = "result.json");

/// result.json's "files": name → {bytes, fnv1a64 (core/atomic_file.h)} of each companion file written with it, so
/// that the set can be checked (WriteFilesTogether).
void AddFileManifest(nlohmann::json* result,
                     const std::vector<std::pair<std::string, std::string>>& companions);

/// Registers a file this command read: WriteFileAtomically and WriteFilesTogether refuse to
/// replace it (std::filesystem::equivalent, any name). report/output_folder.h registers a
/// command's inputs.
void ProtectInputFile(const std::filesystem::path& input);
/// Throws std::runtime_error when `target` exists and is one of the protected inputs.
void CheckNotAnInput(const std::filesystem::path& target);

/// The wall-clock split of a command run (s).
struct ResultTiming {
  double total_s = 0.0;   ///< the whole command: loading, set-up, solve, up to writing
  double setup_s = 0.0;   ///< building the problem and compiling its derivatives
  double solver_s = 0.0;  ///< Ipopt's own work
  double function_evaluations_s = 0.0;
};

/// The contract keys of result.json: status (a word of solvers/solve_status.h), message,
/// objective, weights (term → value), iterations, point ("last_iterate" or "initial_guess"),
/// timing, nlp, constraint_violation. Commands add their own keys to it.
nlohmann::json ResultJson(const solvers::SolveReport& report,
                          const std::vector<std::string>& term_names,
                          const std::vector<double>& weights, const ResultTiming& timing);

/// v, or null where it is NaN or infinite (nlohmann-json writes those as null anyway; this
/// keeps it explicit for values that may be NaN).
nlohmann::json Finite(double v);

/// JSON text with 2-space indentation and full double precision, ending in a newline.
std::string JsonText(const nlohmann::json& j);

/// trajectory.csv: header `t,q_<joint>...,hand_x,hand_y,hand_z[,elbow_x,elbow_y,elbow_z]` (the
/// elbow columns where the motion has an "elbow" point; t in s, q in rad, positions in m, the
/// names readers look for), then the motion's further quantities where it has them, each name
/// carrying its unit: `qd_<joint>[rad/s]`, `qdd_<joint>[rad/s^2]`, `qddd_<joint>[rad/s^3]`,
/// `tau_<joint>[Nm]`, `F_<pair>[N]`, `hand_vx[m/s]`…`hand_speed[m/s]`, `elbow_vx[m/s]`….
/// One row per node, %.17g.
std::string TrajectoryCsv(const formulation::Motion& motion, const std::vector<std::string>& joints);

/// trajectory.csv, and with resample_dt > 0 trajectory_uniform.csv: the same columns on the
/// uniform grid t₀ + j·resample_dt (formulation/motion_resample.h, `--resample`).
std::vector<std::pair<std::string, std::string>> TrajectoryFiles(
    const formulation::Motion& motion, const std::vector<std::string>& joints,
    double resample_dt = 0.0);

/// Hand speed |dp/dt| (m/s) at each node of a motion, by finite differences of the hand
/// positions (central inside, one-sided at the ends).
std::vector<double> HandSpeed(const formulation::Motion& motion);

/// The planes a figure of these paths shows, as pairs of coordinates (0 x, 1 y, 2 z): the one
/// plane of a planar motion (one coordinate constant within 1e-9 m over all paths), else x–y,
/// x–z and y–z.
std::vector<std::array<int, 2>> PathPlanes(
    const std::vector<std::vector<std::array<double, 3>>>& paths);

/// hand.svg: the hand path of each motion in the planes of PathPlanes (equal scales), with the
/// straight line from start to goal and start and goal markers, and its speed against time.
/// `motions` pairs a legend label with a motion ("computed", "recorded").
std::string HandFigureSvg(const std::vector<std::pair<std::string, formulation::Motion>>& motions,
                          const std::string& title);

/// paths.svg of `invoc identify` (Fig. 6 of the paper): the recorded and the identified hand path
/// in the planes of PathPlanes (equal scales) with start, goal and the straight line, the elbow
/// paths where the recording has elbow positions and the motion an "elbow" point, and the hand
/// (and elbow) speed profiles, recorded against identified.
std::string PathsFigureSvg(const models::Recording& recorded, const formulation::Motion& computed,
                           const std::string& title);

/// single_terms.svg of `invoc identify` (Fig. 7 of the paper): the RMSD (mm) of each single
/// term's own optimum (w = eᵢ) next to that of the identified combination (the last bar).
std::string SingleTermsSvg(const std::vector<std::string>& terms,
                           const std::vector<double>& rmsd_mm, double identified_rmsd_mm,
                           const std::string& title);

}  // namespace invoc::report

#endif  // INVOC_REPORT_RESULT_FILES_H_
