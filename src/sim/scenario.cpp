// SPDX-License-Identifier: MIT
#include "sim/scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <tuple>

#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "io/yaml_file.h"
#include "shape/shape_fit.h"
#include "shape/superquadric_fit.h"
#include "sim/surface_walk.h"
#include "sim/table_object.h"
#include "vision/stereo_rig.h"

namespace hx::sim {

namespace {

constexpr const char* kFormat = "haptic-explorer-scenario 1";
/// How far below an opening's rim a fingertip reaches, the hand above it: about a finger's
/// length, bent a little.
constexpr double kFingerReachIntoOpening_m = 0.065;
constexpr int kInnerRings = 3;
constexpr int kRingSteps = 72;
/// A protrusion (a mug's handle) shows on a ring as a run of rays that meet the surface this
/// share of the ring's median radius farther out than the rays beside it: more than a smooth
/// body's radius changes from one ray to the next (a box's corner: 10 %).
constexpr double kProtrusionStep = 0.25;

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

/// Where a ray leaves the surface for the last time, if it meets it at all.
std::optional<Vector3> outermostHit(const TriangleMesh& surface, const Vector3& origin,
                                    const Vector3& direction) {
  const std::vector<double> hits = rayHits(surface, origin, direction);
  if (hits.empty()) return std::nullopt;
  return origin + hits.back() * direction;
}

/// A ring at height z around the axis: where each ray out from the axis meets the surface,
/// the outermost hit or the innermost, a stroke broken where a ray misses.
void addRing(const TriangleMesh& surface, const Vector3& axis, double z, bool innermost,
             std::vector<Stroke>& strokes) {
  Stroke stroke;
  for (int step = 0; step <= kRingSteps; ++step) {
    const double angle = 2.0 * std::numbers::pi * step / kRingSteps;
    const Vector3 origin(axis.x(), axis.y(), z), direction(std::cos(angle), std::sin(angle), 0.0);
    const std::vector<double> hits = rayHits(surface, origin, direction);
    if (!hits.empty()) {
      stroke.push_back(origin + (innermost ? hits.front() : hits.back()) * direction);
    } else {
      if (stroke.size() > 1) strokes.push_back(stroke);
      stroke.clear();
    }
  }
  if (stroke.size() > 1) strokes.push_back(stroke);
}

/// The strokes of a 3D object's exploration (explorationStrokes()).
struct ExplorationPlan {
  std::vector<Stroke> strokes;
  /// Per stroke, the way the touched surface faces when that is not away from the axis.
  std::vector<Vector3> facing;
  std::size_t inside = 0;  ///< the last this many strokes run inside an opening
};

/// Where a part sticks out of a body (a handle, a spout), seen around the axis.
struct Protrusion {
  double heading = 0.0;       ///< its direction from the axis
  double body_radius = 0.0;   ///< how far out the body is beside it
  double outer_radius = 0.0;  ///< how far out it reaches
};

/// The protrusions the outer rings cross: runs of at most a sixth of a ring whose rays reach
/// markedly farther out than those on either side, grouped over the rings by direction.
std::vector<Protrusion> protrusions(const TriangleMesh& surface, const Vector3& axis,
                                    const std::vector<double>& ring_z) {
  struct Run {
    double heading, body_radius, outer_radius;
  };
  std::vector<Run> runs;
  for (const double z : ring_z) {
    std::array<double, kRingSteps> radius{};
    for (int step = 0; step < kRingSteps; ++step) {
      const double angle = 2.0 * std::numbers::pi * step / kRingSteps;
      const std::vector<double> hits =
          rayHits(surface, Vector3(axis.x(), axis.y(), z), Vector3(std::cos(angle), std::sin(angle), 0.0));
      radius[static_cast<std::size_t>(step)] = hits.empty() ? 0.0 : hits.back();
    }
    std::array<double, kRingSteps> sorted = radius;
    std::nth_element(sorted.begin(), sorted.begin() + kRingSteps / 2, sorted.end());
    const double jump = kProtrusionStep * sorted[kRingSteps / 2];
    if (std::find(radius.begin(), radius.end(), 0.0) != radius.end() || jump <= 0.0) continue;  // broken
    const auto at = [&](int step) {
      return radius[static_cast<std::size_t>((step + kRingSteps) % kRingSteps)];
    };
    for (int start = 0; start < kRingSteps; ++start) {
      if (at(start) - at(start - 1) <= jump) continue;  // a run starts with a step out
      for (int length = 1; length <= kRingSteps / 6; ++length) {
        const int end = start + length - 1;
        if (at(end) - at(end + 1) <= jump) continue;  // and ends with a step back in
        double outer = 0.0;
        for (int step = start; step <= end; ++step) outer = std::max(outer, at(step));
        const double middle = 2.0 * std::numbers::pi * (start + 0.5 * (length - 1)) / kRingSteps;
        runs.push_back({middle, 0.5 * (at(start - 1) + at(end + 1)), outer});
        break;
      }
    }
  }
  // Runs within 20 degrees of each other are one protrusion.
  std::vector<Protrusion> found;
  std::vector<int> seen;
  for (const Run& run : runs) {
    auto same = std::find_if(found.begin(), found.end(), [&](const Protrusion& p) {
      return std::abs(std::remainder(p.heading - run.heading, 2.0 * std::numbers::pi)) < degToRad(20.0);
    });
    if (same == found.end()) {
      found.push_back({run.heading, run.body_radius, run.outer_radius});
      seen.push_back(1);
      continue;
    }
    const auto k = static_cast<std::size_t>(same - found.begin());
    same->body_radius = std::min(same->body_radius, run.body_radius);
    same->outer_radius = std::max(same->outer_radius, run.outer_radius);
    ++seen[k];
  }
  // One ring's run is a ridge or a seam; a protrusion shows on two rings at least.
  std::vector<Protrusion> kept;
  for (std::size_t k = 0; k < found.size(); ++k)
    if (seen[k] >= 2) kept.push_back(found[k]);
  return kept;
}

/// Strokes over a protrusion: down its outer side, then up and down each flank at three
/// distances out from the body, the finger pressing on the flank from beside. Each stroke is
/// where rays across the protrusion first meet it, broken where they pass through a gap (a
/// handle's eye) or step to another surface, and kept when it is at least 5 mm long.
void addProtrusionStrokes(const TriangleMesh& surface, const Vector3& axis, const Protrusion& protrusion,
                          ExplorationPlan& plan) {
  const auto bounds = surface.bounds();
  const Vector3 &low = bounds[0], &high = bounds[1];  // (clang 14: a lambda cannot take a binding)
  const double reach = (high - low).norm();
  const Vector3 out(std::cos(protrusion.heading), std::sin(protrusion.heading), 0.0);
  const Vector3 side = Vector3::UnitZ().cross(out);
  const double step_z = 0.0015, gap = 0.005;
  const auto trace = [&](const Vector3& origin_at_z0, const Vector3& direction, const Vector3& facing) {
    Stroke stroke;
    const auto keep = [&] {
      double length = 0.0;
      for (std::size_t i = 1; i < stroke.size(); ++i) length += (stroke[i] - stroke[i - 1]).norm();
      if (length >= 0.005) {
        plan.strokes.push_back(stroke);
        plan.facing.push_back(facing);
      }
      stroke.clear();
    };
    for (double z = high.z() - 0.5 * step_z; z > low.z(); z -= step_z) {
      const Vector3 origin = origin_at_z0 + z * Vector3::UnitZ();
      const std::vector<double> hits = rayHits(surface, origin, direction);
      if (hits.empty()) {
        keep();
        continue;
      }
      const Vector3 hit = origin + hits.front() * direction;
      if (!stroke.empty() && (hit - stroke.back()).norm() > gap) keep();
      stroke.push_back(hit);
    }
    keep();
  };
  const Vector3 base(axis.x(), axis.y(), 0.0);
  trace(base + (protrusion.outer_radius + 0.01) * out, -out, out);
  for (const double sign : {1.0, -1.0}) {
    for (const double share : {0.35, 0.65, 0.9}) {
      const double from_axis =
          protrusion.body_radius + share * (protrusion.outer_radius - protrusion.body_radius);
      trace(base + from_axis * out + sign * reach * side, -sign * side, sign * side);
    }
  }
}

/// A 3D object explored as a person runs a fingertip over it: rings at five heights around
/// its outer surface, then two lines across its top, each a stroke (broken where the surface
/// turns away, or, on top, drops below the upper third), then rings inside its opening.
ExplorationPlan explorationStrokes(const TriangleMesh& surface) {
  const auto [low, high] = surface.bounds();
  const Vector3 axis = 0.5 * (low + high);
  const double height = high.z() - low.z();
  constexpr int kRings = 5;
  ExplorationPlan plan;
  std::vector<double> ring_z;
  for (int ring = 0; ring < kRings; ++ring) {
    ring_z.push_back(low.z() + height * (0.12 + 0.76 * ring / (kRings - 1)));
    addRing(surface, axis, ring_z.back(), false, plan.strokes);
  }
  constexpr int kAcross = 40;
  for (int direction = 0; direction < 2; ++direction) {
    const Vector3 along = direction == 0 ? Vector3::UnitX() : Vector3::UnitY();
    const double half = 0.5 * (high - low).dot(along);
    Stroke stroke;
    for (int step = 0; step <= kAcross; ++step) {
      const Vector3 below =
          Vector3(axis.x(), axis.y(), low.z() - 0.01) + (-half + 2.0 * half * step / kAcross) * along;
      const auto hit = outermostHit(surface, below, Vector3::UnitZ());
      if (hit && hit->z() > low.z() + 2.0 / 3.0 * (high.z() - low.z())) {
        stroke.push_back(*hit);
      } else {
        if (stroke.size() > 1) plan.strokes.push_back(stroke);
        stroke.clear();
      }
    }
    if (stroke.size() > 1) plan.strokes.push_back(stroke);
  }
  plan.facing.assign(plan.strokes.size(), Vector3::Zero());
  for (const Protrusion& protrusion : protrusions(surface, axis, ring_z))
    addProtrusionStrokes(surface, axis, protrusion, plan);
  // An opening at the top (a mug's): seen from above, the axis meets the surface deep down, and
  // a wall closes all around it. Its inner wall is traced in rings too, reaching in over the
  // rim as far as a finger goes.
  const auto inner_floor =
      outermostHit(surface, Vector3(axis.x(), axis.y(), low.z() - 0.01), Vector3::UnitZ());
  if (!inner_floor || inner_floor->z() > low.z() + 0.5 * height) return plan;
  const double depth = std::min(high.z() - inner_floor->z(), kFingerReachIntoOpening_m);
  std::vector<Stroke> inner;
  for (int ring = 0; ring < kInnerRings; ++ring) {
    const std::size_t before = inner.size();
    addRing(surface, axis, high.z() - depth * (0.2 + 0.75 * ring / (kInnerRings - 1)), true, inner);
    if (inner.size() != before + 1 || inner.back().size() != kRingSteps + 1) return plan;  // not enclosed
  }
  plan.inside = inner.size();
  plan.strokes.insert(plan.strokes.end(), inner.begin(), inner.end());
  plan.facing.resize(plan.strokes.size(), Vector3::Zero());
  return plan;
}

/// How much of the surface (the share of its vertices) either camera of the rig misses.
double shareOutOfView(const TriangleMesh& surface, const Transform3& T_world_left,
                      const vision::StereoRig& rig) {
  const Transform3 T_left_world = T_world_left.inverse();
  std::size_t outside = 0;
  for (const Vector3& v_world : surface.vertices) {
    const Vector3 p_left = T_left_world * v_world;
    for (const auto& [camera, p_camera] :
         {std::pair{&rig.left, p_left}, std::pair{&rig.right, rig.T_right_left * p_left}}) {
      const auto uv = camera->project(p_camera);
      if (!uv || uv->x() < 0.0 || uv->y() < 0.0 || uv->x() > camera->width - 1 ||
          uv->y() > camera->height - 1) {
        ++outside;
        break;
      }
    }
  }
  return surface.vertices.empty()
             ? 0.0
             : static_cast<double>(outside) / static_cast<double>(surface.vertices.size());
}

/// A cylinder standing on the table: `segments` sides and its two caps.
TriangleMesh cylinderMesh(double radius, double height, const Vector3& centre, int segments = 96) {
  TriangleMesh mesh;
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    const Vector3 rim = centre + Vector3(radius * std::cos(angle), radius * std::sin(angle), 0.0);
    mesh.vertices.push_back(rim);
    mesh.vertices.push_back(rim + Vector3(0.0, 0.0, height));
  }
  const auto bottom = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back(centre);
  mesh.vertices.push_back(centre + Vector3(0.0, 0.0, height));
  for (int i = 0; i < segments; ++i) {
    const auto a = static_cast<std::uint32_t>(2 * i),
               b = static_cast<std::uint32_t>(2 * ((i + 1) % segments));
    mesh.triangles.push_back({a, b, b + 1});
    mesh.triangles.push_back({a, b + 1, a + 1});
    mesh.triangles.push_back({bottom, b, a});
    mesh.triangles.push_back({bottom + 1, a + 1, b + 1});
  }
  return mesh;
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
  if (name == "paper") return {"paper", 12.5, 0.080, 12.0};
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

Scenario parseScenarioOfVersion01(const std::string& text, const std::filesystem::path& name) {
  const io::YamlNode root = io::parseYaml(text, name);
  Scenario scenario = scenarioFrom(root);
  scenario.person = hand::PersonSpec::ideal();
  scenario.calibration.method = Scenario::Calibration::Method::kPoses;
  const auto noise = root.find("noise");
  if (scenario.noise_profile == "paper" && !(noise && noise->find("image_sd")))
    scenario.image_noise_sd = 10.0;
  return scenario;
}

Scenario parseScenarioOfVersion02(const std::string& text, const std::filesystem::path& name) {
  Scenario scenario = parseScenario(text, name);
  scenario.calibration.method = Scenario::Calibration::Method::kPoses;
  return scenario;
}

const char* calibrationMethodName(Scenario::Calibration::Method method) {
  return method == Scenario::Calibration::Method::kPoses ? "poses" : "touch";
}

namespace {
// `person: ideal`, or a map whose keys not given keep the realistic person's values.
hand::PersonSpec personSpec(const io::YamlNode& node) {
  if (!node.isMap()) {
    if (node.asString() != "ideal")
      node.fail(
          "expected 'ideal', or a map of segment_sd_pct, band_offset_sd_mm, band_offset_sd_deg, "
          "band_slip_mm_per_min");
    return hand::PersonSpec::ideal();
  }
  hand::PersonSpec spec;
  for (auto [key, value, most] : {std::tuple{"segment_sd_pct", &spec.segment_sd_pct, 20.0},
                                  std::tuple{"band_offset_sd_mm", &spec.band_offset_sd_mm, 30.0},
                                  std::tuple{"band_offset_sd_deg", &spec.band_offset_sd_deg, 20.0},
                                  std::tuple{"band_slip_mm_per_min", &spec.band_slip_mm_per_min, 20.0}}) {
    if (const auto given = node.find(key)) *value = given->asDouble(0, most);
  }
  return spec;
}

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
  } else if (kind == "superquadric" || kind == "sphere" || kind == "cylinder" || kind == "model") {
    const TablePose on_table{centre.x(), centre.y(), yaw};
    if (kind == "superquadric") {
      const Vector3 size = object["size_mm"].asVector3() * kMetresPerMillimetre;
      const std::vector<double> epsilon = object["epsilon"].asDoubles(2);
      for (double e : epsilon) {
        if (e < shape::kMinEpsilon || e > shape::kMaxEpsilon)
          object["epsilon"].fail("expected exponents from 0.1 to 2");
      }
      if (size.minCoeff() < 0.005 || size.maxCoeff() > 0.2)
        object["size_mm"].fail("expected semi-axes from 5 to 200 mm");
      scenario.surface = shape::surfaceMesh(
          superquadricOnTable(size, Eigen::Vector2d(epsilon[0], epsilon[1]), on_table), 64);
    } else if (kind == "sphere") {
      const double radius = mmToM(object["radius_mm"].asDouble(5, 200));
      scenario.surface = shape::surfaceMesh(
          superquadricOnTable(Vector3::Constant(radius), Eigen::Vector2d(1.0, 1.0), on_table), 64);
    } else if (kind == "cylinder") {
      scenario.surface = cylinderMesh(mmToM(object["radius_mm"].asDouble(5, 200)),
                                      mmToM(object["height_mm"].asDouble(10, 400)), centre);
    } else {
      // The largest extent: what fits in the cameras' view and the hand's reach.
      const double size = mmToM(object["size_mm"].asDouble(20, 400));
      std::filesystem::path file = object["file"].asString();
      if (file.is_relative()) file = modelFile(file.string());
      // The file's axis that points up on the table: y, as Inventor and VRML models are drawn.
      Vector3 up_in_file = Vector3::UnitY();
      if (const auto up = object.find("up")) {
        const std::string axis = up->asString();
        const bool negative = !axis.empty() && axis.front() == '-';
        const std::string letter = negative ? axis.substr(1) : axis;
        if (letter != "x" && letter != "y" && letter != "z") up->fail("expected x, y, z, -x, -y or -z");
        up_in_file = Vector3::Unit(letter == "x" ? 0 : letter == "y" ? 1 : 2) * (negative ? -1.0 : 1.0);
      }
      try {
        scenario.surface = modelOnTable(file, size, on_table, up_in_file);
      } catch (const FileError& error) {
        object["file"].fail(error.what());
      }
    }
    ExplorationPlan plan = explorationStrokes(scenario.surface);
    scenario.strokes = std::move(plan.strokes);
    scenario.inside_strokes = plan.inside;
    scenario.stroke_facing = std::move(plan.facing);
    scenario.around_object = true;
    if (scenario.strokes.empty()) object["kind"].fail("no ring around the object meets its surface");
    scenario.planar = false;
  } else {
    object["kind"].fail("expected contour, box, superquadric, sphere, cylinder or model");
  }

