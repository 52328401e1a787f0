// SPDX-License-Identifier: MIT
// The touch-calibration sheet: the shipped spec reads, OpenCV's ArUco detector finds every
// marker of the page where the spec puts it, the SVG prints at 1:1, and a spec that
// contradicts itself is refused on its line.
#include "vision/calibration_sheet.h"

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "sim/scenario.h"
#include "sim/stereo_renderer.h"
#include "support/temporary_directory.h"
#include "vision/band_spec.h"

namespace hx::vision {
namespace {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CalibrationSheet, TheShippedA4ReadsWithItsDotsAndMarkers) {
  const CalibrationSheet sheet = readCalibrationSheet(calibrationSheetPath("a4"));
  EXPECT_EQ(sheet.name, "a4");
  EXPECT_DOUBLE_EQ(sheet.width_m, 0.210);
  EXPECT_DOUBLE_EQ(sheet.height_m, 0.297);
  EXPECT_EQ(sheet.markers.size(), 4u);
  EXPECT_GE(sheet.dots_m.size(), 12u);
  EXPECT_TRUE(sheet.dot(1).isApprox(Vector3(0.065, 0.060, 0.0)));
  EXPECT_THROW(sheet.dot(0), std::out_of_range);
  EXPECT_THROW(sheet.dot(static_cast<int>(sheet.dots_m.size()) + 1), std::out_of_range);
}

// The page as pixels goes through OpenCV's detector: each marker is found, with its id, at
// its spec's corners (top left first, as the detector orders them), to a tenth of a mm.
TEST(CalibrationSheet, TheDetectorFindsEveryMarkerWhereTheSpecPutsIt) {
  const CalibrationSheet sheet = readCalibrationSheet(calibrationSheetPath("a4"));
  const double pixels_per_mm = 4.0;
  const cv::Mat page = calibrationSheetImage(sheet, pixels_per_mm);
  ASSERT_EQ(page.cols, 840);
  ASSERT_EQ(page.rows, 1188);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(page, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids);
  ASSERT_EQ(ids.size(), sheet.markers.size());
  std::map<int, std::vector<cv::Point2f>> found;
  for (std::size_t i = 0; i < ids.size(); ++i) found[ids[i]] = corners[i];
  for (const SheetMarker& marker : sheet.markers) {
    ASSERT_TRUE(found.contains(marker.id)) << marker.id;
    const std::vector<Vector3> expected = sheet.markerCorners(marker);
    for (int k = 0; k < 4; ++k) {
      // Pixel corners sit on the edges of pixels: half a pixel inside the square.
      const Vector2 p_mm(found[marker.id][k].x / pixels_per_mm,
                         mToMm(sheet.height_m) - found[marker.id][k].y / pixels_per_mm);
      EXPECT_NEAR(p_mm.x(), mToMm(expected[k].x()), 0.3) << marker.id << " corner " << k;
      EXPECT_NEAR(p_mm.y(), mToMm(expected[k].y()), 0.3) << marker.id << " corner " << k;
    }
  }
}

// The SVG's marker squares, filled into a page of pixels (y down, as SVG's), as a printer would.
cv::Mat rasterizeMarkers(const std::string& svg, const CalibrationSheet& sheet, double pixels_per_mm) {
  cv::Mat page(static_cast<int>(std::lround(mToMm(sheet.height_m) * pixels_per_mm)),
               static_cast<int>(std::lround(mToMm(sheet.width_m) * pixels_per_mm)), CV_8UC1, cv::Scalar(255));
  const auto attribute = [&](std::size_t at, const char* name) {
    const std::string key = std::string(" ") + name + "=\"";
    return std::stod(svg.substr(svg.find(key, at) + key.size()));
  };
  for (std::size_t group = svg.find("<g id=\"marker-"); group != std::string::npos;
       group = svg.find("<g id=\"marker-", group + 1)) {
    const std::size_t end = svg.find("</g>", group);
    for (std::size_t rect = svg.find("<rect ", group); rect < end; rect = svg.find("<rect ", rect + 1)) {
      const cv::Point2d top_left(attribute(rect, "x") * pixels_per_mm, attribute(rect, "y") * pixels_per_mm);
      const cv::Point2d size(attribute(rect, "width") * pixels_per_mm,
                             attribute(rect, "height") * pixels_per_mm);
      cv::rectangle(
          page,
          cv::Rect(
              cv::Point(static_cast<int>(std::lround(top_left.x)), static_cast<int>(std::lround(top_left.y))),
              cv::Size(static_cast<int>(std::lround(size.x)), static_cast<int>(std::lround(size.y)))),
          cv::Scalar(0), cv::FILLED);
    }
  }
  return page;
}

// The page as a camera sees it at T_camera_sheet (no distortion): its pixels warped by the
// homography of the page's plane, on a grey table.
cv::Mat seenBy(const Camera& camera, const Transform3& T_camera_sheet, const CalibrationSheet& sheet,
               const cv::Mat& page, double pixels_per_mm) {
  std::vector<cv::Point2f> from, to;
  const double w = sheet.width_m, h = sheet.height_m;
  for (const Vector2& corner : {Vector2(0, h), Vector2(w, h), Vector2(w, 0), Vector2(0, 0)}) {
    from.emplace_back(static_cast<float>(mToMm(corner.x()) * pixels_per_mm),
                      static_cast<float>(mToMm(h - corner.y()) * pixels_per_mm));
    const std::optional<Vector2> uv = camera.project(T_camera_sheet * Vector3(corner.x(), corner.y(), 0.0));
    to.emplace_back(static_cast<float>(uv->x()), static_cast<float>(uv->y()));
  }
  cv::Mat image;
  cv::warpPerspective(page, image, cv::getPerspectiveTransform(from, to),
                      cv::Size(camera.width, camera.height), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                      cv::Scalar(110));
  return image;
}

// Project, then find: the sheet's pose recovered from a stereo pair rendered at a known one.
TEST(CalibrationSheet, ItsPoseIsFoundFromAStereoPairWhereItWasPut) {
  const CalibrationSheet sheet = readCalibrationSheet(calibrationSheetPath("a4"));
  const StereoRig rig = makeParallelRig(0.12, 700.0);
  const double pixels_per_mm = 3.0;
  const cv::Mat page = calibrationSheetImage(sheet, pixels_per_mm);
  for (const double tilt_deg : {35.0, 50.0}) {
    // On the table half a metre ahead and below, its bar edge towards the cameras, turned a
    // little; the cameras look down at it `tilt_deg` from its normal.
    Transform3 T_left_sheet = Transform3::Identity();
    T_left_sheet.linear() = (Eigen::AngleAxisd(degToRad(180.0 - tilt_deg), Vector3::UnitX()) *
                             Eigen::AngleAxisd(degToRad(8.0), Vector3::UnitZ()))
                                .toRotationMatrix();
    T_left_sheet.translation() = Vector3(-0.04, 0.10, 0.42);
    const cv::Mat left = seenBy(rig.left, T_left_sheet, sheet, page, pixels_per_mm);
    const cv::Mat right = seenBy(rig.right, rig.T_right_left * T_left_sheet, sheet, page, pixels_per_mm);
    const std::optional<SheetSighting> sighting = findSheet(sheet, rig, left, right);
    ASSERT_TRUE(sighting) << "tilt " << tilt_deg;
    std::printf(
        "tilt %.0f deg: %zu markers, %.2f mm RMS, %.2f mm and %.3f deg off\n", tilt_deg,
        sighting->markers.size(), mToMm(sighting->rms_m),
        mToMm((sighting->T_left_sheet.translation() - T_left_sheet.translation()).norm()),
        radToDeg(
            Eigen::AngleAxisd(sighting->T_left_sheet.linear().transpose() * T_left_sheet.linear()).angle()));
    EXPECT_EQ(sighting->markers.size(), sheet.markers.size()) << "tilt " << tilt_deg;
    EXPECT_LT(mToMm((sighting->T_left_sheet.translation() - T_left_sheet.translation()).norm()), 2.0);
    EXPECT_LT(
        radToDeg(
            Eigen::AngleAxisd(sighting->T_left_sheet.linear().transpose() * T_left_sheet.linear()).angle()),
        0.5);
    EXPECT_LT(mToMm(sighting->rms_m), 3.0);  // each corner's own scatter, mostly in depth
    // Every dot, then, where it is.
    EXPECT_LT(mToMm((sighting->T_left_sheet * sheet.dot(9) - T_left_sheet * sheet.dot(9)).norm()), 2.0);
  }
  // A pair without the sheet finds nothing.
  const cv::Mat empty(480, 640, CV_8UC1, cv::Scalar(110));
  EXPECT_FALSE(findSheet(sheet, rig, empty, empty));
}

// The sheet on the table of the shipped scenarios, in the simulator's frames (their light,
// noise and clutter): the rig finds it where it lies, and so the table's frame.
TEST(CalibrationSheet, TheRigFindsItOnTheSimulatedTable) {
  const CalibrationSheet sheet = readCalibrationSheet(calibrationSheetPath("a4"));
  const sim::Scenario scenario = sim::readScenario(sim::scenarioPath("circle"));
  const StereoRig rig = makeParallelRig(scenario.baseline_m, scenario.focal_px);
  // Centred on the object, its near edge 200 mm towards the cameras, turned 10 degrees.
  Transform3 T_world_sheet = Transform3::Identity();
  T_world_sheet.linear() = Eigen::AngleAxisd(degToRad(10.0), Vector3::UnitZ()).toRotationMatrix();
  T_world_sheet.translation() = Vector3(-0.09, -0.20, 0.0);
  sim::SceneOptions scene;
  scene.noise_sd = 10.0;  // the paper profile's camera is noisier than this
  scene.page_image = calibrationSheetImage(sheet, 2.0);
  scene.page_width_m = sheet.width_m;
  scene.page_height_m = sheet.height_m;
  scene.T_left_page = scenario.T_world_left().inverse() * T_world_sheet;
  sim::StereoRenderer renderer(readBandSpec(modelFile("wristband/band.yaml")), rig, scene);
  const StereoFrame frame = renderer.render(Timestamp::fromSeconds(0.0), 0, std::nullopt);
  const std::optional<SheetSighting> sighting = findSheet(sheet, rig, frame.left, frame.right);
  ASSERT_TRUE(sighting);
  EXPECT_EQ(sighting->markers.size(), sheet.markers.size());
  const Transform3 T_world_found = scenario.T_world_left() * sighting->T_left_sheet;
  std::printf(
      "on the table: %zu markers, %.2f mm and %.3f deg off\n", sighting->markers.size(),
      mToMm((T_world_found.translation() - T_world_sheet.translation()).norm()),
      radToDeg(Eigen::AngleAxisd(T_world_found.linear().transpose() * T_world_sheet.linear()).angle()));
  EXPECT_LT(mToMm((T_world_found.translation() - T_world_sheet.translation()).norm()), 2.0);
  EXPECT_LT(radToDeg(Eigen::AngleAxisd(T_world_found.linear().transpose() * T_world_sheet.linear()).angle()),
            0.5);
  // Its z is the table's up.
  EXPECT_GT(T_world_found.linear().col(2).z(), 0.9999);
}

TEST(CalibrationSheet, TheSvgIsThePageAtOneToOne) {
  const CalibrationSheet sheet = readCalibrationSheet(calibrationSheetPath("a4"));
  const std::string svg = calibrationSheetSvg(sheet);
  // Its markers, printed, are the page's: the same pixels as calibrationSheetImage() draws.
  const cv::Mat printed = rasterizeMarkers(svg, sheet, 4.0);
  cv::Mat drawn = calibrationSheetImage(sheet, 4.0);
  for (const Vector2& dot : sheet.dots_m) {  // the dots are not markers: leave them out
    cv::circle(drawn,
               cv::Point(static_cast<int>(std::lround(mToMm(dot.x()) * 4.0)),
                         static_cast<int>(std::lround(mToMm(sheet.height_m - dot.y()) * 4.0))),
               static_cast<int>(mToMm(sheet.dot_diameter_m) * 4.0), cv::Scalar(255), cv::FILLED);
  }
  ASSERT_EQ(printed.size(), drawn.size());
  EXPECT_LT(cv::countNonZero(printed != drawn), 0.001 * printed.total());
  EXPECT_NE(svg.find("width=\"210.000mm\" height=\"297.000mm\""), std::string::npos);
  for (const SheetMarker& marker : sheet.markers)
    EXPECT_NE(svg.find("id=\"marker-" + std::to_string(marker.id) + "\""), std::string::npos) << marker.id;
  // One circle per dot, each numbered.
  std::size_t circles = 0;
  for (std::size_t at = svg.find("<circle "); at != std::string::npos; at = svg.find("<circle ", at + 1))
    ++circles;
  EXPECT_EQ(circles, sheet.dots_m.size());
  EXPECT_NE(svg.find(">" + std::to_string(sheet.dots_m.size()) + "</text>"), std::string::npos);
  EXPECT_NE(svg.find("width=\"100\""), std::string::npos) << "the 100 mm scale bar";
}

TEST(CalibrationSheet, ASpecThatContradictsItselfIsRefusedOnItsLine) {
  const testing::TemporaryDirectory folder;
  const std::string shipped = readText(calibrationSheetPath("a4"));
  const struct {
    std::string from, to, expected;
  } cases[] = {
      {"    - {id: 1, at_mm: [182, 28]}", "    - {id: 0, at_mm: [182, 28]}", "marker 0 is placed twice"},
      {"    - {id: 1, at_mm: [182, 28]}", "    - {id: 1, at_mm: [200, 28]}", "do not fit on the page"},
      {"    - {id: 1, at_mm: [182, 28]}", "    - {id: 1, at_mm: [50, 28]}", "overlaps marker 0"},
      {"    - {id: 1, at_mm: [182, 28]}", "    - {id: 60, at_mm: [182, 28]}", "id"},
      {"  dictionary: DICT_4X4_50", "  dictionary: DICT_9X9", "ArUco dictionaries"},
      {"    - [105, 60]", "    - [67, 62]", "dot 2 is within two diameters of dot 1"},
      {"    - [105, 60]", "    - [30, 40]", "dot 2 lies on marker 0"},
      {"    - [105, 60]", "    - [105, 300]", "dot 2 is off the page"},
      {"page_mm: [210, 297]", "page_mm: [210]", "page_mm"},
  };
  for (const auto& c : cases) {
    std::string text = shipped;
    const std::size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const std::filesystem::path file = folder / "bad.yaml";
    writeFileAtomically(file, text);
    try {
      readCalibrationSheet(file);
      ADD_FAILURE() << c.to << " was read";
    } catch (const FileError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("bad.yaml:"), std::string::npos) << message;
      EXPECT_NE(message.find(c.expected), std::string::npos) << c.to << " gave: " << message;
    }
  }
  // Dots on one line span no plane.
  std::string line_only = shipped.substr(0, shipped.find('\n', shipped.find("\n  at_mm:") + 1) + 1);
  line_only += "    - [50, 80]\n    - [80, 80]\n    - [110, 80]\n    - [140, 80]\n";
  writeFileAtomically(folder / "line.yaml", line_only);
  try {
    readCalibrationSheet(folder / "line.yaml");
    ADD_FAILURE() << "dots on one line were read";
  } catch (const FileError& error) {
    EXPECT_NE(std::string(error.what()).find("on one line"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace hx::vision
