// SPDX-License-Identifier: MIT
#include "vision/stereo_rig.h"

#include <opencv2/core.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::vision {

std::optional<Vector2> Camera::project(const Vector3& p) const {
  if (p.z() <= 1e-6) return std::nullopt;
  const double x = p.x() / p.z();
  const double y = p.y() / p.z();
  const double r2 = x * x + y * y;
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return Vector2(fx * xd + cx, fy * yd + cy);
}

Vector2 Camera::normalise(const Vector2& uv) const {
  const double xd = (uv.x() - cx) / fx;
  const double yd = (uv.y() - cy) / fy;
  if (distortion.isZero()) return {xd, yd};
  // Invert the distortion by fixed-point iteration, as cv::undistortPoints does.
  const double k1 = distortion[0], k2 = distortion[1], p1 = distortion[2], p2 = distortion[3],
               k3 = distortion[4];
  double x = xd, y = yd;
  for (int i = 0; i < 10; ++i) {
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double dx = 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double dy = p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    x = (xd - dx) / radial;
    y = (yd - dy) / radial;
  }
  return {x, y};
}

double StereoRig::epipolarDistance(const Vector2& uv_left, const Vector2& uv_right) const {
  // E = [t]x R maps a left ray to its epipolar line in the right camera's normalised plane.
  const Vector2 left_n = left.normalise(uv_left);
  const Vector2 right_n = right.normalise(uv_right);
  const Vector3 t = T_right_left.translation();
  Matrix3 t_cross;
  t_cross << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  const Vector3 line = t_cross * T_right_left.linear() * Vector3(left_n.x(), left_n.y(), 1.0);
  const double norm = std::hypot(line.x(), line.y());
  if (norm < 1e-15) return 0.0;
  const double distance_normalised = std::abs(line.dot(Vector3(right_n.x(), right_n.y(), 1.0))) / norm;
  return distance_normalised * 0.5 * (right.fx + right.fy);
}

std::optional<Vector3> StereoRig::triangulate(const Vector2& uv_left, const Vector2& uv_right) const {
  const Vector2 a = left.normalise(uv_left);
  const Vector2 b = right.normalise(uv_right);
  // Both rays in the left frame: o1 = 0, d1; o2 = camera centre of the right camera, d2.
  const Transform3 T_left_right = T_right_left.inverse();
  const Vector3 d1 = Vector3(a.x(), a.y(), 1.0).normalized();
  const Vector3 d2 = (T_left_right.linear() * Vector3(b.x(), b.y(), 1.0)).normalized();
  const Vector3 o2 = T_left_right.translation();
  const double d1d2 = d1.dot(d2);
  const double denominator = 1.0 - d1d2 * d1d2;
  if (denominator < 1e-12) return std::nullopt;
  const double s = (d1.dot(o2) - d1d2 * d2.dot(o2)) / denominator;
  const double u = (d1d2 * d1.dot(o2) - d2.dot(o2)) / denominator;
  return 0.5 * (s * d1 + (o2 + u * d2));
}

StereoRig makeParallelRig(double baseline_m, double focal_px, int width, int height) {
  StereoRig rig;
  for (Camera* camera : {&rig.left, &rig.right}) {
    camera->width = width;
    camera->height = height;
    camera->fx = camera->fy = focal_px;
    camera->cx = (width - 1) / 2.0;
    camera->cy = (height - 1) / 2.0;
  }
  // The right camera sits at +baseline along the left camera's x: p_right = p_left - b x.
  rig.T_right_left.translation() = Vector3(-baseline_m, 0.0, 0.0);
  return rig;
}

