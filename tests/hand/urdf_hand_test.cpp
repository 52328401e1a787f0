// SPDX-License-Identifier: MIT
// The hand model as URDF: what we write is accepted by urdfdom's check_urdf and reads back
// through urdfdom into a model with the same kinematics; what a hand cannot have is named.
#include "hand/urdf_hand.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <numbers>
#include <random>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "hand/human_hand.h"
#include "hand/kinematics.h"
#include "support/temporary_directory.h"

namespace hx::hand {
namespace {

constexpr std::array<std::string_view, kFingerCount> kTipNames{"thumb_tip", "index_tip", "middle_tip",
                                                               "ring_tip", "little_tip"};

std::array<std::string, kFingerCount> humanTips() {
  std::array<std::string, kFingerCount> tips;
  for (std::size_t i = 0; i < tips.size(); ++i) tips[i] = std::string(kTipNames[i]);
  return tips;
}

template <typename F>
std::string fileErrorOf(F&& f) {
  try {
    f();
  } catch (const FileError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(UrdfHand, TheHumanModelWrittenAsUrdfReadsBackWithTheSameFingertips) {
  const HumanHand human = makeHumanHand({});
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "hand.urdf";
  writeFileAtomically(file, handModelUrdf(human.model, "human_hand"));
  const HandModel back = readUrdfHand(file, humanTips());
  ASSERT_EQ(back.dof(), human.model.dof());
  EXPECT_EQ(back.frames().size(), human.model.frames().size());
  // The joints may come in another order: match them by name.
  std::vector<int> index_in_back;
  for (const Joint& joint : human.model.joints()) {
    const std::optional<int> j = back.findJoint(joint.name);
    ASSERT_TRUE(j) << joint.name;
    EXPECT_EQ(back.joints()[*j].lower_rad, joint.lower_rad) << joint.name;
    EXPECT_EQ(back.joints()[*j].upper_rad, joint.upper_rad) << joint.name;
    index_in_back.push_back(*j);
  }
  std::mt19937_64 rng(7);
  std::vector<JointVector> poses{human.model.configuration("flat"), human.model.configuration("fist")};
  for (int k = 0; k < 20; ++k) {
    JointVector theta(human.model.dof());
    for (int j = 0; j < human.model.dof(); ++j) {
      const Joint& joint = human.model.joints()[j];
      theta[j] = std::uniform_real_distribution<double>(joint.lower_rad, joint.upper_rad)(rng);
    }
    poses.push_back(theta);
  }
  double worst_m = 0.0;
  for (const JointVector& theta : poses) {
    JointVector theta_back(back.dof());
    for (int j = 0; j < human.model.dof(); ++j) theta_back[index_in_back[j]] = theta[j];
    const auto expected = fingertipPoses(human.model, theta);
    const auto got = fingertipPoses(back, theta_back);
    for (Finger finger : kAllFingers) {
      const int f = static_cast<int>(finger);
      worst_m = std::max(worst_m, (got[f].translation() - expected[f].translation()).norm());
      EXPECT_LT(rotationDistance(got[f], expected[f]), 1e-9) << fingerName(finger);
    }
  }
  EXPECT_LT(worst_m, 1e-12);
}

TEST(UrdfHand, UrdfdomsCheckerAcceptsWhatWeWrite) {
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "hand.urdf";
  writeFileAtomically(file, handModelUrdf(makeHumanHand({}).model, "human_hand"));
  ASSERT_EQ(std::system("command -v check_urdf > /dev/null"), 0)
      << "check_urdf comes with Debian's liburdfdom-tools (scripts/install-deps installs it)";
  EXPECT_EQ(std::system(("check_urdf " + file.string() + " > /dev/null").c_str()), 0);
}

// A robot finger whose distal joint is coupled to its middle one, as in many robot hands.
TEST(UrdfHand, AMimicJointFollowsItsJointAndSurvivesTheRoundTrip) {
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "finger.urdf";
  writeFileAtomically(
      file,
      "<robot name=\"finger\"><link name=\"palm\"/><link name=\"middle\"/><link name=\"distal\"/><link "
      "name=\"tip\"/>"
      "<joint name=\"pip\" type=\"revolute\"><parent link=\"palm\"/><child link=\"middle\"/>"
      "<origin xyz=\"0 0 0.05\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1.6\" effort=\"1\" "
      "velocity=\"1\"/></joint>"
      "<joint name=\"dip\" type=\"revolute\"><parent link=\"middle\"/><child link=\"distal\"/>"
      "<origin xyz=\"0 0 0.03\"/><axis xyz=\"1 0 0\"/><mimic joint=\"pip\" multiplier=\"0.8\" "
      "offset=\"0.1\"/>"
      "<limit lower=\"0\" upper=\"1.6\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"tip_fixed\" type=\"fixed\"><parent link=\"distal\"/><child link=\"tip\"/>"
      "<origin xyz=\"0 0 0.02\"/></joint></robot>");
  const std::array<std::string, kFingerCount> tips{"tip", "tip", "tip", "tip", "tip"};
  const HandModel finger = readUrdfHand(file, tips);
  ASSERT_EQ(finger.dof(), 2);
  ASSERT_TRUE(finger.joints()[1].mimic);
  EXPECT_EQ(finger.joints()[1].mimic->joint, 0);
  // Whatever theta says for dip, it turns by 0.8 pip + 0.1.
  JointVector theta(2);
  theta << 0.5, 1.3;
  const Transform3 T_wrist_tip = fingertipPoses(finger, theta)[0];
  const double pip = 0.5, dip = 0.8 * 0.5 + 0.1;
  const Vector3 expected(0.0, -0.03 * std::sin(pip) - 0.02 * std::sin(pip + dip),
                         0.05 + 0.03 * std::cos(pip) + 0.02 * std::cos(pip + dip));
  EXPECT_LT((T_wrist_tip.translation() - expected).norm(), 1e-12) << T_wrist_tip.translation().transpose();
  EXPECT_EQ(finger.withMimics(theta)[1], dip);

  writeFileAtomically(folder / "again.urdf", handModelUrdf(finger, "finger"));
  const HandModel again = readUrdfHand(folder / "again.urdf", tips);
  ASSERT_TRUE(again.joints()[1].mimic);
  EXPECT_EQ(again.joints()[1].mimic->multiplier, 0.8);
  EXPECT_EQ(again.joints()[1].mimic->offset_rad, 0.1);
  EXPECT_LT((fingertipPoses(again, theta)[0].translation() - expected).norm(), 1e-12);
}

TEST(UrdfHand, WhatAHandCannotHaveIsNamed) {
  const hx::testing::TemporaryDirectory folder;
  const auto hand = [&](const std::string& joints) {
    std::filesystem::path file = folder / "robot.urdf";
    writeFileAtomically(
        file, "<robot name=\"r\"><link name=\"palm\"/><link name=\"tip\"/><link name=\"tip2\"/>" + joints +
                  "</robot>");
    return file;
  };
  const std::string two_revolute =
      "<joint name=\"a\" type=\"revolute\"><parent link=\"palm\"/><child link=\"tip\"/><axis xyz=\"0 0 1\"/>"
      "<limit lower=\"0\" upper=\"1.5\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"b\" type=\"continuous\"><parent link=\"tip\"/><child link=\"tip2\"/></joint>";
  const std::array<std::string, kFingerCount> tips{"tip", "tip", "tip2", "tip2", "tip2"};
  const HandModel small = readUrdfHand(hand(two_revolute), tips);
  EXPECT_EQ(small.dof(), 2);
  EXPECT_EQ(small.configuration("fist")[0], 1.5);

  const std::string prismatic =
      "<joint name=\"slide\" type=\"prismatic\"><parent link=\"palm\"/><child link=\"tip\"/>"
      "<limit lower=\"0\" upper=\"0.1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"b\" type=\"fixed\"><parent link=\"tip\"/><child link=\"tip2\"/></joint>";
  EXPECT_NE(fileErrorOf([&] { readUrdfHand(hand(prismatic), tips); }).find("the joint 'slide' is prismatic"),
            std::string::npos);
  const std::array<std::string, kFingerCount> wrong_tips{"tip", "nail", "tip2", "tip2", "tip2"};
  EXPECT_NE(fileErrorOf([&] {
              readUrdfHand(hand(two_revolute), wrong_tips);
            }).find("has no link 'nail' for the index fingertip"),
            std::string::npos);
  const std::string mimic =
      "<joint name=\"a\" type=\"revolute\"><parent link=\"palm\"/><child link=\"tip\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"b\" type=\"revolute\"><parent link=\"tip\"/><child link=\"tip2\"/><mimic joint=\"a\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  const std::string mimic_of_nothing =
      "<joint name=\"a\" type=\"revolute\"><parent link=\"palm\"/><child link=\"tip\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"b\" type=\"revolute\"><parent link=\"tip\"/><child link=\"tip2\"/><mimic joint=\"z\"/>"
      "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  EXPECT_NE(
      fileErrorOf([&] { readUrdfHand(hand(mimic_of_nothing), tips); }).find("'b' mimics 'z', which is no"),
      std::string::npos);
  writeFileAtomically(folder / "broken.urdf", "<robot name=\"r\"><link name=\"palm\">");
  EXPECT_NE(fileErrorOf([&] { readUrdfHand(folder / "broken.urdf", tips); }).find("broken.urdf"),
            std::string::npos);
}

// The shipped robot hand: what check_urdf accepts, with its fingertips in its sidecar, 18
// independent joints and a coupled distal joint on each finger.
TEST(UrdfHand, TheShippedRobotHandPassesCheckUrdfAndCouplesItsDistalJoints) {
  const std::filesystem::path file = modelFile("hands/five-finger-robot.urdf");
  ASSERT_EQ(std::system(("check_urdf " + file.string() + " > /dev/null").c_str()), 0);
  const UrdfHand robot = loadUrdfHand(file, readUrdfTips(tipsSidecarPathFor(file)));
  EXPECT_EQ(robot.model.dof(), 22);
  int mimics = 0;
  for (const Joint& joint : robot.model.joints()) mimics += joint.mimic ? 1 : 0;
  EXPECT_EQ(mimics, 4);
  EXPECT_EQ(robot.model.frames()[robot.model.fingertipFrame(Finger::kRing)].name, "rf_tip");
  EXPECT_GE(robot.visuals.size(), 28u) << "every link but the tips' mounts draws something";
  // Bending the index's middle joint by 90 degrees bends its distal joint as much, so the
  // distal phalanx points back along the finger: in closed form.
  JointVector theta = JointVector::Zero(robot.model.dof());
  theta[*robot.model.findJoint("ff_j2")] = std::numbers::pi / 2;
  const Vector3 p_palm_tip = fingertipPoses(robot.model, theta)[1].translation();
  const Vector3 middle_joint(0.033, 0.0, 0.095 + 0.045);
  // Middle phalanx along -y (25 mm), then the distal one turned by 180 degrees: along -z.
  const Vector3 expected = middle_joint + Vector3(0, -0.025, 0) + Vector3(0, 0.006, -0.02);
  EXPECT_LT((p_palm_tip - expected).norm(), 1e-12) << p_palm_tip.transpose();
}

TEST(UrdfHand, UrdfdomsReasonIsNamedWithTheLine) {
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "orphan.urdf";
  writeFileAtomically(
      file,
      "<robot name=\"r\">\n<link name=\"palm\"/>\n<link name=\"tip\"/>\n"
      "<joint name=\"lost\" type=\"revolute\">\n<parent link=\"palm\"/>\n"
      "<child link=\"nowhere\"/>\n<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n"
      "</joint>\n</robot>\n");
  const std::array<std::string, kFingerCount> tips{"tip", "tip", "tip", "tip", "tip"};
  const std::string message = fileErrorOf([&] { readUrdfHand(file, tips); });
  EXPECT_NE(message.find("orphan.urdf:"), std::string::npos) << message;
  EXPECT_NE(message.find("nowhere"), std::string::npos) << message;

  // Two roots: a link that no joint reaches.
  writeFileAtomically(
      file,
      "<robot name=\"r\">\n<link name=\"palm\"/>\n<link name=\"tip\"/>\n<link name=\"stray\"/>\n"
      "<joint name=\"a\" type=\"fixed\"><parent link=\"palm\"/><child link=\"tip\"/></joint>\n"
      "</robot>\n");
  const std::string two_roots = fileErrorOf([&] { readUrdfHand(file, tips); });
  EXPECT_NE(two_roots.find("is not a URDF robot that urdfdom can read: "), std::string::npos) << two_roots;
  EXPECT_NE(two_roots.find("root"), std::string::npos) << two_roots;
}

TEST(UrdfHand, MeshUrisAreFoundAsRosPackagesHoldThem) {
  const std::filesystem::path urdf = "/data/robots/my_hand/urdf/hand.urdf";
  EXPECT_EQ(urdfMeshPath("package://my_hand/meshes/palm.stl", urdf), "/data/robots/my_hand/meshes/palm.stl");
  EXPECT_EQ(urdfMeshPath("package://other/meshes/palm.stl", urdf),
            "/data/robots/my_hand/urdf/meshes/palm.stl");
  EXPECT_EQ(urdfMeshPath("file:///opt/meshes/palm.dae", urdf), "/opt/meshes/palm.dae");
  EXPECT_EQ(urdfMeshPath("../meshes/palm.obj", urdf), "/data/robots/my_hand/urdf/../meshes/palm.obj");
}

TEST(UrdfHand, FingertipListsAndSidecarsSayWhatIsWrong) {
  EXPECT_EQ(parseTipList("a,b,c,d,e")[4], "e");
  EXPECT_THROW(parseTipList("a,b,c,d"), std::invalid_argument);
  EXPECT_EQ(parseTipList("a,b,,d,e")[2], "") << "a hand without a middle finger";
  EXPECT_THROW(parseTipList(",,,,"), std::invalid_argument);
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path sidecar = folder / "hand.tips.yaml";
  writeFileAtomically(sidecar, "fingertips: {thumb: a, index: b, middle: c, ring: d, litle: e}\n");
  const std::string message = fileErrorOf([&] { readUrdfTips(sidecar); });
  EXPECT_NE(message.find("hand.tips.yaml:1"), std::string::npos) << message;
  EXPECT_NE(message.find("little"), std::string::npos) << message;
}

// A gripper with a thumb and two fingers, each a flexing base and a distal joint coupled to it.
std::string threeFingerUrdf() {
  std::string urdf = "<robot name=\"gripper\"><link name=\"palm\"/>";
  const auto finger = [&](const std::string& name, const std::string& xyz, const std::string& rpy) {
    urdf += "<link name=\"" + name + "_proximal\"/><link name=\"" + name + "_distal\"/><link name=\"" + name +
            "_tip\"/>";
    urdf += "<joint name=\"" + name + "_base\" type=\"revolute\"><parent link=\"palm\"/><child link=\"" +
            name + "_proximal\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
            "\"/><axis xyz=\"0 1 0\"/><limit lower=\"0\" upper=\"1.4\" effort=\"1\" velocity=\"1\"/></joint>";
    urdf +=
        "<joint name=\"" + name + "_distal\" type=\"revolute\"><parent link=\"" + name +
        "_proximal\"/><child link=\"" + name +
        "_distal\"/><origin xyz=\"0.05 0 0\"/><axis xyz=\"0 1 0\"/><mimic joint=\"" + name +
        "_base\" multiplier=\"0.8\"/><limit lower=\"0\" upper=\"1.2\" effort=\"1\" velocity=\"1\"/></joint>";
    urdf += "<joint name=\"" + name + "_tip_mount\" type=\"fixed\"><parent link=\"" + name +
            "_distal\"/><child link=\"" + name + "_tip\"/><origin xyz=\"0.03 0 0\"/></joint>";
  };
  finger("thumb", "0.02 0.04 0", "0 0 1.2");
  finger("first", "0.09 0.02 0", "0 0 0");
  finger("second", "0.09 -0.02 0", "0 0 0");
  return urdf + "</robot>";
}

TEST(UrdfHand, AHandWithFewerFingersSaysWhichItLacksAndWorksWithTheOthers) {
  const hx::testing::TemporaryDirectory folder;
  const std::filesystem::path file = folder / "gripper.urdf";
  writeFileAtomically(file, threeFingerUrdf());
  const UrdfHand gripper = loadUrdfHand(file, parseTipList("thumb_tip,first_tip,second_tip,,"));
  const HandModel& model = gripper.model;
  EXPECT_EQ(model.dof(), 6);
  ASSERT_EQ(model.fingers().size(), 3u);
  EXPECT_EQ(model.fingers()[2], Finger::kMiddle);
  EXPECT_FALSE(model.hasFinger(Finger::kRing));
  EXPECT_EQ(missingFingersText(model), "ring, little");

  // The fingers it has move as their joints say; the ones it lacks have no pose to use.
  JointVector theta = JointVector::Zero(model.dof());
  const auto flat = fingertipPoses(model, theta);
  EXPECT_LT((flat[static_cast<int>(Finger::kIndex)].translation() - Vector3(0.17, 0.02, 0)).norm(), 1e-12);
  EXPECT_FALSE(flat[static_cast<int>(Finger::kRing)].matrix().allFinite());
  theta[*model.findJoint("first_base")] = 0.5;
  const Vector3 bent = fingertipPoses(model, theta)[static_cast<int>(Finger::kIndex)].translation();
  // The distal joint follows at 0.8 of the base's angle: 0.05 m at 0.5 rad, 0.03 m at 0.9 rad.
  const Vector3 expected = Vector3(0.09, 0.02, 0) + 0.05 * Vector3(std::cos(0.5), 0, -std::sin(0.5)) +
                           0.03 * Vector3(std::cos(0.9), 0, -std::sin(0.9));
  EXPECT_LT((bent - expected).norm(), 1e-12) << bent.transpose();

  // The band's mount is a rigid transform, along the middle finger it has.
  const Transform3 T_band_wrist = bandMountOf(model);
  EXPECT_TRUE(T_band_wrist.matrix().allFinite());
  EXPECT_TRUE(isRotation(T_band_wrist.linear(), 1e-9));

  // Its sidecar leaves the missing fingers out, says so, and reads back.
  const std::filesystem::path sidecar = tipsSidecarPathFor(file);
  writeFileAtomically(sidecar, urdfTipsText(model));
  EXPECT_NE(urdfTipsText(model).find("it has no ring, little"), std::string::npos) << urdfTipsText(model);
  const std::array<std::string, kFingerCount> read = readUrdfTips(sidecar);
  EXPECT_EQ(read[0], "thumb_tip");
  EXPECT_EQ(read[3], "");
  EXPECT_EQ(read[4], "");
  writeFileAtomically(sidecar, "fingertips: {}\n");
  EXPECT_NE(fileErrorOf([&] { readUrdfTips(sidecar); }).find("expected at least one of thumb"),
            std::string::npos);
  EXPECT_THROW(HandModel(model.frames(), model.joints(), {-1, -1, -1, -1, -1}, model.configurations()),
               std::invalid_argument);
}

}  // namespace
}  // namespace hx::hand
