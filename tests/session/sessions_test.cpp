// SPDX-License-Identifier: MIT
// Sessions assembled in one place: recorded and replayed through every kind of source to the
// same contacts, session files of earlier versions replayed bit for bit, and the incomplete
// sessions of a folder found.
#include "session/sessions.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sqlite3.h>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "sim/simulated_exploration.h"
#include "sim/stereo_renderer.h"
#include "support/contacts.h"
#include "support/device_tape.h"
#include "support/held_pose_scenario.h"
#include "support/hx_command.h"
#include "support/temporary_directory.h"
#include "support/touch_routine_tape.h"
#include "vision/calibration_sheet.h"
#include "vision/colour_learning.h"

namespace hx::session {
namespace {

using testing::samePoints;

void runToEnd(explore::Exploration& exploration) {
  while (exploration.step()) {
  }
}

// Runs a live session on `setup` to its end, recording it into `file`; its contacts.
std::vector<explore::ContactPoint> recordLive(const explore::LiveSetup& setup,
                                              const std::filesystem::path& file) {
  record::SessionWriter writer(file, liveSessionConfig(setup));
  explore::LiveExploration live(setup, &writer);
  runToEnd(live);
  writer.finish();
  return live.session().contacts();
}

// The scenario simulated for `seconds`, recorded into `file` (and closed, with `close`): the
// exploration, with its contacts.
std::unique_ptr<sim::SimulatedExploration> simulateRecorded(const std::filesystem::path& scenario_file,
                                                            const std::filesystem::path& file, double seconds,
                                                            bool close = false) {
  const sim::Scenario scenario = sim::readScenario(scenario_file);
  record::SessionWriter writer(
      file, scenarioSessionConfig(scenario_file, scenario, Method::kBest, scenario.seed, seconds));
  auto simulated =
      std::make_unique<sim::SimulatedExploration>(scenario, Method::kBest, std::nullopt, &writer);
  while (simulated->elapsed_s() < seconds && simulated->step()) {
  }
  if (close) simulated->close();
  writer.finish();
  return simulated;
}

void expectSameContacts(const std::vector<explore::ContactPoint>& got,
                        const std::vector<explore::ContactPoint>& expected) {
  ASSERT_GT(expected.size(), 20u);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    ASSERT_TRUE(samePoints(got[i], expected[i]))
        << i << ": " << (got[i].p_world - expected[i].p_world).norm() << " m, "
        << (got[i].covariance - expected[i].covariance).norm() / expected[i].covariance.norm();
}

// Files recorded by version 0.1.0, before the exploration pipeline was one object: replayed
// with their recorded method, they give the contacts they recorded, bit for bit.
TEST(Sessions, FilesOfEarlierVersionsReplayToTheirRecordedContacts) {
  const std::filesystem::path folder = std::filesystem::path(HX_SOURCE_DIR) / "tests/data/sessions";
  int files = 0;
  for (const char* name :
       {"circle-best-v0.1.hxsession", "triangle-paper-v0.1.hxsession", "box-best-v0.1.hxsession"}) {
    SCOPED_TRACE(name);
    // Replaying opens the file for writing (SQLite's journal): a copy keeps the test data as it is.
    const testing::TemporaryDirectory copy;
    std::filesystem::copy_file(folder / name, copy / name);
    const std::vector<explore::ContactPoint> recorded = record::readContacts(copy / name);
    ASSERT_GT(recorded.size(), 50u);
    Replay replay = openReplay(copy / name);
    runToEnd(*replay.exploration);
    const std::vector<explore::ContactPoint>& replayed = replay.exploration->session().contacts();
    ASSERT_EQ(replayed.size(), recorded.size());
    for (std::size_t i = 0; i < recorded.size(); ++i) ASSERT_TRUE(samePoints(replayed[i], recorded[i])) << i;
    ++files;
  }
  EXPECT_EQ(files, 3);
}

// One simulated session through each kind of source: the simulator (recorded), its recording
// played back, its devices' data as files (live), and the live session's recording. The
// recordings give their sources' contacts bit for bit; the devices the simulator's, in the
// left camera's frame (the live world) and to the glove file's precision.
TEST(Sessions, OneSessionThroughEveryKindOfSourceGivesTheSameContacts) {
  const testing::TemporaryDirectory devices, folder;
  const std::filesystem::path scenario_file = testing::heldPoseScenario("grid");
  const sim::Scenario scenario = sim::readScenario(scenario_file);
  testing::DeviceTape tape;
  std::vector<explore::ContactPoint> simulated_contacts;
  explore::LiveSetup setup;
  {
    record::SessionWriter writer(
        folder / "simulated.hxs",
        scenarioSessionConfig(scenario_file, scenario, Method::kBest, scenario.seed, 5.0));
    // The tape and the file both see everything, through one recorder.
    struct Both final : explore::ExplorationRecorder {
      explore::ExplorationRecorder* a;
      explore::ExplorationRecorder* b;
      Both(explore::ExplorationRecorder* first, explore::ExplorationRecorder* second) : a(first), b(second) {}
      void calibrationPoses(const std::vector<glove::PoseRecording>& poses) override {
        a->calibrationPoses(poses);
        b->calibrationPoses(poses);
      }
      void calibrationTouches(const std::vector<calibration::Touch>& touches) override {
        a->calibrationTouches(touches);
        b->calibrationTouches(touches);
      }
      void closingTouches(const std::vector<calibration::Touch>& touches) override {
        a->closingTouches(touches);
        b->closingTouches(touches);
      }
      void worldOnSheet(const std::string& sheet, const Transform3& T_world_left) override {
        a->worldOnSheet(sheet, T_world_left);
        b->worldOnSheet(sheet, T_world_left);
      }
      void gloveSample(const glove::GloveSample& sample) override {
        a->gloveSample(sample);
        b->gloveSample(sample);
      }
      void frame(const vision::StereoFrame& frame, const std::optional<vision::FrameRead>& read) override {
        a->frame(frame, read);
        b->frame(frame, read);
      }
      void wristPose(const explore::WristPose& pose) override {
        a->wristPose(pose);
        b->wristPose(pose);
      }
      void bandColours(const vision::ColourChange& change) override {
        a->bandColours(change);
        b->bandColours(change);
      }
      void contactsAdded(const std::vector<explore::ContactPoint>& contacts, std::size_t first_new) override {
        a->contactsAdded(contacts, first_new);
        b->contactsAdded(contacts, first_new);
      }
    } both(&writer, &tape);
    sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &both);
    while (simulated.elapsed_s() < 5.0 && simulated.step()) {
    }
    writer.finish();
    simulated_contacts = simulated.session().contacts();
    setup = testing::writeDeviceFiles(simulated, scenario, tape, devices.path());
  }
  ASSERT_GT(simulated_contacts.size(), 50u);

