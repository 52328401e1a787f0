// SPDX-License-Identifier: MIT
#include "vision/pose_filter.h"

#include <Eigen/Cholesky>

namespace hx::vision {

FilteredPose PoseFilter::restart(Timestamp time, const Transform3& T_left_band, const Matrix6& covariance) {
  State state{time, T_left_band, Vector6::Zero(), Matrix12::Zero()};
  state.covariance.topLeftCorner<6, 6>() = covariance;
  // Nothing is known of the motion yet: a velocity of about what a hand does in a second.
  state.covariance.bottomRightCorner<6, 6>().diagonal()
      << Vector3::Constant(std::pow(options_.angular_acceleration_sd, 2)),
      Vector3::Constant(std::pow(options_.linear_acceleration_sd, 2));
  state_ = state;
  return {T_left_band, covariance, true};
}

FilteredPose PoseFilter::update(Timestamp time, const Transform3& T_left_band, const Matrix6& covariance) {
  if (!state_) return restart(time, T_left_band, covariance);
  const double dt = std::chrono::duration<double>(time - state_->time).count();
  if (!(dt > 0.0) || dt > options_.max_gap_s) return restart(time, T_left_band, covariance);

  // Predict: the pose moves on by the velocity; white acceleration adds to both.
  Matrix12 F = Matrix12::Identity();
  F.topRightCorner<6, 6>() = dt * Matrix6::Identity();
  Vector6 acceleration_variance;
  acceleration_variance << Vector3::Constant(std::pow(options_.angular_acceleration_sd, 2)),
      Vector3::Constant(std::pow(options_.linear_acceleration_sd, 2));
  const Matrix6 q = acceleration_variance.asDiagonal();
  Matrix12 Q;
  Q << q * (dt * dt * dt / 3.0), q * (dt * dt / 2.0), q * (dt * dt / 2.0), q * dt;
  const Transform3 T_predicted = state_->T_left_band * fromTwist(dt * state_->velocity);
  const Matrix12 P = F * state_->covariance * F.transpose() + Q;

  // Update with the measured pose, as a twist from the prediction.
  const Vector6 innovation = twistOf(T_predicted.inverse() * T_left_band);
  const Matrix6 S = P.topLeftCorner<6, 6>() + covariance;
  const Eigen::LDLT<Matrix6> S_ldlt(S);
  if (S_ldlt.info() != Eigen::Success ||
      innovation.dot(S_ldlt.solve(innovation)) > options_.max_innovation_chi2)
    return restart(time, T_left_band, covariance);
  const Eigen::Matrix<double, 12, 6> K = S_ldlt.solve(P.leftCols<6>().transpose()).transpose();
  const Vector12 correction = K * innovation;
  Matrix12 P_updated = P - K * P.topRows<6>();
  P_updated = 0.5 * (P_updated + P_updated.transpose()).eval();

  state_->time = time;
  state_->T_left_band = T_predicted * fromTwist(correction.head<6>());
  state_->velocity += correction.tail<6>();
  state_->covariance = P_updated;
  return {state_->T_left_band, P_updated.topLeftCorner<6, 6>(), false};
}

}  // namespace hx::vision
