// SPDX-License-Identifier: MIT
// hx-bench-guidance: how many touches the touched surface takes to come within 5 mm of the
// true one (Chamfer) and to an F-score of 0.9 at 5 mm, the guided person beside the sweep's
// fixed pattern, on the same scenario, person and seed. Prints one JSON object.
//   hx-bench-guidance [--seed S] [--scenario NAME|FILE]...   (default: mug, pear, banana, box)
#include <nlohmann/json.hpp>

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

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> names;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--scenario") == 0)
      names.emplace_back(argv[i + 1]);
    else if (std::strcmp(argv[i], "--seed") == 0)
      seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  if (names.empty()) names = {"mug", "pear", "banana", "box"};
  nlohmann::ordered_json out;
  out["seed"] = seed;
  for (const std::string& name : names) {
    hx::sim::Scenario scenario = hx::sim::readScenario(hx::sim::scenarioPath(name));
    nlohmann::ordered_json row;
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
          {"f_score_5mm", progress.f_score_5mm}};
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