namespace {

constexpr const char* kOpenCvHeader = "%YAML:1.0";

// A matrix as OpenCV writes it: {rows, cols, dt, data}.
Eigen::MatrixXd readOpenCvMatrix(const io::YamlNode& node, int rows, int cols) {
  node.find("dt");  // OpenCV's element type; the numbers are read as doubles whatever it says
  const long long r = node["rows"].asInteger(1, 16);
  const long long c = node["cols"].asInteger(1, 16);
  const std::vector<double> data = node["data"].asDoubles();
  if (r * c != static_cast<long long>(data.size())) node["data"].fail("expected rows x cols numbers");
  Eigen::MatrixXd matrix(r, c);
  for (long long i = 0; i < r; ++i) {
    for (long long j = 0; j < c; ++j) matrix(i, j) = data[static_cast<std::size_t>(i * c + j)];
  }
  if (rows > 0 && (r != rows || c != cols) && !(rows == 1 && r * c == cols) &&
      !(cols == 1 && r * c == rows)) {
    node.fail("expected a " + std::to_string(rows) + " x " + std::to_string(cols) + " matrix, got " +
              std::to_string(r) + " x " + std::to_string(c));
  }
  return matrix;
}

// A camera from its intrinsic matrix and distortion coefficients, as both file formats
// store them (names of the nodes for the error messages).
Camera cameraFrom(const io::YamlNode& K_node, const io::YamlNode& d_node, int width, int height) {
  const Eigen::MatrixXd K = readOpenCvMatrix(K_node, 3, 3);
  const Eigen::MatrixXd d = readOpenCvMatrix(d_node, -1, -1);
  if (d.size() < 4 || d.size() > 14)
    d_node.fail("expected 4 to 14 distortion coefficients, got " + std::to_string(d.size()));
  for (Eigen::Index i = 5; i < d.size(); ++i) {
    if (d.data()[i] != 0.0) d_node.fail("only the k1, k2, p1, p2, k3 distortion model is supported");
  }
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = K(0, 0);
  camera.fy = K(1, 1);
  camera.cx = K(0, 2);
  camera.cy = K(1, 2);
  if (!(camera.fx > 0 && camera.fy > 0)) K_node.fail("expected positive focal lengths");
  for (Eigen::Index i = 0; i < std::min<Eigen::Index>(5, d.size()); ++i) camera.distortion[i] = d.data()[i];
  return camera;
}

io::YamlNode parseOpenCvYaml(const std::filesystem::path& file) {
  std::string text = readFile(file);
  // OpenCV's "%YAML:1.0" directive is not YAML 1.2; blank it out (keeping line numbers).
  if (text.rfind(kOpenCvHeader, 0) == 0) text.replace(0, std::string(kOpenCvHeader).size(), "");
  return io::parseYaml(text, file);
}

void putMatrix(cv::FileStorage& fs, const std::string& name, const Eigen::MatrixXd& m) {
  cv::Mat mat(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < mat.rows; ++r) {
    for (int c = 0; c < mat.cols; ++c) mat.at<double>(r, c) = m(r, c);
  }
  fs << name << mat;
}

Eigen::Matrix3d intrinsicMatrix(const Camera& camera) {
  Eigen::Matrix3d K;
  K << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
  return K;
}

}  // namespace

StereoRig readStereoCalibration(const std::filesystem::path& file) {
  const io::YamlNode root = parseOpenCvYaml(file);
  const io::YamlNode size = root["image_size"];
  std::vector<double> wh;
  if (size.isSequence()) {
    wh = size.asDoubles(2);
  } else {
    const Eigen::MatrixXd m = readOpenCvMatrix(size, 1, 2);
    wh = {m.data()[0], m.data()[1]};
  }
  if (!(wh[0] >= 16 && wh[1] >= 16 && wh[0] <= 16384 && wh[1] <= 16384))
    size.fail("expected [width, height] of 16 to 16384 pixels");
  const int width = static_cast<int>(wh[0]);
  const int height = static_cast<int>(wh[1]);
  StereoRig rig;
  rig.left = cameraFrom(root["M1"], root["D1"], width, height);
  rig.right = cameraFrom(root["M2"], root["D2"], width, height);
  const Eigen::MatrixXd R = readOpenCvMatrix(root["R"], 3, 3);
  const Eigen::MatrixXd T = readOpenCvMatrix(root["T"], 3, 1);
  if (!isRotation(R, 1e-4)) root["R"].fail("expected a rotation matrix (orthonormal, det +1)");
  rig.T_right_left.linear() = R;
  rig.T_right_left.translation() = Vector3(T.data()[0], T.data()[1], T.data()[2]) * kMetresPerMillimetre;
  if (rig.T_right_left.translation().norm() < 1e-4)
    root["T"].fail("expected a baseline of more than 0.1 mm (T is in millimetres)");
  // What OpenCV's own stereo tools write beside these (its stereo_calib sample's rectification,
  // the essential and fundamental matrices, the RMS) must be well formed and is not used; any
  // other key is a typo, named with the nearest one known.
  for (const char* key : {"R1", "R2", "P1", "P2", "Q", "E", "F"}) {
    if (const auto node = root.find(key)) readOpenCvMatrix(*node, -1, -1);
  }
  if (const auto rms = root.find("rms")) rms->asDouble();
  root.rejectUnknownKeys();
  return rig;
}

