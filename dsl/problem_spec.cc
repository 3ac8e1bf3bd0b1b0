#include "dsl/problem_spec.h"

namespace invoc::dsl {

std::vector<double> ProblemSpec::Weights() const {
  std::vector<double> w;
  for (const CostSpec& c : costs) w.push_back(c.weight ? *c.weight : 1.0 / costs.size());
  return w;
}

InputError ProblemSpec::ErrorAt(const Location& where, const std::string& message) const {
  return InputError(file, where.line, where.column, message);
}

}  // namespace invoc::dsl
