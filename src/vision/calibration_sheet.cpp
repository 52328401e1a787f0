// SPDX-License-Identifier: MIT
#include "vision/calibration_sheet.h"

#include <Eigen/Geometry>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/data_paths.h"
#include "core/number_text.h"
#include "core/units.h"
#include "io/yaml_file.h"

namespace hx::vision {

namespace {

constexpr const char* kFormat = "haptic-explorer-sheet 1";

const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME>& dictionaries() {
  static const std::map<std::string, cv::aruco::PREDEFINED_DICTIONARY_NAME> names{
      {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
      {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
      {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
      {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
      {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
      {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
      {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL}};
  return names;
}

cv::Ptr<cv::aruco::Dictionary> dictionaryOf(const std::string& name) {
  return cv::aruco::getPredefinedDictionary(dictionaries().at(name));
}

// The marker's cells, its border included, one pixel each: 0 black, 255 white.
cv::Mat markerCells(const CalibrationSheet& sheet, int id) {
  const cv::Ptr<cv::aruco::Dictionary> dictionary = dictionaryOf(sheet.dictionary);
  cv::Mat cells;
  cv::aruco::drawMarker(dictionary, id, dictionary->markerSize + 2, cells, 1);
  return cells;
}

bool onPage(const CalibrationSheet& sheet, const Vector2& centre_m, double half_m) {
  return centre_m.x() - half_m >= 0.0 && centre_m.y() - half_m >= 0.0 &&
         centre_m.x() + half_m <= sheet.width_m && centre_m.y() + half_m <= sheet.height_m;
}

// The white quiet zone a detector needs about a marker: one cell.
double quietZone_m(const CalibrationSheet& sheet) {
  return sheet.marker_size_m / (dictionaryOf(sheet.dictionary)->markerSize + 2);
}

std::string mm(double metres) { return fixedText(mToMm(metres), 3); }

}  // namespace

Vector3 CalibrationSheet::dot(int number) const {
  if (number < 1 || number > static_cast<int>(dots_m.size()))
    throw std::out_of_range("the sheet '" + name + "' has dots 1 to " + std::to_string(dots_m.size()) +
                            ", not " + std::to_string(number));
  const Vector2& p = dots_m[static_cast<std::size_t>(number - 1)];
  return {p.x(), p.y(), 0.0};
}

std::vector<Vector3> CalibrationSheet::markerCorners(const SheetMarker& marker) const {
  const double h = marker_size_m / 2.0;
  const Vector2& c = marker.centre_m;
  return {{c.x() - h, c.y() + h, 0.0},
          {c.x() + h, c.y() + h, 0.0},
          {c.x() + h, c.y() - h, 0.0},
          {c.x() - h, c.y() - h, 0.0}};
}

CalibrationSheet readCalibrationSheet(const std::filesystem::path& file) {
  const io::YamlNode root = io::loadYamlFile(file);
  if (root["format"].asString() != kFormat) root["format"].fail(std::string("expected '") + kFormat + "'");
  CalibrationSheet sheet;
  sheet.name = root["name"].asString();
  const std::vector<double> page = root["page_mm"].asDoubles(2);
  for (double edge : page) {
    if (!(edge >= 50.0 && edge <= 2000.0))
      root["page_mm"].fail("expected the page's width and height, 50 to 2000 mm");
  }
  sheet.width_m = mmToM(page[0]);
  sheet.height_m = mmToM(page[1]);

  const io::YamlNode markers = root["markers"];
  sheet.dictionary = markers["dictionary"].asString();
  if (!dictionaries().contains(sheet.dictionary)) {
    std::string known;
    for (const auto& [name, id] : dictionaries()) known += (known.empty() ? "" : ", ") + name;
    markers["dictionary"].fail("expected one of OpenCV's ArUco dictionaries: " + known);
  }
  const int dictionary_size = dictionaryOf(sheet.dictionary)->bytesList.rows;
  sheet.marker_size_m = mmToM(markers["size_mm"].asDouble(5, 500));
  const io::YamlNode placed = markers["placed"];
  if (!placed.isSequence() || placed.size() < 2)
    placed.fail("expected at least two markers, so that one hidden under the hand leaves another");
  const double half = sheet.marker_size_m / 2.0 + quietZone_m(sheet);
  for (const io::YamlNode& node : placed.elements()) {
    SheetMarker marker;
    marker.id = static_cast<int>(node["id"].asInteger(0, dictionary_size - 1));
    const std::vector<double> at = node["at_mm"].asDoubles(2);
    marker.centre_m = Vector2(mmToM(at[0]), mmToM(at[1]));
    if (!onPage(sheet, marker.centre_m, half))
      node["at_mm"].fail("the marker and its white margin do not fit on the page");
    for (const SheetMarker& other : sheet.markers) {
      if (other.id == marker.id) node["id"].fail("marker " + std::to_string(marker.id) + " is placed twice");
      if ((other.centre_m - marker.centre_m).cwiseAbs().maxCoeff() < 2.0 * half)
        node["at_mm"].fail("overlaps marker " + std::to_string(other.id) + " (or its white margin)");
    }
    sheet.markers.push_back(marker);
  }

  const io::YamlNode dots = root["dots"];
  sheet.dot_diameter_m = mmToM(dots["diameter_mm"].asDouble(1, 50));
  const io::YamlNode at = dots["at_mm"];
  if (!at.isSequence() || at.size() < 4) at.fail("expected at least four dots, not all on one line");
  for (const io::YamlNode& node : at.elements()) {
    const std::vector<double> p = node.asDoubles(2);
    const Vector2 dot_m(mmToM(p[0]), mmToM(p[1]));
    const std::string number = "dot " + std::to_string(sheet.dots_m.size() + 1);
    if (!onPage(sheet, dot_m, sheet.dot_diameter_m / 2.0)) node.fail(number + " is off the page");
    for (std::size_t i = 0; i < sheet.dots_m.size(); ++i) {
      if ((sheet.dots_m[i] - dot_m).norm() < 2.0 * sheet.dot_diameter_m)
        node.fail(number + " is within two diameters of dot " + std::to_string(i + 1));
    }
    for (const SheetMarker& marker : sheet.markers) {
      if ((marker.centre_m - dot_m).cwiseAbs().maxCoeff() < half + sheet.dot_diameter_m)
        node.fail(number + " lies on marker " + std::to_string(marker.id) + " or its white margin");
    }
    sheet.dots_m.push_back(dot_m);
  }
  // Not all on one line: the touches must span the page's plane.
  const Vector2& first = sheet.dots_m.front();
  double widest = 0.0;
  for (const Vector2& a : sheet.dots_m) {
    for (const Vector2& b : sheet.dots_m) {
      const Vector2 u = a - first, v = b - first;
      widest = std::max(widest, std::abs(u.x() * v.y() - u.y() * v.x()));
    }
  }
  if (widest < 1e-4) at.fail("the dots lie on one line; expected them spread over the page");
  root.rejectUnknownKeys();
  return sheet;
}

std::filesystem::path calibrationSheetPath(const std::string& name_or_file) {
  if (name_or_file.find('/') != std::string::npos || name_or_file.ends_with(".yaml")) return name_or_file;
  return modelFile("sheets/" + name_or_file + ".yaml");
}

namespace {

// Each marker's id and its four corners (OpenCV's order), in one image.
std::map<int, std::vector<cv::Point2f>> detectSheetMarkers(const CalibrationSheet& sheet,
                                                           const cv::Mat& image) {
  cv::Mat grey = image;
  if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  const cv::Ptr<cv::aruco::DetectorParameters> parameters = cv::aruco::DetectorParameters::create();
  parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_CONTOUR;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, dictionaryOf(sheet.dictionary), corners, ids, parameters);
  std::map<int, std::vector<cv::Point2f>> found;
  for (std::size_t i = 0; i < ids.size(); ++i) found[ids[i]] = corners[i];
  return found;
}

}  // namespace

std::optional<SheetSighting> findSheet(const CalibrationSheet& sheet, const StereoRig& rig,
                                       const cv::Mat& left, const cv::Mat& right) {
  const std::map<int, std::vector<cv::Point2f>> in_left = detectSheetMarkers(sheet, left);
  const std::map<int, std::vector<cv::Point2f>> in_right = detectSheetMarkers(sheet, right);
  std::vector<Vector3> p_sheet, p_left;
  SheetSighting sighting;
  for (const SheetMarker& marker : sheet.markers) {
    const auto l = in_left.find(marker.id);
    const auto r = in_right.find(marker.id);
    if (l == in_left.end() || r == in_right.end()) continue;
    const std::vector<Vector3> corners = sheet.markerCorners(marker);
    bool all = true;
    std::vector<Vector3> triangulated;
    for (int k = 0; k < 4; ++k) {
      const std::optional<Vector3> p =
          rig.triangulate(Vector2(l->second[k].x, l->second[k].y), Vector2(r->second[k].x, r->second[k].y));
      all = all && p.has_value();
      if (p) triangulated.push_back(*p);
    }
    if (!all) continue;
    p_sheet.insert(p_sheet.end(), corners.begin(), corners.end());
    p_left.insert(p_left.end(), triangulated.begin(), triangulated.end());
    sighting.markers.push_back(marker.id);
  }
  if (sighting.markers.empty()) return std::nullopt;
  Eigen::Matrix3Xd from(3, static_cast<Eigen::Index>(p_sheet.size())),
      to(3, static_cast<Eigen::Index>(p_left.size()));
  for (std::size_t i = 0; i < p_sheet.size(); ++i) {
    from.col(static_cast<Eigen::Index>(i)) = p_sheet[i];
    to.col(static_cast<Eigen::Index>(i)) = p_left[i];
  }
  sighting.T_left_sheet.matrix() = Eigen::umeyama(from, to, false);
  double sum = 0.0;
  for (std::size_t i = 0; i < p_sheet.size(); ++i)
    sum += (sighting.T_left_sheet * p_sheet[i] - p_left[i]).squaredNorm();
  sighting.rms_m = std::sqrt(sum / static_cast<double>(p_sheet.size()));
  std::sort(sighting.markers.begin(), sighting.markers.end());
  return sighting;
}

SheetWorld findSheetWorld(const CalibrationSheet& sheet, const StereoRig& rig, StereoSource& cameras,
                          int sightings, int max_frames) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5) +
                       std::chrono::milliseconds(100) * max_frames;
  SheetWorld world;
  std::vector<Quaternion> rotations;
  Vector3 translation_sum = Vector3::Zero();
  while (world.sightings < sightings && world.frames_read < max_frames && !cameras.finished() &&
         std::chrono::steady_clock::now() < give_up) {
    const std::optional<StereoFrame> frame = cameras.next();
    if (!frame) continue;
    ++world.frames_read;
    // One marker's four corners fix the page's tilt poorly: two at least.
    const std::optional<SheetSighting> sighting = findSheet(sheet, rig, frame->left, frame->right);
    if (!sighting || sighting->markers.size() < 2) continue;
    const Transform3 T_sheet_left = sighting->T_left_sheet.inverse();
    rotations.emplace_back(T_sheet_left.linear());
    translation_sum += T_sheet_left.translation();
    world.rms_m = std::max(world.rms_m, sighting->rms_m);
    ++world.sightings;
  }
  if (world.sightings == 0) return world;
  const std::vector<double> weights(rotations.size(), 1.0);
  world.T_world_left = makeTransform(averageRotation(rotations, weights), translation_sum / world.sightings);
  return world;
}

std::string calibrationSheetSvg(const CalibrationSheet& sheet) {
  // SVG's y runs down the page; the sheet's runs up it.
  const auto x = [](double x_m) { return mm(x_m); };
  const auto y = [&](double y_m) { return mm(sheet.height_m - y_m); };
  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + mm(sheet.width_m) + "mm\" height=\"" +
         mm(sheet.height_m) + "mm\" viewBox=\"0 0 " + mm(sheet.width_m) + " " + mm(sheet.height_m) + "\">\n";
  svg += "  <title>Haptic Explorer calibration sheet " + sheet.name + ": print at 100 %</title>\n";
  svg += "  <rect x=\"0\" y=\"0\" width=\"" + mm(sheet.width_m) + "\" height=\"" + mm(sheet.height_m) +
         "\" fill=\"#fff\"/>\n";
  for (const SheetMarker& marker : sheet.markers) {
    const cv::Mat cells = markerCells(sheet, marker.id);
    const double cell_m = sheet.marker_size_m / cells.cols;
    const double left_m = marker.centre_m.x() - sheet.marker_size_m / 2.0;
    const double top_m = marker.centre_m.y() + sheet.marker_size_m / 2.0;
    svg += "  <g id=\"marker-" + std::to_string(marker.id) + "\" fill=\"#000\">\n";
    for (int row = 0; row < cells.rows; ++row) {
      for (int col = 0; col < cells.cols; ++col) {
        if (cells.at<unsigned char>(row, col) != 0) continue;
        svg += "    <rect x=\"" + x(left_m + col * cell_m) + "\" y=\"" + y(top_m - row * cell_m) +
               "\" width=\"" + mm(cell_m) + "\" height=\"" + mm(cell_m) + "\"/>\n";
      }
    }
    svg += "  </g>\n";
  }
  for (std::size_t i = 0; i < sheet.dots_m.size(); ++i) {
    const Vector2& dot = sheet.dots_m[i];
    svg += "  <circle cx=\"" + x(dot.x()) + "\" cy=\"" + y(dot.y()) + "\" r=\"" +
           mm(sheet.dot_diameter_m / 2.0) + "\" fill=\"#000\"/>\n";
    svg += "  <text x=\"" + x(dot.x() + sheet.dot_diameter_m) + "\" y=\"" +
           y(dot.y() - sheet.dot_diameter_m) + "\" font-size=\"5\" font-family=\"sans-serif\">" +
           std::to_string(i + 1) + "</text>\n";
  }
  // A 100 mm scale bar along the lower edge, to check the print with a ruler.
  const double bar_y = 0.006;
  svg += "  <rect x=\"" + x(0.055) + "\" y=\"" + y(bar_y + 0.002) +
         "\" width=\"100\" height=\"2\" fill=\"#000\"/>\n";
  svg += "  <text x=\"" + x(0.055) + "\" y=\"" + y(bar_y + 0.004) +
         "\" font-size=\"3.5\" font-family=\"sans-serif\">100 mm: check with a ruler. This edge faces the "
         "cameras.</text>\n";
  svg += "</svg>\n";
  return svg;
}

cv::Mat calibrationSheetImage(const CalibrationSheet& sheet, double pixels_per_mm) {
  const double ppm = pixels_per_mm * 1000.0;  // pixels per metre
  cv::Mat page(static_cast<int>(std::lround(sheet.height_m * ppm)),
               static_cast<int>(std::lround(sheet.width_m * ppm)), CV_8UC1, cv::Scalar(255));
  const auto pixel = [&](const Vector2& p_m) {
    return cv::Point2d(p_m.x() * ppm, (sheet.height_m - p_m.y()) * ppm);
  };
  for (const SheetMarker& marker : sheet.markers) {
    const cv::Mat cells = markerCells(sheet, marker.id);
    const int side = static_cast<int>(std::lround(sheet.marker_size_m * ppm));
    cv::Mat square;
    cv::resize(cells, square, cv::Size(side, side), 0, 0, cv::INTER_NEAREST);
    const cv::Point2d top_left =
        pixel(marker.centre_m + Vector2(-sheet.marker_size_m / 2.0, sheet.marker_size_m / 2.0));
    square.copyTo(page(cv::Rect(static_cast<int>(std::lround(top_left.x)),
                                static_cast<int>(std::lround(top_left.y)), side, side)));
  }
  for (const Vector2& dot : sheet.dots_m) {
    cv::circle(page, pixel(dot), static_cast<int>(std::lround(sheet.dot_diameter_m / 2.0 * ppm)),
               cv::Scalar(0), cv::FILLED, cv::LINE_AA);
  }
  return page;
}

}  // namespace hx::vision
