// SPDX-License-Identifier: MIT
/// @file A histogram of the points' signed distances to their plane, red below and green
/// above as in the paper's figure 6, or to a fitted shape, red inside and green outside.
#pragma once

#include <QWidget>

#include <vector>

namespace hx::gui {

class HistogramWidget : public QWidget {
  Q_OBJECT

 public:
  explicit HistogramWidget(QWidget* parent = nullptr);
  /// Signed distances in millimetres; the range is symmetric, to the largest |d| (at least 1 mm).
  void setValues(const std::vector<double>& values_mm);
  /// The counts per bin, for tests and for reading off.
  const std::vector<int>& counts() const { return counts_; }
  /// To the fitted shape (inside | outside) rather than the plane (below | above).
  void setOfShape(bool of_shape);
  QSize sizeHint() const override { return {320, 160}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<int> counts_;
  double range_mm_ = 1.0;
  bool of_shape_ = false;
};

/// Counts of `values` in `bins` equal bins over [-range, range]; values outside go to the end bins.
std::vector<int> histogram(const std::vector<double>& values, int bins, double range);

}  // namespace hx::gui
