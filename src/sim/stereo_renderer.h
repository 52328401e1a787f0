// SPDX-License-Identifier: MIT
/// @file The synthetic stereo renderer: the wristband at a known pose in both cameras of a
/// calibrated rig, with lighting, sensor noise, motion blur, background clutter (red and
/// yellow distractors among it), and the hand and forearm that occlude the band. Seeded;
/// every frame carries its true pose.
///
/// It rasterises polygons back to front (cv::fillConvexPoly, anti-aliased, sub-pixel) after
/// projecting them with the rig's own camera model, distortion included.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "core/transform.h"
#include "vision/band_spec.h"
#include "vision/stereo_frame.h"
#include "vision/stereo_rig.h"

namespace hx::sim {

struct SceneOptions {
  std::uint64_t seed = 1;
  double ambient = 0.45;                          ///< share of light that is not directional
  Vector3 light_left = Vector3(0.3, -0.6, -1.0);  ///< direction the light travels, left camera frame
  double noise_sd = 2.5;                          ///< sensor noise per channel, 8-bit units
  /// The room's light, as a colour temperature, and the one the cameras' white balance is set
  /// for: a tungsten room (2700 K) seen by cameras balanced for daylight (6500 K) is orange.
  double light_k = 6500.0;
  double white_balance_k = 6500.0;
  double exposure_stops = 0.0;     ///< brighter (+) or darker (-) than the scene is drawn, in stops
  int motion_blur_samples = 3;     ///< sub-frames averaged over the exposure (1: none)
  double exposure_fraction = 0.5;  ///< of the frame interval
  int clutter = 24;                ///< background boxes of random colours
  int red_distractors = 3;         ///< red patches in the background
  int yellow_distractors = 3;      ///< yellow patches, one with red squares on it
  bool hand_and_arm = true;        ///< draw the hand and forearm through the band
  /// A flat plate on the back of the hand beside the band carrying this image (a fiducial
  /// such as an AprilTag, grey levels, square), for measuring a peer in the same scene.
  cv::Mat plate_image;
  double plate_size_m = 0.050;
  /// A printed page lying in the scene (the calibration sheet): its image (grey, row 0 at
  /// the page's +y edge), its size, and where it lies, T_left_page (z its normal, origin at
  /// its lower left corner). Drawn into the static background, lit as the rest.
  cv::Mat page_image;
  double page_width_m = 0.0, page_height_m = 0.0;
  Transform3 T_left_page = Transform3::Identity();
};

/// The colour of a black body at `kelvin` (1000 to 40000 K) in the renderer's BGR values,
/// relative to its largest channel (the usual fit to the black-body locus in sRGB): what a
/// white surface reflects under such a light.
cv::Vec3d blackBodyBgr(double kelvin);

/// The gain per channel (BGR) a camera applies to the scene under `options`' light, white
/// balance and exposure: 1 for each under daylight in a camera balanced for it.
cv::Vec3d cameraGains(const SceneOptions& options);

/// Where the plate sits: T_band_plate, the plate frame's origin at its centre, z its normal.
Transform3 platePose(const vision::BandSpec& spec);

class StereoRenderer {
 public:
  StereoRenderer(const vision::BandSpec& spec, const vision::StereoRig& rig,
                 const SceneOptions& options = {});

  /// Renders the band at `T_left_band` (nothing when the band is out of the scene). With a
  /// previous pose, the band moves between it and this one during the exposure.
  vision::StereoFrame render(Timestamp time, long long index, const std::optional<Transform3>& T_left_band,
                             const std::optional<Transform3>& T_left_band_previous = std::nullopt);

  /// The room's light from the next frame on (the sun going down, a lamp switched on): its
  /// colour temperature and the exposure, as in SceneOptions; the cameras' balance stays.
  void setLight(double light_k, double exposure_stops);

  /// True when at least five markers are seen in both images, each with at least half its
  /// area unoccluded (by the hand, the arm or the band itself): visible enough to track.
  bool bandVisible(const Transform3& T_left_band) const;

 private:
  struct Polygon {
    std::vector<Vector3> points;  // in the frame given by `band` (band frame) or the left camera
    Vector3 normal;
    cv::Scalar colour;
    bool in_band_frame = false;
    bool cull_back = true;
    double depth_bias_m = 0.0;  // markers lie on the band: drawn after the strip beneath them
    int marker = -1;            // index into spec.markers() for marker polygons
  };
  /// Draws back to front; with `ids`, into a 1-channel image of marker index + 1 (0 elsewhere).
  /// `image` is the part of the camera image whose top-left pixel is `origin`.
  void drawPolygons(cv::Mat& image, const std::vector<const Polygon*>& polygons, bool right,
                    const std::optional<Transform3>& T_left_band, bool ids = false,
                    cv::Point origin = {}) const;
  /// The pixels the band, the hand and the arm can cover at these poses, a little enlarged;
  /// the whole image when any of it is behind the camera.
  cv::Rect bandRegion(bool right, const std::vector<Transform3>& T_left_band) const;
  /// How far, in pixels, any point of the band moves in either image between the two poses.
  double blurLength(const Transform3& T_left_band_start, const Transform3& T_left_band_end) const;
  /// to = from under the camera's gains (light, white balance, exposure; saturating) + sensor
  /// noise, the noise taken from the bank at `noise_origin`.
  void addNoise(const cv::Mat& from, cv::Mat& to, cv::Point noise_origin) const;
  void drawPlate(cv::Mat& image, bool right, const Transform3& T_left_band) const;
  /// A flat print (grey, square pixels) with its corners at `corners_camera` (top left, top
  /// right, bottom right, bottom left of the image), drawn over `image`, lit by the scene's light;
  /// `interpolation` is OpenCV's (cv::INTER_NEAREST, cv::INTER_LINEAR).
  void drawPrint(cv::Mat& image, bool right, const cv::Mat& print, const std::vector<Vector3>& corners_camera,
                 const Vector3& normal_camera, int interpolation) const;

  vision::BandSpec spec_;
  vision::StereoRig rig_;
  SceneOptions options_;
  std::vector<Polygon> band_polygons_;        // band, markers, hand and arm, in the band frame
  std::vector<Polygon> background_polygons_;  // static clutter, in the left camera frame
  // The static background is drawn once per camera; a frame redraws only the band's region.
  cv::Mat background_[2];
  std::vector<double> background_depth_m_[2];  // of each background polygon's centre, per camera
  // Sensor noise, drawn once and taken at a random offset for every image: Gaussian noise
  // costs more to draw than everything else in a frame.
  cv::Mat noise_bank_;
  // The camera's gains as a table per channel: value in, value out (saturated).
  std::array<std::array<std::uint8_t, 256>, 3> gain_table_{};
};

/// A seeded trajectory of the band like a hand exploring an object 0.5 to 1.0 m from the
/// cameras: smooth sweeps with a turning wrist, sampled at `rate_hz`.
std::vector<Transform3> explorationTrajectory(int frames, double rate_hz, std::uint64_t seed);

}  // namespace hx::sim
