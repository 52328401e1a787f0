// SPDX-License-Identifier: MIT
/// @file The cloud shown in the 3D view and edited there: the editor's points and fits drawn,
/// the inspect tool's clicks and rectangles turned into selections, the Edit menu's steps run,
/// and the analysis panel following every change.
///
/// While a session grows only its new points are written into the graph; an edit rebuilds it.
/// The fitted shape (superquadrics for a solid) is refitted on a worker thread at every refit
/// of the plane, and drawn when it arrives.
#pragma once

#include <Inventor/SbBox2f.h>
#include <QObject>

#include <functional>
#include <optional>
#include <vector>

#include "explore/cloud_editor.h"
#include "inventor/cloud_graph.h"
#include "inventor/ellipsoid_graph.h"
#include "inventor/shape_graph.h"
#include "shape_fitter.h"

class QAction;
class SoQtExaminerViewer;

namespace hx::gui {

class AnalysisPanel;

class CloudInspector : public QObject {
  Q_OBJECT

 public:
  /// Draws into `viewer`'s scene; shows the fits and picks in `panel`.
  CloudInspector(SoQtExaminerViewer* viewer, AnalysisPanel* panel, QObject* parent);

  /// The actions this drives: the inspect tool's toggle and the Edit menu's steps.
  struct Actions {
    QAction *inspect, *undo, *redo, *delete_selected, *select_none, *clear;
  };
  void takeActions(const Actions& actions);

  const explore::CloudEditor& editor() const { return editor_; }
  explore::CloudEditor& editor() { return editor_; }
  SoSeparator* root() const { return root_.get(); }
  inventor::CloudGraph& graph() { return graph_; }
  inventor::ShapeGraph& shapeGraph() { return shape_graph_; }

  /// A new cloud in the editor: the fitted shape is forgotten. `truth_surface` is a solid's
  /// true surface, known in simulation, that fits are measured against; `automatic` is the
  /// shape the analysis dock's automatic choice fits (a session's own, none for a plane).
  void startOver(const TriangleMesh& truth_surface = {},
                 shape::ShapeKind automatic = shape::ShapeKind::kPlane);
  /// The newest fitted shape, if any.
  const std::optional<FittedShape>& shape() const { return fitter_->latest(); }
  /// Whether a shape fit runs on the worker thread.
  bool fitting() const { return fitter_->busy(); }

  /// Draws the editor's kept points: every one when `rebuild`, else the new ones. `refit`
  /// refits the plane (or box), recolours every point and refreshes the analysis panel.
  void refresh(bool rebuild, bool refit);
  /// Fits the shape again from scratch, not from the fit before (ShapeFitter::request()).
  void refitShapeAfresh() { refitShape(true); }
  /// Draws each kept point's 95 % uncertainty ellipsoid, where the point has a covariance.
  void setUncertaintyVisible(bool visible);
  void setColouring(explore::Colouring colouring);
  explore::Colouring colouring() const { return colouring_; }

  /// Selects the points drawn inside `region` (normalised viewport, y up), or added to it.
  void selectRegion(const SbBox2f& region, bool add);
  /// Selects the point drawn nearest to `at` and shows it in the panel.
  void selectNear(const SbVec2f& at);
  /// Runs an edit of the editor (delete, clear, undo, redo) and shows it.
  void edit(const std::function<void(explore::CloudEditor&)>& change);
  /// Deletes the selected points, or says how to select some.
  void deleteSelection();
  /// Enables Undo and Redo, saying what they would do.
  void updateActions();

 signals:
  /// The cloud or its history changed by an edit.
  void edited();
  /// Something to tell the person in the status bar.
  void message(const QString& text);

 private:
  std::vector<Vector3> positions(const std::vector<std::size_t>& indices) const;
  SbViewVolume viewVolume(float* aspect) const;
  void showFit();
  void showUncertainty();
  /// Asks the worker for the shape the panel's Fit box chooses, or clears it.
  void refitShape(bool afresh = false);
  void showShape(const FittedShape& shape);

  SoQtExaminerViewer* viewer_;
  Actions actions_{};
  AnalysisPanel* panel_;
  explore::CloudEditor editor_;
  explore::Colouring colouring_ = explore::Colouring::kBySignedDistance;
  inventor::CloudGraph graph_;
  inventor::ShapeGraph shape_graph_;
  inventor::EllipsoidGraph ellipsoids_;
  inventor::NodeRef<SoSeparator> root_;  // the cloud's graph, the shape's and the ellipsoids'
  ShapeFitter* fitter_;
  TriangleMesh truth_surface_;
  shape::ShapeKind automatic_kind_ = shape::ShapeKind::kPlane;
  std::vector<std::size_t> shown_;  // cloud indices in the order the graph holds them
};

}  // namespace hx::gui
