// SPDX-License-Identifier: MIT
// The calibration wizard, driven by Qt Test as an operator would, against the command line
// given the same recorded poses.
#include "calibration_wizard.h"

#include <QApplication>
#include <QComboBox>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest/QTest>
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "core/data_paths.h"
#include "glove/csv_glove.h"
#include "glove/glove_profile.h"
#include "glove/simulated_glove.h"
#include "inventor/hand_graph.h"
#include "sim/pose_hold.h"
#include "soqt_setup.h"
#include "support/gui_test_support.h"

namespace hx::gui {
namespace {

using testing::application;

class CalibrationWizardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_DISPLAY();
    application();
    ensureSoQtInitialized();
    qputenv("XDG_CONFIG_HOME", home_.filePath("config").toUtf8());
    loaded_ = std::make_unique<inventor::LoadedHand>(inventor::loadHandModel(modelFile("hand/hand.iv")));
    profile_ = std::make_unique<glove::GloveProfile>(
        glove::readGloveProfile(glove::gloveProfilePath("paper-23"), loaded_->model));
    glove_ =
        std::make_unique<glove::SimulatedGlove>(*profile_, loaded_->model, glove::SimulatedGloveOptions{});
  }
  // The simulated operator, or one whose hand drifts during the hold.
  CalibrationWizard::TakePose operatorWho(bool drifts) {
    return [this, drifts](const std::string& pose) {
      glove::PoseRecording recording = sim::simulatePoseHold(*glove_, loaded_->model, pose, {}, rng_);
      if (drifts) {
        for (std::size_t i = 0; i < recording.raw.size(); ++i)
          recording.raw[i][0] += 80.0 * i / recording.raw.size();
      }
      return recording;
    };
  }
  QTemporaryDir home_;
  std::unique_ptr<inventor::LoadedHand> loaded_;
  std::unique_ptr<glove::GloveProfile> profile_;
  std::unique_ptr<glove::SimulatedGlove> glove_;
  std::mt19937_64 rng_{2};
};

