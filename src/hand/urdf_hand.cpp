// SPDX-License-Identifier: MIT
#include "hand/urdf_hand.h"

#include <algorithm>
#include <console_bridge/console.h>
#include <regex>
#include <urdf_parser/urdf_parser.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_text.h"
#include "io/yaml_file.h"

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

// Keeps what urdfdom logs while it parses (it says why it refuses a file only there), and
// gives the console back afterwards.
class UrdfdomLog : public console_bridge::OutputHandler {
 public:
  UrdfdomLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~UrdfdomLog() override { console_bridge::useOutputHandler(previous_); }
  UrdfdomLog(const UrdfdomLog&) = delete;
  UrdfdomLog& operator=(const UrdfdomLog&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  console_bridge::OutputHandler* previous_;
  std::vector<std::string> errors_;
};

// The 1-based line of the first link or joint that urdfdom's message names ("[name]" or
// "'name'"), where the text has it as name="...".
std::optional<std::int64_t> lineOfNamedElement(const std::string& text, const std::string& message) {
  static const std::regex kNamed(R"(\[([^\]]+)\]|'([^']+)')");
  for (std::sregex_iterator it(message.begin(), message.end(), kNamed), end; it != end; ++it) {
    const std::string name = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
    for (const char* quote : {"\"", "'"}) {
      const std::size_t at = text.find(std::string("name=") + quote + name + quote);
      if (at != std::string::npos)
        return 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n');
    }
  }
  return std::nullopt;
}

Vector3 vectorOf(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

std::optional<UrdfVisual> visualOf(const urdf::Visual& visual, int frame, const std::filesystem::path& file) {
  if (!visual.geometry) return std::nullopt;
  UrdfVisual drawn;
  drawn.frame = frame;
  drawn.T_link_visual = transformOf(visual.origin);
  switch (visual.geometry->type) {
    case urdf::Geometry::BOX:
      drawn.shape = UrdfVisual::Shape::kBox;
      drawn.size_m = vectorOf(static_cast<const urdf::Box&>(*visual.geometry).dim);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(*visual.geometry);
      drawn.shape = UrdfVisual::Shape::kCylinder;
      drawn.size_m = {cylinder.radius, cylinder.radius, cylinder.length};
      break;
    }
    case urdf::Geometry::SPHERE:
      drawn.shape = UrdfVisual::Shape::kSphere;
      drawn.size_m = Vector3::Constant(static_cast<const urdf::Sphere&>(*visual.geometry).radius);
      break;
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(*visual.geometry);
      drawn.shape = UrdfVisual::Shape::kMesh;
      drawn.mesh_uri = mesh.filename;
      drawn.mesh_file = urdfMeshPath(mesh.filename, file);
      drawn.mesh_scale = vectorOf(mesh.scale);
      break;
    }
  }
  if (visual.material) {
    const urdf::Color& c = visual.material->color;
    drawn.rgb = Vector3(c.r, c.g, c.b);
  }
  return drawn;
}

}  // namespace

