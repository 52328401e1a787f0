// SPDX-License-Identifier: MIT
// hx-bench-exploration: how much faster than real time a whole simulated session runs on one
// core (rendering both cameras, tracking, the glove, the operator and the session engine),
// the paper method beside ours on the same scenario and seed. Prints one JSON object.
//   hx-bench-exploration [--scenario NAME|FILE] [--seed S]     (default: the grid, 2 minutes)
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "sim/simulated_exploration.h"

int main(int argc, char** argv) {
  std::string scenario_name = "grid";
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--scenario") == 0)
      scenario_name = argv[i + 1];
    else if (std::strcmp(argv[i], "--seed") == 0)
      seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  cv::setNumThreads(1);  // one core, as the target says
  const hx::sim::Scenario scenario = hx::sim::readScenario(hx::sim::scenarioPath(scenario_name));
  nlohmann::ordered_json out;
  out["scenario"] = scenario.name;
  out["noise_profile"] = scenario.noise_profile;
  out["frame_rate_hz"] = scenario.frame_rate_hz;
  out["seed"] = seed;
  for (const hx::Method method : {hx::Method::kPaper, hx::Method::kBest}) {
    const auto start = std::chrono::steady_clock::now();
    hx::sim::SimulatedExploration exploration(scenario, method, seed);
    const auto explore_start = std::chrono::steady_clock::now();
    long long frames = 0;
    while (exploration.step()) ++frames;
    const auto end = std::chrono::steady_clock::now();
    const double setup_s = std::chrono::duration<double>(explore_start - start).count();
    const double wall_s = std::chrono::duration<double>(end - explore_start).count();
    out[hx::methodName(method)] = {{"simulated_s", exploration.elapsed_s()},
                                   {"calibration_wall_s", setup_s},
                                   {"exploration_wall_s", wall_s},
                                   {"real_time_factor", exploration.elapsed_s() / wall_s},
                                   {"ms_per_stereo_frame", 1000.0 * wall_s / static_cast<double>(frames)},
                                   {"points", exploration.session().contacts().size()}};
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
