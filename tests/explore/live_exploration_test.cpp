// SPDX-License-Identifier: MIT
// The live pipeline against the simulated one: a simulated session's glove samples and
// frames, written out as a glove CSV and an image sequence with its calibration files,
// explored as devices give them, register the same contacts.
#include "explore/live_exploration.h"

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "calibration/hand_calibration_file.h"
#include "core/data_paths.h"
#include "core/units.h"
#include "glove/csv_glove.h"
#include "glove/glove_protocols.h"
#include "sim/simulated_exploration.h"
#include "support/device_tape.h"
#include "support/held_pose_scenario.h"
#include "support/temporary_directory.h"
#include "vision/stereo_rig.h"

namespace hx::explore {
namespace {

TEST(LiveExploration, DevicesGivingASimulatedSessionRegisterItsContacts) {
  const testing::TemporaryDirectory folder;
  const sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("grid"));
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 8.0 && simulated.step()) {
  }
  ASSERT_GT(simulated.session().contacts().size(), 100u);

  const LiveSetup setup = writeDeviceFiles(simulated, scenario, tape, folder.path());
  const double phase_s = tape.frames.front().time.seconds();
  LiveExploration live(setup);
  while (live.step()) {
  }
  EXPECT_EQ(live.frameCounters().accepted, static_cast<long long>(tape.frames.size()));

  // The live world is the left camera's frame.
  const Transform3 T_left_world = scenario.T_world_left().inverse();
  const std::vector<ContactPoint>& expected = simulated.session().contacts();
  const std::vector<ContactPoint>& got = live.session().contacts();
  if (got.size() != expected.size()) {
    for (std::size_t i = 0; i < std::min(got.size(), expected.size()); ++i) {
      if ((got[i].p_world - T_left_world * expected[i].p_world).norm() > 1e-6) {
        ADD_FAILURE() << "first difference at " << i << ": t " << expected[i].time.seconds() - phase_s
                      << " vs " << got[i].time.seconds();
        break;
      }
    }
    ADD_FAILURE() << "last expected t " << expected.back().time.seconds() - phase_s << ", got "
                  << got.back().time.seconds() << "; frames " << tape.frames.size() << " last frame "
                  << tape.frames.back().time.seconds() - phase_s;
  }
  ASSERT_EQ(got.size(), expected.size());
  double worst_m = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    worst_m = std::max(worst_m, (got[i].p_world - T_left_world * expected[i].p_world).norm());
    EXPECT_EQ(got[i].finger, expected[i].finger);
  }
  EXPECT_LT(worst_m, 1e-6) << "the same samples and frames through the same pipeline";
}

TEST(LiveExploration, VideosOfAnotherSizeThanTheCalibrationAreRefusedBeforeTheSessionStarts) {
  const testing::TemporaryDirectory folder;
  const sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("grid"));
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 0.5 && simulated.step()) {
  }
  LiveSetup setup = writeDeviceFiles(simulated, scenario, tape, folder.path());
  for (const char* name : {"left.avi", "right.avi"}) {
    cv::VideoWriter video((folder / name).string(), cv::CAP_FFMPEG,
                          cv::VideoWriter::fourcc('F', 'F', 'V', '1'), 30.0, cv::Size(320, 240));
    for (int i = 0; i < 3; ++i) video.write(cv::Mat(240, 320, CV_8UC3, cv::Scalar(30, 60, 90)));
  }
  setup.cameras = (folder / "left.avi").string() + "," + (folder / "right.avi").string();
  std::string message = "no error";
  try {
    LiveExploration live(setup);
  } catch (const std::runtime_error& error) {
    message = error.what();
  }
  EXPECT_NE(message.find("give 320 x 240 images, but the stereo calibration " +
                         setup.stereo_calibration.string() + " is for 640 x 480"),
            std::string::npos)
      << message;
}