  Replay simulated_replay = openReplay(folder / "simulated.hxs");
  runToEnd(*simulated_replay.exploration);
  const auto& replayed = simulated_replay.exploration->session().contacts();
  ASSERT_EQ(replayed.size(), simulated_contacts.size());
  for (std::size_t i = 0; i < replayed.size(); ++i)
    ASSERT_TRUE(samePoints(replayed[i], simulated_contacts[i])) << i;

  const std::vector<explore::ContactPoint> live_contacts = recordLive(setup, folder / "live.hxs");
  const Transform3 T_left_world = scenario.T_world_left().inverse();
  ASSERT_EQ(live_contacts.size(), simulated_contacts.size());
  for (std::size_t i = 0; i < live_contacts.size(); ++i) {
    EXPECT_LT((live_contacts[i].p_world - T_left_world * simulated_contacts[i].p_world).norm(), 1e-6) << i;
    EXPECT_EQ(live_contacts[i].finger, simulated_contacts[i].finger) << i;
  }

  Replay live_replay = openReplay(folder / "live.hxs");
  runToEnd(*live_replay.exploration);
  const auto& live_replayed = live_replay.exploration->session().contacts();
  ASSERT_EQ(live_replayed.size(), live_contacts.size());
  for (std::size_t i = 0; i < live_replayed.size(); ++i)
    ASSERT_TRUE(samePoints(live_replayed[i], live_contacts[i])) << i;
}

// In a warm, dim room the band spec's colours lose the band: a session on them learns the colours
// once it has lost the band a second. Colours learned beforehand from the cameras' images (a
// colours file) find it from the first frame. A live session runs on them, keeps them, adapts
// them, and replays on them with the file gone.
TEST(Sessions, ALiveSessionInAWarmDimRoomRunsOnLearnedColoursAndReplaysOnThem) {
  const testing::TemporaryDirectory devices, folder;
  sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("grid"));
  scenario.light_k = 3000.0;
  scenario.white_balance_k = 6500.0;
  scenario.exposure_stops = -1.0;
  scenario.image_noise_sd = 6.0;
  testing::DeviceTape tape;
  explore::LiveSetup setup;
  std::size_t spec_contacts = 0;
  {
    sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
    while (simulated.elapsed_s() < 5.0 && simulated.step()) {
    }
    spec_contacts = simulated.session().contacts().size();
    const std::vector<vision::ColourChange>& changes = simulated.pipeline().colourChanges();
    ASSERT_FALSE(changes.empty());
    EXPECT_EQ(changes.front().kind, vision::ColourChange::Kind::kLearned);
    EXPECT_LT(changes.front().time.seconds(), 1.2);
    setup = testing::writeDeviceFiles(simulated, scenario, tape, devices.path());
    const auto shown = std::find_if(
        tape.frames.begin(), tape.frames.end(),
        [](const vision::StereoFrame& frame) { return frame.band_visible_true.value_or(false); });
    ASSERT_NE(shown, tape.frames.end());
    const vision::LearnedColours learned =
        vision::learnBandColours(simulated.band(), simulated.rig(), *shown);
    ASSERT_TRUE(learned.found) << learned.why_not;
    vision::writeBandColours(devices / "colours.yaml", learned, "the tape's first frame with the band");
  }
  setup.band_colours = devices / "colours.yaml";
  const std::vector<explore::ContactPoint> live_contacts = recordLive(setup, folder / "live.hxs");
  std::printf(
      "in the warm, dim room: %zu contacts learning the colours a second in, %zu with colours learned "
      "before\n",
      spec_contacts, live_contacts.size());
  EXPECT_GT(live_contacts.size(), 50u);
  EXPECT_GT(live_contacts.size(), spec_contacts + spec_contacts / 10);
  EXPECT_EQ(record::readSessionInfo(folder / "live.hxs").config.live.band_colours_yaml,
            readFile(devices / "colours.yaml"));

