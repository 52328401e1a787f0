// SPDX-License-Identifier: MIT
#include "main_window.h"

#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCamera.h>
#include <Inventor/nodes/SoCoordinate3.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoLightModel.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSwitch.h>
#include <Inventor/nodes/SoTransform.h>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProgressBar>
#include <QPushButton>
#include <QRubberBand>
#include <QScreen>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>

#include <random>

#include "analysis_panel.h"
#include "calibration_wizard.h"
#include "camera_view.h"
#include "core/data_paths.h"
#include "core/units.h"
#include "core/version.h"
#include "exploration_runner.h"
#include "inventor/band_graph.h"
#include "inventor/hand_graph.h"
#include "inventor/world_scene.h"
#include "io/point_cloud_io.h"
#include "live_dialog.h"
#include "record/session_file.h"
#include "session/sessions.h"
#include "sim/pose_hold.h"
#include "sim/simulated_exploration.h"
#include "soqt_setup.h"
#include "status_panel.h"
#include "window_capture.h"

namespace hx::gui {

namespace {

constexpr int kMaxRecentFiles = 8;
constexpr qint64 kAnalysisInterval_ms = 250;  // a plane refit over 100k points takes a few ms

SbVec3f toSb(const Vector3& p) {
  return SbVec3f(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
}

}  // namespace

/// Deleting points, or clearing the cloud, as one undoable step.
class EditCloudCommand : public QUndoCommand {
 public:
  EditCloudCommand(MainWindow* window, std::vector<std::size_t> indices, const QString& text)
      : QUndoCommand(text), window_(window), indices_(std::move(indices)) {}
  void redo() override { window_->applyEdit(indices_, false); }
  void undo() override { window_->applyEdit(indices_, true); }

 private:
  MainWindow* window_;
  std::vector<std::size_t> indices_;
};

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  ensureSoQtInitialized();
  setWindowIcon(QIcon(":/icons/haptic-explorer.png"));
  setWindowTitle(QString("%1 %2").arg(kProjectName, kVersion));
  // 1400 x 860 where the screen has room, and never more than it has (a 1366 x 768 laptop).
  const QRect available = QGuiApplication::primaryScreen()->availableGeometry();
  resize(std::min(1400, available.width()), std::min(860, available.height() - 40));

  scene_root_ = inventor::makeNode<SoSeparator>();
  scene_root_->setName("scene_root");
  scene_root_->addChild(inventor::makeWorldScene().get());
  addHand();
  scene_root_->addChild(cloud_graph_.root());

  auto* host = new QWidget(this);
  host->setObjectName("viewerHost");
  setCentralWidget(host);
  viewer_ = new SoQtExaminerViewer(host);
  viewer_->setSceneGraph(scene_root_.get());
  viewer_->setBackgroundColor(SbColor(0.16f, 0.19f, 0.23f));
  viewer_->setHeadlight(TRUE);
  viewer_->setCameraType(SoPerspectiveCamera::getClassTypeId());
  auto* layout = new QVBoxLayout(host);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(viewer_->getWidget());
  lookAtTheTable();
  viewer_->getGLWidget()->installEventFilter(this);
  rubber_band_ = new QRubberBand(QRubberBand::Rectangle, viewer_->getGLWidget());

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
  undo_stack_ = new QUndoStack(this);

