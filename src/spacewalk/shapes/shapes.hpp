#pragma once
/// \file shapes.hpp
/// Built-in manifolds: the paper's examples (§6: torus, spun trefoil, projective
/// plane in R^4) and the usual test objects, generated in code as raw MeshData.
///
/// A shape is named by a *spec*: `NAME` or `NAME:key=value,key=value`, e.g.
/// `torus:R=2,r=0.5,res=64x32`. Every shape takes `res=` (`res=200x100`, or one number:
/// for a shape with several resolution axes a single number sets the first axis and scales
/// the others in the default proportion). `spacewalk shapes` lists them all.
///
/// Guarantees of every generated mesh (tested in tests/test_shapes.cpp):
///  - seams, poles and identifications are glued in the index structure (shared vertex
///    indices) — no welding is needed or wanted;
///  - no simplex repeats a vertex and none is degenerate (poles use fans);
///  - orientable shapes are coherently oriented (closed surfaces in R^3 face outwards,
///    tetrahedra of the 3-spheres have det[v0, v1, v2, v3] > 0);
///  - after SimplicialComplex::build it passes validate(), closed shapes have no boundary,
///    and compute_topology gives the Euler characteristic and orientability of its topology.
#include <spacewalk/mesh/complex.hpp>

#include <string>
#include <vector>

namespace sw::shapes {

/// Upper bound on the number of simplices one spec may generate (a typo like res=10^5x10^5
/// is refused instead of exhausting memory).
inline constexpr double kMaxSimplices = 5e7;

/// One documented parameter of a shape.
struct ParamInfo {
  std::string name;           ///< key in the spec
  std::string default_value;  ///< as it would be written in a spec
  std::string doc;            ///< meaning and allowed range
};

/// What `spacewalk shapes` prints about a shape.
struct ShapeInfo {
  std::string name;               ///< name in a spec ("torus")
  std::string description;        ///< the parametrisation / construction, with its analytic data
  int N = 3;                      ///< ambient dimension
  int K = 2;                      ///< simplex dimension (1 curve, 2 surface, 3 3-manifold)
  bool closed = true;             ///< no boundary
  std::vector<ParamInfo> params;  ///< every key the spec accepts, with its default
  long long expected_euler = 0;   ///< Euler characteristic at the default parameters
  bool orientable = true;         ///< whether the shape is orientable
};

/// All built-in shapes, in display order.
/// \return the catalogue (one static list)
const std::vector<ShapeInfo>& list_shapes();

/// The entry of shape `name` (no parameters), or nullptr.
/// \param name  a shape's name
/// \return its entry in list_shapes(), or nullptr for an unknown name
const ShapeInfo* find_shape(const std::string& name);

/// True when `spec` names a built-in shape ("torus" or "torus:R=2,r=0.5,res=64x32"); only
/// the name is checked, not the parameters.
/// \param spec  a mesh name from a command line
/// \return whether the part before ':' is a built-in shape's name
bool is_shape_spec(const std::string& spec);

/// Generate a shape.
/// \param spec  `NAME` or `NAME:key=value,...`
/// \return raw mesh (name = spec), ready for SimplicialComplex::build without welding
/// \throw ArgumentError naming the shape and the bad key/value: unknown shape, unknown or
///        repeated key, non-numeric value, value out of range, or a resolution whose
///        simplex count would exceed kMaxSimplices.
MeshData make_shape(const std::string& spec);

}  // namespace sw::shapes
