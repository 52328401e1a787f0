// SPDX-License-Identifier: MIT
#include "touch_routine_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <opencv2/imgproc.hpp>

#include "core/units.h"

namespace hx::gui {

namespace {

// The page as pixels, two to the millimetre: enough for a dock's width.
constexpr double kPagePixelsPerMm = 2.0;

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QString residualText(double value_mm) {
  return std::isfinite(value_mm) ? QString::number(value_mm, 'f', 1) : QString("-");
}

}  // namespace

SheetPicture::SheetPicture(QWidget* parent) : QWidget(parent) { setMinimumSize(160, 200); }

void SheetPicture::setSheet(const vision::CalibrationSheet& sheet) {
  sheet_ = sheet;
  cv::Mat rgb;
  cv::cvtColor(vision::calibrationSheetImage(sheet, kPagePixelsPerMm), rgb, cv::COLOR_BGR2RGB);
  page_ = QImage(rgb.data, rgb.cols, rgb.rows, static_cast<int>(rgb.step), QImage::Format_RGB888).copy();
  states_.assign(sheet.dots_m.size(), DotState::kPending);
  table_next_ = false;
  update();
}

void SheetPicture::setStates(std::vector<DotState> states, bool table_next) {
  states_ = std::move(states);
  table_next_ = table_next;
  update();
}

QRectF SheetPicture::pageRect() const {
  // The page whole, upright, with a margin of table around it for the free touches.
  const double margin = 14.0;
  const double scale =
      std::min((width() - 2 * margin) / sheet_.width_m, (height() - 2 * margin) / sheet_.height_m);
  const double w = scale * sheet_.width_m, h = scale * sheet_.height_m;
  return {0.5 * (width() - w), 0.5 * (height() - h), w, h};
}

QPointF SheetPicture::dotCentre(int number) const {
  const QRectF page = pageRect();
  const vision::Vector2& dot = sheet_.dots_m.at(static_cast<std::size_t>(number - 1));
  // The sheet's y is up the page; the widget's down.
  return {page.left() + dot.x() / sheet_.width_m * page.width(),
          page.bottom() - dot.y() / sheet_.height_m * page.height()};
}

void SheetPicture::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.fillRect(rect(), table_next_ ? kNextColour.lighter(150) : QColor(150, 150, 150));
  if (page_.isNull()) return;
  const QRectF page = pageRect();
  painter.drawImage(page, page_);
  const double scale = page.width() / sheet_.width_m;
  const double radius = std::max(4.0, 0.5 * sheet_.dot_diameter_m * scale + 2.0);
  for (std::size_t d = 0; d < states_.size(); ++d) {
    const QPointF centre = dotCentre(static_cast<int>(d) + 1);
    switch (states_[d]) {
      case DotState::kNext:
        painter.setPen(QPen(kNextColour.darker(130), 2.0));
        painter.setBrush(kNextColour);
        painter.drawEllipse(centre, 2.0 * radius, 2.0 * radius);
        break;
      case DotState::kMade:
        painter.setPen(Qt::NoPen);
        painter.setBrush(kMadeColour);
        painter.drawEllipse(centre, radius, radius);
        break;
      case DotState::kSkipped:
        painter.setPen(QPen(QColor(120, 120, 120), 2.0));
        painter.drawLine(centre + QPointF(-radius, -radius), centre + QPointF(radius, radius));
        painter.drawLine(centre + QPointF(-radius, radius), centre + QPointF(radius, -radius));
        break;
      case DotState::kPending:
        break;
    }
  }
}

