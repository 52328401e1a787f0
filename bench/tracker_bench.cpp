// SPDX-License-Identifier: MIT
// hx-bench-tracker: the wristband trackers (paper, best) beside the peer a user would pick
// instead, an AprilTag 3 tag36h11 on the band, on the same seeded rendered sequence. Prints
// one JSON object. Tracking is timed single-threaded, RUNS times over the whole sequence
// (a fresh tracker each time); the time is the median of the runs, with their spread, since
// one run on a shared machine says little. Rendering is not timed.
//   hx-bench-tracker [--frames N] [--seed S] [--runs RUNS]
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "core/data_paths.h"
#include "core/units.h"
#include "sim/stereo_renderer.h"
#include "vision/band_tracker.h"

namespace {

using hx::Transform3;
using hx::Vector3;

struct Score {
  std::vector<double> run_seconds;  // one per run; the accuracy is of the first run
  double position_sum = 0.0, rotation_sum = 0.0;
  int measured = 0, lost_frames = 0, poses_while_hidden = 0;

  void add(const std::optional<Transform3>& estimate, const hx::vision::StereoFrame& frame, bool first) {
    const bool visible = frame.band_visible_true.value_or(false);
    if (!estimate) {
      if (visible && !first) ++lost_frames;
      return;
    }
    if (!visible) {
      ++poses_while_hidden;
      return;
    }
    position_sum += (estimate->translation() - frame.T_left_band_true->translation()).squaredNorm();
    rotation_sum += std::pow(hx::rotationDistance(*estimate, *frame.T_left_band_true), 2);
    ++measured;
  }
  nlohmann::ordered_json json(int frames) const {
    std::vector<double> ms;
    for (double seconds : run_seconds) ms.push_back(1e3 * seconds / frames);
    std::sort(ms.begin(), ms.end());
    nlohmann::ordered_json out;
    out["ms_per_stereo_frame"] = ms[ms.size() / 2];
    out["ms_per_stereo_frame_min_max"] = {ms.front(), ms.back()};
    out["runs"] = ms.size();
    out["position_rms_mm"] = measured > 0 ? hx::mToMm(std::sqrt(position_sum / measured)) : -1.0;
    out["rotation_rms_deg"] = measured > 0 ? hx::radToDeg(std::sqrt(rotation_sum / measured)) : -1.0;
    out["lost_frames"] = lost_frames;
    out["frames_with_pose"] = measured;
    out["poses_while_band_hidden"] = poses_while_hidden;
    return out;
  }
};

// The tag pose from its four corners seen in both images: triangulate, then fit rigidly.
std::optional<Transform3> tagPose(const hx::vision::StereoRig& rig, apriltag_detector_t* detector,
                                  const cv::Mat& left, const cv::Mat& right, double tag_size_m) {
  double corners[2][4][2];
  for (int side = 0; side < 2; ++side) {
    cv::Mat grey;
    cv::cvtColor(side == 0 ? left : right, grey, cv::COLOR_BGR2GRAY);
    image_u8_t image{grey.cols, grey.rows, static_cast<int32_t>(grey.step), grey.data};
    zarray_t* detections = apriltag_detector_detect(detector, &image);
    bool found = false;
    for (int i = 0; i < zarray_size(detections); ++i) {
      apriltag_detection_t* detection = nullptr;
      zarray_get(detections, i, &detection);
      if (detection->id == 0 && !found) {
        std::memcpy(corners[side], detection->p, sizeof corners[side]);
        found = true;
      }
    }
    apriltag_detections_destroy(detections);
    if (!found) return std::nullopt;
  }
  // apriltag's corners p[0..3] are (-1,1), (1,1), (1,-1), (-1,-1) in its tag frame (x right,
  // y down the tag image, z into the tag); in the plate's frame (y up, z out) that is:
  const double half = tag_size_m / 2.0;
  const Vector3 model[4] = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  Vector3 observed[4];
  for (int c = 0; c < 4; ++c) {
    const auto p =
        rig.triangulate({corners[0][c][0], corners[0][c][1]}, {corners[1][c][0], corners[1][c][1]});
    if (!p) return std::nullopt;
    observed[c] = *p;
  }
  Vector3 model_mean = Vector3::Zero(), observed_mean = Vector3::Zero();
  for (int c = 0; c < 4; ++c) {
    model_mean += model[c] / 4.0;
    observed_mean += observed[c] / 4.0;
  }
  hx::Matrix3 covariance = hx::Matrix3::Zero();
  for (int c = 0; c < 4; ++c)
    covariance += (observed[c] - observed_mean) * (model[c] - model_mean).transpose();
  const Eigen::JacobiSVD<hx::Matrix3> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  hx::Matrix3 D = hx::Matrix3::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const hx::Matrix3 R = svd.matrixU() * D * svd.matrixV().transpose();
  return hx::makeTransform(hx::Quaternion(R), observed_mean - R * model_mean);
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300, runs = 5;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--frames") frames = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--runs") runs = std::max(1, std::atoi(argv[i + 1]));
    if (std::string(argv[i]) == "--seed") seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  cv::setNumThreads(1);  // one core, as the target says: OpenCV would otherwise spread its loops
  const hx::vision::BandSpec band = hx::vision::readBandSpec(hx::modelFile("wristband/band.yaml"));
  hx::vision::StereoRig rig = hx::vision::makeParallelRig(0.12, 700.0);
  rig.left.distortion << -0.05, 0.01, 0.0005, -0.0003, 0.0;
  rig.right.distortion << -0.04, 0.008, -0.0002, 0.0004, 0.0;

