// SPDX-License-Identifier: MIT
#include "calibration_wizard.h"

#include <Inventor/Qt/SoQtRenderArea.h>
#include <Inventor/nodes/SoDirectionalLight.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <QCoreApplication>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

#include "core/data_paths.h"
#include "core/units.h"
#include "glove/csv_glove.h"
#include "glove/glove_protocols.h"
#include "inventor/hand_graph.h"
#include "session/sessions.h"
#include "ui_calibration_wizard.h"

namespace hx::gui {

namespace {

// What the operator is asked to do, per pose of the model; poses without a text get a generic one.
QString instructionFor(const std::string& pose) {
  static const std::map<std::string, const char*> kInstructions{
      {"flat", "Lay the hand flat on the table, fingers together and straight, thumb alongside."},
      {"fist", "Make a fist, thumb over the middle phalanges of the index and middle fingers."},
      {"spread", "Spread all fingers as far as comfortable, hand flat."},
      {"fingers_radial", "Flat hand, all fingers tilted towards the thumb."},
      {"hook", "Bend the middle and end joints of the fingers, knuckles straight (a hook)."},
      {"table", "Bend the fingers at the knuckles only, middle and end joints straight (a table top)."},
      {"thumb_in", "Flat hand, thumb folded across the palm towards the little finger."},
      {"wrist_flexed", "Bend the wrist down, fingers straight."},
      {"wrist_ulnar", "Tilt the wrist towards the little finger, fingers straight."}};
  const auto found = kInstructions.find(pose);
  return found != kInstructions.end()
             ? QObject::tr(found->second)
             : QObject::tr("Take the pose '%1' of the hand model.").arg(QString::fromStdString(pose));
}

bool required(const std::string& pose) { return pose == "flat" || pose == "fist"; }

}  // namespace

std::function<glove::PoseRecording(const std::string& pose)> takePosesFromDevice(
    const std::string& spec, const glove::GloveProfile& profile, double seconds) {
  struct Device {
    SessionClock clock;
    std::unique_ptr<glove::GloveSource> source;
  };
  auto device = std::make_shared<Device>();
  return [device, spec, &profile, seconds](const std::string& pose) {
    if (!device->source) device->source = glove::openGloveDevice(spec, profile, device->clock);
    glove::PoseRecording recording{pose, {}};
    const Timestamp until = device->clock.now() + Duration(static_cast<Duration::rep>(seconds * 1e9));
    while (device->clock.now() < until && !device->source->finished()) {
      const std::optional<glove::GloveSample> sample = device->source->next(std::chrono::milliseconds(50));
      if (sample && sample->raw.allFinite()) recording.raw.push_back(sample->raw);
      QCoreApplication::processEvents();  // the window stays alive while the operator holds
    }
    if (recording.raw.empty())
      throw std::runtime_error("no samples from " + spec + " in " + std::to_string(seconds) + " s");
    return recording;
  };
}

CalibrationWizard::CalibrationWizard(const glove::GloveProfile& profile, const hand::HandModel& model,
                                     TakePose take_pose, QWidget* parent)
    : QDialog(parent),
      ui_(std::make_unique<Ui::CalibrationWizard>()),
      profile_(profile),
      model_(model),
      take_pose_(std::move(take_pose)) {
  ui_->setupUi(this);
  setWindowTitle(tr("Calibrate the glove (%1)").arg(QString::fromStdString(profile.name())));
  for (const auto& [pose, theta] : model_.configurations()) {
    auto* item = new QListWidgetItem(ui_->poses);
    item->setData(Qt::UserRole, QString::fromStdString(pose));
  }
  for (int i = 0; i < profile_.sensorCount(); ++i) {
    const glove::SensorSpec& spec = profile_.sensors()[static_cast<std::size_t>(i)];
    auto* bar = new QProgressBar;
    bar->setRange(static_cast<int>(std::floor(spec.raw_min)), static_cast<int>(std::ceil(spec.raw_max)));
    bar->setValue(bar->minimum());
    bar->setFormat("%v");
    bar->setMaximumHeight(14);
    bars_.push_back(bar);
    ui_->sensors_layout->addWidget(new QLabel(QString::fromStdString(spec.name)), i, 0);
    ui_->sensors_layout->addWidget(bar, i, 1);
  }
  ui_->calibration_method->setItemData(0, "best");
  ui_->calibration_method->setItemData(1, "paper");
  raw_view_ = makeHandView(ui_->raw_host, raw_poser_, raw_root_);
  calibrated_view_ = makeHandView(ui_->calibrated_host, calibrated_poser_, calibrated_root_);

  playback_ = new QTimer(this);
  connect(playback_, &QTimer::timeout, this, [this] {
    if (playing_index_ >= playing_.size()) {
      playback_->stop();
      return;
    }
    showSample(playing_[playing_index_++]);
  });
  connect(ui_->poses, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row < 0) return;
    const std::string pose = ui_->poses->item(row)->data(Qt::UserRole).toString().toStdString();
    ui_->instruction->setText(instructionFor(pose));
    showPoseOf(pose);
  });
  connect(ui_->capture, &QPushButton::clicked, this, [this] {
    if (ui_->poses->currentItem() != nullptr)
      capture(ui_->poses->currentItem()->data(Qt::UserRole).toString().toStdString());
  });
  connect(ui_->calibrate, &QPushButton::clicked, this, [this] {
    calibrate(methodFromName(ui_->calibration_method->currentData().toString().toStdString()));
  });
  const auto guarded = [this](auto&& what) {
    try {
      what();
    } catch (const std::exception& e) {
      QMessageBox::warning(this, tr("Calibration"), QString::fromStdString(e.what()));
    }
  };
  connect(ui_->save, &QPushButton::clicked, this, [this, guarded] {
    if (!calibration_) return say(tr("Calibrate first: there is nothing to save yet."), true);
    const QString file = QFileDialog::getSaveFileName(this, tr("Save the calibration"),
                                                      QSettings().value("paths/calibrations").toString(),
                                                      tr("Calibrations (*.yaml)"));
    if (file.isEmpty()) return;
    QSettings().setValue("paths/calibrations", QFileInfo(file).absolutePath());
    guarded([&] { saveCalibration(file.toStdString()); });
  });
  connect(ui_->load, &QPushButton::clicked, this, [this, guarded] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Load a calibration"),
                                                      QSettings().value("paths/calibrations").toString(),
                                                      tr("Calibrations (*.yaml)"));
    if (!file.isEmpty()) guarded([&] { loadCalibration(file.toStdString()); });
  });
  connect(ui_->save_recordings, &QPushButton::clicked, this, [this, guarded] {
    const QString folder =
        QFileDialog::getExistingDirectory(this, tr("Save the recorded poses (one CSV each)"));
    if (!folder.isEmpty()) guarded([&] { saveRecordings(folder.toStdString()); });
  });
  refreshList();
  ui_->poses->setCurrentRow(0);
  say(
      tr("Start with the flat hand and the fist. The other poses calibrate the joints those two leave alike "
         "(thumb, abduction, wrist); Calibrate says which one is still missing."));
}

