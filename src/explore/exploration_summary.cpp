// SPDX-License-Identifier: MIT
#include "explore/exploration_summary.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/units.h"
#include "shape/surface_metrics.h"

namespace hx::explore {

namespace {

/// Sums squared Mahalanobis distances against their 95 % bound (a point's, unless told).
class HonestyCount {
 public:
  explicit HonestyCount(double bound_95 = kChiSquare3Dof95) : bound_95_(bound_95) {}
  void add(double mahalanobis_sq) {
    sum_ += mahalanobis_sq;
    inside_ += mahalanobis_sq <= bound_95_ ? 1 : 0;
    ++measured_;
  }
  std::optional<CovarianceHonesty> result() const {
    if (measured_ == 0) return std::nullopt;
    const auto n = static_cast<double>(measured_);
    return CovarianceHonesty{measured_, static_cast<double>(inside_) / n, sum_ / n};
  }

 private:
  double bound_95_;
  double sum_ = 0.0;
  long long inside_ = 0, measured_ = 0;
};

void measureHonesty(const ExplorationTruth& truth, const std::vector<ContactPoint>& contacts,
                    SimulationErrors& errors) {
  HonestyCount poses(kChiSquare6Dof95);
  for (const TrackedFrame& frame : truth.tracked_frames)
    if (std::isfinite(frame.pose_mahalanobis_sq)) poses.add(frame.pose_mahalanobis_sq);
  errors.pose_covariance = poses.result();
  // The truth keeps one fingertip per contact, in the session's order.
  if (truth.contact_fingertips.size() != contacts.size()) return;
  HonestyCount all;
  std::array<HonestyCount, hand::kFingerCount> by_finger;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (!contacts[i].covariance_complete) continue;
    const Vector3 error = contacts[i].p_world - truth.contact_fingertips[i];
    const double d2 = error.dot(contacts[i].covariance.ldlt().solve(error));
    all.add(d2);
    by_finger[static_cast<std::size_t>(contacts[i].finger)].add(d2);
  }
  errors.contact_covariance = all.result();
  for (std::size_t f = 0; f < by_finger.size(); ++f)
    errors.contact_covariance_by_finger[f] = by_finger[f].result();
}

SimulationErrors simulationErrors(const ExplorationTruth& truth, const std::vector<ContactPoint>& contacts,
                                  const std::vector<Vector3>& points) {
  SimulationErrors errors;
  errors.seed = truth.seed;
  errors.person = truth.person;
  errors.robot = truth.robot;
  errors.truth = truthError(points, truth.geometry);
  double position_sum = 0.0, rotation_sum = 0.0;
  long long tracked = 0;
  for (const TrackedFrame& frame : truth.tracked_frames) {
    if (!std::isfinite(frame.position_error_mm)) continue;
    position_sum += frame.position_error_mm * frame.position_error_mm;
    rotation_sum += frame.rotation_error_deg * frame.rotation_error_deg;
    ++tracked;
  }
  if (tracked > 0) {
    errors.position_rms_mm = std::sqrt(position_sum / static_cast<double>(tracked));
    errors.rotation_rms_deg = std::sqrt(rotation_sum / static_cast<double>(tracked));
  }
  if (truth.joint_errors > 0)
    errors.joint_rms_deg =
        radToDeg(std::sqrt(truth.joint_error_sum_rad2 / static_cast<double>(truth.joint_errors)));
  measureHonesty(truth, contacts, errors);
  if (truth.solid) errors.box = fitUprightBox(points);
  return errors;
}

}  // namespace

ShapeErrors shapeErrors(const shape::ShapeFit& fit, const TriangleMesh& surface,
                        const std::vector<Vector3>& points) {
  constexpr std::size_t kSamples = 20000;
  constexpr double kTolerance = 0.005;
  const std::vector<Vector3> fitted = fit.outerSurfaceSamples(kSamples, 1);
  const std::vector<Vector3> truth = shape::sampleSurface(surface, kSamples, 2);
  return {shape::chamferDistance(fitted, truth), shape::fScore(fitted, truth, kTolerance),
          shape::coverage(truth, points, kTolerance)};
}

ExplorationSummary summarize(const Exploration& exploration) {
  const ExplorationSession& session = exploration.session();
  std::vector<Vector3> points;
  points.reserve(session.contacts().size());
  for (const ContactPoint& contact : session.contacts()) points.push_back(contact.p_world);
  ExplorationSummary summary;
  summary.name = exploration.name();
  summary.method = exploration.method();
  summary.duration_s = exploration.elapsed_s();
  summary.points = points.size();
  summary.plane = fitPlane(points);
  summary.points_below_plane =
      std::count_if(summary.plane.signed_distances_m.begin(), summary.plane.signed_distances_m.end(),
                    [](double d) { return d < 0; });
  summary.counters = session.counters();
  summary.frames = exploration.frameCounters();
  summary.band_colours.followed = exploration.pipeline().learnsBandColours();
  for (const vision::ColourChange& change : exploration.pipeline().colourChanges()) {
    if (change.kind == vision::ColourChange::Kind::kLearned) {
      summary.band_colours.learned.push_back(change);
    } else {
      ++summary.band_colours.adapted;
    }
  }
  summary.glove_profile = exploration.calibration().profile().name();
  summary.calibration_method = exploration.calibration().method();
  if (const calibration::HandCalibration* touch = exploration.handCalibration())
    summary.touch_calibration = {touch->touches, touch->residual_mm, touch->heldout_residual_mm,
                                 touch->leftOut(), exploration.closing()};
  summary.flagged_glove_samples = session.gloveFaults().samples_with_faults;
  summary.sync = session.sync();
  if (const glove::SourceCounters* stream = exploration.gloveStreamCounters()) summary.glove_stream = *stream;
  summary.robot = exploration.robotHand() != nullptr;
  if (const WristSourceCounters* stream = exploration.wristStreamCounters()) summary.wrist_stream = *stream;
  const ExplorationTruth* truth = exploration.truth();
  summary.world_on_table = exploration.worldOnTable();
  try {
    // A solid stands on the table, the world's z = 0: its surface ends there. Where the world is
    // the left camera's, no table is known.
    shape::ShapeFitOptions options;
    if (summary.world_on_table) options.support = shape::HalfSpace{Vector3::UnitZ(), 0.0};
    summary.shape = shape::fitShape(points, exploration.shapeKind(), options);
  } catch (const std::invalid_argument& e) {
    summary.shape_error = e.what();
  }
  if (truth != nullptr) {
    summary.simulation = simulationErrors(*truth, session.contacts(), points);
    if (summary.shape && !truth->surface.triangles.empty()) {
      summary.simulation->shape = shapeErrors(*summary.shape, truth->surface, points);
    }
    if (!truth->surface.triangles.empty())
      summary.simulation->surface = surfaceProgress(session, truth->surface);
  }
  return summary;
}

}  // namespace hx::explore
