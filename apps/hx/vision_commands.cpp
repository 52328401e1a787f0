// SPDX-License-Identifier: MIT
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>

#include "command_support.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/units.h"
#include "sim/stereo_renderer.h"
#include "vision/band_template.h"
#include "vision/band_tracker.h"
#include "vision/calibration_sheet.h"
#include "vision/colour_learning.h"
#include "vision/frame_source.h"
#include "vision/stereo_calibration.h"

namespace hx::cli {

namespace {

struct VisionOptions {
  std::string stereo;
  std::string band;
  std::string colours;       // hx track: learned colours in place of the spec's
  std::string sheet = "a4";  // hx sheet template
  std::string left, right;
  std::string out;
  std::string method = "best";
  int frames = 300;
  std::uint64_t seed = 1;
  std::string board = "9x6";
  double square_mm = 25.0;
};

std::filesystem::path bandFile(const std::string& option) {
  return option.empty() ? modelFile("wristband/band.yaml") : std::filesystem::path(option);
}

// One CSV row of a pose: frame,status,tx_mm,ty_mm,tz_mm,qw,qx,qy,qz (empty pose when lost).
std::string poseRow(long long frame, const char* status, const std::optional<Transform3>& T_left_band) {
  std::string row = std::to_string(frame) + "," + status;
  if (!T_left_band) return row + ",,,,,,,\n";
  const Vector3 t = T_left_band->translation() * 1e3;
  Quaternion q(T_left_band->linear());
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  for (double value : {t.x(), t.y(), t.z()}) row += "," + fixedText(value, 4);
  for (double value : {q.w(), q.x(), q.y(), q.z()}) row += "," + fixedText(value, 8);
  return row + "\n";
}

constexpr const char* kLeftImagesHelp =
    "Left images: a printf pattern (L_%04d.png), a glob in quotes ('left*.jpg') or a list file (.txt, one "
    "image per line); numbered by the digits in their names, from any first number, gaps allowed";

// A pair of another size than the calibration's cannot be tracked with it.
void checkFrameSize(const vision::StereoFrame& frame, const vision::StereoRig& rig,
                    const std::string& stereo) {
  if (frame.left.size() == cv::Size(rig.left.width, rig.left.height)) return;
  throw std::runtime_error("frame " + std::to_string(frame.index) + " is " + std::to_string(frame.left.cols) +
                           " x " + std::to_string(frame.left.rows) + ", but the calibration " + stereo +
                           " is for " + std::to_string(rig.left.width) + " x " +
                           std::to_string(rig.left.height));
}

constexpr const char* kPoseHeader = "frame,status,tx_mm,ty_mm,tz_mm,qw,qx,qy,qz\n";

int runTrack(const VisionOptions& options) {
  const vision::StereoRig rig = vision::readStereoCalibration(options.stereo);
  vision::BandSpec band = vision::readBandSpec(bandFile(options.band));
  if (!options.colours.empty()) band.colours = vision::readBandColours(options.colours, band);
  auto source = vision::openImageSequence(options.left, options.right);
  std::cerr << source->description() << "\n";
  vision::TrackerOptions tracker_options;
  tracker_options.method = methodFromName(options.method);
  vision::BandTracker tracker(band, rig, tracker_options);
  std::ofstream out(options.out, std::ios::trunc);
  if (!out) throw FileError({options.out, {}, {}}, "cannot create the pose file");
  out << kPoseHeader;
  long long counts[3] = {0, 0, 0};
  const long long total = *source->size();
  long long pairs_read = 0;
  ProgressLine progress;
  while (auto frame = source->next()) {
    checkFrameSize(*frame, rig, options.stereo);
    const vision::TrackResult result = tracker.track(*frame);
    ++counts[static_cast<int>(result.status)];
    out << poseRow(frame->index, vision::statusName(result.status), result.T_left_band);
    if (!out) throw FileError({options.out, {}, {}}, "cannot write the pose file (is the disk full?)");
    if (++pairs_read % 10 == 0 || source->finished()) {
      progress.show("tracking pair " + std::to_string(pairs_read) + " / " + std::to_string(total) +
                        " (image " + std::to_string(frame->index) + ")",
                    total > 0 ? static_cast<double>(pairs_read) / static_cast<double>(total) : -1.0);
    }
  }
  progress.finish();
  std::cout << "wrote " << options.out << ": " << counts[0] << " initialized, " << counts[1] << " tracking, "
            << counts[2] << " lost; " << source->counters().dropped << " pairs dropped\n";
  return 0;
}

// Pairs tried before giving up: a second of video, in which the band should come into view.
constexpr long long kLearningPairs = 30;

int runLearnColours(const VisionOptions& options) {
  const vision::StereoRig rig = vision::readStereoCalibration(options.stereo);
  const vision::BandSpec band = vision::readBandSpec(bandFile(options.band));
  // One image a side, or a sequence as hx track reads it.
  std::unique_ptr<vision::StereoSource> source;
  std::optional<vision::StereoFrame> single;
  const auto isImage = [](const std::string& name) {
    return std::filesystem::is_regular_file(name) && std::filesystem::path(name).extension() != ".txt";
  };
  if (isImage(options.left) && isImage(options.right)) {
    single.emplace();
    single->left = cv::imread(options.left, cv::IMREAD_COLOR);
    single->right = cv::imread(options.right, cv::IMREAD_COLOR);
    for (const auto& [image, name] :
         {std::pair{&single->left, &options.left}, {&single->right, &options.right}}) {
      if (image->empty()) throw FileError({*name, {}, {}}, "expected an image that OpenCV can read");
    }
  } else {
    source = vision::openImageSequence(options.left, options.right);
    std::cerr << source->description() << "\n";
  }
  vision::StreamLearning learning;
  if (single) {
    checkFrameSize(*single, rig, options.stereo);
    learning.learned = vision::learnBandColours(band, rig, *single);
    learning.index = 0;
    learning.tried = 1;
  } else {
    learning = vision::learnBandColours(band, rig, *source, kLearningPairs,
                                        [&](const vision::StereoFrame& frame, long long) {
                                          checkFrameSize(frame, rig, options.stereo);
                                          return true;
                                        });
  }
  const vision::LearnedColours& learned = learning.learned;
  const long long tried = learning.tried, index = learning.index;
  if (!learned.found) {
    throw std::runtime_error("no colours learned from " + std::to_string(tried) +
                             " pair(s): " + (learned.why_not.empty() ? "no images" : learned.why_not));
  }
  vision::writeBandColours(options.out, learned,
                           "pair " + std::to_string(index) + " of " + options.left + " and " + options.right);
  const auto hue = [](const vision::HsvRange& learned_range, const vision::HsvRange& spec_range) {
    const auto degrees = [](double hue_deg) { return std::to_string(std::lround(hue_deg) % 360); };
    return degrees(learned_range.hue_deg) + " deg (the spec's " + degrees(spec_range.hue_deg) + ")";
  };
  std::cout << "learned from pair " << index << " (" << learned.markers << " markers, " << learned.samples
            << " pixels): yellow " << hue(learned.colours.yellow, band.colours.yellow) << ", red "
            << hue(learned.colours.red, band.colours.red) << ", green "
            << hue(learned.colours.green, band.colours.green) << "\nwrote " << options.out
            << ": give it to hx track --colours\n";
  return 0;
}

int runStereoCalibrate(const VisionOptions& options) {
  vision::ChessboardOptions chessboard;
  int columns = 0, rows = 0;
  char x = 0;
  std::istringstream board(options.board);
  if (!(board >> columns >> x >> rows) || x != 'x' || columns < 2 || rows < 2) {
    throwInvalidArgument("--board", "expected inner corners as WxH, e.g. 9x6, got '" + options.board + "'");
  }
  chessboard.inner_corners = cv::Size(columns, rows);
  chessboard.square_m = mmToM(options.square_mm);
  auto source = vision::openImageSequence(options.left, options.right);
  std::cerr << source->description() << "\nlooking for a " << options.board << " chessboard in them\n";
  const vision::StereoCalibrationResult result = vision::calibrateStereoFromChessboards(*source, chessboard);
  vision::writeStereoCalibration(result.rig, options.out);
  std::cout << "calibrated from " << result.pairs_used << " pairs (" << result.pairs_skipped.size()
            << " without the board in both images)\n"
            << "  reprojection RMS: stereo " << result.rms_reprojection_px << " px, left "
            << result.left_rms_px << " px, right " << result.right_rms_px << " px\n"
            << "  baseline " << mToMm(result.rig.T_right_left.translation().norm()) << " mm; wrote "
            << options.out << "\n";
  return 0;
}

int runBandTemplate(const VisionOptions& options) {
  const vision::BandSpec band = vision::readBandSpec(bandFile(options.band));
  writeFileAtomically(options.out, vision::bandTemplateSvg(band));
  std::cout << "wrote " << options.out << ": print it at 100 % and check the 50 mm scale bar\n";
  return 0;
}

int runSheetTemplate(const VisionOptions& options) {
  const vision::CalibrationSheet sheet =
      vision::readCalibrationSheet(vision::calibrationSheetPath(options.sheet));
  writeFileAtomically(options.out, vision::calibrationSheetSvg(sheet));
  std::cout << "wrote " << options.out
            << ": print it at 100 % (no fit to page), check the 100 mm scale bar, and "
            << "lay it flat in front of the cameras with the bar's edge towards them (" << sheet.dots_m.size()
            << " dots, " << sheet.markers.size() << " markers)\n";
  return 0;
}

int runRender(const VisionOptions& options) {
  const vision::BandSpec band = vision::readBandSpec(bandFile(options.band));
  const vision::StereoRig rig =
      options.stereo.empty() ? vision::makeParallelRig() : vision::readStereoCalibration(options.stereo);
  std::filesystem::create_directories(options.out);
  const std::filesystem::path folder = options.out;
  if (options.stereo.empty()) vision::writeStereoCalibration(rig, folder / "stereo.yaml");
  sim::SceneOptions scene;
  scene.seed = options.seed;
  sim::StereoRenderer renderer(band, rig, scene);
  const auto poses = sim::explorationTrajectory(options.frames, 30.0, options.seed);
  std::ofstream truth(folder / "truth.csv", std::ios::trunc);
  truth << kPoseHeader;
  ProgressLine progress;
  for (int i = 0; i < options.frames; ++i) {
    const vision::StereoFrame frame =
        renderer.render(Timestamp::fromSeconds(i / 30.0), i, poses[i],
                        i > 0 ? std::optional<Transform3>(poses[i - 1]) : std::nullopt);
    char name[64];
    std::snprintf(name, sizeof name, "L_%04d.png", i);
    cv::imwrite((folder / name).string(), frame.left);
    std::snprintf(name, sizeof name, "R_%04d.png", i);
    cv::imwrite((folder / name).string(), frame.right);
    truth << poseRow(i, frame.band_visible_true.value_or(false) ? "visible" : "hidden", poses[i]);
    if (i % 10 == 0 || i + 1 == options.frames)
      progress.show("rendering frame " + std::to_string(i + 1) + " / " + std::to_string(options.frames),
                    static_cast<double>(i + 1) / options.frames);
  }
  progress.finish();
  std::cout << "wrote " << options.frames << " stereo pairs, stereo.yaml and truth.csv to " << options.out
            << "\n";
  return 0;
}

}  // namespace

std::vector<Command> addVisionCommands(CLI::App& app) {
  auto options = std::make_shared<VisionOptions>();
  CLI::App* track = app.add_subcommand(
      "track", "Track the wristband in a stereo image sequence; one pose per frame to CSV");
  track
      ->add_option("--stereo", options->stereo,
                   "Stereo calibration (OpenCV YAML: image_size, M1, D1, M2, D2, R, T)")
      ->required()
      ->check(CLI::ExistingFile);
  track->add_option("--band", options->band, "Band spec (default: the shipped band)");
  track->add_option("--left", options->left, kLeftImagesHelp)->required();
  track->add_option("--right", options->right, "Right images, paired with the left ones by number")
      ->required();
  track->add_option("--out", options->out, "CSV: frame,status,tx_mm,ty_mm,tz_mm,qw,qx,qy,qz (T_left_band)")
      ->required();
  track->add_option("--colours", options->colours, "The band's colours from hx band learn-colours (YAML)")
      ->check(CLI::ExistingFile);
  track->add_option("--method", options->method, "paper (particle filter) or best")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "best"}));

  CLI::App* stereo = app.add_subcommand("stereo", "Stereo camera tools");
  stereo->require_subcommand(1);
  CLI::App* render =
      stereo->add_subcommand("render", "Render a synthetic stereo sequence of the band with its true poses");
  render->add_option("--out", options->out, "Folder for L_%04d.png, R_%04d.png, stereo.yaml, truth.csv")
      ->required();
  render->add_option("--frames", options->frames, "Number of stereo pairs (30 per second)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  render->add_option("--seed", options->seed, "Seed of the scene and the motion")->capture_default_str();
  render->add_option("--stereo", options->stereo, "Render with this calibration instead of the default rig")
      ->check(CLI::ExistingFile);
  render->add_option("--band", options->band, "Band spec (default: the shipped band)");

  CLI::App* calibrate = stereo->add_subcommand("calibrate", "Chessboard stereo calibration from image pairs");
  calibrate->add_option("--left", options->left, kLeftImagesHelp)->required();
  calibrate->add_option("--right", options->right, "Right images, paired with the left ones by number")
      ->required();
  calibrate->add_option("--board", options->board, "Inner corners of the chessboard, WxH")->required();
  calibrate->add_option("--square-mm", options->square_mm, "Edge of one square in millimetres")
      ->required()
      ->check(CLI::PositiveNumber);
  calibrate->add_option("--out", options->out, "Stereo calibration to write (OpenCV YAML)")->required();

  CLI::App* band = app.add_subcommand("band", "The marker wristband");
  band->require_subcommand(1);
  CLI::App* band_template =
      band->add_subcommand("template", "Write a printable 1:1 template of the band (SVG)");
  band_template->add_option("--band,--spec", options->band, "Band spec (default: the shipped band)");
  band_template->add_option("--out", options->out, "SVG file to write")->required();
  CLI::App* learn_colours = band->add_subcommand(
      "learn-colours", "Learn the band's colours in this room's light from a stereo pair that shows it");
  learn_colours
      ->add_option("--stereo", options->stereo,
                   "Stereo calibration (OpenCV YAML: image_size, M1, D1, M2, D2, R, T)")
      ->required()
      ->check(CLI::ExistingFile);
  learn_colours
      ->add_option("--left", options->left,
                   "The left image, or images as for hx track (the first " + std::to_string(kLearningPairs) +
                       " pairs are tried)")
      ->required();
  learn_colours->add_option("--right", options->right, "The right image(s), paired with the left by number")
      ->required();
  learn_colours->add_option("--out", options->out, "Colours file to write (YAML)")->required();
  learn_colours->add_option("--band", options->band, "Band spec (default: the shipped band)");

  CLI::App* sheet =
      app.add_subcommand("sheet", "The touch-calibration sheet (numbered dots and ArUco markers)");
  sheet->require_subcommand(1);
  CLI::App* sheet_template = sheet->add_subcommand("template", "Write the printable 1:1 sheet (SVG)");
  sheet_template->add_option("--sheet", options->sheet, "a4 or a sheet spec (YAML)")->capture_default_str();
  sheet_template->add_option("--out", options->out, "SVG file to write")->required();

  return {{track, [options] { return runTrack(*options); }},
          {sheet_template, [options] { return runSheetTemplate(*options); }},
          {render, [options] { return runRender(*options); }},
          {band_template, [options] { return runBandTemplate(*options); }},
          {learn_colours, [options] { return runLearnColours(*options); }},
          {calibrate, [options] { return runStereoCalibrate(*options); }}};
}

}  // namespace hx::cli
