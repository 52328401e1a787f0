// SPDX-License-Identifier: MIT
#include "hand/kinematics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "hand/inverse_kinematics.h"

namespace hx::hand {

namespace {

void checkTheta(const HandModel& model, const JointVector& theta, const char* where) {
  if (theta.size() != model.dof()) {
    throwInvalidArgument(
        where, expectedGot(std::to_string(model.dof()) + " joint angles", std::to_string(theta.size())));
  }
  if (!theta.allFinite()) {
    for (int j = 0; j < theta.size(); ++j) {
      if (!std::isfinite(theta[j])) {
        throwInvalidArgument(where, "expected finite joint angles, got " + std::to_string(theta[j]) +
                                        " for '" + model.joints()[j].name + "'");
      }
    }
  }
}

// Rodrigues' formula for a unit axis: cheaper than going through Eigen::AngleAxis.
Matrix3 rotationAbout(const Vector3& axis, double angle) {
  const double s = std::sin(angle);
  const double c = std::cos(angle);
  const double t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Matrix3 R;
  R << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return R;
}

// R * R(axis, angle), exploiting that hand joints turn about a unit axis of their frame:
// then only two columns of R change.
Matrix3 rotateAboutAxis(const Matrix3& R, const Vector3& axis, double angle) {
  const double s = std::sin(angle);
  const double c = std::cos(angle);
  Matrix3 result = R;
  if (axis.x() == 1.0) {
    result.col(1) = c * R.col(1) + s * R.col(2);
    result.col(2) = c * R.col(2) - s * R.col(1);
  } else if (axis.y() == 1.0) {
    result.col(0) = c * R.col(0) - s * R.col(2);
    result.col(2) = s * R.col(0) + c * R.col(2);
  } else if (axis.z() == 1.0) {
    result.col(0) = c * R.col(0) + s * R.col(1);
    result.col(1) = c * R.col(1) - s * R.col(0);
  } else {
    result = R * rotationAbout(axis, angle);
  }
  return result;
}

}  // namespace

void forwardKinematics(const HandModel& model, const JointVector& theta,
                       std::vector<Transform3>& T_wrist_frames) {
  checkTheta(model, theta, "hx::hand::forwardKinematics()");
  const std::vector<Frame>& frames = model.frames();
  const std::vector<Joint>& joints = model.joints();
  T_wrist_frames.resize(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& frame = frames[i];
    Matrix3 R_parent_frame = frame.offset.linear();
    if (frame.joint >= 0) {
      const Joint& joint = joints[frame.joint];
      const double angle = joint.mimic
                               ? joint.mimic->multiplier * theta[joint.mimic->joint] + joint.mimic->offset_rad
                               : theta[frame.joint];
      R_parent_frame = rotateAboutAxis(frame.offset.linear(), joint.axis, angle);
    }
    Transform3& T_wrist_frame = T_wrist_frames[i];
    if (frame.parent < 0) {
      T_wrist_frame.linear() = R_parent_frame;
      T_wrist_frame.translation() = frame.offset.translation();
    } else {
      // Parents come before children (HandModel checks), so the parent is already done.
      const Transform3& T_wrist_parent = T_wrist_frames[frame.parent];
      T_wrist_frame.linear().noalias() = T_wrist_parent.linear() * R_parent_frame;
      T_wrist_frame.translation().noalias() = T_wrist_parent.linear() * frame.offset.translation();
      T_wrist_frame.translation() += T_wrist_parent.translation();
    }
  }
}

std::vector<Transform3> forwardKinematics(const HandModel& model, const JointVector& theta) {
  std::vector<Transform3> T_wrist_frames;
  forwardKinematics(model, theta, T_wrist_frames);
  return T_wrist_frames;
}

std::array<Transform3, kFingerCount> fingertipPoses(const HandModel& model, const JointVector& theta) {
  const std::vector<Transform3> T_wrist_frames = forwardKinematics(model, theta);
  std::array<Transform3, kFingerCount> T_wrist_tips;
  for (Finger finger : kAllFingers) {
    Transform3& T_wrist_tip = T_wrist_tips[static_cast<int>(finger)];
    if (model.hasFinger(finger))
      T_wrist_tip = T_wrist_frames[model.fingertipFrame(finger)];
    else
      T_wrist_tip.matrix().setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  return T_wrist_tips;
}

Vector3 padDirection(const HandModel& model, const JointVector& theta, Finger finger) {
  if (!model.hasFinger(finger)) return Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
  const std::vector<int> chain = fingerChainJoints(model, finger);
  const int f = static_cast<int>(finger);
  if (chain.empty()) return Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
  // A small turn of the last joint, in both directions: the tip's velocity, to second order.
  constexpr double kStep_rad = 1e-5;
  JointVector bent = theta, straightened = theta;
  bent[chain.back()] += kStep_rad;
  straightened[chain.back()] -= kStep_rad;
  const Vector3 moved =
      fingertipPoses(model, bent)[f].translation() - fingertipPoses(model, straightened)[f].translation();
  return moved.normalized();
}

Vector3 fingertipDirection(const HandModel& model, const JointVector& theta, Finger finger) {
  Vector3 unknown = Vector3::Constant(std::numeric_limits<double>::quiet_NaN());
  if (!model.hasFinger(finger)) return unknown;
  const std::vector<int> chain = fingerChainJoints(model, finger);
  if (chain.empty()) return unknown;
  const std::vector<Transform3> T_wrist_frames = forwardKinematics(model, theta);
  for (std::size_t frame = 0; frame < model.frames().size(); ++frame) {
    if (model.frames()[frame].joint != chain.back()) continue;
    return (T_wrist_frames[static_cast<std::size_t>(model.fingertipFrame(finger))].translation() -
            T_wrist_frames[frame].translation())
        .normalized();
  }
  return unknown;
}

std::array<Transform3, kFingerCount> fingertipPosesInWorld(const HandModel& model, const JointVector& theta,
                                                           const Transform3& T_world_band,
                                                           const Transform3& T_band_wrist) {
  const Transform3 T_world_wrist = T_world_band * T_band_wrist;
  std::array<Transform3, kFingerCount> T_world_tips = fingertipPoses(model, theta);
  for (Transform3& T_tip : T_world_tips) T_tip = T_world_wrist * T_tip;
  return T_world_tips;
}

Transform3 bandMountOf(const HandModel& model) {
  const auto flat = fingertipPoses(model, model.configuration("flat"));
  const auto fist = fingertipPoses(model, model.configuration("fist"));
  const std::vector<Finger>& fingers = model.fingers();
  constexpr std::array kPointingOrder{Finger::kMiddle, Finger::kIndex, Finger::kRing, Finger::kLittle,
                                      Finger::kThumb};
  const auto pointing =
      std::ranges::find_if(kPointingOrder, [&](Finger finger) { return model.hasFinger(finger); });
  const int along = static_cast<int>(*pointing);
  const Vector3 x = flat[along].translation().normalized();
  const auto across = [&](const Vector3& v) { return Vector3((v - v.dot(x) * x).normalized()); };
  const Vector3 palm = across(fist[along].translation() - flat[along].translation());
  Vector3 thumb_side = model.hasFinger(Finger::kThumb)
                           ? across(flat[static_cast<int>(Finger::kThumb)].translation())
                           : across(flat[static_cast<int>(fingers.front())].translation() -
                                    flat[static_cast<int>(fingers.back())].translation());
  thumb_side = (thumb_side - thumb_side.dot(palm) * palm).normalized();
  // One finger alone has no sides: its band's y is then the back of the hand's.
  if (!thumb_side.allFinite()) thumb_side = palm.cross(x);
  const Vector3 y = (thumb_side - palm).normalized();
  Matrix3 R_wrist_band;
  R_wrist_band << x, y, x.cross(y);
  return makeTransform(R_wrist_band, -0.045 * x).inverse();
}

}  // namespace hx::hand
