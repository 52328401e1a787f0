// SPDX-License-Identifier: MIT
#include "inventor/hand_graph.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "hand/kinematics.h"
#include "inventor/coin.h"
#include "support/coin_pose.h"
#include "support/temporary_directory.h"

namespace hx::inventor {
namespace {

const std::filesystem::path kShippedHand = std::filesystem::path(HX_SOURCE_DIR) / "models/hand/hand.iv";

hand::JointVector randomTheta(const hand::HandModel& model, std::mt19937& rng) {
  hand::JointVector theta(model.dof());
  for (int j = 0; j < model.dof(); ++j) {
    std::uniform_real_distribution<double> within(model.joints()[j].lower_rad, model.joints()[j].upper_rad);
    theta[j] = within(rng);
  }
  return theta;
}

using testing::coinPoseOf;

class TemporaryFolder : public ::testing::Test {
 protected:
  hx::testing::TemporaryDirectory directory_;
  const std::filesystem::path& folder_ = directory_.path();
};

TEST(HandGraph, EigenKinematicsAgreeWithCoinsGetMatrixActionOnRandomConfigurations) {
  const LoadedHand loaded = loadHandModel(kShippedHand);
  HandPoser poser(loaded.graph.get(), loaded.model);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 25; ++trial) {
    const hand::JointVector theta = randomTheta(loaded.model, rng);
    poser.setJointAngles(theta);
    const auto T_wrist_frames = hand::forwardKinematics(loaded.model, theta);
    for (std::size_t i = 0; i < loaded.model.frames().size(); ++i) {
      const Transform3 T_coin = coinPoseOf(loaded.graph.get(), loaded.model.frames()[i].name);
      // Coin computes in single precision: agree to a few micrometres and microradians.
      EXPECT_LT((T_coin.translation() - T_wrist_frames[i].translation()).norm(), 5e-6)
          << loaded.model.frames()[i].name;
      EXPECT_LT(rotationDistance(T_coin, T_wrist_frames[i]), 2e-5) << loaded.model.frames()[i].name;
    }
  }
}

TEST(HandGraph, TheShippedModelIsWhatTheGeneratorWritesForTheDefaultHand) {
  // models/hand/hand.iv is generated (hx hand scale --length-mm 190 --breadth-mm 85); it must
  // not drift from the code.
  const hand::HumanHand human = hand::makeHumanHand();
  EXPECT_EQ(readFile(kShippedHand), toInventorText(makeHandGraph(human).get()));
  EXPECT_EQ(readFile(hand::sidecarPathFor(kShippedHand)),
            hand::sidecarText(human.model, human.dimensions, human.rest_pose, "hand.iv"));
}

TEST(HandGraph, LoadingTheShippedFileGivesTheGeneratedModel) {
  const hand::HumanHand human = hand::makeHumanHand();
  const LoadedHand loaded = loadHandModel(kShippedHand);
  ASSERT_EQ(loaded.model.dof(), 26);
  ASSERT_EQ(loaded.model.frames().size(), human.model.frames().size());
  EXPECT_EQ(loaded.rest_pose, human.rest_pose);
  for (const char* configuration : {"flat", "fist"}) {
    const auto expected = hand::fingertipPoses(human.model, human.model.configuration(configuration));
    const auto loaded_tips = hand::fingertipPoses(loaded.model, loaded.model.configuration(configuration));
    for (int f = 0; f < hand::kFingerCount; ++f) {
      EXPECT_LT((expected[f].translation() - loaded_tips[f].translation()).norm(), 1e-6)
          << configuration << f;
    }
  }
}

TEST(HandGraph, TheDefaultModelsFolderHoldsTheHand) {
  EXPECT_TRUE(std::filesystem::exists(modelFile("hand/hand.iv")));
}

TEST_F(TemporaryFolder, AScaledHandRoundTripsThroughItsFiles) {
  const hand::HumanHand human = hand::makeHumanHand({0.17, 0.075});
  const auto file = folder_ / "small.iv";
  writeHandModel(human, file);
  ASSERT_TRUE(std::filesystem::exists(folder_ / "small.joints.yaml"));
  const LoadedHand loaded = loadHandModel(file);
  std::mt19937 rng(12);
  const hand::JointVector theta = randomTheta(human.model, rng);
  const auto a = hand::fingertipPoses(human.model, theta);
  const auto b = hand::fingertipPoses(loaded.model, theta);
  for (int f = 0; f < hand::kFingerCount; ++f)
    EXPECT_LT((a[f].translation() - b[f].translation()).norm(), 1e-6);
}

TEST_F(TemporaryFolder, ASidecarThatNamesAMissingJointIsRejectedWithTheNodeName) {
  const hand::HumanHand human = hand::makeHumanHand();
  const auto file = folder_ / "hand.iv";
  writeHandModel(human, file);
  std::string iv = readFile(file);
  const std::string joint = "DEF index_pip Transform";
  ASSERT_NE(iv.find(joint), std::string::npos);
  iv.replace(iv.find(joint), joint.size(), "DEF index_pipe Transform");
  writeFileAtomically(file, iv);
  try {
    loadHandModel(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "hand.iv: the sidecar names the joint 'index_pip', but no Transform has that name"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(TemporaryFolder, AMalformedSidecarNamesItsLine) {
  const auto file = folder_ / "hand.iv";
  writeHandModel(hand::makeHumanHand(), file);
  std::string yaml = readFile(hand::sidecarPathFor(file));
  const std::string good = "{name: index_pip, axis: [0, 1, 0]";
  const std::size_t at = yaml.find(good);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, good.size(), "{name: index_pip, axis: [0, 1]");
  const int line = 1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n'));
  writeFileAtomically(hand::sidecarPathFor(file), yaml);
  try {
    loadHandModel(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.location().line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find("expected a list of 3 numbers"), std::string::npos) << e.what();
  }
}

TEST_F(TemporaryFolder, AScaledFrameIsRejected) {
  const auto file = folder_ / "hand.iv";
  writeHandModel(hand::makeHumanHand(), file);
  std::string iv = readFile(file);
  const std::string joint = "DEF ring_dip Transform {";
  ASSERT_NE(iv.find(joint), std::string::npos);
  iv.insert(iv.find(joint) + joint.size(), " scaleFactor 2 2 2 ");
  writeFileAtomically(file, iv);
  try {
    loadHandModel(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("'ring_dip' has a centre or a scale factor"), std::string::npos)
        << e.what();
  }
}

TEST(HandPoser, RejectsAWrongLength) {
  const LoadedHand loaded = loadHandModel(kShippedHand);
  HandPoser poser(loaded.graph.get(), loaded.model);
  EXPECT_THROW(poser.setJointAngles(hand::JointVector::Zero(3)), std::invalid_argument);
}

TEST_F(TemporaryFolder, TheSessionHandOfAModelFileIsTheHumanHandOfItsSize) {
  EXPECT_EQ(openSessionHand({}).dimensions.length_m, hand::makeHumanHand().dimensions.length_m);
  const hand::HumanHand shipped = openSessionHand(kShippedHand);
  EXPECT_EQ(shipped.dimensions.length_m, hand::makeHumanHand().dimensions.length_m);

  // A hand scaled by hx hand scale: the same model a session with that hand size uses, bit for bit.
  const hand::HandDimensions small{0.170, 0.075};
  const auto file = folder_ / "small.iv";
  writeHandModel(hand::makeHumanHand(small), file);
  const hand::HumanHand opened = openSessionHand(file);
  const hand::JointVector fist = opened.model.configuration("fist");
  const auto expected = hand::fingertipPoses(hand::makeHumanHand(small).model, fist);
  const auto found = hand::fingertipPoses(opened.model, fist);
  for (int f = 0; f < hand::kFingerCount; ++f) EXPECT_EQ(found[f].translation(), expected[f].translation());

  // A sidecar that claims another size is not the hand of that size.
  std::string yaml = readFile(hand::sidecarPathFor(file));
  const std::string size = "dimensions_mm: {length: 170, breadth: 75}";
  ASSERT_NE(yaml.find(size), std::string::npos) << yaml;
  yaml.replace(yaml.find(size), size.size(), "dimensions_mm: {length: 190, breadth: 85}");
  writeFileAtomically(hand::sidecarPathFor(file), yaml);
  try {
    openSessionHand(file);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("small.iv: not the human hand of its size (190 x 85 mm): the "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("mm off; sessions use the human hand of a size"), std::string::npos)
        << e.what();
  }

  // One that names no size cannot be matched to a session's hand.
  yaml.replace(yaml.find("dimensions_mm: {length: 190, breadth: 85}\n"),
               std::string("dimensions_mm: {length: 190, breadth: 85}\n").size(), "");
  writeFileAtomically(hand::sidecarPathFor(file), yaml);
  EXPECT_THROW(openSessionHand(file), FileError);
}

}  // namespace
}  // namespace hx::inventor
