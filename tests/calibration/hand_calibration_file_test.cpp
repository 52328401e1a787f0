// SPDX-License-Identifier: MIT
#include "calibration/hand_calibration_file.h"

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/units.h"
#include "hand/human_hand.h"
#include "support/replaced_text.h"
#include "support/temporary_directory.h"
#include "support/touch_world.h"

namespace hx::calibration {
namespace {

using testing::TouchWorld;

const std::vector<hand::Finger> kTwoFingers{hand::Finger::kIndex, hand::Finger::kMiddle};

HandCalibration calibrated(TouchWorld& world) {
  TouchCalibrationOptions options;
  options.folds = 3;
  options.band_slip_mm_per_min = 2.0;
  std::vector<Touch> touches = world.touches(24, kTwoFingers);
  touches[5].target.p_world.x() += 0.04;  // another dot touched: left out
  HandCalibration result =
      calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(), touches, options);
  result.provenance.source = "a test";
  result.provenance.hand_length_m = 0.19;
  result.provenance.hand_breadth_m = 0.085;
  return result;
}

TEST(HandCalibrationFile, RoundTripsToTheSameFingertips) {
  TouchWorld world(7, 0.0, 2.0, 2.0);  // a band that creeps under touches two seconds apart
  const HandCalibration written = calibrated(world);
  const hx::testing::TemporaryDirectory folder;
  writeHandCalibration(written, world.model(), folder / "hand.yaml");
  const HandCalibration read =
      readHandCalibration(folder / "hand.yaml", world.start().profile(), world.model());

  EXPECT_EQ(read.touches, written.touches);
  EXPECT_EQ(read.provenance.touches_hash, written.provenance.touches_hash);
  EXPECT_EQ(read.provenance.source, "a test");
  EXPECT_NEAR(read.provenance.hand_length_m, 0.19, 1e-9);
  EXPECT_EQ(read.calibrated_fingers, written.calibrated_fingers);
  EXPECT_EQ(read.unobserved, written.unobserved);
  ASSERT_EQ(read.residuals.size(), written.residuals.size());
  EXPECT_EQ(read.residuals.front().touch, "dot 1, index");
  EXPECT_EQ(written.leftOut(), std::vector<std::string>{"dot 1, middle"});
  EXPECT_EQ(read.leftOut(), written.leftOut());
  EXPECT_NEAR(read.heldout_residual_mm, written.heldout_residual_mm, 1e-3);
  EXPECT_EQ(read.uncertainties.size(), written.uncertainties.size());
  EXPECT_GT(written.band_creep_mm_per_min.norm(), 0.0);
  EXPECT_LT((read.band_creep_mm_per_min - written.band_creep_mm_per_min).norm(), 1e-3);
  EXPECT_EQ(read.band_slip_mm_per_min, 2.0);
  // A file from before the slip was kept was solved, and its sessions run, with 1 mm a minute.
  writeFileAtomically(
      folder / "older.yaml",
      hx::testing::replacedText(handCalibrationYaml(written, world.model()), "\n  slip_mm_per_min: 2", ""));
  EXPECT_EQ(
      readHandCalibration(folder / "older.yaml", world.start().profile(), world.model()).band_slip_mm_per_min,
      1.0);
  ASSERT_EQ(read.bone_scales.size(), written.bone_scales.size());
  for (std::size_t f = 0; f < read.bone_scales.size(); ++f)
    EXPECT_NEAR(read.bone_scales[f], written.bone_scales[f], 1e-7);
  // What matters: the fingertips the read calibration computes are where the written one's are.
  const hand::HandModel model_written = written.scaledModel(world.model());
  const hand::HandModel model_read = read.scaledModel(world.model());
  for (const Touch& touch : world.touches(10, kTwoFingers)) {
    const Vector3 p_written = fingertipInWorld(model_written, written.glove, written.T_band_wrist,
                                               touch.finger, touch.samples.front());
    const Vector3 p_read =
        fingertipInWorld(model_read, read.glove, read.T_band_wrist, touch.finger, touch.samples.front());
    EXPECT_LT(mToMm((p_read - p_written).norm()), 0.01);
    // And so is how sure they are: the parameters' covariance comes back digit for digit.
    const Matrix3 covariance_written =
        fingertipCovariance(written, model_written, touch.finger, touch.samples.front());
    const Matrix3 covariance_read =
        fingertipCovariance(read, model_read, touch.finger, touch.samples.front());
    EXPECT_GT(covariance_written.trace(), 0.0);
    EXPECT_LT((covariance_read - covariance_written).norm(), 1e-3 * covariance_written.norm());
  }
  EXPECT_EQ(read.parameter_covariance.bone_frames, written.parameter_covariance.bone_frames);
  EXPECT_EQ(read.parameter_covariance.glove_joints, written.parameter_covariance.glove_joints);
  EXPECT_EQ(read.parameter_covariance.matrix, written.parameter_covariance.matrix);
}

TEST(HandCalibrationFile, TellsAHandCalibrationFromAGloveCalibration) {
  TouchWorld world(8);
  const hx::testing::TemporaryDirectory folder;
  writeHandCalibration(calibrated(world), world.model(), folder / "hand.yaml");
  glove::writeCalibration(world.start(), folder / "glove.yaml");
  EXPECT_TRUE(isHandCalibration(folder / "hand.yaml"));
  EXPECT_FALSE(isHandCalibration(folder / "glove.yaml"));
  EXPECT_FALSE(isHandCalibration(folder / "missing.yaml"));
  try {
    readHandCalibration(folder / "glove.yaml", world.start().profile(), world.model());
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("goes to --glove-calibration"), std::string::npos) << e.what();
  }
}

