// SPDX-License-Identifier: MIT
#include "inventor/unlit_lines.h"

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoLineSet.h>

#include "inventor/sb_convert.h"

namespace hx::inventor {

NodeRef<SoSeparator> makeUnlitGroup(const Eigen::Vector3f& colour, float width_px) {
  auto group = makeNode<SoSeparator>();
  auto* unlit = new SoLightModel;
  unlit->model = SoLightModel::BASE_COLOR;
  group->addChild(unlit);
  auto* ink = new SoBaseColor;
  ink->rgb.setValue(colour.x(), colour.y(), colour.z());
  group->addChild(ink);
  auto* style = new SoDrawStyle;
  style->lineWidth = width_px;
  group->addChild(style);
  return group;
}

void addPolylines(SoSeparator& group, const std::vector<Polyline>& polylines) {
  auto* coordinates = new SoCoordinate3;
  auto* lines = new SoLineSet;
  int point = 0, line = 0;
  for (const Polyline& polyline : polylines) {
    for (const Vector3& p_world : polyline) coordinates->point.set1Value(point++, toSb(p_world));
    lines->numVertices.set1Value(line++, static_cast<int>(polyline.size()));
  }
  group.addChild(coordinates);
  group.addChild(lines);
}

}  // namespace hx::inventor