  std::filesystem::remove(devices / "colours.yaml");
  Replay replay = openReplay(folder / "live.hxs");
  runToEnd(*replay.exploration);
  const auto& replayed = replay.exploration->session().contacts();
  ASSERT_EQ(replayed.size(), live_contacts.size());
  for (std::size_t i = 0; i < replayed.size(); ++i)
    ASSERT_TRUE(samePoints(replayed[i], live_contacts[i])) << i;
}

// A session calibrated by touch records its touches: its replay calibrates from them, without
// running the routine again, to the very same calibration and contacts.
TEST(Sessions, ATouchCalibratedSessionReplaysItsCalibrationFromTheRecordedTouches) {
  const testing::TemporaryDirectory folder;
  const std::filesystem::path scenario_file = sim::scenarioPath("circle");
  const sim::Scenario scenario = sim::readScenario(scenario_file);
  ASSERT_EQ(scenario.calibration.method, sim::Scenario::Calibration::Method::kTouch);
  const std::unique_ptr<sim::SimulatedExploration> simulated =
      simulateRecorded(scenario_file, folder / "s.hxs", 2.0);
  const calibration::HandCalibration* recorded = simulated->handCalibration();
  ASSERT_NE(recorded, nullptr);
  record::SessionPlayback playback(folder / "s.hxs");
  const std::optional<std::vector<calibration::Touch>> touches = playback.calibrationTouches();
  ASSERT_TRUE(touches.has_value());
  EXPECT_EQ(static_cast<int>(touches->size()), recorded->touches);
  EXPECT_EQ(calibration::hashTouches(*touches), recorded->provenance.touches_hash) << "every bit back";

  Replay replay = openReplay(folder / "s.hxs");
  const calibration::HandCalibration* replayed = replay.exploration->handCalibration();
  ASSERT_NE(replayed, nullptr);
  EXPECT_EQ(replayed->T_band_wrist.matrix(), recorded->T_band_wrist.matrix());
  EXPECT_EQ(replayed->bone_scales, recorded->bone_scales);
  EXPECT_EQ(replayed->glove.gain(), recorded->glove.gain());
  EXPECT_EQ(replayed->glove.offset(), recorded->glove.offset());
  EXPECT_EQ(replayed->heldout_residual_mm, recorded->heldout_residual_mm);
  runToEnd(*replay.exploration);
  expectSameContacts(replay.exploration->session().contacts(), simulated->session().contacts());
}

