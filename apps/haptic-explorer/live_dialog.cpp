// SPDX-License-Identifier: MIT
#include "live_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>

#include "core/units.h"

namespace hx::gui {

LiveDialog::LiveDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Live devices"));
  setObjectName("live_dialog");
  QSettings settings;
  auto* form = new QFormLayout(this);
  glove_ = new QLineEdit(settings.value("live/glove").toString());
  glove_->setObjectName("live_glove");
  glove_->setPlaceholderText("cyberglove:/dev/ttyUSB0@115200, ascii:/dev/ttyACM0, udp:5005, csv:FILE");
  form->addRow(tr("Glove"), glove_);
  profile_ = new QComboBox;
  profile_->setEditable(true);
  profile_->addItems({"paper-23", "cyberglove-22", "cyberglove-18"});
  profile_->setCurrentText(settings.value("live/profile", "paper-23").toString());
  form->addRow(tr("Glove profile"), profile_);
  glove_calibration_ =
      addFileRow(form, tr("Glove calibration"), "live/glove_calibration", tr("Calibrations (*.yaml)"));
  cameras_ = new QLineEdit(settings.value("live/cameras", "0,1").toString());
  cameras_->setObjectName("live_cameras");
  cameras_->setPlaceholderText(tr("0,1 (device numbers), left.avi,right.avi, or L_%04d.png,R_%04d.png"));
  form->addRow(tr("Cameras"), cameras_);
  frame_rate_ = new QDoubleSpinBox;
  frame_rate_->setRange(1.0, 240.0);
  frame_rate_->setValue(settings.value("live/frame_rate_hz", 30.0).toDouble());
  frame_rate_->setSuffix(" Hz");
  form->addRow(tr("Frame rate (image files)"), frame_rate_);
  stereo_calibration_ = addFileRow(form, tr("Stereo calibration"), "live/stereo_calibration",
                                   tr("OpenCV YAML (*.yaml *.yml *.xml)"));
  hand_length_ = new QDoubleSpinBox;
  hand_breadth_ = new QDoubleSpinBox;
  for (auto [box, key] :
       {std::pair{hand_length_, "live/hand_length_mm"}, std::pair{hand_breadth_, "live/hand_breadth_mm"}}) {
    box->setRange(0.0, 300.0);
    box->setSuffix(" mm");
    box->setSpecialValueText(tr("the model's"));
    box->setValue(settings.value(key, 0.0).toDouble());
  }
  form->addRow(tr("Hand length"), hand_length_);
  form->addRow(tr("Hand breadth"), hand_breadth_);
  form->addRow(
      new QLabel(tr("The world frame of a live session is the left camera's. The session is recorded "
                    "(frames as PNG) when Session > Record Sessions is on.")));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Start"));
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    remember();
    accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

QLineEdit* LiveDialog::addFileRow(QFormLayout* form, const QString& title, const QString& key,
                                  const QString& filter) {
  auto* row = new QHBoxLayout;
  auto* edit = new QLineEdit(QSettings().value(key).toString());
  auto* browse = new QPushButton(tr("Browse..."));
  row->addWidget(edit, 1);
  row->addWidget(browse);
  connect(browse, &QPushButton::clicked, this, [this, edit, title, filter] {
    const QString file =
        QFileDialog::getOpenFileName(this, title, QFileInfo(edit->text()).absolutePath(), filter);
    if (!file.isEmpty()) edit->setText(file);
  });
  form->addRow(title, row);
  return edit;
}

void LiveDialog::remember() const {
  QSettings settings;
  settings.setValue("live/glove", glove_->text());
  settings.setValue("live/profile", profile_->currentText());
  settings.setValue("live/glove_calibration", glove_calibration_->text());
  settings.setValue("live/cameras", cameras_->text());
  settings.setValue("live/frame_rate_hz", frame_rate_->value());
  settings.setValue("live/stereo_calibration", stereo_calibration_->text());
  settings.setValue("live/hand_length_mm", hand_length_->value());
  settings.setValue("live/hand_breadth_mm", hand_breadth_->value());
}

explore::LiveSetup LiveDialog::setup(Method method) const {
  explore::LiveSetup setup;
  setup.glove = glove_->text().trimmed().toStdString();
  setup.glove_profile = profile_->currentText().trimmed().toStdString();
  setup.glove_calibration = glove_calibration_->text().trimmed().toStdString();
  setup.cameras = cameras_->text().trimmed().toStdString();
  setup.frame_rate_hz = frame_rate_->value();
  setup.stereo_calibration = stereo_calibration_->text().trimmed().toStdString();
  setup.method = method;
  if (hand_length_->value() > 0.0) setup.hand.length_m = mmToM(hand_length_->value());
  if (hand_breadth_->value() > 0.0) setup.hand.breadth_m = mmToM(hand_breadth_->value());
  return setup;
}

}  // namespace hx::gui
