// SPDX-License-Identifier: MIT
#include "main_window.h"

#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/nodes/SoCamera.h>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>

#include "about_dialog.h"
#include "calibration_wizard.h"
#include "cloud_inspector.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/units.h"
#include "core/version.h"
#include "exploration_runner.h"
#include "explore/surface_progress.h"
#include "file_dialogs.h"
#include "inventor/hand_in_world.h"
#include "inventor/urdf_graph.h"
#include "inventor/world_scene.h"
#include "io/mesh_io.h"
#include "io/point_cloud_io.h"
#include "live_dialog.h"
#include "recent_files.h"
#include "recovery_prompt.h"
#include "session_choices.h"
#include "shape/shape_json.h"
#include "shape_fitter.h"
#include "sim/scenario.h"
#include "soqt_setup.h"
#include "ui_main_window.h"
#include "vision/calibration_sheet.h"
#include "window_capture.h"

namespace hx::gui {

namespace {

constexpr qint64 kAnalysisInterval_ms = 250;  // a plane refit over 100k points takes a few ms

bool isSessionFile(const QString& file) { return file.endsWith(".hxsession") || file.endsWith(".hxs"); }

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), ui_(std::make_unique<Ui::MainWindow>()) {
  ensureSoQtInitialized();
  ui_->setupUi(this);
  setWindowIcon(QIcon(":/icons/haptic-explorer.png"));
  setWindowTitle(QString("%1 %2").arg(kProjectName, kVersion));
  // 1400 x 860 where the screen has room, and never more than it has (a 1366 x 768 laptop).
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  resize(std::min(1400, available.width()), std::min(860, available.height() - 40));

  scene_root_ = inventor::makeNode<SoSeparator>();
  scene_root_->setName("scene_root");
  scene_root_->addChild(inventor::makeWorldScene().get());
  loadHand();

  viewer_ = makeSceneViewer(ui_->viewerHost, scene_root_.get());
  inventor::lookAtTheTable(*viewer_->getCamera());
  inspector_ = new CloudInspector(viewer_, ui_->analysis_panel, this);
  inspector_->takeActions({ui_->action_inspect, ui_->action_undo, ui_->action_redo,
                           ui_->action_delete_selected, ui_->action_select_none, ui_->action_clear_cloud});
  scene_root_->addChild(inspector_->root());
  guidance_ = std::make_unique<inventor::GuidanceGraph>();
  scene_root_->addChild(guidance_->root());
  connect(inspector_, &CloudInspector::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 5000); });
  connect(inspector_, &CloudInspector::edited, this, [this] {
    if (runner_->exploration()) showStatus();
  });

  runner_ = new ExplorationRunner(this);
  connect(runner_, &ExplorationRunner::advanced, this, &MainWindow::onAdvanced);
  connect(runner_, &ExplorationRunner::finished, this, &MainWindow::onFinished);
  connect(runner_, &ExplorationRunner::stateChanged, this, [this] {
    updateControls();
    refreshCloud(false);  // not running: the analysis catches up at once
  });
  connect(runner_, &ExplorationRunner::failed, this, [this](const QString& message) {
    updateControls();
    QMessageBox::critical(
        this, tr("Recording stopped"),
        tr("%1\n\nNo more contacts are acquired. Every contact acquired so far is safe in the "
           "session file; free disk space, then start a new session.")
            .arg(message));
  });

  tabifyDockWidget(ui_->status, ui_->analysis);
  ui_->status->raise();
  // The touch routine beside the cameras, whose images show whether the band is seen.
  touch_routine_panel_ = new TouchRoutinePanel;
  touch_routine_dock_ = new QDockWidget(tr("Calibration by touch"), this);
  touch_routine_dock_->setObjectName("touch_routine");
  touch_routine_dock_->setWidget(touch_routine_panel_);
  addDockWidget(Qt::RightDockWidgetArea, touch_routine_dock_);
  tabifyDockWidget(ui_->cameras, touch_routine_dock_);
  touch_routine_dock_->hide();
  connect(touch_routine_panel_, &TouchRoutinePanel::skipRequested, runner_, &ExplorationRunner::skipTouch);
  connectActions();
  choices_ = new SessionChoices(ui_->session_tools, ui_->action_inspect);
  connect(choices_, &SessionChoices::methodChosen, this, &MainWindow::restartWithMethod);
  connect(choices_, &SessionChoices::speedChosen, runner_, &ExplorationRunner::setSpeed);
  connect(choices_, &SessionChoices::colouringChosen, inspector_, &CloudInspector::setColouring);
  inspector_->setColouring(choices_->colouring());
  progress_ = new QProgressBar;
  progress_->setObjectName("session_progress");
  progress_->setMaximumWidth(220);
  progress_->setRange(0, 1000);
  progress_->setFormat("%p %");
  guidance_label_ = new QLabel;
  guidance_label_->setObjectName("guidance");
  // How sure the surface must be to count as known: the guide's line, the colours and when it
  // says the object is known all follow it.
  tolerance_ = new QDoubleSpinBox;
  tolerance_->setObjectName("guidance_tolerance");
  tolerance_->setRange(0.5, 20.0);
  tolerance_->setSingleStep(0.5);
  tolerance_->setDecimals(1);
  tolerance_->setPrefix(tr("known within "));
  tolerance_->setSuffix(tr(" mm"));
  tolerance_->setToolTip(tr("Where the touched surface's sd is within this, it counts as known (green)"));
  tolerance_->setValue(
      QSettings().value("guidance/tolerance_mm", mToMm(explore::TouchGuideOptions{}.tolerance_m)).toDouble());
  connect(tolerance_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double tolerance_mm) {
    QSettings().setValue("guidance/tolerance_mm", tolerance_mm);
    if (!guide_) return;
    guide_->setTolerance(mmToM(tolerance_mm));
    updateGuidance();
  });
  statusBar()->addPermanentWidget(guidance_label_);
  statusBar()->addPermanentWidget(tolerance_);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->showMessage(tr("Ready"));
  restoreSettings();
  resizeViewportOnFirstShow(this);
  since_analysis_.start();
  updateControls();
}

