// SPDX-License-Identifier: MIT
// The window's point cloud at session sizes up to 100k points: one frame's new points
// appended in place, beside rebuilding the whole point set (what a naive view does every
// frame), and recolouring every point (what a plane refit costs the view).
#include <benchmark/benchmark.h>

#include <random>

#include "inventor/cloud_graph.h"

namespace {

using hx::Vector3;
using hx::inventor::CloudGraph;
using hx::inventor::Rgb;

std::pair<std::vector<Vector3>, std::vector<Rgb>> randomPoints(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coordinate(-0.2, 0.2);
  std::vector<Vector3> points;
  std::vector<Rgb> colours;
  for (std::size_t i = 0; i < count; ++i) {
    points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    colours.emplace_back(0.5f, 0.5f, 0.5f);
  }
  return {points, colours};
}

// A frame at 30 Hz adds a handful of points: 10 here.
constexpr std::size_t kPerFrame = 10;

void appendInPlace(benchmark::State& state) {
  const auto [existing, existing_colours] = randomPoints(static_cast<std::size_t>(state.range(0)), 1);
  const auto [frame, frame_colours] = randomPoints(kPerFrame, 2);
  CloudGraph graph;
  graph.reset(existing, existing_colours);
  for (auto _ : state) {
    state.PauseTiming();
    graph.reset(existing, existing_colours);
    state.ResumeTiming();
    graph.append(frame, frame_colours);
  }
  state.SetLabel("points before the frame: " + std::to_string(existing.size()));
}

void rebuildAll(benchmark::State& state) {
  auto [points, colours] = randomPoints(static_cast<std::size_t>(state.range(0)) + kPerFrame, 1);
  CloudGraph graph;
  for (auto _ : state) graph.reset(points, colours);
}

void recolourAll(benchmark::State& state) {
  const auto [points, colours] = randomPoints(static_cast<std::size_t>(state.range(0)), 1);
  CloudGraph graph;
  graph.reset(points, colours);
  for (auto _ : state) graph.recolour(colours);
}

BENCHMARK(appendInPlace)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(rebuildAll)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(recolourAll)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
