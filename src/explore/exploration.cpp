// SPDX-License-Identifier: MIT
#include "explore/exploration.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace hx::explore {

double roundTo(double value, double step) {
  // Divide by the inverse step: a multiple of 0.001 then prints as written.
  return std::round(value * (1.0 / step)) / (1.0 / step);
}

nlohmann::ordered_json explorationReport(const Exploration& exploration) {
  const ExplorationSession& session = exploration.session();
  std::vector<Vector3> points;
  for (const ContactPoint& contact : session.contacts()) points.push_back(contact.p_world);
  const PlaneFit plane = fitPlane(points);
  const SessionCounters& counters = session.counters();
  nlohmann::ordered_json report;
  report["scenario"] = exploration.name();
  report["method"] = methodName(exploration.method());
  report["duration_s"] = roundTo(exploration.elapsed_s(), 0.01);
  report["points"] = points.size();
  report["plane"] = {
      {"valid", plane.valid},
      {"sigma_mm", roundTo(mToMm(plane.sigma_m), 0.001)},
      {"normal",
       {roundTo(plane.normal.x(), 1e-4), roundTo(plane.normal.y(), 1e-4), roundTo(plane.normal.z(), 1e-4)}},
      {"points_below", std::count_if(plane.signed_distances_m.begin(), plane.signed_distances_m.end(),
                                     [](double d) { return d < 0; })}};
  report["tracking"] = {{"method", vision::trackerMethodName(exploration.method() == Method::kPaper
                                                                 ? vision::TrackerMethod::kPaper
                                                                 : vision::TrackerMethod::kBest)},
                        {"frames", counters.frames},
                        {"lost_frames", counters.frames_lost}};
  const vision::FrameCounters& frames = exploration.frameCounters();
  report["camera_frames"] = {{"accepted", frames.accepted},
                             {"dropped", frames.dropped},
                             {"rejected",
                              {{"missing_image", frames.missing_image},
                               {"wrong_size", frames.wrong_size},
                               {"black", frames.black},
                               {"saturated", frames.saturated},
                               {"out_of_order", frames.out_of_order},
                               {"unsynchronised", frames.unsynchronised}}}};
  report["glove"] = {{"profile", exploration.calibration().profile().name()},
                     {"calibration", glove::methodName(exploration.calibration().method())},
                     {"samples", counters.glove_samples},
                     {"flagged_samples", session.gloveFaults().samples_with_faults},
                     {"switch_transitions", counters.switch_transitions},
                     {"bounces_filtered", counters.bounces_filtered}};
  report["rejected_contacts"] =
      counters.rejected_lost_band + counters.rejected_stale_pose + counters.rejected_invalid_joint;
  report["rejected"] = {{"lost_band", counters.rejected_lost_band},
                        {"stale_pose", counters.rejected_stale_pose},
                        {"invalid_joint", counters.rejected_invalid_joint}};
  report["fused_updates"] = counters.fused_updates;
  const SyncStatistics& sync = session.sync();
  const auto lag = [](const LagStatistic& statistic) {
    return nlohmann::ordered_json{{"mean_ms", roundTo(statistic.mean_ms(), 0.01)},
                                  {"max_ms", roundTo(statistic.max_ms, 0.01)}};
  };
  report["sync"] = {{"frame_behind_glove", lag(sync.frame_behind_glove)},
                    {"pose_offset", lag(sync.pose_offset)},
                    {"sample_wait", lag(sync.sample_wait)}};
  return report;
}

}  // namespace hx::explore
