// SPDX-License-Identifier: MIT
// The smoke test of the window: under Xvfb, show it, capture it, and check that the 3D
// viewport really rendered: not black, not blank, and not stuck at its initial size.
#include "main_window.h"

#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoPointSet.h>
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QGuiApplication>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPixmap>
#include <QProcess>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QWidget>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "analysis_panel.h"
#include "calibration/hand_calibration_file.h"
#include "core/atomic_file.h"
#include "exploration_runner.h"
#include "glove/calibration.h"
#include "histogram_widget.h"
#include "inventor/model_mesh.h"
#include "io/point_cloud_io.h"
#include "record/session_file.h"
#include "shape_fitter.h"
#include "sim/scenario.h"
#include "sim/simulated_exploration.h"
#include "support/device_tape.h"
#include "support/gui_test_support.h"
#include "support/held_pose_scenario.h"
#include "support/hx_command.h"
#include "support/touch_routine_tape.h"
#include "vision/stereo_rig.h"
#include "window_capture.h"

namespace hx::gui {
namespace {

using testing::application;

void processEventsFor(int milliseconds) {
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < milliseconds) QApplication::processEvents(QEventLoop::AllEvents, 20);
}

// What a person would call "rendered": many distinct colours and few black pixels.
struct ImageStats {
  std::size_t distinct_colours = 0;
  double black_fraction = 0.0;
  double background_fraction = 0.0;
};

ImageStats statsOf(const QImage& image, QRgb background) {
  std::set<QRgb> colours;
  std::size_t black = 0;
  std::size_t same_as_background = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb pixel = image.pixel(x, y) | 0xff000000u;
      colours.insert(pixel);
      if (qRed(pixel) < 8 && qGreen(pixel) < 8 && qBlue(pixel) < 8) ++black;
      if (pixel == (background | 0xff000000u)) ++same_as_background;
    }
  }
  const double total = static_cast<double>(image.width()) * image.height();
  return {colours.size(), black / total, same_as_background / total};
}

template <typename Node>
Node* findNode(SoNode* root) {
  SoSearchAction search;
  search.setType(Node::getClassTypeId());
  search.setInterest(SoSearchAction::FIRST);
  search.apply(root);
  return search.getPath() != nullptr ? static_cast<Node*>(search.getPath()->getTail()) : nullptr;
}

// Each test has its own settings and sessions folder, as a first start would.
class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(home_.isValid());
    qputenv("XDG_CONFIG_HOME", home_.filePath("config").toUtf8());
    qputenv("XDG_DATA_HOME", home_.filePath("data").toUtf8());
    QApplication::setOrganizationName("HapticExplorerTests");
    QApplication::setApplicationName("gui_test");
  }
  QTemporaryDir home_;
};

// Accepts (or clicks the button of that text in) every message box that opens, as a person would.
void answerMessageBoxes(const QString& button_text = QString()) {
  QTimer::singleShot(300, [button_text] {
    for (QWidget* widget : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(widget);
      if (box == nullptr || !box->isVisible()) continue;
      for (QAbstractButton* button : box->buttons()) {
        if (!button_text.isEmpty() && button->text() == button_text) {
          button->click();
          return;
        }
      }
      box->accept();
    }
  });
}

// Runs the window's exploration as fast as it goes until it has `contacts`, then pauses it.
void exploreUntil(MainWindow& window, std::size_t contacts) {
  auto* speed = window.findChild<QComboBox*>("speed");
  speed->setCurrentIndex(speed->findData(0.0));
  emit speed->activated(speed->currentIndex());
  QElapsedTimer waited;
  waited.start();
  while (window.cloud().keptCount() < contacts && waited.elapsed() < 120000 &&
         window.runner().state() == ExplorationRunner::State::kRunning) {
    processEventsFor(100);
  }
  const_cast<ExplorationRunner&>(window.runner()).pause();
  processEventsFor(600);  // the analysis and the views catch up
}

// Runs the window's exploration as fast as it goes to its end.
void exploreToTheEnd(MainWindow& window) { exploreUntil(window, std::numeric_limits<std::size_t>::max()); }

// Pixels that differ between two images of the same size.
long long differingPixels(const QImage& a, const QImage& b) {
  long long count = 0;
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x)
      count += (a.pixel(x, y) & 0xffffff) != (b.pixel(x, y) & 0xffffff) ? 1 : 0;
  }
  return count;
}

long long pixelsNear(const QImage& image, QRgb colour, int tolerance) {
  long long count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      count += std::abs(qRed(p) - qRed(colour)) <= tolerance &&
                       std::abs(qGreen(p) - qGreen(colour)) <= tolerance &&
                       std::abs(qBlue(p) - qBlue(colour)) <= tolerance
                   ? 1
                   : 0;
    }
  }
  return count;
}

TEST_F(MainWindowTest, TheViewportRendersTheSceneAtTheWidgetsFullSize) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1400, 860);
  window.show();
  processEventsFor(1500);

  QWidget* gl = window.viewer()->getGLWidget();
  ASSERT_NE(gl, nullptr);
  EXPECT_GT(gl->width(), 500) << "the GL widget did not grow with the window";
  EXPECT_GT(gl->height(), 300);
  // The docks may still settle the layout by a pixel or two (the camera views get their first
  // images); the viewport must follow the widget, whatever its last size.
  QElapsedTimer settling;
  settling.start();
  while (settling.elapsed() < 10000 &&
         (window.viewer()->getViewportRegion().getWindowSize()[0] != gl->width() ||
          window.viewer()->getViewportRegion().getWindowSize()[1] != gl->height())) {
    QApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  const SbVec2s viewport = window.viewer()->getViewportRegion().getWindowSize();
  EXPECT_EQ(viewport[0], gl->width()) << "the GL viewport is stuck at its initial size";
  EXPECT_EQ(viewport[1], gl->height()) << "the GL viewport is stuck at its initial size";

  const QImage frame = captureViewer(window.viewer());
  ASSERT_FALSE(frame.isNull());
  EXPECT_EQ(frame.size(), gl->size());
  const SbColor background = window.viewer()->getBackgroundColor();
  const QRgb background_rgb = qRgb(static_cast<int>(std::lround(background[0] * 255)),
                                   static_cast<int>(std::lround(background[1] * 255)),
                                   static_cast<int>(std::lround(background[2] * 255)));
  const ImageStats stats = statsOf(frame, background_rgb);
  EXPECT_LT(stats.black_fraction, 0.5) << "the viewport is mostly black";
  EXPECT_GT(stats.distinct_colours, 20u) << "the viewport is blank: the scene was not shaded";
  EXPECT_LT(stats.background_fraction, 0.95) << "the viewport shows only its background";
  EXPECT_GT(stats.background_fraction, 0.01) << "the viewport shows no background at all";
}

