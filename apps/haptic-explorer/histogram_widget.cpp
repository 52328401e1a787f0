// SPDX-License-Identifier: MIT
#include "histogram_widget.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace hx::gui {

namespace {
constexpr int kBins = 41;  // odd: one bin centred on the plane
}

std::vector<int> histogram(const std::vector<double>& values, int bins, double range) {
  std::vector<int> counts(static_cast<std::size_t>(bins), 0);
  for (double value : values) {
    if (!std::isfinite(value)) continue;
    const int bin = static_cast<int>(std::floor((value + range) / (2.0 * range) * bins));
    ++counts[static_cast<std::size_t>(std::clamp(bin, 0, bins - 1))];
  }
  return counts;
}

HistogramWidget::HistogramWidget(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(120);
  setObjectName("histogram");
}

void HistogramWidget::setValues(const std::vector<double>& values_mm) {
  double largest = 1.0;
  for (double value : values_mm) {
    if (std::isfinite(value)) largest = std::max(largest, std::abs(value));
  }
  range_mm_ = std::ceil(largest);
  counts_ = histogram(values_mm, kBins, range_mm_);
  update();
}

void HistogramWidget::setOfShape(bool of_shape) {
  of_shape_ = of_shape;
  update();
}

void HistogramWidget::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  const int axis_height = fontMetrics().height() + 4;
  const QRect plot = rect().adjusted(6, 6, -6, -axis_height);
  const int highest = counts_.empty() ? 0 : *std::max_element(counts_.begin(), counts_.end());
  if (highest == 0) {
    painter.setPen(palette().text().color());
    painter.drawText(rect(), Qt::AlignCenter,
                     of_shape_ ? tr("no shape fitted yet") : tr("no plane fitted yet"));
    return;
  }
  const double bar_width = static_cast<double>(plot.width()) / static_cast<double>(counts_.size());
  const int middle = static_cast<int>(counts_.size()) / 2;
  for (std::size_t i = 0; i < counts_.size(); ++i) {
    const int height =
        static_cast<int>(std::round(static_cast<double>(plot.height()) * counts_[i] / highest));
    const QColor colour = static_cast<int>(i) < middle   ? QColor(220, 40, 30)
                          : static_cast<int>(i) > middle ? QColor(40, 180, 60)
                                                         : QColor(150, 150, 150);
    painter.fillRect(QRectF(plot.left() + bar_width * static_cast<double>(i), plot.bottom() - height,
                            bar_width - 1.0, height),
                     colour);
  }
  painter.setPen(palette().text().color());
  painter.drawLine(plot.bottomLeft(), plot.bottomRight());
  const QRect labels(plot.left(), plot.bottom() + 2, plot.width(), axis_height);
  painter.drawText(labels, Qt::AlignLeft | Qt::AlignTop, QString("-%1 mm").arg(range_mm_, 0, 'f', 0));
  painter.drawText(labels, Qt::AlignHCenter | Qt::AlignTop,
                   of_shape_ ? tr("0 (inside | outside)") : tr("0 (below | above)"));
  painter.drawText(labels, Qt::AlignRight | Qt::AlignTop, QString("+%1 mm").arg(range_mm_, 0, 'f', 0));
}

}  // namespace hx::gui
