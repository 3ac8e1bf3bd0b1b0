#include "dsl/ground_truth.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "dsl/input_error.h"

namespace invoc::dsl {

GroundTruth ReadGroundTruth(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot read the file");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, 0, std::string("not valid JSON: ") + e.what());
  }
  GroundTruth g;
  try {
    for (const auto& t : j.at("types")) {
      auto& w = g.weights[t.at("name").get<std::string>()];
      for (auto it = t.at("weights").begin(); it != t.at("weights").end(); ++it)
        w[it.key()] = it->get<double>();
    }
    for (const auto& s : j.at("segments")) {
      const std::string type = s.at("type").get<std::string>();
      g.type_of[s.at("name").get<std::string>()] = type;
      g.segment_types.push_back(type);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, 0, 0,
                     std::string("expected the ground_truth.json of invoc synth: ") + e.what());
  }
  return g;
}

}  // namespace invoc::dsl