std::string handModelUrdf(const HandModel& model, const std::string& robot_name) {
  std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"" + robot_name + "\">\n";
  urdf += "  <!-- Written by Haptic Explorer. Metres and radians. Fingertip links:";
  for (Finger finger : model.fingers())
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

UrdfHand loadUrdfHand(const std::filesystem::path& file,
                      const std::array<std::string, kFingerCount>& tip_links) {
  const std::string text = readFile(file);
  urdf::ModelInterfaceSharedPtr robot;
  std::vector<std::string> errors;
  {
    const UrdfdomLog log;
    robot = urdf::parseURDF(text);
    errors = log.errors();
  }
  if (!robot) {
    std::string reason;
    for (const std::string& error : errors) reason += (reason.empty() ? "" : "; ") + error;
    if (reason.empty()) reason = "no reason given";
    const std::optional<std::int64_t> line =
        errors.empty() ? std::nullopt : lineOfNamedElement(text, errors.back());
    throw FileError({file, line, {}}, "is not a URDF robot that urdfdom can read: " + reason);
  }
  std::vector<Frame> frames;
  std::vector<UrdfVisual> visuals;
  std::vector<Joint> joints;
  std::vector<std::pair<int, urdf::JointMimicSharedPtr>> mimics;  // each joint that follows another
  // Depth first from the root: every parent before its children, and each finger's joints
  // together, from its base to its tip.
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> pending{{robot->getRoot(), -1}};
  while (!pending.empty()) {
    const auto [link, parent] = pending.back();
    pending.pop_back();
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
    for (const urdf::VisualSharedPtr& visual : link->visual_array) {
      if (visual) {
        if (auto drawn = visualOf(*visual, index, file)) visuals.push_back(std::move(*drawn));
      }
    }
    for (auto child = link->child_links.rbegin(); child != link->child_links.rend(); ++child)
      pending.emplace_back(*child, index);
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
    tips[static_cast<int>(finger)] = -1;
    if (name.empty()) continue;  // a finger the hand does not have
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
  return {HandModel(std::move(frames), std::move(joints), tips, {{"flat", flat}, {"fist", fist}}),
          std::move(visuals)};
}

HandModel readUrdfHand(const std::filesystem::path& file,
                       const std::array<std::string, kFingerCount>& tip_links) {
  return loadUrdfHand(file, tip_links).model;
}

std::filesystem::path urdfMeshPath(const std::string& uri, const std::filesystem::path& urdf_file) {
  const std::filesystem::path folder = urdf_file.parent_path();
  constexpr std::string_view kFile = "file://", kPackage = "package://";
  if (uri.starts_with(kFile)) return uri.substr(kFile.size());
  if (!uri.starts_with(kPackage)) return folder / uri;
  const std::string rest = uri.substr(kPackage.size());
  const std::size_t slash = rest.find('/');
  const std::string package = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  for (std::filesystem::path up = std::filesystem::absolute(folder); !up.empty(); up = up.parent_path()) {
    if (up.filename() == package) return up / inside;
    if (up == up.parent_path()) break;
  }
  return folder / inside;
}

std::filesystem::path tipsSidecarPathFor(const std::filesystem::path& urdf_file) {
  std::filesystem::path sidecar = urdf_file;
  return sidecar.replace_extension(".tips.yaml");
}

std::string urdfTipsText(const HandModel& model) {
  std::string text = "# The fingertip links of the URDF beside this file, thumb first";
  const std::string missing = missingFingersText(model);
  text += missing.empty() ? "." : "; it has no " + missing + ".";
  text += "\nfingertips: {";
  for (Finger finger : model.fingers()) {
    text += std::string(finger == model.fingers().front() ? "" : ", ") + fingerName(finger) + ": " +
            model.frames()[model.fingertipFrame(finger)].name;
  }
  return text + "}\n";
}

std::array<std::string, kFingerCount> readUrdfTips(const std::filesystem::path& sidecar) {
  const io::YamlNode root = io::loadYamlFile(sidecar);
  const io::YamlNode tips = root["fingertips"];
  std::array<std::string, kFingerCount> links;
  for (Finger finger : kAllFingers) {
    // A finger the hand does not have is left out.
    const std::optional<io::YamlNode> link = tips.find(fingerName(finger));
    if (!link) continue;
    links[static_cast<int>(finger)] = link->asString();
    if (links[static_cast<int>(finger)].empty()) link->fail("expected a link name");
  }
  if (std::ranges::all_of(links, [](const std::string& link) { return link.empty(); }))
    tips.fail("expected at least one of thumb, index, middle, ring, little");
  root.rejectUnknownKeys();
  return links;
}

std::array<std::string, kFingerCount> parseTipList(const std::string& comma_separated) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = comma_separated.find(',', start);
    names.push_back(comma_separated.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (names.size() != kFingerCount ||
      std::ranges::all_of(names, [](const std::string& n) { return n.empty(); })) {
    throwInvalidArgument("--tips",
                         "expected five fingertip link names, thumb first, separated by commas, with a "
                         "finger the hand does not have left empty (as LINK,LINK,LINK,LINK, for a hand "
                         "without a little finger); got '" +
                             comma_separated + "'");
  }
  std::array<std::string, kFingerCount> links;
  std::ranges::copy(names, links.begin());
  return links;
}

std::array<std::string, kFingerCount> fingertipLinksOf(const std::filesystem::path& urdf_file,
                                                       const std::string& tips) {
  if (!tips.empty()) return parseTipList(tips);
  const std::filesystem::path sidecar = tipsSidecarPathFor(urdf_file);
  if (!std::filesystem::exists(sidecar)) {
    throw FileError(
        {urdf_file, {}, {}},
        "names no fingertips: give its fingertip links, thumb first, as --tips LINK,LINK,LINK,LINK,LINK "
        "or in " +
            sidecar.string() +
            " (fingertips: {thumb: LINK, index: LINK, middle: LINK, ring: LINK, "
            "little: LINK}); leave out a finger the hand does not have");
  }
  return readUrdfTips(sidecar);
}

}  // namespace hx::hand
