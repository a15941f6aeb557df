// The force model of a walkable complex (see model.hpp).
#include <spacewalk/haptics/model.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/volume_force.hpp>

#include <fmt/format.h>

namespace sw::haptics {

walk::Origin haptic_origin(const walk::Walkable& w, walk::StartRequest start,
                           const walk::DirectionRequest& heading) {
  if (w.simplex_dimension() == 3 && heading.given())
    throw ArgumentError(fmt::format(
        "haptic: {} and {} set a surface's heading; on a 3-manifold the probe's offset sets the "
        "direction",
        w.spell("direction"), w.spell("angle")));
  if (!start.given()) {
    const walk::Origin c = w.default_origin();
    start.simplex = c.at.simplex;
    start.barycentric.assign(c.at.bary.data(), c.at.bary.data() + c.at.bary.size());
  }
  return w.origin(start, heading, false);
}

std::unique_ptr<Model> make_force_model(const walk::Walkable& w, const walk::Origin& at,
                                        const ForceOptions& opt) {
  switch (w.simplex_dimension()) {
    case 2:
      return std::make_unique<ForceModel>(w.walk_mesh(), walk::surface_point(at.at), at.layout,
                                          opt);
    case 3:
      if (at.direction.size() > 0)
        throw ArgumentError(fmt::format(
            "haptic: {} sets a surface's heading; on a 3-manifold the probe's offset sets the "
            "direction",
            w.spell("direction")));
      return std::make_unique<VolumeForceModel>(w.volume(), at.at, opt);
    default:
      throw ArgumentError(fmt::format(
          "haptic: {} is made of {}-simplices; the haptic walker needs a surface (2-simplices) "
          "or a 3-manifold (tetrahedra)",
          w.record().source, w.simplex_dimension()));
  }
}

}  // namespace sw::haptics
