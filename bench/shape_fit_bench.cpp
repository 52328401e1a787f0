// SPDX-License-Identifier: MIT
// hx-bench-shape-fit: the superquadric fitter on EMS's own stress test, beside the classic
// radial least-squares fit (every point trusted, as Solina's) on the same clouds, and the
// times of the refits the window runs: one superquadric to 300 contacts (and its fit from
// scratch), a decomposition of 2,000, a cup's and a traced mug's. One core. Prints one JSON
// object.
//   hx-bench-shape-fit [--trials N] [--seed S]        (default: 100 trials)
//
// A trial: a random superquadric (exponents in [0.1, 2], semi-axes in [0.5, 2.5]), 2,000
// surface points of which the 60 % nearest one of them are seen, each coordinate moved by
// uniform noise of 10 % of the smallest semi-axis (peak to peak), and 40 % as many outliers
// again from a Gaussian of the largest semi-axis around the centre. It succeeds when the
// fitted surface's Chamfer distance to the truth is at most 5 % of the largest semi-axis.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "core/data_paths.h"
#include "shape/decomposition.h"
#include "shape/superquadric_fit.h"
#include "shape/surface_metrics.h"
#include "sim/scenario.h"
#include "support/superquadric_clouds.h"
#include "support/traced_mug.h"

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int trials = 100;
  std::uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--trials") == 0) trials = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--seed") == 0) seed = std::strtoull(argv[i + 1], nullptr, 10);
  }
  std::mt19937_64 random(seed);
  nlohmann::ordered_json out;
  out["trials"] = trials;
  struct Method {
    const char* name;
    double outlier_ratio;
    hx::shape::SuperquadricSearch search;
    int successes = 0;
    std::vector<double> chamfer_share, ms;
  };
  // EMS's outlier prior set to the stress test's share of outliers (0.4 as many again: 29 %,
  // rounded up), as its authors tune it, with the thorough search (hx fit's) and the quick one
  // (a decomposition's); least squares trusts every point.
  using hx::shape::SuperquadricSearch;
  std::vector<Method> methods{{"ems", 0.4, SuperquadricSearch::kThorough, 0, {}, {}},
                              {"ems_quick_search", 0.4, SuperquadricSearch::kQuick, 0, {}, {}},
                              {"least_squares", 0.0, SuperquadricSearch::kQuick, 0, {}, {}}};
  for (int trial = 0; trial < trials; ++trial) {
    const hx::testing::SampledCloud cloud = hx::testing::stressCloud(
        hx::testing::randomSuperquadric(random), 2000, 0.6, 0.1, 0.4, seed * 1000 + trial);
    const double largest = cloud.truth.size_m.maxCoeff();
    for (Method& method : methods) {
      hx::shape::SuperquadricFitOptions options;
      options.outlier_ratio = method.outlier_ratio;
      options.search = method.search;
      const auto start = Clock::now();
      const hx::shape::SuperquadricFit fit = hx::shape::fitSuperquadric(cloud.points, options);
      method.ms.push_back(millisecondsSince(start));
      const double share = hx::testing::surfaceChamfer(fit.shape, cloud.truth) / largest;
      method.chamfer_share.push_back(share);
      method.successes += share <= 0.05;
    }
  }
  for (const Method& method : methods) {
    out["stress"][method.name] = {{"successes", method.successes},
                                  {"median_chamfer_share_of_largest_size", median(method.chamfer_share)},
                                  {"median_ms", median(method.ms)}};
  }

  // The window's refits: contacts on a touched object, few outliers.
  const hx::shape::Superquadric mug_body = [] {
    hx::shape::Superquadric sq;
    sq.size_m = hx::Vector3(0.04, 0.04, 0.05);
    sq.epsilon = Eigen::Vector2d(0.2, 1.0);
    return sq;
  }();
  // A refit starts from the fit before the last few contacts came, as the window's does; a fit
  // from scratch searches quickly or thoroughly.
  std::vector<double> refit_ms, quick_ms, thorough_ms, decomposition_ms, cup_ms;
  std::size_t cup_points = 0;
  for (int repeat = 0; repeat < 10; ++repeat) {
    const auto contacts = hx::testing::stressCloud(mug_body, 300, 0.8, 0.02, 0.05, 50 + repeat).points;
    hx::shape::SuperquadricFitOptions options;
    auto start = Clock::now();
    hx::shape::fitSuperquadric(contacts, options);
    thorough_ms.push_back(millisecondsSince(start));
    options.search = SuperquadricSearch::kQuick;
    start = Clock::now();
    hx::shape::fitSuperquadric(contacts, options);
    quick_ms.push_back(millisecondsSince(start));
    options.start =
        hx::shape::fitSuperquadric(std::vector<hx::Vector3>(contacts.begin(), contacts.end() - 10)).shape;
    start = Clock::now();
    hx::shape::fitSuperquadric(contacts, options);
    refit_ms.push_back(millisecondsSince(start));
    const auto many = hx::testing::stressCloud(mug_body, 2000, 0.8, 0.02, 0.05, 80 + repeat).points;
    start = Clock::now();
    hx::shape::decompose(many);
    decomposition_ms.push_back(millisecondsSince(start));
    // The same number of contacts on a cup, touched inside too: its body and a cavity.
    const auto cup = hx::testing::Cup().contacts(1150, 0.001, 90 + repeat);
    hx::shape::DecompositionOptions on_table;
    on_table.support = hx::shape::HalfSpace{hx::Vector3::UnitZ(), 0.0};
    start = Clock::now();
    hx::shape::decompose(cup, on_table);
    cup_ms.push_back(millisecondsSince(start));
    cup_points = cup.size();
  }
  out["refit_300_contacts_median_ms"] = median(refit_ms);
  out["fit_300_contacts_quick_search_median_ms"] = median(quick_ms);
  out["fit_300_contacts_thorough_search_median_ms"] = median(thorough_ms);
  out["decomposition_2000_contacts_median_ms"] = median(decomposition_ms);
  out["decomposition_of_a_cup_with_its_cavity"] = {{"contacts", cup_points}, {"median_ms", median(cup_ms)}};

  // The shipped mug as the simulated operator traces it (its rings, its handle's flanks, its
  // inside): points along its strokes 0.8 mm apart, each moved by 0.8 mm of noise per
  // coordinate, a fresh draw each time. How often its handle gets a part and its inside a
  // cavity, how close the fit is to the true surface, and how long it takes.
  const hx::sim::Scenario mug = hx::sim::readScenario(hx::modelFile("scenarios/mug.yaml"));
  const std::vector<hx::Vector3> mug_truth = hx::shape::sampleSurface(mug.surface, 20000, 7);
  std::vector<double> mug_ms, mug_f;
  std::size_t mug_points = 0;
  int with_handle = 0, with_cavity = 0;
  for (int repeat = 0; repeat < 10; ++repeat) {
    const auto contacts = hx::testing::pointsAlong(mug.strokes, 0.0008, 0.0008, 100 + repeat);
    hx::shape::DecompositionOptions on_table;
    on_table.support = hx::shape::HalfSpace{hx::Vector3::UnitZ(), 0.0};
    const auto start = Clock::now();
    const hx::shape::ShapeFit fit = hx::shape::decompose(contacts, on_table);
    mug_ms.push_back(millisecondsSince(start));
    with_handle += hx::testing::hasHandlePart(fit, contacts);
    with_cavity += hx::testing::hasCavity(fit);
    mug_f.push_back(hx::shape::fScore(fit.outerSurfaceSamples(20000, 6), mug_truth, 0.005));
    mug_points = contacts.size();
  }
  out["decomposition_of_a_traced_mug"] = {{"contacts", mug_points},
                                          {"noise_mm", 0.8},
                                          {"repeats", mug_ms.size()},
                                          {"median_ms", median(mug_ms)},
                                          {"with_a_handle_part", with_handle},
                                          {"with_a_cavity", with_cavity},
                                          {"median_f_score_5mm", median(mug_f)}};
  std::cout << out.dump(2) << "\n";
  return 0;
}
