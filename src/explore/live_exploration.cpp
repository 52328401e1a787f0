// SPDX-License-Identifier: MIT
#include "explore/live_exploration.h"

#include <atomic>
#include <charconv>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/units.h"
#include "glove/encoders.h"
#include "glove/glove_protocols.h"
#include "hand/kinematics.h"
#include "vision/image_files.h"

namespace hx::explore {

namespace {

// How long step() waits for the glove when nothing has arrived: not at all, the frames pace it.
constexpr Duration kNoWait{0};
// How long step() waits for the arm's next wrist pose: about a frame's time.
constexpr Duration kWristWait = std::chrono::milliseconds(30);

std::optional<int> deviceNumber(const std::string& text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 0) return std::nullopt;
  return value;
}

// A calibration recorded as text, back in a file for the readers, removed afterwards.
class TextAsFile {
 public:
  TextAsFile(const std::string& text, const std::string& name) {
    static std::atomic<int> counter{0};
    file_ = std::filesystem::temp_directory_path() /
            ("hx-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-" + name);
    writeFileAtomically(file_, text);
  }
  ~TextAsFile() {
    std::error_code ignored;
    std::filesystem::remove(file_, ignored);
  }
  TextAsFile(const TextAsFile&) = delete;
  TextAsFile& operator=(const TextAsFile&) = delete;
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

// Bone scales apply to the hand they were estimated on: refuse another.
void checkHandOf(const calibration::HandCalibration& calibration, const hand::HandDimensions& hand) {
  const calibration::HandCalibration::Provenance& made = calibration.provenance;
  if (made.hand_length_m <= 0.0) return;  // a calibration that does not say
  if (std::abs(made.hand_length_m - hand.length_m) > 0.5e-3 ||
      std::abs(made.hand_breadth_m - hand.breadth_m) > 0.5e-3) {
    throw std::invalid_argument("the hand calibration (" + made.source + ") is for a hand " +
                                fixedText(mToMm(made.hand_length_m), 1) + " mm long and " +
                                fixedText(mToMm(made.hand_breadth_m), 1) + " mm broad, the setup's is " +
                                fixedText(mToMm(hand.length_m), 1) + " by " +
                                fixedText(mToMm(hand.breadth_m), 1) +
                                " mm: give the calibration's hand (--hand-length-mm, --hand-breadth-mm) or "
                                "calibrate this hand by touch");
  }
}

}  // namespace

vision::BandSpec bandSpecOf(const LiveSetup& setup) {
  vision::BandSpec band =
      vision::readBandSpec(setup.band.is_absolute() ? setup.band : modelFile(setup.band.string()));
  if (!setup.band_colours.empty()) band.colours = vision::readBandColours(setup.band_colours, band);
  return band;
}

std::unique_ptr<vision::StereoSource> openCameras(const std::string& spec, double frame_rate_hz) {
  const auto comma = spec.find(',');
  if (comma == std::string::npos || comma == 0 || comma + 1 == spec.size()) {
    throwInvalidArgument(
        "hx::explore::openCameras()",
        expectedGot("LEFT,RIGHT: two device numbers (0,1), two video files, two image patterns "
                    "(L_%04d.png,R_%04d.png), globs ('left*.jpg','right*.jpg') or image lists (.txt)",
                    "'" + spec + "'"));
  }
  const std::string left = spec.substr(0, comma), right = spec.substr(comma + 1);
  const std::optional<int> left_device = deviceNumber(left), right_device = deviceNumber(right);
  if (left_device && right_device) return vision::openCameraPair(*left_device, *right_device);
  if (vision::imageSpecKind(left) != vision::ImageSpecKind::kNone)
    return vision::openImageSequence(left, right, frame_rate_hz);
  return vision::openVideoPair(left, right);
}

LiveExploration::LiveExploration(const LiveSetup& setup, HandAndProfile, const std::string& urdf_text)
    : setup_(setup), hand_(hand::makeHumanHand(setup.hand)) {
  if (!setup_.urdf.empty()) {
    std::error_code missing;
    if (urdf_text.empty() ||
        (std::filesystem::exists(setup_.urdf, missing) && readFile(setup_.urdf) == urdf_text)) {
      robot_ = hand::loadUrdfHand(setup_.urdf, hand::fingertipLinksOf(setup_.urdf, setup_.tips));
    } else {
      // The recorded URDF, its file gone or changed: the same kinematics, its meshes not found.
      const TextAsFile recorded(urdf_text, setup_.urdf.filename().string());
      robot_ = hand::loadUrdfHand(recorded.file(), hand::parseTipList(setup_.tips));
    }
    profile_ = std::make_unique<glove::GloveProfile>(
        glove::encoderProfile(robot_->model, setup_.urdf.stem().string(), 0.1, setup_.contact_threshold));
    return;
  }
  if (setup_.contact_threshold)
    throw std::invalid_argument(
        "a contact threshold is for a robot's effort channels: give its hand's URDF too");
  if (!setup_.wrist.empty())
    throw std::invalid_argument("a wrist pose stream (" + setup_.wrist +
                                ") is a robot arm's: give its hand's URDF too");
  profile_ = std::make_unique<glove::GloveProfile>(
      glove::readGloveProfile(glove::gloveProfilePath(setup_.glove_profile), hand_.model));
}

LiveExploration::LiveExploration(const LiveSetup& setup, ExplorationRecorder* recorder)
    : LiveExploration(setup, HandAndProfile{}) {
  if (robot_) {
    startRobot(recorder);
    return;
  }
  if (setup_.glove_calibration.empty() == setup_.hand_calibration.empty()) {
    throw std::invalid_argument(
        "expected a glove calibration (from the calibration wizard or hx glove calibrate) or a hand "
        "calibration by touch (hand-calibration.yaml), one of them");
  }
  if (setup_.touch_routine && (setup_.glove_calibration.empty() || setup_.sheet.empty())) {
    throw std::invalid_argument(
        "the touch routine calibrates by touches on the calibration sheet, from the held poses' glove "
        "calibration: give the glove calibration (not a hand calibration) and the sheet lying on the table");
  }
  std::optional<calibration::HandCalibration> hand_calibration;
  if (!setup_.hand_calibration.empty())
    hand_calibration = calibration::readHandCalibration(setup_.hand_calibration, *profile_, hand_.model);
  useCalibrations(std::move(hand_calibration), setup_.glove_calibration);
  vision::StereoRig rig = vision::readStereoCalibration(setup_.stereo_calibration);
  openCamerasFor(rig, setup_.stereo_calibration);
  name_ = gloveSessionName();
  recorder_ = recorder;
  if (setup_.touch_routine) {
    startTouchRoutine(rig);
    rig_ = std::move(rig);
  } else {
    startPipeline(std::move(rig), recorder);
  }
  glove_ = glove::openGloveDevice(setup_.glove, *profile_, clock_);
  // Both streams on one clock from here on (live sources stamp their own arrivals).
  clock_.restart();
  cameras_->restartClock();
  if (recorder) {
    recorder->calibrationPoses({});
    if (T_world_left_) recorder->worldOnSheet(setup_.sheet, *T_world_left_);
  }
}

void LiveExploration::openCamerasFor(const vision::StereoRig& rig,
                                     const std::filesystem::path& stereo_calibration) {
  cameras_ = openCameras(setup_.cameras, setup_.frame_rate_hz);
  const vision::Camera& left = rig.left;
  if (const std::optional<cv::Size> size = cameras_->imageSize();
      size && *size != cv::Size(left.width, left.height)) {
    throw std::runtime_error("the " + cameras_->description() + " give " + std::to_string(size->width) +
                             " x " + std::to_string(size->height) + " images, but the stereo calibration " +
                             stereo_calibration.string() + " is for " + std::to_string(left.width) + " x " +
                             std::to_string(left.height) + ": calibrate these cameras at this size");
  }
  if (setup_.sheet.empty()) return;
  const vision::CalibrationSheet sheet =
      vision::readCalibrationSheet(vision::calibrationSheetPath(setup_.sheet));
  sheet_world_ = vision::findSheetWorld(sheet, rig, *cameras_);
  if (sheet_world_->sightings == 0) {
    throw std::runtime_error(
        "the " + cameras_->description() + " did not see the calibration sheet '" + sheet.name + "' in " +
        std::to_string(sheet_world_->frames_read) +
        " frames; expected at least two of its markers in both images: lay it flat on the table in view of "
        "both cameras, keep the hand out of view until the session starts, or leave out the sheet (the world "
        "is then the left camera's frame)");
  }
  T_world_left_ = sheet_world_->T_world_left;
}

LiveExploration::LiveExploration(const LiveSetup& setup, const LiveCalibrations& calibrations,
                                 ExplorationPlayback& playback)
    : LiveExploration(setup, HandAndProfile{}, calibrations.urdf_text) {
  playback_ = &playback;
  T_world_left_ = calibrations.T_world_left;
  std::optional<calibration::HandCalibration> hand_calibration;
  if (!calibrations.hand_yaml.empty()) {
    hand_calibration = calibration::parseHandCalibration(
        calibrations.hand_yaml, "the session's hand calibration", *profile_, hand_.model);
  }
  if (robot_) {
    std::optional<TextAsFile> stereo_calibration;
    if (!calibrations.stereo_yaml.empty())
      stereo_calibration.emplace(calibrations.stereo_yaml, "stereo.yaml");
    startRobotPipeline(stereo_calibration ? stereo_calibration->file() : std::filesystem::path(), nullptr);
    name_ = "replay of live robot " + setup_.urdf.stem().string();
    playback_->calibrationPoses();
    return;
  }
  const TextAsFile glove_calibration(calibrations.glove_yaml, "glove.yaml");
  const TextAsFile stereo_calibration(calibrations.stereo_yaml, "stereo.yaml");
  std::optional<TextAsFile> band_colours;
  if (!calibrations.band_colours_yaml.empty()) {
    band_colours.emplace(calibrations.band_colours_yaml, "colours.yaml");
    setup_.band_colours = band_colours->file();
  }
  useCalibrations(std::move(hand_calibration), glove_calibration.file());
  // A session calibrated by its touch routine calibrates again from the recorded touches, on
  // the glove calibration given (the recorded one: the same calibration, bit for bit), unless
  // a hand calibration is given in its place.
  name_ = gloveSessionName();
  if (calibrations.hand_yaml.empty()) {
    const std::optional<std::vector<calibration::Touch>> touches = playback_->calibrationTouches();
    if (touches && !touches->empty()) calibrateOnTouches(*touches);
  }
  startPipeline(vision::readStereoCalibration(stereo_calibration.file()), nullptr);
  // Closed by touches, it replays closed from its start (as a simulated session does).
  closed_ = true;
  if (hand_calibration_ && !routine_touches_.empty()) {
    if (const std::optional<std::vector<calibration::Touch>> closing = playback_->closingTouches())
      closeOn(*closing);
  }
  setup_.band_colours.clear();  // read into the pipeline's band; the file goes now
  name_ = "replay of " + name_;
  playback_->calibrationPoses();
}

LiveExploration::~LiveExploration() = default;

std::string LiveExploration::gloveSessionName() const {
  return "live: glove " + setup_.glove + ", cameras " + setup_.cameras;
}

bool LiveExploration::learnsBandColours() const {
  // Our method follows the room's light; the paper's keeps the spec's colours, as the paper does.
  return setup_.method == Method::kBest && (playback_ == nullptr || playback_->learnsBandColours());
}

void LiveExploration::startRobotPipeline(const std::filesystem::path& stereo_calibration,
                                         ExplorationRecorder* recorder) {
  calibration_ = std::make_unique<glove::GloveCalibration>(glove::encoderCalibration(*profile_));
  PipelineOptions options;
  options.method = setup_.method;
  options.T_band_wrist = hand::bandMountOf(robot_->model);
  options.learn_band_colours = learnsBandColours();
  options.soft_blob_centres = playback_ == nullptr || playback_->softBlobCentres();
  options.band_colours_learned = !setup_.band_colours.empty();
  // With a given wrist pose the cameras are not used; the pipeline's rig is then a placeholder
  // that no frame reaches.
  vision::StereoRig rig = setup_.wrist.empty() || !stereo_calibration.empty()
                              ? vision::readStereoCalibration(stereo_calibration)
                              : vision::makeParallelRig();
  if (T_world_left_) options.T_world_left = *T_world_left_;
  pipeline_ = std::make_unique<ExplorationPipeline>(robot_->model, *calibration_, bandSpecOf(setup_),
                                                    std::move(rig), options, recorder);
}

void LiveExploration::startRobot(ExplorationRecorder* recorder) {
  if (setup_.touch_routine) {
    throw std::invalid_argument(
        "a robot's encoders read its joints exactly: its touch routine is not built for live sessions; leave "
        "out the touch routine");
  }
  if (setup_.wrist.empty()) {
    openCamerasFor(vision::readStereoCalibration(setup_.stereo_calibration), setup_.stereo_calibration);
  } else if (!setup_.sheet.empty()) {
    throw std::invalid_argument("the calibration sheet " + setup_.sheet +
                                " is found by the cameras, and a robot's wrist poses (" + setup_.wrist +
                                ") come in its arm's frame: leave out one of them");
  }
  startRobotPipeline(setup_.stereo_calibration, recorder);
  if (!setup_.wrist.empty()) wrist_ = openWristPoseSource(setup_.wrist, clock_);
  glove_ = glove::openGloveDevice(setup_.glove, *profile_, clock_);
  name_ = "live robot " + setup_.urdf.stem().string() + ": encoders " + setup_.glove + ", " +
          (wrist_ ? "wrist " + setup_.wrist : "cameras " + setup_.cameras);
  clock_.restart();
  if (cameras_) cameras_->restartClock();
  if (recorder) {
    recorder->calibrationPoses({});
    if (T_world_left_) recorder->worldOnSheet(setup_.sheet, *T_world_left_);
  }
}

// The encoder samples up to `time`: all that have arrived from a live stream; from a recording,
// those stamped up to it (one read ahead and kept).
void LiveExploration::addSamplesUpTo(Timestamp time) {
  if (pending_sample_ && pending_sample_->time <= time) {
    fed().addGloveSample(*pending_sample_);
    pending_sample_.reset();
  }
  while (!pending_sample_) {
    std::optional<glove::GloveSample> sample = glove_->next(kNoWait);
    if (!sample) break;
    if (sample->time > time) {
      pending_sample_ = std::move(sample);
      break;
    }
    fed().addGloveSample(*sample);
  }
}

void LiveExploration::useCalibrations(std::optional<calibration::HandCalibration> hand_calibration,
                                      const std::filesystem::path& glove_calibration) {
  if (hand_calibration) {
    checkHandOf(*hand_calibration, setup_.hand);
    hand_calibration_ = std::move(hand_calibration);
    calibrated_model_ = hand_calibration_->scaledModel(hand_.model);
    calibration_ = std::make_unique<glove::GloveCalibration>(hand_calibration_->glove);
  } else {
    calibration_ =
        std::make_unique<glove::GloveCalibration>(glove::readCalibration(glove_calibration, *profile_));
  }
}

void LiveExploration::startPipeline(vision::StereoRig rig, ExplorationRecorder* recorder) {
  pipeline_ = makePipeline(std::move(rig), recorder);
}

std::unique_ptr<ExplorationPipeline> LiveExploration::makePipeline(vision::StereoRig rig,
                                                                   ExplorationRecorder* recorder) const {
  PipelineOptions options;
  options.method = setup_.method;
  if (T_world_left_) options.T_world_left = *T_world_left_;
  options.T_band_wrist = hand::defaultT_band_wrist();
  options.learn_band_colours = learnsBandColours();
  options.soft_blob_centres = playback_ == nullptr || playback_->softBlobCentres();
  options.band_colours_learned = !setup_.band_colours.empty();
  if (hand_calibration_) {
    options.T_band_wrist = hand_calibration_->T_band_wrist;
    options.hand_calibration = &*hand_calibration_;
  }
  return std::make_unique<ExplorationPipeline>(calibrated_model_ ? *calibrated_model_ : hand_.model,
                                               *calibration_, bandSpecOf(setup_), std::move(rig), options,
                                               recorder);
}

bool LiveExploration::step() {
  if (playback_) {
    // The recorded order: glove samples, then the frame or wrist pose they came before.
    while (auto event = playback_->next()) {
      if (const auto* sample = std::get_if<glove::GloveSample>(&*event)) {
        pipeline_->addGloveSample(*sample);
        continue;
      }
      if (const auto* wrist = std::get_if<WristPose>(&*event)) {
        pipeline_->addWristPose(wrist->time, wrist->T_world_wrist);
        return true;
      }
      pipeline_->addFrame(std::move(std::get<vision::StereoFrame>(*event)));
      return true;
    }
    return false;
  }
  if (wrist_) {
    // The arm's poses pace a robot's session as frames pace one with cameras.
    const std::optional<WristPose> pose = wrist_->next(kWristWait);
    if (!pose) return !wrist_->finished();
    addSamplesUpTo(pose->time);
    pipeline_->addWristPose(pose->time, pose->T_world_wrist);
    return true;
  }
  std::optional<vision::StereoFrame> frame = cameras_->next();
  if (!frame) {
    if (!cameras_->finished()) return true;  // a live pair did not come: the session goes on
    if (touchRoutineRunning()) {
      // Not a session of the routine's contacts on the sheet: say so, and keep the touches made.
      const TouchCollector& routine = *touch_routine_;
      if (recorder_) recorder_->calibrationTouches(routine.touches());
      throw std::runtime_error(
          "the " + cameras_->description() + " ended during the touch routine, at touch " +
          std::to_string(routine.prompted() + 1) + " of " + std::to_string(routine.planned()) + " (" +
          std::to_string(routine.touches().size()) +
          " made): nothing was explored; for image sequences, check their frame rate");
    }
    // The closing touches made so far close the session.
    if (closingRunning()) finishClosing();
    return false;
  }
  addSamplesUpTo(frame->time);
  const Timestamp time = frame->time;
  const std::size_t first_new = fed().addFrame(std::move(*frame));
  if (touchRoutineRunning()) {
    touchRoutineFrame(first_new, time);
  } else if (closingRunning()) {
    routineFrame(*closing_, *closing_pipeline_, "closing touch", first_new, time);
    if (closing_->current() == nullptr) finishClosing();
  }
  return true;
}

void LiveExploration::startTouchRoutine(const vision::StereoRig& rig) {
  const vision::CalibrationSheet sheet =
      vision::readCalibrationSheet(vision::calibrationSheetPath(setup_.sheet));
  TouchPlanOptions plan_options;
  plan_options.touches = setup_.touch_routine->touches;
  if (const int fewest = calibration::TouchCalibrationOptions{}.min_touches; plan_options.touches < fewest) {
    throw std::invalid_argument("a touch routine of " + std::to_string(plan_options.touches) +
                                " touches: expected at least " + std::to_string(fewest));
  }
  std::vector<TouchPromptPlan> plan = planTouches(sheet, plan_options, setup_.touch_routine->seed);
  std::vector<calibration::TouchTarget> targets;
  targets.reserve(plan.size());
  // The world is the sheet's frame.
  for (const TouchPromptPlan& prompt : plan)
    targets.push_back(touchTarget(prompt, sheet, Transform3::Identity()));
  touch_routine_.emplace(std::move(plan), std::move(targets));
  // Its contacts are on the sheet, not on the object: the session does not record them.
  startPipeline(rig, nullptr);
}

void LiveExploration::touchRoutineFrame(std::size_t first_new, Timestamp now) {
  routineFrame(*touch_routine_, *pipeline_, "touch", first_new, now);
  if (touch_routine_->current() == nullptr) finishTouchRoutine();
}

void LiveExploration::routineFrame(TouchCollector& routine, const ExplorationPipeline& pipeline,
                                   const std::string& prefix, std::size_t first_new, Timestamp now) {
  const std::size_t made = routine.touches().size(), prompted = routine.prompted();
  const std::optional<hand::Finger> wrong_before = routine.wrongFinger();
  const auto promptText = [&](std::size_t n) {
    return prefix + " " + std::to_string(n + 1) + " of " + std::to_string(routine.planned()) + ": " +
           describePrompt(*routine.current());
  };

  if (!announced_) {
    say(promptText(0));
    announced_ = 0;
    prompt_shown_ = now;
  }
  routine.addContacts(pipeline.session().contacts(), first_new, now);
  if (routine.touches().size() > made) {
    const calibration::Touch& touch = routine.touches().back();
    say(prefix + " " + std::to_string(prompted + 1) + ": " + std::to_string(touch.samples.size()) +
        " samples, " + fixedText(mToMm(routine.distancesFromTarget_m().back()), 1) + " mm from " +
        (touch.target.dot > 0 ? "the dot" : "the table") + " on the " +
        (hand_calibration_ ? "session's calibration" : "held poses' calibration"));
  } else if (const bool timed_out = !routine.pressing() &&
                                    toSeconds(now - prompt_shown_) > setup_.touch_routine->prompt_timeout_s;
             routine.prompted() == prompted && (skip_requested_ || timed_out)) {
    say(prefix + " " + std::to_string(prompted + 1) + " skipped: " +
        (skip_requested_ ? std::string("as asked")
                         : "no press in " + fixedText(setup_.touch_routine->prompt_timeout_s, 1) + " s"));
    routine.skip();
  } else if (routine.wrongFinger() && !wrong_before) {
    say("that was the " + calibration::fingerInWords(*routine.wrongFinger()) + ": touch with the " +
        calibration::fingerInWords(routine.current()->finger));
  }
  skip_requested_ = false;
  if (routine.current() != nullptr && routine.prompted() != *announced_) {
    announced_ = routine.prompted();
    prompt_shown_ = now;
    say(promptText(routine.prompted()));
  }
}

void LiveExploration::finishTouchRoutine() {
  touch_routine_->finish();
  const std::vector<calibration::Touch>& touches = touch_routine_->touches();
  // Recorded before the solver may refuse them: the session keeps what the operator did.
  if (recorder_) recorder_->calibrationTouches(touches);
  calibrateOnTouches(touches);
  const calibration::HandCalibration& made = *hand_calibration_;
  std::string line = calibration::describeCalibration(made);
  for (const std::string& unobserved : made.unobserved) line += "\n  poorly observed: " + unobserved;
  say(line);
  startPipeline(std::move(*rig_), recorder_);
  rig_.reset();
}

void LiveExploration::calibrateOnTouches(const std::vector<calibration::Touch>& touches) {
  // What closing the session solves from again.
  held_pose_calibration_ = *calibration_;
  routine_touches_ = touches;
  // The routine's pipeline holds the glove calibration it ran on: it goes first.
  calibration::HandCalibration made =
      calibration::calibrateByTouch(hand_.model, *calibration_, hand::defaultT_band_wrist(), touches);
  pipeline_.reset();
  made.provenance.source = name_;
  made.provenance.hand_length_m = setup_.hand.length_m;
  made.provenance.hand_breadth_m = setup_.hand.breadth_m;
  useCalibrations(std::move(made), {});
}

void LiveExploration::close() {
  if (closed_) return;
  closed_ = true;
  if (playback_ || !setup_.touch_routine || setup_.touch_routine->closing_touches == 0 ||
      !hand_calibration_ || routine_touches_.empty())
    return;
  const vision::CalibrationSheet sheet =
      vision::readCalibrationSheet(vision::calibrationSheetPath(setup_.sheet));
  TouchPlanOptions plan_options;
  plan_options.touches = setup_.touch_routine->closing_touches;
  std::vector<TouchPromptPlan> plan = planTouches(sheet, plan_options, setup_.touch_routine->seed + 1);
  std::vector<calibration::TouchTarget> targets;
  targets.reserve(plan.size());
  for (const TouchPromptPlan& prompt : plan)
    targets.push_back(touchTarget(prompt, sheet, Transform3::Identity()));
  closing_.emplace(std::move(plan), std::move(targets));
  // Its contacts are on the sheet: the session's pipeline sees none of its frames.
  closing_pipeline_ = makePipeline(pipeline_->rig(), nullptr);
  announced_.reset();
  say("closing the session: " + std::to_string(closing_->planned()) +
      " touches on the sheet, and the calibration is solved again from all the touches");
}

void LiveExploration::finishClosing() {
  closing_->finish();
  const std::vector<calibration::Touch> touches = closing_->touches();
  // Recorded before the solver may refuse them: the session keeps what the operator did.
  if (recorder_) recorder_->closingTouches(touches);
  closing_pipeline_.reset();
  closeOn(touches);
  if (!closing_result_.refused.empty()) {
    say("not closed: " + closing_result_.refused + "; the contacts stay on the calibration before exploring");
  } else if (closing_result_.touches > 0) {
    say("closed: " + calibration::describeCalibration(*hand_calibration_));
  }
}

void LiveExploration::closeOn(const std::vector<calibration::Touch>& closing) {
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
                                           touches);
  } catch (const std::invalid_argument& error) {
    closing_result_.refused = error.what();
    return;
  }
  closing_result_.touches = static_cast<int>(closing.size());
  closed->provenance = hand_calibration_->provenance;
  closed->provenance.date_utc = utcNow();
  closed->provenance.touches_hash = calibration::hashTouches(touches);
  // In place: the session's pipeline computes on these.
  *hand_calibration_ = std::move(*closed);
  *calibrated_model_ = hand_calibration_->scaledModel(hand_.model);
  *calibration_ = hand_calibration_->glove;
  pipeline_->recalibrated(last_touch);
}

}  // namespace hx::explore
