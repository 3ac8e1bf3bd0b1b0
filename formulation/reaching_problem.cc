#include "formulation/reaching_problem.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/key_error.h"
#include "formulation/motion_resample.h"
#include "formulation/reaching_ik.h"
#include "models/dynamics.h"
#include "models/kinematics.h"

namespace invoc::formulation {
namespace {

// Minimum-jerk time profile σ(s) = 10s³ − 15s⁴ + 6s⁵ and its first three s-derivatives.
void MinimumJerkProfile(double s, double d[4]) {
  d[0] = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  d[1] = 30.0 * s * s * (1.0 - 2.0 * s + s * s);
  d[2] = 60.0 * s * (1.0 - 3.0 * s + 2.0 * s * s);
  d[3] = 60.0 * (1.0 - 6.0 * s + 6.0 * s * s);
}

core::ExprVector Minus(const core::ExprVector& a, const core::ExprVector& b) {
  core::ExprVector out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(a[i] - b[i]);
  return out;
}

// Position (m) of `point` at joint angles q, by evaluating the symbolic kinematics once at
// constants: for one posture this is far cheaper than compiling a function.
std::vector<double> PointAt(const models::ArmModel& model, const std::string& point,
                            const std::vector<double>& q) {
  const core::ExprVector p = models::PointPosition(model, point, core::ExprVector(q.begin(), q.end()));
  std::vector<double> out;
  for (const core::Expr& e : p) out.push_back(core::Evaluate(e, {}, {}));
  return out;
}

double Distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d2);
}

}  // namespace

const core::Expr& NodeTime() {
  static const core::Expr t = core::Expr::Symbol("t");
  return t;
}

std::vector<int> ExpressionLimitNodes(const ExpressionLimit& limit, int intervals) {
  std::vector<int> nodes;
  if (limit.at >= 0.0) {
    // A point constraint: the node nearest to at·T (docs/dsl.md, "Via-points and windows").
    nodes.push_back(static_cast<int>(std::lround(std::clamp(limit.at, 0.0, 1.0) * intervals)));
    return nodes;
  }
  const double lo = limit.from * intervals - 1e-9, hi = limit.to * intervals + 1e-9;
  for (int k = 0; k <= intervals; ++k)
    if (k >= lo && k <= hi) nodes.push_back(k);
  if (nodes.empty())
    throw std::invalid_argument(limit.name + ": the window [" + std::to_string(limit.from) +
                                ", " + std::to_string(limit.to) + "] of the duration holds no "
                                "node of the " + std::to_string(intervals) +
                                " intervals; widen it or raise discretization.intervals");
  return nodes;
}

double MotionLimits::VelocityLimit(const models::ArmModel& model, int i) const {
  if (!velocity.empty()) return velocity.at(i);
  return model.joints[model.ActiveJoints().at(i)].velocity_limit;
}

double MotionLimits::TorqueLimit(const models::ArmModel& model, int i) const {
  if (!torque.empty()) return torque.at(i);
  return model.joints[model.ActiveJoints().at(i)].torque_limit;
}

