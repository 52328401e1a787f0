// SPDX-License-Identifier: MIT
// The live touch routine's panel: the next dot lit where the sheet has it, the finger named,
// each touch made listed with how far it landed, a made dot marked, and at the end the
// calibration's residuals and what it left poorly observed.
#include "touch_routine_panel.h"

#include <QPushButton>
#include <QTableWidget>
#include <gtest/gtest.h>

#include "support/gui_test_support.h"
#include "support/touch_world.h"

namespace hx::gui {
namespace {

using hand::Finger;

explore::ContactPoint contactAt(double t_s, Finger finger, const Vector3& p_world) {
  explore::ContactPoint contact;
  contact.time = Timestamp::fromSeconds(t_s);
  contact.finger = finger;
  contact.p_world = p_world;
  contact.raw = Eigen::VectorXd::Zero(3);
  return contact;
}

// The colour drawn at a dot, as the operator sees it.
QColor colourAtDot(SheetPicture& picture, int dot) {
  const QImage image = picture.grab().toImage();
  return image.pixelColor(picture.dotCentre(dot).toPoint());
}

TEST(TouchRoutinePanel, LightsTheNextDotNamesTheFingerAndListsEachTouch) {
  REQUIRE_DISPLAY();
  testing::application();
  const vision::CalibrationSheet sheet = vision::readCalibrationSheet(vision::calibrationSheetPath("a4"));
  explore::TouchPlanOptions options;
  options.touches = 6;
  const std::vector<explore::TouchPromptPlan> plan = explore::planTouches(sheet, options, 1);
  ASSERT_GT(plan[0].dot, 0);
  ASSERT_GT(plan[1].dot, 0);
  std::vector<calibration::TouchTarget> targets;
  for (const explore::TouchPromptPlan& prompt : plan)
    targets.push_back(explore::touchTarget(prompt, sheet, Transform3::Identity()));
  explore::TouchCollector routine(plan, targets);

  TouchRoutinePanel panel;
  panel.resize(320, 640);
  panel.begin(sheet);
  panel.show();
  panel.showRoutine(routine);
  EXPECT_EQ(panel.prompt(), "Touch 1 of 6: " + QString::fromStdString(explore::describePrompt(plan[0])));
  EXPECT_EQ(colourAtDot(panel.sheetPicture(), plan[0].dot), SheetPicture::kNextColour);
  EXPECT_NE(colourAtDot(panel.sheetPicture(), plan[1].dot), SheetPicture::kNextColour);
  int skips = 0;
  QObject::connect(&panel, &TouchRoutinePanel::skipRequested, [&] { ++skips; });
  ASSERT_TRUE(panel.skipButton().isEnabled());
  panel.skipButton().click();
  EXPECT_EQ(skips, 1);

  // The first touch lands 3 mm beside its dot, in two contacts; then the finger lifts.
  const Vector3 beside = targets[0].p_world + Vector3(0.003, 0.0, 0.0);
  std::vector<explore::ContactPoint> contacts{contactAt(1.00, plan[0].finger, beside),
                                              contactAt(1.01, plan[0].finger, beside)};
  routine.addContacts(contacts, 0, Timestamp::fromSeconds(1.5));
  panel.showRoutine(routine);
  EXPECT_EQ(panel.prompt(), "Touch 2 of 6: " + QString::fromStdString(explore::describePrompt(plan[1])));
  const QTableWidget& table = panel.touchTable();
  ASSERT_EQ(table.rowCount(), 1);
  EXPECT_EQ(table.item(0, 0)->toolTip(), "2 samples");
  EXPECT_EQ(table.item(0, 1)->text(), "3.0") << "mm from its dot";
  EXPECT_EQ(colourAtDot(panel.sheetPicture(), plan[0].dot), SheetPicture::kMadeColour);
  EXPECT_EQ(colourAtDot(panel.sheetPicture(), plan[1].dot), SheetPicture::kNextColour);
  EXPECT_TRUE(
      panel.observed().contains(QString::fromStdString(calibration::fingerInWords(plan[0].finger)) + " 1"))
      << panel.observed().toStdString();

  // Calibrated (here on touches of a simulated person): each touch's residual after and held
  // out, and what is poorly observed.
  testing::TouchWorld world(1);
  const calibration::HandCalibration calibrated =
      calibration::calibrateByTouch(world.model(), world.start(), hand::defaultT_band_wrist(),
                                    world.touches(12, {Finger::kIndex, Finger::kMiddle, Finger::kThumb}));
  panel.showCalibration(calibrated);
  EXPECT_FALSE(panel.skipButton().isEnabled()) << "nothing to skip once calibrated";
  EXPECT_TRUE(panel.prompt().startsWith(
      QString("Calibrated by touch: 12 touches, residual %1 mm").arg(calibrated.residual_mm, 0, 'f', 2)))
      << panel.prompt().toStdString();
  EXPECT_EQ(table.item(0, 2)->text(), QString::number(calibrated.residuals[0].after_mm, 'f', 1));
  EXPECT_EQ(table.item(0, 3)->text(), QString::number(calibrated.residuals[0].heldout_mm, 'f', 1));
  ASSERT_FALSE(calibrated.unobserved.empty()) << "the ring and little fingers were not touched";
  EXPECT_TRUE(panel.observed().contains(QString::fromStdString(calibrated.unobserved.front())));
}

}  // namespace
}  // namespace hx::gui
