#include "dsl/problem_schema.h"

namespace invoc::dsl {

const std::vector<SchemaKey>& ProblemSchema() {
  static const std::vector<SchemaKey> schema = {
      {"description", "string", "", "free text describing the problem (ignored by the solvers)"},
      {"model", "string", "",
       "required: a model name from models/data (human-arm, planar-2link, icub-arm) or a path to "
       "a model file, relative to the problem file's folder"},
      {"parameters", "map", "{}",
       "overrides of the model file's parameters, name: number (SI units, as in the model file)"},
      {"discretization", "map", "{}", "time grid of the transcription"},
      {"discretization.intervals", "integer", "50", "number of intervals N (nodes 0..N), >= 1"},
      {"discretization.scheme", "string", "trapezoidal",
       "integration scheme: trapezoidal | euler | hermite-simpson"},
      {"discretization.duration", "number", "",
       "duration T of the motion (s), > 0; required for solve, an identify source may supply it"},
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
       "required: cost terms, name: options (a map), or a list of names (default options)"},
      {"regularization", "number", "1e-4",
       "epsilon of the fixed regularisation of the modes no term sees (|jerk|^2, and with "
       "muscles |F|^2 and |dF/dt|^2), relative to each quantity's value on the reference motion; "
       ">= 0"},
      {"bounds", "map", "{}", "which of the model's declared limits become bounds"},
      {"bounds.joints", "bool", "true", "joint ranges as bounds on q"},
      {"bounds.velocities", "bool", "true", "joint velocity limits as bounds on dq/dt"},
      {"solver", "map", "{}", "options of the NLP solver"},
      {"solver.ipopt", "map", "{}",
       "Ipopt options, name: value; any option passes through to Ipopt (tol, "
       "obj_scaling_factor, mumps_pivot_order, ...)"},
      {"solver.max_iter", "integer", "3000", "iteration limit (Ipopt's max_iter)"},
      {"solver.max_cpu_time", "number", "1e6", "CPU-time limit in seconds (Ipopt's max_cpu_time)"},
      {"solver.print_level", "integer", "0", "Ipopt's own log level (0 silent ... 12)"},
      {"source", "map", "",
       "identify and transfer: where the recorded motion comes from; exactly one kind"},
      {"source.tracking", "map", "", "a recorded trajectory file"},
      {"source.tracking.file", "string", "",
       "required: trajectory file, relative to the problem file's folder"},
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
       "unit of the position columns of a column-mapped file: m | cm | mm (converted to m)"},
      {"source.tracking.time_unit", "string", "s",
       "unit of the time column of a column-mapped file: s | ms (converted to s)"},
      {"source.tracking.rate", "number", "",
       "sampling rate (Hz) of a file without a time column, > 0"},
      {"identify", "map", "", "identify: how the weights are found"},
      {"identify.method", "string", "kkt", "kkt | nested | nested-gradient"},
      {"identify.distance", "string", "path",
       "distance between recorded and computed hand paths: path (equal arc length) | time "
       "(equal normalised time)"},
      {"identify.match_elbow", "bool", "false",
       "also compare elbow positions (the recording needs elbow columns, the model an elbow point)"},
      {"identify.nlopt_algorithm", "string", "",
       "nested methods: the NLopt algorithm (LN_COBYLA for nested, LD_SLSQP for "
       "nested-gradient when absent)"},
      {"identify.max_evaluations", "integer", "300",
       "nested methods: the limit of outer objective evaluations, >= 1"},
      {"identify.initial_weights", "string or map", "costs",
       "the starting weights: costs (the weights given in costs, 1/n where absent), equal (1/n), "
       "or a map term: weight over the cost terms (unlisted terms start at 0); normalised to "
       "sum 1"},
      {"identify.path_fit_degree", "integer", "12",
       "distance path: degree of the Chebyshev fit of the recorded path against its arc length, "
       ">= 3"},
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
  static const std::vector<std::string> v = {"tracking"};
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