ReachingProblem::ReachingProblem(const ReachingSpec& spec, const costs::CostRegistry& registry)
    : spec_(spec) {
  if (spec_.terms.empty()) throw std::invalid_argument("no cost terms given");
  arm_ = std::make_unique<models::ArmFunctions>(spec_.model);
  symbols_ = std::make_unique<costs::ArmSymbols>(spec_.model);
  ResolveEndpoints();
  BuildReferenceMotion();

  costs::ArmSymbols& arm = *symbols_;
  const int n = arm.dof(), m = arm.num_muscles();
  core::OcpSpec ocp;
  ocp.state = arm.State();
  ocp.control = arm.Control();
  ocp.state_names = arm.StateNames();
  ocp.control_names = arm.ControlNames();
  // ṡ = (q̇, q̈, q⃛[, Ḟ]): a chain of integrators.
  ocp.dynamics = arm.qd();
  ocp.dynamics.insert(ocp.dynamics.end(), arm.qdd().begin(), arm.qdd().end());
  ocp.dynamics.insert(ocp.dynamics.end(), arm.qddd().begin(), arm.qddd().end());
  ocp.dynamics.insert(ocp.dynamics.end(), arm.force_rates().begin(), arm.force_rates().end());

  for (const TermChoice& t : spec_.terms) {
    if (t.integrand) {
      ocp.term_names.push_back(t.name);
      ocp.terms.push_back(t.integrand(arm));
      ocp.weights.push_back(t.weight);
      continue;
    }
    const costs::CostTermInfo* info = registry.Find(t.name);
    if (!info) {
      std::string known;
      for (const auto& name : registry.Names()) known += (known.empty() ? "" : ", ") + name;
      throw core::KeyError("costs." + t.name,
                           "unknown cost term '" + t.name + "'; known terms: " + known);
    }
    ocp.term_names.push_back(t.name);
    try {  // a term's options that do not fit the model are that term's error
      ocp.terms.push_back(info->integrand(arm, t.options));
    } catch (const core::KeyError&) {
      throw;
    } catch (const std::invalid_argument& e) {
      throw core::KeyError("costs." + t.name, e.what());
    }
    ocp.weights.push_back(t.weight);
  }

  // A term in T itself (the hyperbolic cost of time): T the free duration's variable, else the
  // fixed duration's value.
  if (spec_.free_duration)
    ocp.final_time = arm.final_time();
  else
    ocp.terms = core::Substitute(ocp.terms, {arm.final_time()}, {core::Expr(spec_.duration)});
  if (m > 0) ocp.path = Minus(arm.MuscleTorque(), arm.Torque());
  // Point terms: the node nearest to at·T, as for a via-point (ExpressionLimitNodes).
  std::vector<int> term_nodes;
  for (const TermChoice& t : spec_.terms) {
    ExpressionLimit when;
    when.name = t.name;
    when.at = t.at;
    term_nodes.push_back(t.at >= 0.0 ? ExpressionLimitNodes(when, spec_.intervals).front() : -1);
  }
  ocp.term_nodes = term_nodes;

  // Start and goal as parameters, so that they can change without recompiling.
  const core::ExprVector q_start = core::Expr::Symbols("q_start", n);
  ocp.parameters = q_start;
  ocp.parameter_values = start_q_;
  ocp.start = Minus(arm.q(), q_start);
  for (int i = 0; i < n; ++i) ocp.start.push_back(arm.qd()[i]);
  for (int i = 0; i < n; ++i) ocp.start.push_back(arm.qdd()[i]);
  if (spec_.goal.is_position()) {
    const core::ExprVector p_goal = core::Expr::Symbols("p_goal", 3);
    ocp.parameters.insert(ocp.parameters.end(), p_goal.begin(), p_goal.end());
    ocp.parameter_values.insert(ocp.parameter_values.end(), spec_.goal.position.begin(),
                                spec_.goal.position.end());
    ocp.goal = Minus(arm.Point(spec_.goal.point).position, p_goal);
  } else {
    const core::ExprVector q_goal = core::Expr::Symbols("q_goal", n);
    ocp.parameters.insert(ocp.parameters.end(), q_goal.begin(), q_goal.end());
    ocp.parameter_values.insert(ocp.parameter_values.end(), goal_q_.begin(), goal_q_.end());
    ocp.goal = Minus(arm.q(), q_goal);
  }
  for (int i = 0; i < n; ++i) ocp.goal.push_back(arm.qd()[i]);
  for (int i = 0; i < n; ++i) ocp.goal.push_back(arm.qdd()[i]);

  // Normalisation: integrals of each term over the reference motion (trapezoidal rule on the
  // reference nodes), unless the file fixes a reference value.
  const core::ExprVector z = [&] {
    core::ExprVector v = ocp.state;
    v.insert(v.end(), ocp.control.begin(), ocp.control.end());
    return v;
  }();
  core::ExprVector reg_parts{costs::SquaredNorm(arm.qddd())};
  if (m > 0) {
    reg_parts.push_back(costs::SquaredNorm(arm.forces()));
    reg_parts.push_back(costs::SquaredNorm(arm.force_rates()));
  }
  // Over the reference motion T is the initial duration (the references stay constants).
  core::ExprVector measured =
      core::Substitute(ocp.terms, {arm.final_time()}, {core::Expr(spec_.duration)});
  measured.insert(measured.end(), reg_parts.begin(), reg_parts.end());
  const core::Function measure("reference_terms", {z, ocp.parameters, {NodeTime()}}, {measured});
  std::vector<double> integrals(measured.size(), 0.0);
  const int nodes = spec_.intervals;
  const double h = spec_.duration / nodes;
  for (int k = 0; k <= nodes; ++k) {
    const double beta = (k == 0 || k == nodes) ? h / 2 : h;
    const auto values = measure({reference_nodes_[k], ocp.parameter_values, {k * h}})[0];
    for (std::size_t i = 0; i < values.size(); ++i) {
      // A point term's reference is its value at its node, not an integral.
      const int node = i < term_nodes.size() ? term_nodes[i] : -1;
      if (node < 0) integrals[i] += beta * values[i];
      else if (node == k) integrals[i] = values[i];
    }
  }
  references_.clear();
  for (std::size_t i = 0; i < spec_.terms.size(); ++i) {
    double ref = spec_.terms[i].reference ? *spec_.terms[i].reference : integrals[i];
    if (!(ref > 0.0) || !std::isfinite(ref)) {
      if (spec_.terms[i].reference)
        throw core::KeyError("costs." + spec_.terms[i].name,
                             "cost term " + spec_.terms[i].name + ": reference must be positive");
      // The term vanishes on the reference motion (a planar jerk of a vertical reach, say):
      // fall back to the unnormalised term rather than dividing by zero.
      ref = 1.0;
    }
    references_.push_back(ref);
    ocp.term_scales.push_back(1.0 / ref);
  }
  core::Expr reg(0.0);
  for (std::size_t j = 0; j < reg_parts.size(); ++j) {
    const double ref = integrals[spec_.terms.size() + j];
    reg += spec_.regularization / (ref > 0.0 && std::isfinite(ref) ? ref : 1.0) * reg_parts[j];
  }
  ocp.regularization = reg;

  // Bounds from the model's declared limits.
  const int nz = static_cast<int>(z.size());
  ocp.lower.assign(nz, -core::kInf);
  ocp.upper.assign(nz, core::kInf);
  const std::vector<int> active = spec_.model.ActiveJoints();
  const MotionLimits& limits = spec_.limits;
  const auto check_size = [&](const std::vector<double>& v, const char* what) {
    if (!v.empty() && static_cast<int>(v.size()) != n)
      throw std::invalid_argument(std::string("bounds.") + what + ": expected " +
                                  std::to_string(n) + " values (one per active joint), got " +
                                  std::to_string(v.size()));
    for (double x : v)
      if (!(x > 0.0))
        throw std::invalid_argument(std::string("bounds.") + what + ": limits must be > 0");
  };
  check_size(limits.velocity, "velocity_limits");
  check_size(limits.acceleration, "acceleration_limits");
  check_size(limits.torque, "torque_limits");
  for (int i = 0; i < n; ++i) {
    const models::Joint& j = spec_.model.joints[active[i]];
    if (spec_.joint_bounds && std::isfinite(j.lower)) ocp.lower[i] = j.lower;
    if (spec_.joint_bounds && std::isfinite(j.upper)) ocp.upper[i] = j.upper;
    const double v = limits.VelocityLimit(spec_.model, i);
    if (spec_.velocity_bounds && std::isfinite(v)) {
      ocp.lower[n + i] = -v;
      ocp.upper[n + i] = v;
    }
    if (!limits.acceleration.empty() && std::isfinite(limits.acceleration[i])) {
      ocp.lower[2 * n + i] = -limits.acceleration[i];
      ocp.upper[2 * n + i] = limits.acceleration[i];
    }
  }
  // Path inequalities, each one-sided (core/transcription.h): −τ_max ≤ τᵢ and τᵢ ≤ τ_max with
  // τ = ID(q, q̇, q̈); normal · p(q) ≥ offset for a plane.
  const auto names = spec_.model.ActiveJointNames();
  auto add_inequality = [&](const core::Expr& e, double lower, double upper, std::string name) {
    ocp.path_inequality.push_back(e);
    ocp.path_inequality_lower.push_back(lower);
    ocp.path_inequality_upper.push_back(upper);
    ocp.path_inequality_names.push_back(std::move(name));
  };
  if (limits.torques) {
    for (int i = 0; i < n; ++i) {
      const double tmax = limits.TorqueLimit(spec_.model, i);
      if (!std::isfinite(tmax)) continue;
      add_inequality(arm.Torque()[i], -tmax, core::kInf, "torque " + names[i] + " >= -limit");
      add_inequality(arm.Torque()[i], -core::kInf, tmax, "torque " + names[i] + " <= limit");
    }
  }
  for (const PlaneLimit& plane : limits.planes) {
    if (spec_.model.PointIndex(plane.point) < 0)
      throw std::invalid_argument("bounds.planes: model " + spec_.model.name +
                                  " has no point '" + plane.point + "'");
    const core::ExprVector& p = arm.Point(plane.point).position;
    core::Expr side(0.0);
    for (int a = 0; a < 3; ++a) side += plane.normal[a] * p[a];
    add_inequality(side, plane.offset, core::kInf, "plane " + plane.point);
  }
  for (const ExpressionLimit& c : limits.expressions) {
    const core::Expr g = c.expression(arm);
    if (!c.everywhere()) {
      // A via-point or a window: node constraints at its nodes only (core/transcription.h).
      const std::vector<int> nodes = ExpressionLimitNodes(c, spec_.intervals);
      auto add_node_constraint = [&](double lower, double upper, const std::string& name) {
        ocp.node_constraint.push_back(g);
        ocp.node_constraint_lower.push_back(lower);
        ocp.node_constraint_upper.push_back(upper);
        ocp.node_constraint_nodes.push_back(nodes);
        ocp.node_constraint_names.push_back(name);
      };
      if (c.lower == c.upper) {
        add_node_constraint(c.lower, c.upper, c.name);
        continue;
      }
      if (c.lower > -core::kInf) add_node_constraint(c.lower, core::kInf, c.name + " >= lower");
      if (c.upper < core::kInf) add_node_constraint(-core::kInf, c.upper, c.name + " <= upper");
      continue;
    }
    if (c.lower == c.upper) {
      ocp.path.push_back(g - c.lower);
      continue;
    }
    if (c.lower > -core::kInf) add_inequality(g, c.lower, core::kInf, c.name + " >= lower");
    if (c.upper < core::kInf) add_inequality(g, -core::kInf, c.upper, c.name + " <= upper");
  }
  ocp.duration = spec_.duration;
  ocp.free_duration = spec_.free_duration;
  ocp.duration_min = spec_.duration_min;
  ocp.duration_max = spec_.duration_max;
  if (spec_.free_duration && !(spec_.duration_min > 0.0 && spec_.duration_min <= spec_.duration &&
                               spec_.duration <= spec_.duration_max))
    throw std::invalid_argument("discretization.duration: a free duration needs 0 < min <= "
                                "initial <= max");
  ocp.intervals = spec_.intervals;
  ocp.scheme = spec_.scheme;
  ocp.time = NodeTime();
  transcription_ = std::make_unique<core::Transcription>(ocp);
  transcription_->SetInitialGuess(guess_nodes_);
}

