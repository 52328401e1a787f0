// SPDX-License-Identifier: MIT
#include "explore/simulated_exploration.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/data_paths.h"
#include "core/units.h"
#include "explore/contact_cloud.h"
#include "sim/pose_hold.h"

namespace hx::explore {

namespace {
constexpr double kGloveRateHz = 100.0;
// The cameras' own frame interval, which sets the exposure (motion blur), whatever share of
// the frames the tracker gets (Scenario::frame_rate_hz).
constexpr double kCameraFrameInterval_s = 1.0 / 30.0;

// What a failing camera delivers instead of frame `frame.index` (Scenario::camera_faults).
void applyCameraFaults(const sim::Scenario::CameraFaults& faults, vision::StereoFrame& frame) {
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

}  // namespace

SimulatedExploration::SimulatedExploration(sim::Scenario scenario, Method method,
                                           std::optional<std::uint64_t> seed, ExplorationRecorder* recorder,
                                           ExplorationPlayback* playback)
    : scenario_(std::move(scenario)),
      method_(method),
      hand_(hand::makeHumanHand(scenario_.hand)),
      recorder_(recorder),
      playback_(playback) {
  if (seed) scenario_.seed = *seed;
  profile_ = std::make_unique<glove::GloveProfile>(
      glove::readGloveProfile(glove::gloveProfilePath(scenario_.glove_profile), hand_.model));
  glove::SimulatedGloveOptions glove_options;
  glove_options.seed = scenario_.seed;
  glove_options.sensors.noise_raw = scenario_.glove_noise_raw;
  glove_ = std::make_unique<glove::SimulatedGlove>(*profile_, hand_.model, glove_options);

  // The operator calibrates first: every pose of the model, held for a second.
  std::mt19937_64 rng(scenario_.seed + 101);
  sim::PoseHoldOptions hold;
  hold.hold_sd_deg = scenario_.hold_sd_deg;
  std::vector<glove::PoseRecording> recordings;
  for (const auto& [pose, theta] : hand_.model.configurations()) {
    // Simulated either way, so that the random sequence after it is the same in a replay.
    recordings.push_back(sim::simulatePoseHold(*glove_, hand_.model, pose, hold, rng));
  }
  if (playback_) recordings = playback_->calibrationPoses();
  if (recorder_) recorder_->calibrationPoses(recordings);
  glove::CalibrationOptions calibration_options;
  calibration_options.method =
      method == Method::kPaper ? glove::CalibrationMethod::kPaper : glove::CalibrationMethod::kBest;
  calibration_ = std::make_unique<glove::GloveCalibration>(
      glove::calibrateGlove(*profile_, hand_.model, recordings, calibration_options));

  band_ = vision::readBandSpec(scenario_.band_file.is_absolute() ? scenario_.band_file
                                                                 : modelFile(scenario_.band_file.string()));
  rig_ = vision::makeParallelRig(scenario_.baseline_m, scenario_.focal_px);
  sim::SceneOptions scene;
  scene.seed = scenario_.seed;
  scene.noise_sd = scenario_.image_noise_sd;
  renderer_ = std::make_unique<sim::StereoRenderer>(band_, rig_, scene);
  vision::TrackerOptions tracker_options;
  tracker_options.method =
      method == Method::kPaper ? vision::TrackerMethod::kPaper : vision::TrackerMethod::kBest;
  tracker_options.seed = scenario_.seed;
  tracker_ = std::make_unique<vision::BandTracker>(band_, rig_, tracker_options);
  frame_validator_ = std::make_unique<vision::FrameValidator>(cv::Size(rig_.left.width, rig_.left.height));
  operator_ = std::make_unique<sim::SimulatedOperator>(scenario_, hand_.model);

  // The cameras and the glove run on their own clocks: the first frame falls anywhere within
  // a glove sample period.
  camera_phase_s_ = std::uniform_real_distribution<double>(0.0, 1.0 / kGloveRateHz)(rng);
  T_world_left_ = scenario_.worldFromLeftCamera();
  T_band_wrist_ = hand::defaultBandToWrist();
  SessionOptions options;
  options.method = method;
  options.T_world_left = T_world_left_;
  options.T_band_wrist = T_band_wrist_;
  session_ = std::make_unique<ExplorationSession>(hand_.model, *calibration_, options);
}

double SimulatedExploration::progress() const { return std::min(1.0, elapsed_s() / scenario_.duration_s); }

double SimulatedExploration::elapsed_s() const { return frame_index_ > 0 ? last_frame_.time.seconds() : 0.0; }

bool SimulatedExploration::step() {
  const std::size_t contacts_before = session_->contacts().size();
  if (playback_) {
    // The recorded glove samples up to the next frame, then the frame.
    for (;;) {
      std::optional<ExplorationPlayback::Event> event = playback_->next();
      if (!event) return false;
      if (auto* sample = std::get_if<glove::GloveSample>(&*event)) {
        if (recorder_) recorder_->gloveSample(*sample);
        session_->addGloveSample(*sample);
        continue;
      }
      last_frame_ = std::move(std::get<vision::StereoFrame>(*event));
      if (last_frame_.left.empty()) {
        // Recorded as rendered: the same scene at the same time renders the same pixels.
        const double frame_time = last_frame_.time.seconds();
        const Timestamp exposure_start =
            Timestamp::fromSeconds(std::max(0.0, frame_time - kCameraFrameInterval_s));
        const Transform3 T_left_band_before =
            T_world_left_.inverse() * operator_->wristAt(exposure_start) * T_band_wrist_.inverse();
        const vision::StereoFrame recorded = last_frame_;
        last_frame_ = renderer_->render(
            recorded.time, recorded.index, recorded.T_left_band_true,
            recorded.T_left_band_true ? std::optional<Transform3>(T_left_band_before) : std::nullopt);
        applyCameraFaults(scenario_.camera_faults, last_frame_);
        playback_->checkRendered(last_frame_);
      }
      break;
    }
  } else {
    const double frame_time = camera_phase_s_ + frame_index_ / scenario_.frame_rate_hz;
    if (frame_time > scenario_.duration_s) return false;
    // The glove samples until this frame's pose arrives, then the frame.
    while (glove_index_ / kGloveRateHz <= frame_time + scenario_.frame_latency_s) {
      const Timestamp t = Timestamp::fromSeconds(glove_index_ / kGloveRateHz);
      const sim::OperatorState state = operator_->at(t);
      const glove::GloveSample sample = glove_->sample(t, state.theta, state.force_N);
      if (recorder_) recorder_->gloveSample(sample);
      session_->addGloveSample(sample);
      ++glove_index_;
    }
    const Timestamp t = Timestamp::fromSeconds(frame_time);
    const Transform3 T_left_band = T_world_left_.inverse() * operator_->wristAt(t) * T_band_wrist_.inverse();
    const Timestamp exposure_start =
        Timestamp::fromSeconds(std::max(0.0, frame_time - kCameraFrameInterval_s));
    const Transform3 T_left_band_before =
        T_world_left_.inverse() * operator_->wristAt(exposure_start) * T_band_wrist_.inverse();
    const sim::Scenario::CameraFaults& faults = scenario_.camera_faults;
    if (faults.drop_every > 0 && (frame_index_ + 1) % faults.drop_every == 0) {
      ++frame_index_;  // this frame never arrives
      return true;
    }
    last_frame_ = renderer_->render(t, frame_index_, T_left_band, T_left_band_before);
    applyCameraFaults(faults, last_frame_);
  }
  if (recorder_) recorder_->frame(last_frame_);
  // A bad frame never reaches the tracker: it gives no pose, so no contact uses it.
  const vision::FrameFault fault = frame_validator_->validate(last_frame_);
  if (fault == vision::FrameFault::kNone) {
    last_track_ = tracker_->track(last_frame_);
  } else {
    last_track_ = vision::TrackResult{};
    last_track_.time = last_frame_.time;
    last_track_.why_lost = std::string("frame rejected: ") + vision::frameFaultName(fault);
  }
  TrackedFrame tracked{last_frame_.time.seconds(), last_track_.status, last_track_.quality,
                       last_frame_.band_visible_true.value_or(false)};
  if (last_track_.T_left_band && last_frame_.T_left_band_true) {
    const Transform3& T_left_band = *last_frame_.T_left_band_true;
    tracked.position_error_mm =
        mToMm((last_track_.T_left_band->translation() - T_left_band.translation()).norm());
    tracked.rotation_error_deg = radToDeg(rotationDistance(*last_track_.T_left_band, T_left_band));
  }
  tracked_frames_.push_back(tracked);
  session_->addTrackResult(last_track_);
  if (recorder_) recorder_->contactsAdded(session_->contacts(), contacts_before);
  // The glove's joint error at each new contact, over the joints the glove senses.
  const auto& contacts = session_->contacts();
  for (; contacts_checked_ < contacts.size(); ++contacts_checked_) {
    const ContactPoint& contact = contacts[contacts_checked_];
    const hand::JointVector truth = operator_->at(contact.time).theta;
    for (int j = 0; j < truth.size(); ++j) {
      if (profile_->jointSources()[j].kind != glove::JointSource::Kind::kSensor ||
          !std::isfinite(contact.theta[j]))
        continue;
      joint_error_sum_ += std::pow(contact.theta[j] - truth[j], 2);
      ++joint_error_count_;
    }
  }
  ++frame_index_;
  return true;
}

std::string SimulatedExploration::trackingCsv() const {
  std::string csv = "time_s,status,quality,band_visible,position_error_mm,rotation_error_deg\n";
  char line[160];
  for (const TrackedFrame& frame : tracked_frames_) {
    if (std::isfinite(frame.position_error_mm)) {
      std::snprintf(line, sizeof line, "%.4f,%s,%.3f,%d,%.3f,%.3f\n", frame.time_s,
                    vision::statusName(frame.status), frame.quality, frame.band_visible ? 1 : 0,
                    frame.position_error_mm, frame.rotation_error_deg);
    } else {
      std::snprintf(line, sizeof line, "%.4f,%s,%.3f,%d,,\n", frame.time_s, vision::statusName(frame.status),
                    frame.quality, frame.band_visible ? 1 : 0);
    }
    csv += line;
  }
  return csv;
}

std::vector<Segment> SimulatedExploration::truthGeometry() const {
  std::vector<Segment> segments;
  for (const sim::Stroke& stroke : scenario_.strokes) {
    for (std::size_t i = 1; i < stroke.size(); ++i) segments.push_back({stroke[i - 1], stroke[i]});
  }
  return segments;
}

PointCloud SimulatedExploration::cloud() const {
  ContactCloud contacts;
  contacts.appendContacts(session_->contacts());
  return contacts.exportCloud(truthGeometry());
}

nlohmann::ordered_json SimulatedExploration::report() const {
  nlohmann::ordered_json report = explorationReport(*this);
  std::vector<Vector3> points;
  for (const ContactPoint& contact : session_->contacts()) points.push_back(contact.p_world);
  const TruthError truth = truthError(points, truthGeometry());
  double position_sum = 0.0, rotation_sum = 0.0;
  long long tracked = 0;
  for (const TrackedFrame& frame : tracked_frames_) {
    if (!std::isfinite(frame.position_error_mm)) continue;
    position_sum += frame.position_error_mm * frame.position_error_mm;
    rotation_sum += frame.rotation_error_deg * frame.rotation_error_deg;
    ++tracked;
  }
  // What only a simulation knows: the truth.
  report["seed"] = scenario_.seed;
  report["truth"] = {{"rms_mm", roundTo(mToMm(truth.rms_m), 0.001)},
                     {"median_mm", roundTo(mToMm(truth.median_m), 0.001)},
                     {"max_mm", roundTo(mToMm(truth.max_m), 0.001)}};
  report["tracking"]["position_rms_mm"] =
      tracked > 0 ? roundTo(std::sqrt(position_sum / tracked), 0.001) : -1.0;
  report["tracking"]["rotation_rms_deg"] =
      tracked > 0 ? roundTo(std::sqrt(rotation_sum / tracked), 0.001) : -1.0;
  report["glove"]["joint_rms_deg"] =
      joint_error_count_ > 0 ? roundTo(radToDeg(std::sqrt(joint_error_sum_ / joint_error_count_)), 0.001)
                             : -1.0;
  if (!scenario_.planar) {
    const BoxFit box = fitUprightBox(points);
    report["box"] = {{"valid", box.valid},
                     {"edges_mm",
                      {roundTo(mToMm(box.edges_m.x()), 0.01), roundTo(mToMm(box.edges_m.y()), 0.01),
                       roundTo(mToMm(box.edges_m.z()), 0.01)}},
                     {"yaw_deg", roundTo(radToDeg(box.yaw_rad), 0.01)}};
  }
  return report;
}

}  // namespace hx::explore
