// SPDX-License-Identifier: MIT
#include "analysis_panel.h"

#include <cmath>

#include "core/units.h"
#include "hand/hand_model.h"
#include "histogram_widget.h"
#include "ui_analysis_panel.h"

namespace hx::gui {

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::AnalysisPanel>()) {
  ui_->setupUi(this);
}

AnalysisPanel::~AnalysisPanel() = default;

void AnalysisPanel::show(const explore::PlaneFit& plane, std::size_t points,
                         const std::optional<explore::TruthError>& truth) {
  ui_->analysis_points->setText(QString::number(points));
  if (plane.valid) {
    ui_->analysis_plane->setText(tr("normal (%1, %2, %3), through (%4, %5, %6) mm")
                                     .arg(plane.normal.x(), 0, 'f', 3)
                                     .arg(plane.normal.y(), 0, 'f', 3)
                                     .arg(plane.normal.z(), 0, 'f', 3)
                                     .arg(mToMm(plane.centroid.x()), 0, 'f', 1)
                                     .arg(mToMm(plane.centroid.y()), 0, 'f', 1)
                                     .arg(mToMm(plane.centroid.z()), 0, 'f', 1));
    std::size_t below = 0;
    for (double d : plane.signed_distances_m) below += d < 0.0 ? 1 : 0;
    ui_->analysis_sigma->setText(tr("%1 mm (%2 points below, %3 above)")
                                     .arg(mToMm(plane.sigma_m), 0, 'f', 2)
                                     .arg(below)
                                     .arg(plane.signed_distances_m.size() - below));
    std::vector<double> distances_mm;
    distances_mm.reserve(plane.signed_distances_m.size());
    for (double d : plane.signed_distances_m) distances_mm.push_back(mToMm(d));
    ui_->histogram->setValues(distances_mm);
  } else {
    ui_->analysis_plane->setText(tr("none (%1)").arg(QString::fromStdString(plane.reason)));
    ui_->analysis_sigma->setText("-");
    ui_->histogram->setValues({});
  }
  ui_->analysis_truth->setText(truth ? tr("RMS %1 mm, median %2 mm, max %3 mm")
                                           .arg(mToMm(truth->rms_m), 0, 'f', 2)
                                           .arg(mToMm(truth->median_m), 0, 'f', 2)
                                           .arg(mToMm(truth->max_m), 0, 'f', 2)
                                     : tr("- (known in simulation only)"));
}

void AnalysisPanel::showPicked(const std::optional<explore::CloudPoint>& point, std::size_t index) {
  if (!point) {
    ui_->analysis_picked->setText(tr("- (Inspect, then click a point)"));
    return;
  }
  QString text = tr("#%1 at (%2, %3, %4) mm")
                     .arg(index + 1)
                     .arg(mToMm(point->p_world.x()), 0, 'f', 1)
                     .arg(mToMm(point->p_world.y()), 0, 'f', 1)
                     .arg(mToMm(point->p_world.z()), 0, 'f', 1);
  text +=
      tr(", finger %1")
          .arg(point->finger >= 0 ? hand::fingerName(static_cast<hand::Finger>(point->finger)) : "unknown");
  if (std::isfinite(point->time_s)) text += tr(", t = %1 s").arg(point->time_s, 0, 'f', 3);
  if (std::isfinite(point->quality)) text += tr(", quality %1").arg(point->quality, 0, 'f', 2);
  ui_->analysis_picked->setText(text);
}

}  // namespace hx::gui