namespace {
// The first `count` rows of the llp's boundary kind `name` ("start", "goal"): q − q_start and
// q − q_goal come first in ocp.start and ocp.goal.
std::vector<int> BoundaryRows(const core::BlockNlp& nlp, const char* name, int count) {
  for (int k = 0; k < nlp.num_kinds(); ++k) {
    if (nlp.kind(k).name() != name) continue;
    const std::vector<int>& rows = nlp.instance(k, 0).rows;
    return std::vector<int>(rows.begin(), rows.begin() + count);
  }
  return {};
}
}  // namespace

std::vector<int> ReachingProblem::StartPostureRows() const {
  return BoundaryRows(transcription_->nlp(), "start", spec_.model.dof());
}

std::vector<int> ReachingProblem::GoalPostureRows() const {
  if (spec_.goal.is_position()) return {};
  return BoundaryRows(transcription_->nlp(), "goal", spec_.model.dof());
}

void ReachingProblem::SetEndPostures(const std::vector<double>& start_q,
                                     const std::vector<double>& goal_q) {
  // Parameters (q_start, q_goal | p_goal) end every kind's parameter vector (the interval kind
  // puts h before them with a fixed duration).
  const int n = spec_.model.dof();
  const int np = n + (spec_.goal.is_position() ? 3 : n);
  if (static_cast<int>(start_q.size()) != n ||
      (!spec_.goal.is_position() && static_cast<int>(goal_q.size()) != n))
    throw std::invalid_argument("SetEndPostures: expected " + std::to_string(n) +
                                " joint angles per posture");
  core::BlockNlp& nlp = transcription_->nlp();
  for (int k = 0; k < nlp.num_kinds(); ++k) {
    for (int i = 0; i < nlp.num_instances(k); ++i) {
      std::vector<double>& p = nlp.instance(k, i).params;
      if (static_cast<int>(p.size()) < np) continue;
      const std::size_t at = p.size() - np;
      std::copy(start_q.begin(), start_q.end(), p.begin() + at);
      if (!spec_.goal.is_position()) std::copy(goal_q.begin(), goal_q.end(), p.begin() + at + n);
    }
  }
}