TEST(HandCalibrationFile, AMalformedFileNamesTheLineAndTheProblem) {
  TouchWorld world(9);
  HandCalibration calibration = calibrated(world);
  calibration.bone_scales[static_cast<std::size_t>(*world.model().findFrame("index_pip"))] = 1.04;
  calibration.T_band_wrist.translation() = Vector3(0.045, 0.001, 0.002);
  const hx::testing::TemporaryDirectory folder;
  const std::string good = handCalibrationYaml(calibration, world.model());
  const auto expectError = [&](const std::string& from, const std::string& to, const std::string& message) {
    writeFileAtomically(folder / "bad.yaml", hx::testing::replacedText(good, from, to));
    try {
      readHandCalibration(folder / "bad.yaml", world.start().profile(), world.model());
      FAIL() << "accepted: " << to;
    } catch (const FileError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_TRUE(e.location().line.has_value()) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  };
  expectError("index_pip: 1.04", "index_pipe: 1.04", "names no frame of the hand model");
  expectError("index_pip: 1.04", "index_pip: 4", "expected a number from 0.5 to 1.5");
  expectError("index_pip: 1.04", "index_pip: .nan", "expected a finite number");
  expectError("translation_mm: [45, ", "translation_mm: [900, ", "within 500 mm of the wrist");
  expectError("translation_mm: [45, ", "translation_mm: [45, 1, ", "expected a list of 3 numbers");
  expectError("slip_mm_per_min: 2", "slip_mm_per_min: -2", "expected a number from 0 to 100");
  expectError("\nresidual_mm:", "\nresidual_nm: 1\nresidual_mm:", "unknown key 'residual_nm'");
  expectError("profile: paper-23", "profile: cyberglove-22", "for the glove profile 'cyberglove-22'");
  expectError("bone_frames: [", "bone_frames: [index_pipe, ", "names no frame of the hand model");
  // One bone frame more than the matrix has rows for.
  const std::string first_bone =
      world.model()
          .frames()[static_cast<std::size_t>(calibration.parameter_covariance.bone_frames.front())]
          .name;
  expectError("bone_frames: [", "bone_frames: [" + first_bone + ", ", "rows (6 for the band");
}

}  // namespace
}  // namespace hx::calibration