TEST_F(MainWindowTest, ASimulatedExplorationGrowsThePointSetInTheView) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(900, 600);
  window.show();
  window.startSimulation("circle");
  ASSERT_NE(window.exploration(), nullptr);
  // The session runs at the cameras' pace; wait for it (a sanitizer build is slow) but not forever.
  QElapsedTimer waited;
  waited.start();
  while (window.exploration()->session().contacts().size() <= 50 && waited.elapsed() < 60000)
    processEventsFor(200);
  processEventsFor(200);
  const std::size_t contacts = window.exploration()->session().contacts().size();
  EXPECT_GT(contacts, 50u) << "the index fingertip touched the circle for a while";
  SoNode* cloud = SoNode::getByName("contact_points");
  ASSERT_NE(cloud, nullptr);
  auto* points = findNode<SoPointSet>(cloud);
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(static_cast<std::size_t>(points->numPoints.getValue()), window.cloud().keptCount())
      << "every contact is shown";
  EXPECT_EQ(window.cloud().size(), window.exploration()->session().contacts().size());
  // The camera views show the images the tracker sees.
  for (const char* name : {"left_camera", "right_camera"}) {
    auto* label = window.findChild<QLabel*>(name);
    ASSERT_NE(label, nullptr) << name;
    ASSERT_FALSE(label->pixmap(Qt::ReturnByValue).isNull()) << name;
    EXPECT_GT(label->pixmap(Qt::ReturnByValue).width(), 100) << name;
  }
  // The best method calibrated by touch: Session > Calibration by Touch shows every touch
  // and saves the hand calibration that live sessions load.
  const calibration::HandCalibration* by_touch = window.exploration()->handCalibration();
  ASSERT_NE(by_touch, nullptr);
  HandCalibrationDialog* dialog = window.showTouchCalibration();
  ASSERT_NE(dialog, nullptr);
  auto* table = dialog->findChild<QTableWidget*>("touches");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->rowCount(), by_touch->touches);
  auto* chart = dialog->findChild<TouchResidualChart*>("chart");
  ASSERT_NE(chart, nullptr);
  EXPECT_GE(chart->scale_mm(), by_touch->residual_mm);
  EXPECT_NE(dialog->findChild<QLabel*>("summary")->text().indexOf(QString::number(by_touch->touches)), -1);
  const QTemporaryDir folder;
  const std::filesystem::path file = folder.filePath("hand-calibration.yaml").toStdString();
  ASSERT_TRUE(dialog->save(QString::fromStdString(file.string())));
  EXPECT_EQ(calibration::readHandCalibration(file, window.exploration()->calibration().profile(),
                                             window.exploration()->session().model())
                .touches,
            by_touch->touches);
  dialog->close();
}

// Stopped, a simulated session is closed: the operator touches the sheet again, and the
// calibration solved again from all the touches moves every contact. The view shows them
// where they moved to.
TEST_F(MainWindowTest, AStoppedSessionIsClosedByTouchesAndTheViewShowsWhereItsContactsMoved) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(900, 600);
  window.show();
  window.startSimulation("circle");
  ASSERT_NE(window.exploration(), nullptr);
  QElapsedTimer waited;
  waited.start();
  while (window.exploration()->session().contacts().size() <= 50 && waited.elapsed() < 60000)
    processEventsFor(200);
  auto* stop = window.findChild<QAction*>("action_stop");
  ASSERT_NE(stop, nullptr);
  stop->trigger();
  processEventsFor(200);
  EXPECT_EQ(window.runner().state(), ExplorationRunner::State::kFinished);
  const explore::Exploration& exploration = *window.exploration();
  EXPECT_GT(exploration.closing().touches, 0);
  ASSERT_TRUE(exploration.session().closedAt());
  const std::vector<explore::ContactPoint>& contacts = exploration.session().contacts();
  ASSERT_EQ(window.cloud().size(), contacts.size());
  for (std::size_t i = 0; i < contacts.size(); ++i)
    ASSERT_EQ(window.cloud().point(i).p_world, contacts[i].p_world) << i;
}

// A 1366 x 768 laptop: the screen less a panel (32 px) and a title bar (30 px). The window
// with all its docks fits, its status bar and the 3D view are inside it, and the camera
// images shrink with their dock.
TEST_F(MainWindowTest, TheWindowAndItsDocksFitALaptopScreen) {
  REQUIRE_DISPLAY();
  application();
  constexpr int kWidth = 1366, kHeight = 768 - 32 - 30;
  MainWindow window;
  const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
  EXPECT_LE(window.width(), screen.width()) << "the first size is larger than the screen";
  EXPECT_LE(window.height(), screen.height()) << "the first size is larger than the screen";
  const QSize minimum = window.minimumSizeHint().expandedTo(window.minimumSize());
  EXPECT_LE(minimum.width(), kWidth);
  EXPECT_LE(minimum.height(), kHeight);
  window.resize(kWidth, kHeight);
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  QElapsedTimer waited;
  waited.start();
  while (window.exploration()->session().contacts().size() < 10 && waited.elapsed() < 60000)
    processEventsFor(200);
  processEventsFor(300);
  EXPECT_LE(window.width(), kWidth) << "a minimum size pushed the window past the screen";
  EXPECT_LE(window.height(), kHeight) << "a minimum size pushed the window past the screen";
  const QRect inside = window.rect();
  EXPECT_TRUE(inside.contains(window.statusBar()->geometry())) << "the status bar is off the window";
  QWidget* gl = window.viewer()->getGLWidget();
  EXPECT_TRUE(inside.contains(QRect(gl->mapTo(&window, QPoint(0, 0)), gl->size()))) << "the 3D view is cut";
  for (const char* name : {"left_camera", "right_camera"}) {
    auto* label = window.findChild<QLabel*>(name);
    ASSERT_NE(label, nullptr) << name;
    EXPECT_TRUE(inside.contains(QRect(label->mapTo(&window, QPoint(0, 0)), label->size())))
        << name << " is cut by the window's edge";
    const QPixmap picture = label->pixmap(Qt::ReturnByValue);
    ASSERT_FALSE(picture.isNull()) << name;
    EXPECT_LE(picture.width(), label->width()) << name << ": the image does not scale with its dock";
    EXPECT_LE(picture.height(), label->height()) << name;
  }
  // The 3D view is the widest part of the window, and stays so when the tracker says at length
  // why it lost the band.
  auto* cameras = window.findChild<QDockWidget*>("cameras");
  ASSERT_NE(cameras, nullptr);
  EXPECT_GT(gl->width(), cameras->width());
  const int cameras_width = cameras->width();
  window.findChild<QLabel*>("tracker_state")
      ->setText(
          "tracker: <b>lost</b> (fewer than 3 markers are seen in both images, and the band's last pose "
          "is too old to predict it from: bring the wristband back into both cameras' view)");
  processEventsFor(300);
  EXPECT_EQ(cameras->width(), cameras_width) << "a long tracker message widened the cameras' dock";
}

