#pragma once
/// \file spacewalk.hpp
/// The whole geometry library in one include: the vocabulary (core), simplicial complexes and
/// their topology (mesh), file formats (io), the built-in manifolds (shapes), the walker
/// (walk) and open_mesh(). What the `spacewalk::spacewalk` CMake target and the `spacewalk`
/// pkg-config package link. The haptic devices (spacewalk::haptics), the renderer and the
/// viewer (the GUI component) have their own headers.
#include <spacewalk/core/atomic_file.hpp>
#include <spacewalk/core/axes.hpp>
#include <spacewalk/core/error.hpp>
#include <spacewalk/core/frame.hpp>
#include <spacewalk/core/linalg.hpp>
#include <spacewalk/core/memory.hpp>
#include <spacewalk/core/number_text.hpp>
#include <spacewalk/core/parallel.hpp>
#include <spacewalk/core/path_arrays.hpp>
#include <spacewalk/core/point_array.hpp>
#include <spacewalk/core/read_file.hpp>
#include <spacewalk/core/suggest.hpp>
#include <spacewalk/core/tolerances.hpp>
#include <spacewalk/core/words.hpp>
#include <spacewalk/io/field.hpp>
#include <spacewalk/io/geomview.hpp>
#include <spacewalk/io/gmsh.hpp>
#include <spacewalk/io/info_json.hpp>
#include <spacewalk/io/io.hpp>
#include <spacewalk/io/medit.hpp>
#include <spacewalk/io/npz.hpp>
#include <spacewalk/io/obj.hpp>
#include <spacewalk/io/output.hpp>
#include <spacewalk/io/paths.hpp>
#include <spacewalk/io/ply.hpp>
#include <spacewalk/io/stl.hpp>
#include <spacewalk/io/swc.hpp>
#include <spacewalk/io/tetgen.hpp>
#include <spacewalk/io/vtk.hpp>
#include <spacewalk/io/vtu.hpp>
#include <spacewalk/mesh/bounds.hpp>
#include <spacewalk/mesh/complex.hpp>
#include <spacewalk/mesh/kuhn.hpp>
#include <spacewalk/mesh/topology.hpp>
#include <spacewalk/open.hpp>
#include <spacewalk/shapes/grid.hpp>
#include <spacewalk/shapes/params.hpp>
#include <spacewalk/shapes/projective.hpp>
#include <spacewalk/shapes/shapes.hpp>
#include <spacewalk/shapes/shapes_json.hpp>
#include <spacewalk/shapes/subdivide.hpp>
#include <spacewalk/version.hpp>
#include <spacewalk/walk/budget.hpp>
#include <spacewalk/walk/bulk.hpp>
#include <spacewalk/walk/cancel.hpp>
#include <spacewalk/walk/curve.hpp>
#include <spacewalk/walk/face_record.hpp>
#include <spacewalk/walk/frames.hpp>
#include <spacewalk/walk/locate.hpp>
#include <spacewalk/walk/mesh_record.hpp>
#include <spacewalk/walk/result_json.hpp>
#include <spacewalk/walk/rolling_ball.hpp>
#include <spacewalk/walk/rotation.hpp>
#include <spacewalk/walk/surface.hpp>
#include <spacewalk/walk/trace.hpp>
#include <spacewalk/walk/vertex_frames.hpp>
#include <spacewalk/walk/vocabulary.hpp>
#include <spacewalk/walk/volume.hpp>
#include <spacewalk/walk/walkable.hpp>
#include <spacewalk/walk/walker.hpp>
#include <spacewalk/walk/words.hpp>
