// SPDX-License-Identifier: MIT
#include "hand/hand_model.h"

#include <cmath>
#include <set>

#include "core/error.h"

namespace hx::hand {

namespace {
constexpr const char* kWhere = "hx::hand::HandModel()";
constexpr std::array<const char*, kFingerCount> kFingerNames{"thumb", "index", "middle", "ring", "little"};
}  // namespace

const char* fingerName(Finger finger) { return kFingerNames[static_cast<int>(finger)]; }

Finger fingerFromName(const std::string& name) {
  for (Finger finger : kAllFingers) {
    if (name == fingerName(finger)) return finger;
  }
  throwInvalidArgument("hx::hand::fingerFromName()",
                       expectedGot("one of thumb, index, middle, ring, little", "'" + name + "'"));
}

HandModel::HandModel(std::vector<Frame> frames, std::vector<Joint> joints,
                     std::array<int, kFingerCount> fingertip_frames,
                     std::map<std::string, JointVector> configurations)
    : frames_(std::move(frames)),
      joints_(std::move(joints)),
      frame_of_joint_(joints_.size(), -1),
      fingertip_frames_(fingertip_frames),
      configurations_(std::move(configurations)) {
  std::set<std::string> frame_names;
  for (int i = 0; i < static_cast<int>(frames_.size()); ++i) {
    const Frame& frame = frames_[i];
    if (!frame_names.insert(frame.name).second)
      throwInvalidArgument(kWhere, "two frames are named '" + frame.name + "'");
    if (frame.parent >= i || (frame.parent < 0 && i != 0)) {
      throwInvalidArgument(
          kWhere, "frame '" + frame.name + "' must come after its parent, and only frame 0 may be the root");
    }
    if (frame.joint >= static_cast<int>(joints_.size())) {
      throwInvalidArgument(kWhere, "frame '" + frame.name + "' names joint " + std::to_string(frame.joint) +
                                       " of " + std::to_string(joints_.size()));
    }
    if (frame.joint >= 0) {
      if (frame_of_joint_[frame.joint] >= 0) {
        throwInvalidArgument(kWhere, "joint '" + joints_[frame.joint].name + "' drives two frames");
      }
      frame_of_joint_[frame.joint] = i;
    }
    if (!frame.offset.matrix().allFinite() || !isRotation(frame.offset.linear(), 1e-6)) {
      throwInvalidArgument(kWhere,
                           "frame '" + frame.name + "' has an offset that is not a finite rigid transform");
    }
  }
  std::set<std::string> joint_names;
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const Joint& joint = joints_[j];
    if (!joint_names.insert(joint.name).second)
      throwInvalidArgument(kWhere, "two joints are named '" + joint.name + "'");
    if (frame_of_joint_[j] < 0) throwInvalidArgument(kWhere, "joint '" + joint.name + "' drives no frame");
    if (!joint.axis.allFinite() || std::abs(joint.axis.norm() - 1.0) > 1e-9) {
      throwInvalidArgument(kWhere, "joint '" + joint.name + "' needs a unit axis");
    }
    if (!(joint.lower_rad <= joint.upper_rad)) {
      throwInvalidArgument(kWhere, "joint '" + joint.name + "' has its lower limit above its upper limit");
    }
    if (joint.mimic) {
      const int master = joint.mimic->joint;
      if (master < 0 || master >= dof() || master == static_cast<int>(j) || joints_[master].mimic ||
          !std::isfinite(joint.mimic->multiplier) || !std::isfinite(joint.mimic->offset_rad)) {
        throwInvalidArgument(kWhere, "joint '" + joint.name +
                                         "' mimics no other joint that moves by itself, or with a "
                                         "non-finite multiplier or offset");
      }
    }
  }
  for (Finger finger : kAllFingers) {
    const int frame = fingertip_frames_[static_cast<int>(finger)];
    if (frame < -1 || frame >= static_cast<int>(frames_.size())) {
      throwInvalidArgument(kWhere, std::string("the ") + fingerName(finger) + " fingertip names no frame");
    }
    if (frame >= 0) fingers_.push_back(finger);
  }
  if (fingers_.empty()) throwInvalidArgument(kWhere, "the hand has no fingertip");
  for (const auto& [name, theta] : configurations_) {
    if (theta.size() != dof()) {
      throwInvalidArgument(
          kWhere, "configuration '" + name + "': " +
                      expectedGot(std::to_string(dof()) + " joint angles", std::to_string(theta.size())));
    }
  }
}

std::optional<int> HandModel::findFrame(const std::string& name) const {
  for (int i = 0; i < static_cast<int>(frames_.size()); ++i) {
    if (frames_[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<int> HandModel::findJoint(const std::string& name) const {
  for (int i = 0; i < dof(); ++i) {
    if (joints_[i].name == name) return i;
  }
  return std::nullopt;
}

const JointVector& HandModel::configuration(const std::string& name) const {
  const auto found = configurations_.find(name);
  if (found == configurations_.end()) {
    throwInvalidArgument("hx::hand::HandModel::configuration()",
                         "the model has no configuration '" + name + "'");
  }
  return found->second;
}

JointVector HandModel::clampToLimits(const JointVector& theta) const {
  JointVector clamped = theta;
  for (int j = 0; j < dof() && j < theta.size(); ++j) {
    clamped[j] = std::clamp(theta[j], joints_[j].lower_rad, joints_[j].upper_rad);
  }
  return clamped;
}

JointVector HandModel::withMimics(const JointVector& theta) const {
  JointVector resolved = theta;
  for (int j = 0; j < dof() && j < theta.size(); ++j) {
    if (const std::optional<JointMimic>& mimic = joints_[j].mimic)
      resolved[j] = mimic->multiplier * theta[mimic->joint] + mimic->offset_rad;
  }
  return resolved;
}

std::string missingFingersText(const HandModel& model) {
  std::string text;
  for (Finger finger : kAllFingers) {
    if (!model.hasFinger(finger)) text += (text.empty() ? "" : ", ") + std::string(fingerName(finger));
  }
  return text;
}

HandModel withBoneScales(const HandModel& model, const std::vector<double>& scales) {
  if (scales.size() != model.frames().size()) {
    throwInvalidArgument(
        "hx::hand::withBoneScales()",
        expectedGot(std::to_string(model.frames().size()) + " scales", std::to_string(scales.size())));
  }
  std::vector<Frame> frames = model.frames();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (!(scales[i] > 0.0)) {
      throwInvalidArgument("hx::hand::withBoneScales()", "the scale of frame '" + frames[i].name + "' is " +
                                                             std::to_string(scales[i]) +
                                                             "; expected a positive number");
    }
    frames[i].offset.translation() *= scales[i];
  }
  std::array<int, kFingerCount> tips{};
  for (Finger finger : kAllFingers) tips[static_cast<int>(finger)] = model.fingertipFrame(finger);
  return {std::move(frames), model.joints(), tips, model.configurations()};
}

}  // namespace hx::hand
