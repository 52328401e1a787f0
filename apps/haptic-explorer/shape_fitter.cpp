// SPDX-License-Identifier: MIT
#include "shape_fitter.h"

#include <QtConcurrent/QtConcurrentRun>

#include <chrono>

namespace hx::gui {

ShapeFitter::ShapeFitter(QObject* parent) : QObject(parent) {
  connect(&watcher_, &QFutureWatcher<FittedShape>::finished, this, &ShapeFitter::delivered);
}

ShapeFitter::~ShapeFitter() { watcher_.waitForFinished(); }

void ShapeFitter::request(std::vector<Vector3> points_world, shape::ShapeKind kind,
                          const TriangleMesh& truth_surface, const std::optional<shape::HalfSpace>& support,
                          bool afresh) {
  Job job{generation_, std::move(points_world), kind, truth_surface, std::nullopt, support, afresh};
  if (!afresh && latest_ && latest_->fit && latest_->fit->kind == kind) job.previous = latest_->fit;
  if (busy()) {
    waiting_ = std::move(job);  // the newest points replace any that wait
    return;
  }
  start(std::move(job));
}

void ShapeFitter::reset() {
  ++generation_;
  waiting_.reset();
  latest_.reset();
}

FittedShape ShapeFitter::run(const Job& job) {
  FittedShape result;
  result.generation = job.generation;
  result.points = job.points_world.size();
  const auto started = std::chrono::steady_clock::now();
  try {
    shape::ShapeFitOptions options;
    options.previous = job.previous;
    options.support = job.support;
    result.fit = shape::fitShape(job.points_world, job.kind, options);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    result.signed_distances_m.reserve(job.points_world.size());
    for (std::size_t i = 0; i < job.points_world.size(); ++i) {
      const Vector3& p = job.points_world[i];
      bool inside = false;
      for (const shape::Primitive& primitive : result.fit->primitives)
        inside = inside || primitive.contains(p);
      result.signed_distances_m.push_back(inside ? -result.fit->residuals_m[i] : result.fit->residuals_m[i]);
    }
    if (!job.truth_surface.triangles.empty())
      result.truth_errors = explore::shapeErrors(*result.fit, job.truth_surface, job.points_world);
  } catch (const std::exception& error) {
    result.error = QString::fromStdString(error.what());
  }
  return result;
}

void ShapeFitter::start(Job job) {
  in_flight_ = true;
  watcher_.setFuture(QtConcurrent::run([job = std::move(job)] { return run(job); }));
}

void ShapeFitter::delivered() {
  FittedShape result = watcher_.result();
  in_flight_ = false;
  if (waiting_) {
    // A later request waits: it starts from this fit, unless the cloud has been replaced since.
    Job job = std::move(*waiting_);
    waiting_.reset();
    if (!job.afresh && result.generation == job.generation && result.fit && result.fit->kind == job.kind)
      job.previous = result.fit;
    start(std::move(job));
  }
  if (result.generation != generation_) return;
  latest_ = result;
  emit fitted(result);
}

}  // namespace hx::gui
