// SPDX-License-Identifier: MIT
#include "inventor/band_graph.h"

#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoCylinder.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoShapeHints.h>
#include <Inventor/nodes/SoTransform.h>

#include <numbers>

namespace hx::inventor {

namespace {
SoMaterial* colour(float r, float g, float b) {
  auto* material = new SoMaterial;
  material->diffuseColor.setValue(r, g, b);
  return material;
}
}  // namespace

NodeRef<SoSeparator> makeBandGraph(const vision::BandSpec& spec) {
  auto root = makeNode<SoSeparator>();
  root->setName("wristband");
  // The band: an open cylinder about x (Coin's cylinder stands on y).
  auto* band = new SoSeparator;
  auto* hints = new SoShapeHints;
  hints->shapeType = SoShapeHints::UNKNOWN_SHAPE_TYPE;  // seen from inside too
  band->addChild(hints);
  band->addChild(colour(0.95f, 0.85f, 0.05f));
  auto* along_x = new SoTransform;
  along_x->translation.setValue(static_cast<float>(spec.ring_spacing_m / 2), 0, 0);
  along_x->rotation.setValue(SbVec3f(0, 0, 1), static_cast<float>(-std::numbers::pi / 2));
  band->addChild(along_x);
  auto* cylinder = new SoCylinder;
  cylinder->radius = static_cast<float>(spec.radius_m * 0.995);
  cylinder->height = static_cast<float>(spec.band_width_m);
  cylinder->parts = SoCylinder::SIDES;
  band->addChild(cylinder);
  root->addChild(band);

  for (const vision::BandMarker& marker : spec.markers()) {
    auto* square = new SoSeparator;
    square->addChild(marker.colour == vision::MarkerColour::kGreen ? colour(0.1f, 0.7f, 0.15f)
                                                                   : colour(0.85f, 0.1f, 0.1f));
    auto* place = new SoTransform;
    place->translation.setValue(static_cast<float>(marker.p_band.x()), static_cast<float>(marker.p_band.y()),
                                static_cast<float>(marker.p_band.z()));
    // The square's thin side along the marker's normal.
    place->rotation.setValue(SbVec3f(1, 0, 0), static_cast<float>(marker.angle_rad));
    square->addChild(place);
    auto* tile = new SoCube;
    tile->width = static_cast<float>(spec.marker_size_m);
    tile->height = 0.0008f;
    tile->depth = static_cast<float>(spec.marker_size_m);
    square->addChild(tile);
    root->addChild(square);
  }
  return root;
}

}  // namespace hx::inventor
