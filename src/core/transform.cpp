// SPDX-License-Identifier: MIT
#include "core/transform.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

#include "core/error.h"

namespace hx {

Transform3 makeTransform(const Quaternion& q_A_B, const Vector3& p_A_B) {
  Transform3 T_A_B = Transform3::Identity();
  T_A_B.linear() = q_A_B.normalized().toRotationMatrix();
  T_A_B.translation() = p_A_B;
  return T_A_B;
}

Transform3 makeTransform(const Matrix3& R_A_B, const Vector3& p_A_B) {
  if (!isRotation(R_A_B, 1e-6)) {
    throwInvalidArgument("hx::makeTransform()", "expected a rotation matrix (orthonormal, det +1), got det " +
                                                    std::to_string(R_A_B.determinant()));
  }
  Transform3 T_A_B = Transform3::Identity();
  T_A_B.linear() = R_A_B;
  T_A_B.translation() = p_A_B;
  return T_A_B;
}

bool isRotation(const Matrix3& R, double tolerance) {
  if (!R.allFinite()) return false;
  const double orthogonality = (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff();
  return orthogonality <= tolerance && std::abs(R.determinant() - 1.0) <= tolerance;
}

Matrix3 skew(const Vector3& v) {
  Matrix3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Transform3 interpolate(const Transform3& T_A_B0, const Transform3& T_A_B1, double s) {
  const Quaternion q0(T_A_B0.rotation());
  Quaternion q1(T_A_B1.rotation());
  if (q0.dot(q1) < 0.0) q1.coeffs() = -q1.coeffs();
  // slerp() is only defined for s in [0, 1]; for extrapolation scale the relative angle.
  const Eigen::AngleAxisd relative(q0.conjugate() * q1);
  const Quaternion q_s = q0 * Quaternion(Eigen::AngleAxisd(relative.angle() * s, relative.axis()));
  const Vector3 p_s = (1.0 - s) * T_A_B0.translation() + s * T_A_B1.translation();
  return makeTransform(q_s, p_s);
}

Vector6 twistOf(const Transform3& T_A_B) {
  const Eigen::AngleAxisd turn(T_A_B.rotation());
  Vector6 twist;
  twist << turn.angle() * turn.axis(), T_A_B.translation();
  return twist;
}

double rotationDistance(const Transform3& T_A_B0, const Transform3& T_A_B1) {
  const Quaternion q0(T_A_B0.rotation());
  const Quaternion q1(T_A_B1.rotation());
  return q0.angularDistance(q1);
}

Quaternion averageRotation(std::span<const Quaternion> rotations, std::span<const double> weights) {
  constexpr const char* kWhere = "hx::averageRotation()";
  if (rotations.size() != weights.size()) {
    throwInvalidArgument(
        kWhere, expectedGot(std::to_string(rotations.size()) + " weights", std::to_string(weights.size())));
  }
  Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
  double total = 0.0;
  for (std::size_t i = 0; i < rotations.size(); ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0) {
      throwInvalidArgument(kWhere, "expected finite non-negative weights, got " + std::to_string(weights[i]) +
                                       " at index " + std::to_string(i));
    }
    const Eigen::Vector4d q = rotations[i].normalized().coeffs();
    scatter += weights[i] * q * q.transpose();
    total += weights[i];
  }
  if (total <= 0.0) throwInvalidArgument(kWhere, "expected at least one positive weight, got none");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(scatter);
  const Eigen::Vector4d best = solver.eigenvectors().col(3);  // eigenvalues ascend
  Quaternion mean;
  mean.coeffs() = best;
  if (mean.w() < 0.0) mean.coeffs() = -mean.coeffs();
  return mean.normalized();
}

}  // namespace hx
