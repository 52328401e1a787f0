// SPDX-License-Identifier: MIT
#include "live_dialog.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>

#include "calibration/hand_calibration_file.h"
#include "core/units.h"
#include "ui_live_dialog.h"
#include "vision/colour_learning.h"
#include "vision/stereo_calibration.h"

namespace hx::gui {

LiveDialog::LiveDialog(QWidget* parent) : QDialog(parent), ui_(std::make_unique<Ui::LiveDialog>()) {
  ui_->setupUi(this);
  QSettings settings;
  ui_->live_glove->setText(settings.value("live/glove").toString());
  ui_->live_profile->setCurrentText(settings.value("live/profile", "paper-23").toString());
  ui_->live_glove_calibration->setText(settings.value("live/glove_calibration").toString());
  ui_->live_cameras->setText(settings.value("live/cameras", "0,1").toString());
  ui_->live_frame_rate->setValue(settings.value("live/frame_rate_hz", 30.0).toDouble());
  ui_->live_stereo_calibration->setText(settings.value("live/stereo_calibration").toString());
  ui_->live_band_colours->setText(settings.value("live/band_colours").toString());
  ui_->live_sheet->setText(settings.value("live/sheet").toString());
  ui_->live_touches->setValue(settings.value("live/touches", 0).toInt());
  ui_->live_closing_touches->setValue(
      settings.value("live/closing_touches", explore::LiveSetup::kDefaultClosingTouches).toInt());
  ui_->live_hand_length->setValue(settings.value("live/hand_length_mm", 0.0).toDouble());
  ui_->live_hand_breadth->setValue(settings.value("live/hand_breadth_mm", 0.0).toDouble());
  ui_->live_urdf->setText(settings.value("live/urdf").toString());
  ui_->live_tips->setText(settings.value("live/tips").toString());
  ui_->live_wrist->setText(settings.value("live/wrist").toString());
  ui_->live_contact_threshold->setValue(settings.value("live/contact_threshold", 0.0).toDouble());
  for (auto [edit, browse, filter] :
       {std::tuple{ui_->live_glove_calibration, ui_->live_glove_calibration_browse,
                   tr("Calibrations (*.yaml)")},
        std::tuple{ui_->live_stereo_calibration, ui_->live_stereo_calibration_browse,
                   tr("OpenCV YAML (*.yaml *.yml *.xml)")},
        std::tuple{ui_->live_band_colours, ui_->live_band_colours_browse, tr("Band colours (*.yaml)")},
        std::tuple{ui_->live_sheet, ui_->live_sheet_browse, tr("Sheet specs (*.yaml)")},
        std::tuple{ui_->live_urdf, ui_->live_urdf_browse, tr("Robot hands (*.urdf)")}}) {
    connect(browse, &QPushButton::clicked, this, [this, edit = edit, filter = filter] {
      const QString file = QFileDialog::getOpenFileName(this, tr("Choose a file"),
                                                        QFileInfo(edit->text()).absolutePath(), filter);
      if (!file.isEmpty()) edit->setText(file);
    });
  }
  connect(ui_->live_band_colours_learn, &QPushButton::clicked, this, &LiveDialog::learnBandColours);
  ui_->buttons->button(QDialogButtonBox::Ok)->setText(tr("Start"));
  connect(ui_->buttons, &QDialogButtonBox::accepted, this, [this] {
    remember();
    accept();
  });
}

LiveDialog::~LiveDialog() = default;

explore::LiveSetup LiveDialog::rememberedSetup(Method method) { return LiveDialog().setup(method); }

void LiveDialog::remember() const {
  QSettings settings;
  settings.setValue("live/glove", ui_->live_glove->text());
  settings.setValue("live/profile", ui_->live_profile->currentText());
  settings.setValue("live/glove_calibration", ui_->live_glove_calibration->text());
  settings.setValue("live/cameras", ui_->live_cameras->text());
  settings.setValue("live/frame_rate_hz", ui_->live_frame_rate->value());
  settings.setValue("live/stereo_calibration", ui_->live_stereo_calibration->text());
  settings.setValue("live/band_colours", ui_->live_band_colours->text());
  settings.setValue("live/sheet", ui_->live_sheet->text());
  settings.setValue("live/touches", ui_->live_touches->value());
  settings.setValue("live/closing_touches", ui_->live_closing_touches->value());
  settings.setValue("live/hand_length_mm", ui_->live_hand_length->value());
  settings.setValue("live/hand_breadth_mm", ui_->live_hand_breadth->value());
  settings.setValue("live/urdf", ui_->live_urdf->text());
  settings.setValue("live/tips", ui_->live_tips->text());
  settings.setValue("live/wrist", ui_->live_wrist->text());
  settings.setValue("live/contact_threshold", ui_->live_contact_threshold->value());
}

explore::LiveSetup LiveDialog::setup(Method method) const {
  explore::LiveSetup setup;
  setup.glove = ui_->live_glove->text().trimmed().toStdString();
  setup.glove_profile = ui_->live_profile->currentText().trimmed().toStdString();
  // One field for either calibration: the file's format line says which.
  const std::filesystem::path calibration = ui_->live_glove_calibration->text().trimmed().toStdString();
  if (calibration::isHandCalibration(calibration)) {
    setup.hand_calibration = calibration;
  } else {
    setup.glove_calibration = calibration;
  }
  setup.cameras = ui_->live_cameras->text().trimmed().toStdString();
  setup.frame_rate_hz = ui_->live_frame_rate->value();
  setup.stereo_calibration = ui_->live_stereo_calibration->text().trimmed().toStdString();
  setup.band_colours = ui_->live_band_colours->text().trimmed().toStdString();
  setup.sheet = ui_->live_sheet->text().trimmed().toStdString();
  if (ui_->live_touches->value() > 0) {
    setup.touch_routine = explore::LiveSetup::TouchRoutine{};
    setup.touch_routine->touches = ui_->live_touches->value();
    setup.touch_routine->closing_touches = ui_->live_closing_touches->value();
  }
  setup.method = method;
  if (ui_->live_hand_length->value() > 0.0) setup.hand.length_m = mmToM(ui_->live_hand_length->value());
  if (ui_->live_hand_breadth->value() > 0.0) setup.hand.breadth_m = mmToM(ui_->live_hand_breadth->value());
  setup.urdf = ui_->live_urdf->text().trimmed().toStdString();
  setup.tips = ui_->live_tips->text().trimmed().toStdString();
  setup.wrist = ui_->live_wrist->text().trimmed().toStdString();
  if (ui_->live_contact_threshold->value() > 0.0)
    setup.contact_threshold = ui_->live_contact_threshold->value();
  return setup;
}

void LiveDialog::learnBandColours() {
  // A second of video, in which the band should come into view.
  constexpr long long kPairs = 30;
  explore::LiveSetup wanted = setup(Method::kBest);
  QString message;
  try {
    const vision::StereoRig rig = vision::readStereoCalibration(wanted.stereo_calibration);
    wanted.band_colours.clear();  // learning looks for the band with the spec's colours
    const vision::BandSpec band = explore::bandSpecOf(wanted);
    const std::unique_ptr<vision::StereoSource> cameras =
        explore::openCameras(wanted.cameras, wanted.frame_rate_hz);
    QProgressDialog progress(tr("Looking for the band in the cameras' pairs..."), tr("Cancel"), 0, kPairs,
                             this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    const vision::StreamLearning learning = vision::learnBandColours(
        band, rig, *cameras, kPairs, [&](const vision::StereoFrame& frame, long long tried) {
          if (frame.left.size() != cv::Size(rig.left.width, rig.left.height)) {
            throw std::runtime_error(
                "the cameras give " + std::to_string(frame.left.cols) + " x " +
                std::to_string(frame.left.rows) + " images, but the stereo calibration is for " +
                std::to_string(rig.left.width) + " x " + std::to_string(rig.left.height));
          }
          progress.setValue(static_cast<int>(tried));
          QCoreApplication::processEvents();
          return !progress.wasCanceled();
        });
    progress.reset();
    const vision::LearnedColours& learned = learning.learned;
    if (!learned.found) {
      message = tr("No colours learned from %1 pair(s): %2.")
                    .arg(learning.tried)
                    .arg(QString::fromStdString(learned.why_not));
    } else {
      // Into the file the field names, or a new one beside the settings.
      QString file = ui_->live_band_colours->text().trimmed();
      if (file.isEmpty()) {
        const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation);
        QDir().mkpath(folder);
        file = QDir(folder).filePath("band-colours.yaml");
      }
      vision::writeBandColours(
          file.toStdString(), learned,
          "pair " + std::to_string(learning.index) + " of the cameras " + wanted.cameras);
      ui_->live_band_colours->setText(file);
      const auto hue = [](const vision::HsvRange& range) {
        return QString::number(std::lround(range.hue_deg) % 360);
      };
      message =
          tr("Learned from pair %1 (%2 markers, %3 pixels): yellow %4 deg (the spec's %5), red %6 (%7), "
             "green %8 (%9). Wrote %10.")
              .arg(learning.index)
              .arg(learned.markers)
              .arg(learned.samples)
              .arg(hue(learned.colours.yellow), hue(band.colours.yellow), hue(learned.colours.red),
                   hue(band.colours.red), hue(learned.colours.green), hue(band.colours.green), file);
    }
  } catch (const std::exception& error) {
    message = tr("The colours could not be learned: %1").arg(QString::fromLocal8Bit(error.what()));
  }
  ui_->live_band_colours_status->setText(message);
  ui_->live_band_colours_status->setVisible(true);
}

}  // namespace hx::gui
