// SPDX-License-Identifier: MIT
// haptic-explorer: the operator's window.
#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QSettings>
#include <QTimer>

#include <clocale>
#include <cstdio>

#include "core/version.h"
#include "main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setOrganizationName("HapticExplorer");
  QApplication::setApplicationName("haptic-explorer");
  QApplication::setApplicationVersion(hx::kVersion);
  // Qt set the C library's numeric locale from the environment (a comma under de_DE). Our
  // writers never use it (core/number_text.h); this keeps any other printf in the process honest.
  std::setlocale(LC_NUMERIC, "C");

  QCommandLineParser parser;
  parser.setApplicationDescription("Haptic Explorer: visually guided haptic exploration with a data glove.");
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot_option(
      "screenshot", "Write a PNG of the whole main window to FILE, then exit (needs --quit-after).", "FILE");
  const QCommandLineOption quit_after_option(
      "quit-after", "Run for SECONDS, then (with --screenshot) capture the window and exit.", "SECONDS");
  const QCommandLineOption scenario_option("scenario",
                                           "Run a simulated exploration: a shipped scenario (circle, box, "
                                           "mug ...) or a scenario file (default: the last one, "
                                           "circle at first start).",
                                           "NAME|FILE");
  const QCommandLineOption dock_option(
      "dock", "Bring the dock NAME to the front: session, analysis or cameras (for screenshots).", "NAME");
  parser.addOption(scenario_option);
  parser.addOption(dock_option);
  parser.addOption(screenshot_option);
  parser.addOption(quit_after_option);
  parser.process(app);

  const QString screenshot = parser.value(screenshot_option);
  double quit_after_s = -1.0;
  if (parser.isSet(quit_after_option)) {
    bool ok = false;
    quit_after_s = parser.value(quit_after_option).toDouble(&ok);
    if (!ok || quit_after_s < 0.0) {
      std::fprintf(stderr, "haptic-explorer: --quit-after expects a number of seconds >= 0, got '%s'\n",
                   qPrintable(parser.value(quit_after_option)));
      return 2;
    }
  }
  if (!screenshot.isEmpty() && quit_after_s < 0.0) {
    std::fprintf(stderr, "haptic-explorer: --screenshot needs --quit-after SECONDS\n");
    return 2;
  }

  hx::gui::MainWindow window;
  window.show();
  if (parser.isSet(dock_option)) {
    const QString dock = parser.value(dock_option) == "session" ? "status" : parser.value(dock_option);
    auto* widget = dock == "status" || dock == "analysis" || dock == "cameras"
                       ? window.findChild<QDockWidget*>(dock)
                       : nullptr;
    if (widget == nullptr) {
      std::fprintf(stderr, "haptic-explorer: --dock expects session, analysis or cameras, got '%s'\n",
                   qPrintable(parser.value(dock_option)));
      return 2;
    }
    widget->show();
    widget->raise();
  }
  const QString scenario = parser.isSet(scenario_option)
                               ? parser.value(scenario_option)
                               : QSettings().value("session/scenario", "circle").toString();
  // A session a crash left behind comes first; a screenshot run asks no questions.
  const bool recovered = screenshot.isEmpty() && !parser.isSet(scenario_option) && window.offerRecovery();
  if (!recovered) window.startSimulation(scenario);

  int exit_code = 0;
  if (quit_after_s >= 0.0) {
    QTimer::singleShot(static_cast<int>(quit_after_s * 1000.0), &window, [&] {
      if (!screenshot.isEmpty() && !window.capture().save(screenshot, "PNG")) {
        std::fprintf(stderr, "haptic-explorer: cannot write the screenshot %s\n", qPrintable(screenshot));
        exit_code = 1;
      }
      QApplication::exit(exit_code);
    });
  }
  const int loop_code = QApplication::exec();
  return exit_code != 0 ? exit_code : loop_code;
}
