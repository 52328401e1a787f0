// SPDX-License-Identifier: MIT
// A live touch routine's devices, from the simulator: the calibration sheet on the table, the
// simulated person following the prompts a live session gives (the same plan), then tracing the
// grid. What their glove and cameras deliver is written out as device files (device_tape.h).
#pragma once

#include <cmath>
#include <memory>
#include <optional>

#include "core/units.h"
#include "glove/simulated_glove.h"
#include "hand/person.h"
#include "sim/stereo_renderer.h"
#include "sim/touch_routine.h"
#include "support/device_tape.h"
#include "support/held_pose_scenario.h"
#include "vision/calibration_sheet.h"

namespace hx::testing {

// The sheet on the table under the grid's printout, turned 5 degrees, and a renderer of the
// grid's rig that draws it in the scenario's light and noise (with the hand and arm, or not).
struct SheetOnTheTable {
  SheetOnTheTable(const sim::Scenario& scenario, const sim::SimulatedExploration& simulated,
                  bool hand_and_arm)
      : sheet(vision::readCalibrationSheet(vision::calibrationSheetPath("a4"))) {
    T_world_sheet.linear() = Eigen::AngleAxisd(degToRad(5.0), Vector3::UnitZ()).toRotationMatrix();
    T_world_sheet.translation() =
        -(T_world_sheet.linear() * Vector3(0.5 * sheet.width_m, 0.5 * sheet.height_m, 0.0));
    sim::SceneOptions scene;
    scene.seed = scenario.seed;
    scene.noise_sd = scenario.image_noise_sd;
    scene.light_k = scenario.light_k;
    scene.white_balance_k = scenario.white_balance_k;
    scene.hand_and_arm = hand_and_arm;
    scene.page_image = vision::calibrationSheetImage(sheet, 4.0);  // as the simulator draws it
    scene.page_width_m = sheet.width_m;
    scene.page_height_m = sheet.height_m;
    scene.T_left_page = simulated.T_world_left().inverse() * T_world_sheet;
    renderer.emplace(simulated.band(), simulated.rig(), scene);
  }
  vision::CalibrationSheet sheet;
  Transform3 T_world_sheet = Transform3::Identity();
  std::optional<sim::StereoRenderer> renderer;
};

// The devices of a live session with `routine` before the grid's first `grid_s` seconds: 12
// frames of the sheet alone, the routine, the grid. The simulated person does not wait for
// the prompts: a touch whose press registered nothing (the band hidden, another finger first)
// is skipped by the time they make the next one, so the setup's prompt timeout is their cadence.
class TouchRoutineDevices {
 public:
  TouchRoutineDevices(const std::filesystem::path& folder, explore::LiveSetup::TouchRoutine routine,
                      double grid_s = 4.0) {
    // With closing touches, the person makes them after the grid, prompted as the live session
    // will prompt them once closed.
    const sim::Scenario scenario = sim::readScenario(heldPoseScenario("grid"));
    DeviceTape tape;
    simulated = std::make_unique<sim::SimulatedExploration>(scenario, Method::kBest, std::nullopt, &tape);
    while (simulated->elapsed_s() < grid_s && simulated->step()) {
    }
    SheetOnTheTable table(scenario, *simulated, true);
    T_world_sheet = table.T_world_sheet;
    const double rate_hz = scenario.frame_rate_hz;
    std::vector<vision::StereoFrame> before;  // the session's frames before the grid
    for (int k = 0; k < 12; ++k)
      before.push_back(table.renderer->render(Timestamp::fromSeconds(k / rate_hz), k, std::nullopt));

    // The person who traced the grid, prompted as the live session will prompt them.
    explore::TouchPlanOptions plan_options;
    plan_options.touches = routine.touches;
    plan = explore::planTouches(table.sheet, plan_options, routine.seed);
    sim::TouchRoutineOptions follow;
    follow.plan = plan;
    follow.tremor_m = scenario.tremor_m;
    const hand::HumanHand model = hand::makeHumanHand(scenario.hand);
    const hand::Person person(scenario.person, model.model, hand::defaultT_band_wrist(), scenario.seed);
    const Transform3 T_left_world = simulated->T_world_left().inverse();
    const sim::TouchingOperator touching(
        person.hand(), table.sheet, table.T_world_sheet, follow, scenario.seed,
        [&](const Transform3& T_world_wrist) {
          return table.renderer->bandVisible(T_left_world * T_world_wrist *
                                             person.T_band_wrist(0.0).inverse());
        });
    // The band slips on through the routine into the grid, whose clock starts at its end.
    const double routine_s = touching.duration_s();
    const auto T_left_band_at = [&](double t_s) {
      return T_left_world * touching.wristAt(Timestamp::fromSeconds(t_s)) *
             person.T_band_wrist(t_s - routine_s).inverse();
    };
    glove::SimulatedGloveOptions glove_options;  // the grid's glove: its sensors come from the seed
    glove_options.seed = scenario.seed;
    glove_options.sensors.noise_raw = scenario.glove_noise_raw;
    glove::SimulatedGlove glove(simulated->calibration().profile(), model.model, glove_options);
    constexpr double kGloveRateHz = 100.0;
    const double start_s = static_cast<double>(before.size()) / rate_hz;
    std::vector<glove::GloveSample> routine_samples;
    long long sample = 0;
    // A few frames after the last lift, so that the routine is over before the grid begins.
    const long long routine_frames = static_cast<long long>(std::ceil(routine_s * rate_hz)) + 6;
    for (long long k = 0; k < routine_frames; ++k) {
      const double t_s = static_cast<double>(k) / rate_hz;
      for (; sample / kGloveRateHz <= t_s && sample / kGloveRateHz < routine_s; ++sample) {
        const sim::OperatorState state = touching.at(Timestamp::fromSeconds(sample / kGloveRateHz));
        routine_samples.push_back(glove.sample(Timestamp::fromSeconds(start_s + sample / kGloveRateHz),
                                               state.theta, state.force_N));
      }
      before.push_back(table.renderer->render(Timestamp::fromSeconds(start_s + t_s),
                                              static_cast<long long>(before.size()), T_left_band_at(t_s),
                                              T_left_band_at(std::max(0.0, t_s - 1.0 / rate_hz))));
    }
    // On the tape's clock: the grid's frames follow these.
    const double phase_s = tape.frames.front().time.seconds() - static_cast<double>(before.size()) / rate_hz;
    for (glove::GloveSample& routine_sample : routine_samples)
      routine_sample.time = Timestamp::fromSeconds(routine_sample.time.seconds() + phase_s);
    tape.samples.insert(tape.samples.begin(), routine_samples.begin(), routine_samples.end());
    grid_end_s =
        static_cast<double>(tape.frames.back().index + static_cast<long long>(before.size())) / rate_hz;
    if (routine.closing_touches > 0) {
      plan_options.touches = routine.closing_touches;
      closing_plan = explore::planTouches(table.sheet, plan_options, routine.seed + 1);
      sim::TouchRoutineOptions close;
      close.plan = closing_plan;
      close.tremor_m = scenario.tremor_m;
      const sim::TouchingOperator closing(
          person.hand(), table.sheet, table.T_world_sheet, close, scenario.seed + 1,
          [&](const Transform3& T_world_wrist) {
            return table.renderer->bandVisible(T_left_world * T_world_wrist *
                                               person.T_band_wrist(0.0).inverse());
          });
      // On the simulator's clock, a few frames after the grid's last frame and glove sample (which
      // runs ahead of it by the frames' latency); the band creeps on.
      const long long gap =
          1 + static_cast<long long>(std::ceil(
                  (tape.samples.back().time.seconds() - tape.frames.back().time.seconds()) * rate_hz));
      const double from_s = tape.frames.back().time.seconds() + static_cast<double>(gap) / rate_hz;
      const auto T_left_band_closing = [&](double t_s) {
        return T_left_world * closing.wristAt(Timestamp::fromSeconds(t_s)) *
               person.T_band_wrist(from_s + t_s).inverse();
      };
      // The same glove on the simulator's clock (its switches' bounces are timed on it).
      glove::SimulatedGlove closing_glove(simulated->calibration().profile(), model.model, glove_options);
      long long closing_sample = 0;
      const long long closing_frames = static_cast<long long>(std::ceil(closing.duration_s() * rate_hz)) + 6;
      const long long first_index = tape.frames.back().index + gap;
      for (long long k = 0; k < closing_frames; ++k) {
        const double t_s = static_cast<double>(k) / rate_hz;
        for (; closing_sample / kGloveRateHz <= t_s && closing_sample / kGloveRateHz < closing.duration_s();
             ++closing_sample) {
          const sim::OperatorState state = closing.at(Timestamp::fromSeconds(closing_sample / kGloveRateHz));
          tape.samples.push_back(closing_glove.sample(
              Timestamp::fromSeconds(from_s + closing_sample / kGloveRateHz), state.theta, state.force_N));
        }
        vision::StereoFrame frame = table.renderer->render(
            Timestamp::fromSeconds(from_s + t_s), first_index + k, T_left_band_closing(t_s),
            T_left_band_closing(std::max(0.0, t_s - 1.0 / rate_hz)));
        tape.frames.push_back(std::move(frame));
      }
    }
    setup = writeDeviceFiles(*simulated, scenario, tape, folder, before);
    setup.sheet = "a4";
    // The person's own cadence: a touch takes them a little over a second.
    routine.prompt_timeout_s = 1.2;
    setup.touch_routine = routine;
  }

  explore::LiveSetup setup;                              ///< the devices, the sheet and the routine
  std::unique_ptr<sim::SimulatedExploration> simulated;  ///< the grid on the held poses, with its truth
  std::vector<explore::TouchPromptPlan> plan;            ///< what the live session prompts
  std::vector<explore::TouchPromptPlan> closing_plan;    ///< and what it prompts to close
  double grid_end_s = 0.0;                               ///< the grid's last frame on the devices' clock
  Transform3 T_world_sheet = Transform3::Identity();     ///< the live world in the simulator's
};

}  // namespace hx::testing
