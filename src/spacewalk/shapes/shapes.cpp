// The table of built-in shapes: documentation, defaults and generator of each.
#include <spacewalk/core/error.hpp>
#include <spacewalk/shapes/detail/catalog.hpp>
#include <spacewalk/shapes/shapes.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace sw::shapes {
namespace {

using Generator = MeshData (*)(const Params&);

struct Entry {
  ShapeInfo info;
  Generator make;
};

ParamInfo res(std::string def, std::string doc) {
  return {"res", std::move(def), std::move(doc)};
}

const std::vector<Entry>& table() {
  static const std::vector<Entry> t = {
      // ---- surfaces in R^3 -------------------------------------------------------------
      {{"torus",
        "ring torus ((R + r cos v) cos u, (R + r cos v) sin u, r sin v), u, v in [0, 2pi), both "
        "seams glued; implicit (sqrt(x^2+y^2) - R)^2 + z^2 = r^2; Gaussian curvature "
        "cos v / (r (R + r cos v)) (paper Fig. 8)",
        3,
        2,
        true,
        {{"R", "1", "distance of the tube centre from the axis, > r"},
         {"r", "0.4", "tube radius, > 0"},
         res("120x48", "cells along u x v")},
        0,
        true},
       gen::torus},
      {{"sphere",
        "UV sphere of radius r: (r sin th cos ph, r sin th sin ph, r cos th), ph in [0, 2pi) "
        "glued, th in [0, pi] with a single vertex and a triangle fan at each pole",
        3,
        2,
        true,
        {{"r", "1", "radius, > 0"}, res("128x64", "cells along longitude x latitude (>= 3 x 2)")},
        2,
        true},
       gen::sphere},
      {{"icosphere",
        "regular icosahedron, every face cut into res^2 triangles (edgewise subdivision), "
        "vertices projected to the sphere of radius r; 20 res^2 triangles, 10 res^2 + 2 vertices",
        3,
        2,
        true,
        {{"r", "1", "radius, > 0"},
         res("32", "edge subdivisions of the icosahedron"),
         {"subdiv", "5", "alternative to res: res = 2^subdiv (0..12)"}},
        2,
        true},
       gen::icosphere},
      {{"cylinder",
        "open cylinder (r cos u, r sin u, h (t - 1/2)), u in [0, 2pi) glued, t in [0, 1]; "
        "flat, two boundary circles",
        3,
        2,
        false,
        {{"r", "1", "radius, > 0"},
         {"h", "2", "height, > 0"},
         res("96x32", "cells around x along")},
        0,
        true},
       gen::cylinder},
      {{"cone",
        "cone (r t cos u, r t sin u, h (1 - t)), apex vertex at (0, 0, h) with a triangle fan, "
        "open "
        "base circle of radius r at z = 0; a disk",
        3,
        2,
        false,
        {{"r", "1", "base radius, > 0"},
         {"h", "1.5", "height, > 0"},
         res("96x48", "cells around x apex-to-base")},
        1,
        true},
       gen::cone},
      {{"plane",
        "flat square [-size/2, size/2]^2 in z = 0 (a disk with boundary)",
        3,
        2,
        false,
        {{"size", "2", "side length, > 0"}, res("100x100", "cells along x x y")},
        1,
        true},
       gen::plane},
      {{"saddle",
        "saddle z = x^2 - y^2 over [-size/2, size/2]^2: Gaussian curvature "
        "-4/(1 + 4x^2 + 4y^2)^2 < 0 everywhere; boundary",
        3,
        2,
        false,
        {{"size", "2", "side length of the domain, > 0"}, res("100x100", "cells along x x y")},
        1,
        true},
       gen::saddle},
      {{"klein-figure8",
        "figure-8 immersion of the Klein bottle: ((r + cos(u/2) sin v - sin(u/2) sin 2v) cos u, "
        "(...) sin u, sin(u/2) sin v + cos(u/2) sin 2v), u, v in [0, 2pi); v periodic, seam "
        "(2pi, v) ~ (0, -v) glued; non-orientable, self-intersecting in R^3",
        3,
        2,
        true,
        {{"r", "2", "radius of the centre circle, > 1.25"}, res("128x64", "cells along u x v")},
        0,
        false},
       gen::klein_figure8},
      {{"boy",
        "Boy's surface, Bryant-Kusner parametrisation in its pole-free form over the sphere: an "
        "icosphere (res^2 triangles per face) with antipodal vertices identified, p mapped by "
        "w = (p_x + i p_y)/(1 + p_z) (hemisphere p_z >= 0) to the Bryant-Kusner formula; RP^2 "
        "immersed in R^3 with one triple point",
        3,
        2,
        true,
        {res("40", "edge subdivisions of the icosahedron (10 res^2 triangles)")},
        1,
        false},
       gen::boy},
      {{"mobius",
        "Moebius strip ((R + v cos(u/2)) cos u, (R + v cos(u/2)) sin u, v sin(u/2)), u in [0, 2pi) "
        "with (2pi, v) ~ (0, -v), v in [-w, w]; one boundary circle",
        3,
        2,
        false,
        {{"R", "1", "radius of the centre circle, > 0"},
         {"w", "0.5", "half width, in (0, R)"},
         res("160x20", "cells along u x across")},
        0,
        false},
       gen::mobius},
      // ---- surfaces in R^4 -------------------------------------------------------------
      {{"clifford-torus",
        "flat Clifford torus (cos u, sin u, cos v, sin v)/sqrt 2 on the unit sphere S^3; "
        "intrinsically flat (zero angle deficit at every vertex of a uniform grid)",
        4,
        2,
        true,
        {res("96x96", "cells along u x v")},
        0,
        true},
       gen::clifford_torus},
      {{"klein-bottle",
        "Klein bottle embedded in R^4: ((a + b cos v) cos u, (a + b cos v) sin u, b sin v "
        "cos(u/2), "
        "b sin v sin(u/2)), u, v in [0, 2pi), seam (2pi, v) ~ (0, -v) glued",
        4,
        2,
        true,
        {{"a", "2", "centre circle radius, > b"},
         {"b", "1", "tube radius, > 0"},
         res("128x64", "cells along u x v")},
        0,
        false},
       gen::klein_bottle},
      {{"projective-plane",
        "real projective plane embedded in R^4 as the image of the unit sphere under "
        "(x, y, z) -> (yz, xz, xy, x^2 - y^2) (paper Fig. 10): an icosphere (res^2 triangles per "
        "face) with antipodal vertices identified. 3D views: P_alpha = (yz, xy, cos(alpha) xz + "
        "sin(alpha) (x^2 - y^2)), Steiner's Roman surface at alpha = 0, cross-cap at alpha = pi/2 "
        "(sw::shapes::projective_plane_projection)",
        4,
        2,
        true,
        {res("40", "edge subdivisions of the icosahedron (10 res^2 triangles)")},
        1,
        false},
       gen::projective_plane},
      {{"spun-trefoil",
        "Artin's spun trefoil, a knotted 2-sphere in R^4 (paper Fig. 9): the arc a = t^3 - 3t, "
        "b = (t^5 - 10t)/5, c = 4.0656 - (t^4 - 4t^2), t in [-2.2, 2.2] (c > 0 inside, c = 0 at "
        "the ends, which become the two poles) spun to (a, b, c cos th, c sin th); rows equally "
        "spaced in arc length",
        4,
        2,
        true,
        {res("64x160", "cells around (th) x along the arc (t)")},
        2,
        true},
       gen::spun_trefoil},
      {{"fermat",
        "Hanson's Fermat surface z1^n + z2^n = 1 in C^2 = R^4 (Re z1, Im z1, Re z2, Im z2): n^2 "
        "patches z1 = e^{2 pi i k1/n} cos(x+iy)^{2/n}, z2 = e^{2 pi i k2/n} sin(x+iy)^{2/n}, "
        "x in [0, pi/2], |y| <= ymax, glued along x = 0 and x = pi/2; the Fermat curve of genus "
        "(n-1)(n-2)/2 with a disk cut out around each of its n points at infinity: "
        "chi = 2n - n^2, n boundary circles (the |y| = ymax edges). Default res 72/n x 144/n",
        4,
        2,
        false,
        {{"n", "3", "degree, 2..6"},
         {"ymax", "1.5", "half height of each patch, in (0, 5]"},
         res("24x48", "cells per patch along x x y (y even); default 72/n x 144/n")},
        -3,
        true},
       gen::fermat},
      // ---- curves ----------------------------------------------------------------------
      {{"trefoil",
        "trefoil knot (sin t + 2 sin 2t, cos t - 2 cos 2t, -sin 3t), t in [0, 2pi)",
        3,
        1,
        true,
        {res("5000", "segments")},
        0,
        true},
       gen::trefoil},
      {{"torus-knot",
        "(p, q) torus knot ((R + r cos qt) cos pt, (R + r cos qt) sin pt, r sin qt), t in [0, "
        "2pi); "
        "p, q coprime",
        3,
        1,
        true,
        {{"p", "2", "turns around the axis, >= 1"},
         {"q", "3", "turns through the hole, >= 1, coprime to p"},
         {"R", "1", "torus centre radius, > r"},
         {"r", "0.4", "torus tube radius, > 0"},
         res("5000", "segments")},
        0,
        true},
       gen::torus_knot},
      {{"helix",
        "open circular helix (radius cos t, radius sin t, pitch t/(2pi)), t in [0, 2pi turns]; "
        "curvature radius/(radius^2 + (pitch/2pi)^2)",
        3,
        1,
        false,
        {{"radius", "1", "> 0"},
         {"pitch", "0.5", "rise per turn"},
         {"turns", "5", "number of turns, > 0"},
         res("5000", "segments")},
        1,
        true},
       gen::helix},
      {{"s3-curve",
        "curve on the unit sphere S^3: (cos pt, sin pt, cos qt, sin qt)/sqrt 2, t in [0, 2pi) "
        "(a (p, q) torus knot on the Clifford torus); p, q coprime",
        4,
        1,
        true,
        {{"p", "2", ">= 0"}, {"q", "3", ">= 0, coprime to p"}, res("5000", "segments")},
        0,
        true},
       gen::s3_curve},
      {{"hopf-fiber",
        "Hopf fibre(s) in S^3: (cos(th/2) e^{it}, sin(th/2) e^{i(t - ph)}) in C^2 = R^4, the "
        "great circle over the base point (sin th cos ph, sin th sin ph, cos th) of S^2; with "
        "fibers = m, the fibres over m base points at azimuths ph + 2 pi j/m (pairwise linked)",
        4,
        1,
        true,
        {{"theta", "1.5707963267948966", "polar angle of the base point, [0, pi]"},
         {"phi", "0", "azimuth of the base point"},
         {"fibers", "1", "number of fibres, 1..1000"},
         res("5000", "segments per fibre")},
        0,
        true},
       gen::hopf_fiber},
      {{"figure8-curve",
        "lemniscate of Gerono (a sin t, a sin t cos t) in R^2: a closed planar curve crossing "
        "itself at the origin",
        2,
        1,
        true,
        {{"a", "1", "size, > 0"}, res("5000", "segments")},
        0,
        true},
       gen::figure8_curve},
      {{"trochoid",
        "hypotrochoid ((R-r) cos t + d cos((R-r)t/r), (R-r) sin t - d sin((R-r)t/r)) in R^2, "
        "t in [0, 2pi r/gcd(R, r)]: closed, self-intersecting (a star for the defaults)",
        2,
        1,
        true,
        {{"R", "5", "fixed circle radius (integer)"},
         {"r", "3", "rolling circle radius (integer, < R)"},
         {"d", "5", "pen distance, > 0"},
         res("5000", "segments")},
        0,
        true},
       gen::trochoid},
      // ---- 3-manifolds -----------------------------------------------------------------
      {{"s3",
        "the 3-sphere: boundary of the tesseract [-1, 1]^4, each of its 8 cubes cut into res^3 "
        "cubes and each cube into 6 Kuhn tetrahedra (consistent across faces), pushed radially "
        "to the unit sphere; 48 res^3 tetrahedra, all vertices of norm 1",
        4,
        3,
        true,
        {res("6", "cubes per tesseract edge")},
        0,
        true},
       gen::s3},
      {{"boundary-4-simplex",
        "boundary of the regular 4-simplex inscribed in the unit S^3: 5 vertices, 5 tetrahedra "
        "(edge sqrt(5/2)); res = k subdivides each edgewise into k^3",
        4,
        3,
        true,
        {res("1", "edgewise subdivisions per edge"),
         {"sphere", "0", "1: push vertices to the unit sphere"}},
        0,
        true},
       gen::boundary_4_simplex},
      {{"16-cell",
        "boundary of the 16-cell (cross-polytope) with vertices +-e_i: 8 vertices, 16 "
        "tetrahedra (edge sqrt 2); res = k subdivides each edgewise into k^3",
        4,
        3,
        true,
        {res("1", "edgewise subdivisions per edge"),
         {"sphere", "0", "1: push vertices to the unit sphere"}},
        0,
        true},
       gen::cell16},
      {{"600-cell",
        "boundary of the regular 600-cell on the unit S^3: 120 vertices (8 of (+-1,0,0,0), 16 of "
        "(+-1/2)^4, 96 even permutations of (+-phi/2, +-1/2, +-1/(2phi), 0)), 720 edges of length "
        "1/phi, 1200 triangles, 600 tetrahedra (the 4-cliques); res = k subdivides edgewise",
        4,
        3,
        true,
        {res("1", "edgewise subdivisions per edge"),
         {"sphere", "0", "1: push vertices to the unit sphere"}},
        0,
        true},
       gen::cell600},
      {{"flat-3-torus",
        "flat 3-torus in R^6: (cos u1, sin u1, cos u2, sin u2, cos u3, sin u3)/sqrt 3 on the unit "
        "S^5, u_i in [0, 2pi) all glued; periodic cube grid, 6 Kuhn tetrahedra per cube",
        6,
        3,
        true,
        {res("16x16x16", "cubes along u1 x u2 x u3")},
        0,
        true},
       gen::flat_3_torus},
      {{"spun-3-torus",
        "spun torus T^2 x S^1 in R^4: the torus x = (R + r cos v) cos u, y = r sin v, "
        "z = d + (R + r cos v) sin u in the half-space z > 0 spun about the plane z = 0 to "
        "(x, y, z cos th, z sin th); a 3-torus, periodic cube grid, 6 Kuhn tetrahedra per cube",
        4,
        3,
        true,
        {{"R", "1", "torus centre radius, > r"},
         {"r", "0.4", "tube radius, > 0"},
         {"d", "2", "distance of the torus centre from the spin plane, > R + r"},
         res("20x10x24", "cubes along u x v x th")},
        0,
        true},
       gen::spun_3_torus},
  };
  return t;
}

const Entry* find_entry(const std::string& name) {
  for (const auto& e : table())
    if (e.info.name == name) return &e;
  return nullptr;
}

}  // namespace

const std::vector<ShapeInfo>& list_shapes() {
  static const std::vector<ShapeInfo> infos = [] {
    std::vector<ShapeInfo> v;
    for (const auto& e : table()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const ShapeInfo* find_shape(const std::string& name) {
  const Entry* e = find_entry(name);
  return e ? &e->info : nullptr;
}

bool is_shape_spec(const std::string& spec) {
  return find_entry(split_spec(spec).first) != nullptr;
}

MeshData make_shape(const std::string& spec) {
  const auto [name, args] = split_spec(spec);
  const Entry* e = find_entry(name);
  if (!e) {
    std::string names;
    for (const auto& x : table()) {
      if (!names.empty()) names += ", ";
      names += x.info.name;
    }
    throw ArgumentError(fmt::format("unknown shape '{}' (built-in shapes: {})", name, names));
  }
  Params p(e->info, args);
  MeshData d = e->make(p);
  d.name = spec;
  if (d.N != e->info.N || d.K != e->info.K)
    throw std::logic_error("shape " + name + " produced the wrong dimensions");
  return d;
}

}  // namespace sw::shapes
