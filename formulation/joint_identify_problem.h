// One weight vector from several recordings at once: the members of a cluster of demonstrations
// of the same motion type, each with its own start, goal and duration.
//
//   min_{w, X_j, λ_j}  (1/M) Σ_j D_j(X_j)
//   s.t.  ∇_{X_j} L_j(X_j, λ_j | w) = 0,  h_j(X_j) = 0   (j = 1 … M),   Σᵢ wᵢ = 1,  w ≥ 0,
//
// D_j the distance of member j (IdentifyProblem: path or time, mm²) and L_j the Lagrangian of its
// own lower level. The lower levels are independent given w, so the KKT reformulation of their
// block-diagonal stack (core/block_nlp_stack.h) is one KKT block per member sharing the weights.
// With independent tracker noise per recording this is the least-squares estimate from all
// M recordings: the weight error from noise shrinks like 1/√(Σ_j n_j) (n_j samples each) instead
// of 1/√n of a single recording (docs/method.md, "Noisy recordings").
#ifndef INVOC_FORMULATION_JOINT_IDENTIFY_PROBLEM_H_
#define INVOC_FORMULATION_JOINT_IDENTIFY_PROBLEM_H_

#include <memory>
#include <vector>

#include "core/block_nlp_stack.h"
#include "formulation/identify_problem.h"

namespace invoc::formulation {

class JointIdentifyProblem {
 public:
  /// Every member must have the same model and cost terms (names, in order); throws
  /// std::invalid_argument otherwise (and for what IdentifyProblem rejects).
  explicit JointIdentifyProblem(const std::vector<IdentifySpec>& members);

  int size() const { return static_cast<int>(members_.size()); }
  IdentifyProblem& member(int j) { return *members_[j]; }
  const IdentifyProblem& member(int j) const { return *members_[j]; }
  /// The stacked lower level (its weights: the members' initial weights).
  core::BlockNlp& llp() { return *llp_; }
  const core::StackLayout& stack() const { return stack_; }

  /// The single-level NLP from a stacked lower-level solution (x, λ), finalized.
  std::shared_ptr<core::BlockNlp> BuildKkt(const std::vector<double>& llp_x,
                                           const std::vector<double>& llp_lambda);
  const core::KktLayout& layout() const { return layout_; }

  std::vector<double> Weights(const std::vector<double>& kkt_x) const;
  /// The stacked lower-level solution from a KKT solution vector.
  std::vector<double> LlpSolution(const std::vector<double>& kkt_x) const;
  /// Member j's part of a stacked lower-level vector.
  std::vector<double> MemberSolution(int j, const std::vector<double>& llp_x) const;

 private:
  std::vector<std::unique_ptr<IdentifyProblem>> members_;
  std::shared_ptr<core::BlockNlp> llp_;
  core::StackLayout stack_;
  core::KktLayout layout_;
};

}  // namespace invoc::formulation

#endif  // INVOC_FORMULATION_JOINT_IDENTIFY_PROBLEM_H_