std::vector<std::string> ReachingProblem::term_names() const {
  std::vector<std::string> names;
  for (const TermChoice& t : spec_.terms) names.push_back(t.name);
  return names;
}

ReachPostures ResolveReachPostures(const ReachingSpec& spec) {
  const int n = spec.model.dof();
  auto check_q = [&](const Endpoint& e, const char* which) {
    if (static_cast<int>(e.q.size()) != n) {
      std::ostringstream os;
      os << which << ": expected " << n << " joint angles (model " << spec.model.name << ": ";
      const auto names = spec.model.ActiveJointNames();
      for (std::size_t i = 0; i < names.size(); ++i) os << (i ? ", " : "") << names[i];
      os << "), got " << e.q.size();
      throw core::KeyError(which, os.str());
    }
  };
  auto check_position = [&](const Endpoint& e, const char* which) {
    if (e.position.size() != 3)
      throw core::KeyError(which, std::string(which) + ": a position needs 3 coordinates, got " +
                                      std::to_string(e.position.size()));
  };
  std::vector<double> neutral(n, 0.0);
  const auto lower = spec.model.LowerLimits(), upper = spec.model.UpperLimits();
  for (int i = 0; i < n; ++i) {
    // Seed inverse kinematics inside the range: 0 if allowed, else the middle.
    if (lower[i] > 0.0 || upper[i] < 0.0) neutral[i] = 0.5 * (lower[i] + upper[i]);
  }
  ReachPostures p;
  if (spec.start.is_position()) {
    check_position(spec.start, "task.start");
    p.start_q = ReachPosture(spec.model, spec.start.point, spec.start.position, neutral,
                             "task.start");
  } else {
    check_q(spec.start, "task.start");
    p.start_q = spec.start.q;
  }
  if (spec.goal.is_position()) {
    check_position(spec.goal, "task.goal");
    p.goal_q = ReachPosture(spec.model, spec.goal.point, spec.goal.position, p.start_q,
                            "task.goal");
    p.reference_goal_q = p.goal_q;
  } else {
    check_q(spec.goal, "task.goal");
    p.goal_q = spec.goal.q;
    // Reference end posture: for a joint goal, the IK posture of its point's position.
    const auto hand = PointAt(spec.model, spec.goal.point, p.goal_q);
    p.reference_goal_q = ReachPosture(spec.model, spec.goal.point, hand, p.start_q, "task.goal");
  }
  return p;
}

