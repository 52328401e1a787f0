// SPDX-License-Identifier: MIT
/// @file The operator's main window: the 3D view of the exploration (hand, band, object,
/// contact points and their fitted plane), the camera views, the session's status and the
/// analysis, with the session controls, inspection, editing, export and open.
///
/// The window shows and asks; the scene pieces are built in src/inventor, the editing is
/// decided by explore::CloudEditor and sessions are assembled by src/session.
#pragma once

#include <Inventor/nodes/SoSeparator.h>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>

#include <filesystem>
#include <memory>
#include <optional>

#include "cloud_inspector.h"
#include "explore/cloud_editor.h"
#include "explore/live_exploration.h"
#include "explore/touch_guide.h"
#include "hand_calibration_dialog.h"
#include "inventor/guidance_graph.h"
#include "inventor/node_ref.h"
#include "inventor/sheet_graph.h"
#include "io/point_cloud_io.h"
#include "touch_routine_panel.h"

class SoQtExaminerViewer;
class QDoubleSpinBox;
class QLabel;
class QDockWidget;
class QProgressBar;

namespace Ui {
class MainWindow;
}
namespace hx::inventor {
class HandInWorld;
}
namespace hx::explore {
class Exploration;
}

namespace hx::gui {

class ExplorationRunner;
class RecentFiles;
class SessionChoices;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// The 3D viewer, for captures and tests.
  SoQtExaminerViewer* viewer() const { return viewer_; }
  /// The whole window with its GL content.
  QImage capture();
  /// Runs a simulated exploration of the scenario (name or file) live in the 3D view,
  /// recorded into a new session file when recording is on. Shows a message and keeps the
  /// window and its cloud as they were when it cannot start.
  void startSimulation(const QString& scenario);
  /// Explores from live devices (or files of them), recorded into a new session file when
  /// recording is on. A device or file that cannot be opened shows a message; the session
  /// shown stays as it was. True when it started.
  bool startLive(const explore::LiveSetup& setup);
  /// Plays a recorded session back through the pipeline (the recorded method unless given).
  void openSession(const QString& file, std::optional<Method> method = std::nullopt);
  /// Shows a PLY, PCD, XYZ or CSV cloud made elsewhere, for analysis and export.
  void openCloud(const QString& file);
  /// Writes the kept points with the CLI's writers (the format of the extension; `options` choose
  /// PLY or PCD as text, and PCD's LZF compression, as `hx convert --ascii|--compressed` do).
  bool exportCloud(const QString& file, const io::CloudWriteOptions& options = {});
  /// Writes the fitted shape: .json as `hx fit --json` writes it, .ply or .iv its surface.
  bool exportShape(const QString& file);
  /// Offers to replay the sessions a crash left incomplete in the sessions folder; true
  /// when one was opened.
  bool offerRecovery();

  /// The running or last exploration, if any (for tests).
  const explore::Exploration* exploration() const;
  const ExplorationRunner& runner() const { return *runner_; }
  /// The cloud shown, with its deletions, selection, history and fits, and the inspect tool
  /// and Edit menu that change it.
  CloudInspector& inspector() const { return *inspector_; }
  const explore::CloudEditor& editor() const { return inspector_->editor(); }
  const explore::ContactCloud& cloud() const { return editor().cloud(); }
  const explore::PlaneFit& plane() const { return editor().plane(); }
  /// What the 3D view shows; each can be hidden (View menu), and tests see what each adds.
  enum class Layer { kHand, kPoints, kPlane, kShape, kUncertainty, kGuidance };
  void setLayerVisible(Layer layer, bool visible);
  /// Where this window records its sessions.
  static std::filesystem::path sessionsFolder();

  /// Where to touch next, for a 3D object's session (null otherwise): what the guide said last.
  const explore::TouchAdvice* guidance() const;
  const inventor::GuidanceGraph& guidanceGraph() const { return *guidance_; }

