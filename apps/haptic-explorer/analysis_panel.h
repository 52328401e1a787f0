// SPDX-License-Identifier: MIT
/// @file The analysis of the cloud shown: its plane and sigma, in simulation the error
/// against the true geometry, a histogram of the signed distances, the picked point, and the
/// fitted shape with its parts (the kind chosen here, remembered across starts).
#pragma once

#include <QWidget>

#include <memory>
#include <optional>

#include "explore/analysis.h"
#include "explore/contact_cloud.h"
#include "shape/shape_fit.h"

namespace Ui {
class AnalysisPanel;
}

namespace hx::gui {

struct FittedShape;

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

  /// The Fit box: what is fitted to the points beside the plane.
  enum class ShapeChoice { kAutomatic, kSuperquadrics, kSuperquadric, kBox, kNone };
  ShapeChoice shapeChoice() const;
  void setShapeChoice(ShapeChoice choice);
  /// The fitted shape and its parts; `fitting` while a fit runs. Nothing shown: none is asked
  /// for (`shape` null, not fitting).
  void showShape(const FittedShape* shape, bool fitting);

 signals:
  void shapeChoiceChanged();

 private:
  void showHistogram(const std::vector<double>& signed_distances_m, bool of_shape);

  std::unique_ptr<Ui::AnalysisPanel> ui_;  // ui/analysis_panel.ui
  bool histogram_of_shape_ = false;        // else of the plane
  std::vector<double> plane_distances_m_;  // the plane's, shown again when the shape goes
};

}  // namespace hx::gui
