// SPDX-License-Identifier: MIT
// The band and rig the vision tests render and track.
#pragma once

#include <filesystem>

#include "vision/band_spec.h"
#include "vision/stereo_rig.h"

namespace hx::vision::testing {

inline const BandSpec& shippedBand() {
  static const BandSpec spec =
      readBandSpec(std::filesystem::path(HX_SOURCE_DIR) / "models/wristband/band.yaml");
  return spec;
}

/// A slightly verged rig with mild distortion, like a real calibrated pair.
inline StereoRig testRig() {
  StereoRig rig = makeParallelRig(0.12, 700.0);
  rig.right.fx = 705.0;
  rig.right.cx = 322.0;
  rig.left.distortion << -0.05, 0.01, 0.0005, -0.0003, 0.0;
  rig.right.distortion << -0.04, 0.008, -0.0002, 0.0004, 0.0;
  rig.T_right_left.linear() = Eigen::AngleAxisd(0.05, Vector3::UnitY()).toRotationMatrix();
  return rig;
}

}  // namespace hx::vision::testing