// A session closed by touches after exploring records them, and its replay closes on them: the
// same calibration and the same contacts, bit for bit. Not closed, it replays as it ran.
TEST(Sessions, AClosedSessionReplaysOnItsClosingTouchesToTheSameContacts) {
  const testing::TemporaryDirectory folder;
  const std::filesystem::path scenario_file = sim::scenarioPath("circle");
  ASSERT_GT(sim::readScenario(scenario_file).calibration.closing_touches, 0);
  const std::unique_ptr<sim::SimulatedExploration> simulated =
      simulateRecorded(scenario_file, folder / "s.hxs", 2.0, true);
  ASSERT_GT(simulated->closing().touches, 0);
  ASSERT_TRUE(simulated->session().closedAt());
  const std::optional<std::vector<calibration::Touch>> closing =
      record::SessionPlayback(folder / "s.hxs").closingTouches();
  ASSERT_TRUE(closing.has_value());
  EXPECT_EQ(static_cast<int>(closing->size()), simulated->closing().touches);

  Replay replay = openReplay(folder / "s.hxs");
  runToEnd(*replay.exploration);
  replay.exploration->close();
  const calibration::HandCalibration* replayed = replay.exploration->handCalibration();
  ASSERT_NE(replayed, nullptr);
  EXPECT_EQ(replayed->provenance.touches_hash, simulated->handCalibration()->provenance.touches_hash);
  EXPECT_EQ(replayed->band_creep_mm_per_min, simulated->handCalibration()->band_creep_mm_per_min);
  expectSameContacts(replay.exploration->session().contacts(), simulated->session().contacts());

  const std::unique_ptr<sim::SimulatedExploration> open =
      simulateRecorded(scenario_file, folder / "open.hxs", 2.0);
  const std::optional<std::vector<calibration::Touch>> none =
      record::SessionPlayback(folder / "open.hxs").closingTouches();
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty()) << "the table is there, empty";
}

// A robot's session records its encoders as a glove's samples, and its band's frames or its
// arm's wrist poses: the replay gives its contacts back, bit for bit.
TEST(Sessions, ARobotExplorationRecordsAndReplaysToTheSameContacts) {
  const testing::TemporaryDirectory folder;
  const std::filesystem::path band_scenario = sim::scenarioPath("robot-circle");
  ASSERT_TRUE(sim::readScenario(band_scenario).robot);
  std::string given = readFile(band_scenario);
  const std::size_t wrist = given.find("\nwrist: band");
  ASSERT_NE(wrist, std::string::npos);
  given.replace(wrist, 12, "\nwrist: given");
  writeFileAtomically(folder / "robot-circle-given.yaml", given);
  for (const std::filesystem::path& scenario_file :
       {band_scenario, folder.path() / "robot-circle-given.yaml"}) {
    SCOPED_TRACE(scenario_file.filename().string());
    const std::filesystem::path file = folder / (scenario_file.stem().string() + ".hxs");
    const std::unique_ptr<sim::SimulatedExploration> simulated = simulateRecorded(scenario_file, file, 6.0);
    const record::SessionInfo info = record::readSessionInfo(file);
    const bool is_given = scenario_file.stem() == "robot-circle-given";
    EXPECT_EQ(info.wrist_poses > 0, is_given);
    EXPECT_EQ(info.frames > 0, !is_given);
    EXPECT_GT(info.duration_s, 5.5);
    Replay replay = openReplay(file);
    ASSERT_NE(replay.exploration->robotHand(), nullptr);
    runToEnd(*replay.exploration);
    expectSameContacts(replay.exploration->session().contacts(), simulated->session().contacts());
  }
}

TEST(Sessions, NewCalibrationsAreRefusedForASimulatedSession) {
  const testing::TemporaryDirectory folder;
  const std::filesystem::path scenario_file = testing::heldPoseScenario("circle");
  const sim::Scenario scenario = sim::readScenario(scenario_file);
  {
    record::SessionWriter writer(
        folder / "s.hxs", scenarioSessionConfig(scenario_file, scenario, Method::kBest, scenario.seed, 1.0));
    sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &writer);
    while (simulated.elapsed_s() < 0.5 && simulated.step()) {
    }
    writer.finish();
  }
  ReplayOptions options;
  options.glove_calibration_yaml = "method: best\n";
  try {
    openReplay(folder / "s.hxs", options);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("for live sessions"), std::string::npos) << e.what();
  }
}