  // The tag: tag36h11 id 0 with its white border on a 50 mm plate; the black square is 8 of
  // the 10 cells, 40 mm, about the size of the band's marker area (44 mm wide).
  apriltag_family_t* family = tag36h11_create();
  image_u8_t* tag_image = apriltag_to_image(family, 0);
  cv::Mat tag_cells(tag_image->height, tag_image->width, CV_8U, tag_image->buf,
                    static_cast<std::size_t>(tag_image->stride));
  hx::sim::SceneOptions scene;
  scene.seed = seed;
  scene.plate_size_m = 0.050;
  cv::resize(tag_cells, scene.plate_image, cv::Size(200, 200), 0, 0, cv::INTER_NEAREST);
  const double tag_size_m = scene.plate_size_m * family->width_at_border / family->total_width;
  const Transform3 T_band_tag = hx::sim::platePose(band);

  hx::sim::StereoRenderer renderer(band, rig, scene);
  const auto poses = hx::sim::explorationTrajectory(frames, 30.0, seed);
  std::vector<hx::vision::StereoFrame> sequence;
  sequence.reserve(static_cast<std::size_t>(frames));
  for (int i = 0; i < frames; ++i) {
    sequence.push_back(renderer.render(
        hx::Timestamp::fromSeconds(i / 30.0), i, poses[static_cast<std::size_t>(i)],
        i > 0 ? std::optional<Transform3>(poses[static_cast<std::size_t>(i - 1)]) : std::nullopt));
  }

  nlohmann::ordered_json result;
  result["frames"] = frames;
  result["image_size"] = {rig.left.width, rig.left.height};
  result["seed"] = seed;
  result["distance_m"] = {0.5, 1.0};
  result["runs"] = runs;
  for (const auto method : {hx::Method::kPaper, hx::Method::kBest}) {
    hx::vision::TrackerOptions options;
    options.method = method;
    Score score;
    for (int run = 0; run < runs; ++run) {
      hx::vision::BandTracker tracker(band, rig, options);
      double seconds = 0.0;
      for (const auto& frame : sequence) {
        const auto start = std::chrono::steady_clock::now();
        const hx::vision::TrackResult tracked = tracker.track(frame);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (run == 0) score.add(tracked.T_left_band, frame, frame.index == 0);
      }
      score.run_seconds.push_back(seconds);
    }
    result[hx::methodName(method)] = score.json(frames);
  }

  apriltag_detector_t* detector = apriltag_detector_create();
  apriltag_detector_add_family(detector, family);
  detector->nthreads = 1;
  Score score;
  for (int run = 0; run < runs; ++run) {
    double seconds = 0.0;
    for (const auto& frame : sequence) {
      const auto start = std::chrono::steady_clock::now();
      const auto T_left_tag = tagPose(rig, detector, frame.left, frame.right, tag_size_m);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (run == 0)
        score.add(T_left_tag ? std::optional<Transform3>(*T_left_tag * T_band_tag.inverse()) : std::nullopt,
                  frame, frame.index == 0);
    }
    score.run_seconds.push_back(seconds);
  }
  nlohmann::ordered_json apriltag = score.json(frames);
  apriltag["settings"] = {{"family", "tag36h11"},
                          {"tag_size_mm", hx::mToMm(tag_size_m)},
                          {"nthreads", detector->nthreads},
                          {"quad_decimate", detector->quad_decimate},
                          {"quad_sigma", detector->quad_sigma},
                          {"refine_edges", detector->refine_edges},
                          {"decode_sharpening", detector->decode_sharpening},
                          {"pose", "four corners triangulated in both views, rigid fit"}};
  result["apriltag"] = apriltag;
  apriltag_detector_destroy(detector);
  image_u8_destroy(tag_image);
  tag36h11_destroy(family);
  std::cout << result.dump(2) << "\n";
  return 0;
}
