// SPDX-License-Identifier: MIT
/// @file Exploration scenarios: what is on the table, where the cameras are, who explores it
/// and how. A documented YAML in models/scenarios/ (docs/scenarios.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/transform.h"
#include "core/triangle_mesh.h"
#include "hand/human_hand.h"
#include "hand/person.h"
#include "shape/shape_fit.h"

namespace hx::sim {

/// One continuous trace of the fingertip over the object, world frame (metres).
using Stroke = std::vector<Vector3>;

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 40.0;
  std::uint64_t seed = 1;
  /// What the fingertip follows, stroke by stroke; lifts between strokes.
  std::vector<Stroke> strokes;
  /// The true touched geometry for the ground-truth error: the strokes' segments.
  bool planar = true;  ///< a printout on the table (plane fit meaningful), else a 3D object
  /// What the session's points are fitted with (`analysis: {shape: KIND}`): by default a
  /// printout's plane, or a solid's superquadrics.
  shape::ShapeKind shape = shape::ShapeKind::kPlane;
  /// A 3D object's true surface, world frame: what its fitted shape is measured against
  /// (empty for a printout).
  TriangleMesh surface;
  // Rig: the left camera's position and what it looks at, world frame.
  Vector3 camera_position_m = Vector3(0.0, -0.55, 0.50);
  Vector3 camera_target_m = Vector3(0.0, 0.0, 0.06);
  double baseline_m = 0.12;
  double focal_px = 700.0;
  std::filesystem::path band_file;  ///< relative to models/ unless absolute
  hand::HandDimensions hand;
  /// A robot explores instead of a person (`hand: {urdf: FILE}`, relative to models/): its hand
  /// read from URDF with its fingertips' sidecar, its encoders' step (`encoders: {step_deg}`),
  /// and where the wrist pose comes from (`wrist: band | given`): the band on the robot's
  /// wrist, tracked by the cameras, or the arm's forward kinematics; and how far the band's
  /// mount is from where its drawing puts it (`band_mount: {sd_mm, sd_deg}`, per axis).
  struct Robot {
    std::filesystem::path urdf;
    double encoder_step_deg = 0.1;
    enum class Wrist { kBand, kGiven } wrist = Wrist::kBand;
    double band_mount_sd_mm = 0.3;
    double band_mount_sd_deg = 0.2;
    /// `calibration: {method: touch}`: before exploring, the arm touches the calibration
    /// sheet's dots and the band's mount is calibrated from those touches (with the band on
    /// its wrist and the best method). `none`, or no `calibration`: the mount as drawn.
    bool mount_by_touch = false;
  };
  std::optional<Robot> robot;
  /// How the person differs from the hand model: their bones and where their band sits
  /// (`person:`; absent, a realistic person; `person: ideal`, the model itself).
  hand::PersonSpec person;
  std::string glove_profile = "paper-23";
  // Operator.
  double hover_m = 0.015;     ///< fingertip height when lifted between strokes
  double transition_s = 1.2;  ///< lift, move to the next stroke, lower
  double tremor_m = 0.0002;   ///< wrist tremor amplitude (8-12 Hz)
  /// Tracing speed; 0: whatever fills the duration. At a faster pace the operator is done
  /// early and holds the hand above the end of the last stroke.
  double pace_m_s = 0.0;
  /// How the operator explores a 3D object (`operator: {strategy: sweep | guided}`): the
  /// fixed pattern of `strokes` (sweep), or, after the first of them, where the session's
  /// guide (explore/touch_guide.h) asks, stroke by stroke, until it says the object is known.
  enum class Strategy { kSweep, kGuided } strategy = Strategy::kSweep;
  /// The fingers that trace, stroke by stroke in turn (`operator.fingers`); the paper's
  /// operator used the index alone.
  std::vector<hand::Finger> fingers{hand::Finger::kIndex};
  /// The strokes go around a solid (its rings and lines across the top): the hand turns to
  /// meet each ring from outside, and moves between strokes over the object's top.
  bool around_object = false;
  /// The last this many strokes run inside the object's opening (a mug's inner wall): the hand
  /// reaches in from above, over the rim, the fingertip pressing outwards.
  std::size_t inside_strokes = 0;
  /// Per stroke (or none), the horizontal way the touched surface faces where that is not away
  /// from the object's axis: a handle's flanks, pressed from beside. Zero: away from the axis.
  std::vector<Vector3> stroke_facing;
  // Noise and rates: a named profile (noiseProfile()), then the file's own values.
  std::string noise_profile = "paper";
  double frame_rate_hz = 12.5;  ///< stereo frames the tracker gets per second
  /// From a frame's capture to its tracked pose reaching the session: the camera stream runs
  /// this far behind the glove.
  double frame_latency_s = 0.08;
  double image_noise_sd = 2.5;
  /// The room's light and the cameras' white balance, colour temperatures (`noise: {light_k,
  /// white_balance_k}`, 2700 to 6500 K; the balance defaults to the light), and the exposure
  /// against the scene as drawn (`exposure_stops`, -1 to 1).
  double light_k = 6500.0;
  double white_balance_k = 6500.0;
  double exposure_stops = 0.0;
  double glove_noise_raw = 0.5;
  double hold_sd_deg = 4.0;  ///< how well the operator holds the calibration poses
  /// How the best method calibrates (`calibration: {method, touches}`): the held poses alone,
  /// or the held poses and then touches on the calibration sheet (sim/touch_routine.h), which
  /// lies on the table centred at the world's origin. The paper method always calibrates from
  /// the paper's two poses.
  struct Calibration {
    enum class Method { kPoses, kTouch };
    Method method = Method::kTouch;
    int touches = 60;
    /// After exploring, the operator touches the sheet this many times more, and the
    /// calibration is solved again from all the touches: the band's creep over the session is
    /// then seen from both ends (SimulatedExploration::close()). 0: not closed. A robot's
    /// mount does not creep, and its sessions are not closed.
    int closing_touches = 12;
    std::string sheet = "a4";
  } calibration;
  /// A failing camera, for testing what the session does with bad frames: every Nth frame
  /// (0: never) comes black, saturated, at the wrong size, or not at all (dropped).
  struct CameraFaults {
    int black_every = 0, saturated_every = 0, wrong_size_every = 0, drop_every = 0;
  } camera_faults;
  /// No file key: an error budget (sim/error_budget.h) gives the pipeline the true band pose
  /// instead of the tracked one.
  bool band_pose_from_truth = false;
  /// The rig's placement: T_world_left.
  Transform3 T_world_left() const;
  double pathLength() const;
};