TEST(Sessions, TheIncompleteSessionsOfAFolderAreFoundAndNothingElse) {
  const testing::TemporaryDirectory folder;
  EXPECT_TRUE(incompleteSessions(folder / "not-there").empty());
  const std::filesystem::path scenario_file = testing::heldPoseScenario("circle");
  const sim::Scenario scenario = sim::readScenario(scenario_file);
  const record::SessionConfig config =
      scenarioSessionConfig(scenario_file, scenario, Method::kBest, scenario.seed, 1.0);
  for (const char* name : {"b-crashed.hxsession", "a-finished.hxsession", "c-crashed.hxsession"}) {
    record::SessionWriter writer(folder / name, config);
    sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &writer);
    while (simulated.elapsed_s() < 0.3 && simulated.step()) {
    }
    if (std::string(name).find("finished") != std::string::npos) writer.finish();
    // The others end like a crash: the writer goes without finishing. A destructor that
    // finished them would hide a crash, so the file keeps complete = 0.
  }
  std::ofstream(folder / "notes.hxsession") << "not a session";
  const std::vector<IncompleteSession> found = incompleteSessions(folder.path());
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].file.filename(), "b-crashed.hxsession");
  EXPECT_EQ(found[1].file.filename(), "c-crashed.hxsession");
  EXPECT_FALSE(found[0].info.complete);
  EXPECT_EQ(found[0].info.config.scenario_name, scenario.name);
}

// A live session (devices given as files here) is recorded with its setup and calibrations
// and replays, from the file alone, to the identical contacts.
TEST(Sessions, ALiveSessionRecordsAndReplaysFromTheFileAlone) {
  const testing::TemporaryDirectory devices, folder;
  const sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("grid"));
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 4.0 && simulated.step()) {
  }
  const explore::LiveSetup setup = testing::writeDeviceFiles(simulated, scenario, tape, devices.path());

  const record::SessionConfig config = liveSessionConfig(setup);
  std::vector<explore::ContactPoint> recorded;
  {
    record::SessionWriter writer(folder / "live.hxs", config);
    explore::LiveExploration live(setup, &writer);
    while (live.step()) {
    }
    writer.finish();
    recorded = live.session().contacts();
  }
  ASSERT_GT(recorded.size(), 50u);
  std::filesystem::remove_all(devices.path());  // the devices are gone: the file must do

  record::SessionPlayback playback(folder / "live.hxs");
  const record::SessionInfo& info = playback.info();
  EXPECT_EQ(info.config.source, record::SessionSource::kLive);
  EXPECT_EQ(info.config.live.hand_length_m, setup.hand.length_m) << "every bit back";
  EXPECT_EQ(info.contacts, static_cast<long long>(recorded.size()));
  const explore::LiveSetup replay_setup = liveSetupOf(info.config, Method::kBest);
  explore::LiveExploration replay(replay_setup,
                                  {info.config.live.glove_calibration_yaml, "",
                                   info.config.live.stereo_calibration_yaml, "", "", std::nullopt},
                                  playback);
  while (replay.step()) {
  }
  const std::vector<explore::ContactPoint>& replayed = replay.session().contacts();
  ASSERT_EQ(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i) ASSERT_TRUE(samePoints(replayed[i], recorded[i])) << i;
  // A live session cannot keep its frames as a hash: nothing could render them again.
  record::SessionConfig rendered = config;
  rendered.frames = record::FrameStorage::kRendered;
  EXPECT_THROW(record::SessionWriter(folder / "other.hxs", rendered), std::invalid_argument);
}

