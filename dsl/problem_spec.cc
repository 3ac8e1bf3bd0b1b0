#include "dsl/problem_spec.h"

namespace invoc::dsl {

std::vector<double> ProblemSpec::Weights() const {
  std::vector<double> w;
  for (const CostSpec& c : costs) w.push_back(c.weight ? *c.weight : 1.0 / costs.size());
  return w;
}

InputError ProblemSpec::ErrorAt(const Location& where, const std::string& message,
                                ErrorCode code, const std::string& key) const {
  return InputError(file, where.line, where.column, message, code, key);
}

namespace {
/// `key` is `path` or below it ("task.goal.q" is below "task.goal", "task.goals" is not).
bool Under(const std::string& key, const std::string& path) {
  return key.compare(0, path.size(), path) == 0 &&
         (key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[');
}
}  // namespace

Location ProblemSpec::WhereOf(const std::string& key) const {
  auto known = [](const Location& l) { return l.line > 0; };
  if (Under(key, "task.start") && start) return start->where;
  if (Under(key, "task.goal") && goal) return goal->where;
  for (const CostSpec& c : costs)
    if (Under(key, "costs." + c.name)) return c.where;
  for (const auto& [name, where] : parameter_locations)
    if (Under(key, "parameters." + name) && known(where)) return where;
  const std::pair<const char*, const Location*> places[] = {
      {"discretization.intervals", &intervals_where}, {"discretization.duration", &duration_where},
      {"discretization", &discretization_where},      {"task", &task_where},
      {"bounds", &bounds_where},                       {"initial_guess", &initial_guess_where},
      {"model", &model_where}};
  for (const auto& [path, where] : places)
    if (Under(key, path) && known(*where)) return *where;
  if (Under(key, "source") && source && known(source->where)) return source->where;
  if (Under(key, "identify") && identify && known(identify->where)) return identify->where;
  return root_where;
}

InputError ProblemSpec::ErrorAtKey(const std::string& key, const std::string& message,
                                   ErrorCode code) const {
  return ErrorAt(WhereOf(key), message, code, key);
}

}  // namespace invoc::dsl
