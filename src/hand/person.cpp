// SPDX-License-Identifier: MIT
#include "hand/person.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/units.h"

namespace hx::hand {

bool PersonSpec::isIdeal() const {
  return segment_sd_pct == 0.0 && band_offset_sd_mm == 0.0 && band_offset_sd_deg == 0.0 &&
         band_slip_mm_per_min == 0.0;
}

Person::Person(const PersonSpec& spec, const HandModel& model, const Transform3& T_band_wrist_model,
               std::uint64_t seed)
    : spec_(spec),
      hand_(model),
      T_band_wrist_model_(T_band_wrist_model),
      T_band_strapped_(Transform3::Identity()) {
  // A stream of its own: the person is the same whatever else the seed draws.
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ULL + 0x5EED0F9E750ULL);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto draw = [&](double sd) { return sd * std::clamp(normal(rng), -3.0, 3.0); };

  bone_scales_.resize(model.frames().size());
  for (double& scale : bone_scales_) scale = 1.0 + draw(spec.segment_sd_pct / 100.0);
  hand_ = withBoneScales(model, bone_scales_);

  Vector3 rotation_band;
  for (int k = 0; k < 3; ++k) T_band_strapped_.translation()[k] = mmToM(draw(spec.band_offset_sd_mm));
  for (int k = 0; k < 3; ++k) rotation_band[k] = degToRad(draw(spec.band_offset_sd_deg));
  if (rotation_band.norm() > 0.0)
    T_band_strapped_.linear() =
        Eigen::AngleAxisd(rotation_band.norm(), rotation_band.normalized()).toRotationMatrix();
  const Vector3 direction(normal(rng), normal(rng), normal(rng));
  if (direction.norm() > 0.0) slip_direction_band_ = direction.normalized();
}

Transform3 Person::T_band_wrist(double t_s) const {
  // The band sits at T_band_strapped_ in the band the model assumes, and creeps from there.
  Transform3 T_assumed_band = T_band_strapped_;
  T_assumed_band.translation() += slip_direction_band_ * mmToM(spec_.band_slip_mm_per_min) * t_s / 60.0;
  return T_assumed_band.inverse() * T_band_wrist_model_;
}

double Person::bandOffset_mm() const { return mToMm(T_band_strapped_.translation().norm()); }

double Person::bandOffset_deg() const {
  return radToDeg(Eigen::AngleAxisd(T_band_strapped_.linear()).angle());
}

double Person::boneScaleRms_pct() const {
  double sum = 0.0;
  std::size_t bones = 0;
  for (std::size_t i = 0; i < bone_scales_.size(); ++i) {
    if (hand_.frames()[i].offset.translation().norm() == 0.0) continue;  // no bone to that frame
    sum += std::pow(100.0 * (bone_scales_[i] - 1.0), 2);
    ++bones;
  }
  return bones > 0 ? std::sqrt(sum / static_cast<double>(bones)) : 0.0;
}

}  // namespace hx::hand
