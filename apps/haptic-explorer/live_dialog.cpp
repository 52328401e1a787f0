// SPDX-License-Identifier: MIT
#include "live_dialog.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>

#include "calibration/hand_calibration_file.h"
#include "core/units.h"
#include "ui_live_dialog.h"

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
        std::tuple{ui_->live_urdf, ui_->live_urdf_browse, tr("Robot hands (*.urdf)")}}) {
    connect(browse, &QPushButton::clicked, this, [this, edit = edit, filter = filter] {
      const QString file = QFileDialog::getOpenFileName(this, tr("Choose a file"),
                                                        QFileInfo(edit->text()).absolutePath(), filter);
      if (!file.isEmpty()) edit->setText(file);
    });
  }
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

}  // namespace hx::gui
