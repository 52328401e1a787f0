// SPDX-License-Identifier: MIT
/// @file The operator's main window: the 3D view of the exploration (hand, band, object,
/// contact points and their fitted plane), the camera views, the session's status and the
/// analysis, with the session controls, inspection, editing, export and open.
#pragma once

#include <Inventor/nodes/SoSeparator.h>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QPoint>

#include <filesystem>
#include <memory>
#include <optional>

#include "cloud_colours.h"
#include "explore/analysis.h"
#include "explore/contact_cloud.h"
#include "explore/live_exploration.h"
#include "inventor/cloud_graph.h"
#include "inventor/node_ref.h"

class SoQtExaminerViewer;
class SoTransform;
class QAction;
class QActionGroup;
class QComboBox;
class QLabel;
class QMenu;
class QProgressBar;
class QRubberBand;
class QUndoStack;

namespace hx::hand {
class HandModel;
}
namespace hx::inventor {
class HandPoser;
}
namespace hx::explore {
class Exploration;
class SimulatedExploration;
}  // namespace hx::explore

namespace hx::gui {

class AnalysisPanel;
class CameraView;
class ExplorationRunner;
class StatusPanel;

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
  /// Writes the kept points with the CLI's writers (the format of the extension).
  bool exportCloud(const QString& file);
  /// Offers to replay the sessions a crash left incomplete in the sessions folder; true
  /// when one was opened.
  bool offerRecovery();

  /// The running or last exploration, if any (for tests).
  const explore::Exploration* exploration() const;
  const ExplorationRunner& runner() const { return *runner_; }
  /// The cloud shown, with its deletions.
  const explore::ContactCloud& cloud() const { return cloud_; }
  /// Selection and editing, as the inspect tool and the Edit menu do them.
  void selectRegion(const SbBox2f& normalised_region, bool add);
  void selectNear(const SbVec2f& normalised_position);
  void deleteSelection();
  QUndoStack* undoStack() const { return undo_stack_; }
  const std::vector<std::size_t>& selection() const { return selection_; }
  /// The plane fitted to the kept points (refreshed a few times a second while running).
  const explore::PlaneFit& plane() const { return plane_; }
  void setColouring(Colouring colouring);
  /// What the 3D view shows; each can be hidden (View menu), and tests see what each adds.
  enum class Layer { kHand, kPoints, kPlane };
  void setLayerVisible(Layer layer, bool visible);
  /// Where this window records its sessions.
  static std::filesystem::path sessionsFolder();

 protected:
  void showEvent(QShowEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  friend class EditCloudCommand;

  void buildActions();
  void buildDocks();
  void addHand();
  void showObject(const explore::Exploration* exploration);
  void onAdvanced();
  void onFinished();
  void refreshCloud(bool rebuild);
  void refreshAnalysis();
  std::vector<inventor::Rgb> coloursOf(const std::vector<std::size_t>& indices) const;
  void showPicked(std::optional<std::size_t> index);
  /// Deletes (or with `restore`, brings back) points; recorded as edits in the session file
  /// when the cloud is the one being recorded.
  void applyEdit(const std::vector<std::size_t>& indices, bool restore);
  void clearCloud();
  void updateControls();
  void restartWithMethod(Method method);
  void openCalibrationWizard(bool live_glove);
  void chooseLiveDevices();
  /// Shows the new session that the runner started: its object, an empty cloud, controls.
  void showNewSession(const QString& name);
  void chooseScenarioFile();
  void chooseSessionFile();
  void chooseCloudFile();
  void chooseExportFile();
  void saveScreenshot();
  void saveViewImage();
  void showAbout();
  void addRecentFile(const QString& file);
  void rebuildRecentMenu();
  void lookAtTheTable();
  void restoreSettings();
  void saveSettings() const;
  SbViewVolume viewVolume() const;
  Method chosenMethod() const;

  SoQtExaminerViewer* viewer_ = nullptr;
  inventor::NodeRef<SoSeparator> scene_root_;
  inventor::NodeRef<SoSeparator> hand_graph_;
  std::unique_ptr<hand::HandModel> hand_model_;
  std::unique_ptr<inventor::HandPoser> hand_poser_;
  SoTransform* hand_pose_ = nullptr;       // owned by the scene graph
  class SoSwitch* hand_switch_ = nullptr;  // owned by the scene graph
  SoSeparator* object_node_ = nullptr;     // the scenario's object, owned by the scene graph
  inventor::CloudGraph cloud_graph_;
  ExplorationRunner* runner_ = nullptr;  // owned by Qt

  // The cloud: the session's contacts, or a file's points, with deletions.
  explore::ContactCloud cloud_;
  enum class CloudOrigin { kNone, kSession, kFile } cloud_origin_ = CloudOrigin::kNone;
  QString cloud_name_;
  std::vector<std::size_t> shown_;  // cloud indices in the order the graph holds them
  std::vector<std::size_t> selection_;
  std::vector<explore::Segment> truth_;  // the true geometry, in simulation
  explore::PlaneFit plane_;
  Colouring colouring_ = Colouring::kBySignedDistance;
  QElapsedTimer since_analysis_;
  QUndoStack* undo_stack_ = nullptr;

  CameraView* camera_view_ = nullptr;
  StatusPanel* status_panel_ = nullptr;
  AnalysisPanel* analysis_panel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QComboBox* method_box_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QComboBox* colouring_box_ = nullptr;
  QAction* start_action_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* stop_action_ = nullptr;
  QAction* inspect_action_ = nullptr;
  QAction* record_action_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QMenu* view_menu_ = nullptr;
  std::vector<class QDockWidget*> docks_;
  QRubberBand* rubber_band_ = nullptr;
  QPoint press_position_;
  bool pressing_ = false;
  QString last_scenario_ = "circle";
  std::unique_ptr<explore::LiveSetup> last_live_;  // to restart it with the other method
  bool first_show_ = true;
};

}  // namespace hx::gui