  buildDocks();
  buildActions();
  progress_ = new QProgressBar;
  progress_->setObjectName("session_progress");
  progress_->setMaximumWidth(220);
  progress_->setRange(0, 1000);
  progress_->setFormat("%p %");
  statusBar()->addPermanentWidget(progress_);
  statusBar()->showMessage(tr("Ready"));
  restoreSettings();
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

void MainWindow::buildDocks() {
  const auto dock = [this](const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area) {
    auto* dock_widget = new QDockWidget(title, this);
    dock_widget->setObjectName(name);  // for saveState()
    dock_widget->setWidget(widget);
    addDockWidget(area, dock_widget);
    return dock_widget;
  };
  camera_view_ = new CameraView;
  auto* cameras = dock(tr("Cameras"), "cameras", camera_view_, Qt::RightDockWidgetArea);
  status_panel_ = new StatusPanel;
  auto* status = dock(tr("Session"), "status", status_panel_, Qt::LeftDockWidgetArea);
  analysis_panel_ = new AnalysisPanel;
  auto* analysis = dock(tr("Analysis"), "analysis", analysis_panel_, Qt::LeftDockWidgetArea);
  tabifyDockWidget(status, analysis);
  status->raise();
  docks_ = {cameras, status, analysis};
}

void MainWindow::buildActions() {
  const auto action = [this](const QString& text, const QKeySequence& shortcut, auto slot) {
    auto* result = new QAction(text, this);
    if (!shortcut.isEmpty()) result->setShortcut(shortcut);
    connect(result, &QAction::triggered, this, slot);
    return result;
  };

  // File
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(action(tr("&Open Cloud..."), QKeySequence::Open, &MainWindow::chooseCloudFile));
  file->addAction(
      action(tr("Open &Session..."), QKeySequence("Ctrl+Shift+O"), &MainWindow::chooseSessionFile));
  recent_menu_ = file->addMenu(tr("Open &Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  auto* export_action = action(tr("&Export Cloud..."), QKeySequence("Ctrl+E"), &MainWindow::chooseExportFile);
  export_action->setObjectName("export_cloud");
  file->addAction(export_action);
  file->addAction(
      action(tr("Save 3D &View Image..."), QKeySequence("Ctrl+Shift+E"), &MainWindow::saveViewImage));
  file->addAction(
      action(tr("Save Window &Screenshot..."), QKeySequence("Ctrl+Shift+S"), &MainWindow::saveScreenshot));
  file->addSeparator();
  file->addAction(action(tr("&Quit"), QKeySequence::Quit, &QWidget::close));

  // Edit
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_stack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_stack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  inspect_action_ = new QAction(tr("&Inspect (pick, select)"), this);
  inspect_action_->setCheckable(true);
  inspect_action_->setShortcut(QKeySequence("I"));
  inspect_action_->setToolTip(
      tr("Click a point to see its finger, time and quality; drag a rectangle to select "
         "(Shift adds). The view turns with the mouse again when this is off."));
  edit->addAction(inspect_action_);
  edit->addAction(action(tr("&Delete Selected Points"), QKeySequence::Delete, &MainWindow::deleteSelection));
  edit->addAction(action(tr("Select &None"), QKeySequence("Esc"), [this] {
    selection_.clear();
    refreshCloud(false);
  }));
  edit->addAction(action(tr("&Clear the Cloud"), QKeySequence("Ctrl+Shift+Del"), &MainWindow::clearCloud));

  // Session
  QMenu* session = menuBar()->addMenu(tr("&Session"));
  QMenu* scenarios = session->addMenu(tr("Simulated &Scenario"));
  for (const char* name : {"circle", "triangle", "grid", "box"}) {
    scenarios->addAction(QString(name), this, [this, name] { startSimulation(name); });
  }
  scenarios->addSeparator();
  scenarios->addAction(tr("Scenario &File..."), this, &MainWindow::chooseScenarioFile);
  start_action_ = action(tr("&Start"), QKeySequence("F5"), [this] {
    if (runner_->state() == ExplorationRunner::State::kPaused) {
      runner_->resume();
    } else {
      startSimulation(last_scenario_);
    }
    updateControls();
  });
  pause_action_ = action(tr("&Pause"), QKeySequence("F6"), [this] {
    runner_->pause();
    updateControls();
  });
  stop_action_ = action(tr("S&top"), QKeySequence("Shift+F5"), [this] {
    runner_->stop();
    updateControls();
  });
  session->addAction(start_action_);
  session->addAction(pause_action_);
  session->addAction(stop_action_);
  session->addSeparator();
  session->addAction(
      action(tr("&Calibrate the Glove..."), QKeySequence("Ctrl+K"), &MainWindow::openCalibrationWizard));
  session->addSeparator();
  record_action_ = new QAction(tr("&Record Sessions"), this);
  record_action_->setCheckable(true);
  record_action_->setChecked(QSettings().value("session/record", true).toBool());
  record_action_->setToolTip(tr("Record every simulated session crash-safely into %1")
                                 .arg(QString::fromStdString(sessionsFolder().string())));
  connect(record_action_, &QAction::toggled, this,
          [](bool on) { QSettings().setValue("session/record", on); });
  session->addAction(record_action_);
  session->addAction(tr("Show the Sessions &Folder"), this, [this] {
    QMessageBox::information(this, tr("Sessions"),
                             tr("Recorded sessions are in\n%1\n\nOpen one with File > Open Session.")
                                 .arg(QString::fromStdString(sessionsFolder().string())));
  });

  // View
  view_menu_ = menuBar()->addMenu(tr("&View"));
  view_menu_->addAction(action(tr("View the &Table"), QKeySequence("Ctrl+T"), &MainWindow::lookAtTheTable));
  view_menu_->addAction(action(tr("View &All"), QKeySequence("Home"), [this] { viewer_->viewAll(); }));
  view_menu_->addSeparator();
  const std::pair<Layer, QString> layers[] = {{Layer::kHand, tr("Show the &Hand")},
                                              {Layer::kPoints, tr("Show the &Points")},
                                              {Layer::kPlane, tr("Show the Fitted P&lane")}};
  for (const auto& [layer, text] : layers) {
    auto* toggle = new QAction(text, this);
    toggle->setCheckable(true);
    const QString key = QString("view/layer%1").arg(static_cast<int>(layer));
    toggle->setChecked(QSettings().value(key, true).toBool());
    connect(toggle, &QAction::toggled, this, [this, layer = layer, key](bool on) {
      QSettings().setValue(key, on);
      setLayerVisible(layer, on);
    });
    setLayerVisible(layer, toggle->isChecked());
    view_menu_->addAction(toggle);
  }
  view_menu_->addSeparator();
  for (QDockWidget* dock : docks_) view_menu_->addAction(dock->toggleViewAction());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(action(tr("&About Haptic Explorer"), QKeySequence("F1"), &MainWindow::showAbout));

  // The tool bar: the session controls a person reaches for during a session.
  QToolBar* tools = addToolBar(tr("Session"));
  tools->setObjectName("session_tools");
  tools->addAction(start_action_);
  tools->addAction(pause_action_);
  tools->addAction(stop_action_);
  tools->addSeparator();
  tools->addWidget(new QLabel(tr(" Method ")));
  method_box_ = new QComboBox;
  method_box_->setObjectName("method");
  method_box_->addItem(tr("best"), "best");
  method_box_->addItem(tr("paper"), "paper");
  method_box_->setToolTip(
      tr("paper: the paper's tracker and fusion; best: ours. Switching restarts the scenario, "
         "or replays the session with the other method."));
  method_box_->setCurrentIndex(method_box_->findData(QSettings().value("session/method", "best")));
  connect(method_box_, qOverload<int>(&QComboBox::activated), this, [this] {
    QSettings().setValue("session/method", method_box_->currentData());
    restartWithMethod(chosenMethod());
  });
  tools->addWidget(method_box_);
  tools->addWidget(new QLabel(tr(" Speed ")));
  speed_box_ = new QComboBox;
  speed_box_->setObjectName("speed");
  speed_box_->addItem(tr("1x"), 1.0);
  speed_box_->addItem(tr("4x"), 4.0);
  speed_box_->addItem(tr("as fast as possible"), 0.0);
  connect(speed_box_, qOverload<int>(&QComboBox::activated), this,
          [this] { runner_->setSpeed(speed_box_->currentData().toDouble()); });
  tools->addWidget(speed_box_);
  tools->addSeparator();
  tools->addAction(inspect_action_);
  tools->addWidget(new QLabel(tr(" Colour ")));
  colouring_box_ = new QComboBox;
  colouring_box_->setObjectName("colouring");
  colouring_box_->addItem(tr("by distance to the plane"), static_cast<int>(Colouring::kBySignedDistance));
  colouring_box_->addItem(tr("by finger"), static_cast<int>(Colouring::kByFinger));
  connect(colouring_box_, qOverload<int>(&QComboBox::activated), this,
          [this] { setColouring(static_cast<Colouring>(colouring_box_->currentData().toInt())); });
  tools->addWidget(colouring_box_);
}

void MainWindow::updateControls() {
  const ExplorationRunner::State state = runner_->state();
  const bool active =
      state == ExplorationRunner::State::kRunning || state == ExplorationRunner::State::kPaused;
  start_action_->setEnabled(state != ExplorationRunner::State::kRunning);
  start_action_->setText(state == ExplorationRunner::State::kPaused ? tr("&Resume") : tr("&Start"));
  pause_action_->setEnabled(state == ExplorationRunner::State::kRunning);
  stop_action_->setEnabled(active);
}

Method MainWindow::chosenMethod() const {
  return methodFromName(method_box_->currentData().toString().toStdString());
}

void MainWindow::startSimulation(const QString& scenario_name) {
  std::filesystem::path session_file;
  if (record_action_->isChecked()) {
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz");
    session_file =
        sessionsFolder() / (QFileInfo(scenario_name).baseName() + "-" + stamp + ".hxsession").toStdString();
  }
  statusBar()->showMessage(tr("Calibrating the glove: the simulated operator holds the poses ..."));
  QApplication::processEvents();
  try {
    runner_->startScenario(scenario_name.toStdString(), chosenMethod(), session_file);
  } catch (const std::exception& e) {
    statusBar()->showMessage(tr("Scenario not started"), 5000);
    QMessageBox::warning(
        this, tr("Scenario not started"),
        tr("%1\n\nChoose one of circle, triangle, grid, box, or a scenario file (docs/scenarios.md).")
            .arg(QString::fromStdString(e.what())));
    updateControls();
    return;
  }
  last_scenario_ = scenario_name;
  QSettings().setValue("session/scenario", scenario_name);
  showNewSession(
      tr("%1 (simulated, %2 method)")
          .arg(QString::fromStdString(runner_->exploration()->name()), methodName(chosenMethod())));
  statusBar()->showMessage(tr("Exploring %1").arg(cloud_name_));
}

void MainWindow::showNewSession(const QString& name) {
  runner_->setSpeed(speed_box_->currentData().toDouble());
  cloud_.clear();
  cloud_origin_ = CloudOrigin::kSession;
  cloud_name_ = name;
  const explore::ExplorationTruth* truth = runner_->exploration()->truth();
  truth_ = truth ? truth->geometry : std::vector<explore::Segment>{};
  selection_.clear();
  undo_stack_->clear();
  showObject(runner_->exploration());
  if (hand_model_) hand_poser_ = std::make_unique<inventor::HandPoser>(hand_graph_.get(), *hand_model_);
  refreshCloud(true);
  updateControls();
}

bool MainWindow::startLive(const explore::LiveSetup& setup) {
  std::filesystem::path session_file;
  if (record_action_->isChecked()) {
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss-zzz");
    session_file = sessionsFolder() / ("live-" + stamp + ".hxsession").toStdString();
  }
  try {
    runner_->startLive(setup, session_file);
  } catch (const std::exception& e) {
    QMessageBox::warning(
        this, tr("Live devices not started"),
        tr("%1\n\nThe session shown is unchanged. Check that the glove is connected and its port "
           "is right (cyberglove:/dev/ttyUSB0, ascii:DEVICE@BAUD, udp:PORT), that the cameras are "
           "plugged in, and that the calibration files exist.")
            .arg(QString::fromStdString(e.what())));
    updateControls();
    return false;
  }
  showNewSession(tr("live devices (%1 method)").arg(methodName(setup.method)));
  statusBar()->showMessage(
      tr("Exploring from %1").arg(QString::fromStdString(runner_->exploration()->name())));
  return true;
}

void MainWindow::openSession(const QString& file, std::optional<Method> method) {
  try {
    runner_->startReplay(file.toStdString(), method);
  } catch (const std::exception& e) {
    QMessageBox::warning(
        this, tr("Session not opened"),
        tr("%1\n\nThe session shown is unchanged. Open a .hxsession file recorded by Haptic Explorer "
           "(hx explore --session, or this window).")
            .arg(QString::fromStdString(e.what())));
    return;
  }
  addRecentFile(file);
  // The method box shows what the replay runs: the recorded method unless one was chosen.
  const QString method_name =
      method ? methodName(*method) : QString(methodName(runner_->playbackConfig().method));
  method_box_->setCurrentIndex(std::max(0, method_box_->findData(method_name)));
  showNewSession(tr("replay of %1").arg(QFileInfo(file).fileName()));
  statusBar()->showMessage(tr("Replaying %1").arg(file));
}

void MainWindow::openCloud(const QString& file) {
  explore::ContactCloud opened;
  try {
    opened = explore::ContactCloud::fromPointCloud(io::readPointCloud(file.toStdString()));
  } catch (const std::exception& e) {
    QMessageBox::warning(
        this, tr("Cloud not opened"),
        tr("%1\n\nThe cloud shown is unchanged. Haptic Explorer opens PLY, PCD, XYZ and CSV point "
           "clouds in millimetres.")
            .arg(QString::fromStdString(e.what())));
    return;
  }
  runner_->stop();
  addRecentFile(file);
  cloud_ = std::move(opened);
  cloud_origin_ = CloudOrigin::kFile;
  cloud_name_ = QFileInfo(file).fileName();
  truth_.clear();
  selection_.clear();
  undo_stack_->clear();
  showObject(nullptr);
  refreshCloud(true);
  viewer_->viewAll();
  statusBar()->showMessage(tr("Opened %1: %2 points").arg(file).arg(cloud_.size()), 5000);
  updateControls();
}

bool MainWindow::exportCloud(const QString& file) {
  try {
    const PointCloud cloud = cloud_.exportCloud(truth_);
    io::writePointCloud(cloud, file.toStdString());
  } catch (const std::exception& e) {
    QMessageBox::warning(
        this, tr("Cloud not exported"),
        tr("%1\n\nAny file that was there is unchanged. Choose a .ply, .pcd, .xyz or .csv name in a "
           "writable folder.")
            .arg(QString::fromStdString(e.what())));
    return false;
  }
  statusBar()->showMessage(tr("Exported %1 points to %2").arg(cloud_.keptCount()).arg(file), 5000);
  return true;
}

void MainWindow::restartWithMethod(Method method) {
  if (cloud_origin_ != CloudOrigin::kSession || runner_->exploration() == nullptr) return;
  if (runner_->replaying()) {
    openSession(QString::fromStdString(runner_->sessionFile().string()), method);
  } else if (runner_->exploration()->truth() == nullptr && last_live_) {
    last_live_->method = method;
    startLive(*last_live_);
  } else {
    startSimulation(last_scenario_);
  }
}

void MainWindow::showObject(const explore::Exploration* exploration) {
  if (object_node_ != nullptr) scene_root_->removeChild(object_node_);
  object_node_ = nullptr;
  if (exploration == nullptr) return;
  // The object's contour or edges, as printed or built.
  object_node_ = new SoSeparator;
  object_node_->setName("scenario_object");
  auto* unlit = new SoLightModel;
  unlit->model = SoLightModel::BASE_COLOR;
  object_node_->addChild(unlit);
  auto* ink = new SoBaseColor;
  ink->rgb.setValue(0.1f, 0.1f, 0.12f);
  object_node_->addChild(ink);
  auto* style = new SoDrawStyle;
  style->lineWidth = 2.0f;
  object_node_->addChild(style);
  auto* coordinates = new SoCoordinate3;
  auto* lines = new SoLineSet;
  int n = 0, stroke_index = 0;
  // The object is known in simulation only.
  if (const explore::ExplorationTruth* truth = exploration->truth()) {
    for (const explore::Segment& segment : truth->geometry) {
      coordinates->point.set1Value(n++, toSb(segment.a + Vector3(0, 0, 0.0005)));
      coordinates->point.set1Value(n++, toSb(segment.b + Vector3(0, 0, 0.0005)));
      lines->numVertices.set1Value(stroke_index++, 2);
    }
  }
  object_node_->addChild(coordinates);
  object_node_->addChild(lines);
  // The cameras' viewing pyramids, out to the table.
  object_node_->addChild(
      inventor::makeCameraFrustums(exploration->rig(), exploration->T_world_left(), 0.35).get());
  scene_root_->addChild(object_node_);
}

void MainWindow::onAdvanced() {
  const explore::Exploration* exploration = runner_->exploration();
  if (exploration == nullptr) return;
  const explore::ExplorationSession& session = exploration->session();
  if (session.lastWristPose() && hand_pose_ != nullptr) {
    const Transform3& T_world_wrist = *session.lastWristPose();
    const Quaternion q(T_world_wrist.linear());
    hand_pose_->translation.setValue(toSb(T_world_wrist.translation()));
    hand_pose_->rotation.setValue(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                  static_cast<float>(q.z()), static_cast<float>(q.w()));
    if (hand_poser_ && session.lastJointAngles().size() == hand_model_->dof()) {
      hand_poser_->setJointAngles(session.lastJointAngles());
    }
  }
  if (camera_view_->isVisible() && !exploration->lastFrame().left.empty()) {
    camera_view_->show(exploration->lastFrame(), exploration->band(), exploration->rig(),
                       exploration->lastTrack());
  }
  if (cloud_origin_ == CloudOrigin::kSession && session.contacts().size() > cloud_.size()) {
    cloud_.appendContacts(session.contacts(), cloud_.size());
  }
  refreshCloud(false);
  const double duration_s = runner_->duration_s();
  progress_->setValue(
      duration_s > 0.0 ? static_cast<int>(std::min(1.0, exploration->elapsed_s() / duration_s) * 1000) : 0);
  status_panel_->show(*runner_, cloud_, cloud_name_);
}

void MainWindow::onFinished() {
  updateControls();
  refreshCloud(false);
  refreshAnalysis();
  if (runner_->exploration() == nullptr) return;
  status_panel_->show(*runner_, cloud_, cloud_name_);
  QString message = tr("%1: %2 points").arg(cloud_name_).arg(cloud_.keptCount());
  if (plane_.valid) message += tr(", sigma to the plane %1 mm").arg(mToMm(plane_.sigma_m), 0, 'f', 2);
  if (!truth_.empty() && cloud_.keptCount() > 0) {
    message += tr(", error against the truth %1 mm RMS")
                   .arg(mToMm(explore::truthError(cloud_.keptPositions(), truth_).rms_m), 0, 'f', 2);
  }
  statusBar()->showMessage(message);
}

std::vector<inventor::Rgb> MainWindow::coloursOf(const std::vector<std::size_t>& indices) const {
  // The plane's signed distances are per kept point, in kept order: map cloud index -> rank.
  std::vector<inventor::Rgb> colours;
  colours.reserve(indices.size());
  std::vector<std::size_t> selected = selection_;
  std::sort(selected.begin(), selected.end());
  std::size_t rank = 0;
  const bool by_distance = colouring_ == Colouring::kBySignedDistance && plane_.valid;
  std::vector<std::size_t> kept_rank;
  if (by_distance) {
    kept_rank.assign(cloud_.size(), 0);
    for (std::size_t i = 0; i < cloud_.size(); ++i) {
      if (!cloud_.isDeleted(i)) kept_rank[i] = rank++;
    }
  }
  for (std::size_t index : indices) {
    if (std::binary_search(selected.begin(), selected.end(), index)) {
      colours.push_back(kSelectedColour);
    } else if (by_distance && kept_rank[index] < plane_.signed_distances_m.size()) {
      colours.push_back(signedDistanceColour(plane_.signed_distances_m[kept_rank[index]], plane_.sigma_m));
    } else if (colouring_ == Colouring::kBySignedDistance) {
      colours.push_back(signedDistanceColour(0.0, 0.0));  // no plane yet
    } else {
      colours.push_back(fingerColour(cloud_.point(index).finger));
    }
  }
  return colours;
}

void MainWindow::refreshCloud(bool rebuild) {
  const bool analyse = rebuild || since_analysis_.elapsed() >= kAnalysisInterval_ms ||
                       runner_->state() != ExplorationRunner::State::kRunning;
  if (analyse) refreshAnalysis();
  // Only new points are written while a session grows; edits rebuild.
  const bool prefix = shown_.size() <= cloud_.keptCount();
  if (rebuild || !prefix) {
    shown_ = cloud_.keptIndices();
    std::vector<Vector3> positions;
    positions.reserve(shown_.size());
    for (std::size_t i : shown_) positions.push_back(cloud_.point(i).p_world);
    cloud_graph_.reset(positions, coloursOf(shown_));
  } else {
    const std::size_t next = shown_.empty() ? 0 : shown_.back() + 1;
    std::vector<std::size_t> added;
    for (std::size_t i = next; i < cloud_.size(); ++i) {
      if (!cloud_.isDeleted(i)) added.push_back(i);
    }
    if (analyse) cloud_graph_.recolour(coloursOf(shown_));
    std::vector<Vector3> positions;
    for (std::size_t i : added) positions.push_back(cloud_.point(i).p_world);
    cloud_graph_.append(positions, coloursOf(added));
    shown_.insert(shown_.end(), added.begin(), added.end());
  }
}

void MainWindow::refreshAnalysis() {
  since_analysis_.restart();
  const std::vector<Vector3> kept = cloud_.keptPositions();
  plane_ = explore::fitPlane(kept);
  // A 3D object (the box) gets its fitted box; a flat one its plane.
  const explore::ExplorationTruth* truth_of_session =
      cloud_origin_ == CloudOrigin::kSession && runner_->exploration() ? runner_->exploration()->truth()
                                                                       : nullptr;
  const bool solid = truth_of_session != nullptr && truth_of_session->solid;
  const explore::BoxFit box = solid ? explore::fitUprightBox(kept) : explore::BoxFit{};
  cloud_graph_.showBox(
      box.valid ? std::optional<inventor::BoxShape>(inventor::BoxShape{box.centre, box.yaw_rad, box.edges_m})
                : std::nullopt);
  if (plane_.valid && !solid) {
    cloud_graph_.showPlane(
        inventor::planeOver(kept, plane_.centroid, plane_.normal, 0.01,
                            tr("sigma %1 mm").arg(mToMm(plane_.sigma_m), 0, 'f', 2).toStdString()));
  } else {
    cloud_graph_.showPlane(std::nullopt);
  }
  std::optional<explore::TruthError> truth;
  if (!truth_.empty() && !kept.empty()) truth = explore::truthError(kept, truth_);
  analysis_panel_->show(plane_, kept.size(), truth);
}

void MainWindow::setColouring(Colouring colouring) {
  colouring_ = colouring;
  colouring_box_->setCurrentIndex(colouring_box_->findData(static_cast<int>(colouring)));
  QSettings().setValue("view/colouring", static_cast<int>(colouring));
  refreshCloud(true);
}

void MainWindow::setLayerVisible(Layer layer, bool visible) {
  switch (layer) {
    case Layer::kHand:
      if (hand_switch_ != nullptr) hand_switch_->whichChild = visible ? 0 : SO_SWITCH_NONE;
      break;
    case Layer::kPoints:
      cloud_graph_.setPointsVisible(visible);
      break;
    case Layer::kPlane:
      cloud_graph_.setPlaneVisible(visible);
      break;
  }
}

SbViewVolume MainWindow::viewVolume() const {
  const SbVec2s size = viewer_->getViewportRegion().getWindowSize();
  const float aspect = size[1] > 0 ? static_cast<float>(size[0]) / static_cast<float>(size[1]) : 1.0f;
  return viewer_->getCamera()->getViewVolume(aspect);
}

void MainWindow::selectRegion(const SbBox2f& region, bool add) {
  std::vector<Vector3> positions;
  positions.reserve(shown_.size());
  for (std::size_t i : shown_) positions.push_back(cloud_.point(i).p_world);
  if (!add) selection_.clear();
  for (std::size_t rank : inventor::pointsInRegion(viewVolume(), positions, region))
    selection_.push_back(shown_[rank]);
  std::sort(selection_.begin(), selection_.end());
  selection_.erase(std::unique(selection_.begin(), selection_.end()), selection_.end());
  refreshCloud(true);
  statusBar()->showMessage(
      tr("%1 points selected: Delete removes them, Ctrl+Z brings them back").arg(selection_.size()), 5000);
}

void MainWindow::selectNear(const SbVec2f& position) {
  std::vector<Vector3> positions;
  positions.reserve(shown_.size());
  for (std::size_t i : shown_) positions.push_back(cloud_.point(i).p_world);
  const SbVec2s size = viewer_->getViewportRegion().getWindowSize();
  const float aspect = size[1] > 0 ? static_cast<float>(size[0]) / static_cast<float>(size[1]) : 1.0f;
  const std::optional<std::size_t> rank =
      inventor::pointNear(viewVolume(), positions, position, 8.0f / std::max<short>(size[1], 1), aspect);
  selection_.clear();
  if (rank) selection_.push_back(shown_[*rank]);
  showPicked(rank ? std::optional<std::size_t>(shown_[*rank]) : std::nullopt);
  refreshCloud(true);
}

void MainWindow::showPicked(std::optional<std::size_t> index) {
  analysis_panel_->showPicked(index ? std::optional<explore::CloudPoint>(cloud_.point(*index)) : std::nullopt,
                              index.value_or(0));
}

void MainWindow::deleteSelection() {
  if (selection_.empty()) {
    statusBar()->showMessage(tr("Nothing selected: turn on Inspect (I), then drag a rectangle over points"),
                             5000);
    return;
  }
  undo_stack_->push(new EditCloudCommand(this, selection_, tr("Delete %1 points").arg(selection_.size())));
  selection_.clear();
}

void MainWindow::clearCloud() {
  const std::vector<std::size_t> kept = cloud_.keptIndices();
  if (kept.empty()) return;
  undo_stack_->push(new EditCloudCommand(this, kept, tr("Clear %1 points").arg(kept.size())));
}

void MainWindow::applyEdit(const std::vector<std::size_t>& indices, bool restore) {
  if (restore) {
    cloud_.restore(indices);
  } else {
    cloud_.remove(indices);
  }
  // The recording keeps every edit: contact n is cloud index n - 1.
  record::SessionWriter* writer = runner_->writer();
  if (cloud_origin_ == CloudOrigin::kSession && writer != nullptr && !runner_->replaying() &&
      runner_->state() != ExplorationRunner::State::kFailed) {
    std::vector<long long> numbers;
    numbers.reserve(indices.size());
    for (std::size_t index : indices) numbers.push_back(static_cast<long long>(index) + 1);
    try {
      writer->editContacts(numbers, restore ? record::ContactEdit::kRestore : record::ContactEdit::kDelete);
    } catch (const std::exception& e) {
      statusBar()->showMessage(
          tr("The edit is shown but not recorded: %1").arg(QString::fromStdString(e.what())));
    }
  }
  refreshCloud(true);
  if (runner_->exploration() != nullptr) status_panel_->show(*runner_, cloud_, cloud_name_);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (inspect_action_ == nullptr || watched != viewer_->getGLWidget() || !inspect_action_->isChecked()) {
    return QMainWindow::eventFilter(watched, event);
  }
  // In inspect mode the mouse picks and selects instead of turning the view.
  auto* widget = viewer_->getGLWidget();
  const auto normalised = [widget](const QPoint& p) {
    return SbVec2f(static_cast<float>(p.x()) / static_cast<float>(std::max(widget->width(), 1)),
                   1.0f - static_cast<float>(p.y()) / static_cast<float>(std::max(widget->height(), 1)));
  };
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return true;
      press_position_ = mouse->pos();
      pressing_ = true;
      rubber_band_->setGeometry(QRect(press_position_, QSize()));
      rubber_band_->show();
      return true;
    }
    case QEvent::MouseMove:
      if (pressing_)
        rubber_band_->setGeometry(
            QRect(press_position_, static_cast<QMouseEvent*>(event)->pos()).normalized());
      return true;
    case QEvent::MouseButtonRelease: {
      if (!pressing_) return true;
      pressing_ = false;
      rubber_band_->hide();
      auto* mouse = static_cast<QMouseEvent*>(event);
      const QRect dragged = QRect(press_position_, mouse->pos()).normalized();
      if (dragged.width() < 4 && dragged.height() < 4) {
        selectNear(normalised(mouse->pos()));
      } else {
        const SbVec2f a = normalised(dragged.bottomLeft()), b = normalised(dragged.topRight());
        selectRegion(SbBox2f(a[0], a[1], b[0], b[1]), mouse->modifiers() & Qt::ShiftModifier);
      }
      return true;
    }
    case QEvent::MouseButtonDblClick:
      return true;
    default:
      return QMainWindow::eventFilter(watched, event);
  }
}

bool MainWindow::offerRecovery() {
  QSettings settings;
  QStringList dismissed = settings.value("recovery/dismissed").toStringList();
  for (const session::IncompleteSession& incomplete : session::incompleteSessions(sessionsFolder())) {
    const QString file = QString::fromStdString(incomplete.file.string());
    if (dismissed.contains(file)) continue;
    const record::SessionInfo& info = incomplete.info;
    QMessageBox box(
        QMessageBox::Question, tr("Recover a session?"),
        tr("The session %1 (%2, %3 contacts, %4 s) did not end normally: the window or the machine "
           "stopped while it was recording.\n\nEvery contact it acknowledged is in the file. Replay it now?")
            .arg(QFileInfo(file).fileName(), QString::fromStdString(info.config.scenario_name))
            .arg(info.contacts)
            .arg(info.duration_s, 0, 'f', 1),
        QMessageBox::NoButton, this);
    QPushButton* recover = box.addButton(tr("Replay"), QMessageBox::AcceptRole);
    box.addButton(tr("Not now"), QMessageBox::RejectRole);
    QPushButton* never = box.addButton(tr("Do not ask again"), QMessageBox::DestructiveRole);
    box.setObjectName("recovery_prompt");
    box.exec();
    if (box.clickedButton() == recover) {
      dismissed.append(file);
      settings.setValue("recovery/dismissed", dismissed);
      openSession(file);
      return true;
    }
    if (box.clickedButton() == never) {
      dismissed.append(file);
      settings.setValue("recovery/dismissed", dismissed);
    }
  }
  return false;
}

void MainWindow::openCalibrationWizard(bool live_glove) {
  if (!hand_model_) {
    QMessageBox::warning(this, tr("Calibration"),
                         tr("The hand model is not loaded; set HX_MODELS_DIR to the models/ folder."));
    return;
  }
  // The live glove's profile is the one set with it; otherwise the running session's.
  const std::string profile_name =
      live_glove ? QSettings().value("live/profile", "paper-23").toString().toStdString()
      : runner_->exploration() != nullptr ? runner_->exploration()->calibration().profile().name()
                                          : std::string("paper-23");
  std::unique_ptr<glove::GloveProfile> profile;
  try {
    profile = std::make_unique<glove::GloveProfile>(
        glove::readGloveProfile(glove::gloveProfilePath(profile_name), *hand_model_));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Calibration"), QString::fromStdString(e.what()));
    return;
  }
  CalibrationWizard::TakePose take_pose;
  if (live_glove) {
    // The glove of Session > Live Devices, read for a second per pose.
    const QString spec = QSettings().value("live/glove").toString();
    if (spec.isEmpty()) {
      QMessageBox::information(this, tr("Calibration"),
                               tr("Set the glove's port in Session > Live Devices first."));
      return;
    }
    take_pose = takePosesFromDevice(spec.toStdString(), *profile);
  } else {
    // The simulated operator takes each pose when asked, as `hx glove calibrate --simulate`.
    glove::SimulatedGloveOptions options;
    auto glove = std::make_shared<glove::SimulatedGlove>(*profile, *hand_model_, options);
    auto rng = std::make_shared<std::mt19937_64>(options.seed + 1);
    const hand::HandModel& model = *hand_model_;
    take_pose = [glove, rng, &model](const std::string& pose) {
      return sim::simulatePoseHold(*glove, model, pose, {}, *rng);
    };
  }
  CalibrationWizard wizard(*profile, *hand_model_, take_pose, this);
  wizard.exec();
}

void MainWindow::chooseLiveDevices() {
  LiveDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return;
  const explore::LiveSetup setup = dialog.setup(chosenMethod());
  if (startLive(setup)) last_live_ = std::make_unique<explore::LiveSetup>(setup);
}

void MainWindow::chooseScenarioFile() {
  QSettings settings;
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open a scenario"), settings.value("paths/scenarios").toString(),
                                   tr("Scenarios (*.yaml *.yml)"));
  if (file.isEmpty()) return;
  settings.setValue("paths/scenarios", QFileInfo(file).absolutePath());
  startSimulation(file);
}

void MainWindow::chooseSessionFile() {
  QSettings settings;
  const QString folder =
      settings.value("paths/sessions", QString::fromStdString(sessionsFolder().string())).toString();
  const QString file = QFileDialog::getOpenFileName(this, tr("Open a recorded session"), folder,
                                                    tr("Sessions (*.hxsession *.hxs);;All files (*)"));
  if (file.isEmpty()) return;
  settings.setValue("paths/sessions", QFileInfo(file).absolutePath());
  openSession(file);
}

void MainWindow::chooseCloudFile() {
  QSettings settings;
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open a point cloud"), settings.value("paths/clouds").toString(),
                                   tr("Point clouds (*.ply *.pcd *.xyz *.csv);;All files (*)"));
  if (file.isEmpty()) return;
  settings.setValue("paths/clouds", QFileInfo(file).absolutePath());
  openCloud(file);
}

