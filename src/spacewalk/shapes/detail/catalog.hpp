#pragma once
/// \file catalog.hpp
/// The generator of every built-in shape (internal to the shapes module; the public entry
/// point is make_shape in shapes.hpp). Each reads its documented parameters from Params,
/// checks them and the simplex budget, and returns raw MeshData.
#include <spacewalk/shapes/params.hpp>
#include <spacewalk/shapes/subdivide.hpp>

#include <functional>
#include <vector>

namespace sw::shapes::gen {

// Surfaces in R^3 (surfaces3.cpp)
MeshData torus(const Params& p);
MeshData sphere(const Params& p);
MeshData icosphere(const Params& p);
MeshData cylinder(const Params& p);
MeshData cone(const Params& p);
MeshData plane(const Params& p);
MeshData saddle(const Params& p);
MeshData klein_figure8(const Params& p);
MeshData boy(const Params& p);
MeshData mobius(const Params& p);

// Surfaces in R^4 (surfaces4.cpp)
MeshData clifford_torus(const Params& p);
MeshData klein_bottle(const Params& p);
MeshData projective_plane(const Params& p);
MeshData spun_trefoil(const Params& p);
MeshData fermat(const Params& p);

// Curves (curves.cpp)
MeshData trefoil(const Params& p);
MeshData torus_knot(const Params& p);
MeshData helix(const Params& p);
MeshData s3_curve(const Params& p);
MeshData hopf_fiber(const Params& p);
MeshData figure8_curve(const Params& p);
MeshData trochoid(const Params& p);

// 3-manifolds (manifolds3.cpp)
MeshData s3(const Params& p);
MeshData boundary_4_simplex(const Params& p);
MeshData cell16(const Params& p);
MeshData cell600(const Params& p);
MeshData flat_3_torus(const Params& p);
MeshData spun_3_torus(const Params& p);

/// The regular icosahedron with vertices (0, ±1, ±φ) and cyclic permutations (edge 2):
/// vertex positions, the 20 faces (oriented outwards), and the antipodal vertex of each vertex.
void icosahedron(std::vector<Vec3>& vertices, std::vector<Index>& faces,
                 std::vector<Index>& antipode);

/// One face of each antipodal pair of `faces` (10 of the icosahedron's 20): a fundamental
/// domain of RP² = S²/±, to be subdivided with the antipodal identification.
std::vector<Index> antipodal_half(const std::vector<Index>& faces,
                                  const std::vector<Index>& antipode);

/// The unit-sphere point over a barycentric combination of icosahedron vertices.
Vec3 sphere_point(const std::vector<Vec3>& ico, Barycentric b);

/// RP² as the image of an even map of the unit sphere (f(−x) = f(x)): the icosahedron's
/// antipodal half, subdivided `res` times with antipodes identified, each vertex placed at
/// map(unit sphere point) in R^N. Used by `boy` (R^3) and `projective-plane` (R^4).
MeshData antipodal_sphere_image(const Params& p, int N,
                                const std::function<void(const Vec3&, double*)>& map);

}  // namespace sw::shapes::gen
