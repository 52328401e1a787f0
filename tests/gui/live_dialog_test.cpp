// SPDX-License-Identifier: MIT
// Session > Live Devices: what the fields say becomes the live setup, and the fields are
// remembered for the next time the dialog opens.
#include "live_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/data_paths.h"
#include "core/units.h"
#include "sim/stereo_renderer.h"
#include "support/gui_test_support.h"
#include "vision/stereo_calibration.h"

namespace hx::gui {
namespace {

class LiveDialogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_DISPLAY();
    testing::application();
    qputenv("XDG_CONFIG_HOME", home_.filePath("config").toUtf8());
  }
  QTemporaryDir home_;
};

TEST_F(LiveDialogTest, TheFieldsBecomeTheSetupAndAreRememberedOnStart) {
  {
    LiveDialog dialog;
    EXPECT_EQ(dialog.objectName(), "live_dialog");
    EXPECT_EQ(dialog.findChild<QLineEdit*>("live_cameras")->text(), "0,1") << "the default pair";
    const explore::LiveSetup defaults = dialog.setup(Method::kBest);
    EXPECT_EQ(defaults.hand.length_m, explore::LiveSetup{}.hand.length_m) << "0 mm is the model's hand";
    dialog.findChild<QLineEdit*>("live_glove")->setText("  udp:5005 ");
    dialog.findChild<QComboBox*>("live_profile")->setCurrentText("cyberglove-22");
    dialog.findChild<QLineEdit*>("live_cameras")->setText("left.avi,right.avi");
    dialog.findChild<QDoubleSpinBox*>("live_frame_rate")->setValue(25.0);
    EXPECT_TRUE(defaults.band_colours.empty()) << "the band spec's colours by default";
    dialog.findChild<QLineEdit*>("live_band_colours")->setText("/rooms/lab.yaml ");
    dialog.findChild<QDoubleSpinBox*>("live_hand_length")->setValue(176.0);
    EXPECT_TRUE(defaults.urdf.empty() && defaults.wrist.empty()) << "a person's hand and the band by default";
    dialog.findChild<QLineEdit*>("live_urdf")->setText("/robots/hand.urdf ");
    dialog.findChild<QLineEdit*>("live_wrist")->setText("udp:5006");
    EXPECT_FALSE(defaults.contact_threshold.has_value()) << "switches by default";
    dialog.findChild<QDoubleSpinBox*>("live_contact_threshold")->setValue(0.8);
    EXPECT_FALSE(defaults.touch_routine.has_value()) << "no touch routine by default";
    dialog.findChild<QLineEdit*>("live_sheet")->setText("a4");
    dialog.findChild<QSpinBox*>("live_touches")->setValue(24);
    EXPECT_EQ(dialog.findChild<QSpinBox*>("live_closing_touches")->value(),
              explore::LiveSetup::kDefaultClosingTouches);
    dialog.findChild<QSpinBox*>("live_closing_touches")->setValue(8);
    const explore::LiveSetup setup = dialog.setup(Method::kPaper);
    EXPECT_EQ(setup.sheet, "a4");
    ASSERT_TRUE(setup.touch_routine.has_value());
    EXPECT_EQ(setup.touch_routine->touches, 24);
    EXPECT_EQ(setup.touch_routine->closing_touches, 8);
    EXPECT_EQ(setup.glove, "udp:5005") << "trimmed";
    EXPECT_EQ(setup.glove_profile, "cyberglove-22");
    EXPECT_EQ(setup.cameras, "left.avi,right.avi");
    EXPECT_EQ(setup.frame_rate_hz, 25.0);
    EXPECT_EQ(setup.band_colours, "/rooms/lab.yaml");
    EXPECT_DOUBLE_EQ(setup.hand.length_m, 0.176);
    EXPECT_EQ(setup.method, Method::kPaper);
    EXPECT_EQ(setup.urdf, "/robots/hand.urdf");
    EXPECT_EQ(setup.wrist, "udp:5006");
    EXPECT_EQ(setup.contact_threshold, 0.8);
    dialog.findChild<QDialogButtonBox*>("buttons")->button(QDialogButtonBox::Ok)->click();
    EXPECT_EQ(dialog.result(), QDialog::Accepted);
  }
  LiveDialog reopened;
  const explore::LiveSetup remembered = reopened.setup(Method::kBest);
  EXPECT_EQ(remembered.glove, "udp:5005");
  EXPECT_EQ(remembered.glove_profile, "cyberglove-22");
  EXPECT_EQ(remembered.cameras, "left.avi,right.avi");
  EXPECT_EQ(remembered.frame_rate_hz, 25.0);
  EXPECT_EQ(remembered.band_colours, "/rooms/lab.yaml");
  EXPECT_DOUBLE_EQ(remembered.hand.length_m, 0.176);
  ASSERT_TRUE(remembered.touch_routine.has_value());
  EXPECT_EQ(remembered.touch_routine->touches, 24);
  EXPECT_EQ(remembered.touch_routine->closing_touches, 8);
  EXPECT_EQ(remembered.urdf, "/robots/hand.urdf");
  EXPECT_EQ(remembered.wrist, "udp:5006");
  EXPECT_EQ(remembered.contact_threshold, 0.8);
}