TEST_F(MainWindowTest, AnUnknownScenarioLeavesTheWindowUsable) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  answerMessageBoxes();
  window.startSimulation("no-such-scenario");
  EXPECT_EQ(window.exploration(), nullptr);
}

TEST_F(MainWindowTest, TheScreenshotOptionWritesTheWholeWindowWithItsGlContent) {
  REQUIRE_DISPLAY();
  QTemporaryDir directory;
  ASSERT_TRUE(directory.isValid());
  const QString file = directory.filePath("window.png");
  QProcess app;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("XDG_CONFIG_HOME", directory.path());  // fresh settings, default geometry
  app.setProcessEnvironment(environment);
  // The held poses alone: the touch routine is not what this tests, and under the sanitizers
  // beside another test it alone can take most of a minute.
  app.start(HX_GUI_BINARY,
            {"--scenario", QString::fromStdString(testing::heldPoseScenario("circle").string()),
             "--screenshot", file, "--quit-after", "2"});
  ASSERT_TRUE(app.waitForFinished(120000)) << "haptic-explorer did not exit";
  EXPECT_EQ(app.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(app.exitCode(), 0) << app.readAllStandardError().toStdString();

  const QImage image(file);
  ASSERT_FALSE(image.isNull()) << "no PNG was written";
  EXPECT_GE(image.width(), 800);
  EXPECT_GE(image.height(), 500);
  // The middle of the window is the 3D view; it must show the shaded scene, not black.
  const QImage centre =
      image.copy(image.width() / 4, image.height() / 4, image.width() / 2, image.height() / 2);
  const ImageStats stats = statsOf(centre, qRgb(0, 0, 0));
  EXPECT_LT(stats.black_fraction, 0.5);
  EXPECT_GT(stats.distinct_colours, 20u);
}

TEST_F(MainWindowTest, WhatIsOnTheXScreenMatchesTheCapture) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(900, 600);
  window.move(0, 0);
  window.show();
  processEventsFor(1500);

  // xwd reads the X server's own framebuffer: an independent check of what is on screen.
  QTemporaryDir directory;
  const QString file = directory.filePath("screen.png");
  QProcess shell;
  shell.start("sh", {"-c", "xwd -root -silent | convert xwd:- " + file});
  ASSERT_TRUE(shell.waitForFinished(30000));
  ASSERT_EQ(shell.exitCode(), 0) << shell.readAllStandardError().toStdString();
  const QImage screen(file);
  ASSERT_FALSE(screen.isNull());

  QWidget* gl = window.viewer()->getGLWidget();
  const QPoint origin = gl->mapToGlobal(QPoint(0, 0));
  const QImage on_screen = screen.copy(QRect(origin, gl->size()));
  const QImage captured = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(on_screen.size(), captured.size());
  const ImageStats stats = statsOf(on_screen, qRgb(0, 0, 0));
  EXPECT_LT(stats.black_fraction, 0.5) << "the X screen shows a black viewport";
  EXPECT_GT(stats.distinct_colours, 20u);

  long long differing = 0;
  for (int y = 0; y < captured.height(); ++y) {
    for (int x = 0; x < captured.width(); ++x) {
      const QRgb a = on_screen.pixel(x, y);
      const QRgb b = captured.pixel(x, y);
      if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) >
          24) {
        ++differing;
      }
    }
  }
  EXPECT_LT(static_cast<double>(differing) / (captured.width() * captured.height()), 0.05)
      << "the read-back GL frame differs from the screen";
}

TEST_F(MainWindowTest, TheCircleShowsTheHandThePointsThePlaneAndBothCameraViewsWithMasks) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1400, 860);
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  ASSERT_NE(window.exploration(), nullptr);
  exploreUntil(window, 300);
  ASSERT_GE(window.cloud().keptCount(), 300u);
  ASSERT_TRUE(window.plane().valid);

  // Each layer of the 3D view is there: hiding it changes the pixels it covers.
  const QImage all = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  const std::pair<MainWindow::Layer, long long> layers[] = {
      {MainWindow::Layer::kHand, 2000}, {MainWindow::Layer::kPoints, 300}, {MainWindow::Layer::kPlane, 600}};
  for (const auto& [layer, least] : layers) {
    window.setLayerVisible(layer, false);
    const QImage without = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
    window.setLayerVisible(layer, true);
    EXPECT_GT(differingPixels(all, without), least)
        << "layer " << static_cast<int>(layer) << " shows too little";
  }
  // The points are coloured by their side of the plane: both red and green are on screen.
  EXPECT_GT(pixelsNear(all, qRgb(242, 26, 20), 60) + pixelsNear(all, qRgb(26, 217, 51), 60), 100);

  // Both camera views show the images with the three masks painted in.
  const QImage shot = window.capture();
  for (const char* name : {"left_camera", "right_camera"}) {
    auto* label = window.findChild<QLabel*>(name);
    ASSERT_NE(label, nullptr);
    const QImage view = shot.copy(QRect(label->mapTo(&window, QPoint(0, 0)), label->size()));
    EXPECT_GT(pixelsNear(view, qRgb(255, 230, 0), 12), 200) << name << ": no yellow band mask";
    EXPECT_GT(pixelsNear(view, qRgb(255, 0, 0), 12), 20) << name << ": no red marker mask";
    EXPECT_GT(pixelsNear(view, qRgb(0, 255, 0), 12), 5) << name << ": no green marker mask";
  }
  auto* state = window.findChild<QLabel*>("tracker_state");
  ASSERT_NE(state, nullptr);
  EXPECT_TRUE(state->text().contains("tracking") || state->text().contains("initialized"))
      << state->text().toStdString();
  EXPECT_TRUE(window.findChild<QLabel*>("status_contacts")
                  ->text()
                  .startsWith(QString::number(window.cloud().keptCount())));
  // The simulated person, as drawn: the same figures report.json gives.
  const QString person = window.findChild<QLabel*>("status_person")->text();
  const explore::ExplorationTruth::Person& drawn = window.exploration()->truth()->person;
  EXPECT_TRUE(person.contains(QString::number(drawn.band_offset_mm, 'f', 1) + " mm")) << person.toStdString();
}

// A robot's session draws the robot's hand from its URDF in the human model's place, says
// which robot explores, and the next person's session brings the human model back.
TEST_F(MainWindowTest, ARobotSessionDrawsTheRobotHandAndSaysSo) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1400, 860);
  window.show();
  window.startSimulation("robot-circle");
  ASSERT_NE(window.exploration(), nullptr);
  ASSERT_NE(window.exploration()->robotHand(), nullptr);
  exploreUntil(window, 100);
  const QImage all = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kHand, false);
  const QImage without = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kHand, true);
  EXPECT_GT(differingPixels(all, without), 500) << "the robot hand shows too little";
  EXPECT_EQ(window.findChild<QLabel*>("title_person")->text(), "Robot");
  EXPECT_EQ(window.findChild<QLabel*>("title_glove")->text(), "Encoders");
  EXPECT_TRUE(window.findChild<QLabel*>("status_person")->text().contains("five-finger-robot.urdf"));

  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  ASSERT_NE(window.exploration(), nullptr);
  EXPECT_EQ(window.exploration()->robotHand(), nullptr);
  exploreUntil(window, 10);
  EXPECT_EQ(window.findChild<QLabel*>("title_person")->text(), "Person");
}

