// SPDX-License-Identifier: MIT
#include "explore/cloud_editor.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace hx::explore {
namespace {

// 60 points on the plane z = 0.02 with 1 mm scatter, and 4 far above it (an outlier group).
ContactCloud cloudWithOutliers() {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.001);
  std::uniform_real_distribution<double> spread(-0.1, 0.1);
  ContactCloud cloud;
  for (int i = 0; i < 60; ++i)
    cloud.append({Vector3(spread(rng), spread(rng), 0.02 + noise(rng)), i % 5, 0.1 * i, 0.9});
  for (int i = 0; i < 4; ++i) cloud.append({Vector3(0.01 * i, 0.0, 0.06), 1, 6.0 + i, 0.9});
  return cloud;
}

const std::vector<std::size_t> kOutliers{60, 61, 62, 63};

TEST(CloudEditor, DeletingTheOutliersRefitsThePlaneAndUndoRestoresItExactly) {
  CloudEditor editor;
  editor.open(cloudWithOutliers(), CloudEditor::Origin::kFile, "outliers.ply");
  const PlaneFit before = editor.plane();
  ASSERT_TRUE(before.valid);
  EXPECT_FALSE(editor.deleteSelection()) << "nothing selected";
  editor.select(kOutliers, false);
  ASSERT_TRUE(editor.deleteSelection());
  EXPECT_TRUE(editor.selection().empty());
  EXPECT_EQ(editor.cloud().keptCount(), 60u);
  EXPECT_LT(editor.plane().sigma_m, 0.0015) << "the plane of the 60 points on it";
  EXPECT_LT(editor.plane().sigma_m, before.sigma_m);
  EXPECT_EQ(editor.plane().signed_distances_m.size(), 60u);
  EXPECT_EQ(editor.undoText(), "Delete 4 points");

  editor.undo();
  EXPECT_EQ(editor.cloud().keptCount(), 64u);
  EXPECT_EQ(editor.plane().sigma_m, before.sigma_m);
  EXPECT_EQ(editor.plane().normal, before.normal);
  EXPECT_EQ(editor.redoText(), "Delete 4 points");
  editor.redo();
  EXPECT_EQ(editor.cloud().keptCount(), 60u);

  // A new step after an undo drops the step undone.
  editor.undo();
  editor.select({0}, false);
  ASSERT_TRUE(editor.deleteSelection());
  EXPECT_FALSE(editor.canRedo());
  EXPECT_EQ(editor.undoText(), "Delete 1 point");
  ASSERT_TRUE(editor.clear());
  EXPECT_EQ(editor.cloud().keptCount(), 0u);
  EXPECT_FALSE(editor.plane().valid);
  EXPECT_FALSE(editor.clear()) << "nothing kept";
  editor.undo();
  editor.undo();
  EXPECT_EQ(editor.cloud().keptCount(), 64u);
  EXPECT_FALSE(editor.canUndo());
  editor.undo();  // nothing to undo: no change
  EXPECT_EQ(editor.cloud().keptCount(), 64u);
}

TEST(CloudEditor, SelectsKeptPointsOnlyEachOnce) {
  CloudEditor editor;
  editor.open(cloudWithOutliers(), CloudEditor::Origin::kFile, "outliers.ply");
  editor.select({5, 3, 5, 1000}, false);
  EXPECT_EQ(editor.selection(), (std::vector<std::size_t>{3, 5})) << "sorted, once, known indices";
  editor.select({4}, true);
  EXPECT_EQ(editor.selection(), (std::vector<std::size_t>{3, 4, 5}));
  ASSERT_TRUE(editor.deleteSelection());
  editor.select({3, 7}, false);
  EXPECT_EQ(editor.selection(), (std::vector<std::size_t>{7})) << "a deleted point cannot be selected";
}

