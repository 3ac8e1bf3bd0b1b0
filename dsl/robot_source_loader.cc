#include "dsl/robot_source_loader.h"

#include <algorithm>
#include <cmath>

#include "problems/robot_execution.h"

namespace invoc::dsl {

InputError RobotSourceErrorAt(const ProblemSpec& spec, const problems::RobotSourceError& e) {
  if (spec.source && spec.source->robot) {
    const auto& where = spec.source->robot->where;
    std::string key = e.key();
    while (!key.empty() && !where.count(key)) {
      const auto dot = key.rfind('.');
      key = dot == std::string::npos ? "" : key.substr(0, dot);
    }
    const auto it = where.find(key);
    const std::string prefix = "source." + spec.source->kind + ".";
    const std::string what = e.what();
    const bool keyed = what.compare(0, e.key().size() + 1, e.key() + ":") == 0;
    if (it != where.end())
      return spec.ErrorAt(it->second, prefix + (keyed ? what : e.key() + ": " + what));
  }
  return spec.ErrorAt(spec.root_where, e.what());
}

TransferTask ResolveTransferTask(const ProblemSpec& spec) {
  if (!spec.source || !spec.source->robot)
    throw spec.ErrorAt(spec.root_where,
                       "the problem file: invoc transfer needs a robot source (source: robot: "
                       "or source: icub:)");
  TransferTask out;
  const models::ArmModel robot = LoadProblemModel(spec);
  CheckAgainstModel(spec, robot);
  if (spec.transfer) out.transfer = *spec.transfer;
  const RobotSourceSpec& src = *spec.source->robot;
  // The OCP's joint ranges: the model's, shrunk by the margin (deg), so that the interpolated
  // output between nodes stays inside the model's own ranges.
  out.robot = problems::ShrinkJointRanges(robot, out.transfer.joint_margin / (180.0 / M_PI));
  double human_reach = 0.0;
  if (src.options.human && !src.options.scale && !(src.options.human->reach > 0)) {
    try {
      human_reach = problems::ArmReach(LoadHumanModel(spec));
    } catch (const std::invalid_argument& e) {
      throw RobotSourceErrorAt(spec, problems::RobotSourceError("human", e.what()));
    }
  }
  problems::RobotSourceOptions options = src.options;
  if (spec.source->kind == "icub" && !src.where.count("rotation")) {
    // The iCub's human-to-robot rotation is data of its model file (transfer.human_rotation,
    // models/data/icub-arm.yaml), not of the code.
    if (!robot.transfer.has_human_rotation)
      throw spec.ErrorAt(src.where.count("") ? src.where.at("") : spec.root_where,
                         "source.icub: model " + robot.name + " declares no "
                         "transfer.human_rotation (the iCub's frame); give source.icub.rotation "
                         "or use source: robot:");
    options.rotation = robot.transfer.human_rotation;
  }
  try {
    out.task = problems::ResolveRobotTask(out.robot, options, human_reach);
  } catch (const problems::RobotSourceError& e) {
    throw RobotSourceErrorAt(spec, e);
  }
  if (spec.duration) {
    out.initial_duration = *spec.duration;
  } else if (out.task.human_duration) {
    out.initial_duration = *out.task.human_duration;
  } else {
    throw spec.ErrorAt(spec.discretization_where.line ? spec.discretization_where
                                                      : spec.root_where,
                       "discretization: missing 'duration' (s): the human reach gives none");
  }
  // The duration search runs from the initial duration up to max(max_duration, it), so the
  // samples at the larger of the two bound every round; checked here, for invoc transfer and
  // validate alike, before anything is solved. The loader checked a transfer block's
  // max_duration and a longer discretization.duration at their keys; what it cannot know is the
  // human reach's duration (human.duration, or the recording's time span) and, without a
  // transfer block, the defaults under a lowered --max-memory / --max-work.
  const double longest = std::max(out.initial_duration, out.transfer.max_duration);
  const std::string human = "source." + spec.source->kind + ".human";
  const bool from_human = !spec.duration && out.initial_duration > out.transfer.max_duration;
  const std::string excess = TransferBudgetExcess(
      out.transfer, longest,
      from_human ? "set discretization.duration, a shorter " + human +
                       ".duration, or lower transfer.rate or transfer.settle"
                 : "lower transfer.rate, transfer.settle or transfer.max_duration, or "
                   "discretization.duration");
  if (!excess.empty()) {
    if (!from_human) {
      const Location& at = out.initial_duration > out.transfer.max_duration
                               ? spec.discretization_where
                           : spec.transfer ? spec.transfer->where
                                           : spec.root_where;
      throw spec.ErrorAt(at.line ? at : spec.root_where, excess);
    }
    const auto& where = src.where;
    const std::string key = where.count("human.duration") ? "human.duration"
                            : where.count("human.file")   ? "human.file"
                                                          : "human";
    throw spec.ErrorAt(where.count(key) ? where.at(key) : spec.root_where,
                       "source." + spec.source->kind + "." + key +
                           (key == "human.file" ? " (the recording's time span)" : "") + ": " +
                           excess);
  }
  return out;
}

formulation::ReachingSpec MakeTransferReachingSpec(const ProblemSpec& spec, models::ArmModel robot,
                                             const problems::RobotTask& task, double duration) {
  formulation::ReachingSpec r;
  r.model = std::move(robot);
  const std::vector<double> w = spec.Weights();
  for (std::size_t i = 0; i < spec.costs.size(); ++i) {
    const CostSpec& c = spec.costs[i];
    r.terms.push_back({c.name, c.options, w[i], c.reference});
  }
  r.start.q = task.start_q;
  r.goal.position = {task.goal.x(), task.goal.y(), task.goal.z()};
  r.goal.point = spec.source && spec.source->robot ? spec.source->robot->options.point : "hand";
  r.duration = duration;
  r.intervals = spec.intervals;
  r.scheme = spec.scheme;
  r.regularization = spec.regularization;
  r.joint_bounds = spec.joint_bounds;
  r.velocity_bounds = spec.velocity_bounds;
  return r;
}

}  // namespace invoc::dsl
