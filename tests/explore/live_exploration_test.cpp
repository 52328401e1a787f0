// SPDX-License-Identifier: MIT
// The live pipeline against the simulated one: a simulated session's glove samples and
// frames, written out as a glove CSV and an image sequence with its calibration files,
// explored as devices give them, register the same contacts.
#include "explore/live_exploration.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/data_paths.h"
#include "explore/simulated_exploration.h"
#include "glove/csv_glove.h"
#include "glove/glove_protocols.h"
#include "support/temporary_directory.h"
#include "vision/stereo_rig.h"

namespace hx::explore {
namespace {

// Keeps what a simulated session's devices would have delivered.
class DeviceTape final : public ExplorationRecorder {
 public:
  void calibrationPoses(const std::vector<glove::PoseRecording>&) override {}
  void gloveSample(const glove::GloveSample& sample) override { samples.push_back(sample); }
  void frame(const vision::StereoFrame& frame) override { frames.push_back(frame); }
  void contactsAdded(const std::vector<ContactPoint>&, std::size_t) override {}
  std::vector<glove::GloveSample> samples;
  std::vector<vision::StereoFrame> frames;
};

TEST(LiveExploration, DevicesGivingASimulatedSessionRegisterItsContacts) {
  const testing::TemporaryDirectory folder;
  const sim::Scenario scenario = sim::readScenario(sim::scenarioPath("grid"));
  DeviceTape tape;
  SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 8.0 && simulated.step()) {
  }
  ASSERT_GT(simulated.session().contacts().size(), 100u);

  // An image sequence numbers its frames from time 0: the glove's clock is shifted to match.
  const double phase_s = tape.frames.front().time.seconds();
  glove::CsvGloveWriter csv(folder / "glove.csv", simulated.calibration().profile());
  for (glove::GloveSample sample : tape.samples) {
    sample.time = Timestamp::fromSeconds(sample.time.seconds() - phase_s);
    csv.write(sample);
  }
  csv.close();
  for (const vision::StereoFrame& frame : tape.frames) {
    char name[32];
    std::snprintf(name, sizeof name, "L_%04lld.png", frame.index);
    ASSERT_TRUE(cv::imwrite((folder / name).string(), frame.left));
    std::snprintf(name, sizeof name, "R_%04lld.png", frame.index);
    ASSERT_TRUE(cv::imwrite((folder / name).string(), frame.right));
  }
  glove::writeCalibration(simulated.calibration(), folder / "glove.yaml");
  vision::writeStereoCalibration(simulated.rig(), folder / "stereo.yaml");

  LiveSetup setup;
  setup.glove = "csv:" + (folder / "glove.csv").string();
  setup.glove_profile = scenario.glove_profile;
  setup.glove_calibration = folder / "glove.yaml";
  setup.cameras = (folder / "L_%04d.png").string() + "," + (folder / "R_%04d.png").string();
  setup.frame_rate_hz = scenario.frame_rate_hz;
  setup.stereo_calibration = folder / "stereo.yaml";
  setup.hand = scenario.hand;
  LiveExploration live(setup);
  while (live.step()) {
  }
  EXPECT_EQ(live.frameCounters().accepted, static_cast<long long>(tape.frames.size()));

  // The live world is the left camera's frame.
  const Transform3 T_left_world = scenario.worldFromLeftCamera().inverse();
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
