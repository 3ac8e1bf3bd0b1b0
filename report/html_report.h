// report.html: one self-contained page per command run, beside its result.json (docs/report.md).
// Everything is inline — the figures as the same SVG the command writes beside it, the styles,
// and two small scripts (a stick-figure animation of the arm and a self-check of the figures) —
// so that the page opens without network access, from any folder, and can be mailed alone.
//
// Plain inline SVG (report/svg_plot.h) rather than a vendored JavaScript plotting library: the
// figures are already SVG files the commands write; the same markup inline keeps the page free of
// third-party code, licences and build steps, and readable without JavaScript.
//
// The self-check runs on load: every figure's panels must have a non-empty bounding box, at
// least three text elements (title and axis labels) and a series with data; script errors are
// caught by a window.onerror hook. Its verdict is written into <pre id="invoc-selfcheck">
// ("ok" or one problem a line), which the browser test (tests/report/) reads from the DOM.
#ifndef INVOC_REPORT_HTML_REPORT_H_
#define INVOC_REPORT_HTML_REPORT_H_

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "formulation/reaching_problem.h"
#include "models/arm_model.h"
#include "solvers/ipopt_solver.h"

namespace invoc::report {

/// The page's file name.
inline constexpr const char* kReportHtmlName = "report.html";

/// The title of a problem's report: the file's `description:` where it has one, else the stem
/// of its file name (never a path).
std::string ProblemTitle(const std::string& description, const std::string& file);

/// Limits of the active joints for figures (±∞ or empty: none drawn).
struct JointLimits {
  std::vector<double> lower, upper;  ///< rad
  std::vector<double> velocity;      ///< |q̇| (rad/s)
  std::vector<double> torque;        ///< |τ| (N m)
};
JointLimits ModelJointLimits(const models::ArmModel& model);

/// joints.svg: joint angles, velocities and torques against time, one panel each with every
/// joint, the limits dashed in the joint's colour; and the muscle pairs' net forces where the
/// motion has them. Panels whose quantity the motion lacks are left out.
std::string JointFiguresSvg(const formulation::Motion& motion,
                            const std::vector<std::string>& joints, const JointLimits& limits,
                            const std::string& title);

/// A bar chart of weights (one bar per term).
std::string WeightsSvg(const std::vector<std::string>& terms, const std::vector<double>& weights,
                       const std::string& title);

/// convergence.svg: Ipopt's iterations of one solve — the objective, and log₁₀ of the primal and
/// dual infeasibilities and of the barrier parameter μ (which bounds the complementarity gap)
/// — against the iteration; restoration-phase iterations marked. "" when `history` is empty.
std::string ConvergenceSvg(const std::vector<solvers::IterationInfo>& history,
                           const std::string& title);

/// Builds the page: sections of tables, figures and animations, in the order added.
class HtmlReport {
 public:
  /// `title` heads the page; `command` ("solve", …) and `subtitle` (e.g. the file's name) go
  /// under it.
  HtmlReport(std::string title, std::string command, std::string subtitle = "");

  /// A new section (h2); later items go into it.
  void Section(const std::string& heading);
  /// A paragraph of plain text (escaped).
  void Paragraph(const std::string& text);
  /// The status, message, objective, iterations, constraint violation and timings of a
  /// result.json (its contract keys, report/result_files.h), as a table; absent keys are skipped.
  void Summary(const nlohmann::json& result);
  /// A two-column table of name → value.
  void KeyValues(const std::string& caption,
                 const std::vector<std::pair<std::string, std::string>>& rows);
  /// A table with a header row.
  void Table(const std::string& caption, const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows);
  /// An SVG document (its XML prolog dropped) inline, with a caption.
  void Figure(const std::string& caption, const std::string& svg);
  /// A stick figure of the arm replaying `motion` (the chain shoulder → elbow → wrist → hand of
  /// the points it has) in the planes of PathPlanes, with play/pause and a time slider. Nothing
  /// is added when the motion has fewer than two of those points.
  void Animation(const std::string& caption, const formulation::Motion& motion);

  /// The complete page.
  std::string Render() const;

 private:
  std::string title_, command_, subtitle_;
  std::string body_;
  int animations_ = 0;
};

/// A number for a table cell: %.6g, "–" when not finite.
std::string Cell(double v);

}  // namespace invoc::report

#endif  // INVOC_REPORT_HTML_REPORT_H_