// A session calibrated by touch, its devices' data as files with its hand calibration file:
// the live pipeline on that file registers the simulator's contacts, to the file's precision.
TEST(LiveExploration, AHandCalibrationFileGivesTheContactsOfTheSessionItCameFrom) {
  const testing::TemporaryDirectory folder;
  const sim::Scenario scenario = sim::readScenario(sim::scenarioPath("grid"));
  ASSERT_EQ(scenario.calibration.method, sim::Scenario::Calibration::Method::kTouch);
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 4.0 && simulated.step()) {
  }
  ASSERT_NE(simulated.handCalibration(), nullptr);
  LiveSetup setup = writeDeviceFiles(simulated, scenario, tape, folder.path());
  setup.glove_calibration.clear();
  setup.hand_calibration = folder / "hand-calibration.yaml";
  calibration::writeHandCalibration(*simulated.handCalibration(), simulated.session().model(),
                                    setup.hand_calibration);
  LiveExploration live(setup);
  ASSERT_NE(live.handCalibration(), nullptr);
  EXPECT_EQ(live.handCalibration()->touches, simulated.handCalibration()->touches);
  while (live.step()) {
  }
  const Transform3 T_left_world = scenario.T_world_left().inverse();
  const std::vector<ContactPoint>& expected = simulated.session().contacts();
  const std::vector<ContactPoint>& got = live.session().contacts();
  ASSERT_GT(expected.size(), 50u);
  ASSERT_EQ(got.size(), expected.size());
  double worst_m = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i)
    worst_m = std::max(worst_m, (got[i].p_world - T_left_world * expected[i].p_world).norm());
  // The file keeps micrometres and thousandths of a degree.
  EXPECT_LT(mToMm(worst_m), 0.02);

  // The bones are the hand's they were estimated on: another hand is refused, and told what to give.
  setup.hand.length_m = 0.2;
  try {
    LiveExploration other(setup);
    FAIL() << "a hand calibration for another hand was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--hand-length-mm"), std::string::npos) << e.what();
  }
}

// The sheet asked for but not in view (the frames show the hand at work): refused before the
// session starts, naming the cameras and the sheet and saying what to do.
TEST(LiveExploration, ASheetTheCamerasDoNotSeeIsNamedBeforeTheSessionStarts) {
  const testing::TemporaryDirectory folder;
  const sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("grid"));
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 2.0 && simulated.step()) {
  }
  LiveSetup setup = writeDeviceFiles(simulated, scenario, tape, folder.path());
  setup.sheet = "a4";
  try {
    LiveExploration live(setup);
    ADD_FAILURE() << "a session without the sheet in view started";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("did not see the calibration sheet 'a4' in " + std::to_string(tape.frames.size()) +
                           " frames"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("leave out the sheet"), std::string::npos) << message;
  }
}

TEST(LiveExploration, WhatCannotBeOpenedIsNamed) {
  const testing::TemporaryDirectory folder;
  const auto errorOf = [](const auto& open) -> std::string {
    try {
      open();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "no error";
  };
  LiveSetup setup;
  setup.glove = "cyberglove:/dev/no-such-port";
  setup.glove_calibration = folder / "missing.yaml";
  setup.cameras = "0,1";
  setup.stereo_calibration = folder / "missing-stereo.yaml";
  EXPECT_NE(errorOf([&] { LiveExploration live(setup); }).find("missing.yaml"), std::string::npos);
  EXPECT_NE(errorOf([] { openCameras("0", 30.0); }).find("LEFT,RIGHT"), std::string::npos);
  const hand::HumanHand hand = hand::makeHumanHand({});
  const glove::GloveProfile profile =
      glove::readGloveProfile(glove::gloveProfilePath("paper-23"), hand.model);
  const SessionClock clock;
  EXPECT_NE(errorOf([&] { glove::openGloveDevice("bluetooth:glove", profile, clock); }).find("csv:FILE"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              glove::openGloveDevice("cyberglove:/dev/no-such-port", profile, clock);
            }).find("/dev/no-such-port"),
            std::string::npos);
  EXPECT_NE(
      errorOf([&] { glove::openGloveDevice("ascii:/dev/ttyUSB0@fast", profile, clock); }).find("baud rate"),
      std::string::npos);
}

}  // namespace
}  // namespace hx::explore