TEST_F(MainWindowTest, ExportFromTheWindowIsReadByTheCommandLine) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  exploreUntil(window, 150);
  QTemporaryDir directory;
  for (const char* name : {"cloud.ply", "cloud.pcd", "cloud.xyz", "cloud.csv"}) {
    const QString file = directory.filePath(name);
    ASSERT_TRUE(window.exportCloud(file)) << name;
    QProcess hx;
    hx.start(HX_CLI_BINARY, {"analyze", file, "--json"});
    ASSERT_TRUE(hx.waitForFinished(60000));
    ASSERT_EQ(hx.exitCode(), 0) << hx.readAllStandardError().toStdString();
    const QJsonObject report = QJsonDocument::fromJson(hx.readAllStandardOutput()).object();
    EXPECT_EQ(report["points"].toInt(), static_cast<int>(window.cloud().keptCount())) << name;
    EXPECT_NEAR(report["plane"].toObject()["sigma_mm"].toDouble(), window.plane().sigma_m * 1e3, 2e-3)
        << name;
  }
  // A failed export leaves what was there untouched.
  const QString existing = directory.filePath("cloud.ply");
  const QByteArray before = [&] {
    QFile f(existing);
    f.open(QIODevice::ReadOnly);
    return f.readAll();
  }();
  answerMessageBoxes();
  EXPECT_FALSE(window.exportCloud(directory.filePath("no-such-folder/cloud.ply")));
  QFile after(existing);
  ASSERT_TRUE(after.open(QIODevice::ReadOnly));
  EXPECT_EQ(after.readAll(), before);
}

// The export dialog's filters choose the form as well as the format: PLY and PCD binary or as
// text, PCD also LZF-compressed as PCL writes it. Each file reads back whole, and the dialog
// opens on the filter chosen last.
TEST_F(MainWindowTest, TheExportDialogsFiltersChooseBinaryTextOrCompressed) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  exploreUntil(window, 60);
  QTemporaryDir directory;
  struct Export {
    QString filter, name;
    std::string header;
  };
  const std::vector<Export> exports = {
      {"PLY (*.ply)", "binary.ply", "format binary_little_endian"},
      {"PLY, text (*.ply)", "text.ply", "format ascii"},
      {"PCD (*.pcd)", "binary.pcd", "DATA binary\n"},
      {"PCD, compressed (*.pcd)", "compressed.pcd", "DATA binary_compressed\n"},
      {"PCD, text (*.pcd)", "text.pcd", "DATA ascii\n"},
  };
  auto* action = window.findChild<QAction*>("action_export_cloud");
  ASSERT_NE(action, nullptr);
  QString previous_filter;
  for (const Export& e : exports) {
    const QString file = directory.filePath(e.name);
    QString opened_on;
    // The dialog takes a moment to build its first time: look for it until it is there.
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
      for (QWidget* widget : QApplication::topLevelWidgets()) {
        auto* dialog = qobject_cast<QFileDialog*>(widget);
        if (dialog == nullptr || !dialog->isVisible()) continue;
        poll.stop();
        opened_on = dialog->selectedNameFilter();
        dialog->selectNameFilter(e.filter);
        dialog->setDirectory(directory.path());
        // Typed, as a person does; selectFile() leaves a file that does not exist yet unnamed.
        dialog->findChild<QLineEdit*>("fileNameEdit")->setText(e.name);
        QMetaObject::invokeMethod(dialog, "accept");  // Save, with the dialog's own checks
      }
    });
    poll.start(100);
    action->trigger();
    if (!previous_filter.isEmpty()) {
      EXPECT_EQ(opened_on.toStdString(), previous_filter.toStdString())
          << "the dialog opens on the filter last chosen";
    }
    previous_filter = e.filter;
    QFile written(file);
    ASSERT_TRUE(written.open(QIODevice::ReadOnly)) << e.name.toStdString() << ": the dialog did not export";
    const std::string head = written.read(400).toStdString();
    EXPECT_NE(head.find(e.header), std::string::npos) << e.name.toStdString() << " begins:\n" << head;
    EXPECT_EQ(io::readPointCloud(file.toStdString()).size(), window.cloud().keptCount())
        << e.name.toStdString();
  }
}