MainWindow::~MainWindow() {
  // The runner finishes its recording; the viewer holds a reference to the scene: delete
  // both before scene_root_ lets go.
  delete runner_;
  runner_ = nullptr;
  delete viewer_;
}

std::filesystem::path MainWindow::sessionsFolder() {
  return std::filesystem::path(
             QStandardPaths::writableLocation(QStandardPaths::AppDataLocation).toStdString()) /
         "sessions";
}

const explore::Exploration* MainWindow::exploration() const { return runner_->exploration(); }

void MainWindow::connectActions() {
  const auto on = [this](QAction* action, auto slot) { connect(action, &QAction::triggered, this, slot); };
  on(ui_->action_open_cloud, [this] {
    const QString file = chooseFileToOpen(this, tr("Open a point cloud"), "paths/clouds",
                                          tr("Point clouds (*.ply *.pcd *.xyz *.csv);;All files (*)"));
    if (!file.isEmpty()) openCloud(file);
  });
  on(ui_->action_open_session, [this] {
    const QString file = chooseFileToOpen(this, tr("Open a recorded session"), "paths/sessions",
                                          tr("Sessions (*.hxsession *.hxs);;All files (*)"),
                                          QString::fromStdString(sessionsFolder().string()));
    if (!file.isEmpty()) openSession(file);
  });
  recent_files_ = new RecentFiles(ui_->menu_recent, [this](const QString& file) { openRecent(file); });
  on(ui_->action_export_cloud, &MainWindow::chooseExportFile);
  on(ui_->action_export_shape, &MainWindow::chooseShapeExportFile);
  on(ui_->action_save_view_image,
     [this] { saveImage(captureViewer(viewer_), tr("Save the 3D view as an image")); });
  on(ui_->action_save_screenshot, [this] { saveImage(capture(), tr("Save a screenshot of the window")); });
  on(ui_->action_quit, &QWidget::close);

  for (const std::string& name : sim::shippedScenarios()) {
    const QString scenario = QString::fromStdString(name);
    ui_->menu_scenarios->addAction(scenario, this, [this, scenario] { startSimulation(scenario); });
  }
  ui_->menu_scenarios->addSeparator();
  ui_->menu_scenarios->addAction(ui_->action_scenario_file);
  on(ui_->action_scenario_file, [this] {
    const QString file =
        chooseFileToOpen(this, tr("Open a scenario"), "paths/scenarios", tr("Scenarios (*.yaml *.yml)"));
    if (!file.isEmpty()) startSimulation(file);
  });
  on(ui_->action_live_devices, &MainWindow::chooseLiveDevices);
  on(ui_->action_start, [this] {
    if (runner_->state() == ExplorationRunner::State::kPaused) {
      runner_->resume();
    } else {
      startSimulation(last_scenario_);
    }
    updateControls();
  });
  on(ui_->action_pause, [this] {
    runner_->pause();
    updateControls();
  });
  on(ui_->action_stop, [this] {
    runner_->stop();
    updateControls();
  });
  on(ui_->action_calibrate_glove, [this] { openCalibrationWizard(false); });
  on(ui_->action_calibrate_live_glove, [this] { openCalibrationWizard(true); });
  on(ui_->action_show_touch_calibration, &MainWindow::showTouchCalibration);
  const QString sessions_folder = QString::fromStdString(sessionsFolder().string());
  ui_->action_record_sessions->setChecked(QSettings().value("session/record", true).toBool());
  ui_->action_record_sessions->setToolTip(
      tr("Record every session crash-safely into %1").arg(sessions_folder));
  connect(ui_->action_record_sessions, &QAction::toggled, this,
          [](bool record) { QSettings().setValue("session/record", record); });
  on(ui_->action_show_sessions_folder, [this, sessions_folder] {
    QMessageBox::information(
        this, tr("Sessions"),
        tr("Recorded sessions are in\n%1\n\nOpen one with File > Open Session.").arg(sessions_folder));
  });

  on(ui_->action_view_table, [this] { inventor::lookAtTheTable(*viewer_->getCamera()); });
  on(ui_->action_view_all, [this] { viewer_->viewAll(); });
  for (const auto& [layer, toggle] :
       {std::pair{Layer::kHand, ui_->action_show_hand}, std::pair{Layer::kPoints, ui_->action_show_points},
        std::pair{Layer::kPlane, ui_->action_show_plane}, std::pair{Layer::kShape, ui_->action_show_shape},
        std::pair{Layer::kUncertainty, ui_->action_show_uncertainty},
        std::pair{Layer::kGuidance, ui_->action_show_guidance}}) {
    const QString key = QString("view/layer%1").arg(static_cast<int>(layer));
    // The ellipsoids are shown on request: over a dense cloud they hide the points.
    toggle->setChecked(QSettings().value(key, layer != Layer::kUncertainty).toBool());
    connect(toggle, &QAction::toggled, this, [this, layer = layer, key](bool visible) {
      QSettings().setValue(key, visible);
      setLayerVisible(layer, visible);
    });
    setLayerVisible(layer, toggle->isChecked());
  }
  for (QDockWidget* dock : {ui_->cameras, ui_->status, ui_->analysis, touch_routine_dock_}) {
    ui_->menu_view->addAction(dock->toggleViewAction());
  }
  on(ui_->action_about, &MainWindow::showAbout);
}