bool ReachingProblem::PosturesFit(const ReachPostures& p) const {
  const int n = spec_.model.dof();
  const auto lower = spec_.model.LowerLimits(), upper = spec_.model.UpperLimits();
  for (const auto* q : {&p.start_q, &p.goal_q, &p.reference_goal_q}) {
    if (static_cast<int>(q->size()) != n) return false;
    for (int i = 0; i < n; ++i)
      if (!((*q)[i] >= lower[i] && (*q)[i] <= upper[i])) return false;
  }
  // ReachPosture's own acceptance (0.1 mm), with room for rounding.
  const double tolerance = 1e-4 * (1.0 + 1e-9);
  auto fits = [&](const Endpoint& e, const std::vector<double>& q) {
    if (!e.is_position()) return q == e.q;
    return e.position.size() == 3 &&
           Distance(arm_->PointPosition(e.point, q), e.position) <= tolerance;
  };
  if (!fits(spec_.start, p.start_q) || !fits(spec_.goal, p.goal_q)) return false;
  if (spec_.goal.is_position()) return p.reference_goal_q == p.goal_q;
  return Distance(arm_->PointPosition(spec_.goal.point, p.reference_goal_q),
                  arm_->PointPosition(spec_.goal.point, p.goal_q)) <= tolerance;
}

