// SPDX-License-Identifier: MIT
#include "analysis_panel.h"

#include <QFormLayout>
#include <QVBoxLayout>

#include <cmath>

#include "core/units.h"
#include "hand/hand_model.h"
#include "histogram_widget.h"

namespace hx::gui {

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  const auto row = [&](const QString& title, const char* name) {
    auto* label = new QLabel("-");
    label->setObjectName(name);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setWordWrap(true);
    form->addRow(title, label);
    return label;
  };
  points_ = row(tr("Points"), "analysis_points");
  plane_ = row(tr("Plane"), "analysis_plane");
  sigma_ = row(tr("Sigma"), "analysis_sigma");
  truth_ = row(tr("Truth error"), "analysis_truth");
  picked_ = row(tr("Picked"), "analysis_picked");
  layout->addLayout(form);
  layout->addWidget(new QLabel(tr("Signed distance to the plane")));
  histogram_ = new HistogramWidget;
  layout->addWidget(histogram_, 1);
}

void AnalysisPanel::show(const explore::PlaneFit& plane, std::size_t points,
                         const std::optional<explore::TruthError>& truth) {
  points_->setText(QString::number(points));
  if (plane.valid) {
    plane_->setText(tr("normal (%1, %2, %3), through (%4, %5, %6) mm")
                        .arg(plane.normal.x(), 0, 'f', 3)
                        .arg(plane.normal.y(), 0, 'f', 3)
                        .arg(plane.normal.z(), 0, 'f', 3)
                        .arg(mToMm(plane.centroid.x()), 0, 'f', 1)
                        .arg(mToMm(plane.centroid.y()), 0, 'f', 1)
                        .arg(mToMm(plane.centroid.z()), 0, 'f', 1));
    std::size_t below = 0;
    for (double d : plane.signed_distances_m) below += d < 0.0 ? 1 : 0;
    sigma_->setText(tr("%1 mm (%2 points below, %3 above)")
                        .arg(mToMm(plane.sigma_m), 0, 'f', 2)
                        .arg(below)
                        .arg(plane.signed_distances_m.size() - below));
    std::vector<double> distances_mm;
    distances_mm.reserve(plane.signed_distances_m.size());
    for (double d : plane.signed_distances_m) distances_mm.push_back(mToMm(d));
    histogram_->setValues(distances_mm);
  } else {
    plane_->setText(tr("none (needs three points not on a line)"));
    sigma_->setText("-");
    histogram_->setValues({});
  }
  truth_->setText(truth ? tr("RMS %1 mm, median %2 mm, max %3 mm")
                              .arg(mToMm(truth->rms_m), 0, 'f', 2)
                              .arg(mToMm(truth->median_m), 0, 'f', 2)
                              .arg(mToMm(truth->max_m), 0, 'f', 2)
                        : tr("- (known in simulation only)"));
}

void AnalysisPanel::showPicked(const std::optional<explore::CloudPoint>& point, std::size_t index) {
  if (!point) {
    picked_->setText(tr("- (Inspect, then click a point)"));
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
  picked_->setText(text);
}

}  // namespace hx::gui
