// SPDX-License-Identifier: MIT
// hx fit on cloud files as users have them: the JSON contract, the shapes recovered, the
// fitted surface as PLY and Inventor that other readers open, and bad clouds refused.
#include <Inventor/actions/SoGetPrimitiveCountAction.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/units.h"
#include "inventor/coin.h"
#include "io/point_cloud_io.h"
#include "support/hx_command.h"
#include "support/superquadric_clouds.h"
#include "support/temporary_directory.h"

namespace hx {
namespace {

using testing::runHx;

/// A cloud sampled from a known superquadric, written as `name`.
std::filesystem::path writeSampledCloud(const testing::TemporaryDirectory& folder, const std::string& name,
                                        const shape::Superquadric& truth, std::size_t count) {
  PointCloud cloud;
  cloud.positions = testing::surfacePoints(truth, count, 4);
  auto file = folder / name;
  io::writePointCloud(cloud, file);
  return file;
}

shape::Superquadric mugSizedCylinder() {
  shape::Superquadric truth;
  truth.size_m = Vector3(0.04, 0.04, 0.05);
  truth.epsilon = Eigen::Vector2d(0.2, 1.0);
  truth.T_cloud_sq.translation() = Vector3(0.1, -0.02, 0.05);
  return truth;
}

TEST(FitCommand, JsonHasTheContractKeysAndTheShapeComesBack) {
  const testing::TemporaryDirectory folder;
  const auto file = writeSampledCloud(folder, "cylinder.pcd", mugSizedCylinder(), 400);
  const auto run = runHx("fit " + file.string() + " --shape superquadric --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto json = nlohmann::json::parse(run.output);
  EXPECT_EQ(json["shape"], "superquadric");
  EXPECT_EQ(json["points"], 400);
  EXPECT_EQ(json["inliers"], 400);
  EXPECT_LT(json["rms_mm"].get<double>(), 0.2);
  ASSERT_EQ(json["primitives"].size(), 1u);
  const auto& primitive = json["primitives"][0];
  for (const char* key : {"size_mm", "epsilon", "t_mm", "q_wxyz"})
    EXPECT_TRUE(primitive.contains(key)) << key;
  // The axis of the cylinder may come back as any of the three: compare the sorted sizes.
  std::vector<double> sizes = primitive["size_mm"];
  std::sort(sizes.begin(), sizes.end());
  EXPECT_NEAR(sizes[0], 40.0, 0.4);
  EXPECT_NEAR(sizes[1], 40.0, 0.4);
  EXPECT_NEAR(sizes[2], 50.0, 0.5);
  EXPECT_NEAR(primitive["t_mm"][0].get<double>(), 100.0, 0.5);
  EXPECT_NEAR(primitive["t_mm"][2].get<double>(), 50.0, 0.5);
  double norm_squared = 0.0;
  for (const auto& component : primitive["q_wxyz"])
    norm_squared += component.get<double>() * component.get<double>();
  EXPECT_NEAR(norm_squared, 1.0, 1e-6);
  EXPECT_GE(primitive["q_wxyz"][0].get<double>(), 0.0);
}

TEST(FitCommand, TheSurfaceIsWrittenAsPlyAndInventorThatOthersRead) {
  const testing::TemporaryDirectory folder;
  const auto file = writeSampledCloud(folder, "cylinder.ply", mugSizedCylinder(), 300);
  ASSERT_EQ(runHx("fit " + file.string() + " --out " + (folder / "fit.ply").string()).exit_code, 0);
  const auto inventor = runHx("fit " + file.string() + " --out " + (folder / "fit.iv").string());
  ASSERT_EQ(inventor.exit_code, 0) << inventor.output;
  EXPECT_NE(inventor.output.find("surface written to"), std::string::npos);
  // The PLY's vertices are on the true surface (the faces are read past, as a cloud).
  const PointCloud vertices = io::readPointCloud(folder / "fit.ply");
  EXPECT_GT(vertices.size(), 1000u);
  for (const Vector3& v : vertices.positions)
    ASSERT_LT(std::abs(shape::radialDistance(mugSizedCylinder(), v)), 0.001);
  // Coin reads the Inventor file as triangles, as many as the PLY has faces.
  auto root = inventor::readInventorFile(folder / "fit.iv");
  SoGetPrimitiveCountAction count;
  count.apply(root.get());
  EXPECT_EQ(count.getTriangleCount(), 2 * 48 * 2 * 48 - 2 * 2 * 48);
}

TEST(FitCommand, BadCloudsGetAMessageThatSaysWhatToDo) {
  const testing::TemporaryDirectory folder;
  PointCloud flat;
  for (int i = 0; i < 30; ++i) flat.positions.emplace_back(0.001 * i, 0.002 * (i % 5), 0.0);
  io::writePointCloud(flat, folder / "flat.xyz");
  const auto run = runHx("fit " + (folder / "flat.xyz").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("lie in a plane"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("fit a plane instead"), std::string::npos) << run.output;
  EXPECT_EQ(runHx("fit " + (folder / "flat.xyz").string() + " --shape plane --json").exit_code, 0);
  const auto wrong = runHx("fit " + (folder / "flat.xyz").string() + " --out fit.obj");
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.output.find("expected a .ply or .iv file"), std::string::npos) << wrong.output;
}

}  // namespace
}  // namespace hx
