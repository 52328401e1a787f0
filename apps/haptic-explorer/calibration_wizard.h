// SPDX-License-Identifier: MIT
/// @file The glove calibration wizard: guides the operator through the flat hand, the fist
/// and the extra poses (thumb, abduction, wrist) of the better method, shows the sensor bars
/// while a pose is captured, rejects a pose that was not held still, fits the calibration
/// with the CLI's code, shows the residual per joint and the hand as uncalibrated and
/// calibrated side by side, and saves and loads calibration files.
#pragma once

#include <QDialog>

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glove/calibration.h"
#include "hand/hand_model.h"
#include "inventor/node_ref.h"

class QProgressBar;
class QTimer;
class SoQtRenderArea;
class SoSeparator;

namespace Ui {
class CalibrationWizard;
}
namespace hx::inventor {
class HandPoser;
}

namespace hx::gui {

/// Takes poses from a glove device (glove::openGloveDevice() spec), opened at the first
/// capture and kept open: each capture reads it for `seconds`, leaving out samples with a
/// missing value. @throws (at capture) naming the device when it cannot be opened or sends nothing.
std::function<glove::PoseRecording(const std::string& pose)> takePosesFromDevice(
    const std::string& spec, const glove::GloveProfile& profile, double seconds = 1.0);

class CalibrationWizard : public QDialog {
  Q_OBJECT

 public:
  /// Takes a pose when asked and returns its raw samples: the simulated operator, or a
  /// live glove held for a second.
  using TakePose = std::function<glove::PoseRecording(const std::string& pose)>;

  CalibrationWizard(const glove::GloveProfile& profile, const hand::HandModel& model, TakePose take_pose,
                    QWidget* parent = nullptr);
  ~CalibrationWizard() override;

  /// Asks for `pose` and captures it; false (and says why) when it was not held still.
  bool capture(const std::string& pose);
  /// Accepts a recording of a pose unless it was not held still.
  bool addRecording(glove::PoseRecording recording);
  /// Fits with `method` from the accepted poses; false (and says what to record) when it cannot.
  bool calibrate(Method method);
  const std::optional<glove::GloveCalibration>& calibration() const { return calibration_; }
  /// The accepted recordings, by pose.
  std::vector<glove::PoseRecording> recordings() const;
  /// The last message shown to the operator.
  QString message() const;

  /// @throws hx::FileError naming the file.
  void saveCalibration(const std::filesystem::path& file) const;
  void loadCalibration(const std::filesystem::path& file);
  /// One CSV per pose (NAME.csv), as `hx glove record` writes them, for `hx glove calibrate`.
  void saveRecordings(const std::filesystem::path& folder) const;

 private:
  void say(const QString& text, bool problem = false);
  void showSample(const Eigen::VectorXd& raw);
  void showResult();
  void showPoseOf(const std::string& pose);
  void refreshList();
  hand::JointVector uncalibratedAngles(const Eigen::VectorXd& raw) const;
  SoQtRenderArea* makeHandView(QWidget* parent, std::unique_ptr<inventor::HandPoser>& poser,
                               inventor::NodeRef<SoSeparator>& root);

  std::unique_ptr<Ui::CalibrationWizard> ui_;  // ui/calibration_wizard.ui
  const glove::GloveProfile& profile_;
  const hand::HandModel& model_;
  TakePose take_pose_;
  std::map<std::string, glove::PoseRecording> accepted_;
  std::optional<glove::GloveCalibration> calibration_;

  std::vector<QProgressBar*> bars_;
  QTimer* playback_ = nullptr;
  std::vector<Eigen::VectorXd> playing_;
  std::size_t playing_index_ = 0;
  SoQtRenderArea* raw_view_ = nullptr;
  SoQtRenderArea* calibrated_view_ = nullptr;
  inventor::NodeRef<SoSeparator> raw_root_, calibrated_root_;
  std::unique_ptr<inventor::HandPoser> raw_poser_, calibrated_poser_;
};

/// Opens the wizard for the glove of Session > Live Devices (`live_glove`, with its profile),
/// or for the simulated operator wearing a glove of `session_profile`. Says why when it cannot.
void runCalibrationWizard(QWidget* parent, const hand::HandModel& model, bool live_glove,
                          const std::string& session_profile);

}  // namespace hx::gui
