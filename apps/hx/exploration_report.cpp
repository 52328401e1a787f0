// SPDX-License-Identifier: MIT
#include "exploration_report.h"

#include <cmath>

#include "core/units.h"
#include "hand/hand_model.h"
#include "shape/shape_json.h"

namespace hx::cli {

namespace {

nlohmann::ordered_json rounded(const std::optional<double>& value, double step) {
  return value ? nlohmann::ordered_json(roundTo(*value, step)) : nlohmann::ordered_json();
}

}  // namespace

nlohmann::ordered_json reportJson(const explore::ExplorationSummary& summary) {
  const explore::PlaneFit& plane = summary.plane;
  const explore::SessionCounters& counters = summary.counters;
  const vision::FrameCounters& frames = summary.frames;
  nlohmann::ordered_json report;
  report["scenario"] = summary.name;
  report["method"] = methodName(summary.method);
  report["duration_s"] = roundTo(summary.duration_s, 0.01);
  report["points"] = summary.points;
  report["plane"] = {
      {"valid", plane.valid},
      {"sigma_mm", roundTo(mToMm(plane.sigma_m), 0.001)},
      {"normal",
       {roundTo(plane.normal.x(), 1e-4), roundTo(plane.normal.y(), 1e-4), roundTo(plane.normal.z(), 1e-4)}},
      {"points_below", summary.points_below_plane}};
  if (summary.shape) {
    report["shape"] = shape::shapeFitJson(*summary.shape);
    report["shape"]["kind"] = report["shape"]["shape"];
    for (const char* key : {"chamfer_mm", "f_score_5mm", "coverage"}) report["shape"][key] = nullptr;
    if (summary.simulation && summary.simulation->shape) {
      const explore::ShapeErrors& errors = *summary.simulation->shape;
      report["shape"]["chamfer_mm"] = roundTo(mToMm(errors.chamfer_m), 0.001);
      report["shape"]["f_score_5mm"] = roundTo(errors.f_score_5mm, 1e-4);
      report["shape"]["coverage"] = roundTo(errors.coverage, 1e-4);
    }
  } else {
    report["shape"] = {{"kind", nullptr}, {"error", summary.shape_error}};
  }
  // The touched surface against the truth (a 3D object in simulation): how many touches it
  // took to come within 5 mm, and where it ended.
  const explore::SurfaceProgress* surface =
      summary.simulation && summary.simulation->surface ? &*summary.simulation->surface : nullptr;
  const auto touches = [](const std::optional<long long>& count) {
    return count ? nlohmann::ordered_json(*count) : nlohmann::ordered_json();
  };
  report["touches"] = summary.counters.touches;
  report["touches_to_chamfer_5mm"] = surface ? touches(surface->touches_to_chamfer_5mm) : nullptr;
  report["touches_to_f90_5mm"] = surface ? touches(surface->touches_to_f90_5mm) : nullptr;
  report["chamfer_mm"] = surface && surface->chamfer_m ? rounded(mToMm(*surface->chamfer_m), 0.001) : nullptr;
  report["f_score_5mm"] = surface && surface->chamfer_m ? rounded(surface->f_score_5mm, 1e-4) : nullptr;
  report["tracking"] = {{"method", methodName(summary.method)},
                        {"frames", counters.frames},
                        {"lost_frames", counters.frames_lost}};
  report["camera_frames"] = {{"accepted", frames.accepted},
                             {"dropped", frames.dropped},
                             {"rejected",
                              {{"missing_image", frames.missing_image},
                               {"wrong_size", frames.wrong_size},
                               {"black", frames.black},
                               {"saturated", frames.saturated},
                               {"out_of_order", frames.out_of_order},
                               {"unsynchronised", frames.unsynchronised}}},
                             {"beyond_kept", frames.beyond_kept}};
  // The band's colours as they followed the room's light: when they were learned, and the hues
  // they ended on.
  nlohmann::ordered_json learned = nlohmann::ordered_json::array();
  for (const vision::ColourChange& change : summary.band_colours.learned) {
    learned.push_back({{"t_s", roundTo(change.time.seconds(), 0.001)},
                       {"frame", change.frame_index},
                       {"markers", change.learned.markers}});
  }
  report["band_colours"] = {{"follows_light", summary.band_colours.followed},
                            {"learned", learned},
                            {"adapted", summary.band_colours.adapted}};
  report["glove"] = {{"profile", summary.glove_profile},
                     {"calibration", methodName(summary.calibration_method)},
                     {"samples", counters.glove_samples},
                     {"flagged_samples", summary.flagged_glove_samples},
                     {"switch_transitions", counters.switch_transitions},
                     {"bounces_filtered", counters.bounces_filtered}};
  const auto& touch = summary.touch_calibration;
  // A robot's encoders need none.
  report["calibration"] = {{"method", touch           ? "touch"
                                      : summary.robot ? "none"
                                                      : "poses"},
                           {"touches", touch ? touch->touches : 0},
                           {"residual_mm", touch ? rounded(touch->residual_mm, 0.001) : nullptr},
                           {"heldout_residual_mm", touch && std::isfinite(touch->heldout_residual_mm)
                                                       ? rounded(touch->heldout_residual_mm, 0.001)
                                                       : nullptr},
                           {"left_out", touch ? touch->left_out : std::vector<std::string>{}},
                           {"closing_touches", touch ? touch->closing.touches : 0}};
  if (touch && !touch->closing.refused.empty())
    report["calibration"]["closing_refused"] = touch->closing.refused;
  report["world"] = {{"frame", summary.world_on_table ? "table" : "left_camera"}};
  report["rejected_contacts"] =
      counters.rejected_lost_band + counters.rejected_stale_pose + counters.rejected_invalid_joint;
  report["rejected"] = {{"lost_band", counters.rejected_lost_band},
                        {"stale_pose", counters.rejected_stale_pose},
                        {"invalid_joint", counters.rejected_invalid_joint}};
  report["fused_updates"] = counters.fused_updates;
  const auto lag = [](const explore::LagStatistic& statistic) {
    return nlohmann::ordered_json{{"mean_ms", roundTo(statistic.mean_ms(), 0.01)},
                                  {"max_ms", roundTo(statistic.max_ms, 0.01)}};
  };
  report["sync"] = {{"frame_behind_glove", lag(summary.sync.frame_behind_glove)},
                    {"pose_offset", lag(summary.sync.pose_offset)},
                    {"sample_wait", lag(summary.sync.sample_wait)}};
  if (const auto& stream = summary.glove_stream) {
    report["glove"]["stream"] = {{"malformed", stream->malformed},
                                 {"resyncs", stream->resyncs},
                                 {"disconnects", stream->disconnects},
                                 {"refused", stream->refused}};
    if (!stream->last_problem.empty()) report["glove"]["stream"]["last_problem"] = stream->last_problem;
  }
  if (summary.robot && !summary.simulation) {
    report["robot"] = {{"wrist", summary.wrist_stream ? "given" : "band"}};
    if (const auto& stream = summary.wrist_stream) {
      report["robot"]["wrist_stream"] = {
          {"poses", stream->poses}, {"malformed", stream->malformed}, {"disconnects", stream->disconnects}};
      if (!stream->last_problem.empty())
        report["robot"]["wrist_stream"]["last_problem"] = stream->last_problem;
    }
  }
  if (const auto& simulation = summary.simulation) {
    report["seed"] = simulation->seed;
    report["truth"] = {{"rms_mm", roundTo(mToMm(simulation->truth.rms_m), 0.001)},
                       {"median_mm", roundTo(mToMm(simulation->truth.median_m), 0.001)},
                       {"max_mm", roundTo(mToMm(simulation->truth.max_m), 0.001)}};
    const explore::ExplorationTruth::Person& person = simulation->person;
    if (const auto& robot = simulation->robot) {
      report["robot"] = {{"urdf", robot->urdf},
                         {"wrist", robot->wrist},
                         {"encoder_step_deg", robot->encoder_step_deg},
                         {"band_mount_sd_mm", robot->band_mount_sd_mm},
                         {"band_mount_sd_deg", robot->band_mount_sd_deg}};
      report["truth"]["robot"] = {{"band_mount_offset_mm", roundTo(robot->band_mount_offset_mm, 0.01)},
                                  {"band_mount_offset_deg", roundTo(robot->band_mount_offset_deg, 0.01)}};
    } else {
      report["person"] = {{"segment_sd_pct", person.spec.segment_sd_pct},
                          {"band_offset_sd_mm", person.spec.band_offset_sd_mm},
                          {"band_offset_sd_deg", person.spec.band_offset_sd_deg},
                          {"band_slip_mm_per_min", person.spec.band_slip_mm_per_min}};
      report["truth"]["person"] = {{"bone_scale_rms_pct", roundTo(person.bone_scale_rms_pct, 0.01)},
                                   {"band_offset_mm", roundTo(person.band_offset_mm, 0.01)},
                                   {"band_offset_deg", roundTo(person.band_offset_deg, 0.01)}};
    }
    report["tracking"]["position_rms_mm"] = rounded(simulation->position_rms_mm, 0.001);
    report["tracking"]["rotation_rms_deg"] = rounded(simulation->rotation_rms_deg, 0.001);
    report["glove"]["joint_rms_deg"] = rounded(simulation->joint_rms_deg, 0.001);
    // How honest the claimed uncertainties were: the share of true errors inside the 95 %
    // regions, and the mean squared distance (6 for a pose, 3 for a point, if exact).
    const auto honesty = [](const std::optional<explore::CovarianceHonesty>& counted, const char* what) {
      if (!counted) return nlohmann::ordered_json(nullptr);
      return nlohmann::ordered_json{{what, counted->measured},
                                    {"inside_95_pct", roundTo(100.0 * counted->inside_95, 0.1)},
                                    {"mean_mahalanobis_sq", roundTo(counted->mean_mahalanobis_sq, 0.01)}};
    };
    report["truth"]["pose_covariance"] = honesty(simulation->pose_covariance, "poses");
    report["truth"]["contact_covariance"] = honesty(simulation->contact_covariance, "contacts");
    if (simulation->contact_covariance) {
      nlohmann::ordered_json by_finger = nlohmann::ordered_json::object();
      for (const hand::Finger finger : hand::kAllFingers) {
        const auto& counted = simulation->contact_covariance_by_finger[static_cast<std::size_t>(finger)];
        if (counted) by_finger[hand::fingerName(finger)] = honesty(counted, "contacts");
      }
      report["truth"]["contact_covariance"]["by_finger"] = by_finger;
    }
    if (const auto& box = simulation->box) {
      report["box"] = {{"valid", box->valid},
                       {"edges_mm",
                        {roundTo(mToMm(box->edges_m.x()), 0.01), roundTo(mToMm(box->edges_m.y()), 0.01),
                         roundTo(mToMm(box->edges_m.z()), 0.01)}},
                       {"yaw_deg", roundTo(radToDeg(box->yaw_rad), 0.01)}};
    }
  }
  return report;
}

}  // namespace hx::cli