void ReachingProblem::ResolveEndpoints() {
  ReachPostures p = spec_.postures && PosturesFit(*spec_.postures) ? *spec_.postures
                                                                    : ResolveReachPostures(spec_);
  start_q_ = std::move(p.start_q);
  goal_q_ = std::move(p.goal_q);
  reference_goal_q_ = std::move(p.reference_goal_q);
}

void ReachingProblem::BuildReferenceMotion() {
  reference_nodes_ = MinimumJerkNodes(reference_goal_q_);
  if (spec_.initial_guess) {
    guess_nodes_ = GuessNodes(*spec_.initial_guess);
    return;
  }
  guess_nodes_ = spec_.goal.is_position() ? reference_nodes_ : MinimumJerkNodes(goal_q_);
}

std::vector<std::vector<double>> ReachingProblem::GuessNodes(const Motion& guess) const {
  const int n = spec_.model.dof();
  const int m = static_cast<int>(spec_.model.muscles.size());
  const int N = spec_.intervals;
  const double h = spec_.duration / N;
  if (guess.t.size() < 2 || guess.q.size() != guess.t.size())
    throw std::invalid_argument("initial_guess: needs at least two rows of t and q");
  for (const auto& q : guess.q)
    if (static_cast<int>(q.size()) != n)
      throw std::invalid_argument("initial_guess: expected " + std::to_string(n) +
                                  " joint angles per row");
  // The grid [0, T] must lie within the guess's times; a grid time within 1e-9 T of an end is
  // that end (a solution's own times, written to 17 digits).
  const std::string outside = GridOutsideMotion(guess, spec_.duration);
  if (!outside.empty()) throw std::invalid_argument("initial_guess: " + outside);
  std::vector<double> times(N + 1);
  // t_k = T k / N, as Transcription::Times(x) computes the times a result writes, so that a
  // result of the same grid is matched row for row.
  for (int k = 0; k <= N; ++k)
    times[k] = std::clamp(spec_.duration * k / N, guess.t.front(), guess.t.back());
  const Motion g = MotionAt(guess, times);
  // A missing derivative: central differences on the grid of the level above (one-sided at the
  // ends), the interpolant's own values where the file has them.
  const auto differences = [&](const std::vector<std::vector<double>>& v) {
    std::vector<std::vector<double>> d(v.size(), std::vector<double>(v.empty() ? 0 : v[0].size()));
    for (int k = 0; k <= N; ++k) {
      const int lo = std::max(0, k - 1), hi = std::min(N, k + 1);
      for (std::size_t i = 0; i < d[k].size(); ++i) d[k][i] = (v[hi][i] - v[lo][i]) / ((hi - lo) * h);
    }
    return d;
  };
  const auto have = [&](const std::vector<std::vector<double>>& v, int width) {
    if (v.size() != times.size()) return false;
    for (const auto& row : v)
      if (static_cast<int>(row.size()) != width) return false;
    return true;
  };
  const auto qd = have(g.qd, n) ? g.qd : differences(g.q);
  const auto qdd = have(g.qdd, n) ? g.qdd : differences(qd);
  const auto qddd = have(g.qddd, n) ? g.qddd : differences(qdd);
  const bool forces = m > 0 && have(g.forces, m);
  std::vector<std::vector<double>> nodes(N + 1, std::vector<double>(4 * n + 2 * m, 0.0));
  for (int k = 0; k <= N; ++k) {
    for (int i = 0; i < n; ++i) {
      nodes[k][i] = g.q[k][i];
      nodes[k][n + i] = qd[k][i];
      nodes[k][2 * n + i] = qdd[k][i];
      nodes[k][3 * n + m + i] = qddd[k][i];
    }
    for (int j = 0; forces && j < m; ++j) nodes[k][3 * n + j] = g.forces[k][j];
  }
  if (m > 0) FillMuscleForces(&nodes, !forces);
  return nodes;
}

