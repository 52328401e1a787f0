// SPDX-License-Identifier: MIT
// Under a German locale, as the paper's own lab has it: a Qt application sets the C
// library's numeric locale from the environment, and printf would write "74,01". The window's
// text exports and the wizard's recordings must still read back with the command line's readers.
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "calibration_wizard.h"
#include "core/data_paths.h"
#include "glove/csv_glove.h"
#include "glove/glove_profile.h"
#include "hand/human_hand.h"
#include "io/point_cloud_io.h"
#include "main_window.h"
#include "soqt_setup.h"
#include "support/gui_test_support.h"

namespace hx::gui {
namespace {

class CommaLocale : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_DISPLAY();
    testing::application();
    ensureSoQtInitialized();
    qputenv("XDG_CONFIG_HOME", home_.filePath("config").toUtf8());
    qputenv("XDG_DATA_HOME", home_.filePath("data").toUtf8());
    if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) {
      if (std::getenv("HX_REQUIRE_DISPLAY") != nullptr)
        FAIL() << "no de_DE.UTF-8 locale; scripts/install-deps makes it";
      GTEST_SKIP() << "no de_DE.UTF-8 locale (scripts/install-deps makes it)";
    }
    char probe[16];
    std::snprintf(probe, sizeof probe, "%.1f", 1.5);
    ASSERT_STREQ(probe, "1,5") << "the comma locale is in force, so the test can fail";
  }
  void TearDown() override { std::setlocale(LC_NUMERIC, "C"); }
  QTemporaryDir home_;
};

TEST_F(CommaLocale, TheWindowsTextExportsReadBackWithTheCommandLinesReaders) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> spread(-0.1, 0.1);
  PointCloud cloud;
  for (int i = 0; i < 50; ++i) {
    cloud.positions.emplace_back(spread(rng), spread(rng), 0.01 + 0.001 * spread(rng));
    cloud.scalars["time_s"].push_back(0.125 * i);
  }
  const std::filesystem::path folder = home_.filePath("clouds").toStdString();
  std::filesystem::create_directories(folder);
  io::writePointCloud(cloud, folder / "source.ply");
  MainWindow window;
  window.openCloud(QString::fromStdString((folder / "source.ply").string()));
  ASSERT_EQ(window.cloud().size(), 50u);
  const std::vector<std::pair<std::string, io::CloudWriteOptions>> text_exports = {
      {"export.xyz", {}},
      {"export.csv", {}},
      {"export.ply", {.ascii = true}},
      {"export.pcd", {.ascii = true}}};
  for (const auto& [name, options] : text_exports) {
    ASSERT_TRUE(window.exportCloud(QString::fromStdString((folder / name).string()), options)) << name;
    const PointCloud back = io::readPointCloud(folder / name);
    ASSERT_EQ(back.size(), cloud.size()) << name;
    for (std::size_t i = 0; i < back.size(); ++i) {
      EXPECT_LT((back.positions[i] - cloud.positions[i]).norm(), 1e-8) << name << " point " << i;
    }
  }
  EXPECT_EQ(io::readPointCloud(folder / "export.csv").scalars.at("time_s")[3], 0.375)
      << "a scalar's decimals";
}

TEST_F(CommaLocale, TheWizardsRecordingsReadBackAsTheCommandLineReadsThem) {
  const hand::HumanHand hand = hand::makeHumanHand();
  const glove::GloveProfile profile =
      glove::readGloveProfile(glove::gloveProfilePath("paper-23"), hand.model);
  glove::PoseRecording flat{"flat", {}};
  for (int i = 0; i < 100; ++i) {
    Eigen::VectorXd raw(profile.sensorCount());
    for (int s = 0; s < raw.size(); ++s) raw[s] = 100.25 + 0.5 * s + 0.001 * i;
    flat.raw.push_back(raw);
  }
  CalibrationWizard wizard(profile, hand.model, [](const std::string& pose) {
    return glove::PoseRecording{pose, {}};
  });
  ASSERT_TRUE(wizard.addRecording(flat)) << wizard.message().toStdString();
  const std::filesystem::path folder = home_.filePath("recordings").toStdString();
  wizard.saveRecordings(folder);
  const glove::PoseRecording back = glove::readPoseRecording(folder / "flat.csv", profile, "flat");
  ASSERT_EQ(back.raw.size(), flat.raw.size());
  for (std::size_t i = 0; i < back.raw.size(); ++i) EXPECT_LT((back.raw[i] - flat.raw[i]).norm(), 1e-9) << i;
}

}  // namespace
}  // namespace hx::gui