// The calibration sheet on the table before the hand comes in: the live session's world is the
// table's, as the simulator's is, so its contacts are the simulator's moved onto the sheet. The
// replay keeps that world without the sheet's frames.
TEST(Sessions, ALiveSessionFindsItsWorldOnTheSheetAndReplaysInIt) {
  const testing::TemporaryDirectory devices, folder;
  const sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("grid"));
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 4.0 && simulated.step()) {
  }
  // The sheet on the table under the printout, as the simulator lays it for its touch routine
  // but turned 5 degrees; the frames before the session show it with the hand out of view.
  testing::SheetOnTheTable table(scenario, simulated, false);
  const vision::CalibrationSheet& sheet = table.sheet;
  const Transform3& T_world_sheet = table.T_world_sheet;
  std::vector<vision::StereoFrame> lead;
  for (int k = 0; k < 12; ++k)
    lead.push_back(
        table.renderer->render(Timestamp::fromSeconds(k / scenario.frame_rate_hz), k, std::nullopt));
  explore::LiveSetup setup = testing::writeDeviceFiles(simulated, scenario, tape, devices.path(), lead);
  setup.sheet = "a4";

  std::vector<explore::ContactPoint> live_contacts;
  Transform3 T_world_left_found;
  {
    record::SessionWriter writer(folder / "live.hxs", liveSessionConfig(setup));
    explore::LiveExploration live(setup, &writer);
    ASSERT_TRUE(live.sheetWorld());
    EXPECT_EQ(live.sheetWorld()->sightings, 10);
    EXPECT_EQ(live.sheetWorld()->frames_read, 10);
    EXPECT_TRUE(live.worldOnTable());
    runToEnd(live);
    writer.finish();
    live_contacts = live.session().contacts();
    T_world_left_found = live.T_world_left();
  }
  // Where the rig stands on the sheet, against the truth: the world's error where the hand works,
  // at the sheet's centre, and its rotation.
  const Transform3 T_sheet_left = T_world_sheet.inverse() * simulated.T_world_left();
  const Vector3 centre(0.5 * sheet.width_m, 0.5 * sheet.height_m, 0.0);
  const double centre_mm = mToMm((T_world_left_found * T_sheet_left.inverse() * centre - centre).norm());
  const double rotation_deg = radToDeg(rotationDistance(T_world_left_found, T_sheet_left));
  std::printf("the world on the sheet: %.2f mm at its centre, turned %.3f deg from the truth\n", centre_mm,
              rotation_deg);
  EXPECT_LT(centre_mm, 1.0);
  EXPECT_LT(rotation_deg, 1.0);
  // The simulator's contacts, on the sheet: the same within the world's error at their distance.
  const std::vector<explore::ContactPoint>& expected = simulated.session().contacts();
  ASSERT_GT(expected.size(), 50u);
  ASSERT_EQ(live_contacts.size(), expected.size());
  double worst_m = 0.0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    worst_m =
        std::max(worst_m, (live_contacts[i].p_world - T_world_sheet.inverse() * expected[i].p_world).norm());
  EXPECT_LT(mToMm(worst_m), 3.0);

  std::filesystem::remove_all(devices.path());  // the sheet's frames are gone with the devices
  const record::SessionInfo info = record::readSessionInfo(folder / "live.hxs");
  EXPECT_EQ(info.config.live.sheet, "a4");
  ASSERT_TRUE(info.config.live.T_world_left);
  EXPECT_TRUE(info.config.live.T_world_left->isApprox(T_world_left_found, 0.0)) << "every bit back";
  Replay replay = openReplay(folder / "live.hxs");
  EXPECT_TRUE(replay.exploration->worldOnTable());
  runToEnd(*replay.exploration);
  const auto& replayed = replay.exploration->session().contacts();
  ASSERT_EQ(replayed.size(), live_contacts.size());
  for (std::size_t i = 0; i < replayed.size(); ++i)
    ASSERT_TRUE(samePoints(replayed[i], live_contacts[i])) << i;

  // A damaged world is named, with what was expected.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((folder / "live.hxs").c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, "UPDATE meta SET value = '1 0 0 nan' WHERE key = 'live.T_world_left'", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  try {
    record::readSessionInfo(folder / "live.hxs");
    ADD_FAILURE() << "a damaged world was read";
  } catch (const FileError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("live.hxs"), std::string::npos) << message;
    EXPECT_NE(message.find("'live.T_world_left' is not a pose: expected 16 numbers"), std::string::npos)
        << message;
  }
}

