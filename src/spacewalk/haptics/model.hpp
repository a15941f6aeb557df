#pragma once
/// \file model.hpp
/// The haptic force model (§5) of a walkable complex: the surface model (force.hpp) on a
/// surface, the boundary model (volume_force.hpp) on a 3-manifold, both on the walking data
/// the Walkable holds (no copy of the mesh).
#include <spacewalk/haptics/force.hpp>
#include <spacewalk/walk/walkable.hpp>

#include <memory>

namespace sw::haptics {

/// The haptic walker's P (default: the centre of the first simplex) and, on a surface, its
/// heading.
/// \param w        the complex
/// \param start    where (not given: the default)
/// \param heading  a surface's heading (none on a 3-manifold)
/// \return the origin for make_force_model
/// \throw ArgumentError for a heading given on a 3-manifold (the probe's offset sets the
///        direction there), or as Walkable::origin
walk::Origin haptic_origin(const walk::Walkable& w, walk::StartRequest start,
                           const walk::DirectionRequest& heading);

/// The force model of `w` with P at `at` (a surface: its layout heading too).
/// \param w   must outlive the model
/// \param at   from haptic_origin() (or Walkable::origin)
/// \param opt  the force model's options
/// \return the model
/// \throw ArgumentError for a complex that is neither a surface nor a 3-manifold, a heading
///        given on a 3-manifold (the probe's offset sets the direction there), bad options
///        (validate, validate_volume) or a bad start
std::unique_ptr<Model> make_force_model(const walk::Walkable& w, const walk::Origin& at,
                                        const ForceOptions& opt);

}  // namespace sw::haptics
