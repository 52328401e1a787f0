// SPDX-License-Identifier: MIT
#include "shape/radial_jacobian.h"

#include <cmath>

namespace hx::shape {
namespace {

/// SO(3)'s right Jacobian: R(w + dw) = R(w) Exp(J_r(w) dw) to first order.
Matrix3 rightJacobian(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  const Matrix3 W = skew(w);
  double a, b;  // (1 - cos t) / t^2 and (t - sin t) / t^3, by their series near 0
  if (theta2 < 1e-8) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    const double theta = std::sqrt(theta2);
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  return Matrix3::Identity() - a * W + b * W * W;
}

}  // namespace

ShapeMove::ShapeMove(const double* pose) : shift(pose[3], pose[4], pose[5]) {
  const Vector3 turn(pose[0], pose[1], pose[2]);
  const double angle = turn.norm();
  R = angle > 0.0 ? Eigen::AngleAxisd(angle, turn / angle).toRotationMatrix() : Matrix3::Identity();
  J_right_transposed = rightJacobian(turn).transpose();
}

double radialDistanceAndJacobian(const Vector3& p_old, const double* shape, const ShapeMove& move,
                                 double* d_shape, double* d_pose) {
  const Vector3 q = move.R.transpose() * (p_old - move.shift);

  // radialDistanceInFrame() step by step, keeping what its derivatives need.
  const double floor_squared = 1e-24;
  const double a1 = shape[0], a2 = shape[1], a3 = shape[2], e1 = shape[3], e2 = shape[4];
  const Vector3 q2_floored = q.cwiseProduct(q).array() + floor_squared;
  const double ax = 2.0 / e2 * (0.5 * std::log(q2_floored.x()) - std::log(a1));
  const double ay = 2.0 / e2 * (0.5 * std::log(q2_floored.y()) - std::log(a2));
  const double az = 2.0 / e1 * (0.5 * std::log(q2_floored.z()) - std::log(a3));
  const double xy_larger = std::max(ax, ay);
  const double s = xy_larger + std::log(std::exp(ax - xy_larger) + std::exp(ay - xy_larger));
  const double b = e2 / e1 * s;
  const double larger = std::max(b, az);
  const double log_f = larger + std::log(std::exp(b - larger) + std::exp(az - larger));
  const double radius = std::sqrt(q.squaredNorm() + floor_squared);
  const double g = std::exp(-e1 / 2.0 * log_f);  // F^(-e1/2): 1 on the surface
  const double distance = radius * (1.0 - g);
  if (d_shape == nullptr && d_pose == nullptr) return distance;

  // The shares of each term in the log-sum-exps: wx + wy = 1, u + v = 1.
  const double wx = std::exp(ax - s), wy = std::exp(ay - s);
  const double u = std::exp(b - log_f), v = std::exp(az - log_f);
  const double by_log_f = radius * g * e1 / 2.0;  // d distance / d log F
  if (d_shape != nullptr) {
    d_shape[0] = by_log_f * (-2.0 * u * wx / (e1 * a1));
    d_shape[1] = by_log_f * (-2.0 * u * wy / (e1 * a2));
    d_shape[2] = by_log_f * (-2.0 * v / (e1 * a3));
    // e1 also scales the power that takes F to the surface.
    d_shape[3] = radius * g * log_f / 2.0 + by_log_f * (-(u * b + v * az) / e1);
    d_shape[4] = by_log_f * (u * (s - wx * ax - wy * ay) / e1);
  }
  if (d_pose != nullptr) {
    const Vector3 d_log_f_by_q(2.0 * u * wx * q.x() / (e1 * q2_floored.x()),
                               2.0 * u * wy * q.y() / (e1 * q2_floored.y()),
                               2.0 * v * q.z() / (e1 * q2_floored.z()));
    const Vector3 by_q = q / radius * (1.0 - g) + by_log_f * d_log_f_by_q;
    // q = R^T (p - shift): dq/dturn = [q]x J_r(turn), dq/dshift = -R^T.
    const Vector3 by_turn = move.J_right_transposed * by_q.cross(q);
    const Vector3 by_shift = -(move.R * by_q);
    for (int i = 0; i < 3; ++i) {
      d_pose[i] = by_turn[i];
      d_pose[3 + i] = by_shift[i];
    }
  }
  return distance;
}

}  // namespace hx::shape