void MainWindow::chooseExportFile() {
  if (cloud_.keptCount() == 0) {
    QMessageBox::information(this, tr("Nothing to export"), tr("The cloud has no points yet."));
    return;
  }
  QSettings settings;
  QString filter = settings.value("paths/export_filter", "PLY (*.ply)").toString();
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Export the cloud"), settings.value("paths/exports").toString(),
                                   "PLY (*.ply);;PCD (*.pcd);;XYZ (*.xyz);;CSV (*.csv)", &filter);
  if (file.isEmpty()) return;
  settings.setValue("paths/exports", QFileInfo(file).absolutePath());
  settings.setValue("paths/export_filter", filter);
  QString named = file;
  if (QFileInfo(file).suffix().isEmpty()) named += "." + filter.section('.', 1).section(')', 0, 0);
  exportCloud(named);
}

void MainWindow::addRecentFile(const QString& file) {
  QSettings settings;
  QStringList recent = settings.value("recent/files").toStringList();
  const QString absolute = QFileInfo(file).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kMaxRecentFiles) recent.removeLast();
  settings.setValue("recent/files", recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList recent = QSettings().value("recent/files").toStringList();
  for (const QString& file : recent) {
    recent_menu_
        ->addAction(QFileInfo(file).fileName(), this,
                    [this, file] {
                      if (file.endsWith(".hxsession") || file.endsWith(".hxs")) {
                        openSession(file);
                      } else {
                        openCloud(file);
                      }
                    })
        ->setToolTip(file);
  }
  recent_menu_->setEnabled(!recent.isEmpty());
}

