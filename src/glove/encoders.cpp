// SPDX-License-Identifier: MIT
#include "glove/encoders.h"

#include <cmath>

#include "core/error.h"
#include "core/units.h"

namespace hx::glove {

GloveProfile encoderProfile(const hand::HandModel& model, const std::string& name, double resolution_deg,
                            std::optional<double> contact_threshold) {
  std::vector<SensorSpec> channels;
  std::vector<std::string> joint_names;
  std::vector<JointSource> sources;
  for (const hand::Joint& joint : model.joints()) {
    joint_names.push_back(joint.name);
    JointSource source;
    if (joint.mimic) {
      // The kinematics turn a mimic joint by its own rule (offset included); this is what the
      // joint vector shows for it.
      source.kind = JointSource::Kind::kFollows;
      source.followed_joint = joint.mimic->joint;
      source.ratio = joint.mimic->multiplier;
    } else {
      source.kind = JointSource::Kind::kSensor;
      source.sensor = static_cast<int>(channels.size());
      channels.push_back({joint.name, radToDeg(joint.lower_rad), radToDeg(joint.upper_rad)});
    }
    sources.push_back(source);
  }
  std::array<std::optional<std::string>, hand::kFingerCount> contacts;
  for (hand::Finger finger : model.fingers())
    contacts[static_cast<int>(finger)] =
        std::string(hand::fingerName(finger)) + (contact_threshold ? "_effort" : "_contact");
  // The bits an encoder of that step needs over a full turn.
  const int bits = static_cast<int>(std::ceil(std::log2(360.0 / resolution_deg)));
  return GloveProfile(name, "joint encoders of " + name + ", degrees, step " + std::to_string(resolution_deg),
                      bits, std::move(channels), contacts, std::move(joint_names), std::move(sources),
                      SensorKind::kEncoders, contact_threshold);
}

GloveCalibration encoderCalibration(const GloveProfile& profile) {
  if (profile.kind() != SensorKind::kEncoders)
    throwInvalidArgument("hx::glove::encoderCalibration()",
                         "the profile '" + profile.name() + "' is no encoders'");
  const auto joints = static_cast<Eigen::Index>(profile.jointSources().size());
  Eigen::MatrixXd gain = Eigen::MatrixXd::Zero(joints, profile.sensorCount());
  for (Eigen::Index j = 0; j < joints; ++j) {
    const JointSource& source = profile.jointSources()[j];
    if (source.kind == JointSource::Kind::kSensor) gain(j, source.sensor) = degToRad(1.0);
  }
  GloveCalibration calibration(profile, Method::kBest, gain, Eigen::VectorXd::Zero(joints));
  calibration.poses = {"exact: encoders read joint angles"};
  return calibration;
}

Eigen::VectorXd encoderReadings(const GloveProfile& profile, const hand::HandModel& model,
                                const hand::JointVector& theta, double resolution_deg) {
  if (theta.size() != model.dof()) {
    throwInvalidArgument(
        "hx::glove::encoderReadings()",
        expectedGot(std::to_string(model.dof()) + " joint angles", std::to_string(theta.size())));
  }
  Eigen::VectorXd readings(profile.sensorCount());
  for (std::size_t j = 0; j < profile.jointSources().size(); ++j) {
    const JointSource& source = profile.jointSources()[j];
    if (source.kind != JointSource::Kind::kSensor) continue;
    const double deg = radToDeg(theta[static_cast<Eigen::Index>(j)]);
    readings[source.sensor] = std::round(deg / resolution_deg) * resolution_deg;
  }
  return readings;
}

}  // namespace hx::glove
