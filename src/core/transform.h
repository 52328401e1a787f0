// SPDX-License-Identifier: MIT
/// @file Rigid transforms, named by their frames.
///
/// `T_world_band` is the pose of the band frame in the world frame: it maps band
/// coordinates to world coordinates, `p_world = T_world_band * p_band`. Products chain with
/// neighbouring frame names cancelling: `T_world_wrist = T_world_band * T_band_wrist`.
/// Translations are in metres.
#pragma once

#include <Eigen/Geometry>

#include <span>

namespace hx {

using Transform3 = Eigen::Isometry3d;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Quaternion = Eigen::Quaterniond;
/// A small twist (rotation vector, then translation) and its covariance.
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// A 3-D normal's 95 % region is the ellipsoid x' C^-1 x <= this (chi-square, 3 degrees of freedom).
inline constexpr double kChiSquare3Dof95 = 7.8147;
/// A pose's (6 degrees of freedom) 95 % region: x' C^-1 x <= this.
inline constexpr double kChiSquare6Dof95 = 12.592;

/// The matrix of the cross product with `v`: skew(v) * u = v x u.
Matrix3 skew(const Vector3& v);

/// The transform with rotation `q_A_B` and translation `p_A_B` (metres).
Transform3 makeTransform(const Quaternion& q_A_B, const Vector3& p_A_B);
/// The transform with rotation matrix `R_A_B` and translation `p_A_B` (metres).
/// @throws std::invalid_argument when R_A_B is not a rotation (see isRotation()).
Transform3 makeTransform(const Matrix3& R_A_B, const Vector3& p_A_B);

/// True when R is orthonormal with determinant +1, to within `tolerance` per entry of
/// R^T R - I and of det(R) - 1.
bool isRotation(const Matrix3& R, double tolerance = 1e-6);

/// The pose a fraction `s` of the way from T_A_B0 to T_A_B1: linear in position, spherical
/// (slerp, shortest arc) in rotation. s = 0 gives T_A_B0, s = 1 gives T_A_B1; values
/// outside [0, 1] extrapolate the position and the rotation at the same rate.
Transform3 interpolate(const Transform3& T_A_B0, const Transform3& T_A_B1, double s);

/// The twist that moves frame A onto frame B (rotation vector, angle times axis, then
/// translation): small for a small relative pose T_A_B, as an error or a step is.
Vector6 twistOf(const Transform3& T_A_B);

/// The angle of the relative rotation between two poses, in radians, in [0, pi].
double rotationDistance(const Transform3& T_A_B0, const Transform3& T_A_B1);

/// The weighted mean of unit quaternions: the eigenvector of largest eigenvalue of
/// sum w_i q_i q_i^T (Markley et al. 2007). It is invariant to the sign of each q_i, which
/// a component-wise average is not. The weights need not sum to one.
/// @throws std::invalid_argument when the sizes differ, a weight is negative or not
///         finite, or all weights are zero.
Quaternion averageRotation(std::span<const Quaternion> rotations, std::span<const double> weights);

}  // namespace hx
