// SPDX-License-Identifier: MIT
#include "glove/calibration.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "core/error.h"
#include "core/units.h"
#include "glove_test_support.h"
#include "hand/kinematics.h"
#include "sim/pose_hold.h"
#include "support/replaced_text.h"
#include "support/temporary_directory.h"

namespace hx::glove {
namespace {

using testing::defaultHand;

const std::vector<std::string> kAllPoses{"flat",  "fist",     "spread",       "fingers_radial", "hook",
                                         "table", "thumb_in", "wrist_flexed", "wrist_ulnar"};

std::vector<PoseRecording> recordPoses(SimulatedGlove& glove, const std::vector<std::string>& poses,
                                       const sim::PoseHoldOptions& hold, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<PoseRecording> recordings;
  for (const std::string& pose : poses)
    recordings.push_back(sim::simulatePoseHold(glove, defaultHand().model, pose, hold, rng));
  return recordings;
}

struct HeldOutError {
  double joint_rms_deg = 0.0;
  double index_tip_rms_mm = 0.0;
};

// Errors on natural poses the calibration never saw, over the joints the glove senses.
HeldOutError measure(const GloveCalibration& calibration, SimulatedGlove& glove, int poses,
                     std::uint64_t seed) {
  const hand::HandModel& model = defaultHand().model;
  std::mt19937_64 rng(seed);
  double joint_sum = 0.0, tip_sum = 0.0;
  int joint_count = 0;
  for (int i = 0; i < poses; ++i) {
    const hand::JointVector truth = sim::randomNaturalPose(model, rng);
    const hand::JointVector estimate = calibration.jointAngles(glove.read(truth));
    for (int j = 0; j < model.dof(); ++j) {
      if (calibration.profile().jointSources()[j].kind != JointSource::Kind::kSensor) continue;
      joint_sum += std::pow(radToDeg(estimate[j] - truth[j]), 2);
      ++joint_count;
    }
    const int index = static_cast<int>(hand::Finger::kIndex);
    const double tip_error = (hand::fingertipPoses(model, estimate)[index].translation() -
                              hand::fingertipPoses(model, truth)[index].translation())
                                 .norm();
    tip_sum += std::pow(mToMm(tip_error), 2);
  }
  return {std::sqrt(joint_sum / joint_count), std::sqrt(tip_sum / poses)};
}

TEST(PaperCalibration, RecoversJointAnglesOfAnExactlyLinearGloveToATenthOfADegree) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGloveOptions options;
  options.sensors = GloveSensorModel::exactlyLinear();
  SimulatedGlove glove(profile, defaultHand().model, options);
  sim::PoseHoldOptions exact;
  exact.hold_sd_deg = 0.0;
  exact.tremor_sd_deg = 0.0;
  const GloveCalibration calibration = calibrateGlove(
      profile, defaultHand().model,
      recordPoses(glove, {"flat", "fist", "spread", "fingers_radial", "wrist_flexed", "wrist_ulnar"}, exact,
                  1),
      {Method::kPaper});
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100; ++i) {
    const hand::JointVector truth = sim::randomNaturalPose(defaultHand().model, rng);
    const hand::JointVector estimate = calibration.jointAngles(glove.read(truth));
    for (int j = 0; j < truth.size(); ++j) {
      if (profile.jointSources()[j].kind == JointSource::Kind::kSensor) {
        EXPECT_NEAR(radToDeg(estimate[j]), radToDeg(truth[j]), 0.1) << defaultHand().model.joints()[j].name;
      }
    }
  }
}

