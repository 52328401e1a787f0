// SPDX-License-Identifier: MIT
#include "inventor/sheet_graph.h"

#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoFaceSet.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoTexture2.h>
#include <Inventor/nodes/SoTextureCoordinate2.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hx::inventor {

namespace {

// The page's texture: two pixels to the millimetre shows every dot and marker.
constexpr double kPixelsPerMm = 2.0;
// Above the table top, as paper lies on it.
constexpr double kLift_m = 0.0005;

}  // namespace

SheetGraph::SheetGraph(const vision::CalibrationSheet& sheet, const Transform3& T_world_sheet)
    : root_(new SoSeparator), sheet_(sheet), T_world_sheet_(T_world_sheet) {
  root_->setName("calibration_sheet");
  auto* page = new SoSeparator;
  auto* light = new SoLightModel;  // the print as printed, not shaded
  light->model = SoLightModel::BASE_COLOR;
  page->addChild(light);
  cv::Mat rgb;
  cv::cvtColor(vision::calibrationSheetImage(sheet, kPixelsPerMm), rgb, cv::COLOR_BGR2RGB);
  cv::flip(rgb, rgb, 0);  // a texture's first row is its bottom
  auto* texture = new SoTexture2;
  texture->image.setValue(SbVec2s(static_cast<short>(rgb.cols), static_cast<short>(rgb.rows)), 3, rgb.data);
  texture->model = SoTexture2::DECAL;
  page->addChild(texture);
  auto* corners = new SoCoordinate3;
  const std::array<Vector3, 4> corners_sheet{Vector3(0.0, 0.0, kLift_m), Vector3(sheet.width_m, 0.0, kLift_m),
                                             Vector3(sheet.width_m, sheet.height_m, kLift_m),
                                             Vector3(0.0, sheet.height_m, kLift_m)};
  for (int i = 0; i < 4; ++i) {
    const Vector3 p = T_world_sheet * corners_sheet[static_cast<std::size_t>(i)];
    corners->point.set1Value(i, static_cast<float>(p.x()), static_cast<float>(p.y()),
                             static_cast<float>(p.z()));
  }
  page->addChild(corners);
  auto* uv = new SoTextureCoordinate2;
  uv->point.set1Value(0, 0.0f, 0.0f);
  uv->point.set1Value(1, 1.0f, 0.0f);
  uv->point.set1Value(2, 1.0f, 1.0f);
  uv->point.set1Value(3, 0.0f, 1.0f);
  page->addChild(uv);
  page->addChild(new SoFaceSet);
  root_->addChild(page);
  root_->addChild(marker_.root());
  marker_.showMarker(std::nullopt);
}

void SheetGraph::showNextDot(std::optional<int> number) {
  if (number == next_dot_) return;
  next_dot_ = number;
  marker_.showMarker(
      number ? std::optional<Vector3>(T_world_sheet_ * (sheet_.dot(*number) + Vector3(0.0, 0.0, kLift_m)))
             : std::nullopt,
      T_world_sheet_.linear().col(2));
}

}  // namespace hx::inventor