void MainWindow::addHand() {
  const std::filesystem::path file = modelFile("hand/hand.iv");
  try {
    inventor::LoadedHand loaded = inventor::loadHandModel(file);
    // Until a session drives it, the hand rests above the table, index finger pointing down.
    hand::JointVector theta = loaded.model.configuration("flat");
    for (const char* joint : {"middle", "ring", "little"}) {
      theta[*loaded.model.findJoint(std::string(joint) + "_mcp_flexion")] = degToRad(70);
      theta[*loaded.model.findJoint(std::string(joint) + "_pip")] = degToRad(90);
      theta[*loaded.model.findJoint(std::string(joint) + "_dip")] = degToRad(50);
    }
    theta[*loaded.model.findJoint("index_mcp_flexion")] = degToRad(25);
    theta[*loaded.model.findJoint("index_pip")] = degToRad(20);
    hand_poser_ = std::make_unique<inventor::HandPoser>(loaded.graph.get(), loaded.model);
    hand_poser_->setJointAngles(theta);

    auto* placed = new SoSeparator;
    placed->setName("hand_in_world");
    hand_pose_ = new SoTransform;
    hand_pose_->setName("T_world_wrist");
    hand_pose_->translation.setValue(-0.12f, 0.0f, 0.16f);
    hand_pose_->rotation.setValue(SbVec3f(0, 1, 0), static_cast<float>(degToRad(30)));
    placed->addChild(hand_pose_);
    placed->addChild(loaded.graph.get());
    hand_graph_ = loaded.graph;
    // The wristband where the setup puts it on the forearm.
    auto* band_pose = new SoTransform;
    band_pose->setName("T_wrist_band");
    const Transform3 T_wrist_band = hand::defaultT_band_wrist().inverse();
    const Quaternion q(T_wrist_band.linear());
    band_pose->translation.setValue(toSb(T_wrist_band.translation()));
    band_pose->rotation.setValue(static_cast<float>(q.x()), static_cast<float>(q.y()),
                                 static_cast<float>(q.z()), static_cast<float>(q.w()));
    auto* band = new SoSeparator;
    band->addChild(band_pose);
    band->addChild(inventor::makeBandGraph(vision::readBandSpec(modelFile("wristband/band.yaml"))).get());
    placed->addChild(band);
    hand_switch_ = new SoSwitch;
    hand_switch_->setName("hand_layer");
    hand_switch_->whichChild = 0;
    hand_switch_->addChild(placed);
    scene_root_->addChild(hand_switch_);
    hand_model_ = std::make_unique<hand::HandModel>(std::move(loaded.model));
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Hand model not loaded"),
                         tr("%1\n\nThe 3D view shows the table only. Set HX_MODELS_DIR to the models/ folder "
                            "of Haptic Explorer.")
                             .arg(QString::fromStdString(e.what())));
  }
}

