// SPDX-License-Identifier: MIT
/// @file What a data glove measures and how its readings drive the hand model: the glove
/// profile, a data file in models/glove/.
///
/// A profile lists the bend sensors (names and raw ranges), the fingertip contact switches,
/// and for every joint of the hand model how it follows the sensors: driven by one sensor
/// (calibrated, `theta = c * x + b`), following another joint (`theta = ratio * theta_other`,
/// e.g. DIP from PIP on an 18-sensor glove), or fixed (unsensed).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "hand/hand_model.h"

namespace hx::glove {

struct SensorSpec {
  std::string name;
  double raw_min = 0.0;  ///< lowest valid raw reading
  double raw_max = 255.0;
};

/// How one joint of the hand model gets its angle.
struct JointSource {
  enum class Kind { kSensor, kFollows, kFixed };
  Kind kind = Kind::kFixed;
  int sensor = -1;          ///< kSensor: index into GloveProfile::sensors()
  int followed_joint = -1;  ///< kFollows: index of the joint in the hand model
  double ratio = 1.0;       ///< kFollows
  double fixed_rad = 0.0;   ///< kFixed
};

/// What the "sensors" are: a glove's bend sensors, or a robot hand's joint encoders, which
/// read angles directly (encoders.h). A bend sensor that reads the same while the others move
/// is stuck; an encoder that does is a joint held still.
enum class SensorKind { kBendSensors, kEncoders };

class GloveProfile {
 public:
  GloveProfile(std::string name, std::string description, int resolution_bits,
               std::vector<SensorSpec> sensors,
               std::array<std::optional<std::string>, hand::kFingerCount> switch_channels,
               std::vector<std::string> joint_names, std::vector<JointSource> joint_sources,
               SensorKind kind = SensorKind::kBendSensors,
               std::optional<double> contact_threshold = std::nullopt);

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  int resolutionBits() const { return resolution_bits_; }
  SensorKind kind() const { return kind_; }
  int sensorCount() const { return static_cast<int>(sensors_.size()); }
  const std::vector<SensorSpec>& sensors() const { return sensors_; }
  std::optional<int> findSensor(const std::string& name) const;
  /// The contact switch channel of each finger, if it has one.
  const std::array<std::optional<std::string>, hand::kFingerCount>& switchChannels() const {
    return switch_channels_;
  }
  /// When set, the contact channels read a force or an effort (a robot's fingertip sensor or
  /// its motors' torque), and a finger touches at or above this; a switch, 0 or 1, otherwise.
  const std::optional<double>& contactThreshold() const { return contact_threshold_; }
  /// Per joint of the hand model (in the model's order).
  const std::vector<JointSource>& jointSources() const { return joint_sources_; }
  const std::vector<std::string>& jointNames() const { return joint_names_; }
  /// The sensors whose readings a joint's angle depends on, following `follows` links.
  std::vector<int> sensorsOfJoint(int joint) const;

 private:
  std::string name_;
  std::string description_;
  int resolution_bits_;
  SensorKind kind_;
  std::vector<SensorSpec> sensors_;
  std::array<std::optional<std::string>, hand::kFingerCount> switch_channels_;
  std::optional<double> contact_threshold_;
  std::vector<std::string> joint_names_;
  std::vector<JointSource> joint_sources_;
};

/// Reads a profile and binds it to `model`: every joint of the model must be listed once.
/// @throws hx::FileError naming the file, line and what was expected: an unknown sensor or
///   joint, a joint listed twice or missing, a `follows` cycle, raw_min >= raw_max.
GloveProfile readGloveProfile(const std::filesystem::path& file, const hand::HandModel& model);

/// The flexion joints whose bending real gloves couple into the reading of `joint`'s sensor:
/// an abduction sensor between two fingers also reads their MCP flexion (Kahlesz, Zachmann
/// and Klein 2004). Empty for joints without such coupling.
std::vector<int> coupledFlexionJoints(const hand::HandModel& model, int joint);

/// The shipped profile of that name in models/glove/ ("paper-23", "cyberglove-18",
/// "cyberglove-22"), or a path to a profile file.
std::filesystem::path gloveProfilePath(const std::string& name_or_file);

}  // namespace hx::glove