// A live session's touch routine with the simulated person following its prompts
// (testing::TouchRoutineDevices): the live contacts on the touch calibration, against the
// truth, and the replay from the recorded touches.
// The operator ends a live session on a routine's calibration: prompted again, they touch the
// sheet, the calibration is solved again from all the touches, and every contact is computed
// again on it. The recording keeps the closing touches, and its replay is closed from its start.
TEST(Sessions, ALiveSessionIsClosedByPromptedTouchesAndReplaysClosed) {
  const testing::TemporaryDirectory devices, folder;
  explore::LiveSetup::TouchRoutine routine;
  routine.touches = 20;
  routine.closing_touches = 8;
  const testing::TouchRoutineDevices tape(devices.path(), routine);
  std::vector<std::string> said;
  std::vector<explore::ContactPoint> open, closed;
  int routine_touches = 0;
  {
    record::SessionWriter writer(folder / "live.hxs", liveSessionConfig(tape.setup));
    explore::LiveExploration live(tape.setup, &writer);
    live.onTouchRoutine([&](const std::string& line) { said.push_back(line); });
    const double frame_s = 1.0 / tape.setup.frame_rate_hz;
    while (live.elapsed_s() < tape.grid_end_s - 0.5 * frame_s && live.step()) {
    }
    ASSERT_NE(live.handCalibration(), nullptr);
    routine_touches = live.handCalibration()->touches;
    open = live.session().contacts();
    said.clear();
    live.close();
    ASSERT_TRUE(live.closingRunning());
    while (live.closingRunning() && live.step()) {
    }
    writer.finish();
    closed = live.session().contacts();
    for (const std::string& line : said) std::printf("  %s\n", line.c_str());
    EXPECT_GE(live.closing().touches, 6) << "of 8 prompted";
    EXPECT_EQ(live.handCalibration()->touches, routine_touches + live.closing().touches);
    ASSERT_TRUE(live.session().closedAt());
  }
  ASSERT_GE(said.size(), 3u);
  EXPECT_EQ(said.front().rfind("closing the session: 8 touches", 0), 0u) << said.front();
  EXPECT_EQ(said[1], "closing touch 1 of 8: " + explore::describePrompt(tape.closing_plan.front()));
  EXPECT_EQ(said.back().rfind("closed: calibrated by touch: ", 0), 0u) << said.back();
  ASSERT_EQ(closed.size(), open.size()) << "the closing touches' contacts are not the session's";
  double moved_m = 0.0;
  for (std::size_t i = 0; i < closed.size(); ++i)
    moved_m = std::max(moved_m, (closed[i].p_world - open[i].p_world).norm());
  EXPECT_GT(moved_m, 0.0);
  EXPECT_LT(mToMm(moved_m), 10.0);

  Replay replay = openReplay(folder / "live.hxs");
  runToEnd(*replay.exploration);
  replay.exploration->close();
  EXPECT_FALSE(replay.exploration->closingRunning()) << "a replay prompts nothing";
  expectSameContacts(replay.exploration->session().contacts(), closed);
}

