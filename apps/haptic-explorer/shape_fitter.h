// SPDX-License-Identifier: MIT
/// @file The fitted shape of a growing cloud, refitted on a worker thread so that drawing
/// never waits: requests that arrive while a fit runs collapse into one, run after it on
/// the newest points, and each refit starts from the fit before, so that it does not jump.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

#include "core/triangle_mesh.h"
#include "explore/exploration_summary.h"
#include "shape/shape_fit.h"

namespace hx::gui {

struct FittedShape {
  std::uint64_t generation = 0;  ///< of the request; fits of a cloud replaced are dropped
  std::size_t points = 0;        ///< fitted
  std::optional<shape::ShapeFit> fit;
  /// Per point, its distance to the nearest part's surface, negative inside a part.
  std::vector<double> signed_distances_m;
  QString error;                                     ///< why there is no fit
  std::optional<explore::ShapeErrors> truth_errors;  ///< against the true surface, in simulation
  double seconds = 0.0;                              ///< the fit's own time
};

class ShapeFitter : public QObject {
  Q_OBJECT

 public:
  explicit ShapeFitter(QObject* parent = nullptr);
  /// Waits for the fit that runs: it holds no more than a copy of the points.
  ~ShapeFitter() override;

  /// Fits `kind` to the points (world frame), measured against `truth_surface` when it is
  /// not empty; the result comes as fitted().
  /// `support`: the plane the shape stays above (a session's table).
  /// A fit starts from the one before, so that successive fits do not jump as points come;
  /// one `afresh` starts from scratch: the cloud is complete (a session has ended), and the
  /// window then shows the fit that the session's report and `hx fit` give.
  void request(std::vector<Vector3> points_world, shape::ShapeKind kind,
               const TriangleMesh& truth_surface = {},
               const std::optional<shape::HalfSpace>& support = std::nullopt, bool afresh = false);
  /// Forgets the fit and any waiting request (a new cloud): what still runs is dropped.
  void reset();
  /// A fit runs, or its result is not delivered yet: the worker may be done before its
  /// finished() reaches this thread, and until then the newest fit is not latest().
  bool busy() const { return in_flight_; }
  /// The newest fit delivered since the last reset().
  const std::optional<FittedShape>& latest() const { return latest_; }

 signals:
  void fitted(const hx::gui::FittedShape& shape);

 private:
  struct Job {
    std::uint64_t generation = 0;
    std::vector<Vector3> points_world;
    shape::ShapeKind kind = shape::ShapeKind::kSuperquadrics;
    TriangleMesh truth_surface;
    std::optional<shape::ShapeFit> previous;
    std::optional<shape::HalfSpace> support;
    bool afresh = false;
  };
  static FittedShape run(const Job& job);
  void start(Job job);
  void delivered();

  QFutureWatcher<FittedShape> watcher_;
  std::optional<Job> waiting_;
  std::optional<FittedShape> latest_;
  std::uint64_t generation_ = 1;
  bool in_flight_ = false;  ///< from start() until delivered()
};

}  // namespace hx::gui