void MainWindow::updateControls() {
  const ExplorationRunner::State state = runner_->state();
  ui_->action_start->setEnabled(state != ExplorationRunner::State::kRunning);
  ui_->action_start->setText(state == ExplorationRunner::State::kPaused ? tr("&Resume") : tr("&Start"));
  ui_->action_pause->setEnabled(state == ExplorationRunner::State::kRunning);
  ui_->action_stop->setEnabled(state == ExplorationRunner::State::kRunning ||
                               state == ExplorationRunner::State::kPaused);
  ui_->action_show_touch_calibration->setEnabled(exploration() != nullptr &&
                                                 exploration()->handCalibration() != nullptr);
}

HandCalibrationDialog* MainWindow::showTouchCalibration() {
  if (exploration() == nullptr || exploration()->handCalibration() == nullptr) return nullptr;
  // Modeless, and gone with the session it shows.
  delete touch_calibration_dialog_;
  touch_calibration_dialog_ =
      new HandCalibrationDialog(*exploration()->handCalibration(), exploration()->session().model(), this);
  touch_calibration_dialog_->setAttribute(Qt::WA_DeleteOnClose);
  touch_calibration_dialog_->show();
  return touch_calibration_dialog_;
}

bool MainWindow::attempt(const QString& title, const QString& advice, const std::function<void()>& action) {
  try {
    action();
    return true;
  } catch (const std::exception& e) {
    statusBar()->showMessage(title, 5000);
    QMessageBox::warning(this, title, QString("%1\n\n%2").arg(QString::fromStdString(e.what()), advice));
    updateControls();
    return false;
  }
}

