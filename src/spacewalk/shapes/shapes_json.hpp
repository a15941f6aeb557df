#pragma once
/// \file shapes_json.hpp
/// The catalogue of built-in shapes as JSON, the same for `spacewalk shapes --json` and the
/// Python module's `shapes()`.
#include <nlohmann/json.hpp>

namespace sw::shapes {

/// Every built-in shape: name, description, dimension (N), simplex_dimension (K), closed,
/// euler_characteristic, orientable, params (name, default, doc), in list_shapes() order.
/// \return a JSON array of one object per shape
nlohmann::json shapes_to_json();

}  // namespace sw::shapes
