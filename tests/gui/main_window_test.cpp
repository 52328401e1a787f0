// SPDX-License-Identifier: MIT
// The smoke test of the window: under Xvfb, show it, capture it, and check that the 3D
// viewport really rendered: not black, not blank, and not stuck at its initial size.
#include "main_window.h"

#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoGroup.h>
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <QWidget>
#include <cstdlib>
#include <set>

#include "explore/simulated_exploration.h"
#include "window_capture.h"

namespace hx::gui {
namespace {

bool haveDisplay() { return std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != '\0'; }

#define REQUIRE_DISPLAY()                                                                   \
  do {                                                                                      \
    if (!haveDisplay()) {                                                                   \
      if (std::getenv("HX_REQUIRE_DISPLAY") != nullptr) FAIL() << "no X display (DISPLAY)"; \
      GTEST_SKIP() << "no X display; run under Xvfb (scripts/test does)";                   \
    }                                                                                       \
  } while (false)

QApplication& application() {
  static int argc = 1;
  static char name[] = "gui_test";
  static char* argv[] = {name, nullptr};
  static QApplication* app = new QApplication(argc, argv);
  return *app;
}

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

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    QApplication::setOrganizationName("HapticExplorerTests");
    QApplication::setApplicationName("gui_test");
  }
};

TEST_F(MainWindowTest, TheViewportRendersTheSceneAtTheWidgetsFullSize) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.resize(1000, 700);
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
  while (settling.elapsed() < 3000 && (window.viewer()->getViewportRegion().getWindowSize()[0] != gl->width() ||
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
  const QRgb background_rgb = qRgb(static_cast<int>(background[0] * 255 + 0.5), static_cast<int>(background[1] * 255 + 0.5),
                                   static_cast<int>(background[2] * 255 + 0.5));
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
  while (window.exploration()->session().contacts().size() <= 50 && waited.elapsed() < 60000) processEventsFor(200);
  processEventsFor(200);
  const std::size_t contacts = window.exploration()->session().contacts().size();
  EXPECT_GT(contacts, 50u) << "the index fingertip touched the circle for a while";
  auto* points = dynamic_cast<SoCoordinate3*>(SoNode::getByName("contact_points") == nullptr
                                                   ? nullptr
                                                   : static_cast<SoGroup*>(SoNode::getByName("contact_points"))->getChild(3));
  ASSERT_NE(points, nullptr);
  EXPECT_EQ(static_cast<std::size_t>(points->point.getNum()), contacts) << "every contact is shown";
  EXPECT_NE(window.statusBar()->currentMessage().indexOf("points"), -1) << window.statusBar()->currentMessage().toStdString();
  // The camera views show the images the tracker sees.
  for (const char* name : {"left_camera", "right_camera"}) {
    auto* label = window.findChild<QLabel*>(name);
    ASSERT_NE(label, nullptr) << name;
    ASSERT_FALSE(label->pixmap(Qt::ReturnByValue).isNull()) << name;
    EXPECT_GT(label->pixmap(Qt::ReturnByValue).width(), 100) << name;
  }
}

TEST_F(MainWindowTest, AnUnknownScenarioLeavesTheWindowUsable) {
  REQUIRE_DISPLAY();
  application();
  MainWindow window;
  window.show();
  // The warning is a modal box: close it as a person would.
  QTimer::singleShot(500, [] {
    for (QWidget* widget : QApplication::topLevelWidgets()) {
      if (auto* box = qobject_cast<QMessageBox*>(widget)) box->accept();
    }
  });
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
  app.start(HX_GUI_BINARY, {"--screenshot", file, "--quit-after", "2"});
  ASSERT_TRUE(app.waitForFinished(60000)) << "haptic-explorer did not exit";
  EXPECT_EQ(app.exitStatus(), QProcess::NormalExit);
  EXPECT_EQ(app.exitCode(), 0) << app.readAllStandardError().toStdString();

  const QImage image(file);
  ASSERT_FALSE(image.isNull()) << "no PNG was written";
  EXPECT_GE(image.width(), 800);
  EXPECT_GE(image.height(), 500);
  // The middle of the window is the 3D view; it must show the shaded scene, not black.
  const QImage centre = image.copy(image.width() / 4, image.height() / 4, image.width() / 2, image.height() / 2);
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
      if (std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b)) > 24) {
        ++differing;
      }
    }
  }
  EXPECT_LT(static_cast<double>(differing) / (captured.width() * captured.height()), 0.05)
      << "the read-back GL frame differs from the screen";
}

}  // namespace
}  // namespace hx::gui
