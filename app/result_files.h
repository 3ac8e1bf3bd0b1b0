// The files the solving commands write (DESIGN.md, "Contracts"): result.json, trajectory.csv and
// the hand-path figure, each written atomically (a temporary file in the same folder, then a
// rename), so a reader never sees half a file and an interrupted run leaves the previous one.
#ifndef INVOC_APP_RESULT_FILES_H_
#define INVOC_APP_RESULT_FILES_H_

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "costs/identify_problem.h"
#include "costs/reaching_problem.h"
#include "solvers/ipopt_solver.h"

namespace invoc::app {

/// Writes `contents` to `path` via `path.tmp.<pid>` in the same folder (written, fsync'd) and a
/// rename, so that a reader — or the next run after a kill — finds the previous complete file or
/// the new complete one, never a part. Creates the folder. Removes the temporaries of `path`
/// that killed writers left (their pid no longer runs). Throws std::runtime_error naming the
/// path and the system's reason on failure (the temporary is removed).
void WriteFileAtomically(const std::filesystem::path& path, const std::string& contents);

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

/// JSON text with 2-space indentation and full double precision, ending in a newline.
std::string JsonText(const nlohmann::json& j);

/// trajectory.csv: header `t,q_<joint>...,hand_x,hand_y,hand_z[,elbow_x,elbow_y,elbow_z]` (the
/// elbow columns where the motion has an "elbow" point), one row per node, %.17g.
std::string TrajectoryCsv(const costs::Motion& motion, const std::vector<std::string>& joints);

/// Hand speed |dp/dt| (m/s) at each node of a motion, by finite differences of the hand
/// positions (central inside, one-sided at the ends).
std::vector<double> HandSpeed(const costs::Motion& motion);

/// hand.svg: the hand path of each motion in the x–y, x–z and y–z planes (equal scales) and its
/// speed against time. `motions` pairs a legend label with a motion ("computed", "recorded").
std::string HandFigureSvg(const std::vector<std::pair<std::string, costs::Motion>>& motions,
                          const std::string& title);

/// paths.svg of `invoc identify` (Fig. 6 of the paper): the recorded and the computed hand path
/// in the x–y, x–z and y–z planes (equal scales), and the elbow paths in a second row where the
/// recording has elbow positions and the motion an "elbow" point.
std::string PathsFigureSvg(const costs::Recording& recorded, const costs::Motion& computed,
                           const std::string& title);

/// single_terms.svg of `invoc identify` (Fig. 7 of the paper): the RMSD (mm) of each single
/// term's own optimum (w = eᵢ) next to that of the identified combination (the last bar).
std::string SingleTermsSvg(const std::vector<std::string>& terms,
                           const std::vector<double>& rmsd_mm, double identified_rmsd_mm,
                           const std::string& title);

}  // namespace invoc::app

#endif  // INVOC_APP_RESULT_FILES_H_
