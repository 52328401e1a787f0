// SPDX-License-Identifier: MIT
#include "hand/hand_sidecar.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "core/error.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::hand {

namespace {
constexpr const char* kFormat = "haptic-explorer-hand 1";

}  // namespace

std::filesystem::path sidecarPathFor(const std::filesystem::path& inventor_file) {
  return inventor_file.parent_path() / (inventor_file.stem().string() + ".joints.yaml");
}

HandSidecar readHandSidecar(const std::filesystem::path& file) {
  const io::YamlNode root = io::loadYamlFile(file);
  if (root["format"].asString() != kFormat) root["format"].fail(std::string("expected '") + kFormat + "'");
  HandSidecar sidecar;
  sidecar.root_frame = root["root_frame"].asString();
  root.find("inventor_file");  // names the graph it belongs to; the file is found by its own name
  if (const auto dimensions = root.find("dimensions_mm")) {
    sidecar.dimensions = HandDimensions{mmToM((*dimensions)["length"].asDouble(50, 400)),
                                        mmToM((*dimensions)["breadth"].asDouble(20, 250))};
  }
  std::set<std::string> names;
  for (const io::YamlNode& entry : root["joints"].elements()) {
    Joint joint;
    joint.name = entry["name"].asString();
    if (!names.insert(joint.name).second)
      entry["name"].fail("the joint '" + joint.name + "' is listed twice");
    const Vector3 axis = entry["axis"].asVector3();
    if (axis.norm() < 1e-9) entry["axis"].fail("expected a non-zero axis");
    joint.axis = axis.normalized();
    joint.lower_rad = degToRad(entry["min_deg"].asDouble(-360, 360));
    joint.upper_rad = degToRad(entry["max_deg"].asDouble(-360, 360));
    if (joint.lower_rad > joint.upper_rad) entry["max_deg"].fail("expected max_deg >= min_deg");
    sidecar.joints.push_back(joint);
  }
  if (sidecar.joints.empty()) root["joints"].fail("expected at least one joint");
  const io::YamlNode tips = root["fingertips"];
  for (Finger finger : kAllFingers)
    sidecar.fingertip_frames[static_cast<int>(finger)] = tips[fingerName(finger)].asString();
  for (const auto& [name, configuration] : root["configurations"].entries()) {
    auto& angles = sidecar.configurations[name];
    for (const auto& [joint, value] : configuration.entries()) {
      if (!names.count(joint)) value.fail("names no joint of the model");
      angles[joint] = degToRad(value.asDouble(-360, 360));
    }
  }
  for (const char* required : {"flat", "fist"}) {
    if (!sidecar.configurations.count(required)) {
      root["configurations"].fail(std::string("missing the configuration '") + required + "'");
    }
  }
  if (const auto rest = root.find("rest_pose")) {
    sidecar.rest_pose = rest->asString();
    if (!sidecar.configurations.count(sidecar.rest_pose)) rest->fail("expected the name of a configuration");
  }
  root.rejectUnknownKeys();
  return sidecar;
}

std::string sidecarText(const HandModel& model, const std::optional<HandDimensions>& dimensions,
                        const std::string& rest_pose, const std::string& inventor_file_name) {
  YAML::Emitter out;
  out << YAML::Comment("Joint data of " + inventor_file_name +
                       ": axes (in each joint's frame), limits, fingertip sensor frames and reference "
                       "configurations. Angles in degrees.");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "inventor_file" << YAML::Value << inventor_file_name;
  out << YAML::Key << "root_frame" << YAML::Value << model.frames().front().name;
  if (dimensions) {
    out << YAML::Key << "dimensions_mm" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
        << "length" << YAML::Value << roundTo(mToMm(dimensions->length_m), 0.01) << YAML::Key << "breadth"
        << YAML::Value << roundTo(mToMm(dimensions->breadth_m), 0.01) << YAML::EndMap;
  }
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (const Joint& joint : model.joints()) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << joint.name << YAML::Key
        << "axis" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < 3; ++i) out << roundTo(joint.axis[i], 1e-9);
    out << YAML::EndSeq << YAML::Key << "min_deg" << YAML::Value << roundTo(radToDeg(joint.lower_rad), 1e-6)
        << YAML::Key << "max_deg" << YAML::Value << roundTo(radToDeg(joint.upper_rad), 1e-6) << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "fingertips" << YAML::Value << YAML::BeginMap;
  for (Finger finger : kAllFingers) {
    out << YAML::Key << fingerName(finger) << YAML::Value
        << model.frames()[model.fingertipFrame(finger)].name;
  }
  out << YAML::EndMap;
  out << YAML::Key << "rest_pose" << YAML::Value << rest_pose;
  out << YAML::Key << "configurations" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, theta] : model.configurations()) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap;
    for (int j = 0; j < model.dof(); ++j) {
      if (theta[j] != 0.0)
        out << YAML::Key << model.joints()[j].name << YAML::Value << roundTo(radToDeg(theta[j]), 1e-6);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::map<std::string, JointVector> configurationVectors(const HandSidecar& sidecar) {
  std::map<std::string, JointVector> vectors;
  for (const auto& [name, angles] : sidecar.configurations) {
    JointVector theta = JointVector::Zero(static_cast<int>(sidecar.joints.size()));
    for (const auto& [joint, angle] : angles) {
      int index = -1;
      for (std::size_t j = 0; j < sidecar.joints.size(); ++j) {
        if (sidecar.joints[j].name == joint) index = static_cast<int>(j);
      }
      if (index < 0)
        throwInvalidArgument("hx::hand::configurationVectors()",
                             std::string("no joint '").append(joint).append("' in ").append(name));
      theta[index] = angle;
    }
    vectors.emplace(name, theta);
  }
  return vectors;
}

}  // namespace hx::hand
