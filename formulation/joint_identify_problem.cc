#include "formulation/joint_identify_problem.h"

#include <stdexcept>
#include <string>

#include "core/kkt.h"

namespace invoc::formulation {

JointIdentifyProblem::JointIdentifyProblem(const std::vector<IdentifySpec>& members) {
  if (members.empty()) throw std::invalid_argument("joint identification: no recordings");
  std::vector<const core::BlockNlp*> parts;
  for (std::size_t j = 0; j < members.size(); ++j) {
    if (members[j].free_ends_tolerance > 0.0)
      throw std::invalid_argument("identify.free_ends: not supported by joint identification "
                                  "(the single identification's kkt method only)");
    members_.push_back(std::make_unique<IdentifyProblem>(members[j]));
    if (members_[j]->reaching().term_names() != members_[0]->reaching().term_names() ||
        members[j].llp.model.name != members[0].llp.model.name)
      throw std::invalid_argument("joint identification: recording " + std::to_string(j) +
                                  " has another model or other cost terms than recording 0");
    parts.push_back(&members_[j]->reaching().transcription().nlp());
  }
  llp_ = core::StackBlockNlps(parts, &stack_);
}

std::shared_ptr<core::BlockNlp> JointIdentifyProblem::BuildKkt(
    const std::vector<double>& llp_x, const std::vector<double>& llp_lambda) {
  int extra_v = 0, extra_c = 0;
  for (const auto& m : members_) {
    extra_v += m->num_extra_variables();
    extra_c += m->num_extra_constraints();
  }
  auto kkt = core::BuildKktNlp(*llp_, &layout_, extra_v, extra_c);
  const double scale = 1.0 / size();  // the mean of the members' mean squared distances
  int ev = layout_.extra_offset(), er = layout_.extra_row();
  for (int j = 0; j < size(); ++j) {
    IdentifyProblem& m = *members_[j];
    m.AddDistanceBlocks(kkt.get(), layout_.x_offset() + stack_.variable_offset[j], ev, er, scale);
    m.InitExtraVariables(kkt.get(), MemberSolution(j, llp_x), ev);
    ev += m.num_extra_variables();
    er += m.num_extra_constraints();
  }
  auto& x0 = kkt->x0();
  const auto& w = llp_->weights();
  std::copy(w.begin(), w.end(), x0.begin() + layout_.weight_offset());
  std::copy(llp_x.begin(), llp_x.end(), x0.begin() + layout_.x_offset());
  std::copy(llp_lambda.begin(), llp_lambda.end(), x0.begin() + layout_.lambda_offset());
  kkt->Finalize();
  return kkt;
}

std::vector<double> JointIdentifyProblem::Weights(const std::vector<double>& kkt_x) const {
  return std::vector<double>(kkt_x.begin() + layout_.weight_offset(),
                             kkt_x.begin() + layout_.weight_offset() + layout_.num_weights);
}

std::vector<double> JointIdentifyProblem::LlpSolution(const std::vector<double>& kkt_x) const {
  return std::vector<double>(kkt_x.begin() + layout_.x_offset(),
                             kkt_x.begin() + layout_.x_offset() + layout_.num_llp_variables);
}

std::vector<double> JointIdentifyProblem::MemberSolution(int j,
                                                         const std::vector<double>& llp_x) const {
  const int begin = stack_.variable_offset[j];
  const int n = members_[j]->reaching().transcription().nlp().num_variables();
  return std::vector<double>(llp_x.begin() + begin, llp_x.begin() + begin + n);
}

}  // namespace invoc::formulation
