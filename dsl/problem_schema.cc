#include "dsl/problem_schema.h"

namespace invoc::dsl {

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
      {"discretization.intervals", "integer", "50", "number of intervals N (nodes 0..N), 1..10000: the NLP grows as N x the model's state"},
      {"discretization.scheme", "string", "trapezoidal",
       "integration scheme: trapezoidal | euler | hermite-simpson"},
      {"discretization.duration", "number or map", "",
       "duration T of the motion (s), > 0 and <= 3600; required for solve, an identify source may "
       "supply it; a map {free: true, min, max, initial} makes T a decision variable"},
      {"discretization.duration.free", "bool", "true",
       "T a decision variable in [min, max] (false: T fixed at initial)"},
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
      {"task.start.point", "string", "hand", "named point of the model that `position` places"},
      {"task.start.position", "list of 3 numbers", "",
       "position of `point` (m, model base frame)"},
      {"costs", "map or list", "",
       "required: cost terms, name: options (a map), or a list of names (default options); a "
       "user-defined term is NAME: {expression: TEXT[, weight, reference, at]} (at: evaluated at "
       "that fraction of the duration instead of integrated)"},
      {"regularization", "number", "1e-4",
       "epsilon of the fixed regularisation of the modes no term sees (|jerk|^2, and with "
       "muscles |F|^2 and |dF/dt|^2), relative to each quantity's value on the reference motion; "
       ">= 0"},
      {"bounds", "map", "{}",
       "limits of the motion: which of the model's declared limits become constraints, and "
       "further ones; identify: the lower level keeps limits only if the file has this block "
       "(an MPCC, docs/method.md)"},
      {"bounds.joints", "bool", "true", "joint ranges as bounds on q"},
      {"bounds.velocities", "bool", "true", "joint velocity limits as bounds on dq/dt"},
      {"bounds.velocity_limits", "list of numbers", "",
       "|dq/dt| limits (rad/s), one per active joint (.inf: none), replacing the model's"},
      {"bounds.accelerations", "list of numbers", "",
       "|d2q/dt2| limits (rad/s^2), one per active joint (.inf: none), as bounds"},
      {"bounds.torques", "bool or list of numbers", "false",
       "joint torque limits |tau| (N m) as path constraints, tau = ID(q, dq, d2q): true for the "
       "model's torque limits, or one limit per active joint (.inf: none)"},
      {"bounds.planes", "list of maps", "",
       "half-spaces a point must stay in at every node: normal . p >= offset"},
      {"bounds.planes.point", "string", "hand", "the model's named point"},
      {"bounds.planes.normal", "list of 3 numbers", "",
       "required: the plane's normal (model base frame; normalised)"},
      {"bounds.planes.offset", "number", "",
       "required: offset (m): the point stays where normal . p >= offset"},
      {"bounds.expressions", "list of maps", "",
       "constraints as expressions over the node's symbols (docs/dsl.md, \"Expressions\"), at "
       "every node: lower <= expression <= upper, or = equal"},
      {"bounds.expressions.expression", "string", "",
       "required: a scalar expression (invoc list symbols FILE lists the symbols)"},
      {"bounds.expressions.lower", "number", "-inf", "lower bound of the expression"},
      {"bounds.expressions.upper", "number", "+inf", "upper bound of the expression"},
      {"bounds.expressions.equal", "number or list of numbers", "",
       "the value the expression keeps (an equality); a list for a vector expression (hand.pos)"},
      {"bounds.expressions.at", "number", "",
       "a point constraint (via-point) at this fraction of the duration, in [0, 1], at the nearest "
       "node"},
      {"bounds.expressions.from", "number", "0",
       "start of a window (fraction of the duration): the constraint holds at the nodes inside"},
      {"bounds.expressions.to", "number", "1", "end of the window (fraction of the duration)"},
      {"bounds.expressions.name", "string", "bounds.expressions[i]", "name in messages"},
      {"initial_guess", "string", "",
       "a trajectory.csv or a result folder holding one: the initial guess, interpolated onto the "
       "grid (its times must cover [0, duration]); relative to the problem file's folder"},
      {"solver", "map", "{}", "options of the NLP solver"},
      {"solver.ipopt", "map", "{}",
       "Ipopt options, name: value; any option passes through to Ipopt (tol, "
       "obj_scaling_factor, mumps_pivot_order, ...)"},
      {"solver.max_iter", "integer", "3000", "iteration limit (Ipopt's max_iter), 0..1000000"},
      {"solver.max_cpu_time", "number", "1e6", "CPU-time limit in seconds (Ipopt's max_cpu_time)"},
      {"solver.max_wall_time", "number", "",
       "wall-clock limit of each solve in seconds (checked by invoc once per Ipopt iteration)"},
      {"solver.print_level", "integer", "0", "Ipopt's own log level (0 silent ... 12)"},
      {"source", "map", "",
       "identify and transfer: where the recorded motion comes from; exactly one kind"},
      {"source.tracking", "map", "", "a recorded trajectory file"},
      {"source.tracking.file", "string", "",
       "required: trajectory file (tum-kitchen: the poses.csv, labels.csv next to it), relative "
       "to the problem file's folder"},
      {"source.tracking.format", "string", "csv",
       "file format: csv (trajectory.csv as invoc solve writes it) | tum-kitchen (mm, converted)"},
      {"source.tracking.columns", "map", "",
       "csv: a column map for a generic CSV file (time, hand, elbow); absent: the trajectory.csv "
       "names (t, hand_x/y/z or x/y/z, elbow_x/y/z, q_<joint>)"},
      {"source.tracking.columns.time", "string", "",
       "name of the time column; absent: no time column (samples at `rate`)"},
      {"source.tracking.columns.hand", "list of 3 strings", "",
       "required in columns: names of the hand x, y, z columns"},
      {"source.tracking.columns.elbow", "list of 3 strings", "",
       "names of the elbow x, y, z columns; absent: no elbow"},
      {"source.tracking.length_unit", "string", "m",
       "unit of the position columns of a column-mapped file: m | cm | mm (converted to m); "
       "tum-kitchen: default mm"},
      {"source.tracking.time_unit", "string", "s",
       "unit of the time column of a column-mapped or tum-kitchen file: s | ms (converted to s)"},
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
      {"source.robot.human.model", "string", "human-arm",
       "human model whose reach gives the default scale"},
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
      {"identify.method", "string", "kkt", "kkt | nested | nested-gradient"},
      {"identify.distance", "string", "path",
       "distance between recorded and computed hand paths: path (equal arc length) | time "
       "(equal normalised time)"},
      {"identify.lower_level_limits", "bool", "true with a bounds block",
       "whether the lower level keeps the file's bounds (the KKT NLP becomes an MPCC, "
       "docs/method.md); false: the limits are only checked in the identified motion"},
      {"identify.match_elbow", "bool", "false",
       "also compare elbow positions (the recording needs elbow columns, the model an elbow point)"},
      {"identify.nlopt_algorithm", "string", "",
       "nested methods: the NLopt algorithm (LN_COBYLA for nested, LD_SLSQP for "
       "nested-gradient when absent)"},
      {"identify.max_evaluations", "integer", "300",
       "nested methods: the limit of outer objective evaluations, 1..1000000"},
      {"identify.max_time", "number", "",
       "nested methods: wall-clock limit of the whole outer loop in seconds (NLopt's maxtime)"},
      {"identify.initial_weights", "string or map", "costs",
       "the starting weights: costs (the weights given in costs, 1/n where absent), equal (1/n), "
       "or a map term: weight over the cost terms (unlisted terms start at 0); normalised to "
       "sum 1"},
      {"identify.path_fit_degree", "integer", "12",
       "distance path: degree of the Chebyshev fit of the recorded path against its arc length, "
       ">= 3"},
      {"identify.smoothing", "integer", "10",
       "degree of the polynomial least-squares fit in time that replaces the recorded hand and "
       "elbow positions before they are compared and before start and goal are taken from "
       "them; 0 (none) or 5..30"},
      {"identify.smoothing_rest_ends", "bool", "true",
       "constrain the smoothing fit to zero velocity and acceleration at both ends (the lower "
       "level's own boundary conditions)"},
      {"identify.single_terms", "bool", "true",
       "solve each candidate term alone for the single-term RMSDs (single_terms.svg); false "
       "skips those forward solves"},
      {"identify.noise", "map", "",
       "tracker noise for the weights' confidence region (weight_uncertainty in result.json); "
       "absent: estimated from the smoothing residual (or the identification's residual)"},
      {"identify.noise.hand_mm", "number", "",
       "standard deviation of each hand coordinate (mm), > 0"},
      {"identify.noise.elbow_mm", "number", "",
       "standard deviation of each elbow coordinate (mm), > 0; needed with match_elbow"},
      {"identify.prior", "map", "",
       "a prior on the weights for a MAP estimate (docs/method.md, \"MAP estimate\"); one of "
       "gaussian or dirichlet; needs identify.noise; absent: maximum likelihood"},
      {"identify.prior.gaussian", "map", "", "Gaussian prior N(mean, sd² I) on the weights"},
      {"identify.prior.gaussian.mean", "list of numbers", "",
       "the prior's mean, one weight per cost term, on the simplex (>= 0, sum 1)"},
      {"identify.prior.gaussian.sd", "number", "", "the prior's standard deviation per weight, > 0"},
      {"identify.prior.dirichlet", "map", "", "Dirichlet prior Dir(alpha) on the weights"},
      {"identify.prior.dirichlet.alpha", "list of numbers", "",
       "concentration per cost term, each >= 1"},
      {"identify.trim", "off, speed or map", "off",
       "drop the samples before the motion's onset and after its offset, found from the hand "
       "speed (docs/method.md, \"Onset and offset\"); speed: with the defaults below"},
      {"identify.trim.rule", "string", "speed", "speed (the only rule)"},
      {"identify.trim.fraction", "number", "0.05", "threshold as a fraction of the peak speed, in (0, 1)"},
      {"identify.trim.floor_m_s", "number", "0.05", "least threshold (m/s), 0..10"},
      {"identify.trim.min_duration_s", "number", "0.05",
       "the speed stays above the threshold this long (s) from the crossing, 0..60"},
      {"identify.trim.smoothing_s", "number", "0.1",
       "width of the least-squares slope window of the speed (s), 0..10 (0: +-1 sample)"},
      {"identify.trim.back_to_minimum", "bool", "true",
       "walk back from the crossing to the speed's last minimum (where the motion leaves rest)"},
      {"identify.free_ends", "off or map", "off",
       "start and goal postures chosen by the upper level within a tolerance of those stated "
       "(docs/method.md, \"Free end postures\"); kkt only"},
      {"identify.free_ends.tolerance", "number", "",
       "the largest offset of each joint's start and goal angle (rad), > 0 and <= 0.5"},
      {"transfer", "map", "{}", "transfer: duration, controller and margins"},
      {"transfer.rate", "number", "100", "controller rate (Hz) of the sampled reference, > 0 and <= 10000; (max_duration + settle) x "
       "rate controller samples, checked against --max-memory and --max-work"},
      {"transfer.kp", "number", "20", "P gain (1/s) of the simulated joint controller, > 0"},
      {"transfer.duration", "string", "free",
       "free: T a variable of the one solve, in [discretization.duration's min, max] or [0.1 s, "
       "max_duration], costed by time_weight; fixed: T = discretization.duration or the human's"},
      {"transfer.time_weight", "number", "5",
       "weight w_T of the cost of time w_T T / T0 added to the file's terms with a free T, >= 0"},
      {"transfer.duration_factor", "number", "",
       "no longer used (the duration search gave way to one solve, issue 20): an error"},
      {"transfer.max_duration", "number", "30", "longest duration allowed (s), > 0 and <= 3600"},
      {"transfer.velocity_margin", "number", "0.005",
       "the OCP's velocity bounds are the limits x (1 - margin), in [0, 1): room for the sampled "
       "output between the nodes"},
      {"transfer.joint_margin", "number", "0.1",
       "deg: the OCP's joint ranges are the model's shrunk by this at both ends, >= 0"},
      {"transfer.settle", "number", "1", "s simulated after the reference has stopped, 0..3600"},
  };
  return schema;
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
