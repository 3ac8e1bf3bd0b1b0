// Several BlockNlps side by side as one: the block-diagonal NLP
//
//   min Σ_j f_j(X_j | w)   s.t.  h_j(X_j) = 0  for every part j,
//
// X = (X_0, X_1, …), rows likewise, every part's weighted objective outputs sharing one weight
// vector w (the parts must have the same number of weights). Kinds are shared with the parts —
// nothing is recompiled — and each instance is copied with its variables shifted by the part's
// variable offset and its constraint rows by the part's row offset. Used for identifying one
// weight vector from several recordings at once (formulation/joint_identify_problem.h): the KKT
// reformulation of the stack is one lower-level block per recording.
#ifndef INVOC_CORE_BLOCK_NLP_STACK_H_
#define INVOC_CORE_BLOCK_NLP_STACK_H_

#include <memory>
#include <vector>

#include "core/block_nlp.h"

namespace invoc::core {

struct StackLayout {
  std::vector<int> variable_offset;  ///< per part: index of its first variable in the stack
  std::vector<int> row_offset;       ///< per part: index of its first constraint row
};

/// The finalized stack of `parts` (not empty; all with the same number of weights; the weights,
/// bounds, names and initial guess are the parts'). Throws std::invalid_argument otherwise.
std::shared_ptr<BlockNlp> StackBlockNlps(const std::vector<const BlockNlp*>& parts,
                                         StackLayout* layout);

}  // namespace invoc::core

#endif  // INVOC_CORE_BLOCK_NLP_STACK_H_