CalibrationWizard::~CalibrationWizard() {
  // The render areas hold the scenes; they go first.
  delete raw_view_;
  delete calibrated_view_;
}

SoQtRenderArea* CalibrationWizard::makeHandView(QWidget* parent, std::unique_ptr<inventor::HandPoser>& poser,
                                                inventor::NodeRef<SoSeparator>& root) {
  root = inventor::makeNode<SoSeparator>();
  auto* camera = new SoPerspectiveCamera;
  root->addChild(camera);
  root->addChild(new SoDirectionalLight);
  try {
    inventor::LoadedHand hand = inventor::loadHandModel(modelFile("hand/hand.iv"));
    poser = std::make_unique<inventor::HandPoser>(hand.graph.get(), model_);
    root->addChild(hand.graph.get());
  } catch (const std::exception& e) {
    say(tr("The hand model is not shown: %1").arg(QString::fromStdString(e.what())), true);
  }
  // Looking at the palm side from above the fingers.
  camera->position.setValue(0.0f, -0.32f, 0.12f);
  camera->pointAt(SbVec3f(0.0f, 0.08f, 0.0f), SbVec3f(0.0f, 0.0f, 1.0f));
  camera->nearDistance = 0.01f;
  camera->farDistance = 5.0f;
  auto* area = new SoQtRenderArea(parent);
  area->setSceneGraph(root.get());
  area->setBackgroundColor(SbColor(0.16f, 0.19f, 0.23f));
  auto* layout = new QVBoxLayout(parent);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(area->getWidget());
  return area;
}

void CalibrationWizard::say(const QString& text, bool problem) {
  ui_->instruction->setText(problem ? QString("<b style='color:#d03020'>%1</b>").arg(text.toHtmlEscaped())
                                    : text.toHtmlEscaped());
  ui_->instruction->setProperty("plain", text);
}

