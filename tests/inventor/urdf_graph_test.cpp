// SPDX-License-Identifier: MIT
// A URDF hand drawn: Coin's own traversal of the posed graph puts every link where the Eigen
// kinematics do, mimic joints included; meshes come in through Coin or assimp, and one that
// is missing is drawn as its link's box with a warning.
#include "inventor/urdf_graph.h"

#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <gtest/gtest.h>

#include <random>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "hand/kinematics.h"
#include "inventor/coin.h"
#include "inventor/hand_graph.h"
#include "support/coin_pose.h"
#include "support/temporary_directory.h"

namespace hx::inventor {
namespace {

int countOf(SoNode* graph, SoType type) {
  SoSearchAction search;
  search.setType(type);
  search.setInterest(SoSearchAction::ALL);
  search.apply(graph);
  return search.getPaths().getLength();
}

TEST(UrdfGraph, TheRobotHandDrawnWhereTheEigenKinematicsPutItOnRandomConfigurations) {
  const std::filesystem::path file = modelFile("hands/five-finger-robot.urdf");
  const hand::UrdfHand robot = hand::loadUrdfHand(file, hand::readUrdfTips(hand::tipsSidecarPathFor(file)));
  const UrdfHandGraph drawn = makeUrdfHandGraph(robot);
  EXPECT_TRUE(drawn.warnings.empty());
  HandPoser poser(drawn.graph.get(), robot.model);
  std::mt19937 rng(5);
  double worst_m = 0.0, worst_rad = 0.0;
  for (int trial = 0; trial < 25; ++trial) {
    hand::JointVector theta(robot.model.dof());
    for (int j = 0; j < robot.model.dof(); ++j) {
      const hand::Joint& joint = robot.model.joints()[j];
      // A mimic joint's own entry is ignored: give it garbage, the drawing must not follow it.
      theta[j] =
          joint.mimic ? 2.5 : std::uniform_real_distribution<double>(joint.lower_rad, joint.upper_rad)(rng);
    }
    poser.setJointAngles(theta);
    const auto T_palm_frames = hand::forwardKinematics(robot.model, theta);
    for (std::size_t i = 0; i < robot.model.frames().size(); ++i) {
      const Transform3 T_coin =
          testing::coinPoseOf(drawn.graph.get(), coinName(robot.model.frames()[i].name));
      worst_m = std::max(worst_m, (T_coin.translation() - T_palm_frames[i].translation()).norm());
      worst_rad = std::max(worst_rad, rotationDistance(T_coin, T_palm_frames[i]));
    }
  }
  EXPECT_LT(worst_m, 5e-6) << "Coin works in single precision: a few micrometres";
  EXPECT_LT(worst_rad, 2e-5);
}

TEST(UrdfGraph, MeshesComeThroughCoinAndAssimpAndAMissingOneIsDrawnAsItsLinksBox) {
  const hx::testing::TemporaryDirectory folder;
  std::filesystem::create_directories(folder / "my_hand" / "urdf");
  std::filesystem::create_directories(folder / "my_hand" / "meshes");
  writeFileAtomically(folder / "my_hand" / "meshes" / "palm.obj",
                      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  writeFileAtomically(folder / "my_hand" / "meshes" / "finger.iv",
                      "#Inventor V2.1 ascii\nSeparator { Cube { width 0.01 height 0.01 depth 0.04 } }\n");
  const std::filesystem::path urdf = folder / "my_hand" / "urdf" / "hand.urdf";
  writeFileAtomically(
      urdf,
      "<robot name=\"r\">"
      "<link name=\"palm\"><visual><geometry><mesh filename=\"package://my_hand/meshes/palm.obj\" "
      "scale=\"0.05 0.05 0.05\"/></geometry></visual></link>"
      "<link name=\"finger\"><visual><geometry><mesh filename=\"../meshes/finger.iv\"/></geometry></visual>"
      "<visual><geometry><mesh filename=\"package://my_hand/meshes/lost.stl\"/></geometry></visual></link>"
      "<link name=\"tip\"/>"
      "<joint name=\"bend\" type=\"revolute\"><parent link=\"palm\"/><child link=\"finger\"/>"
      "<origin xyz=\"0 0 0.05\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1.5\" effort=\"1\" "
      "velocity=\"1\"/></joint>"
      "<joint name=\"end\" type=\"fixed\"><parent link=\"finger\"/><child link=\"tip\"/>"
      "<origin xyz=\"0 0 0.04\"/></joint></robot>");
  const std::array<std::string, hand::kFingerCount> tips{"tip", "tip", "tip", "tip", "tip"};
  const hand::UrdfHand hand = hand::loadUrdfHand(urdf, tips);
  ASSERT_EQ(hand.visuals.size(), 3u);
  const UrdfHandGraph drawn = makeUrdfHandGraph(hand);
  ASSERT_EQ(drawn.warnings.size(), 1u);
  EXPECT_NE(drawn.warnings[0].find("'package://my_hand/meshes/lost.stl' of link 'finger'"), std::string::npos)
      << drawn.warnings[0];
  EXPECT_NE(drawn.warnings[0].find("does not exist"), std::string::npos) << drawn.warnings[0];
  EXPECT_EQ(countOf(drawn.graph.get(), SoIndexedFaceSet::getClassTypeId()), 1) << "the OBJ palm, by assimp";
  // The Inventor finger's cube and the lost mesh's box.
  EXPECT_EQ(countOf(drawn.graph.get(), SoCube::getClassTypeId()), 2);
}

}  // namespace
}  // namespace hx::inventor