std::vector<std::vector<double>> ReachingProblem::MinimumJerkNodes(
    const std::vector<double>& q_end) const {
  const int n = spec_.model.dof();
  const int m = static_cast<int>(spec_.model.muscles.size());
  const double T = spec_.duration;
  const int N = spec_.intervals;
  std::vector<std::vector<double>> nodes(N + 1, std::vector<double>(4 * n + 2 * m, 0.0));
  for (int k = 0; k <= N; ++k) {
    double d[4];
    MinimumJerkProfile(static_cast<double>(k) / N, d);
    auto& z = nodes[k];
    for (int i = 0; i < n; ++i) {
      const double span = q_end[i] - start_q_[i];
      z[i] = start_q_[i] + span * d[0];
      z[n + i] = span * d[1] / T;
      z[2 * n + i] = span * d[2] / (T * T);
      z[3 * n + m + i] = span * d[3] / (T * T * T);
    }
  }
  if (m > 0) FillMuscleForces(&nodes, true);
  return nodes;
}

void ReachingProblem::FillMuscleForces(std::vector<std::vector<double>>* out, bool fill) const {
  std::vector<std::vector<double>>& nodes = *out;
  const int n = spec_.model.dof();
  const int m = static_cast<int>(spec_.model.muscles.size());
  const int N = static_cast<int>(nodes.size()) - 1;
  std::vector<Eigen::VectorXd> forces(N + 1, Eigen::VectorXd::Zero(m));
  std::unique_ptr<core::Function> moment_arms;
  if (fill) {
    const core::ExprVector q = symbols_->q();
    core::ExprVector flat;
    for (const auto& row : models::MomentArmMatrix(spec_.model, q))
      flat.insert(flat.end(), row.begin(), row.end());
    moment_arms = std::make_unique<core::Function>("moment_arms", std::vector<core::ExprVector>{q},
                                                   std::vector<core::ExprVector>{flat});
  }
  for (int k = 0; k <= N; ++k) {
    auto& z = nodes[k];
    const std::vector<double> q(z.begin(), z.begin() + n), qd(z.begin() + n, z.begin() + 2 * n),
        qdd(z.begin() + 2 * n, z.begin() + 3 * n);
    if (!fill) {
      for (int j = 0; j < m; ++j) forces[k][j] = z[3 * n + j];
    } else {
      // F = A⁺ ID(q, q̇, q̈): the least-norm muscle forces producing the reference torques.
      const auto tau = arm_->InverseDynamics(q, qd, qdd);
      const auto a = (*moment_arms)({q})[0];
      Eigen::MatrixXd A(n, m);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) A(i, j) = a[i * m + j];
      forces[k] = A.completeOrthogonalDecomposition().solve(
          Eigen::Map<const Eigen::VectorXd>(tau.data(), n));
      for (int j = 0; j < m; ++j) z[3 * n + j] = forces[k][j];
    }
  }
  {
    // Ḟ by finite differences of F along the motion (central inside, one-sided at the ends).
    const double h = spec_.duration / N;
    for (int k = 0; k <= N; ++k) {
      const int lo = std::max(0, k - 1), hi = std::min(N, k + 1);
      const Eigen::VectorXd fd = (forces[hi] - forces[lo]) / ((hi - lo) * h);
      for (int j = 0; j < m; ++j) nodes[k][4 * n + m + j] = fd[j];
    }
  }
}