QString CalibrationWizard::message() const { return ui_->instruction->property("plain").toString(); }

void CalibrationWizard::refreshList() {
  for (int row = 0; row < ui_->poses->count(); ++row) {
    QListWidgetItem* item = ui_->poses->item(row);
    const std::string pose = item->data(Qt::UserRole).toString().toStdString();
    const auto found = accepted_.find(pose);
    QString text = QString::fromStdString(pose);
    text += required(pose) ? tr(" (the paper's pose)") : tr(" (thumb, abduction or wrist)");
    if (found != accepted_.end())
      text = QString::fromUtf8("\u2714 ") + text + tr(": %1 samples").arg(found->second.raw.size());
    item->setText(text);
  }
}

bool CalibrationWizard::capture(const std::string& pose) {
  say(tr("Capturing '%1': hold it still ...").arg(QString::fromStdString(pose)));
  glove::PoseRecording recording;
  try {
    recording = take_pose_(pose);
  } catch (const std::exception& e) {
    say(tr("Could not capture '%1': %2").arg(QString::fromStdString(pose), QString::fromStdString(e.what())),
        true);
    return false;
  }
  return addRecording(std::move(recording));
}

bool CalibrationWizard::addRecording(glove::PoseRecording recording) {
  // The bars show the samples at their rate, as they came in.
  playing_ = recording.raw;
  playing_index_ = 0;
  playback_->start(10);
  const glove::HoldCheck hold = glove::checkHold(recording, profile_);
  const QString pose = QString::fromStdString(recording.pose);
  if (recording.raw.empty()) {
    say(tr("No samples came for '%1': is the glove connected?").arg(pose), true);
    return false;
  }
  if (!hold.still) {
    say(tr("'%1' was not held still: sensor %2 varied by %3 (at most %4). Take the pose again and hold it.")
            .arg(pose, QString::fromStdString(hold.sensor))
            .arg(hold.sd_raw, 0, 'f', 1)
            .arg(hold.limit_raw, 0, 'f', 1),
        true);
    return false;
  }
  accepted_[recording.pose] = std::move(recording);
  refreshList();
  showPoseOf(pose.toStdString());
  say(tr("'%1' captured. %2")
          .arg(pose, accepted_.count("flat") && accepted_.count("fist")
                         ? tr("Capture more poses, or calibrate.")
                         : tr("The flat hand and the fist come first.")));
  return true;
}

