// SPDX-License-Identifier: MIT
#include "explore/exploration_session.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "core/data_paths.h"
#include "core/units.h"
#include "glove/simulated_glove.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"
#include "vision/band_tracker.h"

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

TEST(ExplorationSession, AContactsCovarianceIsTheBandPosesCarriedToTheFingertip) {
  // The band still, its pose with a covariance of our choosing, the frames' time exact: the
  // contact's covariance must be what the band's errors do to the fingertip, here drawn.
  Bench bench;
  SessionOptions options;
  options.T_band_wrist = hand::defaultT_band_wrist();
  options.frame_time_sd_s = 0.0;
  ExplorationSession session(bench.hand.model, *bench.calibration, options);
  Vector6 sd;
  sd << degToRad(0.6), degToRad(0.3), degToRad(0.9), 0.0004, 0.0007, 0.0003;
  Matrix6 correlation = Matrix6::Identity();
  correlation(0, 4) = correlation(4, 0) = 0.5;
  correlation(2, 3) = correlation(3, 2) = -0.4;
  const Matrix6 band_covariance = sd.asDiagonal() * correlation * sd.asDiagonal();
  for (int i = 0; i <= 30; ++i) {
    session.addGloveSample(bench.sample(i * 0.01, true));
    if (i % 3 == 0) {
      vision::TrackResult result = bench.frame(i * 0.01, true);
      result.covariance = band_covariance;
      session.addTrackResult(result);
    }
  }
  ASSERT_FALSE(session.contacts().empty());
  const ContactPoint& contact = session.contacts().back();

  const Vector3 p_wrist_tip =
      hand::fingertipPoses(bench.hand.model, bench.hand.model.configuration("point"))[1].translation();
  const Eigen::LLT<Matrix6> factor(band_covariance);
  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  constexpr int kDraws = 20000;
  std::vector<Vector3> drawn;
  Vector3 mean = Vector3::Zero();
  for (int i = 0; i < kDraws; ++i) {
    Vector6 z;
    for (int k = 0; k < 6; ++k) z[k] = normal(random);
    const Vector6 twist = factor.matrixL() * z;
    Transform3 step = Transform3::Identity();
    step.linear() =
        Eigen::AngleAxisd(twist.head<3>().norm(), twist.head<3>().normalized()).toRotationMatrix();
    step.translation() = twist.tail<3>();
    drawn.push_back(bench.T_left_band * step * hand::defaultT_band_wrist() * p_wrist_tip);
    mean += drawn.back() / kDraws;
  }
  Matrix3 expected = Matrix3::Zero();
  for (const Vector3& p : drawn) expected += (p - mean) * (p - mean).transpose() / (kDraws - 1);
  // Some parts in a hundred: the draws' own spread, and the first-order carrying.
  EXPECT_FALSE(contact.covariance_complete) << "the calibration (held poses) gave no share";
  EXPECT_LT((contact.covariance - expected).norm(), 0.03 * expected.norm())
      << "claimed\n"
      << contact.covariance << "\ndrawn\n"
      << expected;
}

TEST(ExplorationSession, ABandInMotionMakesTheErrorInTimeAnErrorAlongTheFingertipsPath) {
  // The band turns steadily and its poses carry no covariance: what remains is the frames'
  // time jitter, along the way the fingertip moves; the paper's mode adds how long the sample
  // it pairs with a frame is older than the frame.
  Bench bench;
  const double turn_rad_s = 0.5;
  const auto T_left_band_at = [&](double t) {
    Transform3 T = bench.T_left_band;
    T.linear() = Eigen::AngleAxisd(turn_rad_s * t, Vector3::UnitY()).toRotationMatrix();
    return T;
  };
  for (Method method : {Method::kBest, Method::kPaper}) {
    SessionOptions options;
    options.method = method;
    options.T_band_wrist = hand::defaultT_band_wrist();
    options.frame_time_sd_s = 0.003;
    ExplorationSession session(bench.hand.model, *bench.calibration, options);
    // Each frame arrives with the glove two samples ahead of it.
    for (int i = 0; i <= 62; ++i) {
      session.addGloveSample(bench.sample(i * 0.01, true));
      if (i % 3 == 2) {
        const double frame_time = (i - 2) * 0.01;
        vision::TrackResult result = bench.frame(frame_time, true);
        result.T_left_band = T_left_band_at(frame_time);
        session.addTrackResult(result);
      }
    }
    ASSERT_GT(session.contacts().size(), 3u);
    const ContactPoint& contact = session.contacts().back();
    const Vector3 p_band_tip =
        hand::defaultT_band_wrist() *
        hand::fingertipPoses(bench.hand.model, bench.hand.model.configuration("point"))[1].translation();
    const double dt = 1e-4, t = contact.time.seconds();
    const Vector3 velocity =
        (T_left_band_at(t + dt) * p_band_tip - T_left_band_at(t - dt) * p_band_tip) / (2.0 * dt);
    // The paper's mode pairs each frame with the latest sample, 20 ms newer.
    const double sd_s = method == Method::kPaper ? std::hypot(0.02, 0.003) : 0.003;
    const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(contact.covariance);
    EXPECT_NEAR(std::sqrt(eigen.eigenvalues()[2]), sd_s * velocity.norm(), 0.02 * sd_s * velocity.norm())
        << methodName(method);
    EXPECT_GT(std::abs(eigen.eigenvectors().col(2).dot(velocity.normalized())), 0.999) << methodName(method);
    EXPECT_LT(eigen.eigenvalues()[1], 1e-6 * eigen.eigenvalues()[2]) << methodName(method);
  }
}

}  // namespace
}  // namespace hx::explore