// A solid's superquadrics are refitted on a worker thread as the contacts arrive, drawn over
// the points, listed in the analysis panel and exported as JSON, PLY and Inventor files.
TEST_F(MainWindowTest, ASolidsShapeIsFittedWhileItIsExploredDrawnListedAndExported) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1400, 860);
  window.show();
  window.startSimulation("sphere");
  ASSERT_NE(window.exploration(), nullptr);
  exploreUntil(window, 400);
  // The refit runs beside the window: the call that asked for it has returned, and the
  // window goes on drawing until the shape arrives.
  QElapsedTimer waited;
  waited.start();
  while ((window.inspector().fitting() || !window.inspector().shape()) && waited.elapsed() < 120000)
    processEventsFor(100);
  const std::optional<FittedShape>& shape = window.inspector().shape();
  ASSERT_TRUE(shape && shape->fit) << (shape ? shape->error.toStdString() : "no shape");
  EXPECT_EQ(shape->fit->kind, shape::ShapeKind::kSuperquadrics);
  EXPECT_EQ(shape->points, window.cloud().keptCount());
  // Measured against the true ball, of which the first ring covers a little at most (its
  // person's bones and band, not yet calibrated, put the contacts a centimetre or two off).
  ASSERT_TRUE(shape->truth_errors);
  EXPECT_TRUE(std::isfinite(shape->truth_errors->chamfer_m));
  EXPECT_GT(shape->truth_errors->chamfer_m, 0.0);
  EXPECT_GE(shape->truth_errors->coverage, 0.0);
  EXPECT_LT(shape->truth_errors->coverage, 0.5);

  auto* parts = window.findChild<QTreeWidget*>("shape_parts");
  ASSERT_NE(parts, nullptr);
  EXPECT_EQ(parts->topLevelItemCount(), static_cast<int>(shape->fit->primitives.size()));
  const QString summary = window.findChild<QLabel*>("analysis_shape")->text();
  EXPECT_TRUE(summary.contains("superquadrics") && summary.contains("Chamfer")) << summary.toStdString();
  // The histogram is of the distances to the shape, every point in it.
  auto* histogram = window.findChild<HistogramWidget*>("histogram");
  EXPECT_EQ(std::accumulate(histogram->counts().begin(), histogram->counts().end(), 0),
            static_cast<int>(shape->points));
  EXPECT_TRUE(window.findChild<QLabel*>("histogram_title")->text().contains("shape"));

  // The translucent shape covers the sphere's points: hiding it changes what they show.
  EXPECT_EQ(window.inspector().shapeGraph().partCount(), shape->fit->primitives.size());
  const QImage all = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kShape, false);
  const QImage without = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kShape, true);
  EXPECT_GT(differingPixels(all, without), 500);

  QTemporaryDir directory;
  ASSERT_TRUE(window.exportShape(directory.filePath("shape.json")));
  QFile json(directory.filePath("shape.json"));
  ASSERT_TRUE(json.open(QIODevice::ReadOnly));
  const QJsonObject exported = QJsonDocument::fromJson(json.readAll()).object();
  EXPECT_EQ(exported["shape"].toString(), "superquadrics");
  EXPECT_EQ(exported["primitives"].toArray().size(), static_cast<int>(shape->fit->primitives.size()));
  EXPECT_EQ(exported["points"].toInt(), static_cast<int>(shape->points));
  const TriangleMesh surface = shape->fit->surface();
  ASSERT_TRUE(window.exportShape(directory.filePath("shape.iv")));
  EXPECT_EQ(inventor::readModelMesh(directory.filePath("shape.iv").toStdString()).triangles.size(),
            surface.triangles.size());
  ASSERT_TRUE(window.exportShape(directory.filePath("shape.ply")));
  EXPECT_EQ(io::readPointCloud(directory.filePath("shape.ply").toStdString()).size(),
            surface.vertices.size());
  answerMessageBoxes();
  EXPECT_FALSE(window.exportShape(directory.filePath("shape.stl")));

  // None asked for: the shape goes, and the list with it.
  window.findChild<QComboBox*>("shape_kind")
      ->setCurrentIndex(static_cast<int>(AnalysisPanel::ShapeChoice::kNone));
  EXPECT_FALSE(window.inspector().shape());
  EXPECT_EQ(window.inspector().shapeGraph().partCount(), 0u);
  EXPECT_EQ(parts->topLevelItemCount(), 0);
  EXPECT_TRUE(window.findChild<QLabel*>("histogram_title")->text().contains("plane"));
}

TEST_F(MainWindowTest, PickSelectDeleteAndUndoAreRecordedInTheSession) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1200, 800);
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  exploreUntil(window, 200);
  const std::filesystem::path session = window.runner().sessionFile();
  ASSERT_FALSE(session.empty()) << "the window records its sessions";
  const std::size_t total = window.cloud().size();

  // Picking at a point's projection picks that point.
  const SbVec2s size = window.viewer()->getViewportRegion().getWindowSize();
  const SbViewVolume view =
      window.viewer()->getCamera()->getViewVolume(static_cast<float>(size[0]) / size[1]);
  const Vector3 target = window.cloud().point(total / 2).p_world;
  SbVec3f screen;
  view.projectToScreen(
      SbVec3f(static_cast<float>(target.x()), static_cast<float>(target.y()), static_cast<float>(target.z())),
      screen);
  window.inspector().selectNear(SbVec2f(screen[0], screen[1]));
  ASSERT_EQ(window.editor().selection().size(), 1u);
  EXPECT_LT((window.cloud().point(window.editor().selection()[0]).p_world - target).norm(), 0.002)
      << "the picked point lies under the cursor";
  EXPECT_NE(window.findChild<QLabel*>("analysis_picked")->text().indexOf("finger index"), -1)
      << window.findChild<QLabel*>("analysis_picked")->text().toStdString();

  // The screen left of the points' median: about half of them, whatever the view (a region
  // left of one point's projection could hold all but one, and a plane needs three).
  std::vector<float> screen_x;
  for (std::size_t i = 0; i < total; ++i) {
    const Vector3& p = window.cloud().point(i).p_world;
    SbVec3f projected;
    view.projectToScreen(
        SbVec3f(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), projected);
    screen_x.push_back(projected[0]);
  }
  std::nth_element(screen_x.begin(), screen_x.begin() + static_cast<std::ptrdiff_t>(total / 2),
                   screen_x.end());
  window.inspector().selectRegion(SbBox2f(0.0f, 0.0f, screen_x[total / 2], 1.0f), false);
  const std::size_t selected = window.editor().selection().size();
  ASSERT_GT(selected, 0u);
  ASSERT_GE(total - selected, 3u);
  const double sigma_before = window.plane().sigma_m;
  window.inspector().deleteSelection();
  EXPECT_EQ(window.cloud().keptCount(), total - selected);
  EXPECT_EQ(record::readSessionInfo(session).deleted, static_cast<long long>(selected))
      << "the deletion is recorded";
  EXPECT_EQ(window.plane().signed_distances_m.size(), total - selected)
      << "the plane is fitted to the kept points";
  window.inspector().edit(&explore::CloudEditor::undo);
  EXPECT_EQ(window.cloud().keptCount(), total);
  EXPECT_EQ(record::readSessionInfo(session).deleted, 0) << "the undo is recorded";
  EXPECT_NEAR(window.plane().sigma_m, sigma_before, 1e-12);
  window.inspector().edit(&explore::CloudEditor::redo);
  EXPECT_EQ(window.cloud().keptCount(), total - selected);
  window.inspector().edit(&explore::CloudEditor::undo);
}

// A cloud whose points carry covariances, opened from a file: on request, each point's 95 %
// ellipsoid is drawn around it.
TEST_F(MainWindowTest, EachPointsUncertaintyIsDrawnOnRequest) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1200, 800);
  window.show();
  processEventsFor(1500);
  explore::ContactCloud cloud;
  for (int i = 0; i < 40; ++i) {
    Matrix3 covariance = Vector3(36e-6, 16e-6, 64e-6).asDiagonal();  // sd 6, 4 and 8 mm
    const int row = i / 8, column = i % 8;
    cloud.append({Vector3(0.04 * column, 0.04 * row, 0.0), 1, 0.1 * i, 0.9, covariance});
  }
  QTemporaryDir directory;
  io::writePointCloud(cloud.exportCloud(), directory.filePath("uncertain.ply").toStdString());
  window.openCloud(directory.filePath("uncertain.ply"));
  ASSERT_EQ(window.cloud().size(), 40u);
  ASSERT_TRUE(window.cloud().point(0).covariance);
  window.setLayerVisible(MainWindow::Layer::kUncertainty, false);
  window.viewer()->viewAll();
  processEventsFor(300);
  const QImage without = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kUncertainty, true);
  const QImage with = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  const long long drawn = differingPixels(without, with);
  EXPECT_GT(drawn, 1000) << "no ellipsoids drawn";
  window.setLayerVisible(MainWindow::Layer::kUncertainty, false);
  // Hiding them gives the view back (but for a pixel or two of the renderer's own).
  EXPECT_LT(differingPixels(without, captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32)),
            drawn / 100);
}

