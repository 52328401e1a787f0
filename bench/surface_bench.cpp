// SPDX-License-Identifier: MIT
// The touched surface at the sizes of a 3D exploration: adding one contact to a surface that
// holds 100 to 500 already, with the local processes beside one global process (a cell that
// holds everything); and meshing its mean at 32^3 and 64^3 corners.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "surface/gp_surface.h"
#include "surface/iso_surface.h"

namespace {

using hx::Vector3;
using hx::surface::GpSurface;
using hx::surface::GpSurfaceOptions;

// A mug's wall: a cylinder 4 cm in radius and 10 cm tall, touched at random with its normal.
struct Touch {
  Vector3 p, n;
};
std::vector<Touch> mugTouches(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi), height(0.0, 0.1);
  std::vector<Touch> touches;
  for (std::size_t i = 0; i < count; ++i) {
    const double a = angle(random);
    const Vector3 n(std::cos(a), std::sin(a), 0.0);
    touches.push_back({0.04 * n + Vector3(0.0, 0.0, height(random)), n});
  }
  return touches;
}

GpSurface surfaceOf(const std::vector<Touch>& touches, const GpSurfaceOptions& options) {
  GpSurface surface(options);
  for (const Touch& t : touches) surface.addContact(t.p, 0.002, t.n);
  return surface;
}

void addContact(benchmark::State& state, const GpSurfaceOptions& options) {
  const auto existing = mugTouches(static_cast<std::size_t>(state.range(0)), 1);
  const auto next = mugTouches(1, 2).front();
  for (auto _ : state) {
    state.PauseTiming();
    GpSurface surface = surfaceOf(existing, options);
    state.ResumeTiming();
    surface.addContact(next.p, 0.002, next.n);
    benchmark::DoNotOptimize(surface);
  }
  state.SetLabel("contacts before: " + std::to_string(existing.size()));
}

void addContactLocal(benchmark::State& state) { addContact(state, {}); }
void addContactGlobal(benchmark::State& state) {
  GpSurfaceOptions one_cell;
  one_cell.cell_m = 10.0;
  addContact(state, one_cell);
}

void meshMean(benchmark::State& state) {
  const GpSurface surface = surfaceOf(mugTouches(500, 1), {});
  const int corners = static_cast<int>(state.range(0));
  // The mug's box with 2 cm round it.
  const Vector3 low(-0.06, -0.06, -0.02);
  hx::surface::ScalarGrid grid =
      hx::surface::ScalarGrid::over(low, 0.14 / (corners - 1), {corners, corners, corners});
  for (auto _ : state) {
    surface.sampleMean(grid);
    benchmark::DoNotOptimize(hx::surface::isoSurface(grid));
  }
  state.SetLabel(std::to_string(corners) + "^3 corners");
}

BENCHMARK(addContactLocal)->Arg(100)->Arg(250)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(addContactGlobal)->Arg(100)->Arg(250)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(meshMean)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
