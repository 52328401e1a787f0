// SPDX-License-Identifier: MIT
// hx stereo calibrate on real photographs named as shipped: OpenCV's stereo chessboard
// pairs (opencv-doc), left01.jpg ... left14.jpg without 10. The reference is OpenCV's own
// stereo calibration sample's recipe (samples/cpp/stereo_calib.cpp), computed here.
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

#include "support/hx_command.h"
#include "support/temporary_directory.h"
#include "vision/stereo_rig.h"

namespace hx {
namespace {

const std::filesystem::path kPhotos = "/usr/share/doc/opencv-doc/examples/data";
constexpr double kSquareMm = 25.0;

struct Reference {
  double fx_left = 0.0, fx_right = 0.0, baseline_mm = 0.0;
  int pairs = 0;
};

// The sample's recipe: corners refined in an 11 x 11 window, intrinsics initialised from the
// homographies, then one joint fit with the same focal length, a fixed aspect ratio, no
// tangential distortion and the rational model with k3..k5 fixed.
Reference opencvSampleCalibration() {
  const cv::Size inner(9, 6);
  std::vector<cv::Point3f> board;
  for (int row = 0; row < inner.height; ++row)
    for (int column = 0; column < inner.width; ++column)
      board.emplace_back(static_cast<float>(column * kSquareMm), static_cast<float>(row * kSquareMm), 0.0f);
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points[2];
  cv::Size size;
  for (int number = 1; number <= 14; ++number) {
    std::vector<cv::Point2f> corners[2];
    bool found = true;
    for (int side = 0; side < 2 && found; ++side) {
      char name[32];
      std::snprintf(name, sizeof name, side == 0 ? "left%02d.jpg" : "right%02d.jpg", number);
      if (!std::filesystem::exists(kPhotos / name)) {  // 10 is missing
        found = false;
        break;
      }
      const cv::Mat grey = cv::imread((kPhotos / name).string(), cv::IMREAD_GRAYSCALE);
      if (grey.empty()) {
        found = false;
        break;
      }
      size = grey.size();
      found = cv::findChessboardCorners(grey, inner, corners[side],
                                        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
      if (found)
        cv::cornerSubPix(grey, corners[side], cv::Size(11, 11), cv::Size(-1, -1),
                         cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
    }
    if (!found) continue;
    object_points.push_back(board);
    image_points[0].push_back(corners[0]);
    image_points[1].push_back(corners[1]);
  }
  cv::Mat K[2], D[2], R, T, E, F;
  for (int side = 0; side < 2; ++side)
    K[side] = cv::initCameraMatrix2D(object_points, image_points[side], size, 0);
  cv::stereoCalibrate(object_points, image_points[0], image_points[1], K[0], D[0], K[1], D[1], size, R, T, E,
                      F,
                      cv::CALIB_FIX_ASPECT_RATIO + cv::CALIB_ZERO_TANGENT_DIST +
                          cv::CALIB_USE_INTRINSIC_GUESS + cv::CALIB_SAME_FOCAL_LENGTH +
                          cv::CALIB_RATIONAL_MODEL + cv::CALIB_FIX_K3 + cv::CALIB_FIX_K4 + cv::CALIB_FIX_K5,
                      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  return {K[0].at<double>(0, 0), K[1].at<double>(0, 0), cv::norm(T), static_cast<int>(object_points.size())};
}

TEST(StereoPhotos, OpenCvsPhotographsNamedAsShippedCalibrateWithinOnePercentOfOpenCvsOwnRecipe) {
  ASSERT_TRUE(std::filesystem::exists(kPhotos / "left01.jpg"))
      << "OpenCV's sample photographs come with Debian's opencv-doc (scripts/install-deps installs it)";
  const Reference reference = opencvSampleCalibration();
  ASSERT_GE(reference.pairs, 10);
  const hx::testing::TemporaryDirectory folder;
  // Numbered from 01 with 10 missing, as a pattern and as a glob: both must give the same rig.
  const std::string as_pattern =
      "--left " + (kPhotos / "left%02d.jpg").string() + " --right " + (kPhotos / "right%02d.jpg").string();
  const std::string as_glob = "--left '" + (kPhotos / "left[0-9]*.jpg").string() + "' --right '" +
                              (kPhotos / "right[0-9]*.jpg").string() + "'";
  for (const std::string& images : {as_pattern, as_glob}) {
    const std::filesystem::path out = folder / "stereo.yaml";
    const testing::CommandResult run =
        testing::runHx("stereo calibrate " + images + " --board 9x6 --square-mm 25 --out " + out.string());
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const std::string& output = run.output;
    EXPECT_NE(output.find("13 pairs numbered 1 to 14, 1 number missing"), std::string::npos) << output;
    const vision::StereoRig rig = vision::readStereoCalibration(out);
    const double baseline_mm = rig.T_right_left.translation().norm() * 1e3;
    std::printf(
        "%s\n  hx: fx %.2f / %.2f px, baseline %.3f mm; OpenCV's recipe: fx %.2f / %.2f px, baseline %.3f mm "
        "(%d pairs)\n",
        images.c_str(), rig.left.fx, rig.right.fx, baseline_mm, reference.fx_left, reference.fx_right,
        reference.baseline_mm, reference.pairs);
    EXPECT_NEAR(rig.left.fx / reference.fx_left, 1.0, 0.01);
    EXPECT_NEAR(rig.right.fx / reference.fx_right, 1.0, 0.01);
    EXPECT_NEAR(baseline_mm / reference.baseline_mm, 1.0, 0.01);
  }
}

}  // namespace
}  // namespace hx