// A solid's session says where to touch next: anywhere at first, then at a marker beside
// what is known, over the touched surface coloured by how sure it is. A printout's has no guide.
TEST_F(MainWindowTest, WhereToTouchNextIsShownForASolid) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1400, 860);
  window.show();
  window.startSimulation("mug");
  ASSERT_NE(window.exploration(), nullptr);
  ASSERT_NE(window.guidance(), nullptr);
  EXPECT_EQ(window.guidance()->kind, explore::TouchAdvice::Kind::kAnywhere);
  auto* label = window.findChild<QLabel*>("guidance");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->text(), "Touch the object anywhere");
  EXPECT_FALSE(window.guidanceGraph().markerShown());
  exploreUntil(window, 300);
  // Paused, the guide is asked once more when the session finishes; here the last advance did.
  const_cast<ExplorationRunner&>(window.runner()).resume();
  processEventsFor(1200);
  const_cast<ExplorationRunner&>(window.runner()).pause();
  processEventsFor(300);
  ASSERT_EQ(window.guidance()->kind, explore::TouchAdvice::Kind::kHere) << window.guidance()->text;
  EXPECT_TRUE(window.guidanceGraph().markerShown());
  EXPECT_GT(window.guidanceGraph().knownTriangles(), 0u);
  EXPECT_GT(window.guidanceGraph().unknownTriangles(), 0u);
  EXPECT_TRUE(label->text().contains("marker")) << label->text().toStdString();
  EXPECT_TRUE(label->isVisible());

  // A looser tolerance counts more of the surface known, at once, and is kept.
  auto* tolerance = window.findChild<QDoubleSpinBox*>("guidance_tolerance");
  ASSERT_NE(tolerance, nullptr);
  EXPECT_TRUE(tolerance->isVisible());
  tolerance->setValue(3.0);
  const std::size_t known_at_3mm = window.guidanceGraph().knownTriangles();
  tolerance->setValue(10.0);
  EXPECT_GT(window.guidanceGraph().knownTriangles(), known_at_3mm);
  EXPECT_EQ(QSettings().value("guidance/tolerance_mm").toDouble(), 10.0);
  {
    MainWindow again;
    EXPECT_EQ(again.findChild<QDoubleSpinBox*>("guidance_tolerance")->value(), 10.0);
  }
  tolerance->setValue(3.0);

  window.setLayerVisible(MainWindow::Layer::kGuidance, false);
  processEventsFor(200);
  const QImage without = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kGuidance, true);
  processEventsFor(200);
  EXPECT_GT(differingPixels(without, captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32)),
            200)
      << "no surface nor marker drawn";

  window.startSimulation("circle");
  EXPECT_EQ(window.guidance(), nullptr);
  EXPECT_FALSE(label->isVisible());
  EXPECT_FALSE(tolerance->isVisible());
}

TEST_F(MainWindowTest, OpeningABadFileShowsAMessageAndKeepsTheCloud) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  QTemporaryDir directory;
  PointCloud cloud;
  for (int i = 0; i < 50; ++i) cloud.positions.emplace_back(0.002 * i, 0.001 * (i % 7), 0.0005 * (i % 3));
  io::writePointCloud(cloud, directory.filePath("good.pcd").toStdString());
  window.openCloud(directory.filePath("good.pcd"));
  ASSERT_EQ(window.cloud().size(), 50u);
  EXPECT_TRUE(window.plane().valid);

  QFile bad(directory.filePath("bad.ply"));
  ASSERT_TRUE(bad.open(QIODevice::WriteOnly));
  bad.write("ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nend_header\n1 2 3\n");
  bad.close();
  for (const QString& name : {QString("bad.ply"), QString("missing.pcd")}) {
    answerMessageBoxes();
    window.openCloud(directory.filePath(name));
    EXPECT_EQ(window.cloud().size(), 50u) << name.toStdString() << " replaced the cloud";
  }
  answerMessageBoxes();
  window.openSession(directory.filePath("bad.ply"));
  EXPECT_EQ(window.cloud().size(), 50u) << "a file that is no session leaves the cloud as it was";
}

TEST_F(MainWindowTest, ASessionACrashLeftBehindIsOfferedAndReplaysToItsContacts) {
  REQUIRE_DISPLAY();
  application();
  const std::filesystem::path folder = MainWindow::sessionsFolder();
  std::filesystem::create_directories(folder);
  const std::filesystem::path file = folder / "crashed.hxsession";
  {
    // A recording that never finished: what a kill leaves.
    const std::filesystem::path scenario_file = testing::heldPoseScenario("circle");
    record::SessionConfig config;
    config.scenario_name = "circle";
    config.scenario_yaml = readFile(scenario_file);
    config.method = Method::kBest;
    config.seed = 1;
    config.duration_s = 40.0;
    config.frames = record::FrameStorage::kRendered;
    record::SessionWriter writer(file, config);
    sim::SimulatedExploration exploration(sim::readScenario(scenario_file), Method::kBest, 1, &writer);
    while (exploration.elapsed_s() < 12.0 && exploration.step()) {
    }
  }
  const std::vector<explore::ContactPoint> recorded = record::readContacts(file);
  ASSERT_GT(recorded.size(), 50u);
  ASSERT_FALSE(record::readSessionInfo(file).complete);

  MainWindow window;
  window.show();
  answerMessageBoxes("Replay");
  ASSERT_TRUE(window.offerRecovery());
  ASSERT_TRUE(window.runner().replaying());
  exploreToTheEnd(window);
  ASSERT_EQ(window.cloud().size(), recorded.size()) << "the replay gives the recorded contacts";
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    ASSERT_EQ(window.cloud().point(i).p_world, recorded[i].p_world) << "contact " << i + 1;
  }
  // Asked once: the next start does not offer it again.
  MainWindow again;
  EXPECT_FALSE(again.offerRecovery());
}

TEST_F(MainWindowTest, SwitchingTheMethodRunsTheSessionWithIt) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  auto* method = window.findChild<QComboBox*>("method");
  ASSERT_NE(method, nullptr);
  method->setCurrentIndex(method->findData("paper"));
  emit method->activated(method->currentIndex());
  ASSERT_NE(window.exploration(), nullptr);
  EXPECT_EQ(window.exploration()->method(), Method::kPaper);
  exploreUntil(window, 20);
  EXPECT_GE(window.cloud().keptCount(), 20u);
}

