#include "pipeline/identify_input.h"

#include <algorithm>
#include <utility>

#include <Eigen/Core>

#include "dsl/source_registry.h"
#include "models/inverse_kinematics.h"

namespace invoc::pipeline {

void LoadTrackingSource(const dsl::ProblemSpec& spec, problems::Trajectory* trajectory,
                        models::Recording* recording) {
  dsl::SourceRecording source = dsl::LoadSourceRecording(spec);  // dsl/source_registry.h
  *trajectory = std::move(source.trajectory);
  *recording = std::move(source.recording);
}

IdentifyEndpoints ResolveIdentifyEndpoints(const models::ArmModel& model,
                                           const problems::Trajectory& tr,
                                           const models::Recording& r) {
  IdentifyEndpoints e;
  const auto joints = model.ActiveJointNames();
  std::vector<int> column(joints.size(), -1);
  for (std::size_t j = 0; j < joints.size(); ++j)
    for (std::size_t c = 0; c < tr.joint_names.size(); ++c)
      if (tr.joint_names[c] == joints[j]) column[j] = static_cast<int>(c);
  const bool have_q = !tr.q.empty() &&
                      std::none_of(column.begin(), column.end(), [](int c) { return c < 0; });
  if (have_q) {
    for (std::size_t j = 0; j < joints.size(); ++j) {
      e.start_q.push_back(tr.q.front()[column[j]]);
      e.goal_q.push_back(tr.q.back()[column[j]]);
    }
    e.from = "joint columns";
    return e;
  }
  std::vector<std::string> points = {"hand"};
  const bool elbow = !r.elbow.empty() && model.PointIndex("elbow") >= 0;
  if (elbow) points.push_back("elbow");
  const models::InverseKinematics ik(model, points);
  auto targets = [&](std::size_t k) {
    std::vector<Eigen::Vector3d> t = {Eigen::Vector3d(r.hand[k][0], r.hand[k][1], r.hand[k][2])};
    if (elbow) t.emplace_back(r.elbow[k][0], r.elbow[k][1], r.elbow[k][2]);
    return t;
  };
  const models::IkResult first = ik.Solve(targets(0));
  models::IkOptions seeded;
  seeded.initial_guess = first.q;
  const models::IkResult last = ik.Solve(targets(r.hand.size() - 1), seeded);
  e.start_q = first.q;
  e.goal_q = last.q;
  e.from = "inverse kinematics";
  e.ik_error_mm = 1e3 * std::max(first.rms_error, last.rms_error);
  return e;
}

IdentifyInput LoadIdentifyInput(const std::string& file, const std::string& method) {
  dsl::ProblemSpec spec = dsl::LoadProblemFile(file);
  models::ArmModel model = dsl::LoadProblemModel(spec);
  dsl::CheckAgainstModel(spec, model);
  if (!spec.source)
    throw spec.ErrorAt(spec.root_where,
                       "the problem file: identify needs a 'source' (the recorded motion)");
  dsl::SourceRecording source = dsl::LoadSourceRecording(spec);  // dsl/source_registry.h
  // A TUM Kitchen file holds many reaches: the name says which one is the recording.
  std::string name = spec.source->file;
  if (dsl::SourceName(*spec.source) == "tum-kitchen") name += " segment " + source.name;
  IdentifyInput in = MakeIdentifyInput(std::move(spec), std::move(model),
                                       std::move(source.trajectory), std::move(source.recording),
                                       method);
  in.recording_name = std::move(name);
  return in;
}

IdentifyInput MakeIdentifyInput(dsl::ProblemSpec problem, models::ArmModel model,
                                problems::Trajectory trajectory, models::Recording recording,
                                const std::string& method) {
  IdentifyInput in;
  in.spec = std::move(problem);
  in.model = std::move(model);
  in.trajectory = std::move(trajectory);
  in.recording = std::move(recording);
  const dsl::ProblemSpec& spec = in.spec;
  in.identify = spec.identify ? *spec.identify : dsl::IdentifySpec{};
  if (!method.empty()) in.identify.method = method;
  in.initial_weights = dsl::InitialWeights(spec);

  // Onset and offset first (identify.trim): everything after sees the motion alone — the
  // duration, the smoothing, the endpoints (joint columns trimmed alike) and the noise region.
  if (in.identify.trim) {
    try {
      in.window = problems::DetectMotion(in.recording.t, in.recording.hand, in.identify.trim_options);
    } catch (const std::invalid_argument& e) {
      throw spec.ErrorAt(in.identify.trim_where,
                         "identify.trim: " + (spec.source ? spec.source->file + ": " : std::string()) +
                             e.what());
    }
    in.recording = problems::TrimRecording(in.recording, in.window);
    in.trimmed = true;
    auto& q = in.trajectory.q;
    if (q.size() == in.window.samples)
      q = std::vector<std::vector<double>>(q.begin() + static_cast<std::ptrdiff_t>(in.window.first),
                                           q.begin() + static_cast<std::ptrdiff_t>(in.window.last) + 1);
  }
  // Smoothing next: the distance and the inverse-kinematics endpoints both use the fit.
  try {
    in.smoothed = formulation::SmoothRecording(
        in.recording, {in.identify.smoothing, in.identify.smoothing_rest_ends}, &in.smoothing);
  } catch (const std::invalid_argument& e) {
    throw spec.ErrorAt(in.identify.where, "identify.smoothing: " + std::string(e.what()));
  }
  dsl::ProblemSpec task = spec;
  if (!spec.start || !spec.goal) {
    in.endpoints = ResolveIdentifyEndpoints(in.model, in.trajectory, in.smoothed);
    dsl::EndpointSpec start, goal;
    start.q = in.endpoints.start_q;
    goal.q = in.endpoints.goal_q;
    const dsl::Location where = spec.source ? spec.source->where : spec.root_where;
    start.where = goal.where = where;
    start.values = goal.values = where;
    task.start = start;
    task.goal = goal;
  } else {
    in.endpoints.from = "task";
  }
  const auto& t = in.recording.t;
  if (!task.duration) task.duration = t.back() - t.front();
  formulation::IdentifySpec& ispec = in.problem;
  ispec.llp = dsl::MakeReachingSpec(task, in.model);
  for (std::size_t i = 0; i < ispec.llp.terms.size(); ++i)
    ispec.llp.terms[i].weight = in.initial_weights[i];
  ispec.data = in.smoothed;
  ispec.distance = formulation::ParseDistance(in.identify.distance);
  ispec.use_elbow = in.identify.match_elbow;
  ispec.fit_degree = in.identify.path_fit_degree;
  ispec.lower_level_limits = in.identify.lower_level_limits.value_or(spec.has_bounds);
  ispec.free_ends_tolerance = in.identify.free_ends_tolerance;
  if (ispec.free_ends_tolerance > 0.0 && in.identify.method != "kkt")
    throw spec.ErrorAt(in.identify.free_ends_where,
                       "identify.free_ends: needs method kkt (the end postures are variables of "
                       "its one NLP; the nested methods search the weights only), not " +
                           in.identify.method);
  if (!in.identify.prior_kind.empty()) {
    // identify.prior (dsl checked σ, lengths and ranges): the MAP term is a block on the KKT
    // NLP's weights; the nested methods' outer objective sees the lower-level point only.
    if (in.identify.method != "kkt")
      throw spec.ErrorAt(in.identify.prior_where,
                         "identify.prior: needs method kkt (the MAP term is part of its one "
                         "NLP; the nested methods do not take a prior), not " +
                             in.identify.method);
    ispec.prior.kind = in.identify.prior_kind;
    ispec.prior.mean = in.identify.prior_mean;
    ispec.prior.sd = in.identify.prior_sd;
    ispec.prior.alpha = in.identify.prior_alpha;
    ispec.prior.noise_mm = in.identify.noise_hand_mm;
  }
  if (in.identify.match_elbow && in.recording.elbow.empty())
    throw spec.ErrorAt(in.identify.where, "identify.match_elbow: the recording " +
                                              (spec.source ? spec.source->file : "") +
                                              " has no elbow columns");
  return in;
}

std::unique_ptr<formulation::IdentifyProblem> MakeIdentifyProblem(const IdentifyInput& input) {
  try {
    return std::make_unique<formulation::IdentifyProblem>(input.problem);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const dsl::ProblemSpec& spec = input.spec;
    const dsl::Location where =
        what.compare(0, 9, "recording") == 0 && spec.source ? spec.source->where : spec.root_where;
    throw spec.ErrorAt(where, what);
  }
}

}  // namespace invoc::pipeline
