// SPDX-License-Identifier: MIT
#include "hand/urdf_hand.h"

#include <deque>
#include <urdf_parser/urdf_parser.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_text.h"

namespace hx::hand {

namespace {

std::string xyzText(const Vector3& v) {
  return exactText(v.x()) + " " + exactText(v.y()) + " " + exactText(v.z());
}

// URDF's fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
Vector3 rollPitchYaw(const Matrix3& R) {
  const Vector3 ypr = R.eulerAngles(2, 1, 0);
  return {ypr[2], ypr[1], ypr[0]};
}

Transform3 transformOf(const urdf::Pose& pose) {
  return makeTransform(
      Quaternion(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z).normalized(),
      Vector3(pose.position.x, pose.position.y, pose.position.z));
}

}  // namespace

std::string handModelUrdf(const HandModel& model, const std::string& robot_name) {
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"" + robot_name + "\">\n";
  urdf += "  <!-- Written by Haptic Explorer. Metres and radians. Fingertip links:";
  for (Finger finger : kAllFingers)
    urdf += std::string(" ") + fingerName(finger) + "=" + model.frames()[model.fingertipFrame(finger)].name;
  urdf +=
      ". URDF requires an effort and a velocity limit on every revolute joint; this model has "
      "neither, so both are 1. -->\n";
  for (const Frame& frame : model.frames()) urdf += "  <link name=\"" + frame.name + "\"/>\n";
  for (const Frame& frame : model.frames()) {
    if (frame.parent < 0) continue;
    const bool moves = frame.joint >= 0;
    const std::string name = moves ? model.joints()[frame.joint].name : frame.name + "_fixed";
    urdf += "  <joint name=\"" + name + "\" type=\"" + (moves ? "revolute" : "fixed") + "\">\n";
    urdf += "    <parent link=\"" + model.frames()[frame.parent].name + "\"/>\n";
    urdf += "    <child link=\"" + frame.name + "\"/>\n";
    urdf += "    <origin xyz=\"" + xyzText(frame.offset.translation()) + "\" rpy=\"" +
            xyzText(rollPitchYaw(frame.offset.linear())) + "\"/>\n";
    if (moves) {
      const Joint& joint = model.joints()[frame.joint];
      urdf += "    <axis xyz=\"" + xyzText(joint.axis) + "\"/>\n";
      urdf += "    <limit lower=\"" + exactText(joint.lower_rad) + "\" upper=\"" +
              exactText(joint.upper_rad) + "\" effort=\"1\" velocity=\"1\"/>\n";
      if (joint.mimic) {
        urdf += "    <mimic joint=\"" + model.joints()[joint.mimic->joint].name + "\" multiplier=\"" +
                exactText(joint.mimic->multiplier) + "\" offset=\"" + exactText(joint.mimic->offset_rad) +
                "\"/>\n";
      }
    }
    urdf += "  </joint>\n";
  }
  return urdf + "</robot>\n";
}

HandModel readUrdfHand(const std::filesystem::path& file,
                       const std::array<std::string, kFingerCount>& tip_links) {
  const urdf::ModelInterfaceSharedPtr robot = urdf::parseURDF(readFile(file));
  if (!robot)
    throw FileError({file, {}, {}}, "is not a URDF robot that urdfdom can read (see the lines above)");
  std::vector<Frame> frames;
  std::vector<Joint> joints;
  std::vector<std::pair<int, urdf::JointMimicSharedPtr>> mimics;  // each joint that follows another
  // Breadth first from the root: every parent before its children.
  std::deque<std::pair<urdf::LinkConstSharedPtr, int>> pending{{robot->getRoot(), -1}};
  while (!pending.empty()) {
    const auto [link, parent] = pending.front();
    pending.pop_front();
    Frame frame;
    frame.name = link->name;
    frame.parent = parent;
    if (const urdf::JointConstSharedPtr& joint = link->parent_joint) {
      frame.offset = transformOf(joint->parent_to_joint_origin_transform);
      switch (joint->type) {
        case urdf::Joint::FIXED:
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS: {
          Joint revolute;
          revolute.name = joint->name;
          revolute.axis = Vector3(joint->axis.x, joint->axis.y, joint->axis.z).normalized();
          if (joint->type == urdf::Joint::REVOLUTE && joint->limits) {
            revolute.lower_rad = joint->limits->lower;
            revolute.upper_rad = joint->limits->upper;
          }
          if (joint->mimic) mimics.emplace_back(static_cast<int>(joints.size()), joint->mimic);
          frame.joint = static_cast<int>(joints.size());
          joints.push_back(revolute);
          break;
        }
        default:
          throw FileError({file, {}, {}},
                          "the joint '" + joint->name +
                              "' is prismatic, planar or floating; a hand's joints are revolute, "
                              "continuous or fixed");
      }
    }
    const int index = static_cast<int>(frames.size());
    frames.push_back(frame);
    for (const urdf::LinkSharedPtr& child : link->child_links) pending.emplace_back(child, index);
  }
  for (const auto& [follower, rule] : mimics) {
    Joint& joint = joints[static_cast<std::size_t>(follower)];
    const urdf::JointMimicSharedPtr& mimic = rule;  // a lambda may not capture a structured binding
    const auto master = std::find_if(joints.begin(), joints.end(),
                                     [&](const Joint& other) { return other.name == mimic->joint_name; });
    if (master == joints.end() || master->name == joint.name) {
      throw FileError({file, {}, {}}, "the joint '" + joint.name + "' mimics '" + mimic->joint_name +
                                          "', which is no other revolute joint");
    }
    joint.mimic = JointMimic{static_cast<int>(master - joints.begin()), mimic->multiplier, mimic->offset};
  }
  std::array<int, kFingerCount> tips{};
  for (Finger finger : kAllFingers) {
    const std::string& name = tip_links[static_cast<int>(finger)];
    const auto at =
        std::find_if(frames.begin(), frames.end(), [&](const Frame& f) { return f.name == name; });
    if (at == frames.end()) {
      throw FileError({file, {}, {}},
                      std::string("has no link '") + name + "' for the " + fingerName(finger) + " fingertip");
    }
    tips[static_cast<int>(finger)] = static_cast<int>(at - frames.begin());
  }
  JointVector flat = JointVector::Zero(static_cast<Eigen::Index>(joints.size()));
  JointVector fist(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    flat[static_cast<Eigen::Index>(j)] = std::clamp(0.0, joints[j].lower_rad, joints[j].upper_rad);
    fist[static_cast<Eigen::Index>(j)] = joints[j].upper_rad;
  }
  return HandModel(std::move(frames), std::move(joints), tips, {{"flat", flat}, {"fist", fist}});
}

}  // namespace hx::hand