TEST_F(MainWindowTest, AGlovePortOrACameraThatIsNotThereShowsAMessageAndKeepsTheSession) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  window.startSimulation(QString::fromStdString(testing::heldPoseScenario("circle").string()));
  exploreUntil(window, 50);
  const explore::Exploration* before = window.exploration();
  const std::size_t points = window.cloud().size();
  QTemporaryDir directory;
  const std::filesystem::path folder = directory.path().toStdString();
  glove::writeCalibration(before->calibration(), folder / "glove.yaml");
  vision::writeStereoCalibration(before->rig(), folder / "stereo.yaml");
  explore::LiveSetup setup;
  setup.glove = "cyberglove:/dev/no-such-glove";
  setup.glove_calibration = folder / "glove.yaml";
  setup.cameras = (folder / "L_%04d.png").string() + "," + (folder / "R_%04d.png").string();
  setup.stereo_calibration = folder / "stereo.yaml";
  for (const std::string& cameras : {setup.cameras, std::string("97,98")}) {
    setup.cameras = cameras;
    answerMessageBoxes();
    EXPECT_FALSE(window.startLive(setup)) << cameras;
    EXPECT_EQ(window.exploration(), before) << "the session goes on";
    EXPECT_EQ(window.cloud().size(), points);
    setup.glove = "udp:5599";  // opens; the cameras are what fails next
  }
  std::error_code ignored;
  for (const auto& entry : std::filesystem::directory_iterator(MainWindow::sessionsFolder(), ignored)) {
    EXPECT_EQ(entry.path().filename().string().rfind("live-", 0), std::string::npos)
        << "a live session that never started leaves no file: " << entry.path();
  }
}

TEST_F(MainWindowTest, LiveDevicesRunInTheWindowAndAreRecorded) {
  REQUIRE_DISPLAY();
  application();
  QTemporaryDir directory;
  const std::filesystem::path folder = directory.path().toStdString();
  const sim::Scenario scenario = sim::readScenario(testing::heldPoseScenario("circle"));
  testing::DeviceTape tape;
  sim::SimulatedExploration simulated(scenario, Method::kBest, std::nullopt, &tape);
  while (simulated.elapsed_s() < 8.0 && simulated.step()) {
  }
  ASSERT_GT(simulated.session().contacts().size(), 30u);
  explore::LiveSetup setup = testing::writeDeviceFiles(simulated, scenario, tape, folder);

  MainWindow window;
  window.show();
  ASSERT_TRUE(window.startLive(setup));
  exploreToTheEnd(window);
  EXPECT_EQ(window.cloud().size(), simulated.session().contacts().size())
      << "the same contacts as the simulation";
  const std::filesystem::path recorded = window.runner().sessionFile();
  ASSERT_FALSE(recorded.empty());
  const record::SessionInfo info = record::readSessionInfo(recorded);
  EXPECT_EQ(info.config.source, record::SessionSource::kLive);
  EXPECT_TRUE(info.complete);
  EXPECT_EQ(info.contacts, static_cast<long long>(window.cloud().size()));
  EXPECT_TRUE(window.findChild<QLabel*>("status_glove")->text().contains("malformed"))
      << "the glove stream's counters";
}

// The live touch routine in the window: its dock shows the sheet with the next dot lit and the
// finger named while the person follows the prompts, each touch as it is made, then the
// calibration; the session goes on with it, and Session > Calibration by Touch shows it.
TEST_F(MainWindowTest, TheLiveTouchRoutineIsShownAsItRunsAndTheSessionGoesOnItsCalibration) {
  REQUIRE_DISPLAY();
  application();
  QTemporaryDir directory;
  explore::LiveSetup::TouchRoutine routine;
  routine.touches = 12;
  const testing::TouchRoutineDevices devices(directory.path().toStdString(), routine);

  MainWindow window;
  window.show();
  ASSERT_TRUE(window.startLive(devices.setup));
  const auto* dock = window.findChild<QDockWidget*>("touch_routine");
  ASSERT_NE(dock, nullptr);
  EXPECT_TRUE(dock->isVisible());
  const TouchRoutinePanel& panel = window.touchRoutinePanel();
  auto* speed = window.findChild<QComboBox*>("speed");
  speed->setCurrentIndex(speed->findData(0.0));
  emit speed->activated(speed->currentIndex());
  QElapsedTimer waited;
  waited.start();
  while (panel.touchTable().rowCount() < 3 && waited.elapsed() < 60000 &&
         window.runner().state() == ExplorationRunner::State::kRunning) {
    QApplication::processEvents();
  }
  const_cast<ExplorationRunner&>(window.runner()).pause();
  processEventsFor(300);
  ASSERT_GE(panel.touchTable().rowCount(), 3);
  EXPECT_TRUE(panel.prompt().startsWith("Touch ")) << panel.prompt().toStdString();
  EXPECT_TRUE(panel.prompt().contains(" of 12: ")) << panel.prompt().toStdString();
  EXPECT_EQ(window.cloud().size(), 0u) << "the routine's contacts are not the session's";
  SoSearchAction find_sheet;
  find_sheet.setName("calibration_sheet");
  find_sheet.apply(window.viewer()->getSceneGraph());
  EXPECT_NE(find_sheet.getPath(), nullptr) << "the sheet in the 3D view";
  if (const char* shots = std::getenv("HX_SCREENSHOTS"))
    window.capture().save(QString(shots) + "/touch-routine.png");

  const_cast<ExplorationRunner&>(window.runner()).resume();
  exploreToTheEnd(window);
  const calibration::HandCalibration* calibrated = window.exploration()->handCalibration();
  ASSERT_NE(calibrated, nullptr);
  EXPECT_TRUE(panel.prompt().startsWith("Calibrated by touch: ")) << panel.prompt().toStdString();
  EXPECT_EQ(panel.touchTable().rowCount(), calibrated->touches);
  EXPECT_FALSE(panel.touchTable().item(0, 2)->text().isEmpty()) << "each touch's residual after";
  EXPECT_TRUE(window.findChild<QAction*>("action_show_touch_calibration")->isEnabled());
  find_sheet.apply(window.viewer()->getSceneGraph());
  EXPECT_EQ(find_sheet.getPath(), nullptr) << "gone with the routine, over the session's points";
  EXPECT_EQ(window.cloud().size(), devices.simulated->session().contacts().size()) << "the grid's contacts";
  if (const char* shots = std::getenv("HX_SCREENSHOTS"))
    window.capture().save(QString(shots) + "/touch-routine-calibrated.png");
}

