// SPDX-License-Identifier: MIT
/// @file A person is not the hand model: their bones have their own lengths, and their band
/// sits where it was strapped and slips. The simulator draws one from a spread (a scenario's
/// `person:` block, docs/scenarios.md) and moves them; the pipeline only ever has the model.
#pragma once

#include <cstdint>
#include <vector>

#include "core/transform.h"
#include "hand/hand_model.h"

namespace hx::hand {

/// How far people spread around the model, as a scenario's `person:` gives it.
struct PersonSpec {
  double segment_sd_pct = 6.0;        ///< each bone's length against the model's, sd in percent
  double band_offset_sd_mm = 8.0;     ///< where the band sits against the assumed T_band_wrist, sd per axis
  double band_offset_sd_deg = 6.0;    ///< and its rotation, sd per axis
  double band_slip_mm_per_min = 1.0;  ///< the band's slow drift over a session

  /// The model's own hand, its band exactly where the model assumes (`person: ideal`).
  static PersonSpec ideal() { return {0.0, 0.0, 0.0, 0.0}; }
  bool isIdeal() const;
};

/// One person drawn from a spread: their true hand, and where their band sits on it.
class Person {
 public:
  /// Draws from `spec` with `seed`: every bone of `model` (every frame's offset from its
  /// parent) scaled by 1 + N(0, sd), held within 3 sd; the band moved from `T_band_wrist_model`
  /// by N(0, sd) per axis in translation and rotation (in the band's frame), and slipping
  /// along a direction of its own at the spec's rate. An ideal spec gives the model itself.
  Person(const PersonSpec& spec, const HandModel& model, const Transform3& T_band_wrist_model,
         std::uint64_t seed);

  const PersonSpec& spec() const { return spec_; }
  /// Their hand: the model's joints and configurations, their own bone lengths.
  const HandModel& hand() const { return hand_; }
  /// Per frame of the model, the factor its offset from its parent was scaled by.
  const std::vector<double>& boneScales() const { return bone_scales_; }
  /// Where the band sits t_s seconds into the session, as the tracker sees it from the wrist.
  Transform3 T_band_wrist(double t_s) const;
  /// How far it sat from where the model assumes at the start, in millimetres and degrees.
  double bandOffset_mm() const;
  double bandOffset_deg() const;
  /// The RMS of the bones' length differences, in percent.
  double boneScaleRms_pct() const;

 private:
  PersonSpec spec_;
  HandModel hand_;
  std::vector<double> bone_scales_;
  Transform3 T_band_wrist_model_;
  Transform3 T_band_strapped_;  ///< the strapped band in the assumed band's frame
  Vector3 slip_direction_band_ = Vector3::UnitX();
};

}  // namespace hx::hand