std::filesystem::path MainWindow::newSessionFile(const QString& stem) const {
  if (!ui_->action_record_sessions->isChecked()) return {};
  const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz");
  return sessionsFolder() / (stem + "-" + stamp + ".hxsession").toStdString();
}

void MainWindow::startSimulation(const QString& scenario_name) {
  // The touch routine takes a few seconds before the session starts: say so, and show it.
  statusBar()->showMessage(
      choices_->method() == Method::kBest
          ? tr("Calibrating: the simulated operator holds the poses, then touches the "
               "calibration sheet's dots (unless the scenario says calibration: poses) ...")
          : tr("Calibrating the glove: the simulated operator holds the poses ..."));
  QApplication::processEvents();
  const bool started =
      attempt(tr("Scenario not started"),
              tr("Choose a shipped scenario (Session > Simulated Scenario), or a scenario file "
                 "(docs/scenarios.md)."),
              [&] {
                // Busy until the session starts, or fails (before its message shows).
                QApplication::setOverrideCursor(Qt::WaitCursor);
                const struct RestoreCursor {
                  ~RestoreCursor() { QApplication::restoreOverrideCursor(); }
                } restore_cursor;
                delete touch_calibration_dialog_;  // it shows the session that goes
                runner_->startScenario(scenario_name.toStdString(), choices_->method(),
                                       newSessionFile(QFileInfo(scenario_name).baseName()));
              });
  if (!started) return;
  last_scenario_ = scenario_name;
  QSettings().setValue("session/scenario", scenario_name);
  showNewSession(
      tr("%1 (simulated, %2 method)")
          .arg(QString::fromStdString(runner_->exploration()->name()), methodName(choices_->method())));
  statusBar()->showMessage(tr("Exploring %1").arg(QString::fromStdString(editor().name())));
}

void MainWindow::showNewSession(const QString& name) {
  runner_->setSpeed(choices_->speed());
  const explore::Exploration& exploration = *runner_->exploration();
  showHandOf(exploration);
  const explore::ExplorationTruth* truth = exploration.truth();  // known in simulation only
  inspector_->editor().open({}, explore::CloudEditor::Origin::kSession, name.toStdString(),
                            truth ? truth->geometry : std::vector<explore::Segment>{}, truth && truth->solid);
  inspector_->startOver(truth ? truth->surface : TriangleMesh{}, exploration.shapeKind());
  if (runner_->recording()) {
    inspector_->editor().setEditRecorder(
        [this](const std::vector<std::size_t>& indices, explore::CloudEdit edit) {
          runner_->recordEdit(indices, edit);
        });
  }
  std::vector<inventor::Polyline> edges;
  for (const explore::Segment& segment : editor().truth()) edges.push_back({segment.a, segment.b});
  showScenery(inventor::makeObjectScenery(edges, exploration.rig(), exploration.T_world_left(),
                                          truth ? truth->surface : TriangleMesh{}));
  // A solid is small on the table: the view comes close to it.
  if (truth && !truth->surface.triangles.empty())
    inventor::lookAtTheObject(*viewer_->getCamera(), truth->surface);
  // Where to touch next, for a 3D object: a printout's strokes are given.
  guide_.reset();
  if (exploration.shapeKind() != shape::ShapeKind::kPlane) {
    explore::TouchGuideOptions options;
    options.tolerance_m = mmToM(tolerance_->value());
    guide_ = std::make_unique<explore::TouchGuide>(
        exploration.session().model(), explore::HandReach{exploration.rig(), exploration.T_world_left()},
        options);
  }
  since_guidance_.start();
  updateGuidance();
  refreshCloud(true);
  updateControls();
}

