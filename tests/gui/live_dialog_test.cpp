// SPDX-License-Identifier: MIT
// Session > Live Devices: what the fields say becomes the live setup, and the fields are
// remembered for the next time the dialog opens.
#include "live_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include "support/gui_test_support.h"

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
    dialog.findChild<QDoubleSpinBox*>("live_hand_length")->setValue(176.0);
    EXPECT_TRUE(defaults.urdf.empty() && defaults.wrist.empty()) << "a person's hand and the band by default";
    dialog.findChild<QLineEdit*>("live_urdf")->setText("/robots/hand.urdf ");
    dialog.findChild<QLineEdit*>("live_wrist")->setText("udp:5006");
    EXPECT_FALSE(defaults.contact_threshold.has_value()) << "switches by default";
    dialog.findChild<QDoubleSpinBox*>("live_contact_threshold")->setValue(0.8);
    const explore::LiveSetup setup = dialog.setup(Method::kPaper);
    EXPECT_EQ(setup.glove, "udp:5005") << "trimmed";
    EXPECT_EQ(setup.glove_profile, "cyberglove-22");
    EXPECT_EQ(setup.cameras, "left.avi,right.avi");
    EXPECT_EQ(setup.frame_rate_hz, 25.0);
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
  EXPECT_DOUBLE_EQ(remembered.hand.length_m, 0.176);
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

}  // namespace
}  // namespace hx::gui
