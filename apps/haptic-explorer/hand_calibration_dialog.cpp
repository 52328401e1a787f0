// SPDX-License-Identifier: MIT
#include "hand_calibration_dialog.h"

#include <QHeaderView>
#include <QMessageBox>
#include <QPainter>
#include <QPushButton>

#include <algorithm>
#include <cmath>

#include "calibration/hand_calibration_file.h"
#include "explore/cloud_colours.h"
#include "file_dialogs.h"
#include "ui_hand_calibration_dialog.h"

namespace hx::gui {

namespace {

QColor colourOf(hand::Finger finger) {
  const explore::Rgb rgb = explore::fingerColour(static_cast<int>(finger));
  return QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
}

QString millimetres(double value) {
  return std::isfinite(value) ? QString::number(value, 'f', 2) : QStringLiteral("-");
}

}  // namespace

TouchResidualChart::TouchResidualChart(QWidget* parent) : QWidget(parent) { setMinimumHeight(140); }

void TouchResidualChart::setResiduals(std::vector<calibration::TouchResidual> residuals) {
  residuals_ = std::move(residuals);
  double largest = 1.0;
  for (const calibration::TouchResidual& r : residuals_) {
    if (r.left_out) continue;  // drawn to the top, hatched: a gross outlier would flatten the rest
    largest = std::max(largest, r.after_mm);
    if (std::isfinite(r.heldout_mm)) largest = std::max(largest, r.heldout_mm);
  }
  scale_mm_ = std::ceil(largest);
  update();
}

void TouchResidualChart::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  const int left = 40, bottom = 22, top = 8, right = 8;
  const QRectF plot(left, top, width() - left - right, height() - top - bottom);
  painter.fillRect(rect(), palette().base());
  // The scale: a line per millimetre (per 2 or 5 when they crowd), labelled.
  const int step = scale_mm_ > 20 ? 5 : scale_mm_ > 8 ? 2 : 1;
  painter.setPen(palette().mid().color());
  for (int mm = 0; mm <= static_cast<int>(scale_mm_); mm += step) {
    const double y = plot.bottom() - plot.height() * mm / scale_mm_;
    painter.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    painter.drawText(QRectF(0, y - 8, left - 4, 16), Qt::AlignRight | Qt::AlignVCenter, QString::number(mm));
  }
  painter.drawText(QRectF(0, plot.bottom() + 4, width(), bottom - 4), Qt::AlignCenter,
                   tr("touches in the order made; mm from the target after (bar) and held out (dot); "
                      "hatched: left out, far off"));
  if (residuals_.empty()) return;
  const double slot = plot.width() / static_cast<double>(residuals_.size());
  for (std::size_t i = 0; i < residuals_.size(); ++i) {
    const calibration::TouchResidual& r = residuals_[i];
    const double x = plot.left() + slot * static_cast<double>(i);
    const double h = plot.height() * std::min(r.after_mm, scale_mm_) / scale_mm_;
    painter.fillRect(QRectF(x + 0.15 * slot, plot.bottom() - h, 0.7 * slot, h),
                     r.left_out ? QBrush(colourOf(r.finger), Qt::BDiagPattern) : QBrush(colourOf(r.finger)));
    if (std::isfinite(r.heldout_mm)) {
      const double y = plot.bottom() - plot.height() * std::min(r.heldout_mm, scale_mm_) / scale_mm_;
      painter.setPen(palette().text().color());
      painter.setBrush(palette().text());
      painter.drawEllipse(QPointF(x + 0.5 * slot, y), 2.0, 2.0);
    }
  }
}

HandCalibrationDialog::HandCalibrationDialog(const calibration::HandCalibration& calibration,
                                             const hand::HandModel& model, QWidget* parent)
    : QDialog(parent),
      ui_(std::make_unique<Ui::HandCalibrationDialog>()),
      calibration_(calibration),
      model_(model) {
  ui_->setupUi(this);
  QStringList fingers;
  for (hand::Finger finger : calibration.calibrated_fingers) {
    fingers << QStringLiteral("<span style='color:%1'>&#9632;</span> %2")
                   .arg(colourOf(finger).name(), QString::fromUtf8(hand::fingerName(finger)));
  }
  ui_->summary->setText(
      tr("<b>%1 touches</b> (%2): %3 mm from their targets with the held-pose calibration, <b>%4 mm</b> "
         "after "
         "it, %5 mm held out (RMS).<br>Calibrated: %6.")
          .arg(calibration.touches)
          .arg(QString::fromStdString(calibration.provenance.source))
          .arg(millimetres(calibration.residual_before_mm), millimetres(calibration.residual_mm),
               millimetres(calibration.heldout_residual_mm), fingers.join(QStringLiteral(", "))));
  QStringList notes;
  for (const std::string& note : calibration.unobserved) notes << QString::fromStdString(note);
  QString observed = notes.isEmpty() ? tr("The touches observed every finger in flat and curled poses.")
                                     : tr("Poorly observed: %1.").arg(notes.join(QStringLiteral("; ")));
  QStringList left_out;
  for (const std::string& touch : calibration.leftOut()) left_out << QString::fromStdString(touch);
  if (!left_out.isEmpty())
    observed += tr("<br>Left out, far from their targets (a slipped finger, or another dot touched): %1.")
                    .arg(left_out.join(QStringLiteral("; ")));
  ui_->unobserved->setText(observed);
  ui_->chart->setResiduals(calibration.residuals);
  ui_->touches->setRowCount(static_cast<int>(calibration.residuals.size()));
  for (int row = 0; row < ui_->touches->rowCount(); ++row) {
    const calibration::TouchResidual& r = calibration.residuals[static_cast<std::size_t>(row)];
    const QString cells[] = {QString::fromStdString(r.touch), millimetres(r.before_mm),
                             millimetres(r.after_mm),
                             r.left_out ? tr("left out") : millimetres(r.heldout_mm)};
    for (int column = 0; column < 4; ++column) {
      auto* item = new QTableWidgetItem(cells[column]);
      if (column > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      ui_->touches->setItem(row, column, item);
    }
  }
  ui_->touches->resizeColumnsToContents();
  ui_->touches->horizontalHeader()->setStretchLastSection(true);
  ui_->buttons->button(QDialogButtonBox::Save)->setText(tr("Save as Hand Calibration..."));
  connect(ui_->buttons->button(QDialogButtonBox::Save), &QPushButton::clicked, this, [this] {
    const QString file = chooseFileToSave(this, tr("Save the hand calibration"), "paths/calibrations",
                                          tr("Hand calibration (*.yaml)"));
    if (!file.isEmpty()) save(file);
  });
  connect(ui_->buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

HandCalibrationDialog::~HandCalibrationDialog() = default;

bool HandCalibrationDialog::save(const QString& file) {
  try {
    calibration::writeHandCalibration(calibration_, model_, file.toStdString());
    return true;
  } catch (const std::exception& e) {
    QMessageBox::warning(this, tr("Hand calibration not saved"),
                         tr("%1\n\nChoose a folder you can write to, with free space.").arg(e.what()));
    return false;
  }
}

}  // namespace hx::gui
