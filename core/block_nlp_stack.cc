#include "core/block_nlp_stack.h"

#include <stdexcept>
#include <string>

namespace invoc::core {

std::shared_ptr<BlockNlp> StackBlockNlps(const std::vector<const BlockNlp*>& parts,
                                         StackLayout* layout) {
  if (parts.empty()) throw std::invalid_argument("StackBlockNlps: no parts");
  StackLayout l;
  int n = 0, m = 0;
  for (const BlockNlp* p : parts) {
    if (p->num_weights() != parts[0]->num_weights())
      throw std::invalid_argument("StackBlockNlps: the parts have different numbers of weights (" +
                                  std::to_string(p->num_weights()) + " and " +
                                  std::to_string(parts[0]->num_weights()) + ")");
    l.variable_offset.push_back(n);
    l.row_offset.push_back(m);
    n += p->num_variables();
    m += p->num_constraints();
  }
  auto stack = std::make_shared<BlockNlp>(n, m);
  stack->SetNumWeights(parts[0]->num_weights());
  stack->SetWeights(parts[0]->weights());
  for (std::size_t j = 0; j < parts.size(); ++j) {
    const BlockNlp& p = *parts[j];
    const int dv = l.variable_offset[j], dr = l.row_offset[j];
    for (int k = 0; k < p.num_kinds(); ++k) {
      const int kind = stack->AddKind(p.kind_ptr(k));
      for (int i = 0; i < p.num_instances(k); ++i) {
        BlockInstance in = p.instance(k, i);
        for (int& v : in.vars) v += dv;
        for (int& r : in.rows)
          if (r >= 0) r += dr;
        stack->AddInstance(kind, std::move(in));
      }
    }
    std::vector<double> xl(p.num_variables()), xu(p.num_variables()), gl(p.num_constraints()),
        gu(p.num_constraints()), x0(p.num_variables());
    p.Bounds(xl.data(), xu.data(), gl.data(), gu.data());
    p.InitialGuess(x0.data());
    for (int i = 0; i < p.num_variables(); ++i) {
      stack->x_lower()[dv + i] = xl[i];
      stack->x_upper()[dv + i] = xu[i];
      stack->x0()[dv + i] = x0[i];
    }
    for (int r = 0; r < p.num_constraints(); ++r) {
      stack->g_lower()[dr + r] = gl[r];
      stack->g_upper()[dr + r] = gu[r];
    }
  }
  // Names: "part j: name" where the parts have names.
  stack->variable_names().resize(n);
  stack->constraint_names().resize(m);
  for (std::size_t j = 0; j < parts.size(); ++j) {
    const std::string prefix = "[" + std::to_string(j) + "] ";
    for (int i = 0; i < parts[j]->num_variables(); ++i)
      stack->variable_names()[l.variable_offset[j] + i] = prefix + parts[j]->VariableName(i);
    for (int r = 0; r < parts[j]->num_constraints(); ++r)
      stack->constraint_names()[l.row_offset[j] + r] = prefix + parts[j]->ConstraintName(r);
  }
  stack->Finalize();
  if (layout) *layout = std::move(l);
  return stack;
}

}  // namespace invoc::core