// A live session stopped in the window is closed as the CLI closes it: the dock prompts the
// closing touches on the sheet, its rows follow the routine's, the calibration from all the
// touches is shown, and the view's points move to where the contacts moved.
TEST_F(MainWindowTest, AStoppedLiveSessionPromptsItsClosingTouchesAndMovesItsPoints) {
  REQUIRE_DISPLAY();
  application();
  QTemporaryDir directory;
  explore::LiveSetup::TouchRoutine routine;
  routine.touches = 12;
  routine.closing_touches = 6;
  const testing::TouchRoutineDevices devices(directory.path().toStdString(), routine);

  MainWindow window;
  window.show();
  ASSERT_TRUE(window.startLive(devices.setup));
  const auto* live = dynamic_cast<const explore::LiveExploration*>(window.exploration());
  ASSERT_NE(live, nullptr);
  auto* speed = window.findChild<QComboBox*>("speed");
  speed->setCurrentIndex(speed->findData(0.0));
  emit speed->activated(speed->currentIndex());
  QElapsedTimer waited;
  waited.start();
  while ((live->touchRoutineRunning() || live->handCalibration() == nullptr) && waited.elapsed() < 60000 &&
         window.runner().state() == ExplorationRunner::State::kRunning) {
    QApplication::processEvents();
  }
  const_cast<ExplorationRunner&>(window.runner()).pause();
  ASSERT_NE(live->handCalibration(), nullptr);
  const int routine_touches = live->handCalibration()->touches;
  // The operator stops once the grid is traced, before the tape's closing touches begin.
  auto* session = const_cast<explore::LiveExploration*>(live);
  const double frame_s = 1.0 / devices.setup.frame_rate_hz;
  while (session->elapsed_s() < devices.grid_end_s - 0.5 * frame_s && session->step()) {
  }
  window.findChild<QAction*>("action_stop")->trigger();
  processEventsFor(100);
  EXPECT_TRUE(live->closingRunning() || window.runner().state() == ExplorationRunner::State::kFinished);
  const TouchRoutinePanel& panel = window.touchRoutinePanel();
  EXPECT_TRUE(window.findChild<QDockWidget*>("touch_routine")->isVisible());
  SoSearchAction find_sheet;
  find_sheet.setName("calibration_sheet");
  if (live->closingRunning()) {
    EXPECT_TRUE(panel.prompt().startsWith("Closing touch ")) << panel.prompt().toStdString();
    find_sheet.apply(window.viewer()->getSceneGraph());
    EXPECT_NE(find_sheet.getPath(), nullptr) << "the sheet is back in the 3D view";
  }
  waited.restart();
  while (window.runner().state() == ExplorationRunner::State::kRunning && waited.elapsed() < 60000)
    processEventsFor(100);
  ASSERT_EQ(window.runner().state(), ExplorationRunner::State::kFinished);
  processEventsFor(300);
  EXPECT_GE(live->closing().touches, 4) << "of 6 prompted";
  ASSERT_TRUE(live->session().closedAt());
  const calibration::HandCalibration& closed = *live->handCalibration();
  EXPECT_EQ(closed.touches, routine_touches + live->closing().touches);
  EXPECT_TRUE(panel.prompt().startsWith("Calibrated by touch: ")) << panel.prompt().toStdString();
  EXPECT_EQ(panel.touchTable().rowCount(), closed.touches) << "the routine's rows, then the closing's";
  const QTableWidgetItem* last_header =
      panel.touchTable().verticalHeaderItem(panel.touchTable().rowCount() - 1);
  ASSERT_NE(last_header, nullptr);
  EXPECT_TRUE(last_header->text().startsWith("C")) << last_header->text().toStdString();
  EXPECT_FALSE(panel.touchTable().item(closed.touches - 1, 2)->text().isEmpty()) << "its residual after";
  find_sheet.apply(window.viewer()->getSceneGraph());
  EXPECT_EQ(find_sheet.getPath(), nullptr) << "gone again with the closing touches";
  const std::vector<explore::ContactPoint>& contacts = live->session().contacts();
  ASSERT_EQ(window.cloud().size(), contacts.size()) << "the closing touches' contacts are not the session's";
  for (std::size_t i = 0; i < contacts.size(); ++i)
    ASSERT_EQ(window.cloud().point(i).p_world, contacts[i].p_world) << i;
}

// A person's exploration retargeted to the robot hand, played in the window from the robot's
// streams (recordings of its encoders and of its arm's wrist poses): the robot hand is drawn,
// the panel says where its wrist pose comes from, and its contacts are those hx finds.
TEST_F(MainWindowTest, TheWindowPlaysARetargetedExplorationOnTheRobotHand) {
  REQUIRE_DISPLAY();
  application();
  QTemporaryDir directory;
  const std::filesystem::path folder = directory.path().toStdString();
  const std::string session = (folder / "circle.hxsession").string();
  ASSERT_EQ(testing::runHx("explore --scenario circle --seconds 5 --session " + session).exit_code, 0);
  const std::string urdf = std::string(HX_SOURCE_DIR) + "/models/hands/five-finger-robot.urdf";
  const testing::CommandResult retargeted =
      testing::runHx("retarget " + session + " --urdf " + urdf + " --out " + (folder / "robot.csv").string());
  ASSERT_EQ(retargeted.exit_code, 0) << retargeted.output;
  explore::LiveSetup setup;
  setup.urdf = urdf;
  setup.glove = "csv:" + (folder / "robot.csv").string();
  setup.wrist = "csv:" + (folder / "robot.wrist.csv").string();
  const testing::CommandResult played =
      testing::runHx("explore --live --urdf " + urdf + " --glove " + setup.glove + " --wrist " + setup.wrist +
                     " --out " + (folder / "hx").string());
  ASSERT_EQ(played.exit_code, 0) << played.output;
  const std::size_t hx_points = io::readPointCloud(folder / "hx" / "cloud.ply").size();

  MainWindow window;
  window.resize(1400, 860);
  window.show();
  ASSERT_TRUE(window.startLive(setup));
  ASSERT_NE(window.exploration()->robotHand(), nullptr);
  exploreToTheEnd(window);
  EXPECT_GT(hx_points, 40u);
  EXPECT_EQ(window.cloud().size(), hx_points) << "the window's contacts are hx's";
  const std::filesystem::path recorded = window.runner().sessionFile();
  ASSERT_FALSE(recorded.empty()) << "a robot's live session is recorded as a person's is";
  const record::SessionInfo info = record::readSessionInfo(recorded);
  EXPECT_TRUE(info.complete);
  EXPECT_EQ(info.contacts, static_cast<long long>(hx_points));
  EXPECT_GT(info.wrist_poses, 40);
  EXPECT_EQ(info.config.live.urdf, urdf);
  EXPECT_EQ(window.findChild<QLabel*>("title_person")->text(), "Robot");
  EXPECT_EQ(window.findChild<QLabel*>("title_glove")->text(), "Encoders");
  EXPECT_TRUE(window.findChild<QLabel*>("status_person")->text().contains("wrist poses from the arm"))
      << window.findChild<QLabel*>("status_person")->text().toStdString();
  const QImage all = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  window.setLayerVisible(MainWindow::Layer::kHand, false);
  const QImage without = captureViewer(window.viewer()).convertToFormat(QImage::Format_RGB32);
  EXPECT_GT(differingPixels(all, without), 500) << "the robot hand shows too little";
}

}  // namespace
}  // namespace hx::gui
