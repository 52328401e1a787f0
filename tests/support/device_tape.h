// SPDX-License-Identifier: MIT
// What a simulated session's devices would have delivered, written out as device files: a
// glove CSV, an image sequence, the glove calibration and the stereo calibration. For tests
// of the live pipeline against the simulated one.
#pragma once

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "explore/live_exploration.h"
#include "glove/csv_glove.h"
#include "sim/simulated_exploration.h"
#include "vision/stereo_rig.h"

namespace hx::testing {

class DeviceTape final : public explore::ExplorationRecorder {
 public:
  void calibrationPoses(const std::vector<glove::PoseRecording>&) override {}
  void calibrationTouches(const std::vector<calibration::Touch>&) override {}
  void closingTouches(const std::vector<calibration::Touch>&) override {}
  void worldOnSheet(const std::string&, const Transform3&) override {}
  void gloveSample(const glove::GloveSample& sample) override { samples.push_back(sample); }
  void frame(const vision::StereoFrame& frame, const std::optional<vision::FrameRead>&) override {
    frames.push_back(frame);
  }
  void wristPose(const explore::WristPose& pose) override { wrist_poses.push_back(pose); }
  void bandColours(const vision::ColourChange& change) override { colour_changes.push_back(change); }
  void contactsAdded(const std::vector<explore::ContactPoint>&, std::size_t) override {}
  std::vector<glove::GloveSample> samples;
  std::vector<vision::StereoFrame> frames;
  std::vector<explore::WristPose> wrist_poses;
  std::vector<vision::ColourChange> colour_changes;
};

/// Writes the tape into `folder` and returns the live setup that reads it back. The `lead`
/// frames come first in the image sequence (the cameras before the session: the sheet on the
/// table, say), one frame interval apart.
inline explore::LiveSetup writeDeviceFiles(const sim::SimulatedExploration& simulated,
                                           const sim::Scenario& scenario, const DeviceTape& tape,
                                           const std::filesystem::path& folder,
                                           const std::vector<vision::StereoFrame>& lead = {}) {
  // An image sequence numbers its frames from time 0: the glove's clock is shifted to match.
  const long long lead_frames = static_cast<long long>(lead.size());
  const double phase_s =
      tape.frames.front().time.seconds() - static_cast<double>(lead_frames) / scenario.frame_rate_hz;
  glove::CsvGloveWriter csv(folder / "glove.csv", simulated.calibration().profile());
  for (glove::GloveSample sample : tape.samples) {
    sample.time = Timestamp::fromSeconds(sample.time.seconds() - phase_s);
    csv.write(sample);
  }
  csv.close();
  const auto write = [&](const vision::StereoFrame& frame, long long number) {
    char name[32];
    std::snprintf(name, sizeof name, "L_%04lld.png", number);
    cv::imwrite((folder / name).string(), frame.left);
    std::snprintf(name, sizeof name, "R_%04lld.png", number);
    cv::imwrite((folder / name).string(), frame.right);
  };
  const long long first = tape.frames.front().index;
  for (long long k = 0; k < lead_frames; ++k) write(lead[static_cast<std::size_t>(k)], first + k);
  for (const vision::StereoFrame& frame : tape.frames) write(frame, frame.index + lead_frames);
  glove::writeCalibration(simulated.calibration(), folder / "glove.yaml");
  vision::writeStereoCalibration(simulated.rig(), folder / "stereo.yaml");
  explore::LiveSetup setup;
  setup.glove = "csv:" + (folder / "glove.csv").string();
  setup.glove_profile = scenario.glove_profile;
  setup.glove_calibration = folder / "glove.yaml";
  setup.cameras = (folder / "L_%04d.png").string() + "," + (folder / "R_%04d.png").string();
  setup.frame_rate_hz = scenario.frame_rate_hz;
  setup.stereo_calibration = folder / "stereo.yaml";
  setup.hand = scenario.hand;
  return setup;
}

}  // namespace hx::testing
