#pragma once
/// \file linalg.hpp
/// Dense linear-algebra vocabulary (Eigen, double precision, runtime dimension N).
#include <Eigen/Dense>

namespace sw {

using Vec = Eigen::VectorXd;  ///< a point or vector in R^N
using Mat = Eigen::MatrixXd;  ///< N×N (or general) matrix
using Vec2 =
    Eigen::Vector2d;  ///< a point or vector of the plane (a facet's layout, a screen position)
using Vec3 = Eigen::Vector3d;  ///< a point or vector of R^3 (the 3D projection volume)
using Vec4 = Eigen::Vector4d;  ///< a point or vector of R^4 (homogeneous or 4D coordinates)
using Mat3 = Eigen::Matrix3d;  ///< 3×3 matrix
using Mat4 = Eigen::Matrix4d;  ///< 4×4 matrix (a homogeneous transform)
using Index = int;             ///< vertex / simplex index (meshes up to 2^31-1 simplices)

/// Largest |Q Qᵀ - I| entry: how far Q is from orthonormal.
/// \param q  a matrix whose rows should be orthonormal
/// \return the largest absolute entry of Q Qᵀ − I (0 for exactly orthonormal rows)
inline double orthonormality_error(const Mat& q) {
  return (q * q.transpose() - Mat::Identity(q.rows(), q.rows())).cwiseAbs().maxCoeff();
}

/// Re-orthonormalise the rows of q in place (modified Gram–Schmidt, twice for stability).
/// \param q  changed in place; its rows come out orthonormal, each as close to its old direction
///           as Gram–Schmidt keeps it (the first row keeps its direction)
/// \pre the rows of q are linearly independent (a dependent row does not come out a unit vector)
inline void orthonormalize_rows(Mat& q) {
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < q.rows(); ++i) {
      for (int j = 0; j < i; ++j) q.row(i) -= q.row(i).dot(q.row(j)) * q.row(j);
      q.row(i).normalize();
    }
}

}  // namespace sw