TEST_F(LiveDialogTest, CancelRemembersNothing) {
  {
    LiveDialog dialog;
    dialog.findChild<QLineEdit*>("live_glove")->setText("udp:7000");
    dialog.findChild<QDialogButtonBox*>("buttons")->button(QDialogButtonBox::Cancel)->click();
    EXPECT_EQ(dialog.result(), QDialog::Rejected);
  }
  LiveDialog reopened;
  EXPECT_TRUE(reopened.setup(Method::kBest).glove.empty());
}

// Learn, beside the band colours field: pairs from the cameras in a warm, dim room give colours
// that the field then names. With no band in view it writes nothing and says what to do.
TEST_F(LiveDialogTest, LearnTakesTheBandsColoursFromTheCamerasIntoTheField) {
  const QTemporaryDir devices;
  const std::filesystem::path folder = devices.path().toStdString();
  const vision::BandSpec band = vision::readBandSpec(modelFile("wristband/band.yaml"));
  const vision::StereoRig rig = vision::makeParallelRig();
  vision::writeStereoCalibration(rig, folder / "stereo.yaml");
  sim::SceneOptions room;
  room.light_k = 3000.0;
  room.white_balance_k = 6500.0;
  room.exposure_stops = -1.0;
  sim::StereoRenderer renderer(band, rig, room);
  const Transform3 T_left_band = makeTransform(
      Quaternion(Eigen::AngleAxisd(degToRad(-80.0), Vector3::UnitX())), Vector3(0.02, 0.01, 0.7));
  // The band comes into view in the second pair.
  for (int i = 0; i < 3; ++i) {
    const vision::StereoFrame frame =
        renderer.render(Timestamp(), i, i == 0 ? std::nullopt : std::optional<Transform3>(T_left_band));
    cv::imwrite((folder / ("L_000" + std::to_string(i) + ".png")).string(), frame.left);
    cv::imwrite((folder / ("R_000" + std::to_string(i) + ".png")).string(), frame.right);
  }
  LiveDialog dialog;
  const auto* status = dialog.findChild<QLabel*>("live_band_colours_status");
  EXPECT_FALSE(status->isVisibleTo(&dialog));
  dialog.findChild<QLineEdit*>("live_stereo_calibration")
      ->setText(QString::fromStdString((folder / "stereo.yaml").string()));
  dialog.findChild<QLineEdit*>("live_cameras")
      ->setText(
          QString::fromStdString((folder / "L_%04d.png").string() + "," + (folder / "R_%04d.png").string()));
  const std::filesystem::path colours = folder / "room.yaml";
  dialog.findChild<QLineEdit*>("live_band_colours")->setText(QString::fromStdString(colours.string()));
  dialog.findChild<QPushButton*>("live_band_colours_learn")->click();
  EXPECT_TRUE(status->isVisibleTo(&dialog));
  EXPECT_TRUE(status->text().startsWith("Learned from pair")) << status->text().toStdString();
  ASSERT_TRUE(std::filesystem::exists(colours)) << status->text().toStdString();
  const vision::BandColours learned = vision::readBandColours(colours, band);
  EXPECT_LT(learned.yellow.hue_deg, band.colours.yellow.hue_deg - 8.0) << "the warm light's orange";
  EXPECT_EQ(dialog.setup(Method::kBest).band_colours, colours);

  // Only the pair without the band.
  std::filesystem::remove(folder / "L_0001.png");
  std::filesystem::remove(folder / "L_0002.png");
  std::filesystem::remove(colours);
  dialog.findChild<QPushButton*>("live_band_colours_learn")->click();
  EXPECT_TRUE(status->text().startsWith("No colours learned")) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains("show the band to both cameras")) << status->text().toStdString();
  EXPECT_FALSE(std::filesystem::exists(colours));
}

}  // namespace
}  // namespace hx::gui