void MainWindow::updateGuidance() {
  guidance_label_->setVisible(guide_ != nullptr);
  tolerance_->setVisible(guide_ != nullptr);
  if (!guide_ || runner_->exploration() == nullptr) {
    guidance_->showSurface({}, {}, 0.0);
    guidance_->showMarker(std::nullopt);
    return;
  }
  since_guidance_.restart();
  const explore::ExplorationSession& session = runner_->exploration()->session();
  const explore::TouchAdvice& advice = guide_->update(session);
  std::vector<Vector3> points;
  points.reserve(session.contacts().size());
  for (const explore::ContactPoint& contact : session.contacts()) points.push_back(contact.p_world);
  const surface::GpSurface& surface = guide_->surface().surface();
  const TriangleMesh mesh = explore::touchedSurfaceMesh(surface, points);
  std::vector<double> sd;
  sd.reserve(mesh.vertices.size());
  for (const Vector3& v : mesh.vertices) sd.push_back(surface.predict(v).sd_m());
  guidance_->showSurface(mesh, sd, guide_->options().tolerance_m);
  guidance_->showMarker(advice.kind == explore::TouchAdvice::Kind::kHere
                            ? std::optional<Vector3>(advice.p_world)
                            : std::nullopt,
                        advice.normal_world);
  guidance_label_->setText(QString::fromStdString(advice.text));
}

const explore::TouchAdvice* MainWindow::guidance() const { return guide_ ? &guide_->advice() : nullptr; }

bool MainWindow::startLive(const explore::LiveSetup& setup) {
  const bool started = attempt(
      tr("Live devices not started"),
      tr("The session shown is unchanged. Check that the glove is connected and its port is right "
         "(cyberglove:/dev/ttyUSB0, ascii:DEVICE@BAUD, udp:[ADDRESS:]PORT), that the cameras are plugged in, "
         "and that the calibration files exist."),
      [&] {
        delete touch_calibration_dialog_;
        runner_->startLive(setup, newSessionFile("live"));
      });
  if (!started) return false;
  showNewSession(tr("live devices (%1 method)").arg(methodName(setup.method)));
  touch_routine_shown_ = setup.touch_routine.has_value();
  closing_shown_ = false;
  routine_sheet_.reset();
  if (touch_routine_shown_) {
    const vision::CalibrationSheet& sheet =
        routine_sheet_.emplace(vision::readCalibrationSheet(vision::calibrationSheetPath(setup.sheet)));
    touch_routine_panel_->begin(sheet);
    showSheet(sheet);
    TriangleMesh page;  // the view frames the page, the hand's reach about it
    page.vertices = {Vector3::Zero(), Vector3(sheet.width_m, sheet.height_m, 0.0)};
    inventor::lookAtTheObject(*viewer_->getCamera(), page);
  }
  statusBar()->showMessage(
      tr("Exploring from %1").arg(QString::fromStdString(runner_->exploration()->name())));
  return true;
}

void MainWindow::openSession(const QString& file, std::optional<Method> method) {
  const bool opened = attempt(tr("Session not opened"),
                              tr("The session shown is unchanged. Open a .hxsession file recorded by Haptic "
                                 "Explorer (hx explore --session, or this window)."),
                              [&] {
                                delete touch_calibration_dialog_;
                                runner_->startReplay(file.toStdString(), method);
                              });
  if (!opened) return;
  recent_files_->add(file);
  // The method box shows what the replay runs: the recorded method unless one was chosen.
  choices_->showMethod(method.value_or(runner_->playbackConfig().method));
  showNewSession(tr("replay of %1").arg(QFileInfo(file).fileName()));
  statusBar()->showMessage(tr("Replaying %1").arg(file));
}

void MainWindow::openCloud(const QString& file) {
  explore::ContactCloud opened;
  io::CloudReadReport report;
  const bool read = attempt(
      tr("Cloud not opened"),
      tr("The cloud shown is unchanged. Haptic Explorer opens PLY, PCD, XYZ and CSV point "
         "clouds in millimetres."),
      [&] {
        opened = explore::ContactCloud::fromPointCloud(io::readPointCloud(file.toStdString(), &report));
      });
  if (!read) return;
  runner_->stop();
  recent_files_->add(file);
  inspector_->editor().open(std::move(opened), explore::CloudEditor::Origin::kFile,
                            QFileInfo(file).fileName().toStdString());
  inspector_->startOver();
  showScenery({});
  refreshCloud(true);
  viewer_->viewAll();
  const QString left_out =
      report.without_coordinates > 0 ? QString(" (%1)").arg(report.summary().c_str()) : "";
  statusBar()->showMessage(tr("Opened %1: %2 points%3").arg(file).arg(editor().cloud().size()).arg(left_out),
                           5000);
  updateControls();
}

void MainWindow::showScenery(inventor::NodeRef<SoSeparator> scenery) {
  if (scenery_) scene_root_->removeChild(scenery_.get());
  sheet_graph_.reset();  // it was in the scenery
  scenery_ = std::move(scenery);
  if (scenery_) scene_root_->addChild(scenery_.get());
}