void MainWindow::lookAtTheTable() {
  SoCamera* camera = viewer_->getCamera();
  if (camera == nullptr) return;
  camera->position.setValue(0.30f, -0.42f, 0.36f);
  camera->pointAt(SbVec3f(-0.03f, 0.0f, 0.09f), SbVec3f(0.0f, 0.0f, 1.0f));
  camera->nearDistance = 0.01f;
  camera->farDistance = 10.0f;
  camera->focalDistance = 0.6f;
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (!first_show_) return;
  first_show_ = false;
  // SoQt's GL viewport keeps the widget's initial size (about 100 x 30 pixels) until the
  // window is resized after it has been shown; nudge it once.
  QTimer::singleShot(0, this, [this] {
    const QSize size = this->size();
    resize(size.width() + 1, size.height());
    QTimer::singleShot(0, this, [this, size] { resize(size); });
  });
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  QMainWindow::closeEvent(event);
}

QImage MainWindow::capture() { return captureWindow(this, {viewer_}); }

void MainWindow::saveScreenshot() {
  QSettings settings;
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Save a screenshot of the window"),
                                   settings.value("paths/screenshots").toString(), tr("PNG images (*.png)"));
  if (file.isEmpty()) return;
  if (!capture().save(file, "PNG")) {
    QMessageBox::warning(this, tr("Screenshot not saved"),
                         tr("Could not write %1. Check that the folder exists and is writable.").arg(file));
    return;
  }
  settings.setValue("paths/screenshots", QFileInfo(file).absolutePath());
  statusBar()->showMessage(tr("Saved %1").arg(file), 5000);
}

