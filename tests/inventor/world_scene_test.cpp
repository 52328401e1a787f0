// SPDX-License-Identifier: MIT
#include "inventor/world_scene.h"

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoPath.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <gtest/gtest.h>

namespace hx::inventor {
namespace {

TEST(WorldScene, TheTableTopIsThePlaneZEqualsZero) {
  WorldSceneOptions options;
  options.table_width_m = 0.8;
  options.table_depth_m = 0.6;
  const auto world = makeWorldScene(options);
  auto* table = SoNode::getByName("table");
  ASSERT_NE(table, nullptr);
  SoGetBoundingBoxAction bounds(SbViewportRegion(640, 480));
  bounds.apply(table);
  const SbBox3f box = bounds.getBoundingBox();
  EXPECT_NEAR(box.getMax()[2], 0.0f, 1e-6f);
  EXPECT_NEAR(box.getMax()[0] - box.getMin()[0], 0.8f, 1e-6f);
  EXPECT_NEAR(box.getMax()[1] - box.getMin()[1], 0.6f, 1e-6f);
}

TEST(WorldScene, AxesReachTheirLengthAlongEachAxis) {
  const auto axes = makeAxes(0.1);
  SoGetBoundingBoxAction bounds(SbViewportRegion(640, 480));
  bounds.apply(axes.get());
  const SbBox3f box = bounds.getBoundingBox();
  for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(box.getMax()[axis], 0.1f, 1e-6f) << "axis " << axis;
}

// Each frustum corner, seen from its camera, lies on a corner of the image.
TEST(CameraFrustums, TheirCornersProjectOntoTheImageCorners) {
  const vision::StereoRig rig = vision::makeParallelRig(0.12, 700.0);
  Transform3 T_world_left = Transform3::Identity();
  T_world_left.translate(Vector3(0.0, -0.55, 0.5));
  T_world_left.rotate(Eigen::AngleAxisd(2.3, Vector3::UnitX()));
  const auto frustums = makeCameraFrustums(rig, T_world_left, 0.35);
  SoSearchAction search;
  search.setType(SoCoordinate3::getClassTypeId());
  search.apply(frustums.get());
  ASSERT_NE(search.getPath(), nullptr);
  const auto* coordinates = static_cast<SoCoordinate3*>(search.getPath()->getTail());
  ASSERT_EQ(coordinates->point.getNum(), 2 * (4 * 2 + 5));
  const Transform3 T_world_right = T_world_left * rig.T_right_left.inverse();
  for (int camera = 0; camera < 2; ++camera) {
    const Transform3 T_camera_world = (camera == 0 ? T_world_left : T_world_right).inverse();
    const vision::Camera& model = camera == 0 ? rig.left : rig.right;
    const int first = camera * 13;
    const SbVec3f apex = coordinates->point[first];
    EXPECT_NEAR((Vector3(apex[0], apex[1], apex[2]) - T_camera_world.inverse().translation()).norm(), 0.0,
                1e-6);
    const vision::Vector2 expected[] = {
        {0.0, 0.0}, {model.width, 0.0}, {model.width, model.height}, {0.0, model.height}};
    for (int corner = 0; corner < 4; ++corner) {
      const SbVec3f p = coordinates->point[first + 2 * corner + 1];
      const Vector3 p_camera = T_camera_world * Vector3(p[0], p[1], p[2]);
      EXPECT_NEAR(p_camera.z(), 0.35, 1e-5);
      const auto uv = model.project(p_camera);
      ASSERT_TRUE(uv.has_value());
      EXPECT_NEAR((*uv - expected[corner]).norm(), 0.0, 1e-2) << "camera " << camera << " corner " << corner;
    }
  }
}

}  // namespace
}  // namespace hx::inventor