TEST(CloudEditor, RecordsEveryEditOfASessionAndNoneOfAFile) {
  std::vector<std::pair<std::vector<std::size_t>, CloudEdit>> recorded;
  const auto recorder = [&](const std::vector<std::size_t>& indices, CloudEdit edit) {
    recorded.emplace_back(indices, edit);
  };
  CloudEditor editor;
  editor.open(cloudWithOutliers(), CloudEditor::Origin::kFile, "outliers.ply");
  editor.setEditRecorder(recorder);
  editor.select(kOutliers, false);
  editor.deleteSelection();
  EXPECT_TRUE(recorded.empty()) << "a file's cloud is not a session's";

  editor.open({}, CloudEditor::Origin::kSession, "circle");
  EXPECT_FALSE(editor.canUndo()) << "opening starts a new history";
  editor.setEditRecorder(recorder);
  std::vector<ContactPoint> contacts(10);
  for (std::size_t i = 0; i < contacts.size(); ++i) contacts[i].p_world = Vector3(0.01 * double(i), 0.0, 0.0);
  editor.appendContacts({contacts.begin(), contacts.begin() + 6});
  editor.appendContacts(contacts);
  ASSERT_EQ(editor.cloud().size(), 10u) << "only the contacts not yet held are appended";
  EXPECT_EQ(editor.cloud().point(7).p_world, contacts[7].p_world);
  editor.select({2, 7}, false);
  editor.deleteSelection();
  editor.undo();
  editor.redo();
  using Edit = std::pair<std::vector<std::size_t>, CloudEdit>;
  EXPECT_EQ(recorded,
            (std::vector<Edit>{
                {{2, 7}, CloudEdit::kDelete}, {{2, 7}, CloudEdit::kRestore}, {{2, 7}, CloudEdit::kDelete}}));

  // A recorder that fails (a full disk) leaves the edit made and says why.
  editor.setEditRecorder(
      [](const std::vector<std::size_t>&, CloudEdit) { throw std::runtime_error("disk full"); });
  EXPECT_THROW(editor.undo(), std::runtime_error);
  EXPECT_EQ(editor.cloud().keptCount(), 10u);
}

TEST(CloudEditor, ColoursBySideOfThePlaneByFingerAndSelection) {
  CloudEditor editor;
  editor.open(cloudWithOutliers(), CloudEditor::Origin::kFile, "outliers.ply");
  editor.select({61}, false);
  const std::vector<Rgb> by_distance = editor.colours({0, 60, 61}, Colouring::kBySignedDistance);
  const double d0 = editor.plane().signed_distances_m[0];
  EXPECT_EQ(by_distance[0], signedDistanceColour(d0, editor.plane().sigma_m));
  EXPECT_GT(by_distance[1].y(), by_distance[1].x()) << "far above the plane: green";
  EXPECT_EQ(by_distance[2], kSelectedColour);
  const std::vector<Rgb> by_finger = editor.colours({0, 1, 60}, Colouring::kByFinger);
  EXPECT_EQ(by_finger[0], fingerColour(0));
  EXPECT_EQ(by_finger[1], fingerColour(1));
  EXPECT_EQ(by_finger[2], fingerColour(1));
}

TEST(CloudEditor, FitsABoxToASolidObjectAndMeasuresAgainstTheTruth) {
  // The four side faces of a 60 x 40 x 30 mm box centred at the origin, up to its rim.
  ContactCloud cloud;
  for (double z = 0.005; z < 0.0301; z += 0.005) {
    for (double s = -1.0; s <= 1.0; s += 0.25) {
      cloud.append({Vector3(0.03 * s, -0.02, z), 1});
      cloud.append({Vector3(0.03 * s, 0.02, z), 1});
      cloud.append({Vector3(-0.03, 0.02 * s, z), 1});
      cloud.append({Vector3(0.03, 0.02 * s, z), 1});
    }
  }
  cloud.append({Vector3(0.0, 0.0, 0.03), 1});
  CloudEditor editor;
  const std::vector<Segment> truth{{Vector3(-0.03, -0.02, 0.0), Vector3(0.03, -0.02, 0.0)}};
  editor.open(cloud, CloudEditor::Origin::kSession, "box", truth, true);
  ASSERT_TRUE(editor.box().valid);
  EXPECT_NEAR(editor.box().edges_m.z(), 0.03, 0.002);
  ASSERT_TRUE(editor.truthError().has_value());
  editor.open(cloud, CloudEditor::Origin::kFile, "box.ply");
  EXPECT_FALSE(editor.box().valid) << "a file's cloud is not known to be solid";
  EXPECT_FALSE(editor.truthError().has_value());
}

}  // namespace
}  // namespace hx::explore