void MainWindow::saveViewImage() {
  QSettings settings;
  const QString file =
      QFileDialog::getSaveFileName(this, tr("Save the 3D view as an image"),
                                   settings.value("paths/screenshots").toString(), tr("PNG images (*.png)"));
  if (file.isEmpty()) return;
  if (!captureViewer(viewer_).save(file, "PNG")) {
    QMessageBox::warning(this, tr("Image not saved"),
                         tr("Could not write %1. Check that the folder exists and is writable.").arg(file));
    return;
  }
  settings.setValue("paths/screenshots", QFileInfo(file).absolutePath());
  statusBar()->showMessage(tr("Saved %1").arg(file), 5000);
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About Haptic Explorer"),
                     tr("<h3>%1 %2</h3>"
                        "<p>A data glove and a stereo-tracked wristband as a 3D touch scanner: every "
                        "fingertip contact becomes a point of the touched object's point cloud.</p>"
                        "<p>After Bierbaum, Welke, Burger, Asfour and Dillmann, <i>A Framework for "
                        "Visually guided Haptic Exploration with Five Finger Hands</i>.</p>"
                        "<p>Sessions are recorded in %3.</p>"
                        "<p>Built with Qt %4, Coin3D and SoQt.</p>")
                         .arg(kProjectName, kVersion,
                              QString::fromStdString(sessionsFolder().string()).toHtmlEscaped(), qVersion()));
}

void MainWindow::restoreSettings() {
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  if (!restoreState(settings.value("window/state").toByteArray())) {
    // First start: the 3D view gets most of the width.
    resizeDocks({docks_[0], docks_[1]}, {340, 290}, Qt::Horizontal);
  }
  colouring_ = static_cast<Colouring>(
      settings.value("view/colouring", static_cast<int>(Colouring::kBySignedDistance)).toInt());
  colouring_box_->setCurrentIndex(std::max(0, colouring_box_->findData(static_cast<int>(colouring_))));
  speed_box_->setCurrentIndex(
      std::max(0, speed_box_->findData(settings.value("session/speed", 1.0).toDouble())));
  connect(speed_box_, qOverload<int>(&QComboBox::activated), this,
          [this] { QSettings().setValue("session/speed", speed_box_->currentData()); });
  last_scenario_ = settings.value("session/scenario", "circle").toString();
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
}

}  // namespace hx::gui
