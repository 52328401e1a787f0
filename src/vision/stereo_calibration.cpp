// SPDX-License-Identifier: MIT
#include "vision/stereo_calibration.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace hx::vision {

namespace {

bool findCorners(const cv::Mat& bgr, const cv::Size& inner, std::vector<cv::Point2f>& corners) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  if (!cv::findChessboardCorners(grey, inner, corners,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
    return false;
  }
  cv::cornerSubPix(grey, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 40, 0.001));
  return true;
}

Camera cameraFrom(const cv::Mat& K, const cv::Mat& D, const cv::Size& size) {
  Camera camera;
  camera.width = size.width;
  camera.height = size.height;
  camera.fx = K.at<double>(0, 0);
  camera.fy = K.at<double>(1, 1);
  camera.cx = K.at<double>(0, 2);
  camera.cy = K.at<double>(1, 2);
  for (int k = 0; k < 5 && k < static_cast<int>(D.total()); ++k) camera.distortion[k] = D.at<double>(k);
  return camera;
}

}  // namespace

StereoCalibrationResult calibrateStereoFromChessboards(StereoSource& source,
                                                       const ChessboardOptions& options) {
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> left_points, right_points;
  std::vector<cv::Point3f> board;
  for (int row = 0; row < options.inner_corners.height; ++row) {
    for (int column = 0; column < options.inner_corners.width; ++column) {
      board.emplace_back(static_cast<float>(column * options.square_m),
                         static_cast<float>(row * options.square_m), 0.0f);
    }
  }
  StereoCalibrationResult result;
  cv::Size size;
  while (auto frame = source.next()) {
    std::vector<cv::Point2f> left, right;
    if (!findCorners(frame->left, options.inner_corners, left) ||
        !findCorners(frame->right, options.inner_corners, right)) {
      result.pairs_skipped.push_back(frame->index);
      continue;
    }
    size = frame->left.size();
    object_points.push_back(board);
    left_points.push_back(left);
    right_points.push_back(right);
  }
  result.pairs_used = static_cast<int>(object_points.size());
  if (result.pairs_used < options.min_pairs) {
    throw std::runtime_error(
        "the chessboard (" + std::to_string(options.inner_corners.width) + " x " +
        std::to_string(options.inner_corners.height) + " inner corners) was found in both images of " +
        std::to_string(result.pairs_used) + " pairs; at least " + std::to_string(options.min_pairs) +
        " are needed. Check --board (inner corners, not squares) and the images.");
  }
  cv::Mat K1, D1, K2, D2, R, T, E, F;
  std::vector<cv::Mat> rvecs, tvecs;
  result.left_rms_px = cv::calibrateCamera(object_points, left_points, size, K1, D1, rvecs, tvecs);
  result.right_rms_px = cv::calibrateCamera(object_points, right_points, size, K2, D2, rvecs, tvecs);
  result.rms_reprojection_px = cv::stereoCalibrate(object_points, left_points, right_points, K1, D1, K2, D2,
                                                   size, R, T, E, F, cv::CALIB_USE_INTRINSIC_GUESS);
  result.rig.left = cameraFrom(K1, D1, size);
  result.rig.right = cameraFrom(K2, D2, size);
  Matrix3 R_right_left;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_right_left(r, c) = R.at<double>(r, c);
  }
  // Re-orthonormalise: OpenCV's R is a rotation to numerical precision.
  const Eigen::JacobiSVD<Matrix3> svd(R_right_left, Eigen::ComputeFullU | Eigen::ComputeFullV);
  result.rig.T_right_left = makeTransform(Quaternion(Matrix3(svd.matrixU() * svd.matrixV().transpose())),
                                          Vector3(T.at<double>(0), T.at<double>(1), T.at<double>(2)));
  return result;
}

}  // namespace hx::vision