  const io::YamlNode rig = root["rig"];
  scenario.camera_position_m = rig["position_mm"].asVector3() * kMetresPerMillimetre;
  scenario.camera_target_m = rig["look_at_mm"].asVector3() * kMetresPerMillimetre;
  if ((scenario.camera_target_m - scenario.camera_position_m).norm() < 0.1)
    rig["look_at_mm"].fail("expected a point at least 100 mm from the camera");
  scenario.baseline_m = mmToM(rig["baseline_mm"].asDouble(20, 1000));
  scenario.focal_px = rig["focal_px"].asDouble(100, 5000);
  if (!scenario.planar && !scenario.surface.vertices.empty() &&
      shareOutOfView(scenario.surface, scenario.T_world_left(),
                     vision::makeParallelRig(scenario.baseline_m, scenario.focal_px)) > 0.0) {
    object.fail(
        "the object does not fit in the cameras' view from rig.position_mm; expected a smaller object, or "
        "a camera farther away");
  }
  scenario.band_file = root["band"].asString();
  const io::YamlNode hand = root["hand"];
  if (const auto urdf = hand.find("urdf")) {
    // A robot: no person, no glove, no calibration of its own; encoders and an arm.
    Scenario::Robot robot;
    robot.urdf = urdf->asString();
    if (const auto encoders = root.find("encoders"))
      robot.encoder_step_deg = (*encoders)["step_deg"].asDouble(0.001, 5);
    if (const auto mount = root.find("band_mount")) {
      robot.band_mount_sd_mm = (*mount)["sd_mm"].asDouble(0, 20);
      robot.band_mount_sd_deg = (*mount)["sd_deg"].asDouble(0, 20);
    }
    const io::YamlNode wrist = root["wrist"];
    const std::string source = wrist.asString();
    if (source != "band" && source != "given") wrist.fail("expected band or given");
    robot.wrist = source == "band" ? Scenario::Robot::Wrist::kBand : Scenario::Robot::Wrist::kGiven;
    for (const char* human : {"person", "glove"}) {
      if (const auto key = root.find(human))
        key->fail("a robot explores here (hand.urdf): expected no '" + std::string(human) + "'");
    }
    scenario.robot = robot;
    scenario.tremor_m = 0.0;
  } else {
    scenario.hand = {mmToM(hand["length_mm"].asDouble(100, 300)),
                     mmToM(hand["breadth_mm"].asDouble(30, 195))};
    if (const auto person = root.find("person")) scenario.person = personSpec(*person);
    scenario.glove_profile = root["glove"]["profile"].asString();
    scenario.glove_noise_raw = root["glove"]["noise_raw"].asDouble(0, 50);
  }
  const io::YamlNode op = root["operator"];
  scenario.hover_m = mmToM(op["hover_mm"].asDouble(2, 200));
  scenario.transition_s = op["transition_s"].asDouble(0.2, 20);
  if (!scenario.robot) {
    scenario.tremor_m = mmToM(op["tremor_mm"].asDouble(0, 5));
    scenario.hold_sd_deg = op["calibration_hold_sd_deg"].asDouble(0, 30);
  }
  if (const auto pace = op.find("pace_mm_s")) scenario.pace_m_s = mmToM(pace->asDouble(1, 1000));
  if (const auto strategy = op.find("strategy")) {
    const std::string name = strategy->asString();
    if (name != "sweep" && name != "guided") strategy->fail("expected sweep or guided");
    scenario.strategy = name == "guided" ? Scenario::Strategy::kGuided : Scenario::Strategy::kSweep;
    if (scenario.strategy == Scenario::Strategy::kGuided && scenario.planar)
      strategy->fail("guided needs a 3D object (object kind model or solid): a printout has its strokes");
  }
  if (const auto fingers = op.find("fingers")) {
    if (!fingers->isSequence() || fingers->size() == 0)
      fingers->fail("expected a list of fingers, e.g. [index, middle, ring, little, thumb]");
    scenario.fingers.clear();
    for (const io::YamlNode& name : fingers->elements()) {
      try {
        scenario.fingers.push_back(hand::fingerFromName(name.asString()));
      } catch (const std::invalid_argument&) {
        name.fail("expected thumb, index, middle, ring or little");
      }
    }
  }
  scenario.shape = scenario.planar ? shape::ShapeKind::kPlane : shape::ShapeKind::kSuperquadrics;
  if (const auto analysis = root.find("analysis")) {
    const io::YamlNode shape_name = (*analysis)["shape"];
    const auto parsed = shape::parseShapeKind(shape_name.asString());
    if (!parsed) shape_name.fail("expected plane, box, superquadric or superquadrics");
    scenario.shape = *parsed;
  }
  if (const auto calibration = root.find("calibration")) {
    if (const auto method = calibration->find("method")) {
      const std::string name = method->asString();
      if (scenario.robot) {
        // A robot has no glove or bones to calibrate: its band's mount, from touches, or nothing.
        if (name != "touch" && name != "none")
          method->fail("a robot (hand.urdf): expected touch (its band's mount from touches) or none");
        scenario.robot->mount_by_touch = name == "touch";
      } else {
        if (name != "poses" && name != "touch") method->fail("expected poses or touch");
        scenario.calibration.method =
            name == "poses" ? Scenario::Calibration::Method::kPoses : Scenario::Calibration::Method::kTouch;
      }
    }
    if (const auto touches = calibration->find("touches"))
      scenario.calibration.touches = static_cast<int>(touches->asInteger(6, 1000));
    if (const auto closing = calibration->find("closing_touches"))
      scenario.calibration.closing_touches = static_cast<int>(closing->asInteger(0, 1000));
    if (const auto sheet = calibration->find("sheet")) scenario.calibration.sheet = sheet->asString();
  }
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
  if (const auto light = noise.find("light_k")) scenario.light_k = light->asDouble(2700, 6500);
  scenario.white_balance_k =
      noise.find("white_balance_k") ? noise["white_balance_k"].asDouble(2700, 6500) : scenario.light_k;
  if (const auto stops = noise.find("exposure_stops")) scenario.exposure_stops = stops->asDouble(-1, 1);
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

std::vector<std::string> shippedScenarios() {
  const std::filesystem::path folder = modelFile("scenarios");
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  // The paper's four, in its order, ahead of the solids.
  const auto rank = [](const std::string& name) {
    const std::array<std::string_view, 4> paper{"circle", "triangle", "grid", "box"};
    return std::find(paper.begin(), paper.end(), name) - paper.begin();
  };
  std::sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return std::pair(rank(a), a) < std::pair(rank(b), b);
  });
  return names;
}

std::filesystem::path scenarioPath(const std::string& name_or_file) {
  if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml")) return name_or_file;
  std::filesystem::path file = modelFile("scenarios/" + name_or_file + ".yaml");
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const std::string& name : shippedScenarios()) known += (known.empty() ? "" : ", ") + name;
    throwInvalidArgument("--scenario", "there is no scenario '" + name_or_file + "'; the shipped ones are " +
                                           known + ", or give a scenario file (docs/scenarios.md)");
  }
  return file;
}

}  // namespace hx::sim
