// SPDX-License-Identifier: MIT
/// @file The calibrated stereo pair: intrinsics, distortion and extrinsics; projection,
/// epipolar geometry and triangulation. The left camera frame is the tracking frame.
///
/// Files: an OpenCV FileStorage YAML with `image_size` ([width, height]), `M1`, `D1`, `M2`,
/// `D2`, `R`, `T` as OpenCV's stereo calibration sample names them, where
/// `p_right = R * p_left + T` and T is in millimetres; and ROS `camera_info` YAML per camera.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "core/transform.h"

namespace hx::vision {

using Vector2 = Eigen::Vector2d;

/// One pinhole camera with OpenCV's distortion model (k1, k2, p1, p2, k3).
struct Camera {
  int width = 640, height = 480;
  double fx = 600, fy = 600, cx = 320, cy = 240;
  Eigen::Matrix<double, 5, 1> distortion = Eigen::Matrix<double, 5, 1>::Zero();

  /// The pixel of a point in this camera's frame (metres, z forward); nothing behind it.
  std::optional<Vector2> project(const Vector3& p_camera) const;
  /// The normalised, undistorted image coordinates (x/z, y/z) of a pixel.
  Vector2 normalise(const Vector2& uv) const;
  bool contains(const Vector2& uv, double margin = 0.0) const {
    return uv.x() >= margin && uv.y() >= margin && uv.x() < width - margin && uv.y() < height - margin;
  }
  /// How far uv lies inside the image from its nearest edge, in pixels (negative outside).
  double insideBy(const Vector2& uv) const {
    return std::min({uv.x(), uv.y(), width - uv.x(), height - uv.y()});
  }
};

struct StereoRig {
  Camera left, right;
  Transform3 T_right_left = Transform3::Identity();  ///< p_right = T_right_left * p_left (metres)

  /// The distance in pixels of `uv_right` from the epipolar line of `uv_left` in the right
  /// image (on undistorted coordinates).
  double epipolarDistance(const Vector2& uv_left, const Vector2& uv_right) const;
  /// The point seen at uv_left and uv_right, in the left camera frame (metres): the midpoint
  /// of the closest approach of the two rays. Nothing for parallel rays.
  std::optional<Vector3> triangulate(const Vector2& uv_left, const Vector2& uv_right) const;
};

/// A rig of two identical 640 x 480 cameras `baseline_m` apart, the right one to the right of
/// the left one (+x of the left camera), both looking along +z.
StereoRig makeParallelRig(double baseline_m = 0.12, double focal_px = 700.0, int width = 640,
                          int height = 480);

/// Reads an OpenCV stereo calibration YAML.
/// @throws hx::FileError naming file and line: a missing key, a matrix of the wrong size, a
///   non-finite value, R that is not a rotation, an image size that is not positive.
StereoRig readStereoCalibration(const std::filesystem::path& file);
/// Writes one that OpenCV's cv::FileStorage reads (and this project too), atomically.
void writeStereoCalibration(const StereoRig& rig, const std::filesystem::path& file);

/// ROS camera_info YAML (image_width, image_height, camera_matrix, distortion_model
/// plumb_bob, distortion_coefficients, rectification_matrix, projection_matrix).
Camera readRosCameraInfo(const std::filesystem::path& file);
void writeRosCameraInfo(const Camera& camera, const std::string& camera_name,
                        const std::filesystem::path& file);

}  // namespace hx::vision