TEST(Calibration, BestBeatsThePaperOnHeldOutPosesOfARealisticGlove) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const std::vector<PoseRecording> recordings = recordPoses(glove, kAllPoses, {}, 3);
  const GloveCalibration paper = calibrateGlove(profile, defaultHand().model, recordings, {Method::kPaper});
  const GloveCalibration best = calibrateGlove(profile, defaultHand().model, recordings, {Method::kBest});
  const HeldOutError paper_error = measure(paper, glove, 300, 4);
  const HeldOutError best_error = measure(best, glove, 300, 4);
  std::printf(
      "held-out natural poses, paper-23 glove: paper %.2f deg joint RMS, %.2f mm index tip RMS; "
      "best %.2f deg, %.2f mm\n",
      paper_error.joint_rms_deg, paper_error.index_tip_rms_mm, best_error.joint_rms_deg,
      best_error.index_tip_rms_mm);
  RecordProperty("paper_joint_rms_deg", std::to_string(paper_error.joint_rms_deg));
  RecordProperty("paper_index_tip_rms_mm", std::to_string(paper_error.index_tip_rms_mm));
  RecordProperty("best_joint_rms_deg", std::to_string(best_error.joint_rms_deg));
  RecordProperty("best_index_tip_rms_mm", std::to_string(best_error.index_tip_rms_mm));
  EXPECT_LT(best_error.joint_rms_deg, 0.8 * paper_error.joint_rms_deg);
  EXPECT_LT(best_error.index_tip_rms_mm, paper_error.index_tip_rms_mm);
}

TEST(Calibration, BestIsNeverWorseThanThePaperAcrossSeeds) {
  const GloveProfile& profile = testing::profile("cyberglove-18");
  for (std::uint64_t seed = 10; seed < 15; ++seed) {
    SimulatedGloveOptions options;
    options.seed = seed;
    SimulatedGlove glove(profile, defaultHand().model, options);
    const std::vector<PoseRecording> recordings = recordPoses(glove, kAllPoses, {}, seed);
    const auto paper = calibrateGlove(profile, defaultHand().model, recordings, {Method::kPaper});
    const auto best = calibrateGlove(profile, defaultHand().model, recordings, {Method::kBest});
    EXPECT_LE(measure(best, glove, 200, seed).joint_rms_deg,
              measure(paper, glove, 200, seed).joint_rms_deg * 1.02)
        << "seed " << seed;
  }
}

TEST(Calibration, ReportsAHeldOutResidualPerSensedJoint) {
  const GloveProfile& profile = testing::profile("cyberglove-22");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const auto calibration = calibrateGlove(profile, defaultHand().model, recordPoses(glove, kAllPoses, {}, 5));
  EXPECT_EQ(calibration.residuals.size(), 22u);
  for (const JointResidual& residual : calibration.residuals) {
    EXPECT_TRUE(std::isfinite(residual.heldout_rms_deg)) << residual.joint;
    EXPECT_LT(residual.heldout_rms_deg, 20.0) << residual.joint;
  }
}

TEST(Calibration, RoundTripsThroughItsFile) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const auto recordings = recordPoses(glove, kAllPoses, {}, 6);
  const auto calibration = calibrateGlove(profile, defaultHand().model, recordings);
  const hx::testing::TemporaryDirectory folder;
  const auto file = folder / "calibration.yaml";
  writeCalibration(calibration, file);
  const auto back = readCalibration(file, profile);
  EXPECT_EQ(back.method(), Method::kBest);
  EXPECT_EQ(back.raw_data_hash, hashRecordings(recordings));
  EXPECT_EQ(back.poses, calibration.poses);
  EXPECT_FALSE(back.date_utc.empty());
  const Eigen::VectorXd raw = glove.read(defaultHand().model.configuration("fist"));
  EXPECT_LT((back.jointAngles(raw) - calibration.jointAngles(raw)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Calibration, ASensorThatReadsTheSameInFlatAndFistIsDegenerate) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  auto recordings = recordPoses(glove, kAllPoses, {}, 7);
  const int dead = *profile.findSensor("middle_pip");
  for (PoseRecording& recording : recordings) {
    for (Eigen::VectorXd& sample : recording.raw) sample[dead] = 42.0;
  }
  try {
    calibrateGlove(profile, defaultHand().model, recordings, {Method::kPaper});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("the sensor 'middle_pip' reads the same in 'flat' and 'fist'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Calibration, AMissingPoseIsNamed) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  try {
    calibrateGlove(profile, defaultHand().model, recordPoses(glove, {"flat", "fist"}, {}, 8),
                   {Method::kPaper});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be calibrated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("record the pose"), std::string::npos) << e.what();
  }
}

