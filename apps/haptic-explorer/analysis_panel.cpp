// SPDX-License-Identifier: MIT
#include "analysis_panel.h"

#include <QHeaderView>
#include <QPixmap>
#include <QSettings>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "hand/hand_model.h"
#include "histogram_widget.h"
#include "inventor/shape_graph.h"
#include "shape_fitter.h"
#include "ui_analysis_panel.h"

namespace hx::gui {

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent), ui_(std::make_unique<Ui::AnalysisPanel>()) {
  ui_->setupUi(this);
  ui_->shape_parts->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  ui_->shape_kind->setCurrentIndex(
      std::clamp(QSettings().value("analysis/shape", 0).toInt(), 0, ui_->shape_kind->count() - 1));
  connect(ui_->shape_kind, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int index) {
    QSettings().setValue("analysis/shape", index);
    emit shapeChoiceChanged();
  });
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
    plane_distances_m_ = plane.signed_distances_m;
    if (!histogram_of_shape_) showHistogram(plane_distances_m_, false);
  } else {
    plane_distances_m_.clear();
    ui_->analysis_plane->setText(tr("none (%1)").arg(QString::fromStdString(plane.reason)));
    ui_->analysis_sigma->setText("-");
    if (!histogram_of_shape_) showHistogram({}, false);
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
  if (point->covariance)
    text += tr(", sd up to %1 mm").arg(mToMm(explore::longestAxisSd(*point->covariance)), 0, 'f', 2);
  ui_->analysis_picked->setText(text);
}

AnalysisPanel::ShapeChoice AnalysisPanel::shapeChoice() const {
  return static_cast<ShapeChoice>(ui_->shape_kind->currentIndex());
}

void AnalysisPanel::setShapeChoice(ShapeChoice choice) {
  ui_->shape_kind->setCurrentIndex(static_cast<int>(choice));
}

namespace {

QString millimetres(const Vector3& v_m) {
  return QString("%1, %2, %3")
      .arg(mToMm(v_m.x()), 0, 'f', 1)
      .arg(mToMm(v_m.y()), 0, 'f', 1)
      .arg(mToMm(v_m.z()), 0, 'f', 1);
}

}  // namespace

void AnalysisPanel::showHistogram(const std::vector<double>& signed_distances_m, bool of_shape) {
  std::vector<double> distances_mm;
  distances_mm.reserve(signed_distances_m.size());
  for (double d : signed_distances_m) distances_mm.push_back(mToMm(d));
  ui_->histogram->setValues(distances_mm);
  ui_->histogram->setOfShape(of_shape);
  ui_->histogram_title->setText(of_shape ? tr("Signed distance to the fitted shape")
                                         : tr("Signed distance to the plane"));
}

void AnalysisPanel::showShape(const FittedShape* shape, bool fitting) {
  ui_->shape_parts->clear();
  const bool had_shape = histogram_of_shape_;
  histogram_of_shape_ = shape != nullptr && shape->fit;
  if (had_shape && !histogram_of_shape_) showHistogram(plane_distances_m_, false);
  if (shape == nullptr) {
    ui_->analysis_shape->setText(fitting ? tr("fitting ...") : tr("- (none asked for)"));
    return;
  }
  if (!shape->fit) {
    ui_->analysis_shape->setText(tr("none (%1)").arg(shape->error));
    return;
  }
  showHistogram(shape->signed_distances_m, true);
  const shape::ShapeFit& fit = *shape->fit;
  QString text = tr("%1: %n part(s), RMS %2 mm, %3 % of %4 points explained", "",
                    static_cast<int>(fit.primitives.size()))
                     .arg(QString::fromUtf8(shape::shapeKindName(fit.kind).data(),
                                            static_cast<int>(shape::shapeKindName(fit.kind).size())))
                     .arg(mToMm(fit.rms_m), 0, 'f', 2)
                     .arg(100.0 * fit.quality, 0, 'f', 0)
                     .arg(shape->points);
  if (shape->truth_errors) {
    text += tr("; against the true surface: Chamfer %1 mm, F-score at 5 mm %2, coverage %3 %")
                .arg(mToMm(shape->truth_errors->chamfer_m), 0, 'f', 2)
                .arg(shape->truth_errors->f_score_5mm, 0, 'f', 2)
                .arg(100.0 * shape->truth_errors->coverage, 0, 'f', 0);
  }
  if (fitting) text += tr(" (refitting ...)");
  ui_->analysis_shape->setText(text);
  for (std::size_t k = 0; k < fit.primitives.size(); ++k) {
    const shape::Primitive& primitive = fit.primitives[k];
    std::size_t members = 0;
    for (int part : fit.parts) members += part == static_cast<int>(k) ? 1 : 0;
    if (fit.parts.empty()) members = fit.inlierCount();
    auto* row = new QTreeWidgetItem(ui_->shape_parts);
    const Eigen::Vector3f colour = inventor::partColour(k);
    QPixmap swatch(12, 12);
    swatch.fill(QColor::fromRgbF(colour.x(), colour.y(), colour.z()));
    row->setIcon(0, swatch);
    row->setText(0, primitive.cavity ? tr("%1 (cavity)").arg(k + 1) : QString::number(k + 1));
    row->setText(1, millimetres(primitive.size_m));
    row->setText(
        2, primitive.kind == shape::Primitive::Kind::kSuperquadric
               ? QString("%1, %2").arg(primitive.epsilon.x(), 0, 'f', 2).arg(primitive.epsilon.y(), 0, 'f', 2)
               : QString("-"));
    row->setText(3, millimetres(primitive.T_cloud_primitive.translation()));
    row->setText(4, QString::number(members));
  }
}

}  // namespace hx::gui
