// SPDX-License-Identifier: MIT
#include "sim/stereo_renderer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/units.h"
#include "vision/markers.h"

namespace hx::sim {

namespace {

const cv::Scalar kYellow(0, 215, 240);
const cv::Scalar kRed(35, 30, 215);
const cv::Scalar kGreen(60, 170, 30);
const cv::Scalar kSkin(120, 150, 205);

constexpr int kSegments = 48;  // around the band
// How far the band's polygons (the forearm and the hand included) reach from its origin.
constexpr double kBandReach_m = 0.35;

// A strip of a cylinder about x: from angle a0 to a1, from x0 to x1, radius r.
std::vector<Vector3> cylinderQuad(double x0, double x1, double a0, double a1, double r) {
  return {Vector3(x0, r * std::cos(a0), r * std::sin(a0)), Vector3(x1, r * std::cos(a0), r * std::sin(a0)),
          Vector3(x1, r * std::cos(a1), r * std::sin(a1)), Vector3(x0, r * std::cos(a1), r * std::sin(a1))};
}

void addCylinder(std::vector<std::vector<Vector3>>& quads, std::vector<Vector3>& normals, double x0,
                 double x1, double r, int segments) {
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    quads.push_back(cylinderQuad(x0, x1, a0, a1, r));
    const double mid = 0.5 * (a0 + a1);
    normals.emplace_back(0.0, std::cos(mid), std::sin(mid));
  }
}

}  // namespace