void MainWindow::openRecent(const QString& file) {
  if (isSessionFile(file)) {
    openSession(file);
  } else {
    openCloud(file);
  }
}

bool MainWindow::exportCloud(const QString& file, const io::CloudWriteOptions& options) {
  const bool written = attempt(
      tr("Cloud not exported"),
      tr("Any file that was there is unchanged. Choose a .ply, .pcd, .xyz or .csv name in a writable "
         "folder."),
      [&] {
        io::writePointCloud(editor().cloud().exportCloud(editor().truth()), file.toStdString(), options);
      });
  if (!written) return false;
  statusBar()->showMessage(tr("Exported %1 points to %2").arg(editor().cloud().keptCount()).arg(file), 5000);
  return true;
}

void MainWindow::chooseExportFile() {
  if (editor().cloud().keptCount() == 0) {
    QMessageBox::information(this, tr("Nothing to export"), tr("The cloud has no points yet."));
    return;
  }
  // PLY and PCD come binary (the default of PCL, MeshLab and CloudCompare), as text, and PCD also
  // LZF-compressed as PCL's own tools and many datasets write it: one filter for each form.
  QString filter;
  const QString file = chooseFileToSave(this, tr("Export the cloud"), "paths/exports",
                                        tr("PLY (*.ply);;PLY, text (*.ply);;PCD (*.pcd);;PCD, compressed "
                                           "(*.pcd);;PCD, text (*.pcd);;XYZ (*.xyz);;CSV (*.csv)"),
                                        &filter);
  if (file.isEmpty()) return;
  const bool is_pcd = QFileInfo(file).suffix().compare("pcd", Qt::CaseInsensitive) == 0;
  exportCloud(file, {.ascii = filter.contains(tr("text")),
                     .compressed = is_pcd && filter.contains(tr("compressed"))});
}

bool MainWindow::exportShape(const QString& file) {
  const std::optional<FittedShape>& shape = inspector_->shape();
  const bool written = attempt(
      tr("Shape not exported"),
      tr("Any file that was there is unchanged. Choose a .json, .ply or .iv name in a writable folder."),
      [&] {
        if (!shape || !shape->fit) throw std::invalid_argument("there is no fitted shape yet");
        const std::filesystem::path path = file.toStdString();
        if (path.extension() == ".json") {
          writeFileAtomically(path, shape::shapeFitJson(*shape->fit).dump(2) + "\n");
        } else {
          io::writeMesh(shape->fit->surface(), path);
        }
      });
  if (!written) return false;
  statusBar()->showMessage(
      tr("Exported the %n part(s) of the shape to %1", "", static_cast<int>(shape->fit->primitives.size()))
          .arg(file),
      5000);
  return true;
}

void MainWindow::chooseShapeExportFile() {
  const std::optional<FittedShape>& shape = inspector_->shape();
  if (!shape || !shape->fit) {
    QMessageBox::information(this, tr("No shape to export"),
                             tr("No shape is fitted yet. Choose one in the Analysis panel's Fit box, and "
                                "explore or open a cloud of at least 11 points."));
    return;
  }
  const QString file =
      chooseFileToSave(this, tr("Export the fitted shape"), "paths/exports",
                       tr("Shape as JSON (*.json);;Surface mesh, PLY (*.ply);;Open Inventor (*.iv)"));
  if (!file.isEmpty()) exportShape(file);
}

void MainWindow::restartWithMethod(Method method) {
  if (editor().origin() != explore::CloudEditor::Origin::kSession || runner_->exploration() == nullptr)
    return;
  if (runner_->replaying()) {
    openSession(QString::fromStdString(runner_->sessionFile().string()), method);
  } else if (runner_->exploration()->truth() == nullptr && last_live_) {
    last_live_->method = method;
    startLive(*last_live_);
  } else {
    startSimulation(last_scenario_);
  }
}

void MainWindow::showSheet(const vision::CalibrationSheet& sheet) {
  touch_routine_dock_->show();
  touch_routine_dock_->raise();
  sheet_graph_ = std::make_unique<inventor::SheetGraph>(sheet, Transform3::Identity());
  scenery_->addChild(sheet_graph_->root());
}