TouchRoutinePanel::TouchRoutinePanel(QWidget* parent)
    : QWidget(parent),
      picture_(new SheetPicture),
      prompt_(new QLabel),
      table_(new QTableWidget(0, 4)),
      observed_(new QLabel),
      skip_(new QPushButton(tr("Skip this touch"))) {
  setObjectName("touch_routine_panel");
  prompt_->setObjectName("touch_prompt");
  prompt_->setWordWrap(true);
  QFont large = prompt_->font();
  large.setPointSizeF(large.pointSizeF() * 1.4);
  large.setBold(true);
  prompt_->setFont(large);
  table_->setHorizontalHeaderLabels({tr("Prompt"), tr("Before\nmm"), tr("After\nmm"), tr("Held out\nmm")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table_->verticalHeader()->setVisible(true);
  table_->setToolTip(tr(
      "Each touch made: how far its contacts landed from the target before (on the held poses' "
      "calibration), and once calibrated, after (on the calibration by touch) and with its fold held out"));
  observed_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(prompt_);
  layout->addWidget(picture_, 3);
  layout->addWidget(table_, 2);
  layout->addWidget(observed_);
  skip_->setToolTip(
      tr("The dot is out of reach, or the cameras cannot see the band there: on to the next "
         "prompt"));
  skip_->setEnabled(false);
  layout->addWidget(skip_, 0, Qt::AlignLeft);
  connect(skip_, &QPushButton::clicked, this, &TouchRoutinePanel::skipRequested);
}

void TouchRoutinePanel::begin(const vision::CalibrationSheet& sheet) {
  picture_->setSheet(sheet);
  dots_ = static_cast<int>(sheet.dots_m.size());
  table_->setRowCount(0);
  shown_touches_ = 0;
  closing_ = false;
  prompt_->setText(tr("Finding the calibration sheet: keep the hand out of view"));
  observed_->clear();
}

void TouchRoutinePanel::beginClosing() {
  shown_touches_ = 0;
  closing_ = true;
  prompt_->setText(tr("Closing the session: touch the sheet again, as prompted"));
}

void TouchRoutinePanel::showRoutine(const explore::TouchCollector& routine) {
  const std::vector<explore::TouchPromptPlan>& plan = routine.plan();
  // Each dot as its last prompt so far left it; the next one lit.
  std::vector<SheetPicture::DotState> states(static_cast<std::size_t>(dots_),
                                             SheetPicture::DotState::kPending);
  std::vector<bool> made(routine.prompted(), false);
  for (std::size_t prompt : routine.promptsMade()) made[prompt] = true;
  for (std::size_t i = 0; i < routine.prompted(); ++i) {
    if (plan[i].dot < 1 || plan[i].dot > dots_) continue;
    SheetPicture::DotState& state = states[static_cast<std::size_t>(plan[i].dot - 1)];
    if (made[i]) {
      state = SheetPicture::DotState::kMade;
    } else if (state != SheetPicture::DotState::kMade) {
      state = SheetPicture::DotState::kSkipped;
    }
  }
  const explore::TouchPromptPlan* next = routine.current();
  if (next != nullptr && next->dot >= 1 && next->dot <= dots_)
    states[static_cast<std::size_t>(next->dot - 1)] = SheetPicture::DotState::kNext;
  picture_->setStates(std::move(states), next != nullptr && next->dot < 1);
  skip_->setEnabled(next != nullptr);
  if (next != nullptr) {
    QString text = (closing_ ? tr("Closing touch %1 of %2: %3") : tr("Touch %1 of %2: %3"))
                       .arg(routine.prompted() + 1)
                       .arg(routine.planned())
                       .arg(QString::fromStdString(explore::describePrompt(*next)));
    if (routine.wrongFinger())
      text += tr(" (that was the %1)")
                  .arg(QString::fromStdString(calibration::fingerInWords(*routine.wrongFinger())));
    prompt_->setText(text);
  }
  for (; shown_touches_ < routine.touches().size(); ++shown_touches_) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    const std::size_t prompt = routine.promptsMade()[shown_touches_];
    table_->setVerticalHeaderItem(row,
                                  cell((closing_ ? QString("C") : QString()) + QString::number(prompt + 1)));
    QTableWidgetItem* prompted = cell(QString::fromStdString(explore::describePrompt(plan[prompt])));
    prompted->setToolTip(tr("%1 samples").arg(routine.touches()[shown_touches_].samples.size()));
    table_->setItem(row, 0, prompted);
    table_->setItem(row, 1, cell(residualText(mToMm(routine.distancesFromTarget_m()[shown_touches_]))));
    table_->scrollToBottom();
  }
  std::array<int, hand::kFingerCount> per_finger{};
  for (const calibration::Touch& touch : routine.touches()) ++per_finger[static_cast<int>(touch.finger)];
  QStringList counts;
  for (hand::Finger finger : hand::kAllFingers)
    counts << QString("%1 %2")
                  .arg(QString::fromStdString(calibration::fingerInWords(finger)))
                  .arg(per_finger[static_cast<int>(finger)]);
  observed_->setText(tr("Touched so far: %1").arg(counts.join(", ")));
}

void TouchRoutinePanel::showCalibration(const calibration::HandCalibration& calibration) {
  skip_->setEnabled(false);
  QString said = QString::fromStdString(calibration::describeCalibration(calibration));
  said[0] = said[0].toUpper();
  prompt_->setText(said);
  // The residuals are in the touches' order, as the table's rows are.
  for (int row = 0; row < table_->rowCount() && row < static_cast<int>(calibration.residuals.size()); ++row) {
    const calibration::TouchResidual& residual = calibration.residuals[static_cast<std::size_t>(row)];
    table_->setItem(row, 2, cell(residualText(residual.after_mm)));
    table_->setItem(row, 3, cell(residual.left_out ? tr("left out") : residualText(residual.heldout_mm)));
  }
  QStringList lines;
  for (const std::string& unobserved : calibration.unobserved) lines << QString::fromStdString(unobserved);
  observed_->setText(lines.isEmpty() ? tr("Every finger touched was observed flat and curled.")
                                     : tr("Poorly observed: %1").arg(lines.join("; ")));
}

QString TouchRoutinePanel::prompt() const { return prompt_->text(); }
QString TouchRoutinePanel::observed() const { return observed_->text(); }

}  // namespace hx::gui
