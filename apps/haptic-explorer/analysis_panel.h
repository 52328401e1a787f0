// SPDX-License-Identifier: MIT
/// @file The analysis of the cloud shown: its plane and sigma, in simulation the error
/// against the true geometry, a histogram of the signed distances, and the picked point.
#pragma once

#include <QLabel>
#include <QWidget>

#include <optional>

#include "explore/analysis.h"
#include "explore/contact_cloud.h"

namespace hx::gui {

class HistogramWidget;

class AnalysisPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AnalysisPanel(QWidget* parent = nullptr);
  /// `truth` is empty outside simulation.
  void show(const explore::PlaneFit& plane, std::size_t points,
            const std::optional<explore::TruthError>& truth);
  /// One point's attributes, or none.
  void showPicked(const std::optional<explore::CloudPoint>& point, std::size_t index);
  HistogramWidget* histogram() const { return histogram_; }

 private:
  QLabel* points_ = nullptr;
  QLabel* plane_ = nullptr;
  QLabel* sigma_ = nullptr;
  QLabel* truth_ = nullptr;
  QLabel* picked_ = nullptr;
  HistogramWidget* histogram_ = nullptr;
};

}  // namespace hx::gui
