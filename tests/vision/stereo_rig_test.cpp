// SPDX-License-Identifier: MIT
#include "vision/stereo_rig.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "sim/chessboard.h"
#include "support/replaced_text.h"
#include "support/temporary_directory.h"
#include "vision/frame_source.h"
#include "vision/stereo_calibration.h"
#include "vision_test_support.h"

namespace hx::vision {
namespace {

TEST(StereoRig, ProjectThenTriangulateRoundTrips) {
  const StereoRig rig = testing::testRig();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Vector3 p(0.25 * unit(rng), 0.18 * unit(rng), 0.75 + 0.25 * unit(rng));
    const auto uv_left = rig.left.project(p);
    const auto uv_right = rig.right.project(rig.T_right_left * p);
    ASSERT_TRUE(uv_left && uv_right);
    EXPECT_LT(rig.epipolarDistance(*uv_left, *uv_right), 1e-6);
    const auto back = rig.triangulate(*uv_left, *uv_right);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((*back - p).norm(), 1e-7);
  }
}

TEST(StereoRig, OurProjectionAgreesWithOpenCvs) {
  const StereoRig rig = testing::testRig();
  const cv::Matx33d K(rig.left.fx, 0, rig.left.cx, 0, rig.left.fy, rig.left.cy, 0, 0, 1);
  cv::Mat D(1, 5, CV_64F);
  for (int k = 0; k < 5; ++k) D.at<double>(k) = rig.left.distortion[k];
  std::vector<cv::Point3d> points{{0.1, -0.05, 0.8}, {-0.2, 0.12, 0.6}, {0.0, 0.0, 1.0}};
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto uv = rig.left.project(Vector3(points[i].x, points[i].y, points[i].z));
    ASSERT_TRUE(uv);
    EXPECT_NEAR(uv->x(), expected[i].x, 1e-9);
    EXPECT_NEAR(uv->y(), expected[i].y, 1e-9);
  }
}

TEST(StereoRig, APointOffTheEpipolarLineIsThatFarFromIt) {
  const StereoRig rig = makeParallelRig(0.12, 700.0);
  // In a rectified rig the epipolar lines are the image rows.
  EXPECT_NEAR(rig.epipolarDistance({300, 200}, {250, 207}), 7.0, 1e-9);
}

TEST(StereoCalibrationFile, RoundTripsAndOpenCvReadsIt) {
  const hx::testing::TemporaryDirectory folder;
  const StereoRig rig = testing::testRig();
  writeStereoCalibration(rig, folder / "stereo.yaml");
  const StereoRig back = readStereoCalibration(folder / "stereo.yaml");
  EXPECT_NEAR(back.left.fx, rig.left.fx, 1e-9);
  EXPECT_NEAR(back.right.cx, rig.right.cx, 1e-9);
  EXPECT_TRUE(back.left.distortion.isApprox(rig.left.distortion, 1e-12));
  EXPECT_TRUE(back.T_right_left.isApprox(rig.T_right_left, 1e-12));
  // Another tool reading the same file: OpenCV itself, with T in millimetres.
  cv::FileStorage fs((folder / "stereo.yaml").string(), cv::FileStorage::READ);
  cv::Mat T, M1;
  fs["T"] >> T;
  fs["M1"] >> M1;
  EXPECT_NEAR(T.at<double>(0), rig.T_right_left.translation().x() * 1000.0, 1e-9);
  EXPECT_NEAR(M1.at<double>(0, 0), 700.0, 1e-9);
  std::vector<int> size;
  fs["image_size"] >> size;
  EXPECT_EQ(size, (std::vector<int>{640, 480}));
}

TEST(StereoCalibrationFile, RosCameraInfoRoundTrips) {
  const hx::testing::TemporaryDirectory folder;
  const StereoRig rig = testing::testRig();
  writeRosCameraInfo(rig.right, "right", folder / "right.yaml");
  const Camera back = readRosCameraInfo(folder / "right.yaml");
  EXPECT_EQ(back.width, 640);
  EXPECT_NEAR(back.fx, rig.right.fx, 1e-9);
  EXPECT_TRUE(back.distortion.isApprox(rig.right.distortion, 1e-12));
}

TEST(StereoCalibrationFile, AMisspeltKeyInRosCameraInfoIsNamed) {
  const hx::testing::TemporaryDirectory folder;
  writeRosCameraInfo(testing::testRig().left, "left", folder / "left.yaml");
  writeFileAtomically(
      folder / "typo.yaml",
      hx::testing::replacedText(readFile(folder / "left.yaml"), "projection_matrix", "projection_matirx"));
  try {
    readRosCameraInfo(folder / "typo.yaml");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(
        std::string(e.what()).find("unknown key 'projection_matirx' (did you mean 'projection_matrix'?)"),
        std::string::npos)
        << e.what();
  }
}

class BadCalibration : public ::testing::Test {
 protected:
  std::string messageFor(const std::string& from, const std::string& to) {
    writeStereoCalibration(makeParallelRig(0.12, 700.0), folder_ / "good.yaml");
    writeFileAtomically(folder_ / "bad.yaml",
                        hx::testing::replacedText(readFile(folder_ / "good.yaml"), from, to));
    try {
      readStereoCalibration(folder_ / "bad.yaml");
    } catch (const FileError& e) {
      return e.what();
    }
    return "no error";
  }
  hx::testing::TemporaryDirectory folder_;
};

