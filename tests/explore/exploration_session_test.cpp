// SPDX-License-Identifier: MIT
#include "explore/exploration_session.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/data_paths.h"
#include "core/units.h"
#include "glove/simulated_glove.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"

namespace hx::explore {
namespace {

// A session fed by hand: an exactly linear glove held still, and band poses we choose.
struct Bench {
  hand::HumanHand hand = hand::makeHumanHand();
  glove::GloveProfile profile = glove::readGloveProfile(modelFile("glove/paper-23.yaml"), hand.model);
  glove::SimulatedGlove glove{profile, hand.model, [] {
                                glove::SimulatedGloveOptions options;
                                options.sensors = glove::GloveSensorModel::exactlyLinear();
                                return options;
                              }()};
  std::unique_ptr<glove::GloveCalibration> calibration;
  Transform3 T_left_band = makeTransform(Quaternion::Identity(), Vector3(0.0, 0.0, 0.7));

  Bench() {
    std::vector<glove::PoseRecording> recordings;
    for (const auto& [pose, theta] : hand.model.configurations())
      recordings.push_back({pose, {glove.read(theta), glove.read(theta)}});
    calibration = std::make_unique<glove::GloveCalibration>(
        glove::calibrateGlove(profile, hand.model, recordings, {Method::kPaper}));
  }
  glove::GloveSample sample(double t, bool pressed) {
    std::array<double, hand::kFingerCount> force{};
    force[static_cast<int>(hand::Finger::kIndex)] = pressed ? 2.0 : 0.0;
    return glove.sample(Timestamp::fromSeconds(t), hand.model.configuration("point"), force);
  }
  vision::TrackResult frame(double t, bool tracked) {
    vision::TrackResult result;
    result.time = Timestamp::fromSeconds(t);
    result.status = tracked ? vision::TrackingStatus::kTracking : vision::TrackingStatus::kLost;
    if (tracked) result.T_left_band = T_left_band;
    result.quality = 1.0;
    return result;
  }
};

TEST(ExplorationSession, RegistersAPointPerGloveSampleWhileTheSwitchIsClosedAndPutsItAtTheFingertip) {
  Bench bench;
  SessionOptions options;
  ExplorationSession session(bench.hand.model, *bench.calibration, options);
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.01;
    session.addGloveSample(bench.sample(t, t >= 0.2 && t < 0.7));
    if (i % 3 == 0) session.addTrackResult(bench.frame(t, true));
  }
  // 0.5 s closed at 100 Hz, less what the debounce holds back at the start.
  EXPECT_NEAR(static_cast<double>(session.contacts().size()), 50.0, 3.0);
  const Vector3 expected =
      bench.T_left_band * hand::defaultT_band_wrist() *
      hand::fingertipPoses(bench.hand.model, bench.hand.model.configuration("point"))[1].translation();
  options.T_band_wrist = hand::defaultT_band_wrist();
  ExplorationSession placed(bench.hand.model, *bench.calibration, options);
  for (int i = 0; i <= 60; ++i) {
    placed.addGloveSample(bench.sample(i * 0.01, true));
    if (i % 3 == 0) placed.addTrackResult(bench.frame(i * 0.01, true));
  }
  ASSERT_FALSE(placed.contacts().empty());
  EXPECT_LT((placed.contacts().back().p_world - expected).norm(), 1e-4);
  EXPECT_EQ(placed.contacts().back().finger, hand::Finger::kIndex);
}

TEST(ExplorationSession, TakesNoPointFromALostBandAndCountsIt) {
  Bench bench;
  ExplorationSession session(bench.hand.model, *bench.calibration, {});
  for (int i = 0; i <= 90; ++i) {
    const double t = i * 0.01;
    session.addGloveSample(bench.sample(t, true));
    if (i % 3 == 0) session.addTrackResult(bench.frame(t, !(t > 0.3 && t < 0.6)));
  }
  EXPECT_GT(session.counters().rejected_lost_band, 25);
  for (const ContactPoint& contact : session.contacts()) {
    EXPECT_FALSE(contact.time.seconds() > 0.3 && contact.time.seconds() < 0.6) << contact.time.seconds();
  }
}

TEST(ExplorationSession, ABouncingSwitchMakesOneContactNotMany) {
  Bench bench;
  ExplorationSession session(bench.hand.model, *bench.calibration, {});
  for (int i = 0; i <= 100; ++i) {
    const double t = i * 0.001;
    // A 4 ms chatter at 1 kHz, then held closed.
    glove::GloveSample sample = bench.sample(t, true);
    sample.contact[static_cast<int>(hand::Finger::kIndex)] = t < 0.004 ? (i % 2 == 0) : true;
    session.addGloveSample(sample);
    if (i % 33 == 0) session.addTrackResult(bench.frame(t, true));
  }
  EXPECT_EQ(session.counters().switch_transitions, 1);
  EXPECT_GT(session.counters().bounces_filtered, 0);
}

TEST(ExplorationSession, TheFlaggedJointOfANanSampleRegistersNothing) {
  Bench bench;
  ExplorationSession session(bench.hand.model, *bench.calibration, {});
  for (int i = 0; i <= 60; ++i) {
    glove::GloveSample sample = bench.sample(i * 0.01, true);
    if (i >= 30) sample.raw[*bench.profile.findSensor("index_pip")] = std::nan("");
    session.addGloveSample(sample);
    if (i % 3 == 0) session.addTrackResult(bench.frame(i * 0.01, true));
  }
  EXPECT_GT(session.counters().rejected_invalid_joint, 20);
  for (const ContactPoint& contact : session.contacts()) EXPECT_LT(contact.time.seconds(), 0.3);
}

TEST(ExplorationSession, ThePaperModeFusesOncePerTrackedFrame) {
  Bench bench;
  SessionOptions options;
  options.method = Method::kPaper;
  ExplorationSession session(bench.hand.model, *bench.calibration, options);
  for (int i = 0; i <= 99; ++i) {
    session.addGloveSample(bench.sample(i * 0.01, true));
    if (i % 3 == 0) session.addTrackResult(bench.frame(i * 0.01, true));
  }
  EXPECT_NEAR(static_cast<double>(session.contacts().size()), 34.0, 2.0);
}

}  // namespace
}  // namespace hx::explore
