#pragma once
/// \file linalg.hpp
/// Dense linear-algebra vocabulary (Eigen, double precision, runtime dimension N).
#include <Eigen/Dense>

namespace sw {

using Vec = Eigen::VectorXd;  ///< a point or vector in R^N
using Mat = Eigen::MatrixXd;  ///< N×N (or general) matrix
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Index = int;  ///< vertex / simplex index (meshes up to 2^31-1 simplices)

/// Largest |Q Qᵀ - I| entry: how far Q is from orthonormal.
inline double orthonormality_error(const Mat& q) {
  return (q * q.transpose() - Mat::Identity(q.rows(), q.rows())).cwiseAbs().maxCoeff();
}

/// Re-orthonormalise the rows of q in place (modified Gram–Schmidt, twice for stability).
inline void orthonormalize_rows(Mat& q) {
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < q.rows(); ++i) {
      for (int j = 0; j < i; ++j) q.row(i) -= q.row(i).dot(q.row(j)) * q.row(j);
      q.row(i).normalize();
    }
}

}  // namespace sw