StereoRenderer::StereoRenderer(const vision::BandSpec& spec, const vision::StereoRig& rig,
                               const SceneOptions& options)
    : spec_(spec), rig_(rig), options_(options) {
  const double r = spec.radius_m;
  const double half_width = spec.band_width_m / 2.0;
  const double x_centre = spec.ring_spacing_m / 2.0;
  std::vector<std::vector<Vector3>> quads;
  std::vector<Vector3> normals;
  addCylinder(quads, normals, x_centre - half_width, x_centre + half_width, r, kSegments);
  for (std::size_t i = 0; i < quads.size(); ++i)
    band_polygons_.push_back({quads[i], normals[i], kYellow, true, true});

  // Markers follow the curvature: four strips each, a hair above the band.
  const double half_marker = spec.marker_size_m / 2.0;
  const std::vector<vision::BandMarker> markers = spec.markers();
  for (std::size_t m = 0; m < markers.size(); ++m) {
    const vision::BandMarker& marker = markers[m];
    const double x = marker.p_band.x();
    const double half_angle = half_marker / r;
    for (int k = 0; k < 4; ++k) {
      const double a0 = marker.angle_rad - half_angle + 2.0 * half_angle * k / 4.0;
      const double a1 = marker.angle_rad - half_angle + 2.0 * half_angle * (k + 1) / 4.0;
      const double mid = 0.5 * (a0 + a1);
      band_polygons_.push_back({cylinderQuad(x - half_marker, x + half_marker, a0, a1, r * 1.004),
                                Vector3(0.0, std::cos(mid), std::sin(mid)),
                                marker.colour == vision::MarkerColour::kGreen ? kGreen : kRed, true, true,
                                -0.01, static_cast<int>(m)});
    }
  }

  if (options.hand_and_arm) {
    // The forearm through the band towards -x, the hand beyond ring B towards +x.
    quads.clear();
    normals.clear();
    addCylinder(quads, normals, x_centre - 0.25, x_centre - half_width + 0.002, 0.92 * r, 24);
    for (std::size_t i = 0; i < quads.size(); ++i)
      band_polygons_.push_back({quads[i], normals[i], kSkin, true, true});
    const double hx0 = x_centre + half_width + 0.004, hx1 = hx0 + 0.17, hy = 0.85 * r, hz = 0.45 * r;
    const Vector3 corners[8] = {{hx0, -hy, -hz}, {hx1, -hy, -hz}, {hx1, hy, -hz}, {hx0, hy, -hz},
                                {hx0, -hy, hz},  {hx1, -hy, hz},  {hx1, hy, hz},  {hx0, hy, hz}};
    const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {3, 7, 6, 2}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    const Vector3 face_normals[6] = {-Vector3::UnitZ(), Vector3::UnitZ(), -Vector3::UnitY(),
                                     Vector3::UnitY(),  Vector3::UnitX(), -Vector3::UnitX()};
    for (int f = 0; f < 6; ++f) {
      band_polygons_.push_back(
          {{corners[faces[f][0]], corners[faces[f][1]], corners[faces[f][2]], corners[faces[f][3]]},
           face_normals[f],
           kSkin,
           true,
           true});
    }
  }

  // Static clutter behind the working volume, 1.2 to 2.2 m away, facing the cameras.
  std::mt19937_64 rng(options.seed * 7919 + 17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto addPatch = [&](double cx, double cy, double z, double w, double h, const cv::Scalar& colour) {
    background_polygons_.push_back({{Vector3(cx - w, cy - h, z), Vector3(cx + w, cy - h, z),
                                     Vector3(cx + w, cy + h, z), Vector3(cx - w, cy + h, z)},
                                    -Vector3::UnitZ(),
                                    colour,
                                    false,
                                    false});
  };
  // A back wall and a table top.
  addPatch(0.0, 0.0, 2.6, 3.0, 3.0, cv::Scalar(150, 140, 130));
  background_polygons_.push_back(
      {{Vector3(-1.5, 0.35, 0.3), Vector3(1.5, 0.35, 0.3), Vector3(1.5, 0.35, 2.5), Vector3(-1.5, 0.35, 2.5)},
       -Vector3::UnitY(),
       cv::Scalar(90, 110, 140),
       false,
       false});
  for (int i = 0; i < options.clutter; ++i) {
    const double z = 1.3 + 1.0 * unit(rng);
    addPatch((unit(rng) - 0.5) * 1.6 * z, (unit(rng) - 0.5) * 1.2 * z, z, 0.03 + 0.12 * unit(rng),
             0.03 + 0.12 * unit(rng),
             cv::Scalar(40 + 180 * unit(rng), 40 + 180 * unit(rng), 40 + 180 * unit(rng)));
  }
  for (int i = 0; i < options.red_distractors; ++i) {
    const double z = 1.2 + 0.8 * unit(rng);
    addPatch((unit(rng) - 0.5) * 1.2 * z, (unit(rng) - 0.5) * 0.9 * z, z, 0.01 + 0.03 * unit(rng),
             0.01 + 0.03 * unit(rng), kRed);
  }
  for (int i = 0; i < options.yellow_distractors; ++i) {
    const double z = 1.2 + 0.8 * unit(rng);
    const double cx = (unit(rng) - 0.5) * 1.2 * z, cy = (unit(rng) - 0.5) * 0.9 * z;
    addPatch(cx, cy, z, 0.06, 0.04, kYellow);
    if (i == 0) {
      // The hard one: red squares on yellow, like markers on a band, but flat.
      for (int k = 0; k < 4; ++k)
        addPatch(cx - 0.036 + 0.024 * k, cy - 0.012 + 0.024 * (k % 2), z - 0.01, 0.006, 0.006, kRed);
      addPatch(cx, cy + 0.02, z - 0.01, 0.006, 0.006, kGreen);
    }
  }

  std::vector<const Polygon*> background;
  for (const Polygon& polygon : background_polygons_) background.push_back(&polygon);
  for (int image = 0; image < 2; ++image) {
    const vision::Camera& camera = image == 0 ? rig_.left : rig_.right;
    background_[image] = cv::Mat(camera.height, camera.width, CV_8UC3, cv::Scalar(0, 0, 0));
    drawPolygons(background_[image], background, image == 1, std::nullopt);
    if (!options_.page_image.empty()) {
      const Transform3 T_camera_page =
          (image == 0 ? Transform3::Identity() : rig_.T_right_left) * options_.T_left_page;
      const double w = options_.page_width_m, h = options_.page_height_m;
      drawPrint(background_[image], image == 1, options_.page_image,
                {T_camera_page * Vector3(0, h, 0), T_camera_page * Vector3(w, h, 0),
                 T_camera_page * Vector3(w, 0, 0), T_camera_page * Vector3(0, 0, 0)},
                T_camera_page.linear().col(2), cv::INTER_LINEAR);
    }
    const Transform3 T_camera_left = image == 0 ? Transform3::Identity() : rig_.T_right_left;
    for (const Polygon& polygon : background_polygons_) {
      Vector3 centre = Vector3::Zero();
      for (const Vector3& p : polygon.points) centre += T_camera_left * p;
      background_depth_m_[image].push_back(centre.z() / static_cast<double>(polygon.points.size()));
    }
  }
  const cv::Vec3d gains = cameraGains(options_);
  for (int c = 0; c < 3; ++c) {
    for (int v = 0; v < 256; ++v)
      gain_table_[c][v] = static_cast<std::uint8_t>(std::clamp(std::lround(gains[c] * v), 0L, 255L));
  }
  if (options_.noise_sd > 0.0) {
    const int rows = 2 * std::max(rig_.left.height, rig_.right.height);
    const int cols = 2 * std::max(rig_.left.width, rig_.right.width);
    cv::Mat noise(rows, cols, CV_32FC3);
    cv::RNG(options.seed * 104729 + 3)
        .fill(noise, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(options_.noise_sd));
    noise.convertTo(noise_bank_, CV_8SC3);  // saturates at +-127, far beyond any noise we use
  }
}

cv::Vec3d blackBodyBgr(double kelvin) {
  // The usual piecewise fit to the black-body locus in sRGB, in hundreds of kelvin.
  const double t = std::clamp(kelvin, 1000.0, 40000.0) / 100.0;
  const double red = t <= 66.0 ? 255.0 : 329.698727446 * std::pow(t - 60.0, -0.1332047592);
  const double green = t <= 66.0 ? 99.4708025861 * std::log(t) - 161.1195681661
                                 : 288.1221695283 * std::pow(t - 60.0, -0.0755148492);
  const double blue = t >= 66.0   ? 255.0
                      : t <= 19.0 ? 0.0
                                  : 138.5177312231 * std::log(t - 10.0) - 305.0447927307;
  cv::Vec3d bgr(std::clamp(blue, 0.0, 255.0), std::clamp(green, 0.0, 255.0), std::clamp(red, 0.0, 255.0));
  return bgr / std::max({bgr[0], bgr[1], bgr[2]});
}

void StereoRenderer::setLight(double light_k, double exposure_stops) {
  options_.light_k = light_k;
  options_.exposure_stops = exposure_stops;
}

cv::Vec3d cameraGains(const SceneOptions& options) {
  // The white balance makes white under its own light as the scene is drawn (gains of 1).
  const cv::Vec3d light = blackBodyBgr(options.light_k), balanced_for = blackBodyBgr(options.white_balance_k);
  const double exposure = std::exp2(options.exposure_stops);
  return {exposure * light[0] / balanced_for[0], exposure * light[1] / balanced_for[1],
          exposure * light[2] / balanced_for[2]};
}

Transform3 platePose(const vision::BandSpec& spec) {
  // On the back of the hand, 32 mm beyond the band's end, facing where the green marker does
  // (band +y), just above the hand's surface.
  const double x = spec.ring_spacing_m / 2.0 + spec.band_width_m / 2.0 + 0.032;
  Matrix3 R;
  R << Vector3::UnitX(), Vector3::UnitZ(), Vector3::UnitY();  // plate x = band x, plate z = band y
  R.col(1) = R.col(2).cross(R.col(0));
  return makeTransform(Quaternion(R), Vector3(x, 0.85 * spec.radius_m + 0.002, 0.0));
}

void StereoRenderer::drawPlate(cv::Mat& image, bool right, const Transform3& T_left_band) const {
  const Transform3 T_camera_plate =
      (right ? rig_.T_right_left : Transform3::Identity()) * T_left_band * platePose(spec_);
  const double half = options_.plate_size_m / 2.0;
  // The image's rows run down, the plate's y up: its top-left corner is the plate's (-1, 1).
  std::vector<Vector3> corners;
  for (const auto& [u, v] : {std::pair{-1.0, 1.0}, {1.0, 1.0}, {1.0, -1.0}, {-1.0, -1.0}})
    corners.push_back(T_camera_plate * Vector3(u * half, v * half, 0.0));
  drawPrint(image, right, options_.plate_image, corners, T_camera_plate.linear().col(2), cv::INTER_NEAREST);
}

void StereoRenderer::drawPrint(cv::Mat& image, bool right, const cv::Mat& print,
                               const std::vector<Vector3>& corners_camera, const Vector3& normal_camera,
                               int interpolation) const {
  const vision::Camera& camera = right ? rig_.right : rig_.left;
  if (normal_camera.dot(-corners_camera.front()) <= 0.0) return;  // facing away
  std::vector<cv::Point2f> target;
  for (const Vector3& corner : corners_camera) {
    const auto uv = camera.project(corner);
    if (!uv) return;
    target.emplace_back(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  }
  const auto w = static_cast<float>(print.cols), h = static_cast<float>(print.rows);
  const std::vector<cv::Point2f> source{{0, 0}, {w, 0}, {w, h}, {0, h}};
  const cv::Mat H = cv::getPerspectiveTransform(source, target);
  cv::Mat grey, bgr, mask;
  cv::warpPerspective(print, grey, H, image.size(), interpolation, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::warpPerspective(cv::Mat(print.size(), CV_8U, cv::Scalar(255)), mask, H, image.size(),
                      cv::INTER_NEAREST);
  // Lit like the rest of the scene: a matte print under the same light.
  const Matrix3 R_camera_left = right ? Matrix3(rig_.T_right_left.linear()) : Matrix3::Identity();
  const Vector3 light = (R_camera_left * options_.light_left).normalized();
  const double shade = options_.ambient + (1.0 - options_.ambient) * std::max(0.0, -normal_camera.dot(light));
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  bgr.convertTo(bgr, CV_8UC3, std::min(1.0, shade) * 0.9, 10.0);
  bgr.copyTo(image, mask);
}

bool StereoRenderer::bandVisible(const Transform3& T_left_band) const {
  std::vector<const Polygon*> band;
  for (const Polygon& polygon : band_polygons_) band.push_back(&polygon);
  const std::vector<vision::BandMarker> markers = spec_.markers();
  std::vector<int> seen_in(markers.size(), 0);
  for (int image = 0; image < 2; ++image) {
    const vision::Camera& camera = image == 0 ? rig_.left : rig_.right;
    const Transform3 T_camera_band = image == 0 ? T_left_band : rig_.T_right_left * T_left_band;
    const cv::Rect region = bandRegion(image == 1, {T_left_band});
    cv::Mat ids(region.size(), CV_8U, cv::Scalar(0));
    if (!region.empty()) drawPolygons(ids, band, image == 1, T_left_band, true, region.tl());
    std::vector<int> pixels(markers.size() + 1, 0);
    for (int y = 0; y < ids.rows; ++y) {
      const std::uint8_t* row = ids.ptr<std::uint8_t>(y);
      for (int x = 0; x < ids.cols; ++x) ++pixels[row[x]];
    }
    for (std::size_t m = 0; m < markers.size(); ++m) {
      // The marker's whole projected area, from its corners on the tangent plane.
      const double area = vision::projectedMarkerArea(camera, T_camera_band, spec_, markers[m]);
      if (area > 4.0 && pixels[m + 1] >= 0.5 * area) ++seen_in[m];
    }
  }
  return std::count(seen_in.begin(), seen_in.end(), 2) >= 5;
}

cv::Rect StereoRenderer::bandRegion(bool right, const std::vector<Transform3>& T_left_band) const {
  const vision::Camera& camera = right ? rig_.right : rig_.left;
  const cv::Rect whole(0, 0, camera.width, camera.height);
  const Transform3 T_camera_left = right ? rig_.T_right_left : Transform3::Identity();
  double u_min = 1e9, v_min = 1e9, u_max = -1e9, v_max = -1e9;
  for (const Transform3& T : T_left_band) {
    const Transform3 T_camera_band = T_camera_left * T;
    for (const Polygon& polygon : band_polygons_) {
      for (const Vector3& p : polygon.points) {
        const auto uv = camera.project(T_camera_band * p);
        if (!uv || std::abs(uv->x()) > 1e5 || std::abs(uv->y()) > 1e5) return whole;
        u_min = std::min(u_min, uv->x());
        u_max = std::max(u_max, uv->x());
        v_min = std::min(v_min, uv->y());
        v_max = std::max(v_max, uv->y());
      }
    }
  }
  if (u_min > u_max) return {};
  constexpr int kMargin = 3;  // anti-aliased edges reach a pixel beyond the polygon
  const cv::Point top_left(static_cast<int>(std::floor(u_min)) - kMargin,
                           static_cast<int>(std::floor(v_min)) - kMargin);
  const cv::Point bottom_right(static_cast<int>(std::ceil(u_max)) + kMargin,
                               static_cast<int>(std::ceil(v_max)) + kMargin);
  return cv::Rect(top_left, bottom_right) & whole;
}

void StereoRenderer::drawPolygons(cv::Mat& image, const std::vector<const Polygon*>& polygons, bool right,
                                  const std::optional<Transform3>& T_left_band, bool ids,
                                  cv::Point origin) const {
  const vision::Camera& camera = right ? rig_.right : rig_.left;
  const Transform3 T_camera_left = right ? rig_.T_right_left : Transform3::Identity();
  const Vector3 light = (T_camera_left.linear() * options_.light_left).normalized();
  struct Projected {
    double depth;
    std::vector<cv::Point> points;
    cv::Scalar colour;
  };
  std::vector<Projected> projected;
  projected.reserve(polygons.size());
  constexpr int kShift = 4;  // sub-pixel precision of fillConvexPoly
  for (const Polygon* polygon : polygons) {
    const Transform3 T_camera_polygon =
        polygon->in_band_frame ? T_camera_left * (*T_left_band) : T_camera_left;
    const Vector3 n = T_camera_polygon.linear() * polygon->normal;
    Vector3 centre = Vector3::Zero();
    for (const Vector3& p : polygon->points) centre += T_camera_polygon * p;
    centre /= static_cast<double>(polygon->points.size());
    if (polygon->cull_back && n.dot(-centre) <= 0.0) continue;
    Projected out{centre.z() + polygon->depth_bias_m, {}, polygon->colour};
    bool ok = true;
    for (const Vector3& p : polygon->points) {
      const auto uv = camera.project(T_camera_polygon * p);
      if (!uv || std::abs(uv->x()) > 1e5 || std::abs(uv->y()) > 1e5) {
        ok = false;
        break;
      }
      out.points.emplace_back(static_cast<int>(std::lround((uv->x() - origin.x) * (1 << kShift))),
                              static_cast<int>(std::lround((uv->y() - origin.y) * (1 << kShift))));
    }
    if (!ok) continue;
    const double shade =
        options_.ambient + (1.0 - options_.ambient) * std::max(0.0, -n.normalized().dot(light));
    out.colour = ids ? cv::Scalar(polygon->marker + 1) : polygon->colour * std::min(1.0, shade);
    projected.push_back(std::move(out));
  }
  std::sort(projected.begin(), projected.end(),
            [](const Projected& a, const Projected& b) { return a.depth > b.depth; });
  for (const Projected& p : projected)
    cv::fillConvexPoly(image, p.points, p.colour, ids ? cv::LINE_8 : cv::LINE_AA, kShift);
}

double StereoRenderer::blurLength(const Transform3& T_left_band_start,
                                  const Transform3& T_left_band_end) const {
  double longest = 0.0;
  for (int image = 0; image < 2; ++image) {
    const vision::Camera& camera = image == 0 ? rig_.left : rig_.right;
    const Transform3 T_camera_left = image == 0 ? Transform3::Identity() : rig_.T_right_left;
    const Transform3 T_camera_start = T_camera_left * T_left_band_start,
                     T_camera_end = T_camera_left * T_left_band_end;
    for (const Polygon& polygon : band_polygons_) {
      for (const Vector3& p : polygon.points) {
        const auto start = camera.project(T_camera_start * p), end = camera.project(T_camera_end * p);
        if (!start || !end) return std::numeric_limits<double>::infinity();
        longest = std::max(longest, (*end - *start).norm());
      }
    }
  }
  return longest;
}

void StereoRenderer::addNoise(const cv::Mat& from, cv::Mat& to, cv::Point noise_origin) const {
  const auto& [blue, green, red] = gain_table_;
  for (int y = 0; y < from.rows; ++y) {
    const std::uint8_t* __restrict in = from.ptr<std::uint8_t>(y);
    std::uint8_t* __restrict pixel = to.ptr<std::uint8_t>(y);
    if (noise_bank_.empty()) {
      for (int x = 0; x < 3 * from.cols; x += 3) {
        pixel[x] = blue[in[x]];
        pixel[x + 1] = green[in[x + 1]];
        pixel[x + 2] = red[in[x + 2]];
      }
      continue;
    }
    const std::int8_t* __restrict add = noise_bank_.ptr<std::int8_t>(noise_origin.y + y) + 3 * noise_origin.x;
    for (int x = 0; x < 3 * from.cols; x += 3) {
      pixel[x] = static_cast<std::uint8_t>(std::clamp(blue[in[x]] + add[x], 0, 255));
      pixel[x + 1] = static_cast<std::uint8_t>(std::clamp(green[in[x + 1]] + add[x + 1], 0, 255));
      pixel[x + 2] = static_cast<std::uint8_t>(std::clamp(red[in[x + 2]] + add[x + 2], 0, 255));
    }
  }
}

vision::StereoFrame StereoRenderer::render(Timestamp time, long long index,
                                           const std::optional<Transform3>& T_left_band,
                                           const std::optional<Transform3>& T_left_band_previous) {
  vision::StereoFrame frame;
  frame.time = time;
  frame.index = index;
  frame.T_left_band_true = T_left_band;
  frame.band_visible_true = T_left_band && bandVisible(*T_left_band);
  // The band's poses over the exposure: sub-frames centred on this frame's pose, so that the
  // frame's time and its true pose are those of mid-exposure, as a tracker sees the blurred band.
  std::vector<Transform3> poses;
  if (T_left_band) {
    const int samples = T_left_band_previous ? std::max(1, options_.motion_blur_samples) : 1;
    for (int s = 0; s < samples; ++s) {
      const double u =
          samples == 1 ? 1.0
                       : 1.0 + options_.exposure_fraction * (static_cast<double>(s) / (samples - 1) - 0.5);
      poses.push_back(samples == 1 ? *T_left_band : interpolate(*T_left_band_previous, *T_left_band, u));
    }
    // A band that moves less than half a pixel during the exposure is drawn once: sub-frames
    // would not change it by more than the anti-aliasing does, and they cost a full draw each.
    if (poses.size() > 1 && blurLength(poses.front(), poses.back()) < 0.5) poses = {*T_left_band};
  }

  cv::RNG noise(static_cast<std::uint64_t>(options_.seed * 1000003 + static_cast<std::uint64_t>(index)));
  for (int image = 0; image < 2; ++image) {
    const bool right = image == 1;
    const cv::Mat& background = background_[image];
    cv::Mat& out = right ? frame.right : frame.left;
    const cv::Point noise_origin = noise_bank_.empty()
                                       ? cv::Point()
                                       : cv::Point(noise.uniform(0, noise_bank_.cols - background.cols + 1),
                                                   noise.uniform(0, noise_bank_.rows - background.rows + 1));
    out.create(background.size(), CV_8UC3);
    addNoise(background, out, noise_origin);
    if (poses.empty()) continue;

    // Outside the band's region every sub-frame is the background. Inside it, each sub-frame
    // starts from the background and draws, back to front, the band and every background
    // polygon that could be in front of any of it; that is the painter's algorithm over the
    // whole scene, as the background was drawn in the same order.
    const cv::Rect region =
        options_.plate_image.empty() ? bandRegion(right, poses) : cv::Rect(0, 0, out.cols, out.rows);
    if (region.empty()) continue;
    const Transform3 T_camera_left = right ? rig_.T_right_left : Transform3::Identity();
    double farthest_band_m = 0.0;
    for (const Transform3& pose : poses) {
      farthest_band_m = std::max(farthest_band_m, (T_camera_left * pose).translation().z() + kBandReach_m);
    }
    std::vector<const Polygon*> polygons;
    for (std::size_t i = 0; i < background_polygons_.size(); ++i) {
      if (background_depth_m_[image][i] < farthest_band_m) polygons.push_back(&background_polygons_[i]);
    }
    for (const Polygon& polygon : band_polygons_) polygons.push_back(&polygon);

    cv::Mat accumulated(region.size(), CV_16UC3, cv::Scalar::all(0));
    cv::Mat canvas;
    for (const Transform3& pose : poses) {
      background(region).copyTo(canvas);
      drawPolygons(canvas, polygons, right, pose, false, region.tl());
      if (!options_.plate_image.empty()) drawPlate(canvas, right, pose);
      const int values = 3 * canvas.cols;
      for (int y = 0; y < canvas.rows; ++y) {
        const std::uint8_t* __restrict from = canvas.ptr<std::uint8_t>(y);
        std::uint16_t* __restrict sum = accumulated.ptr<std::uint16_t>(y);
        for (int x = 0; x < values; ++x) sum[x] = static_cast<std::uint16_t>(sum[x] + from[x]);
      }
    }
    accumulated.convertTo(canvas, CV_8U, 1.0 / static_cast<double>(poses.size()));
    cv::Mat out_region = out(region);
    addNoise(canvas, out_region, noise_origin + region.tl());
  }
  return frame;
}

std::vector<Transform3> explorationTrajectory(int frames, double rate_hz, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // A few incommensurate sinusoids per axis: smooth, hand-like, never repeating exactly.
  double phase[6][3], frequency[6][3];
  for (auto& axis : phase) {
    for (double& p : axis) p = 2.0 * std::numbers::pi * unit(rng);
  }
  for (auto& axis : frequency) {
    for (int k = 0; k < 3; ++k) axis[k] = (0.03 + 0.1 * unit(rng)) * (k + 1);
  }
  std::vector<Transform3> poses;
  for (int i = 0; i < frames; ++i) {
    const double t = i / rate_hz;
    double v[6];
    for (int a = 0; a < 6; ++a) {
      v[a] = 0.0;
      for (int k = 0; k < 3; ++k)
        v[a] += std::sin(2.0 * std::numbers::pi * frequency[a][k] * t + phase[a][k]) / (k + 1);
      v[a] /= 1.83;  // about -1..1
    }
    // Centre 0.75 m in front; sweep +-0.15 m across, +-0.08 m up and down, +-0.2 m in depth.
    const Vector3 p(0.15 * v[0], 0.08 * v[1], 0.75 + 0.2 * v[2]);
    // The band axis across the view (the forearm comes from the side), the green marker
    // facing the cameras at rest; the wrist turns: roll about the band axis +-70 deg, yaw
    // +-25 deg and tilt in the image plane +-20 deg.
    const Matrix3 R = (Eigen::AngleAxisd(degToRad(25.0) * v[4], Vector3::UnitY()) *
                       Eigen::AngleAxisd(degToRad(20.0) * v[5], Vector3::UnitZ()) *
                       Eigen::AngleAxisd(degToRad(-90.0) + degToRad(70.0) * v[3], Vector3::UnitX()))
                          .toRotationMatrix();
    poses.push_back(makeTransform(Quaternion(R), p));
  }
  return poses;
}

}  // namespace hx::sim