Motion ReachingProblem::Extract(const double* x) const {
  Motion motion;
  motion.t = transcription_->Times(x);
  const int n = spec_.model.dof();
  const int m = static_cast<int>(spec_.model.muscles.size());
  for (const auto& pair : spec_.model.muscles) motion.muscle_names.push_back(pair.name);
  // ṗ = J_p(q) q̇ of every named point, derived as for the cost terms (models/kinematics.h) but
  // without touching ArmSymbols' memo (Extract is const and may run beside other readers);
  // compiled here rather than kept, since Extract runs once per solution.
  std::vector<core::Expr> velocities;
  for (const auto& point : spec_.model.points) {
    const auto v =
        models::PointTimeDerivatives(spec_.model, point.name, symbols_->joints()).velocity;
    velocities.insert(velocities.end(), v.begin(), v.end());
  }
  const core::Function point_velocity("point_velocities", {symbols_->q(), symbols_->qd()},
                                      {velocities});
  // Node z = (q, q̇, q̈[, F], q⃛[, Ḟ]) (ArmSymbols::State, Control).
  const auto nodes = transcription_->Nodes(x);
  for (const auto& z : nodes) {
    const auto at = [&](int offset, int count) {
      return std::vector<double>(z.begin() + offset, z.begin() + offset + count);
    };
    std::vector<double> q = at(0, n), qd = at(n, n), qdd = at(2 * n, n);
    const auto p = arm_->PointPositions(q);
    const auto v = point_velocity({q, qd})[0];
    for (std::size_t i = 0; i < spec_.model.points.size(); ++i) {
      const std::string& name = spec_.model.points[i].name;
      motion.points[name].push_back({p[3 * i], p[3 * i + 1], p[3 * i + 2]});
      motion.point_velocities[name].push_back({v[3 * i], v[3 * i + 1], v[3 * i + 2]});
    }
    motion.tau.push_back(arm_->InverseDynamics(q, qd, qdd));
    if (m > 0) motion.forces.push_back(at(3 * n, m));
    motion.qddd.push_back(at(3 * n + m, n));
    if (m > 0) motion.force_rates.push_back(at(4 * n + m, m));
    motion.q.push_back(std::move(q));
    motion.qd.push_back(std::move(qd));
    motion.qdd.push_back(std::move(qdd));
  }
  return motion;
}

std::vector<double> ReachingProblem::NormalizedTermValues(const double* x) const {
  return transcription_->TermIntegrals(x);
}

}  // namespace invoc::formulation