TEST(Calibration, RejectsSamplesOfTheWrongSizeAndUnknownPoses) {
  const GloveProfile& profile = testing::profile("paper-23");
  EXPECT_THROW(calibrateGlove(profile, defaultHand().model, {{"flat", {Eigen::VectorXd::Zero(22)}}}),
               std::invalid_argument);
  EXPECT_THROW(calibrateGlove(profile, defaultHand().model, {{"salute", {Eigen::VectorXd::Zero(23)}}}),
               std::invalid_argument);
}

TEST(Calibration, AFileForAnotherProfileIsRejected) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const auto calibration = calibrateGlove(profile, defaultHand().model, recordPoses(glove, kAllPoses, {}, 9));
  const hx::testing::TemporaryDirectory folder;
  const auto file = folder / "calibration-other.yaml";
  writeCalibration(calibration, file);
  try {
    readCalibration(file, testing::profile("cyberglove-22"));
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("for the glove profile 'paper-23', not 'cyberglove-22'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Calibration, AMalformedFileNamesTheLineAndTheProblem) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const auto calibration =
      calibrateGlove(profile, defaultHand().model, recordPoses(glove, kAllPoses, {}, 11));
  const hx::testing::TemporaryDirectory folder;
  writeCalibration(calibration, folder / "c.yaml");
  const std::string good = readFile(folder / "c.yaml");
  const auto expectError = [&](const std::string& from, const std::string& to, const std::string& message) {
    writeFileAtomically(folder / "bad.yaml", hx::testing::replacedText(good, from, to));
    try {
      readCalibration(folder / "bad.yaml", profile);
      FAIL() << "accepted: " << to;
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_TRUE(e.location().line.has_value()) << e.what();
    }
  };
  expectError("index_pip: {offset_deg: ", "index_pip: {offset_deg: nan, x: ", "expected a finite number");
  expectError("index_pip:", "index_pipe:", "names no joint of the hand model");
  expectError("{index_pip: ", "{index_pjp: ", "names no sensor of the profile");
  expectError("method: best", "method: magic", "expected 'paper' or 'best'");
}

TEST(Calibration, NanReadingsGiveNanJointsNeverNumbers) {
  const GloveProfile& profile = testing::profile("paper-23");
  SimulatedGlove glove(profile, defaultHand().model, {});
  const auto calibration =
      calibrateGlove(profile, defaultHand().model, recordPoses(glove, kAllPoses, {}, 10));
  Eigen::VectorXd raw = glove.read(defaultHand().model.configuration("flat"));
  raw[*profile.findSensor("index_pip")] = std::nan("");
  const hand::JointVector theta = calibration.jointAngles(raw);
  EXPECT_TRUE(std::isnan(theta[*defaultHand().model.findJoint("index_pip")]));
  EXPECT_TRUE(std::isfinite(theta[*defaultHand().model.findJoint("middle_pip")]));
}

TEST(HoldCheck, TremorIsStillAndAMovingHandIsNot) {
  const hand::HandModel& model = defaultHand().model;
  const GloveProfile& profile = testing::profile("cyberglove-22");
  SimulatedGloveOptions options;
  SimulatedGlove glove(profile, model, options);
  std::mt19937_64 rng(5);
  for (const char* pose : {"flat", "fist"}) {
    const PoseRecording held = sim::simulatePoseHold(glove, model, pose, {}, rng);
    const HoldCheck check = checkHold(held, profile);
    EXPECT_TRUE(check.still) << pose << ": " << check.sensor << " sd " << check.sd_raw << " > "
                             << check.limit_raw;
  }
  // The same hold with the hand closing during it: the sensor that moved is named.
  PoseRecording moving = sim::simulatePoseHold(glove, model, "flat", {}, rng);
  const int sensor = 2;
  for (std::size_t i = 0; i < moving.raw.size(); ++i)
    moving.raw[i][sensor] += 60.0 * static_cast<double>(i) / moving.raw.size();
  const HoldCheck check = checkHold(moving, profile);
  EXPECT_FALSE(check.still);
  EXPECT_EQ(check.sensor, profile.sensors()[2].name);
  EXPECT_GT(check.sd_raw, check.limit_raw);
}

}  // namespace
}  // namespace hx::glove