bool CalibrationWizard::calibrate(Method method) {
  glove::CalibrationOptions options;
  options.method = method;
  try {
    calibration_ = glove::calibrateGlove(profile_, model_, recordings(), options);
  } catch (const std::exception& e) {
    say(tr("Not calibrated: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  showResult();
  say(tr("Calibrated with the %1 method from %2 poses. Save it, or capture more poses and calibrate again.")
          .arg(methodName(method))
          .arg(calibration_->poses.size()));
  return true;
}

std::vector<glove::PoseRecording> CalibrationWizard::recordings() const {
  std::vector<glove::PoseRecording> all;
  for (const auto& [pose, recording] : accepted_) all.push_back(recording);
  return all;
}

void CalibrationWizard::showResult() {
  ui_->residuals->setRowCount(0);
  if (!calibration_) return;
  for (const glove::JointResidual& residual : calibration_->residuals) {
    const int row = ui_->residuals->rowCount();
    ui_->residuals->insertRow(row);
    ui_->residuals->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(residual.joint)));
    ui_->residuals->setItem(row, 1,
                            new QTableWidgetItem(std::isfinite(residual.heldout_rms_deg)
                                                     ? QString::number(residual.heldout_rms_deg, 'f', 2)
                                                     : tr("- (no held-out pose)")));
  }
  if (ui_->poses->currentItem() != nullptr)
    showPoseOf(ui_->poses->currentItem()->data(Qt::UserRole).toString().toStdString());
}

void CalibrationWizard::showSample(const Eigen::VectorXd& raw) {
  for (std::size_t i = 0; i < bars_.size() && static_cast<Eigen::Index>(i) < raw.size(); ++i) {
    if (std::isfinite(raw[static_cast<Eigen::Index>(i)]))
      bars_[i]->setValue(static_cast<int>(std::lround(raw[static_cast<Eigen::Index>(i)])));
  }
}

hand::JointVector CalibrationWizard::uncalibratedAngles(const Eigen::VectorXd& raw) const {
  // What a glove shows before calibration: each sensor's range mapped onto its joint's range.
  hand::JointVector theta = model_.configuration("flat");
  for (int joint = 0; joint < model_.dof(); ++joint) {
    const glove::JointSource& source = profile_.jointSources()[static_cast<std::size_t>(joint)];
    if (source.kind != glove::JointSource::Kind::kSensor || source.sensor >= raw.size()) continue;
    const glove::SensorSpec& spec = profile_.sensors()[static_cast<std::size_t>(source.sensor)];
    const hand::Joint& limits = model_.joints()[static_cast<std::size_t>(joint)];
    const double fraction = (raw[source.sensor] - spec.raw_min) / (spec.raw_max - spec.raw_min);
    if (std::isfinite(fraction))
      theta[joint] = limits.lower_rad + fraction * (limits.upper_rad - limits.lower_rad);
  }
  return model_.clampToLimits(theta);
}

void CalibrationWizard::showPoseOf(const std::string& pose) {
  const auto found = accepted_.find(pose);
  if (found == accepted_.end() || found->second.raw.empty()) return;
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(found->second.raw.front().size());
  for (const Eigen::VectorXd& raw : found->second.raw) mean += raw;
  mean /= static_cast<double>(found->second.raw.size());
  showSample(mean);
  if (raw_poser_) raw_poser_->setJointAngles(uncalibratedAngles(mean));
  if (calibrated_poser_) {
    hand::JointVector theta = calibration_ ? calibration_->jointAngles(mean) : model_.configuration("flat");
    for (int j = 0; j < theta.size(); ++j) {
      if (!std::isfinite(theta[j])) theta[j] = 0.0;
    }
    calibrated_poser_->setJointAngles(model_.clampToLimits(theta));
  }
}

void CalibrationWizard::saveCalibration(const std::filesystem::path& file) const {
  if (!calibration_) throw std::runtime_error("no calibration yet: capture the poses and calibrate first");
  glove::writeCalibration(*calibration_, file);
}

void CalibrationWizard::loadCalibration(const std::filesystem::path& file) {
  calibration_ = glove::readCalibration(file, profile_);
  ui_->calibration_method->setCurrentIndex(
      ui_->calibration_method->findData(methodName(calibration_->method())));
  showResult();
  say(tr("Loaded %1 (%2 method, made %3).")
          .arg(QString::fromStdString(file.string()), methodName(calibration_->method()),
               QString::fromStdString(calibration_->date_utc)));
}

void CalibrationWizard::saveRecordings(const std::filesystem::path& folder) const {
  std::filesystem::create_directories(folder);
  for (const auto& [pose, recording] : accepted_) {
    glove::CsvGloveWriter writer(folder / (pose + ".csv"), profile_);
    double t = 0.0;
    for (const Eigen::VectorXd& raw : recording.raw) {
      glove::GloveSample sample;
      sample.time = Timestamp(std::chrono::duration_cast<Duration>(std::chrono::duration<double>(t)));
      sample.raw = raw;
      writer.write(sample);
      t += 0.01;
    }
    writer.close();
  }
}

void runCalibrationWizard(QWidget* parent, const hand::HandModel& model, bool live_glove,
                          const std::string& session_profile) {
  // The live glove's profile is the one set with it; otherwise the running session's.
  const std::string profile_name =
      live_glove ? QSettings().value("live/profile", "paper-23").toString().toStdString() : session_profile;
  std::unique_ptr<glove::GloveProfile> profile;
  try {
    profile = std::make_unique<glove::GloveProfile>(
        glove::readGloveProfile(glove::gloveProfilePath(profile_name), model));
  } catch (const std::exception& e) {
    QMessageBox::warning(parent, QObject::tr("Calibration"), QString::fromStdString(e.what()));
    return;
  }
  CalibrationWizard::TakePose take_pose;
  if (live_glove) {
    // The glove of Session > Live Devices, read for a second per pose.
    const QString spec = QSettings().value("live/glove").toString();
    if (spec.isEmpty()) {
      QMessageBox::information(parent, QObject::tr("Calibration"),
                               QObject::tr("Set the glove's port in Session > Live Devices first."));
      return;
    }
    take_pose = takePosesFromDevice(spec.toStdString(), *profile);
  } else {
    // The simulated operator takes each pose when asked, as `hx glove calibrate --simulate`.
    take_pose = session::simulatedPoseTaker(*profile, model);
  }
  CalibrationWizard wizard(*profile, model, take_pose, parent);
  wizard.exec();
}

}  // namespace hx::gui
