// SPDX-License-Identifier: MIT
/// @file What an exploration gives, as typed values: what every exploration knows (its points
/// and their plane, what was rejected and why, its sources' counters and lags), and what only
/// a live glove or a simulation knows, present when known. Text (report.json, the terminal)
/// is written from it at the edge.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/method.h"
#include "explore/analysis.h"
#include "explore/exploration.h"
#include "explore/exploration_session.h"
#include "explore/surface_progress.h"
#include "glove/glove_source.h"
#include "shape/shape_fit.h"
#include "vision/frame_validator.h"

namespace hx::explore {

/// How far a fitted shape's outer surface is from the true surface, and how much of the
/// truth the contacts reached.
struct ShapeErrors {
  double chamfer_m = 0.0;    ///< symmetric Chamfer distance, sampled
  double f_score_5mm = 0.0;  ///< of the fit against the truth at 5 mm
  double coverage = 0.0;     ///< the share of the true surface within 5 mm of a contact
};

/// How honest claimed uncertainties were against the true errors: how many were measured, the
/// share inside their 95 % region (95 % if exact), and the mean squared Mahalanobis distance
/// (the degrees of freedom if exact).
struct CovarianceHonesty {
  long long measured = 0;
  double inside_95 = 0.0;
  double mean_mahalanobis_sq = 0.0;
};

/// What only a simulation knows: how far the result, the tracker and the glove were off.
struct SimulationErrors {
  std::uint64_t seed = 0;
  TruthError truth;                       ///< of the points against the true geometry
  std::optional<double> position_rms_mm;  ///< of the tracked band poses; none when never tracked
  std::optional<double> rotation_rms_deg;
  std::optional<double> joint_rms_deg;  ///< of the glove's sensed joints at the contacts
  /// The tracker's pose covariances against the true poses (best mode; none without any).
  std::optional<CovarianceHonesty> pose_covariance;
  /// Each contact's covariance against its true fingertip, over the contacts whose covariance is
  /// complete, and per finger (none for a finger without such contacts).
  std::optional<CovarianceHonesty> contact_covariance;
  std::array<std::optional<CovarianceHonesty>, hand::kFingerCount> contact_covariance_by_finger;
  std::optional<BoxFit> box;                     ///< the upright box fitted to a 3D object's points
  std::optional<ShapeErrors> shape;              ///< of the fitted shape, for a 3D object
  std::optional<SurfaceProgress> surface;        ///< of the touched surface, for a 3D object
  ExplorationTruth::Person person;               ///< who explored
  std::optional<ExplorationTruth::Robot> robot;  ///< or which robot
};

struct ExplorationSummary {
  std::string name;  ///< the scenario, or the devices
  Method method = Method::kBest;
  double duration_s = 0.0;  ///< session time explored
  std::size_t points = 0;
  PlaneFit plane;  ///< of the points, fitted once here
  /// The shape fitted to the points: superquadrics for a 3D object, the plane for a
  /// printout. None with too few points for one, `shape_error` saying why.
  std::optional<shape::ShapeFit> shape;
  std::string shape_error;
  long long points_below_plane = 0;
  SessionCounters counters;
  vision::FrameCounters frames;
  /// How the band's colours followed the light: each time they were learned, and how often
  /// they were adapted (ExplorationPipeline::colourChanges()).
  struct BandColours {
    bool followed = false;  ///< the session learns and adapts them
    std::vector<vision::ColourChange> learned;
    long long adapted = 0;
  } band_colours;
  std::string glove_profile;
  Method calibration_method = Method::kBest;
  /// The calibration by touch the session ran on; none when it ran on held poses alone.
  struct TouchCalibration {
    int touches = 0;
    double residual_mm = 0.0;
    double heldout_residual_mm = 0.0;   ///< NaN when too few touches to hold any out
    std::vector<std::string> left_out;  ///< gross outliers, described ("dot 7, thumb")
    Exploration::Closing closing;       ///< of `touches`, those after exploring (Exploration::close())
  };
  std::optional<TouchCalibration> touch_calibration;
  std::int64_t flagged_glove_samples = 0;
  SyncStatistics sync;
  std::optional<glove::SourceCounters> glove_stream;  ///< a live glove's stream
  bool robot = false;  ///< a robot hand explored: its encoders need no calibration
  /// The world is the table's frame (Exploration::worldOnTable()): a solid's fit ends at z = 0.
  bool world_on_table = true;
  std::optional<WristSourceCounters> wrist_stream;  ///< a robot arm's wrist poses, when given
  std::optional<SimulationErrors> simulation;       ///< in simulation only
};

ExplorationSummary summarize(const Exploration& exploration);

/// How far `fit` is from the true `surface`, and how much of it the `points` cover (at 5 mm).
ShapeErrors shapeErrors(const shape::ShapeFit& fit, const TriangleMesh& surface,
                        const std::vector<Vector3>& points);

}  // namespace hx::explore