void MainWindow::showTouchRoutine() {
  const auto* live = dynamic_cast<const explore::LiveExploration*>(runner_->exploration());
  if (live == nullptr) return;
  if (live->closingRoutine() != nullptr && !closing_shown_ && routine_sheet_) {
    // The session is being closed: the sheet again, its rows after the routine's.
    closing_shown_ = touch_routine_shown_ = true;
    touch_routine_panel_->beginClosing();
    showSheet(*routine_sheet_);
  }
  const explore::TouchCollector* routine = closing_shown_ ? live->closingRoutine() : live->touchRoutine();
  if (!touch_routine_shown_ || routine == nullptr) return;
  touch_routine_panel_->showRoutine(*routine);
  const explore::TouchPromptPlan* next = routine->current();
  if (sheet_graph_)
    sheet_graph_->showNextDot(next != nullptr && next->dot > 0 ? std::optional<int>(next->dot)
                                                               : std::nullopt);
  if (next != nullptr || live->handCalibration() == nullptr) return;
  touch_routine_panel_->showCalibration(*live->handCalibration());
  touch_routine_shown_ = false;
  // The sheet was for the routine: the session's points may lie where it lay.
  if (sheet_graph_ && scenery_) scenery_->removeChild(sheet_graph_->root());
  sheet_graph_.reset();
  updateControls();  // Session > Calibration by Touch has one to show now
}

void MainWindow::onAdvanced() {
  showTouchRoutine();
  const explore::Exploration* exploration = runner_->exploration();
  if (exploration == nullptr) return;
  const explore::ExplorationSession& session = exploration->session();
  if (session.lastWristPose() && hand_) hand_->setPose(*session.lastWristPose(), session.lastJointAngles());
  if (ui_->camera_view->isVisible() && !exploration->lastFrame().left.empty()) {
    ui_->camera_view->show(exploration->lastFrame(), exploration->band(),
                           exploration->pipeline().bandColours(), exploration->rig(),
                           exploration->lastTrack());
  }
  // A live touch routine's contacts are on the sheet, not on the object: the cloud starts
  // with the session's, after it.
  const auto* live = dynamic_cast<const explore::LiveExploration*>(exploration);
  if (editor().origin() == explore::CloudEditor::Origin::kSession &&
      (live == nullptr || !live->touchRoutineRunning())) {
    inspector_->editor().appendContacts(session.contacts());
  }
  refreshCloud(false);
  if (guide_ && since_guidance_.elapsed() >= kGuidanceInterval_ms) updateGuidance();
  const double duration_s = runner_->duration_s();
  progress_->setValue(
      duration_s > 0.0 ? static_cast<int>(std::min(1.0, exploration->elapsed_s() / duration_s) * 1000) : 0);
  showStatus();
}

void MainWindow::showStatus() {
  ui_->status_panel->show(*runner_, editor().cloud(), QString::fromStdString(editor().name()));
}

void MainWindow::onFinished() {
  showTouchRoutine();  // the closing touches' calibration, when they ended the session
  updateControls();
  // A session closed by touches has its contacts computed again.
  if (const explore::Exploration* exploration = runner_->exploration();
      exploration != nullptr && exploration->session().closedAt() &&
      editor().origin() == explore::CloudEditor::Origin::kSession)
    inspector_->editor().moveContacts(exploration->session().contacts());
  refreshCloud(true);
  if (runner_->exploration() == nullptr) return;
  // The cloud is complete: its shape from scratch, as the session's report has it. The refits
  // while it grew each started from the one before, and may have kept a worse one.
  inspector_->refitShapeAfresh();
  updateGuidance();
  showStatus();
  QString message =
      tr("%1: %2 points").arg(QString::fromStdString(editor().name())).arg(editor().cloud().keptCount());
  if (plane().valid) message += tr(", sigma to the plane %1 mm").arg(mToMm(plane().sigma_m), 0, 'f', 2);
  if (const auto truth = editor().truthError()) {
    message += tr(", error against the truth %1 mm RMS").arg(mToMm(truth->rms_m), 0, 'f', 2);
  }
  statusBar()->showMessage(message);
}

void MainWindow::refreshCloud(bool rebuild) {
  const bool refit = rebuild || since_analysis_.elapsed() >= kAnalysisInterval_ms ||
                     runner_->state() != ExplorationRunner::State::kRunning;
  if (refit) since_analysis_.restart();
  inspector_->refresh(rebuild, refit);
}

