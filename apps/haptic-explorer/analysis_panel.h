// SPDX-License-Identifier: MIT
/// @file The analysis of the cloud shown: its plane and sigma, in simulation the error
/// against the true geometry, a histogram of the signed distances, and the picked point.
#pragma once

#include <QWidget>

#include <memory>
#include <optional>

#include "explore/analysis.h"
#include "explore/contact_cloud.h"

namespace Ui {
class AnalysisPanel;
}

namespace hx::gui {

class AnalysisPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AnalysisPanel(QWidget* parent = nullptr);
  ~AnalysisPanel() override;
  /// `truth` is empty outside simulation.
  void show(const explore::PlaneFit& plane, std::size_t points,
            const std::optional<explore::TruthError>& truth);
  /// One point's attributes, or none.
  void showPicked(const std::optional<explore::CloudPoint>& point, std::size_t index);

 private:
  std::unique_ptr<Ui::AnalysisPanel> ui_;  // ui/analysis_panel.ui
};

}  // namespace hx::gui
