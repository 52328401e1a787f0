// SPDX-License-Identifier: MIT
// hx-bench-guidance: how many touches the touched surface takes to come within 5 mm of the
// true one (Chamfer) and to an F-score of 0.9 at 5 mm, the guided person beside the sweep's
// fixed pattern, on the same scenario, person and seed. Prints one JSON object.
//   hx-bench-guidance [--seed S] [--pace-mm-s P] [--scenario NAME|FILE]...
// The default runs mug, pear, banana and box. The box's own scenario is the paper's: its edges
// alone, traced at whatever pace fills 112 s (8 mm/s), too slow for anyone to cover its faces in
// that time. Explored as a solid, its person traces at 30 mm/s (the pear's pace is 17 mm/s, the
// banana's 37, the mug's 54). --pace-mm-s sets one pace for every scenario named.
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "core/units.h"
#include "explore/surface_progress.h"
#include "sim/simulated_exploration.h"

namespace {

nlohmann::ordered_json count(const std::optional<long long>& touches) {
  return touches ? nlohmann::ordered_json(*touches) : nlohmann::ordered_json();
}

// The Chamfer distance after each touch measured, until both thresholds were met.
nlohmann::ordered_json chamferByTouch(const hx::explore::SurfaceProgress& progress) {
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (const hx::explore::SurfaceProgress::Step& step : progress.steps)
    steps.push_back({step.touch, std::round(hx::mToMm(step.chamfer_m) * 100.0) / 100.0});
  return steps;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names;
  std::uint64_t seed = 1;
  double pace_mm_s = 0.0;  // 0: the scenario's own
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--scenario") == 0)
      names.emplace_back(argv[i + 1]);
    else if (std::strcmp(argv[i], "--seed") == 0)
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (std::strcmp(argv[i], "--pace-mm-s") == 0)
      pace_mm_s = std::strtod(argv[i + 1], nullptr);
  }
  const bool defaults = names.empty();
  if (defaults) names = {"mug", "pear", "banana", "box"};
  nlohmann::ordered_json out;
  out["seed"] = seed;
  for (const std::string& name : names) {
    hx::sim::Scenario scenario = hx::sim::readScenario(hx::sim::scenarioPath(name));
    if (pace_mm_s > 0.0) scenario.pace_m_s = hx::mmToM(pace_mm_s);
    if (defaults && name == "box") scenario.pace_m_s = hx::mmToM(30.0);
    nlohmann::ordered_json row;
    if (scenario.pace_m_s > 0.0) row["pace_mm_s"] = hx::mToMm(scenario.pace_m_s);
    for (const auto strategy : {hx::sim::Scenario::Strategy::kSweep, hx::sim::Scenario::Strategy::kGuided}) {
      scenario.strategy = strategy;
      hx::sim::SimulatedExploration exploration(scenario, hx::Method::kBest, seed);
      while (exploration.step()) {
      }
      const hx::explore::SurfaceProgress progress =
          hx::explore::surfaceProgress(exploration.session(), exploration.truth()->surface);
      row[strategy == hx::sim::Scenario::Strategy::kGuided ? "guided" : "sweep"] = {
          {"duration_s", exploration.elapsed_s()},
          {"points", exploration.session().contacts().size()},
          {"touches", progress.touches},
          {"touches_to_chamfer_5mm", count(progress.touches_to_chamfer_5mm)},
          {"touches_to_f90_5mm", count(progress.touches_to_f90_5mm)},
          {"chamfer_mm", progress.chamfer_m ? nlohmann::ordered_json(hx::mToMm(*progress.chamfer_m))
                                            : nlohmann::ordered_json()},
          {"f_score_5mm", progress.f_score_5mm},
          {"chamfer_mm_by_touch", chamferByTouch(progress)}};
    }
    const auto& sweep = row["sweep"]["touches_to_chamfer_5mm"];
    const auto& guided = row["guided"]["touches_to_chamfer_5mm"];
    // The target: guided within 5 mm with at least 30 % fewer touches than the sweep.
    row["fewer_touches_pct"] =
        sweep.is_number() && guided.is_number()
            ? nlohmann::ordered_json(100.0 * (1.0 - guided.get<double>() / sweep.get<double>()))
            : nlohmann::ordered_json();
    out[scenario.name] = row;
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
