// SPDX-License-Identifier: MIT
// Touches with exact truth for calibration by touch: a person drawn from the realistic spread,
// an exactly linear glove, and touches whose targets are exactly where the person's true
// fingertips were. What a solver recovers from them is what it can know.
#pragma once

#include <memory>
#include <random>
#include <vector>

#include "calibration/touch_calibration.h"
#include "core/units.h"
#include "glove/calibration.h"
#include "glove/glove_profile.h"
#include "glove/simulated_glove.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"
#include "hand/person.h"
#include "sim/pose_hold.h"

namespace hx::testing {

using calibration::Touch;
using hand::Finger;

class TouchWorld {
 public:
  /// A person whose band creeps at `band_slip_mm_per_min` under touches `seconds_apart`.
  explicit TouchWorld(std::uint64_t seed, double hold_sd_deg = 0.0, double band_slip_mm_per_min = 0.0,
                      double seconds_apart = 0.0)
      : hand_(hand::makeHumanHand()),
        person_(personSpec(band_slip_mm_per_min), hand_.model, hand::defaultT_band_wrist(), seed),
        profile_(glove::readGloveProfile(glove::gloveProfilePath("paper-23"), hand_.model)),
        glove_(profile_, hand_.model, gloveOptions(seed)),
        seconds_apart_(seconds_apart),
        rng_(seed) {
    sim::PoseHoldOptions hold;
    hold.hold_sd_deg = hold_sd_deg;
    hold.tremor_sd_deg = 0.0;
    poses_ = sim::simulateHeldPoses(glove_, hand_.model, hold, rng_);
    start_ = std::make_unique<glove::GloveCalibration>(heldPoseCalibration());
  }

  /// The best method's calibration from the held poses: where calibration by touch starts.
  glove::GloveCalibration heldPoseCalibration() const {
    return glove::calibrateGlove(profile_, hand_.model, poses_);
  }

  static hand::PersonSpec personSpec(double band_slip_mm_per_min) {
    hand::PersonSpec spec;
    spec.band_slip_mm_per_min = band_slip_mm_per_min;
    return spec;
  }
  static glove::SimulatedGloveOptions gloveOptions(std::uint64_t seed) {
    glove::SimulatedGloveOptions options;
    options.seed = seed;
    options.sensors = glove::GloveSensorModel::exactlyLinear();
    return options;
  }

  /// A natural pose that keeps the profile's rules (followers follow, fixed joints stay), so
  /// that a linear calibration can describe it exactly.
  hand::JointVector pose() {
    hand::JointVector theta = sim::randomNaturalPose(hand_.model, rng_);
    std::uniform_real_distribution<double> wrist(-25.0, 25.0);
    theta[*hand_.model.findJoint("wrist_flexion")] = degToRad(wrist(rng_));
    theta[*hand_.model.findJoint("wrist_deviation")] = degToRad(0.6 * wrist(rng_));
    const auto& sources = profile_.jointSources();
    for (std::size_t pass = 0; pass < sources.size(); ++pass) {
      for (std::size_t j = 0; j < sources.size(); ++j) {
        if (sources[j].kind == glove::JointSource::Kind::kFixed) theta[j] = sources[j].fixed_rad;
        if (sources[j].kind == glove::JointSource::Kind::kFollows)
          theta[j] = sources[j].ratio * theta[sources[j].followed_joint];
      }
    }
    return theta;
  }

  /// A touch with `finger` in a fresh pose, the hand turned at random, `seconds_apart` after
  /// the last.
  Touch touch(Finger finger) {
    const double t_s = seconds_apart_ * static_cast<double>(touches_made_++);
    const hand::JointVector theta = pose();
    std::normal_distribution<double> turn(0.0, 0.4);
    const Vector3 axis(turn(rng_), turn(rng_), turn(rng_));
    Transform3 T_world_wrist = Transform3::Identity();
    T_world_wrist.linear() = Eigen::AngleAxisd(axis.norm(), axis.normalized()).toRotationMatrix();
    T_world_wrist.translation() = Vector3(0.1, 0.2, 0.3);
    const Vector3 p_world_tip =
        T_world_wrist * hand::fingertipPoses(person_.hand(), theta)[static_cast<int>(finger)].translation();
    Touch touch;
    touch.finger = finger;
    touch.target.p_world = p_world_tip;
    touch.target.dot = 1;
    touch.samples.push_back({Timestamp::fromSeconds(t_s), glove_.read(theta),
                             T_world_wrist * person_.T_band_wrist(t_s).inverse()});
    return touch;
  }

  std::vector<Touch> touches(int count, const std::vector<Finger>& fingers) {
    std::vector<Touch> result;
    for (int i = 0; i < count; ++i)
      result.push_back(touch(fingers[static_cast<std::size_t>(i) % fingers.size()]));
    return result;
  }

  const hand::HandModel& model() const { return hand_.model; }
  const hand::Person& person() const { return person_; }
  const glove::GloveCalibration& start() const { return *start_; }
  glove::GloveCalibration perturbedStart(std::uint64_t seed) const {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    Eigen::MatrixXd gain = start_->gain();
    Eigen::VectorXd offset = start_->offset();
    const int gauge = *hand_.model.findJoint("wrist_flexion");
    for (Eigen::Index j = 0; j < gain.rows(); ++j) {
      if (profile_.jointSources()[j].kind != glove::JointSource::Kind::kSensor) continue;
      gain.row(j) *= 1.0 + 0.05 * normal(rng);
      if (j != gauge) offset[j] += degToRad(3.0) * normal(rng);
    }
    return {profile_, start_->method(), gain, offset};
  }
  glove::SimulatedGlove& glove() { return glove_; }

 private:
  hand::HumanHand hand_;
  hand::Person person_;
  glove::GloveProfile profile_;
  glove::SimulatedGlove glove_;
  double seconds_apart_ = 0.0;
  int touches_made_ = 0;
  std::mt19937_64 rng_;
  std::vector<glove::PoseRecording> poses_;
  std::unique_ptr<glove::GloveCalibration> start_;
};

}  // namespace hx::testing
