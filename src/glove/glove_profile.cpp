// SPDX-License-Identifier: MIT
#include "glove/glove_profile.h"

#include <algorithm>
#include <set>

#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::glove {

namespace {
constexpr const char* kFormat = "haptic-explorer-glove-profile 1";
constexpr const char* kWhere = "hx::glove::GloveProfile()";
}  // namespace

GloveProfile::GloveProfile(std::string name, std::string description, int resolution_bits,
                           std::vector<SensorSpec> sensors,
                           std::array<std::optional<std::string>, hand::kFingerCount> switch_channels,
                           std::vector<std::string> joint_names, std::vector<JointSource> joint_sources,
                           SensorKind kind, std::optional<double> contact_threshold)
    : name_(std::move(name)),
      description_(std::move(description)),
      resolution_bits_(resolution_bits),
      kind_(kind),
      sensors_(std::move(sensors)),
      switch_channels_(std::move(switch_channels)),
      contact_threshold_(contact_threshold),
      joint_names_(std::move(joint_names)),
      joint_sources_(std::move(joint_sources)) {
  if (joint_names_.size() != joint_sources_.size()) {
    throwInvalidArgument(kWhere, expectedGot(std::to_string(joint_names_.size()) + " joint sources",
                                             std::to_string(joint_sources_.size())));
  }
  for (std::size_t j = 0; j < joint_sources_.size(); ++j) {
    // Walking `follows` links must end at a sensor or a fixed joint: no cycles.
    std::size_t steps = 0;
    int current = static_cast<int>(j);
    while (joint_sources_[current].kind == JointSource::Kind::kFollows) {
      current = joint_sources_[current].followed_joint;
      if (current < 0 || current >= static_cast<int>(joint_sources_.size()) ||
          ++steps > joint_sources_.size()) {
        throwInvalidArgument(kWhere, "joint '" + joint_names_[j] + "' follows a cycle or an unknown joint");
      }
    }
  }
}

std::optional<int> GloveProfile::findSensor(const std::string& sensor_name) const {
  for (int s = 0; s < sensorCount(); ++s) {
    if (sensors_[s].name == sensor_name) return s;
  }
  return std::nullopt;
}

std::vector<int> GloveProfile::sensorsOfJoint(int joint) const {
  int current = joint;
  while (joint_sources_[current].kind == JointSource::Kind::kFollows)
    current = joint_sources_[current].followed_joint;
  if (joint_sources_[current].kind == JointSource::Kind::kSensor) return {joint_sources_[current].sensor};
  return {};
}

GloveProfile readGloveProfile(const std::filesystem::path& file, const hand::HandModel& model) {
  const io::YamlNode root = io::loadYamlFile(file);
  if (root["format"].asString() != kFormat) root["format"].fail(std::string("expected '") + kFormat + "'");
  const std::string name = root["name"].asString();
  const std::string description = root.find("description") ? root["description"].asString() : std::string();
  const int bits = static_cast<int>(root["resolution_bits"].asInteger(1, 24));

  std::vector<SensorSpec> sensors;
  std::set<std::string> sensor_names;
  for (const io::YamlNode& entry : root["sensors"].elements()) {
    SensorSpec sensor{entry["name"].asString(), entry["raw_min"].asDouble(), entry["raw_max"].asDouble()};
    if (!sensor_names.insert(sensor.name).second)
      entry["name"].fail("the sensor '" + sensor.name + "' is listed twice");
    if (!(sensor.raw_min < sensor.raw_max)) entry["raw_max"].fail("expected raw_max > raw_min");
    sensors.push_back(sensor);
  }
  if (sensors.empty()) root["sensors"].fail("expected at least one sensor");
  if (const auto count = root.find("sensor_count");
      count && count->asInteger(1, 1000) != static_cast<long long>(sensors.size())) {
    count->fail("expected " + count->asString() + " sensors, but the list has " +
                std::to_string(sensors.size()));
  }

  std::array<std::optional<std::string>, hand::kFingerCount> switches;
  for (const auto& [finger, channel] : root["switches"].entries()) {
    hand::Finger f{};
    try {
      f = hand::fingerFromName(finger);
    } catch (const std::invalid_argument&) {
      channel.fail("expected a finger (thumb, index, middle, ring, little)");
    }
    switches[static_cast<int>(f)] = channel.asString();
  }

  std::vector<JointSource> sources(model.dof());
  std::vector<bool> listed(model.dof(), false);
  const io::YamlNode joints = root["joints"];
  for (const auto& [joint_name, spec] : joints.entries()) {
    const auto joint = model.findJoint(joint_name);
    if (!joint) spec.fail("the hand model has no joint of this name");
    if (listed[*joint]) spec.fail("the joint is listed twice");
    listed[*joint] = true;
    JointSource& source = sources[*joint];
    if (const auto sensor = spec.find("sensor")) {
      const auto index = [&] {
        for (std::size_t s = 0; s < sensors.size(); ++s) {
          if (sensors[s].name == sensor->asString()) return static_cast<int>(s);
        }
        sensor->fail("names no sensor of this profile");
      }();
      source = {JointSource::Kind::kSensor, index, -1, 1.0, 0.0};
    } else if (const auto follows = spec.find("follows")) {
      const auto followed = model.findJoint(follows->asString());
      if (!followed) follows->fail("names no joint of the hand model");
      source = {JointSource::Kind::kFollows, -1, *followed, spec["ratio"].asDouble(-10, 10), 0.0};
    } else if (const auto fixed = spec.find("fixed_deg")) {
      source = {JointSource::Kind::kFixed, -1, -1, 1.0, degToRad(fixed->asDouble(-360, 360))};
    } else {
      spec.fail("expected one of 'sensor', 'follows' (with 'ratio') or 'fixed_deg'");
    }
  }
  for (int j = 0; j < model.dof(); ++j) {
    if (!listed[j]) joints.fail("missing the joint '" + model.joints()[j].name + "' of the hand model");
  }
  std::vector<std::string> joint_names;
  for (const hand::Joint& joint : model.joints()) joint_names.push_back(joint.name);
  root.rejectUnknownKeys();
  try {
    return GloveProfile(name, description, bits, std::move(sensors), switches, std::move(joint_names),
                        std::move(sources));
  } catch (const std::invalid_argument& e) {
    joints.fail(e.what());
  }
}

std::vector<int> coupledFlexionJoints(const hand::HandModel& model, int joint) {
  static const std::vector<std::string> kFingers{"index", "middle", "ring", "little"};
  const std::string& name = model.joints()[joint].name;
  std::vector<std::string> names;
  if (name == "thumb_cmc_abduction") {
    names = {"thumb_cmc_flexion", "index_mcp_flexion"};
  } else if (name.ends_with("_mcp_abduction")) {
    const std::string finger = name.substr(0, name.find('_'));
    const auto at = std::find(kFingers.begin(), kFingers.end(), finger);
    if (at != kFingers.end()) {
      const auto f = static_cast<std::size_t>(at - kFingers.begin());
      for (std::size_t g = f == 0 ? 0 : f - 1; g <= std::min(kFingers.size() - 1, f + 1); ++g) {
        names.push_back(kFingers[g] + "_mcp_flexion");
      }
    }
  }
  std::vector<int> joints;
  for (const std::string& flexion : names) {
    if (const auto j = model.findJoint(flexion)) joints.push_back(*j);
  }
  return joints;
}

std::filesystem::path gloveProfilePath(const std::string& name_or_file) {
  if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml")) return name_or_file;
  return modelFile("glove/" + name_or_file + ".yaml");
}

}  // namespace hx::glove
