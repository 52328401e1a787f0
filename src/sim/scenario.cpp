// SPDX-License-Identifier: MIT
#include "sim/scenario.h"

#include <cmath>
#include <numbers>

#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "io/yaml_file.h"
#include "shape/shape_fit.h"

namespace hx::sim {

namespace {

constexpr const char* kFormat = "haptic-explorer-scenario 1";

// A printout with a bounding box of `size` (metres) centred at `centre` on the table.
std::vector<Stroke> contourStrokes(const std::string& shape, double size, const Vector3& centre, double yaw,
                                   const io::YamlNode& node) {
  const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  const auto place = [&](double x, double y) { return Vector3(centre + R * Vector3(x, y, 0.0)); };
  const double h = size / 2.0;
  std::vector<Stroke> strokes;
  if (shape == "circle") {
    Stroke circle;
    for (int i = 0; i <= 96; ++i) {
      const double a = 2.0 * std::numbers::pi * i / 96.0;
      circle.push_back(place(h * std::cos(a), h * std::sin(a)));
    }
    strokes.push_back(circle);
  } else if (shape == "triangle") {
    // Isosceles: base and height equal to the bounding box.
    strokes.push_back({place(-h, -h), place(h, -h), place(0.0, h), place(-h, -h)});
  } else if (shape == "grid") {
    // 3 x 3 cells: four lines each way.
    for (int i = 0; i < 4; ++i)
      strokes.push_back({place(-h, -h + i * size / 3.0), place(h, -h + i * size / 3.0)});
    for (int i = 0; i < 4; ++i)
      strokes.push_back({place(-h + i * size / 3.0, -h), place(-h + i * size / 3.0, h)});
  } else {
    node.fail("expected circle, triangle, grid or strokes");
  }
  return strokes;
}

// Strokes given point by point: a list of strokes, each a list of [x, y] in mm, about the
// object's pose on the table.
std::vector<Stroke> givenStrokes(const io::YamlNode& node, const Vector3& centre, double yaw) {
  if (!node.isSequence() || node.size() == 0)
    node.fail("expected a list of strokes, each a list of [x_mm, y_mm] points");
  const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  std::vector<Stroke> strokes;
  for (const io::YamlNode& stroke_node : node.elements()) {
    if (!stroke_node.isSequence() || stroke_node.size() < 2)
      stroke_node.fail("expected a stroke of at least two [x_mm, y_mm] points");
    Stroke stroke;
    for (const io::YamlNode& point : stroke_node.elements()) {
      const std::vector<double> xy = point.asDoubles(2);
      if (std::abs(xy[0]) > 1000.0 || std::abs(xy[1]) > 1000.0)
        point.fail("expected a point within 1000 mm of the object's pose");
      stroke.push_back(centre + R * Vector3(mmToM(xy[0]), mmToM(xy[1]), 0.0));
    }
    double length = 0.0;
    for (std::size_t i = 1; i < stroke.size(); ++i) length += (stroke[i] - stroke[i - 1]).norm();
    if (length < 0.005) stroke_node.fail("expected a stroke at least 5 mm long");
    strokes.push_back(stroke);
  }
  return strokes;
}

std::vector<Stroke> boxStrokes(const Vector3& size, const Vector3& centre, double yaw) {
  const Matrix3 R = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  const double x = size.x() / 2, y = size.y() / 2, z = size.z();
  const auto at = [&](double px, double py, double pz) { return Vector3(centre + R * Vector3(px, py, pz)); };
  // The top rim, then the four vertical edges top down, as a person would trace them.
  std::vector<Stroke> strokes{{at(-x, -y, z), at(x, -y, z), at(x, y, z), at(-x, y, z), at(-x, -y, z)}};
  for (const auto& [px, py] : {std::pair{-x, -y}, {x, -y}, {x, y}, {-x, y}})
    strokes.push_back({at(px, py, z), at(px, py, 0.005)});
  return strokes;
}

}  // namespace

Transform3 Scenario::T_world_left() const {
  // OpenCV camera axes: z forward, x right, y down; world z is up.
  const Vector3 z = (camera_target_m - camera_position_m).normalized();
  const Vector3 x = z.cross(Vector3::UnitZ()).normalized();
  const Vector3 y = z.cross(x);
  Matrix3 R;
  R << x, y, z;
  return makeTransform(Quaternion(R), camera_position_m);
}

double Scenario::pathLength() const {
  double length = 0.0;
  for (const Stroke& stroke : strokes) {
    for (std::size_t i = 1; i < stroke.size(); ++i) length += (stroke[i] - stroke[i - 1]).norm();
  }
  return length;
}

NoiseProfile noiseProfile(const std::string& name) {
  if (name == "paper") return {"paper", 12.5, 0.080, 10.0};
  if (name == "lab") return {"lab", 30.0, 0.035, 2.5};
  throwInvalidArgument("hx::sim::noiseProfile()",
                       expectedGot("a noise profile 'paper' or 'lab'", "'" + name + "'"));
}

namespace {
Scenario scenarioFrom(const io::YamlNode& root);
}  // namespace

Scenario readScenario(const std::filesystem::path& file) { return scenarioFrom(io::loadYamlFile(file)); }

Scenario parseScenario(const std::string& text, const std::filesystem::path& name) {
  return scenarioFrom(io::parseYaml(text, name));
}

namespace {
Scenario scenarioFrom(const io::YamlNode& root) {
  if (root["format"].asString() != kFormat) root["format"].fail(std::string("expected '") + kFormat + "'");
  Scenario scenario;
  scenario.name = root["name"].asString();
  if (const auto description = root.find("description")) scenario.description = description->asString();
  scenario.duration_s = root["duration_s"].asDouble(1, 3600);
  scenario.seed = static_cast<std::uint64_t>(root["seed"].asInteger(0, 1LL << 40));

  const io::YamlNode object = root["object"];
  const std::string kind = object["kind"].asString();
  const io::YamlNode pose = object["pose"];
  const Vector3 centre(mmToM(pose["x_mm"].asDouble()), mmToM(pose["y_mm"].asDouble()), 0.0);
  const double yaw = degToRad(pose["yaw_deg"].asDouble(-360, 360));
  if (kind == "contour" && object["shape"].asString() == "strokes") {
    scenario.strokes = givenStrokes(object["strokes_mm"], centre, yaw);
    scenario.planar = true;
  } else if (kind == "contour") {
    scenario.strokes =
        contourStrokes(object["shape"].asString(), mmToM(object["bounding_box_mm"].asDouble(20, 1000)),
                       centre, yaw, object["shape"]);
    scenario.planar = true;
  } else if (kind == "box") {
    const Vector3 size = object["size_mm"].asVector3() * kMetresPerMillimetre;
    scenario.strokes = boxStrokes(size, centre, yaw);
    scenario.planar = false;
    shape::Primitive box{shape::Primitive::Kind::kBox, size / 2.0, Eigen::Vector2d::Zero(),
                         Transform3::Identity()};
    box.T_cloud_primitive.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
    box.T_cloud_primitive.translation() = centre + Vector3(0.0, 0.0, size.z() / 2.0);
    scenario.surface = box.surface();
  } else {
    object["kind"].fail("expected contour or box");
  }

  const io::YamlNode rig = root["rig"];
  scenario.camera_position_m = rig["position_mm"].asVector3() * kMetresPerMillimetre;
  scenario.camera_target_m = rig["look_at_mm"].asVector3() * kMetresPerMillimetre;
  if ((scenario.camera_target_m - scenario.camera_position_m).norm() < 0.1)
    rig["look_at_mm"].fail("expected a point at least 100 mm from the camera");
  scenario.baseline_m = mmToM(rig["baseline_mm"].asDouble(20, 1000));
  scenario.focal_px = rig["focal_px"].asDouble(100, 5000);
  scenario.band_file = root["band"].asString();
  scenario.hand = {mmToM(root["hand"]["length_mm"].asDouble(100, 300)),
                   mmToM(root["hand"]["breadth_mm"].asDouble(30, 195))};
  scenario.glove_profile = root["glove"]["profile"].asString();
  scenario.glove_noise_raw = root["glove"]["noise_raw"].asDouble(0, 50);
  const io::YamlNode op = root["operator"];
  scenario.hover_m = mmToM(op["hover_mm"].asDouble(2, 200));
  scenario.transition_s = op["transition_s"].asDouble(0.2, 20);
  scenario.tremor_m = mmToM(op["tremor_mm"].asDouble(0, 5));
  scenario.hold_sd_deg = op["calibration_hold_sd_deg"].asDouble(0, 30);
  if (const auto pace = op.find("pace_mm_s")) scenario.pace_m_s = mmToM(pace->asDouble(1, 1000));
  const io::YamlNode noise = root["noise"];
  NoiseProfile profile = noiseProfile("paper");
  if (const auto name = noise.find("profile")) {
    try {
      profile = noiseProfile(name->asString());
    } catch (const std::invalid_argument& error) {
      name->fail(error.what());
    }
  }
  scenario.noise_profile = profile.name;
  scenario.frame_rate_hz =
      noise.find("frame_rate_hz") ? noise["frame_rate_hz"].asDouble(1, 240) : profile.frame_rate_hz;
  scenario.frame_latency_s = noise.find("frame_latency_ms")
                                 ? noise["frame_latency_ms"].asDouble(0, 1000) / 1000.0
                                 : profile.frame_latency_s;
  scenario.image_noise_sd =
      noise.find("image_sd") ? noise["image_sd"].asDouble(0, 50) : profile.image_noise_sd;
  if (const auto faults = root.find("camera_faults")) {
    for (auto [key, value] : {std::pair{"black_every", &scenario.camera_faults.black_every},
                              std::pair{"saturated_every", &scenario.camera_faults.saturated_every},
                              std::pair{"wrong_size_every", &scenario.camera_faults.wrong_size_every},
                              std::pair{"drop_every", &scenario.camera_faults.drop_every}}) {
      if (const auto every = faults->find(key)) *value = static_cast<int>(every->asInteger(0, 100000));
    }
  }
  const double tracing =
      scenario.duration_s - scenario.transition_s * static_cast<double>(scenario.strokes.size() - 1);
  if (tracing <= 1.0) root["duration_s"].fail("too short for the strokes and the transitions between them");
  if (scenario.pace_m_s > 0.0 && scenario.pathLength() / scenario.pace_m_s > tracing) {
    op["pace_mm_s"].fail("too slow to trace " + std::to_string(std::lround(mToMm(scenario.pathLength()))) +
                         " mm in the " + std::to_string(std::lround(tracing)) +
                         " s the strokes leave; expected at least " +
                         std::to_string(std::lround(mToMm(scenario.pathLength()) / tracing)) + " mm/s");
  }
  root.rejectUnknownKeys();
  return scenario;
}
}  // namespace

std::filesystem::path scenarioPath(const std::string& name_or_file) {
  if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml")) return name_or_file;
  std::filesystem::path file = modelFile("scenarios/" + name_or_file + ".yaml");
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const auto& entry : std::filesystem::directory_iterator(file.parent_path())) {
      if (entry.path().extension() == ".yaml")
        known += (known.empty() ? "" : ", ") + entry.path().stem().string();
    }
    throwInvalidArgument("--scenario", "there is no scenario '" + name_or_file + "'; the shipped ones are " +
                                           known + ", or give a scenario file (docs/scenarios.md)");
  }
  return file;
}

}  // namespace hx::sim
