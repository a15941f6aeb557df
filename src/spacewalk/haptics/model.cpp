// The force model of a walkable complex (see model.hpp).
#include <spacewalk/haptics/model.hpp>

#include <spacewalk/core/error.hpp>
#include <spacewalk/haptics/volume_force.hpp>

#include <fmt/format.h>

namespace sw::haptics {

std::unique_ptr<Model> make_force_model(const walk::Walkable& w, const walk::Origin& at,
                                        const ForceOptions& opt) {
  switch (w.simplex_dimension()) {
    case 2:
      return std::make_unique<ForceModel>(w.walk_mesh(), walk::surface_point(at.at), at.layout,
                                          opt);
    case 3:
      if (at.direction.size() > 0)
        throw ArgumentError(fmt::format(
            "{} sets a surface's heading; on a 3-manifold the probe's offset sets the direction",
            w.spell("direction")));
      return std::make_unique<VolumeForceModel>(w.volume(), at.at, opt);
    default:
      throw ArgumentError(fmt::format(
          "haptics: {} is {}; the haptic walker needs a surface (2-simplices) or a 3-manifold "
          "(tetrahedra)",
          w.record().source, w.kind()));
  }
}

}  // namespace sw::haptics
