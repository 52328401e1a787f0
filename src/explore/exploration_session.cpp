// SPDX-License-Identifier: MIT
#include "explore/exploration_session.h"

#include <cmath>
#include <stdexcept>

#include "core/error.h"
#include "core/units.h"
#include "hand/kinematics.h"

namespace hx::explore {

ExplorationSession::ExplorationSession(const hand::HandModel& model,
                                       const glove::GloveCalibration& calibration, SessionOptions options)
    : model_(model),
      calibration_(calibration),
      options_(std::move(options)),
      validator_(calibration.profile(), model) {}

bool ExplorationSession::fingerCounts(hand::Finger finger) const {
  if (!calibration_.profile().switchChannels()[static_cast<int>(finger)]) return false;
  // The paper used the index fingertip only.
  return options_.method == Method::kBest || finger == hand::Finger::kIndex;
}

void ExplorationSession::addGloveSample(const glove::GloveSample& sample) {
  ++counters_.glove_samples;
  if (!newest_glove_time_ || sample.time > *newest_glove_time_) newest_glove_time_ = sample.time;
  waiting_.push_back(sample);
}

void ExplorationSession::addTrackResult(const vision::TrackResult& result) {
  ++counters_.frames;
  if (!result.T_left_band) ++counters_.frames_lost;
  if (newest_glove_time_) sync_.frame_behind_glove.add(1000.0 * toSeconds(*newest_glove_time_ - result.time));
  const Frame frame{result.time, result.T_left_band, result.quality, result.covariance};
  // Ours: samples up to this frame's time can be placed now; later ones wait for the next
  // frame. The paper's mode takes every sample there is and fuses the latest with this frame,
  // however much newer it is: the camera stream's lag goes into its points.
  std::vector<glove::GloveSample> ready;
  while (!waiting_.empty() && (options_.method == Method::kPaper || waiting_.front().time <= frame.time)) {
    ready.push_back(waiting_.front());
    waiting_.pop_front();
  }
  for (std::size_t i = 0; i < ready.size(); ++i) {
    // The paper's mode fuses once per frame, with the latest sample.
    const bool fuse_this = options_.method == Method::kBest || i + 1 == ready.size();
    consume(ready[i], previous_frame_ ? &*previous_frame_ : nullptr, &frame, fuse_this);
  }
  previous_frame_ = frame;
}

void ExplorationSession::consume(const glove::GloveSample& sample, const Frame* before, const Frame* after,
                                 bool fuse_this) {
  const glove::ValidatedSample validated = validator_.validate(sample);
  // Debounce every sample, fused or not, so the switch has a steady time base.
  std::array<bool, hand::kFingerCount> closed{};
  for (int f = 0; f < hand::kFingerCount; ++f) {
    if (!sample.contact[f]) continue;
    const bool raw = *sample.contact[f];
    if (raw == switch_state_[f]) {
      if (candidate_[f]) ++counters_.bounces_filtered;
      candidate_[f].reset();
    } else if (!candidate_[f]) {
      candidate_[f] = raw;
      candidate_since_[f] = sample.time;
    }
    if (candidate_[f] && toSeconds(sample.time - candidate_since_[f]) >= options_.debounce_s) {
      switch_state_[f] = *candidate_[f];
      candidate_[f].reset();
      ++counters_.switch_transitions;
      if (switch_state_[f] && fingerCounts(static_cast<hand::Finger>(f)))
        touch_of_finger_[f] = ++counters_.touches;
    }
    closed[f] = switch_state_[f];
  }
  if (!fuse_this) return;

  std::optional<Transform3> T_left_band;
  double quality = 0.0;
  BandPoseUncertainty uncertainty;
  bool stale = false;
  const double sample_to_frame_ms = 1000.0 * toSeconds(after->time - sample.time);
  if (options_.method == Method::kPaper) {
    T_left_band = after->T_left_band;
    quality = after->quality;
    if (after->covariance) {
      uncertainty.covariance = *after->covariance;
      uncertainty.covariance_known = true;
    }
    // The pose is the frame's, the sample is from another time: the band moved in between.
    uncertainty.timing_sd_s = std::hypot(toSeconds(after->time - sample.time), options_.frame_time_sd_s);
    sync_.pose_offset.add(std::abs(sample_to_frame_ms));
  } else if (before == nullptr || toSeconds(after->time - before->time) > options_.max_frame_gap_s) {
    stale = true;
  } else if (before->T_left_band && after->T_left_band) {
    const double span = toSeconds(after->time - before->time);
    const double s = span > 0 ? toSeconds(sample.time - before->time) / span : 1.0;
    T_left_band = interpolate(*before->T_left_band, *after->T_left_band, s);
    quality = std::min(before->quality, after->quality);
    // The blend of the two poses' covariances, as if their errors were the same error: the
    // tracker's errors change slowly from frame to frame, so averaging does not shrink them.
    if (before->covariance && after->covariance) {
      uncertainty.covariance = (1.0 - s) * *before->covariance + s * *after->covariance;
      uncertainty.covariance_known = true;
    }
    uncertainty.timing_sd_s = options_.frame_time_sd_s;
    sync_.pose_offset.add(0.0);
    sync_.sample_wait.add(sample_to_frame_ms);
  }
  // The band's velocity, from the frames on either side, for what an error in time costs.
  if (before != nullptr && before->T_left_band && after->T_left_band && after->time > before->time) {
    const double span = toSeconds(after->time - before->time);
    uncertainty.velocity = twistOf(before->T_left_band->inverse() * *after->T_left_band) / span;
  }
  bool any_contact = false;
  for (hand::Finger finger : hand::kAllFingers)
    any_contact = any_contact || (closed[static_cast<int>(finger)] && fingerCounts(finger));
  if (stale) {
    if (any_contact) ++counters_.rejected_stale_pose;
    return;
  }
  if (!T_left_band) {
    if (any_contact) ++counters_.rejected_lost_band;
    return;
  }
  fuse(sample, validated, T_left_band, quality, closed, uncertainty);
}

void ExplorationSession::fuse(const glove::GloveSample& sample, const glove::ValidatedSample& validated,
                              const std::optional<Transform3>& T_left_band, double quality,
                              const std::array<bool, hand::kFingerCount>& closed,
                              const BandPoseUncertainty& uncertainty) {
  ++counters_.fused_updates;
  const hand::JointVector theta = calibration_.jointAngles(sample.raw);
  const Transform3 T_band_wrist_now = T_band_wrist(sample.time);
  const Transform3 T_world_wrist = options_.T_world_left * *T_left_band * T_band_wrist_now;
  // Joints driven by flagged sensors are NaN; the kinematics refuses them, and so do we.
  hand::JointVector theta_for_display = theta;
  for (int j = 0; j < theta.size(); ++j) {
    if (!std::isfinite(theta_for_display[j]))
      theta_for_display[j] = last_theta_.size() == theta.size() ? last_theta_[j] : 0.0;
  }
  last_theta_ = theta_for_display;
  last_T_world_wrist_ = T_world_wrist;
  const auto T_wrist_tips = hand::fingertipPoses(model_, theta_for_display);
  for (hand::Finger finger : hand::kAllFingers) {
    const int f = static_cast<int>(finger);
    if (!closed[f] && validated.fingertip_valid[f] && model_.hasFinger(finger)) {
      const Vector3 p_world = T_world_wrist * T_wrist_tips[f].translation();
      if (!last_free_[f] || (p_world - *last_free_[f]).norm() >= options_.free_space_step_m) {
        free_space_.push_back({p_world, finger, sample.time});
        last_free_[f] = p_world;
      }
    }
    if (!closed[f] || !fingerCounts(finger)) continue;
    if (!validated.fingertip_valid[f]) {
      ++counters_.rejected_invalid_joint;
      continue;
    }
    const Transform3 T_world_band = options_.T_world_left * *T_left_band;
    ContactPoint contact{T_world_wrist * T_wrist_tips[f].translation(),
                         finger,
                         sample.time,
                         T_world_wrist,
                         quality,
                         theta,
                         sample.raw,
                         T_world_band,
                         Matrix3::Zero(),
                         uncertainty.covariance_known && calibrationKnown(),
                         touch_of_finger_[f],
                         uncertainty};
    contact.covariance = contactCovariance(contact, T_band_wrist_now * T_wrist_tips[f].translation());
    contacts_.push_back(std::move(contact));
    ++counters_.contacts;
  }
}

bool ExplorationSession::calibrationKnown() const {
  return options_.hand_calibration != nullptr &&
         options_.hand_calibration->parameter_covariance.matrix.size() > 0;
}

Transform3 ExplorationSession::T_band_wrist(Timestamp t) const {
  if (!closed_at_) return options_.T_band_wrist;
  // The calibration's band is where it sat at its last touch, and it crept steadily to there.
  Transform3 T_band_wrist_then = options_.hand_calibration->T_band_wrist;
  T_band_wrist_then.translation() -= kMetresPerMillimetre * options_.hand_calibration->band_creep_mm_per_min *
                                     toSeconds(*closed_at_ - t) / 60.0;
  return T_band_wrist_then;
}

Matrix3 ExplorationSession::contactCovariance(const ContactPoint& contact, const Vector3& p_band_tip) const {
  // The band's twist moves the fingertip by R_world_band (w x p + v).
  Eigen::Matrix<double, 3, 6> by_twist;
  by_twist << -contact.T_world_band.linear() * skew(p_band_tip), contact.T_world_band.linear();
  const Vector3 velocity = by_twist * contact.band_pose.velocity;
  const Matrix3 covariance = by_twist * contact.band_pose.covariance * by_twist.transpose() +
                             std::pow(contact.band_pose.timing_sd_s, 2) * velocity * velocity.transpose() +
                             calibrationCovariance(contact);
  return 0.5 * (covariance + covariance.transpose()).eval();  // symmetric, whatever the rounding
}

Matrix3 ExplorationSession::calibrationCovariance(const ContactPoint& contact) const {
  if (!calibrationKnown()) return Matrix3::Zero();
  const calibration::HandCalibration& calibration = *options_.hand_calibration;
  // Closed, the contact is before the last touch, and the creep the touches saw is carried back.
  Matrix3 covariance = calibration::fingertipCovariance(
      calibration, model_, contact.finger, {contact.time, contact.raw, contact.T_world_band},
      closed_at_ ? toSeconds(*closed_at_ - contact.time) : 0.0);
  if (!closed_at_) {
    // The band has crept since the calibration, by rate * t in some direction: a share of a
    // third of its square on each axis.
    const double slip_m = mmToM(calibration.band_slip_mm_per_min) * contact.time.seconds() / 60.0;
    covariance += (slip_m * slip_m / 3.0) * Matrix3::Identity();
  }
  return covariance;
}

void ExplorationSession::recalibrated(Timestamp last_touch) {
  if (options_.hand_calibration == nullptr)
    throw std::logic_error("ExplorationSession::recalibrated: the session has no calibration by touch");
  closed_at_ = last_touch;
  options_.T_band_wrist = options_.hand_calibration->T_band_wrist;
  for (ContactPoint& contact : contacts_) {
    contact.theta = calibration_.jointAngles(contact.raw);
    // Joints of other fingers a flagged sensor drives are NaN; this finger's were valid.
    hand::JointVector theta = contact.theta;
    for (int j = 0; j < theta.size(); ++j)
      if (!std::isfinite(theta[j])) theta[j] = 0.0;
    const Vector3 p_wrist_tip =
        hand::fingertipPoses(model_, theta)[static_cast<std::size_t>(contact.finger)].translation();
    const Transform3 T_band_wrist_then = T_band_wrist(contact.time);
    contact.T_world_wrist = contact.T_world_band * T_band_wrist_then;
    contact.p_world = contact.T_world_wrist * p_wrist_tip;
    contact.covariance = contactCovariance(contact, T_band_wrist_then * p_wrist_tip);
  }
}

}  // namespace hx::explore