TEST_F(CalibrationWizardTest, ClickedThroughItCalibratesAsTheCommandLineDoesFromTheSamePoses) {
  CalibrationWizard wizard(*profile_, loaded_->model, operatorWho(false));
  wizard.show();
  auto* poses = wizard.findChild<QListWidget*>("poses");
  auto* capture = wizard.findChild<QPushButton*>("capture");
  ASSERT_NE(poses, nullptr);
  ASSERT_NE(capture, nullptr);
  // The operator selects each pose, takes it and clicks Capture.
  for (int row = 0; row < poses->count(); ++row) {
    poses->setCurrentRow(row);
    QTest::mouseClick(capture, Qt::LeftButton);
    EXPECT_TRUE(poses->item(row)->text().contains("samples")) << poses->item(row)->text().toStdString();
  }
  QTest::qWait(300);  // the sensor bars play the last hold
  auto* method = wizard.findChild<QComboBox*>("calibration_method");
  method->setCurrentIndex(method->findData("best"));
  QTest::mouseClick(wizard.findChild<QPushButton*>("calibrate"), Qt::LeftButton);
  ASSERT_TRUE(wizard.calibration().has_value()) << wizard.message().toStdString();
  EXPECT_GT(wizard.findChild<QTableWidget*>("residuals")->rowCount(), 10) << "a residual per joint";

  QTemporaryDir directory;
  const std::filesystem::path folder = directory.path().toStdString();
  wizard.saveCalibration(folder / "window.yaml");
  wizard.saveRecordings(folder / "poses");
  QStringList arguments{
      "glove",    "calibrate", "--profile", "paper-23",
      "--method", "best",      "--out",     QString::fromStdString((folder / "cli.yaml").string())};
  for (const glove::PoseRecording& recording : wizard.recordings()) {
    arguments << "--pose"
              << QString::fromStdString(recording.pose + "=" +
                                        (folder / "poses" / (recording.pose + ".csv")).string());
  }
  QProcess hx;
  hx.start(HX_CLI_BINARY, arguments);
  ASSERT_TRUE(hx.waitForFinished(60000));
  ASSERT_EQ(hx.exitCode(), 0) << hx.readAllStandardError().toStdString();

  const glove::GloveCalibration window = glove::readCalibration(folder / "window.yaml", *profile_);
  const glove::GloveCalibration cli = glove::readCalibration(folder / "cli.yaml", *profile_);
  EXPECT_EQ(window.raw_data_hash, cli.raw_data_hash) << "the same raw data";
  EXPECT_EQ(window.poses, cli.poses);
  EXPECT_LT((window.gain() - cli.gain()).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((window.offset() - cli.offset()).cwiseAbs().maxCoeff(), 1e-9);

  // Loading the file gives the same calibration back.
  CalibrationWizard again(*profile_, loaded_->model, operatorWho(false));
  again.loadCalibration(folder / "cli.yaml");
  ASSERT_TRUE(again.calibration().has_value());
  EXPECT_LT((again.calibration()->gain() - cli.gain()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST_F(CalibrationWizardTest, APoseNotHeldStillIsRejectedAndEachMissingPoseIsNamed) {
  CalibrationWizard wizard(*profile_, loaded_->model, operatorWho(true));
  wizard.show();
  EXPECT_FALSE(wizard.capture("flat"));
  EXPECT_NE(wizard.message().indexOf("not held still"), -1) << wizard.message().toStdString();
  EXPECT_TRUE(wizard.recordings().empty());

  // Each failed attempt names the pose to take next; following it ends in a calibration.
  CalibrationWizard steady(*profile_, loaded_->model, operatorWho(false));
  ASSERT_TRUE(steady.capture("flat"));
  int attempts = 0;
  while (!steady.calibrate(Method::kPaper) && attempts++ < 10) {
    const QString message = steady.message();
    const int at = message.indexOf("record the pose '");
    ASSERT_NE(at, -1) << "the message names no pose to take: " << message.toStdString();
    const QString pose = message.mid(at + 17).section('\'', 0, 0);
    ASSERT_TRUE(steady.capture(pose.toStdString())) << steady.message().toStdString();
  }
  ASSERT_TRUE(steady.calibration().has_value()) << steady.message().toStdString();
  EXPECT_EQ(steady.calibration()->method(), Method::kPaper);
  EXPECT_GT(steady.recordings().size(), 1u);
}

// A glove device (here its CSV recording): the wizard reads each pose from it; a port that is
// not there is named in the wizard, which stays usable.
TEST_F(CalibrationWizardTest, PosesFromAGloveDeviceAndAPortThatIsNotThere) {
  QTemporaryDir directory;
  const std::filesystem::path csv = std::filesystem::path(directory.path().toStdString()) / "flat.csv";
  {
    glove::CsvGloveWriter writer(csv, *profile_);
    const glove::PoseRecording hold = sim::simulatePoseHold(*glove_, loaded_->model, "flat", {}, rng_);
    for (std::size_t i = 0; i < hold.raw.size(); ++i) {
      glove::GloveSample sample;
      sample.time = Timestamp::fromSeconds(0.01 * static_cast<double>(i));
      sample.raw = hold.raw[i];
      writer.write(sample);
    }
    writer.close();
  }
  CalibrationWizard wizard(*profile_, loaded_->model,
                           takePosesFromDevice("csv:" + csv.string(), *profile_, 2.0));
  ASSERT_TRUE(wizard.capture("flat")) << wizard.message().toStdString();
  ASSERT_EQ(wizard.recordings().size(), 1u);
  EXPECT_EQ(wizard.recordings()[0].raw.size(), 100u) << "every sample of the hold";

  CalibrationWizard missing(*profile_, loaded_->model,
                            takePosesFromDevice("cyberglove:/dev/no-such-glove", *profile_));
  EXPECT_FALSE(missing.capture("flat"));
  EXPECT_NE(missing.message().indexOf("/dev/no-such-glove"), -1) << missing.message().toStdString();
  EXPECT_TRUE(missing.recordings().empty());
}

}  // namespace
}  // namespace hx::gui
