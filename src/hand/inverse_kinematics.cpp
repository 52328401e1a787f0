// SPDX-License-Identifier: MIT
#include "hand/inverse_kinematics.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "hand/kinematics.h"

namespace hx::hand {

std::vector<int> fingerChainJoints(const HandModel& model, Finger finger) {
  std::vector<int> joints;
  for (int frame = model.fingertipFrame(finger); frame >= 0; frame = model.frames()[frame].parent) {
    const int joint = model.frames()[frame].joint;
    if (joint >= 0 && !model.joints()[joint].mimic) joints.push_back(joint);
  }
  std::reverse(joints.begin(), joints.end());
  return joints;
}

JointVector reachFingertip(const HandModel& model, Finger finger, const Vector3& p_wrist_target,
                           const JointVector& start, const std::vector<int>& joints) {
  JointVector theta = start;
  const int tip = model.fingertipFrame(finger);
  HX_ASSERT(tip >= 0, "reachFingertip(): the hand has no such finger");
  std::vector<Transform3> frames;
  const auto tipOf = [&](const JointVector& q) {
    forwardKinematics(model, q, frames);
    return Vector3(frames[tip].translation());
  };
  const int k = static_cast<int>(joints.size());
  const auto cost = [&](const JointVector& q, const Vector3& p_tip, double pull) {
    double departure = 0.0;
    for (int j : joints) departure += std::pow(q[j] - start[j], 2);
    return (p_tip - p_wrist_target).squaredNorm() + pull * pull * departure;
  };
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Vector3 p = tipOf(theta);
    const Vector3 r = p - p_wrist_target;
    if (r.norm() < 1e-6) break;
    const double pull = iteration < 8 ? 0.02 : 1e-4;  // metres per radian of departure from the start
    Eigen::MatrixXd J(3, k);
    for (int c = 0; c < k; ++c) {
      JointVector q = theta;
      q[joints[c]] += 1e-6;
      J.col(c) = (tipOf(q) - p) / 1e-6;
    }
    Eigen::MatrixXd H = J.transpose() * J + pull * pull * Eigen::MatrixXd::Identity(k, k);
    Eigen::VectorXd g = J.transpose() * r;
    for (int c = 0; c < k; ++c) g[c] += pull * pull * (theta[joints[c]] - start[joints[c]]);
    Eigen::VectorXd step = -H.ldlt().solve(g);
    // A step the limits cut short, or too long for the joints' curvature, can make things
    // worse: then halve it, a few times at most, and stop when nothing helps.
    const double before = cost(theta, p, pull);
    JointVector next = theta;
    for (int halving = 0; halving < 6; ++halving) {
      next = theta;
      for (int c = 0; c < k; ++c) next[joints[c]] += step[c];
      next = model.clampToLimits(next);
      if (cost(next, tipOf(next), pull) <= before) break;
      step *= 0.5;
      next = theta;
    }
    if (next == theta) {
      if (iteration >= 8) break;
      iteration = 7;  // settled where the pull holds it: let go
      continue;
    }
    theta = next;
  }
  return theta;
}

}  // namespace hx::hand
