// SPDX-License-Identifier: MIT
#include "sim/simulated_exploration.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/contact_cloud.h"
#include "explore/touch_collector.h"
#include "glove/encoders.h"
#include "hand/kinematics.h"
#include "shape/nearest_points.h"
#include "sim/pose_hold.h"
#include "sim/surface_walk.h"
#include "vision/calibration_sheet.h"

namespace hx::sim {

namespace {
constexpr double kGloveRateHz = 100.0;
// The cameras' own frame interval, which sets the exposure (motion blur), whatever share of
// the frames the tracker gets (Scenario::frame_rate_hz).
constexpr double kCameraFrameInterval_s = 1.0 / 30.0;
// How long before each press of the touch routine its frames are rendered and tracked.
constexpr double kTouchTrackingLead_s = 0.3;

// What a failing camera delivers instead of frame `frame.index` (Scenario::camera_faults).
void applyCameraFaults(const Scenario::CameraFaults& faults, vision::StereoFrame& frame) {
  const long long n = frame.index + 1;
  const auto every = [n](int period) { return period > 0 && n % period == 0; };
  if (every(faults.black_every)) {
    frame.left.setTo(cv::Scalar::all(0));
    frame.right.setTo(cv::Scalar::all(0));
  } else if (every(faults.saturated_every)) {
    frame.left.setTo(cv::Scalar::all(255));
  } else if (every(faults.wrong_size_every)) {
    cv::Mat small;
    cv::resize(frame.right, small, cv::Size(frame.right.cols / 2, frame.right.rows / 2));
    frame.right = small;
  }
}

// The robot's contact switches close above this force, as a threshold on a finger's effort.
constexpr double kRobotContactForce_N = 0.5;
/// Guided, the person comes in from this far off the marker, and traces a stroke of at least
/// the shorter length (then on until what is ahead is known) and at most the longer.
constexpr double kGuidedApproach_m = 0.04;
constexpr double kGuidedStrokeMin_m = 0.03;
constexpr double kGuidedStrokeMax_m = 1.0;
/// How far ahead along the surface the person looks for what is unknown.
constexpr double kGuidedLookAhead_m = 0.02;
/// A new trace goes this far beside the nearest known contact, as rings 2 cm apart cover a
/// mug to within 5 mm.
constexpr double kGuidedSpacing_m = 0.02;
/// The trace's last points (3 mm apart) do not count as known beside it: the last 3 cm.
constexpr std::size_t kGuidedTrailLag = 10;
/// A person whose finger has got no further than this over the last 6 cm traced (round a box's
/// corner, back and forth over an edge) lifts it and asks anew.
constexpr double kGuidedStuckWithin_m = 0.02;
constexpr std::size_t kGuidedStuckSteps = 20;

// A robot's calibration by touch: its links are its URDF and its encoders read its joints, so
// only its band's mount moves. The arm puts the fingertip where it is sent; what scatters a
// touch is the tracker's band pose.
calibration::TouchCalibrationOptions robotTouchCalibration(const Scenario::Robot& robot) {
  calibration::TouchCalibrationOptions options;
  options.touch_sd_mm = 0.5;
  options.bone_scale_sd = 1e-6;
  options.glove_offset_sd_deg = 1e-4;
  options.glove_gain_sd_deg = 1e-4;
  options.band_offset_sd_mm = std::max(robot.band_mount_sd_mm, 0.05);
  options.band_offset_sd_deg = std::max(robot.band_mount_sd_deg, 0.05);
  options.band_slip_mm_per_min = 0.0;  // a mount holds still
  return options;
}

}  // namespace

SimulatedExploration::SimulatedExploration(Scenario scenario, Method method,
                                           std::optional<std::uint64_t> seed,
                                           explore::ExplorationRecorder* recorder,
                                           explore::ExplorationPlayback* playback)
    : scenario_(std::move(scenario)),
      hand_(hand::makeHumanHand(scenario_.hand)),
      person_(scenario_.person, hand_.model, hand::defaultT_band_wrist(), seed.value_or(scenario_.seed)),
      playback_(playback),
      recorder_(recorder) {
  if (seed) scenario_.seed = *seed;
  std::mt19937_64 rng(scenario_.seed + 101);
  if (scenario_.robot) {
    // A robot: its encoders read its joints, exactly to their step; no calibration.
    std::filesystem::path urdf = scenario_.robot->urdf;
    if (urdf.is_relative()) urdf = modelFile(urdf.string());
    robot_ = hand::loadUrdfHand(urdf, hand::readUrdfTips(hand::tipsSidecarPathFor(urdf)));
    T_band_wrist_mount_ = hand::bandMountOf(robot_->model);
    // The robot is its URDF to well within a millimetre; its band's mount is where its drawing
    // puts it to within the parts' tolerances, and it does not slip.
    hand::PersonSpec mount;
    mount.segment_sd_pct = 0.0;
    mount.band_offset_sd_mm = scenario_.robot->band_mount_sd_mm;
    mount.band_offset_sd_deg = scenario_.robot->band_mount_sd_deg;
    mount.band_slip_mm_per_min = 0.0;
    person_ = hand::Person(mount, robot_->model, T_band_wrist_mount_, scenario_.seed);
    profile_ = std::make_unique<glove::GloveProfile>(
        glove::encoderProfile(robot_->model, urdf.stem().string(), scenario_.robot->encoder_step_deg));
    calibration_ = std::make_unique<glove::GloveCalibration>(glove::encoderCalibration(*profile_));
    if (recorder) recorder->calibrationPoses({});
  } else {
    profile_ = std::make_unique<glove::GloveProfile>(
        glove::readGloveProfile(glove::gloveProfilePath(scenario_.glove_profile), hand_.model));
    glove::SimulatedGloveOptions glove_options;
    glove_options.seed = scenario_.seed;
    glove_options.sensors.noise_raw = scenario_.glove_noise_raw;
    glove_ = std::make_unique<glove::SimulatedGlove>(*profile_, hand_.model, glove_options);

    // The operator calibrates first: every pose of the model, held for a second.
    PoseHoldOptions hold;
    hold.hold_sd_deg = scenario_.hold_sd_deg;
    // Simulated either way, so that the random sequence after it is the same in a replay.
    std::vector<glove::PoseRecording> recordings = simulateHeldPoses(*glove_, hand_.model, hold, rng);
    if (playback_) recordings = playback_->calibrationPoses();
    if (recorder) recorder->calibrationPoses(recordings);
    glove::CalibrationOptions calibration_options;
    calibration_options.method = method;
    calibration_ = std::make_unique<glove::GloveCalibration>(
        glove::calibrateGlove(*profile_, hand_.model, recordings, calibration_options));
  }

  vision::BandSpec band = vision::readBandSpec(
      scenario_.band_file.is_absolute() ? scenario_.band_file : modelFile(scenario_.band_file.string()));
  vision::StereoRig rig = vision::makeParallelRig(scenario_.baseline_m, scenario_.focal_px);
  SceneOptions scene;
  scene.seed = scenario_.seed;
  scene.noise_sd = scenario_.image_noise_sd;
  scene.light_k = scenario_.light_k;
  scene.white_balance_k = scenario_.white_balance_k;
  scene.exposure_stops = scenario_.exposure_stops;
  renderer_ = std::make_unique<StereoRenderer>(band, rig, scene);
  // The person moves their own hand so that its fingertip is on the object; the glove senses
  // their joints, and the pipeline puts those on the model's bones.
  operator_ = robot_ ? std::make_unique<SimulatedOperator>(scenario_, robot_->model, OperatorBody::kRobot)
                     : std::make_unique<SimulatedOperator>(scenario_, person_.hand());

  // The cameras and the glove run on their own clocks: the first frame falls anywhere within
  // a glove sample period.
  camera_phase_s_ = std::uniform_real_distribution<double>(0.0, 1.0 / kGloveRateHz)(rng);
  T_world_left_ = scenario_.T_world_left();
  explore::PipelineOptions options;
  options.method = method;
  options.T_world_left = T_world_left_;
  // Where the setup assumes the band: a person's where bands are worn, a robot's on its mount.
  options.T_band_wrist = robot_ ? T_band_wrist_mount_ : hand::defaultT_band_wrist();
  options.tracker_seed = scenario_.seed;
  options.band_pose_from_truth = scenario_.band_pose_from_truth;
  // Our method follows the room's light; the paper's keeps the spec's colours. A recording
  // from before sessions could replays without.
  options.learn_band_colours =
      method == Method::kBest && (playback_ == nullptr || playback_->learnsBandColours());
  options.soft_blob_centres = playback_ == nullptr || playback_->softBlobCentres();
  // The best method goes on to calibrate by touch; the paper's keeps its two poses. A robot
  // whose band is tracked may calibrate its band's mount by touch.
  const bool by_touch =
      robot_ ? scenario_.robot->mount_by_touch && scenario_.robot->wrist == Scenario::Robot::Wrist::kBand
             : scenario_.calibration.method == Scenario::Calibration::Method::kTouch;
  if (method == Method::kBest && by_touch) {
    // A replay takes the recorded touches (a recording from before they were recorded runs
    // the routine again, which gives the same).
    std::optional<std::vector<calibration::Touch>> touches;
    if (playback_) touches = playback_->calibrationTouches();
    if (!touches)
      touches = touchRoutine(band, rig, scene, options, scenario_.calibration.touches, scenario_.seed);
    scene_ = scene;
    routine_options_ = options;
    held_pose_calibration_ = *calibration_;
    routine_touches_ = *touches;
    if (recorder) recorder->calibrationTouches(*touches);
    try {
      hand_calibration_ = calibration::calibrateByTouch(
          robot_ ? robot_->model : hand_.model, *calibration_, options.T_band_wrist, *touches,
          robot_ ? robotTouchCalibration(*scenario_.robot) : calibration::TouchCalibrationOptions{});
    } catch (const std::invalid_argument& error) {
      // Touches go missing where the band is lost: say so, since that is what to mend.
      if (routine_frames_ == 0 || 2 * routine_frames_tracked_ >= routine_frames_) throw;
      throw std::invalid_argument(std::string(error.what()) + "; the band was tracked in only " +
                                  std::to_string(routine_frames_tracked_) + " of the " +
                                  std::to_string(routine_frames_) +
                                  " frames around the presses: check the band's light and colours "
                                  "(the scenario's noise: light_k, white_balance_k, exposure_stops)");
    }
    hand_calibration_->provenance.source =
        "simulation: " + scenario_.name + " (seed " + std::to_string(scenario_.seed) + ")";
    hand_calibration_->provenance.hand_length_m = scenario_.hand.length_m;
    hand_calibration_->provenance.hand_breadth_m = scenario_.hand.breadth_m;
    if (!robot_) calibrated_model_ = hand_calibration_->scaledModel(hand_.model);
    *calibration_ = hand_calibration_->glove;
    options.T_band_wrist = hand_calibration_->T_band_wrist;
    options.hand_calibration = &*hand_calibration_;
  }
  const hand::HandModel& pipeline_model = robot_              ? robot_->model
                                          : calibrated_model_ ? *calibrated_model_
                                                              : hand_.model;
  pipeline_ = std::make_unique<explore::ExplorationPipeline>(pipeline_model, *calibration_, std::move(band),
                                                             std::move(rig), options, recorder);
  // A recording closed by touches replays closed from its start: every contact, the hand shown
  // and what is retargeted from it are on the calibration the session ended with. A recording
  // from before sessions were closed replays as it ran.
  if (playback_ && hand_calibration_ && !robot_) {
    if (const std::optional<std::vector<calibration::Touch>> closing = playback_->closingTouches())
      closeOn(*closing);
  }

  for (const Stroke& stroke : operator_->strokes()) addStrokeTruth(stroke);
  if (scenario_.strategy == Scenario::Strategy::kGuided)
    guide_.emplace(pipeline_->session().model(),
                   explore::HandReach{pipeline_->rig(), pipeline_->T_world_left()});
  truth_.solid = !scenario_.planar;
  truth_.surface = scenario_.surface;
  truth_.seed = scenario_.seed;
  if (robot_) {
    truth_.robot = {scenario_.robot->urdf.string(),
                    scenario_.robot->wrist == Scenario::Robot::Wrist::kBand ? "band" : "given",
                    scenario_.robot->encoder_step_deg,
                    scenario_.robot->band_mount_sd_mm,
                    scenario_.robot->band_mount_sd_deg,
                    person_.bandOffset_mm(),
                    person_.bandOffset_deg()};
  } else {
    truth_.person = {scenario_.person, person_.boneScaleRms_pct(), person_.bandOffset_mm(),
                     person_.bandOffset_deg()};
  }
}

glove::GloveSample SimulatedExploration::encoderSample(Timestamp t, const OperatorState& state) const {
  glove::GloveSample sample;
  sample.time = t;
  sample.raw =
      glove::encoderReadings(*profile_, robot_->model, state.theta, scenario_.robot->encoder_step_deg);
  for (hand::Finger finger : robot_->model.fingers()) {
    const int f = static_cast<int>(finger);
    sample.contact[f] = state.force_N[f] > kRobotContactForce_N;
  }
  return sample;
}

void SimulatedExploration::addStrokeTruth(const Stroke& stroke) {
  for (std::size_t i = 1; i < stroke.size(); ++i) truth_.geometry.push_back({stroke[i - 1], stroke[i]});
}

Stroke SimulatedExploration::nextSweepStroke() const {
  Stroke sweep = scenario_.strokes[operator_->strokes().size() % scenario_.strokes.size()];
  double length = 0.0;
  for (std::size_t i = 1; i < sweep.size(); ++i) {
    length += (sweep[i] - sweep[i - 1]).norm();
    if (length > kGuidedStrokeMax_m) {
      sweep.resize(i + 1);
      break;
    }
  }
  return sweep;
}

std::optional<SimulatedExploration::GuidedStroke> SimulatedExploration::guidedStroke(
    const explore::TouchAdvice& advice) const {
  const TriangleMesh& surface = scenario_.surface;
  std::optional<SurfaceHit> hit;
  if (advice.kind == explore::TouchAdvice::Kind::kHere) {
    // The person comes in against the marker's normal until the fingertip meets the object;
    // where it meets nothing there, towards where the earlier touches were.
    const Vector3 from = advice.p_world + kGuidedApproach_m * advice.normal_world;
    hit = firstHit(surface, from, -advice.normal_world, 2.5 * kGuidedApproach_m);
    const std::vector<explore::ContactPoint>& contacts = pipeline_->session().contacts();
    if (!hit && !contacts.empty()) {
      Vector3 centre = Vector3::Zero();
      for (const explore::ContactPoint& contact : contacts)
        centre += contact.p_world / static_cast<double>(contacts.size());
      hit = firstHit(surface, from, centre - from, 1.0);
    }
  }
  const double lowest_z = guide_->reach().table_clearance_m;
  if (hit && hit->p_world.z() < lowest_z) hit.reset();
  if (!hit) return std::nullopt;
  // The person traces on beside what the screen shows known, as one lays a trace beside the
  // last: kGuidedSpacing_m from the nearest known contact, where the surface is still unknown
  // (the trace they leave counts as known at once, as the screen shows it). They lift once
  // nothing ahead is unknown.
  const surface::GpSurface& gp = guide_->surface().surface();
  const double tolerance = guide_->options().tolerance_m;
  std::vector<Vector3> known;
  for (const explore::ContactPoint& contact : pipeline_->session().contacts())
    known.push_back(contact.p_world);
  const shape::NearestPoints known_nearest(known);
  std::vector<Vector3> trail;
  const auto known_within = [&](const Vector3& p) {
    double nearest = known_nearest.distance(p);
    for (std::size_t i = 0; i + kGuidedTrailLag < trail.size(); ++i)
      nearest = std::min(nearest, (trail[i] - p).norm());
    return nearest;
  };
  const auto unknown = [&](const Vector3& p) {
    return p.z() > lowest_z + 0.005 && known_within(p) > 0.6 * kGuidedSpacing_m &&
           gp.predict(p).sd_m() > tolerance;
  };
  // How far a heading strays from the trace beside the known, and how sharply it turns.
  const auto cost = [&](const Vector3& ahead, double turn_deg) {
    return std::abs(known_within(ahead) - kGuidedSpacing_m) + 0.002 * std::abs(turn_deg) / 90.0;
  };
  const explore::HandReach& reach = guide_->reach();
  GuidedStroke guided;
  const auto steer = [&](const SurfaceHit& here, const Vector3& heading,
                         double walked) -> std::optional<Vector3> {
    // The hand keeps to where the guide says it reaches, coming in the way its arrow shows.
    const std::optional<Vector3> from = reach.approachFrom(here.p_world, here.normal_world);
    if (!from || !reach.whyNot(here.p_world, here.normal_world, std::nullopt).empty()) return std::nullopt;
    guided.facing.push_back(*from);
    trail.push_back(here.p_world);
    if (trail.size() > kGuidedStuckSteps &&
        (trail.back() - trail[trail.size() - 1 - kGuidedStuckSteps]).norm() < kGuidedStuckWithin_m)
      return std::nullopt;
    std::optional<Vector3> best;
    double least = 1e300;
    for (const double turn_deg : {0.0, -20.0, 20.0, -40.0, 40.0, -60.0, 60.0, -90.0, 90.0}) {
      const Vector3 turned = Eigen::AngleAxisd(degToRad(turn_deg), here.normal_world) * heading;
      const Vector3 ahead = here.p_world + kGuidedLookAhead_m * turned;
      if (!unknown(ahead)) continue;
      const double c = cost(ahead, turn_deg);
      if (c < least) least = c, best = turned;
    }
    if (!best && walked > kGuidedStrokeMin_m) return std::nullopt;
    return best.value_or(heading);
  };
  Vector3 along = Vector3::Zero();
  double least = 1e300;
  const Vector3 n = hit->normal_world;
  const Vector3 u = (std::abs(n.z()) < 0.9 ? Vector3::UnitZ() : Vector3::UnitX()).cross(n).normalized();
  for (int k = 0; k < 8; ++k) {
    const Vector3 heading = Eigen::AngleAxisd(std::numbers::pi * k / 4.0, n) * u;
    const Vector3 ahead = hit->p_world + kGuidedLookAhead_m * heading;
    const double c = unknown(ahead) ? cost(ahead, 0.0) : 1e3;
    if (c < least) least = c, along = heading;
  }
  guided.points = walkSurface(surface, *hit, along, kGuidedStrokeMax_m, 0.003, lowest_z, steer);
  // The last point is where the walk stopped, before its steer was asked.
  guided.points.resize(std::min(guided.points.size(), guided.facing.size()));
  if (guided.points.size() < 2) return std::nullopt;
  return guided;
}

void SimulatedExploration::followGuide(double frame_time) {
  if (!guide_ || guide_done_) return;
  // The glove samples of the next frame run to frame_time + latency: before the last stroke
  // ends there, the person looks at the screen and takes the next one from the guide.
  if (frame_time + scenario_.frame_latency_s + 1.0 / scenario_.frame_rate_hz < operator_->tracingEnd_s())
    return;
  const explore::TouchAdvice& advice = guide_->update(pipeline_->session());
  advice_given_.push_back(advice);
  if (advice.kind == explore::TouchAdvice::Kind::kKnown) {
    guide_done_ = true;
    return;
  }
  // Told to touch anywhere, or where the marker led to no surface: the sweep's next stroke.
  const GuidedStroke stroke = guidedStroke(advice).value_or(GuidedStroke{nextSweepStroke(), {}});
  operator_->addStroke(stroke.points, stroke.facing);
  addStrokeTruth(stroke.points);
}

bool SimulatedExploration::step() {
  vision::StereoFrame frame;
  followGuide(camera_phase_s_ + static_cast<double>(frame_index_) / scenario_.frame_rate_hz);
  if (guide_done_ && camera_phase_s_ + static_cast<double>(frame_index_) / scenario_.frame_rate_hz >
                         operator_->tracingEnd_s() + scenario_.transition_s)
    return false;
  if (playback_) {
    // The recorded glove samples up to the next frame, then the frame.
    for (;;) {
      std::optional<explore::ExplorationPlayback::Event> event = playback_->next();
      if (!event) return false;
      if (auto* sample = std::get_if<glove::GloveSample>(&*event)) {
        pipeline_->addGloveSample(*sample);
        continue;
      }
      if (auto* wrist = std::get_if<explore::WristPose>(&*event)) {
        pipeline_->addWristPose(wrist->time, wrist->T_world_wrist);
        addContactTruth();
        ++frame_index_;
        return true;
      }
      frame = std::move(std::get<vision::StereoFrame>(*event));
      if (frame.left.empty()) {
        // Recorded as rendered: the same scene at the same time renders the same pixels.
        const double frame_time = frame.time.seconds();
        const Timestamp exposure_start =
            Timestamp::fromSeconds(std::max(0.0, frame_time - kCameraFrameInterval_s));
        const Transform3 T_left_band_before = T_world_left_.inverse() * operator_->wristAt(exposure_start) *
                                              person_.T_band_wrist(exposure_start.seconds()).inverse();
        const vision::StereoFrame recorded = std::move(frame);
        frame = renderer_->render(
            recorded.time, recorded.index, recorded.T_left_band_true,
            recorded.T_left_band_true ? std::optional<Transform3>(T_left_band_before) : std::nullopt);
        applyCameraFaults(scenario_.camera_faults, frame);
        playback_->checkRendered(frame);
      }
      break;
    }
  } else {
    const double frame_time = camera_phase_s_ + frame_index_ / scenario_.frame_rate_hz;
    if (frame_time > scenario_.duration_s) return false;
    // The glove samples until this frame's pose arrives, then the frame.
    while (glove_index_ / kGloveRateHz <= frame_time + scenario_.frame_latency_s) {
      const Timestamp t = Timestamp::fromSeconds(glove_index_ / kGloveRateHz);
      const OperatorState state = operator_->at(t);
      pipeline_->addGloveSample(robot_ ? encoderSample(t, state)
                                       : glove_->sample(t, state.theta, state.force_N));
      ++glove_index_;
    }
    const Timestamp t = Timestamp::fromSeconds(frame_time);
    if (robot_ && scenario_.robot->wrist == Scenario::Robot::Wrist::kGiven) {
      // The arm's forward kinematics give the wrist pose: nothing to render or track.
      pipeline_->addWristPose(t, operator_->wristAt(t));
      addContactTruth();
      ++frame_index_;
      return true;
    }
    const Transform3 T_left_band =
        T_world_left_.inverse() * operator_->wristAt(t) * person_.T_band_wrist(t.seconds()).inverse();
    const Timestamp exposure_start =
        Timestamp::fromSeconds(std::max(0.0, frame_time - kCameraFrameInterval_s));
    const Transform3 T_left_band_before = T_world_left_.inverse() * operator_->wristAt(exposure_start) *
                                          person_.T_band_wrist(exposure_start.seconds()).inverse();
    const Scenario::CameraFaults& faults = scenario_.camera_faults;
    if (faults.drop_every > 0 && (frame_index_ + 1) % faults.drop_every == 0) {
      ++frame_index_;  // this frame never arrives
      return true;
    }
    frame = renderer_->render(t, frame_index_, T_left_band, T_left_band_before);
    applyCameraFaults(faults, frame);
  }
  pipeline_->addFrame(std::move(frame));
  const vision::StereoFrame& last_frame = pipeline_->lastFrame();
  const vision::TrackResult& last_track = pipeline_->lastTrack();
  explore::TrackedFrame tracked{last_frame.time.seconds(), last_track.status, last_track.quality,
                                last_frame.band_visible_true.value_or(false)};
  if (last_track.T_left_band && last_frame.T_left_band_true) {
    const Transform3& T_left_band = *last_frame.T_left_band_true;
    tracked.position_error_mm =
        mToMm((last_track.T_left_band->translation() - T_left_band.translation()).norm());
    tracked.rotation_error_deg = radToDeg(rotationDistance(*last_track.T_left_band, T_left_band));
    tracked.pose_mahalanobis_sq = vision::poseErrorMahalanobisSq(last_track, T_left_band);
  }
  truth_.tracked_frames.push_back(tracked);
  addContactTruth();
  ++frame_index_;
  return true;
}

void SimulatedExploration::addContactTruth() {
  // At each new contact: where its fingertip truly was, and the glove's joint error over the
  // joints it senses.
  const auto& contacts = pipeline_->session().contacts();
  for (; contacts_checked_ < contacts.size(); ++contacts_checked_) {
    const explore::ContactPoint& contact = contacts[contacts_checked_];
    const hand::JointVector truth = operator_->at(contact.time).theta;
    const hand::HandModel& true_hand = robot_ ? robot_->model : person_.hand();
    truth_.contact_fingertips.push_back(
        operator_->wristAt(contact.time) *
        hand::fingertipPoses(true_hand, truth)[static_cast<std::size_t>(contact.finger)].translation());
    for (int j = 0; j < truth.size(); ++j) {
      if (profile_->jointSources()[j].kind != glove::JointSource::Kind::kSensor ||
          !std::isfinite(contact.theta[j]))
        continue;
      truth_.joint_error_sum_rad2 += std::pow(contact.theta[j] - truth[j], 2);
      ++truth_.joint_errors;
    }
  }
}

std::vector<calibration::Touch> SimulatedExploration::touchRoutine(
    const vision::BandSpec& band, const vision::StereoRig& rig, const SceneOptions& scene,
    const explore::PipelineOptions& options, int touches, std::uint64_t seed, std::optional<double> start_s) {
  const vision::CalibrationSheet sheet =
      vision::readCalibrationSheet(vision::calibrationSheetPath(scenario_.calibration.sheet));
  // The sheet lies on the table, centred where the object will stand.
  Transform3 T_world_sheet = Transform3::Identity();
  T_world_sheet.translation() = Vector3(-0.5 * sheet.width_m, -0.5 * sheet.height_m, 0.0);
  SceneOptions page_scene = scene;
  page_scene.page_image = vision::calibrationSheetImage(sheet, 4.0);
  page_scene.page_width_m = sheet.width_m;
  page_scene.page_height_m = sheet.height_m;
  page_scene.T_left_page = T_world_left_.inverse() * T_world_sheet;
  StereoRenderer renderer(band, rig, page_scene);
  // Before the hand comes in, the rig finds the sheet: the dots are where it sees them.
  const vision::StereoFrame empty = renderer.render(Timestamp::fromSeconds(0.0), 0, std::nullopt);
  const std::optional<vision::SheetSighting> sighting =
      vision::findSheet(sheet, rig, empty.left, empty.right);
  if (!sighting) {
    throw std::runtime_error(
        "the cameras do not see the calibration sheet '" + sheet.name +
        "' on the table; expected its markers in both images (rig.position_mm, rig.look_at_mm)");
  }
  const Transform3 T_world_sheet_seen = T_world_left_ * sighting->T_left_sheet;

  TouchRoutineOptions routine;
  routine.touches = touches;
  routine.tremor_m = scenario_.tremor_m;
  if (robot_) {
    routine.body = OperatorBody::kRobot;
    routine.aim_sd_m = 0.0;  // an arm is where it is sent
  }
  const TouchingOperator touching(person_.hand(), sheet, T_world_sheet, routine, seed,
                                  [&](const Transform3& T_world_wrist) {
                                    return renderer.bandVisible(T_world_left_.inverse() * T_world_wrist *
                                                                person_.T_band_wrist(0.0).inverse());
                                  });
  const std::vector<TouchPrompt>& prompts = touching.prompts();
  if (!start_s) touch_prompts_ = prompts;
  // The same glove (its sensors are drawn from the seed), so that the exploration's own
  // samples do not change with the routine; a robot's encoders.
  std::optional<glove::SimulatedGlove> glove;
  if (!robot_) {
    glove::SimulatedGloveOptions glove_options;
    glove_options.seed = scenario_.seed;
    glove_options.sensors.noise_raw = scenario_.glove_noise_raw;
    glove.emplace(*profile_, hand_.model, glove_options);
  }
  explore::ExplorationPipeline pipeline(robot_ ? robot_->model : hand_.model, *calibration_, band, rig,
                                        options);
  // The routine has a clock of its own from 0; the band slips on meanwhile.
  const double duration_s = touching.duration_s();
  const double start = start_s.value_or(-duration_s);
  const auto T_left_band_at = [&](double t_s) {
    return T_world_left_.inverse() * touching.wristAt(Timestamp::fromSeconds(t_s)) *
           person_.T_band_wrist(t_s + start).inverse();
  };
  // The prompts go through the collector a live routine uses; the simulated operator gives
  // up on a prompt whose press registered nothing (the band hidden, say), as a person would
  // skip it.
  std::vector<explore::TouchPromptPlan> plan;
  std::vector<calibration::TouchTarget> targets;
  for (const TouchPrompt& prompt : prompts) {
    plan.push_back({prompt.finger, prompt.dot});
    targets.push_back(explore::touchTarget(plan.back(), sheet, T_world_sheet_seen));
  }
  explore::TouchCollector collector(std::move(plan), std::move(targets));
  long long glove_index = 0;
  for (long long index = 1;; ++index) {
    const double frame_time = camera_phase_s_ + static_cast<double>(index) / scenario_.frame_rate_hz;
    if (frame_time > duration_s) break;
    while (static_cast<double>(glove_index) / kGloveRateHz <= frame_time + scenario_.frame_latency_s) {
      const Timestamp t = Timestamp::fromSeconds(static_cast<double>(glove_index) / kGloveRateHz);
      const OperatorState state = touching.at(t);
      pipeline.addGloveSample(glove ? glove->sample(t, state.theta, state.force_N) : encoderSample(t, state));
      ++glove_index;
    }
    while (collector.current() != nullptr && !collector.pressing() &&
           frame_time > prompts[collector.prompted()].end_s + kTouchTrackingLead_s)
      collector.skip();
    // The frames between touches carry no contact: the tracker starts again before each press.
    if (!touching.nearPress(frame_time, kTouchTrackingLead_s)) continue;
    const Scenario::CameraFaults& faults = scenario_.camera_faults;
    if (faults.drop_every > 0 && (index + 1) % faults.drop_every == 0) continue;
    vision::StereoFrame frame =
        renderer.render(Timestamp::fromSeconds(frame_time), index, T_left_band_at(frame_time),
                        T_left_band_at(std::max(0.0, frame_time - kCameraFrameInterval_s)));
    applyCameraFaults(faults, frame);
    const std::size_t first_new = pipeline.addFrame(std::move(frame));
    ++routine_frames_;
    if (pipeline.lastTrack().status != vision::TrackingStatus::kLost) ++routine_frames_tracked_;
    collector.addContacts(pipeline.session().contacts(), first_new, Timestamp::fromSeconds(frame_time));
  }
  collector.finish();
  // Onto the exploration's clock, so that the creep under these touches and the session's
  // contacts share one time.
  std::vector<calibration::Touch> found = collector.touches();
  const Duration shift = Timestamp::fromSeconds(start).sinceStart();
  for (calibration::Touch& touch : found)
    for (calibration::TouchSample& sample : touch.samples) sample.time = sample.time + shift;
  return found;
}

void SimulatedExploration::close() {
  if (closed_) return;
  closed_ = true;
  // A replay was closed on its recorded closing touches from its start.
  if (playback_ || !hand_calibration_ || robot_ || scenario_.calibration.closing_touches == 0) return;
  // The operator turns to the sheet a moment after the session stopped, as its last frame's
  // period ended: its planned end, or earlier when it was cut short (--seconds, the window's Stop).
  constexpr double kTurnToSheet_s = 2.0;
  const double stopped_s = std::min(elapsed_s() + 1.0 / scenario_.frame_rate_hz, scenario_.duration_s);
  const std::vector<calibration::Touch> closing =
      touchRoutine(pipeline_->band(), pipeline_->rig(), scene_, *routine_options_,
                   scenario_.calibration.closing_touches, scenario_.seed + 1, stopped_s + kTurnToSheet_s);
  if (recorder_) recorder_->closingTouches(closing);
  closeOn(closing);
}

void SimulatedExploration::closeOn(const std::vector<calibration::Touch>& closing) {
  if (closing.empty()) return;
  std::vector<calibration::Touch> touches = routine_touches_;
  touches.insert(touches.end(), closing.begin(), closing.end());
  Timestamp last_touch = touches.front().samples.front().time;
  for (const calibration::Touch& touch : touches)
    for (const calibration::TouchSample& sample : touch.samples)
      last_touch = std::max(last_touch, sample.time);
  std::optional<calibration::HandCalibration> closed;
  try {
    closed = calibration::calibrateByTouch(hand_.model, *held_pose_calibration_, hand::defaultT_band_wrist(),
                                           touches, {});
  } catch (const std::invalid_argument& error) {
    closing_.refused = error.what();  // the session keeps what it ran on
    return;
  }
  closing_.touches = static_cast<int>(closing.size());
  closed->provenance = hand_calibration_->provenance;
  closed->provenance.date_utc = utcNow();
  closed->provenance.touches_hash = calibration::hashTouches(touches);
  // In place: the pipeline's session computes on these.
  *hand_calibration_ = std::move(*closed);
  *calibrated_model_ = hand_calibration_->scaledModel(hand_.model);
  *calibration_ = hand_calibration_->glove;
  pipeline_->recalibrated(last_touch);
}

PointCloud SimulatedExploration::cloud() const {
  explore::ContactCloud contacts;
  contacts.appendContacts(session().contacts());
  return contacts.exportCloud(truthGeometry());
}

}  // namespace hx::sim