void MainWindow::setLayerVisible(Layer layer, bool visible) {
  switch (layer) {
    case Layer::kHand:
      if (hand_) hand_->setVisible(visible);
      break;
    case Layer::kPoints:
      inspector_->graph().setPointsVisible(visible);
      break;
    case Layer::kPlane:
      inspector_->graph().setPlaneVisible(visible);
      break;
    case Layer::kShape:
      inspector_->shapeGraph().setVisible(visible);
      break;
    case Layer::kUncertainty:
      inspector_->setUncertaintyVisible(visible);
      break;
    case Layer::kGuidance:
      guidance_->setVisible(visible);
      break;
  }
}

bool MainWindow::offerRecovery() {
  const std::optional<QString> file = askWhichSessionToRecover(this, sessionsFolder());
  if (file) openSession(*file);
  return file.has_value();
}

void MainWindow::openCalibrationWizard(bool live_glove) {
  // The hand the sessions use: the live operator's size when set, else the default hand.
  const hand::HumanHand hand = hand::makeHumanHand(
      live_glove ? LiveDialog::rememberedSetup(Method::kBest).hand : hand::HandDimensions{});
  const explore::Exploration* exploration = runner_->exploration();
  runCalibrationWizard(this, hand.model, live_glove,
                       exploration ? exploration->calibration().profile().name() : std::string("paper-23"));
}

void MainWindow::chooseLiveDevices() {
  LiveDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return;
  const explore::LiveSetup setup = dialog.setup(choices_->method());
  if (startLive(setup)) last_live_ = std::make_unique<explore::LiveSetup>(setup);
}

void MainWindow::showHandOf(const explore::Exploration& exploration) {
  const hand::UrdfHand* robot = exploration.robotHand();
  if (robot == nullptr) {
    if (robot_drawn_) {
      if (hand_) scene_root_->removeChild(hand_->root());
      hand_.reset();
      robot_drawn_ = false;
      loadHand();
    }
    return;
  }
  if (hand_) scene_root_->removeChild(hand_->root());
  inventor::UrdfHandGraph drawn = inventor::makeUrdfHandGraph(*robot);
  for (const std::string& warning : drawn.warnings) statusBar()->showMessage(QString::fromStdString(warning));
  hand_ = std::make_unique<inventor::HandInWorld>(inventor::LoadedHand{robot->model, drawn.graph, "flat"},
                                                  exploration.band(), exploration.pipeline().T_band_wrist());
  scene_root_->addChild(hand_->root());
  hand_->setVisible(ui_->action_show_hand->isChecked());
  robot_drawn_ = true;
}

void MainWindow::loadHand() {
  try {
    hand_ = std::make_unique<inventor::HandInWorld>(inventor::loadHandModel(modelFile("hand/hand.iv")),
                                                    vision::readBandSpec(modelFile("wristband/band.yaml")),
                                                    hand::defaultT_band_wrist());
    scene_root_->addChild(hand_->root());
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Hand model not loaded"),
                         tr("%1\n\nThe 3D view shows the table only. Set HX_MODELS_DIR to the models/ folder "
                            "of Haptic Explorer.")
                             .arg(QString::fromStdString(e.what())));
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  QMainWindow::closeEvent(event);
}

QImage MainWindow::capture() { return captureWindow(this, {viewer_}); }

void MainWindow::saveImage(const QImage& image, const QString& title) {
  const QString file = chooseFileToSave(this, title, "paths/screenshots", tr("PNG images (*.png)"));
  if (file.isEmpty()) return;
  if (!image.save(file, "PNG")) {
    QMessageBox::warning(this, tr("Image not saved"),
                         tr("Could not write %1. Check that the folder exists and is writable.").arg(file));
    return;
  }
  statusBar()->showMessage(tr("Saved %1").arg(file), 5000);
}

void MainWindow::showAbout() {
  AboutDialog about(QString::fromStdString(sessionsFolder().string()), this);
  about.exec();
}

void MainWindow::restoreSettings() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (!restoreState(settings.value("window/state").toByteArray())) {
    // First start: the 3D view gets most of the width.
    resizeDocks({ui_->cameras, ui_->status}, {340, 290}, Qt::Horizontal);
  }
  last_scenario_ = settings.value("session/scenario", "circle").toString();
}

}  // namespace hx::gui
