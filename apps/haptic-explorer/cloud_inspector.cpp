// SPDX-License-Identifier: MIT
#include "cloud_inspector.h"

#include <Inventor/Qt/viewers/SoQtExaminerViewer.h>
#include <Inventor/nodes/SoCamera.h>
#include <QAction>

#include "analysis_panel.h"
#include "core/units.h"
#include "inspect_tool.h"

namespace hx::gui {

CloudInspector::CloudInspector(SoQtExaminerViewer* viewer, AnalysisPanel* panel, QObject* parent)
    : QObject(parent),
      viewer_(viewer),
      panel_(panel),
      root_(new SoSeparator),
      fitter_(new ShapeFitter(this)) {
  root_->addChild(graph_.root());
  root_->addChild(shape_graph_.root());
  root_->addChild(ellipsoids_.root());
  connect(fitter_, &ShapeFitter::fitted, this, &CloudInspector::showShape);
  connect(panel_, &AnalysisPanel::shapeChoiceChanged, this, [this] {
    fitter_->reset();
    refitShape();
  });
}

void CloudInspector::startOver(const TriangleMesh& truth_surface, shape::ShapeKind automatic) {
  truth_surface_ = truth_surface;
  automatic_kind_ = automatic;
  fitter_->reset();
  shape_graph_.show({});
  panel_->showShape(nullptr, false);
}

void CloudInspector::refitShape(bool afresh) {
  using Choice = AnalysisPanel::ShapeChoice;
  std::optional<shape::ShapeKind> kind;
  switch (panel_->shapeChoice()) {
    case Choice::kAutomatic:
      // A plane is the cloud graph's own, drawn without a fit.
      if (automatic_kind_ != shape::ShapeKind::kPlane) kind = automatic_kind_;
      break;
    case Choice::kSuperquadrics:
      kind = shape::ShapeKind::kSuperquadrics;
      break;
    case Choice::kSuperquadric:
      kind = shape::ShapeKind::kSuperquadric;
      break;
    case Choice::kBox:
      kind = shape::ShapeKind::kBox;
      break;
    case Choice::kNone:
      break;
  }
  if (!kind) {
    fitter_->reset();
    shape_graph_.show({});
    showFit();
    panel_->showShape(nullptr, false);
    return;
  }
  // A session's object stands on its table (z = 0); a cloud from a file says nothing of one.
  std::optional<shape::HalfSpace> table;
  if (editor_.origin() == explore::CloudEditor::Origin::kSession)
    table = shape::HalfSpace{Vector3::UnitZ(), 0.0};
  fitter_->request(editor_.cloud().keptPositions(), *kind, truth_surface_, table, afresh);
  panel_->showShape(fitter_->latest() ? &*fitter_->latest() : nullptr, true);
}

void CloudInspector::showShape(const FittedShape& shape) {
  std::vector<TriangleMesh> parts_world;  // the cloud's frame is the world's
  if (shape.fit) {
    for (std::size_t k = 0; k < shape.fit->primitives.size(); ++k)
      parts_world.push_back(shape.fit->surfaceOf(k));
  }
  shape_graph_.show(parts_world);
  showFit();
  panel_->showShape(&shape, fitter_->busy());
}

void CloudInspector::takeActions(const Actions& actions) {
  actions_ = actions;
  auto* tool = new InspectTool(viewer_->getGLWidget(), actions.inspect);
  connect(tool, &InspectTool::clicked, this, &CloudInspector::selectNear);
  connect(tool, &InspectTool::dragged, this, &CloudInspector::selectRegion);
  connect(actions.undo, &QAction::triggered, this, [this] { edit(&explore::CloudEditor::undo); });
  connect(actions.redo, &QAction::triggered, this, [this] { edit(&explore::CloudEditor::redo); });
  connect(actions.delete_selected, &QAction::triggered, this, &CloudInspector::deleteSelection);
  connect(actions.clear, &QAction::triggered, this, [this] { edit(&explore::CloudEditor::clear); });
  connect(actions.select_none, &QAction::triggered, this, [this] {
    editor_.clearSelection();
    refresh(true, false);
  });
  updateActions();
}

void CloudInspector::updateActions() {
  if (actions_.undo == nullptr) return;
  actions_.undo->setEnabled(editor_.canUndo());
  actions_.undo->setText(tr("&Undo %1").arg(QString::fromStdString(editor_.undoText())).trimmed());
  actions_.redo->setEnabled(editor_.canRedo());
  actions_.redo->setText(tr("&Redo %1").arg(QString::fromStdString(editor_.redoText())).trimmed());
}

void CloudInspector::deleteSelection() {
  if (editor_.selection().empty()) {
    emit message(tr("Nothing selected: turn on Inspect (I), then drag a rectangle over points"));
    return;
  }
  edit(&explore::CloudEditor::deleteSelection);
}

std::vector<Vector3> CloudInspector::positions(const std::vector<std::size_t>& indices) const {
  std::vector<Vector3> p_world;
  p_world.reserve(indices.size());
  for (std::size_t i : indices) p_world.push_back(editor_.cloud().point(i).p_world);
  return p_world;
}

void CloudInspector::refresh(bool rebuild, bool refit) {
  if (refit) {
    editor_.analyse();
    panel_->show(editor_.plane(), editor_.cloud().keptCount(), editor_.truthError());
  }
  const explore::ContactCloud& cloud = editor_.cloud();
  if (rebuild || shown_.size() > cloud.keptCount()) {
    shown_ = cloud.keptIndices();
    graph_.reset(positions(shown_), editor_.colours(shown_, colouring_));
  } else {
    std::vector<std::size_t> added;
    for (std::size_t i = shown_.empty() ? 0 : shown_.back() + 1; i < cloud.size(); ++i) {
      if (!cloud.isDeleted(i)) added.push_back(i);
    }
    if (refit) graph_.recolour(editor_.colours(shown_, colouring_));
    graph_.append(positions(added), editor_.colours(added, colouring_));
    shown_.insert(shown_.end(), added.begin(), added.end());
  }
  if (rebuild || refit) {
    showFit();
    showUncertainty();
  }
  if (refit) refitShape();
}

void CloudInspector::setUncertaintyVisible(bool visible) {
  ellipsoids_.setVisible(visible);
  showUncertainty();
}

void CloudInspector::showUncertainty() {
  // Only while shown: a long session's ellipsoids are a large mesh.
  if (!ellipsoids_.visible()) return;
  std::vector<Vector3> centres;
  std::vector<Matrix3> covariances;
  const explore::ContactCloud& cloud = editor_.cloud();
  for (std::size_t i : cloud.keptIndices()) {
    if (!cloud.point(i).covariance) continue;
    centres.push_back(cloud.point(i).p_world);
    covariances.push_back(*cloud.point(i).covariance);
  }
  ellipsoids_.show(centres, covariances);
  if (centres.empty() && cloud.keptCount() > 0)
    emit message(
        tr("These points carry no covariance: a calibration by touch and the best tracker give one"));
}

void CloudInspector::showFit() {
  // The upright box is a solid's shape until a fitted one is drawn.
  const explore::BoxFit& box = editor_.box();
  const bool shape_drawn = shape_graph_.partCount() > 0;
  graph_.showBox(box.valid && !shape_drawn
                     ? std::optional<inventor::BoxShape>({box.centre, box.yaw_rad, box.edges_m})
                     : std::nullopt);
  const explore::PlaneFit& plane = editor_.plane();
  if (!plane.valid || editor_.solid()) {
    graph_.showPlane(std::nullopt);
    return;
  }
  const QString label = tr("sigma %1 mm").arg(mToMm(plane.sigma_m), 0, 'f', 2);
  graph_.showPlane(inventor::planeOver(editor_.cloud().keptPositions(), plane.centroid, plane.normal, 0.01,
                                       label.toStdString()));
}

void CloudInspector::setColouring(explore::Colouring colouring) {
  colouring_ = colouring;
  refresh(true, false);
}

SbViewVolume CloudInspector::viewVolume(float* aspect) const {
  const SbVec2s size = viewer_->getViewportRegion().getWindowSize();
  *aspect = size[1] > 0 ? static_cast<float>(size[0]) / static_cast<float>(size[1]) : 1.0f;
  return viewer_->getCamera()->getViewVolume(*aspect);
}

void CloudInspector::selectRegion(const SbBox2f& region, bool add) {
  float aspect = 1.0f;
  std::vector<std::size_t> inside;
  for (std::size_t rank : inventor::pointsInRegion(viewVolume(&aspect), positions(shown_), region)) {
    inside.push_back(shown_[rank]);
  }
  editor_.select(inside, add);
  refresh(true, false);
  emit message(
      tr("%1 points selected: Delete removes them, Ctrl+Z brings them back").arg(editor_.selection().size()));
}

void CloudInspector::selectNear(const SbVec2f& at) {
  float aspect = 1.0f;
  const SbViewVolume view = viewVolume(&aspect);
  const float radius = 8.0f / std::max<short>(viewer_->getViewportRegion().getWindowSize()[1], 1);
  const std::optional<std::size_t> rank = inventor::pointNear(view, positions(shown_), at, radius, aspect);
  const std::optional<std::size_t> index = rank ? std::optional(shown_[*rank]) : std::nullopt;
  editor_.select(index ? std::vector<std::size_t>{*index} : std::vector<std::size_t>{}, false);
  panel_->showPicked(index ? std::optional(editor_.cloud().point(*index)) : std::nullopt, index.value_or(0));
  refresh(true, false);
}

void CloudInspector::edit(const std::function<void(explore::CloudEditor&)>& change) {
  try {
    change(editor_);
  } catch (const std::exception& e) {
    emit message(tr("The edit is shown but not recorded: %1").arg(QString::fromStdString(e.what())));
  }
  refresh(true, true);
  updateActions();
  emit edited();
}

}  // namespace hx::gui