void writeStereoCalibration(const StereoRig& rig, const std::filesystem::path& file) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "image_size" << std::vector<int>{rig.left.width, rig.left.height};
  putMatrix(fs, "M1", intrinsicMatrix(rig.left));
  putMatrix(fs, "D1", rig.left.distortion.transpose());
  putMatrix(fs, "M2", intrinsicMatrix(rig.right));
  putMatrix(fs, "D2", rig.right.distortion.transpose());
  putMatrix(fs, "R", rig.T_right_left.linear());
  putMatrix(fs, "T", rig.T_right_left.translation() / kMetresPerMillimetre);
  writeFileAtomically(file, fs.releaseAndGetString());
}

Camera readRosCameraInfo(const std::filesystem::path& file) {
  const io::YamlNode root = io::loadYamlFile(file);
  const int width = static_cast<int>(root["image_width"].asInteger(16, 16384));
  const int height = static_cast<int>(root["image_height"].asInteger(16, 16384));
  const std::string model = root["distortion_model"].asString();
  if (model != "plumb_bob" && model != "rational_polynomial") {
    root["distortion_model"].fail("expected plumb_bob (k1, k2, p1, p2, k3)");
  }
  Camera camera = cameraFrom(root["camera_matrix"], root["distortion_coefficients"], width, height);
  // The rest of what ROS's calibration writes: its name, and the rectification and projection
  // of a stereo pair, well formed and not used. Any other key is a typo.
  root.find("camera_name");
  if (const auto node = root.find("rectification_matrix")) readOpenCvMatrix(*node, 3, 3);
  if (const auto node = root.find("projection_matrix")) readOpenCvMatrix(*node, 3, 4);
  root.rejectUnknownKeys();
  return camera;
}

void writeRosCameraInfo(const Camera& camera, const std::string& camera_name,
                        const std::filesystem::path& file) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  const auto matrix = [&](const char* key, int rows, int cols, const std::vector<double>& data) {
    out << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "rows" << YAML::Value << rows
        << YAML::Key << "cols" << YAML::Value << cols << YAML::Key << "data" << YAML::Value << YAML::Flow
        << data << YAML::EndMap;
  };
  out << YAML::BeginMap;
  out << YAML::Key << "image_width" << YAML::Value << camera.width;
  out << YAML::Key << "image_height" << YAML::Value << camera.height;
  out << YAML::Key << "camera_name" << YAML::Value << camera_name;
  matrix("camera_matrix", 3, 3, {camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1});
  out << YAML::Key << "distortion_model" << YAML::Value << "plumb_bob";
  matrix("distortion_coefficients", 1, 5,
         {camera.distortion[0], camera.distortion[1], camera.distortion[2], camera.distortion[3],
          camera.distortion[4]});
  matrix("rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  matrix("projection_matrix", 3, 4, {camera.fx, 0, camera.cx, 0, 0, camera.fy, camera.cy, 0, 0, 0, 1, 0});
  out << YAML::EndMap;
  writeFileAtomically(file, std::string(out.c_str()) + "\n");
}

}  // namespace hx::vision