  /// Session > Calibration by Touch: the session's calibration by touch; null when it has none.
  HandCalibrationDialog* showTouchCalibration();
  /// The live touch routine's dock (LiveSetup::touch_routine): shown while one runs.
  const TouchRoutinePanel& touchRoutinePanel() const { return *touch_routine_panel_; }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void connectActions();
  /// The hand the exploration moves: a robot's, drawn from its URDF, or the human model.
  void showHandOf(const explore::Exploration& exploration);
  void loadHand();
  void onAdvanced();
  void onFinished();
  /// Redraws the cloud; refits and recolours too when `rebuild`, when the session is not
  /// running, or a quarter second after the last fit.
  void refreshCloud(bool rebuild);
  void updateControls();
  void restartWithMethod(Method method);
  void openCalibrationWizard(bool live_glove);
  void chooseLiveDevices();
  /// Shows the new session that the runner started: its object, an empty cloud, controls.
  void showNewSession(const QString& name);
  void openRecent(const QString& file);
  void chooseExportFile();
  void chooseShapeExportFile();
  void saveImage(const QImage& image, const QString& title);
  void showAbout();
  void restoreSettings();
  /// Runs `action`; on an error shows it with `advice` and returns false.
  bool attempt(const QString& title, const QString& advice, const std::function<void()>& action);
  /// Replaces the session's object and cameras in the 3D view (none: a file's cloud).
  void showScenery(inventor::NodeRef<SoSeparator> scenery);
  void showStatus();
  /// Asks the guide again, and redraws the touched surface and the marker.
  void updateGuidance();
  std::filesystem::path newSessionFile(const QString& stem) const;

  std::unique_ptr<Ui::MainWindow> ui_;  // menus, actions, tool bar and docks: ui/main_window.ui
  SoQtExaminerViewer* viewer_ = nullptr;
  inventor::NodeRef<SoSeparator> scene_root_;
  std::unique_ptr<inventor::HandInWorld> hand_;
  bool robot_drawn_ = false;                ///< hand_ is a robot's, not the human model
  inventor::NodeRef<SoSeparator> scenery_;  // the session's object and cameras
  CloudInspector* inspector_ = nullptr;     // owned by Qt
  QElapsedTimer since_analysis_;
  ExplorationRunner* runner_ = nullptr;  // owned by Qt

  std::unique_ptr<explore::TouchGuide> guide_;
  std::unique_ptr<inventor::GuidanceGraph> guidance_;  // made once Coin is up
  QElapsedTimer since_guidance_;
  QLabel* guidance_label_ = nullptr;     // owned by Qt
  QDoubleSpinBox* tolerance_ = nullptr;  // owned by Qt
  /// The guide is asked at most this often while a session runs: it meshes the surface.
  static constexpr int kGuidanceInterval_ms = 1000;

  QProgressBar* progress_ = nullptr;
  SessionChoices* choices_ = nullptr;  // the tool bar's method, speed and colouring
  RecentFiles* recent_files_ = nullptr;
  QString last_scenario_ = "circle";
  std::unique_ptr<explore::LiveSetup> last_live_;             // to restart it with the other method
  QPointer<HandCalibrationDialog> touch_calibration_dialog_;  // closed when its session goes
  QDockWidget* touch_routine_dock_ = nullptr;                 // owned by Qt
  TouchRoutinePanel* touch_routine_panel_ = nullptr;          // owned by Qt
  bool touch_routine_shown_ = false;                       // the panel follows a routine not yet calibrated
  bool closing_shown_ = false;                             // it has begun showing the closing touches
  std::optional<vision::CalibrationSheet> routine_sheet_;  // the live session's, for its closing
  std::unique_ptr<inventor::SheetGraph> sheet_graph_;      // in the scenery, while a routine's sheet is
  /// While the live session's touch routine or its closing touches run, and once, when they
  /// have calibrated.
  void showTouchRoutine();
  /// The routine's sheet in the dock and the 3D view: the session's world is its frame.
  void showSheet(const vision::CalibrationSheet& sheet);
};

}  // namespace hx::gui