TEST(Sessions, ALiveTouchRoutineCalibratesTheHandBeforeTheSessionAndReplaysFromItsTouches) {
  const testing::TemporaryDirectory devices, folder;
  explore::LiveSetup::TouchRoutine routine;
  routine.touches = 20;
  const testing::TouchRoutineDevices tape(devices.path(), routine);
  const explore::LiveSetup& setup = tape.setup;
  const sim::SimulatedExploration& simulated = *tape.simulated;
  std::vector<std::string> said;
  std::vector<explore::ContactPoint> live_contacts;
  std::optional<calibration::HandCalibration> calibrated;
  {
    record::SessionWriter writer(folder / "live.hxs", liveSessionConfig(setup));
    explore::LiveExploration live(setup, &writer);
    live.onTouchRoutine([&](const std::string& line) { said.push_back(line); });
    ASSERT_TRUE(live.touchRoutineRunning());
    EXPECT_EQ(live.handCalibration(), nullptr) << "before the touches";
    while (live.touchRoutineRunning() && live.step()) {
    }
    ASSERT_FALSE(live.touchRoutineRunning()) << "the routine ended before the grid's frames";
    ASSERT_NE(live.handCalibration(), nullptr);
    EXPECT_TRUE(live.session().contacts().empty()) << "the routine's contacts are not the session's";
    runToEnd(live);
    writer.finish();
    live_contacts = live.session().contacts();
    calibrated = *live.handCalibration();
  }
  // What the operator was told: each prompt, each touch made, the calibration.
  for (const std::string& line : said) std::printf("  %s\n", line.c_str());
  ASSERT_FALSE(said.empty());
  const explore::TouchPromptPlan& first = tape.plan.front();
  EXPECT_EQ(said.front(), "touch 1 of 20: " + explore::describePrompt(first));
  const auto made = std::count_if(said.begin(), said.end(), [](const std::string& line) {
    return line.find(" samples") != std::string::npos;
  });
  EXPECT_EQ(made, calibrated->touches);
  EXPECT_GE(calibrated->touches, 18) << "the person made nearly every touch";
  EXPECT_EQ(said.back().rfind("calibrated by touch: ", 0), 0u) << said.back();

  // The grid's contacts on the touch calibration, against the truth and against the same
  // contacts on the held poses' calibration (the simulated session's).
  const std::vector<Vector3>& truth = simulated.truth()->contact_fingertips;
  const std::vector<explore::ContactPoint>& held = simulated.session().contacts();
  ASSERT_GT(held.size(), 50u);
  ASSERT_EQ(live_contacts.size(), held.size());
  double held_m2 = 0.0, touched_m2 = 0.0;
  for (std::size_t i = 0; i < held.size(); ++i) {
    held_m2 += (held[i].p_world - truth[i]).squaredNorm();
    touched_m2 += (tape.T_world_sheet * live_contacts[i].p_world - truth[i]).squaredNorm();
  }
  const double held_mm = mToMm(std::sqrt(held_m2 / held.size())),
               touched_mm = mToMm(std::sqrt(touched_m2 / held.size()));
  std::printf("the grid's contacts against the truth: held poses %.2f mm, calibrated by touch %.2f mm\n",
              held_mm, touched_mm);
  EXPECT_LT(touched_mm, 0.6 * held_mm);

  // The same routine from the terminal, with the person's cadence as its prompts' timeout.
  const testing::TemporaryDirectory out;
  const testing::CommandResult terminal = testing::runHx(
      "explore --live --glove " + setup.glove + " --glove-calibration " + setup.glove_calibration.string() +
      " --cameras " + setup.cameras + " --frame-rate " + std::to_string(setup.frame_rate_hz) + " --stereo " +
      setup.stereo_calibration.string() +
      " --sheet a4 --calibration touch --touches 20 --touch-timeout 1.2 --json --out " + out.path().string());
  ASSERT_EQ(terminal.exit_code, 0) << terminal.output;
  EXPECT_NE(terminal.output.find(said.front() + "\n"), std::string::npos) << terminal.output;
  EXPECT_NE(terminal.output.find("calibrated by touch: " + std::to_string(calibrated->touches) + " touches"),
            std::string::npos);
  const nlohmann::json report = nlohmann::json::parse(terminal.output.substr(terminal.output.find('{')));
  EXPECT_EQ(report["calibration"]["method"], "touch");
  EXPECT_EQ(report["calibration"]["touches"], calibrated->touches);
  EXPECT_EQ(report["points"], live_contacts.size());
  EXPECT_EQ(report["world"]["frame"], "table");
  EXPECT_TRUE(std::filesystem::exists(out.path() / "hand-calibration.yaml")) << "for the next session";

  // Cameras that end before the routine does (their first 60 frames): said, not a session of
  // the sheet's contacts.
  explore::LiveSetup cut_short = setup;
  for (const char* side : {"L", "R"}) {
    std::ofstream list(devices.path() / (std::string(side) + ".txt"));
    for (int n = 1; n <= 60; ++n) list << side << '_' << std::setw(4) << std::setfill('0') << n << ".png\n";
  }
  cut_short.cameras = (devices.path() / "L.txt").string() + "," + (devices.path() / "R.txt").string();
  explore::LiveExploration unfinished(cut_short);
  try {
    runToEnd(unfinished);
    ADD_FAILURE() << "the routine's contacts made a session";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ended during the touch routine, at touch "), std::string::npos)
        << e.what();
  }

  // The replay calibrates again from the recorded touches, with the devices gone.
  std::filesystem::remove_all(devices.path());
  Replay replay = openReplay(folder / "live.hxs");
  runToEnd(*replay.exploration);
  ASSERT_NE(replay.exploration->handCalibration(), nullptr);
  EXPECT_EQ(replay.exploration->handCalibration()->residual_mm, calibrated->residual_mm);
  EXPECT_EQ(replay.exploration->handCalibration()->bone_scales, calibrated->bone_scales);
  const auto& replayed = replay.exploration->session().contacts();
  ASSERT_EQ(replayed.size(), live_contacts.size());
  for (std::size_t i = 0; i < replayed.size(); ++i)
    ASSERT_TRUE(samePoints(replayed[i], live_contacts[i])) << i;
}

}  // namespace
}  // namespace hx::session
