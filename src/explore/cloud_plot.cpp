// SPDX-License-Identifier: MIT
#include "explore/cloud_plot.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/units.h"

namespace hx::explore {

cv::Mat plotCloud(const std::vector<Vector3>& points, const std::vector<Segment>& truth) {
  constexpr int kPanel = 460, kMargin = 40;
  cv::Mat image(kPanel + 2 * kMargin, 2 * kPanel + 3 * kMargin, CV_8UC3, cv::Scalar(255, 255, 255));
  const PlaneFit plane = fitPlane(points);
  // Everything in a frame whose z is the plane's normal (world z when there is no fit).
  Matrix3 R = Matrix3::Identity();
  Vector3 origin = plane.valid ? plane.centroid : Vector3::Zero();
  if (plane.valid) {
    const Vector3 z = plane.normal;
    const Vector3 x = (Vector3::UnitX() - Vector3::UnitX().dot(z) * z).normalized();
    R << x, z.cross(x), z;
  }
  const auto local = [&](const Vector3& p) -> Vector3 { return R.transpose() * (p - origin); };
  double extent = 0.01;
  for (const Vector3& p : points) extent = std::max(extent, local(p).head<2>().cwiseAbs().maxCoeff());
  for (const Segment& s : truth)
    extent = std::max(
        {extent, local(s.a).head<2>().cwiseAbs().maxCoeff(), local(s.b).head<2>().cwiseAbs().maxCoeff()});
  extent *= 1.1;
  const double scale = kPanel / (2.0 * extent);
  // Side view: z exaggerated so that millimetres of deviation show.
  double depth = 0.002;
  for (const Vector3& p : points) depth = std::max(depth, std::abs(local(p).z()));
  for (const Segment& s : truth)
    depth = std::max({depth, std::abs(local(s.a).z()), std::abs(local(s.b).z())});
  const double side_scale = kPanel / (2.4 * depth);
  const auto top = [&](const Vector3& p) {
    const Vector3 q = local(p);
    return cv::Point(kMargin + static_cast<int>(kPanel / 2.0 + q.x() * scale),
                     kMargin + static_cast<int>(kPanel / 2.0 - q.y() * scale));
  };
  const auto side = [&](const Vector3& p) {
    const Vector3 q = local(p);
    return cv::Point(2 * kMargin + kPanel + static_cast<int>(kPanel / 2.0 + q.x() * scale),
                     kMargin + static_cast<int>(kPanel / 2.0 - q.z() * side_scale));
  };
  for (const Segment& s : truth) {
    cv::line(image, top(s.a), top(s.b), cv::Scalar(170, 170, 170), 2, cv::LINE_AA);
    cv::line(image, side(s.a), side(s.b), cv::Scalar(170, 170, 170), 2, cv::LINE_AA);
  }
  cv::line(image, cv::Point(2 * kMargin + kPanel, kMargin + kPanel / 2),
           cv::Point(2 * kMargin + 2 * kPanel, kMargin + kPanel / 2), cv::Scalar(120, 120, 120), 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool below = plane.valid && plane.signed_distances_m[i] < 0.0;
    const cv::Scalar colour = below ? cv::Scalar(40, 40, 220) : cv::Scalar(40, 170, 40);
    cv::circle(image, top(points[i]), 2, colour, cv::FILLED, cv::LINE_AA);
    cv::circle(image, side(points[i]), 2, colour, cv::FILLED, cv::LINE_AA);
  }
  const auto text = [&](const std::string& label, int x, int y) {
    cv::putText(image, label, cv::Point(x, y), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(30, 30, 30), 1,
                cv::LINE_AA);
  };
  text("top view: " + std::to_string(points.size()) + " points, the truth in grey", kMargin, 25);
  char sigma[96];
  std::snprintf(sigma, sizeof sigma, "side view, height x%.0f: sigma %.2f mm", side_scale / scale,
                mToMm(plane.sigma_m));
  text(sigma, 2 * kMargin + kPanel, 25);
  text("red: below the fitted plane, green: above", 2 * kMargin + kPanel, kPanel + kMargin + 25);
  char bar[32];
  std::snprintf(bar, sizeof bar, "%.0f mm", mToMm(50.0 / scale) * 1e0);
  cv::line(image, cv::Point(kMargin, kPanel + kMargin + 20), cv::Point(kMargin + 50, kPanel + kMargin + 20),
           cv::Scalar(0, 0, 0), 2);
  text(bar, kMargin + 56, kPanel + kMargin + 25);
  return image;
}

void writeCloudPlot(const std::vector<Vector3>& points, const std::vector<Segment>& truth,
                    const std::filesystem::path& file) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", plotCloud(points, truth), png))
    throw FileError({file, {}, {}}, "cannot encode the plot as PNG");
  writeFileAtomically(file, std::string(png.begin(), png.end()));
}

}  // namespace hx::explore