/// The named noise profiles, what a scenario's `noise: {profile: NAME}` starts from.
/// **paper**: the paper's system, chosen so that its method gives about the paper's figures
/// (docs/scenarios.md): 12.5 stereo frames a second, as many as the paper's grid session
/// registered points per second of contact, a tracked frame arriving one frame period
/// (80 ms) after its capture, and camera noise of sd 12 (8-bit units).
/// **lab**: a current setup, 30 Hz cameras, 35 ms from capture to pose, noise of sd 2.5.
struct NoiseProfile {
  std::string name;
  double frame_rate_hz;
  double frame_latency_s;
  double image_noise_sd;
};
/// @throws std::invalid_argument for an unknown name, listing the known ones.
NoiseProfile noiseProfile(const std::string& name);

/// Reads a scenario. @throws hx::FileError naming file and line.
Scenario readScenario(const std::filesystem::path& file);

/// Reads a scenario from its text; errors name `name` as the file.
Scenario parseScenario(const std::string& text, const std::filesystem::path& name);
/// A scenario as version 0.1 ran it, to replay that version's recordings: its only person was
/// the hand model itself (`person: ideal`), and its paper profile's camera noise had sd 10,
/// where the file does not give its own.
Scenario parseScenarioOfVersion01(const std::string& text, const std::filesystem::path& name);
/// "poses" or "touch".
const char* calibrationMethodName(Scenario::Calibration::Method method);
/// A scenario as version 0.2 ran it, to replay that version's recordings: it calibrated from
/// the held poses alone.
Scenario parseScenarioOfVersion02(const std::string& text, const std::filesystem::path& name);
/// A shipped scenario by name (circle, triangle, grid, box, sphere, mug ...) or a path to a file.
std::filesystem::path scenarioPath(const std::string& name_or_file);
/// The names of the shipped scenarios (models/scenarios), the paper's first, then the rest
/// in alphabetical order.
std::vector<std::string> shippedScenarios();

}  // namespace hx::sim
