#include "dsl/problem_schema.h"

#include <cstdio>
#include <map>
#include <stdexcept>

#include "core/nlp.h"

namespace invoc::dsl {
namespace {

/// The range message of the fractions of the duration (bounds.expressions at, from, to).
const char* const kFraction =
    "a fraction of the duration, in [0, 1]; got {got} (0.4 is 40 % of the motion)";

std::string Shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

const SchemaKey& Typed(const std::string& path, SchemaValue::Kind kind, const char* what) {
  const SchemaKey& k = SchemaEntry(path);
  if (k.value.kind != kind)
    throw std::logic_error("dsl/problem_schema.cc: " + path + " has no " + what + " default");
  return k;
}

}  // namespace

SchemaKey::SchemaKey(std::string path_, std::string type_, std::string default_value_,
                     std::string doc_)
    : path(std::move(path_)),
      type(std::move(type_)),
      default_value(std::move(default_value_)),
      doc(std::move(doc_)) {}

SchemaKey& SchemaKey::Number(double v, std::string text) {
  value.kind = SchemaValue::Kind::kNumber;
  value.number = v;
  default_value = text.empty() ? Shortest(v) : std::move(text);
  return *this;
}

SchemaKey& SchemaKey::Integer(int v) {
  value.kind = SchemaValue::Kind::kInteger;
  value.number = v;
  default_value = std::to_string(v);
  return *this;
}

SchemaKey& SchemaKey::Bool(bool v, std::string text) {
  value.kind = SchemaValue::Kind::kBool;
  value.boolean = v;
  default_value = !text.empty() ? std::move(text) : v ? "true" : "false";
  return *this;
}

SchemaKey& SchemaKey::String(std::string v) {
  value.kind = SchemaValue::Kind::kString;
  value.text = v;
  default_value = std::move(v);
  return *this;
}

SchemaKey& SchemaKey::In(double lo, double hi, std::string message, bool lo_open, bool hi_open) {
  range = SchemaRange{lo, hi, lo_open, hi_open, std::move(message)};
  return *this;
}

const std::vector<SchemaKey>& ProblemSchema() {
  static const std::vector<SchemaKey> schema = {
      {"description", "string", "", "free text describing the problem (ignored by the solvers)"},
      {"model", "string or map", "",
       "required: a model name from models/data (human-arm, planar-2link, icub-arm) or a path to "
       "a model file, relative to the problem file's folder; or a URDF arm as a map (below)"},
      {"model.urdf", "string", "",
       "required in the map: a URDF file (.urdf), relative to the problem file's folder"},
      {"model.base_link", "string", "", "required in the map: the base link of the chain"},
      {"model.tip_link", "string", "",
       "required in the map: the tip link; point `hand` is its origin"},
      {"model.elbow_link", "string", "", "a link whose origin is point `elbow`"},
      {"parameters", "map", "{}",
       "overrides of the model file's parameters, name: number (SI units, as in the model file)"},
      {"discretization", "map", "{}", "time grid of the transcription"},
      SchemaKey{"discretization.intervals", "integer", "", "number of intervals N (nodes 0..N), 1..10000: the NLP grows as N x the model's state"}.Integer(50).In(1, 10000, "must be in 1..10000"),
      SchemaKey{"discretization.scheme", "string", "",
       "integration scheme: trapezoidal | euler | hermite-simpson"}.String("trapezoidal"),
      {"discretization.duration", "number or map", "",
       "duration T of the motion (s), > 0 and <= 3600; required for solve, an identify source may "
       "supply it; a map {free: true, min, max, initial} makes T a decision variable"},
      SchemaKey{"discretization.duration.free", "bool", "",
       "T a decision variable in [min, max] (false: T fixed at initial)"}.Bool(true),
      {"discretization.duration.min", "number", "", "lower bound of a free T (s); required"},
      {"discretization.duration.max", "number", "", "upper bound of a free T (s); required"},
      {"discretization.duration.initial", "number", "sqrt(min*max)",
       "initial T (s) and the duration of the reference motion that normalises the terms"},
      {"task", "map", "",
       "start and goal of the reach, both at rest (zero velocity and acceleration); required "
       "for solve"},
      {"task.start", "map", "", "the start: an endpoint (q, hand, or point + position)"},
      {"task.goal", "map", "", "the goal: an endpoint (q, hand, or point + position)"},
      {"task.start.q", "list of numbers", "",
       "joint angles (rad), one per active joint of the model, in the model's joint order"},
      {"task.start.hand", "list of 3 numbers", "",
       "hand position (m, model base frame); the posture comes from inverse kinematics"},
      SchemaKey{"task.start.point", "string", "", "named point of the model that `position` places"}.String("hand"),
      {"task.start.position", "list of 3 numbers", "",
       "position of `point` (m, model base frame)"},
      {"costs", "map or list", "",
       "required: cost terms, name: options (a map), or a list of names (default options); a "
       "user-defined term is NAME: {expression: TEXT[, weight, reference, at]} (at: evaluated at "
       "that fraction of the duration instead of integrated)"},
      SchemaKey{"regularization", "number", "",
       "epsilon of the fixed regularisation of the modes no term sees (|jerk|^2, and with "
       "muscles |F|^2 and |dF/dt|^2), relative to each quantity's value on the reference motion; "
       ">= 0"}.Number(1e-4, "1e-4").In(0.0, core::kInf, "must be >= 0"),
      {"bounds", "map", "{}",
       "limits of the motion: which of the model's declared limits become constraints, and "
       "further ones; identify: the lower level keeps limits only if the file has this block "
       "(an MPCC, docs/method.md)"},
      SchemaKey{"bounds.joints", "bool", "", "joint ranges as bounds on q"}.Bool(true),
      SchemaKey{"bounds.velocities", "bool", "", "joint velocity limits as bounds on dq/dt"}.Bool(true),
      {"bounds.velocity_limits", "list of numbers", "",
       "|dq/dt| limits (rad/s), one per active joint (.inf: none), replacing the model's"},
      {"bounds.accelerations", "list of numbers", "",
       "|d2q/dt2| limits (rad/s^2), one per active joint (.inf: none), as bounds"},
      SchemaKey{"bounds.torques", "bool or list of numbers", "",
       "joint torque limits |tau| (N m) as path constraints, tau = ID(q, dq, d2q): true for the "
       "model's torque limits, or one limit per active joint (.inf: none)"}.Bool(false),
      {"bounds.planes", "list of maps", "",
       "half-spaces a point must stay in at every node: normal . p >= offset"},
      SchemaKey{"bounds.planes.point", "string", "", "the model's named point"}.String("hand"),
      {"bounds.planes.normal", "list of 3 numbers", "",
       "required: the plane's normal (model base frame; normalised)"},
      {"bounds.planes.offset", "number", "",
       "required: offset (m): the point stays where normal . p >= offset"},
      {"bounds.expressions", "list of maps", "",
       "constraints as expressions over the node's symbols (docs/dsl.md, \"Expressions\"), at "
       "every node: lower <= expression <= upper, or = equal"},
      {"bounds.expressions.expression", "string", "",
       "required: a scalar expression (invoc list symbols FILE lists the symbols)"},
      SchemaKey{"bounds.expressions.lower", "number", "", "lower bound of the expression"}.Number(-core::kInf, "-inf"),
      SchemaKey{"bounds.expressions.upper", "number", "", "upper bound of the expression"}.Number(core::kInf, "+inf"),
      {"bounds.expressions.equal", "number or list of numbers", "",
       "the value the expression keeps (an equality); a list for a vector expression (hand.pos)"},
      SchemaKey{"bounds.expressions.at", "number", "",
       "a point constraint (via-point) at this fraction of the duration, in [0, 1], at the nearest "
       "node"}.In(0.0, 1.0, kFraction),
      SchemaKey{"bounds.expressions.from", "number", "",
       "start of a window (fraction of the duration): the constraint holds at the nodes inside"}.Number(0.0).In(0.0, 1.0, kFraction),
      SchemaKey{"bounds.expressions.to", "number", "", "end of the window (fraction of the duration)"}.Number(1.0).In(0.0, 1.0, kFraction),
      {"bounds.expressions.name", "string", "bounds.expressions[i]", "name in messages"},
      {"initial_guess", "string", "",
       "a trajectory.csv or a result folder holding one: the initial guess, interpolated onto the "
       "grid (its times must cover [0, duration]); relative to the problem file's folder"},
      {"solver", "map", "{}", "options of the NLP solver"},
      {"solver.ipopt", "map", "{}",
       "Ipopt options, name: value; any option passes through to Ipopt (tol, "
       "obj_scaling_factor, mumps_pivot_order, ...)"},
      SchemaKey{"solver.max_iter", "integer", "3000", "iteration limit (Ipopt's max_iter), 0..1000000"}.In(0, 1000000, "must be in 0..1000000"),
      SchemaKey{"solver.max_cpu_time", "number", "1e6", "CPU-time limit in seconds (Ipopt's max_cpu_time)"}.In(0.0, core::kInf, "must be positive (s)", true),
      SchemaKey{"solver.max_wall_time", "number", "",
       "wall-clock limit of each solve in seconds (checked by invoc once per Ipopt iteration)"}.In(0.0, core::kInf, "must be positive (s)", true),
      SchemaKey{"solver.print_level", "integer", "", "Ipopt's own log level (0 silent ... 12)"}.Integer(0).In(0, 12, "must be in 0..12"),
      {"source", "map", "",
       "identify and transfer: where the recorded motion comes from; exactly one kind"},
      {"source.tracking", "map", "", "a recorded trajectory file"},
      {"source.tracking.file", "string", "",
       "required: trajectory file (tum-kitchen: the poses.csv, labels.csv next to it), relative "
       "to the problem file's folder"},
      SchemaKey{"source.tracking.format", "string", "",
       "file format: csv (trajectory.csv as invoc solve writes it) | tum-kitchen (mm, converted)"}.String("csv"),
      {"source.tracking.columns", "map", "",
       "csv: a column map for a generic CSV file (time, hand, elbow); absent: the trajectory.csv "
       "names (t, hand_x/y/z or x/y/z, elbow_x/y/z, q_<joint>)"},
      {"source.tracking.columns.time", "string", "",
       "name of the time column; absent: no time column (samples at `rate`)"},
      {"source.tracking.columns.hand", "list of 3 strings", "",
       "required in columns: names of the hand x, y, z columns"},
      {"source.tracking.columns.elbow", "list of 3 strings", "",
       "names of the elbow x, y, z columns; absent: no elbow"},
      SchemaKey{"source.tracking.length_unit", "string", "",
       "unit of the position columns of a column-mapped file: m | cm | mm (converted to m); "
       "tum-kitchen: default mm"}.String("m"),
      SchemaKey{"source.tracking.time_unit", "string", "",
       "unit of the time column of a column-mapped or tum-kitchen file: s | ms (converted to s)"}.String("s"),
      {"source.tracking.rate", "number", "",
       "csv: sampling rate (Hz) of a file without a time column, > 0 and <= 100000; "
       "tum-kitchen: the rate the reach is resampled to, 0..10000 (default 50; 0 keeps the "
       "frames)"},
      {"source.tracking.segment", "integer or string", "",
       "tum-kitchen: which reach of the poses file is the recording, an index from 0 or a "
       "segment name <first>-<last>; required when the file holds more than one"},
      {"source.tracking.joints", "map", "hand: HAR, elbow: UAR, shoulder: SBR, left_shoulder: SBL",
       "tum-kitchen: the joint names of the header (columns <NAME>X/Y/Z), docs/sources.md"},
      {"source.tracking.joints.hand", "string", "HAR", "tum-kitchen: the hand (wrist) joint"},
      {"source.tracking.joints.elbow", "string", "UAR", "tum-kitchen: the elbow joint; '' none"},
      {"source.tracking.joints.shoulder", "string", "SBR",
       "tum-kitchen: the shoulder point, origin of frame B"},
      {"source.tracking.joints.left_shoulder", "string", "SBL",
       "tum-kitchen: the other shoulder, for the heading; '' uses 0 or `heading`"},
      {"source.tracking.heading", "number or auto", "auto",
       "tum-kitchen: the subject's heading (deg about world z); auto: from the shoulders"},
      {"source.tracking.segmentation", "string", "auto",
       "tum-kitchen: auto | labels | speed (docs/sources.md)"},
      {"source.tracking.label", "string", "Reaching", "tum-kitchen: the label of a reach"},
      {"source.tracking.label_column", "string", "righthand",
       "tum-kitchen: the labels.csv column to read"},
      {"source.tracking.speed", "map", "low: 0.05, high: 0.20, smoothing: 5",
       "tum-kitchen: speed segmentation (m/s, frames)"},
      {"source.tracking.speed.low", "number", "0.05", "tum-kitchen: m/s, a reach runs above it"},
      {"source.tracking.speed.high", "number", "0.20",
       "tum-kitchen: m/s, a reach reaches it somewhere"},
      {"source.tracking.speed.smoothing", "integer", "5",
       "tum-kitchen: frames of the moving average of the hand speed, 0..100000"},
      {"source.tracking.min_duration", "number", "0.25",
       "tum-kitchen: s, shorter segments are dropped, 0..3600"},
      {"source.tracking.shoulder_origin", "string", "median",
       "tum-kitchen: median | mean | frame (the origin of frame B)"},
      {"source.tracking.rest_window", "number", "0.2",
       "tum-kitchen: s of rest frames before and after a reach for the smoothing fit, 0..3600"},
      {"source.robot", "map", "",
       "transfer: the robot task (identified weights, start and goal on the robot, or a human "
       "reach mapped into the robot's workspace)"},
      {"source.icub", "map", "",
       "transfer: as source.robot, with the iCub's defaults (human-to-iCub rotation "
       "diag(-1, -1, 1)); same keys"},
      {"source.robot.weights", "string or map", "",
       "an identify result.json whose `weights` replace the costs' weights, or a map term: weight"},
      {"source.robot.start_q", "list of numbers", "",
       "robot start posture (rad, active joints); default: the joint zero clamped into the "
       "ranges, for icub-arm (-30, 30, 0, 45) deg"},
      {"source.robot.start", "list of 3 numbers", "",
       "robot start hand position (m, robot base frame); the posture by inverse kinematics"},
      {"source.robot.goal", "list of 3 numbers", "",
       "robot goal hand position (m, robot base frame), given directly"},
      {"source.robot.human", "map", "", "a human reach mapped into the robot's workspace"},
      {"source.robot.human.file", "string", "",
       "trajectory CSV (hand_x,hand_y,hand_z or x,y,z; t): first and last hand positions"},
      {"source.robot.human.start", "list of 3 numbers", "",
       "human start hand position (m, human frame); overrides the file's first point"},
      {"source.robot.human.goal", "list of 3 numbers", "",
       "human goal hand position (m, human frame); overrides the file's last point"},
      {"source.robot.human.duration", "number", "",
       "duration of the human reach (s); default: from the file's t column"},
      {"source.robot.human.reach", "number", "",
       "human arm reach (m); default: the reach of the human model"},
      SchemaKey{"source.robot.human.model", "string", "",
       "human model whose reach gives the default scale"}.String("human-arm"),
      {"source.robot.scale", "number or auto", "auto",
       "s of p_robot = offset + s R p_human; auto: robot reach / human reach"},
      {"source.robot.offset", "list of 3 numbers or auto", "auto",
       "offset (m); auto: the mapped human start is the hand of the robot's start posture"},
      {"source.robot.rotation", "3x3 list of numbers", "identity",
       "R from the human frame to the robot base frame (rows); icub: diag(-1, -1, 1)"},
      {"source.robot.point", "string", "hand", "the robot's end-effector point"},
      {"source.robot.base_link", "string", "", "URDF robot (model: *.urdf): the chain's base link"},
      {"source.robot.tip_link", "string", "", "URDF robot: the chain's tip link (point hand)"},
      {"source.robot.elbow_link", "string", "",
       "URDF robot: the link whose origin is the point elbow (for the default scale)"},
      {"identify", "map", "", "identify: how the weights are found"},
      SchemaKey{"identify.method", "string", "", "kkt | nested | nested-gradient"}.String("kkt"),
      SchemaKey{"identify.distance", "string", "",
       "distance between recorded and computed hand paths: path (equal arc length) | time "
       "(equal normalised time)"}.String("path"),
      {"identify.lower_level_limits", "bool", "true with a bounds block",
       "whether the lower level keeps the file's bounds (the KKT NLP becomes an MPCC, "
       "docs/method.md); false: the limits are only checked in the identified motion"},
      SchemaKey{"identify.match_elbow", "bool", "",
       "also compare elbow positions (the recording needs elbow columns, the model an elbow point)"}.Bool(false),
      {"identify.nlopt_algorithm", "string", "",
       "nested methods: the NLopt algorithm (LN_COBYLA for nested, LD_SLSQP for "
       "nested-gradient when absent)"},
      SchemaKey{"identify.max_evaluations", "integer", "",
       "nested methods: the limit of outer objective evaluations, 1..1000000"}.Integer(300).In(1, 1000000, "must be in 1..1000000"),
      SchemaKey{"identify.max_time", "number", "",
       "nested methods: wall-clock limit of the whole outer loop in seconds (NLopt's maxtime)"}.In(0.0, core::kInf, "must be positive (s)", true),
      SchemaKey{"identify.initial_weights", "string or map", "",
       "the starting weights: costs (the weights given in costs, 1/n where absent), equal (1/n), "
       "or a map term: weight over the cost terms (unlisted terms start at 0); normalised to "
       "sum 1"}.String("costs"),
      SchemaKey{"identify.path_fit_degree", "integer", "",
       "distance path: degree of the Chebyshev fit of the recorded path against its arc length, "
       ">= 3"}.Integer(12).In(3, 40, "must be in 3..40"),
      SchemaKey{"identify.smoothing", "integer", "",
       "degree of the polynomial least-squares fit in time that replaces the recorded hand and "
       "elbow positions before they are compared and before start and goal are taken from "
       "them; 0 (none) or 5..30"}.Integer(10),
      SchemaKey{"identify.smoothing_rest_ends", "bool", "",
       "constrain the smoothing fit to zero velocity and acceleration at both ends (the lower "
       "level's own boundary conditions)"}.Bool(true),
      SchemaKey{"identify.single_terms", "bool", "",
       "solve each candidate term alone for the single-term RMSDs (single_terms.svg); false "
       "skips those forward solves"}.Bool(true),
      {"identify.noise", "map", "",
       "tracker noise for the weights' confidence region (weight_uncertainty in result.json); "
       "absent: estimated from the smoothing residual (or the identification's residual)"},
      SchemaKey{"identify.noise.hand_mm", "number", "",
       "standard deviation of each hand coordinate (mm), > 0"}.In(0.0, 1000.0, "must be > 0 and <= 1000 (mm)", true),
      SchemaKey{"identify.noise.elbow_mm", "number", "",
       "standard deviation of each elbow coordinate (mm), > 0; needed with match_elbow"}.In(0.0, 1000.0, "must be > 0 and <= 1000 (mm)", true),
      {"identify.prior", "map", "",
       "a prior on the weights for a MAP estimate (docs/method.md, \"MAP estimate\"); one of "
       "gaussian or dirichlet; needs identify.noise; absent: maximum likelihood"},
      {"identify.prior.gaussian", "map", "", "Gaussian prior N(mean, sd² I) on the weights"},
      {"identify.prior.gaussian.mean", "list of numbers", "",
       "the prior's mean, one weight per cost term, on the simplex (>= 0, sum 1)"},
      SchemaKey{"identify.prior.gaussian.sd", "number", "", "the prior's standard deviation per weight, > 0"}.In(0.0, 1e12, "must be > 0 and <= 1e12", true),
      {"identify.prior.dirichlet", "map", "", "Dirichlet prior Dir(alpha) on the weights"},
      {"identify.prior.dirichlet.alpha", "list of numbers", "",
       "concentration per cost term, each >= 1"},
      SchemaKey{"identify.trim", "off, speed or map", "",
       "drop the samples before the motion's onset and after its offset, found from the hand "
       "speed (docs/method.md, \"Onset and offset\"); speed: with the defaults below"}.Bool(false, "off"),
      {"identify.trim.rule", "string", "speed", "speed (the only rule)"},
      SchemaKey{"identify.trim.fraction", "number", "", "threshold as a fraction of the peak speed, in (0, 1)"}.Number(0.05),
      SchemaKey{"identify.trim.floor_m_s", "number", "", "least threshold (m/s), 0..10"}.Number(0.05),
      SchemaKey{"identify.trim.min_duration_s", "number", "",
       "the speed stays above the threshold this long (s) from the crossing, 0..60"}.Number(0.05),
      SchemaKey{"identify.trim.smoothing_s", "number", "",
       "width of the least-squares slope window of the speed (s), 0..10 (0: +-1 sample)"}.Number(0.1),
      SchemaKey{"identify.trim.back_to_minimum", "bool", "",
       "walk back from the crossing to the speed's last minimum (where the motion leaves rest)"}.Bool(true),
      {"identify.free_ends", "off or map", "off",
       "start and goal postures chosen by the upper level within a tolerance of those stated "
       "(docs/method.md, \"Free end postures\"); kkt only"},
      SchemaKey{"identify.free_ends.tolerance", "number", "",
       "the largest offset of each joint's start and goal angle (rad), > 0 and <= 0.5"}.In(0.0, 0.5, "must be > 0 and <= 0.5 (rad)", true),
      {"transfer", "map", "{}", "transfer: duration, controller and margins"},
      SchemaKey{"transfer.rate", "number", "", "controller rate (Hz) of the sampled reference, > 0 and <= 10000; (max_duration + settle) x "
       "rate controller samples, checked against --max-memory and --max-work"}.Number(100),
      SchemaKey{"transfer.kp", "number", "", "P gain (1/s) of the simulated joint controller, > 0"}.Number(20),
      SchemaKey{"transfer.duration", "string", "",
       "free: T a variable of the one solve, in [discretization.duration's min, max] or [0.1 s, "
       "max_duration], costed by time_weight; fixed: T = discretization.duration or the human's"}.String("free"),
      SchemaKey{"transfer.time_weight", "number", "",
       "weight w_T of the cost of time w_T T / T0 added to the file's terms with a free T, >= 0"}.Number(5).In(0.0, 1e6, "must be in [0, 1e6]"),
      {"transfer.duration_factor", "number", "",
       "no longer used (the duration search gave way to one solve, issue 20): an error"},
      SchemaKey{"transfer.max_duration", "number", "", "longest duration allowed (s), > 0 and <= 3600"}.Number(30),
      SchemaKey{"transfer.velocity_margin", "number", "",
       "the OCP's velocity bounds are the limits x (1 - margin), in [0, 1): room for the sampled "
       "output between the nodes"}.Number(0.005).In(0.0, 1.0, "must be in [0, 1)", false, true),
      SchemaKey{"transfer.joint_margin", "number", "",
       "deg: the OCP's joint ranges are the model's shrunk by this at both ends, >= 0"}.Number(0.1).In(0.0, core::kInf, "must be >= 0 (deg)"),
      SchemaKey{"transfer.settle", "number", "", "s simulated after the reference has stopped, 0..3600"}.Number(1),
  };
  return schema;
}

const SchemaKey& SchemaEntry(const std::string& path) {
  static const std::map<std::string, const SchemaKey*> index = [] {
    std::map<std::string, const SchemaKey*> m;
    for (const SchemaKey& k : ProblemSchema()) m.emplace(k.path, &k);
    return m;
  }();
  const auto it = index.find(path);
  if (it == index.end()) throw std::logic_error("dsl/problem_schema.cc: no key " + path);
  return *it->second;
}

double DefaultNumber(const std::string& path) {
  const SchemaKey& k = SchemaEntry(path);
  if (k.value.kind == SchemaValue::Kind::kInteger) return k.value.number;
  return Typed(path, SchemaValue::Kind::kNumber, "number").value.number;
}
int DefaultInteger(const std::string& path) {
  return static_cast<int>(Typed(path, SchemaValue::Kind::kInteger, "integer").value.number);
}
bool DefaultBool(const std::string& path) {
  return Typed(path, SchemaValue::Kind::kBool, "bool").value.boolean;
}
const std::string& DefaultString(const std::string& path) {
  return Typed(path, SchemaValue::Kind::kString, "string").value.text;
}
const SchemaRange& RangeOf(const std::string& path) {
  const SchemaKey& k = SchemaEntry(path);
  if (!k.range) throw std::logic_error("dsl/problem_schema.cc: " + path + " has no range");
  return *k.range;
}

std::vector<std::string> SectionKeys(const std::string& path) {
  std::vector<std::string> keys;
  const std::string prefix = path.empty() ? "" : path + ".";
  for (const SchemaKey& k : ProblemSchema()) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    if (!rest.empty() && rest.find('.') == std::string::npos) keys.push_back(rest);
  }
  return keys;
}

const std::vector<std::string>& IdentifyMethods() {
  static const std::vector<std::string> v = {"kkt", "nested", "nested-gradient"};
  return v;
}
const std::vector<std::string>& DistanceMetrics() {
  static const std::vector<std::string> v = {"path", "time"};
  return v;
}
const std::vector<std::string>& SourceKinds() {
  static const std::vector<std::string> v = {"tracking", "robot", "icub"};
  return v;
}
const std::vector<std::string>& LengthUnits() {
  static const std::vector<std::string> v = {"m", "cm", "mm"};
  return v;
}
const std::vector<std::string>& TimeUnits() {
  static const std::vector<std::string> v = {"s", "ms"};
  return v;
}
const std::vector<std::string>& TrackingFormats() {
  static const std::vector<std::string> v = {"csv", "tum-kitchen"};
  return v;
}

}  // namespace invoc::dsl