TEST_F(BadCalibration, AMissingKeyIsNamed) {
  EXPECT_NE(messageFor("M2:", "M3:").find("missing the key 'M2'"), std::string::npos);
}

TEST_F(BadCalibration, ANonFiniteValueNamesItsLine) {
  const std::string message = messageFor("data: [ 700.", "data: [ .nan");
  EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("finite"), std::string::npos) << message;
}

TEST_F(BadCalibration, AWrongMatrixSizeIsNamed) {
  const std::string message = messageFor("   rows: 3\n   cols: 1", "   rows: 1\n   cols: 1");
  EXPECT_NE(message.find("T.data: expected rows x cols numbers"), std::string::npos) << message;
}

TEST_F(BadCalibration, AMisspeltKeyIsNamedWithTheKeyMeant) {
  const std::string message = messageFor("image_size:", "image_size: [ 640, 480 ]\nimage_sise:");
  EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'image_sise' (did you mean 'image_size'?)"), std::string::npos)
      << message;
}

// OpenCV's stereo_calib sample writes the rectification beside the calibration, and other
// tools the essential and fundamental matrices and the RMS: all read, and checked.
TEST_F(BadCalibration, WhatOpenCvWritesBesideTheCalibrationIsAccepted) {
  const std::string identity =
      " !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n";
  std::string extra;
  for (const char* key : {"R1", "R2", "E", "F", "Q"}) extra += std::string(key) + ":" + identity;
  extra +=
      "P1: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 1., 0., 0., 0., 0., 1., 0., 0., 0., "
      "0., 1., 0. ]\n";
  extra += "rms: 0.21\n";
  writeStereoCalibration(makeParallelRig(0.12, 700.0), folder_ / "good.yaml");
  writeFileAtomically(folder_ / "extra.yaml", readFile(folder_ / "good.yaml") + extra);
  EXPECT_NO_THROW(readStereoCalibration(folder_ / "extra.yaml"));
  writeFileAtomically(folder_ / "bad-extra.yaml", readFile(folder_ / "good.yaml") + "rms: [ 1, 2 ]\n");
  EXPECT_THROW(readStereoCalibration(folder_ / "bad-extra.yaml"), FileError);
}

TEST_F(BadCalibration, RThatIsNotARotationIsRejected) {
  const std::string message = messageFor("data: [ 1., 0., 0., 0., 1.", "data: [ 2., 0., 0., 0., 1.");
  EXPECT_NE(message.find("expected a rotation matrix"), std::string::npos) << message;
}

}  // namespace
}  // namespace hx::vision

namespace hx::vision {
namespace {

TEST(StereoCalibration, RecoversAKnownRigFromRenderedChessboards) {
  StereoRig truth = makeParallelRig(0.15, 650.0);
  truth.T_right_left.linear() = Eigen::AngleAxisd(0.04, Vector3::UnitY()).toRotationMatrix();
  const cv::Size inner(9, 6);
  const double square = 0.03;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<StereoFrame> frames;
  for (int i = 0; i < 14; ++i) {
    const Matrix3 R = (Eigen::AngleAxisd(0.4 * unit(rng), Vector3::UnitX()) *
                       Eigen::AngleAxisd(0.4 * unit(rng), Vector3::UnitY()) *
                       Eigen::AngleAxisd(0.3 * unit(rng), Vector3::UnitZ()))
                          .toRotationMatrix();
    // Board centre in view, 0.6 to 0.9 m away.
    const Vector3 centre(0.03 * unit(rng), 0.03 * unit(rng), 0.75 + 0.15 * unit(rng));
    const Vector3 offset = R * Vector3(4 * square, 2.5 * square, 0.0);
    frames.push_back(
        sim::renderChessboard(truth, inner, square, makeTransform(Quaternion(R), centre - offset), i));
  }
  auto source = makeGeneratedSource([&](long long i) { return frames[static_cast<std::size_t>(i)]; },
                                    static_cast<long long>(frames.size()), "chessboards");
  const StereoCalibrationResult result = calibrateStereoFromChessboards(*source, {inner, square, 6});
  EXPECT_GE(result.pairs_used, 10);
  EXPECT_LT(result.rms_reprojection_px, 0.5);
  EXPECT_NEAR(result.rig.left.fx, 650.0, 6.5);
  EXPECT_NEAR(result.rig.T_right_left.translation().norm(), 0.15, 0.002);
  EXPECT_LT(rotationDistance(result.rig.T_right_left, truth.T_right_left), 0.005);
}

TEST(StereoCalibration, TooFewBoardsSaysWhatToCheck) {
  std::vector<StereoFrame> frames(3);
  for (StereoFrame& frame : frames) {
    frame.left = cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(90));
    frame.right = frame.left.clone();
  }
  auto source =
      makeGeneratedSource([&](long long i) { return frames[static_cast<std::size_t>(i)]; }, 3, "blank");
  try {
    calibrateStereoFromChessboards(*source, {});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("found in both images of 0 pairs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Check --board"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hx::vision
