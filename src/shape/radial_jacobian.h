// SPDX-License-Identifier: MIT
/// @file The radial distance of a point to a superquadric that is turned and shifted from
/// where it was, with its derivatives by the shape's sizes and exponents and by the turn and
/// shift: one row of the fit's Jacobian, written out. The fit spends most of its time here,
/// and automatic differentiation carries eleven derivatives through every logarithm and
/// exponential of radialDistanceInFrame(), which the closed form shares.
#pragma once

#include "core/transform.h"

namespace hx::shape {

/// A move of the shape, `pose[0..2]` a turn (angle-axis) and `pose[3..5]` a shift, with what
/// every point's derivatives share: made once per evaluation, not once per point.
struct ShapeMove {
  explicit ShapeMove(const double* pose);

  Matrix3 R;                   ///< the turn
  Matrix3 J_right_transposed;  ///< SO(3)'s right Jacobian at the turn, transposed
  Vector3 shift;
};

/// The signed radial distance of `p_old` (a point in the shape's frame before the move) to a
/// superquadric of `shape` = (a1, a2, a3, e1, e2) after `move` in that frame:
/// radialDistanceInFrame() of R^T (p_old - shift). `d_shape` (5) and `d_pose` (6, by the
/// turn's and the shift's parameters), when not null, receive its derivatives.
double radialDistanceAndJacobian(const Vector3& p_old, const double* shape, const ShapeMove& move,
                                 double* d_shape, double* d_pose);

}  // namespace hx::shape
