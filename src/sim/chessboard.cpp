// SPDX-License-Identifier: MIT
#include "sim/chessboard.h"

#include <opencv2/imgproc.hpp>

namespace hx::sim {

namespace {

constexpr int kPixelsPerSquare = 40;

cv::Mat boardTexture(const cv::Size& inner) {
  // One more square than inner corners each way, plus a white margin of one square.
  const int squares_x = inner.width + 1, squares_y = inner.height + 1;
  cv::Mat texture((squares_y + 2) * kPixelsPerSquare, (squares_x + 2) * kPixelsPerSquare, CV_8U,
                  cv::Scalar(255));
  for (int y = 0; y < squares_y; ++y) {
    for (int x = 0; x < squares_x; ++x) {
      if ((x + y) % 2 == 0) {
        texture(cv::Rect((x + 1) * kPixelsPerSquare, (y + 1) * kPixelsPerSquare, kPixelsPerSquare,
                         kPixelsPerSquare))
            .setTo(0);
      }
    }
  }
  return texture;
}

}  // namespace

vision::StereoFrame renderChessboard(const vision::StereoRig& rig, const cv::Size& inner_corners,
                                     double square_m, const Transform3& T_left_board, long long index) {
  const cv::Mat texture = boardTexture(inner_corners);
  // Texture pixel (u, v) lies on the board at ((u / k - 2) s, (v / k - 2) s): the first inner
  // corner is two squares in (margin plus the first square).
  vision::StereoFrame frame;
  frame.index = index;
  for (int side = 0; side < 2; ++side) {
    const vision::Camera& camera = side == 0 ? rig.left : rig.right;
    const Transform3 T_camera_board = side == 0 ? T_left_board : rig.T_right_left * T_left_board;
    Eigen::Matrix3d K;
    K << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
    Eigen::Matrix3d board_from_texture;
    board_from_texture << square_m / kPixelsPerSquare, 0, -2.0 * square_m, 0, square_m / kPixelsPerSquare,
        -2.0 * square_m, 0, 0, 1;
    Eigen::Matrix3d plane;
    plane << T_camera_board.linear().col(0), T_camera_board.linear().col(1), T_camera_board.translation();
    const Eigen::Matrix3d H = K * plane * board_from_texture;
    cv::Mat H_cv(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) H_cv.at<double>(r, c) = H(r, c);
    }
    cv::Mat grey;
    cv::warpPerspective(texture, grey, H_cv, cv::Size(camera.width, camera.height), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT, cv::Scalar(128));
    cv::Mat& out = side == 0 ? frame.left : frame.right;
    cv::cvtColor(grey, out, cv::COLOR_GRAY2BGR);
  }
  return frame;
}

}  // namespace hx::sim
