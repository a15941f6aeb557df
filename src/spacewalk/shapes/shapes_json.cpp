#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/shapes/shapes_json.hpp>

namespace sw::shapes {

nlohmann::json shapes_to_json() {
  nlohmann::json all = nlohmann::json::array();
  for (const auto& s : list_shapes()) {
    nlohmann::json j;
    j["name"] = s.name;
    j["description"] = s.description;
    j["dimension"] = s.N;
    j["simplex_dimension"] = s.K;
    j["closed"] = s.closed;
    j["euler_characteristic"] = s.expected_euler;
    j["orientable"] = s.orientable;
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : s.params)
      params.push_back({{"name", p.name}, {"default", p.default_value}, {"doc", p.doc}});
    j["params"] = params;
    all.push_back(j);
  }
  return all;
}

}  // namespace sw::shapes
