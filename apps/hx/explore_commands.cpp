// SPDX-License-Identifier: MIT
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <poll.h>
#include <unistd.h>

#include "calibration/hand_calibration_file.h"
#include "command_support.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/units.h"
#include "core/version.h"
#include "exploration_report.h"
#include "explore/analysis.h"
#include "explore/cloud_plot.h"
#include "explore/contact_cloud.h"
#include "explore/live_exploration.h"
#include "io/mesh_io.h"
#include "io/point_cloud_io.h"
#include "record/session_file.h"
#include "session/sessions.h"
#include "sim/error_budget.h"
#include "sim/scenario.h"
#include "sim/simulated_exploration.h"

namespace hx::cli {

namespace {

struct ExploreOptions {
  std::string scenario = "circle";
  std::string method = "best";
  std::string out;
  double seconds = 0.0;
  bool json = false;
  std::optional<long long> seed;
  int seeds = 1;                              // hx paper: average over this many seeds from --seed on
  std::string session;                        // hx explore: record into this session file
  std::optional<std::string> session_frames;  // the session library's default when not given
  // hx explore --live: devices instead of the simulator (explore::LiveSetup).
  bool live = false;
  std::string glove, glove_profile = "paper-23", glove_calibration, cameras, stereo;
  std::string colours;  // --live: the band's learned colours
  std::string sheet;    // --live: the calibration sheet on the table, the world's frame
  double frame_rate_hz = 30.0;
  double hand_length_mm = 0.0, hand_breadth_mm = 0.0;
  std::string urdf, tips, wrist;  // hx explore --live with a robot hand
  std::optional<double> contact_threshold;
  bool error_budget = false;               // hx explore --error-budget
  std::optional<std::string> calibration;  // hx explore: the scenario's calibration method, replaced
  int touches = 30;                        // hx explore --live --calibration touch: the prompts
  int closing_touches = explore::LiveSetup::kDefaultClosingTouches;  // and after the session, closing it
  double touch_timeout_s = 20.0;                                     // and how long each waits for its press
};

bool isCalibrationMethod(const std::optional<std::string>& calibration) {
  return calibration == "poses" || calibration == "touch";
}

// The scenario with the calibration method --calibration gives, if it does.
sim::Scenario withCalibration(sim::Scenario scenario, const std::optional<std::string>& calibration) {
  if (calibration && !isCalibrationMethod(calibration)) {
    throw std::invalid_argument(
        "--calibration " + *calibration +
        ": a simulated session calibrates itself; give poses or touch (a hand calibration "
        "file is for --live and for hx replay of a live session)");
  }
  if (calibration) {
    scenario.calibration.method = *calibration == "poses" ? sim::Scenario::Calibration::Method::kPoses
                                                          : sim::Scenario::Calibration::Method::kTouch;
  }
  return scenario;
}

void printReport(const nlohmann::ordered_json& report) {
  // What only a simulation knows (seed, truth, tracking and joint errors) is printed when there.
  const bool simulated = report.contains("truth");
  std::cout << "exploration '" << report["scenario"].get<std::string>() << "' ("
            << report["method"].get<std::string>() << " method"
            << (simulated ? ", seed " + report["seed"].dump() : std::string()) << "), "
            << report["duration_s"] << (simulated ? " s simulated in " : " s in ")
            << report["timing"]["wall_s"] << " s\n"
            << "  points: " << report["points"] << "\n"
            << "  plane fit: sigma " << report["plane"]["sigma_mm"] << " mm, "
            << report["plane"]["points_below"] << " points below the plane\n";
  if (simulated) {
    std::cout << "  error against the true geometry: RMS " << report["truth"]["rms_mm"] << " mm, median "
              << report["truth"]["median_mm"] << " mm, max " << report["truth"]["max_mm"] << " mm\n";
    if (report.contains("robot")) {
      const nlohmann::ordered_json& robot = report["robot"];
      std::cout << "  the robot: " << robot["urdf"].get<std::string>() << ", encoders of "
                << robot["encoder_step_deg"] << " deg, the wrist pose "
                << (robot["wrist"] == "band" ? "from the band tracked on its wrist, its mount "
                                             : "given by the arm")
                << (robot["wrist"] == "band"
                        ? report["truth"]["robot"]["band_mount_offset_mm"].dump() + " mm and " +
                              report["truth"]["robot"]["band_mount_offset_deg"].dump() +
                              " deg from its drawing"
                        : std::string())
                << "\n";
    } else {
      const nlohmann::ordered_json& person = report["truth"]["person"];
      std::cout << "  the person: bones " << person["bone_scale_rms_pct"] << " % RMS from the model's, band "
                << person["band_offset_mm"] << " mm and " << person["band_offset_deg"]
                << " deg from where the model assumes it (drawn from segment_sd_pct "
                << report["person"]["segment_sd_pct"] << ", band_offset_sd_mm "
                << report["person"]["band_offset_sd_mm"] << ", band_offset_sd_deg "
                << report["person"]["band_offset_sd_deg"] << ", band_slip_mm_per_min "
                << report["person"]["band_slip_mm_per_min"] << ")\n";
    }
  }
  if (const auto& calibration = report["calibration"]; calibration["method"] == "touch") {
    std::cout << "  calibration: by touch, " << calibration["touches"] << " touches";
    if (calibration["closing_touches"] != 0)
      std::cout << " (" << calibration["closing_touches"] << " of them after exploring, closing the session)";
    std::cout << ", residual " << calibration["residual_mm"] << " mm, held out "
              << calibration["heldout_residual_mm"] << " mm\n";
    if (calibration.contains("closing_refused"))
      std::cout << "    not closed: " << calibration["closing_refused"].get<std::string>()
                << "; the contacts stay on the calibration before exploring\n";
    for (const auto& touch : calibration["left_out"])
      std::cout << "    left out, far from its target: " << touch.get<std::string>() << "\n";
  } else if (report.contains("robot")) {
    std::cout << "  calibration: none, the encoders read the joints\n";
  } else {
    std::cout << "  calibration: from the held poses\n";
  }
  std::cout << "  rejected contacts: " << report["rejected_contacts"] << " (lost band "
            << report["rejected"]["lost_band"] << ", stale pose " << report["rejected"]["stale_pose"]
            << ", invalid joint " << report["rejected"]["invalid_joint"] << ")\n"
            << "  tracking: " << report["tracking"]["frames"] << " frames, "
            << report["tracking"]["lost_frames"] << " lost";
  if (simulated) {
    std::cout << ", position RMS " << report["tracking"]["position_rms_mm"] << " mm, rotation RMS "
              << report["tracking"]["rotation_rms_deg"] << " deg";
    // Whether the uncertainties claimed were honest: 95 % of the true errors inside is exact.
    const nlohmann::ordered_json& truth = report["truth"];
    for (const auto& [key, what] :
         {std::pair{"pose_covariance", "poses"}, std::pair{"contact_covariance", "contacts"}}) {
      if (truth[key].is_null()) continue;
      std::cout << "\n  " << what << "' uncertainty: " << truth[key]["inside_95_pct"] << " % of "
                << truth[key][what] << " true errors inside their 95 % region";
    }
  }
  if (!report["band_colours"]["learned"].empty() || report["band_colours"]["adapted"] != 0) {
    std::cout << "\n  band colours: learned " << report["band_colours"]["learned"].size() << " time(s)";
    if (!report["band_colours"]["learned"].empty())
      std::cout << ", first at " << report["band_colours"]["learned"][0]["t_s"] << " s";
    std::cout << "; adapted " << report["band_colours"]["adapted"] << " times";
  }
  std::cout << "\n  camera frames: " << report["camera_frames"]["accepted"] << " accepted, "
            << report["camera_frames"]["dropped"]
            << " dropped, rejected: " << report["camera_frames"]["rejected"].dump() << "\n"
            << "  glove: " << report["glove"]["samples"] << " samples ("
            << report["glove"]["profile"].get<std::string>() << ", "
            << report["glove"]["calibration"].get<std::string>() << " calibration), ";
  if (simulated) std::cout << "joint RMS " << report["glove"]["joint_rms_deg"] << " deg, ";
  std::cout << report["glove"]["flagged_samples"] << " flagged, " << report["glove"]["bounces_filtered"]
            << " switch bounces filtered\n";
  if (report["glove"].contains("stream")) {
    const auto& stream = report["glove"]["stream"];
    std::cout << "  glove stream: " << stream["malformed"] << " malformed records, " << stream["resyncs"]
              << " resyncs, " << stream["disconnects"] << " disconnects, " << stream["refused"]
              << " datagrams refused (not from the sender named)\n";
    if (stream.contains("last_problem"))
      std::cout << "    the last record dropped: " << stream["last_problem"].get<std::string>() << "\n";
  }
  if (report.contains("robot") && report["robot"].contains("wrist_stream")) {
    const nlohmann::ordered_json& stream = report["robot"]["wrist_stream"];
    std::cout << "  wrist poses from the arm: " << stream["poses"] << ", " << stream["malformed"]
              << " malformed lines dropped, " << stream["disconnects"] << " disconnects\n";
    if (stream.contains("last_problem"))
      std::cout << "    the last line dropped: " << stream["last_problem"].get<std::string>() << "\n";
  }
  if (report.contains("sync")) {
    const auto& sync = report["sync"];
    std::cout << "  sync: frames arrive " << sync["frame_behind_glove"]["mean_ms"]
              << " ms behind the glove (max " << sync["frame_behind_glove"]["max_ms"]
              << "); glove sample to band pose " << sync["pose_offset"]["mean_ms"] << " ms (max "
              << sync["pose_offset"]["max_ms"] << "); samples wait " << sync["sample_wait"]["mean_ms"]
              << " ms for their frame (max " << sync["sample_wait"]["max_ms"] << ")\n";
  }
  if (report.contains("box")) {
    const auto& edges = report["box"]["edges_mm"];
    std::cout << "  fitted box: " << edges[0] << " x " << edges[1] << " x " << edges[2] << " mm\n";
  }
  const auto& shape = report["shape"];
  if (!shape["kind"].is_null()) {
    std::cout << "  fitted shape: " << shape["kind"].get<std::string>() << ", " << shape["primitives"].size()
              << " primitive" << (shape["primitives"].size() == 1 ? "" : "s");
    const auto cavities = std::count_if(shape["primitives"].begin(), shape["primitives"].end(),
                                        [](const auto& primitive) { return primitive.contains("cavity"); });
    if (cavities > 0) std::cout << " (" << cavities << " a cavity)";
    std::cout << ", RMS " << shape["rms_mm"] << " mm";
    if (!shape["chamfer_mm"].is_null()) {
      std::cout << "; against the true surface: Chamfer " << shape["chamfer_mm"] << " mm, F-score at 5 mm "
                << shape["f_score_5mm"] << ", coverage " << shape["coverage"];
    }
    std::cout << "\n";
  } else {
    std::cout << "  no shape fitted: " << shape["error"].get<std::string>() << "\n";
  }
  if (!report["chamfer_mm"].is_null()) {
    const auto after = [&](const char* key) {
      return report[key].is_null() ? std::string("never") : "after " + report[key].dump() + " touches";
    };
    std::cout << "  touched surface: " << report["touches"] << " touches; within 5 mm (Chamfer) "
              << after("touches_to_chamfer_5mm") << ", F-score 0.9 at 5 mm " << after("touches_to_f90_5mm")
              << "; at the end Chamfer " << report["chamfer_mm"] << " mm, F-score " << report["f_score_5mm"]
              << "\n";
  }
}

// Runs an exploration until its end or `stop_after_s` (0: none), with progress on stderr.
void runToEnd(explore::Exploration& exploration, const std::string& method, double stop_after_s,
              const std::function<void()>& after_step) {
  double duration_s = exploration.duration_s();
  if (stop_after_s > 0.0) duration_s = duration_s > 0.0 ? std::min(stop_after_s, duration_s) : stop_after_s;
  int last_step = -1;
  ProgressLine progress;
  try {
    while ((duration_s <= 0.0 || exploration.elapsed_s() <= duration_s) && exploration.step()) {
      if (after_step) after_step();
      // Percent of a known length, else every whole second.
      const double fraction = duration_s > 0.0 ? std::min(1.0, exploration.elapsed_s() / duration_s) : -1.0;
      const int step =
          duration_s > 0.0 ? static_cast<int>(fraction * 100.0) : static_cast<int>(exploration.elapsed_s());
      if (step != last_step && (duration_s <= 0.0 || step % 5 == 0)) {
        progress.show("exploring " + exploration.name() + " (" + method + "): " +
                          (duration_s > 0.0 ? std::to_string(step) + " %" : std::to_string(step) + " s") +
                          ", " + std::to_string(exploration.session().contacts().size()) + " points",
                      fraction);
        last_step = step;
      }
    }
    progress.finish();
    // Closing a calibration by touch: the simulated operator's touches at once, a live one's as
    // they are made.
    exploration.close();
    while (exploration.closingRunning() && exploration.step()) {
      if (after_step) after_step();
    }
  } catch (...) {
    progress.finish();  // the error that follows starts a line of its own
    throw;
  }
}

// cloud.ply, .pcd, .xyz, .csv, plot.png, report.json, shape.json and shape.iv (when a shape
// was fitted), tracking.csv (when given) and hand-calibration.yaml (a calibration by touch) in `out`.
// Returns the names of the files written, in that order.
std::vector<std::string> writeOutputs(const std::filesystem::path& folder,
                                      const explore::Exploration& exploration,
                                      const nlohmann::ordered_json& report,
                                      const std::optional<shape::ShapeFit>& shape,
                                      const std::string& tracking_csv) {
  std::filesystem::create_directories(folder);
  explore::ContactCloud contacts;
  contacts.appendContacts(exploration.session().contacts());
  const std::vector<explore::Segment> truth =
      exploration.truth() ? exploration.truth()->geometry : std::vector<explore::Segment>{};
  const PointCloud cloud = contacts.exportCloud(truth);
  if (cloud.size() == 0)
    throw std::runtime_error("the session registered no contact point: nothing to export");
  std::vector<std::string> written{"cloud.ply", "cloud.pcd", "cloud.xyz", "cloud.csv"};
  for (const std::string& name : written) io::writePointCloud(cloud, folder / name);
  explore::writeCloudPlot(cloud.positions, truth, folder / "plot.png");
  writeFileAtomically(folder / "report.json", report.dump(2) + "\n");
  written.insert(written.end(), {"plot.png", "report.json"});
  if (shape) {
    writeFileAtomically(folder / "shape.json", report["shape"].dump(2) + "\n");
    io::writeMesh(shape->surface(), folder / "shape.iv");
    written.insert(written.end(), {"shape.json", "shape.iv"});
  }
  if (!tracking_csv.empty()) {
    writeFileAtomically(folder / "tracking.csv", tracking_csv);
    written.emplace_back("tracking.csv");
  }
  if (const calibration::HandCalibration* hand = exploration.handCalibration()) {
    calibration::writeHandCalibration(*hand, exploration.session().model(), folder / "hand-calibration.yaml");
    written.emplace_back("hand-calibration.yaml");
  }
  return written;
}

nlohmann::ordered_json withTiming(nlohmann::ordered_json report,
                                  std::chrono::steady_clock::time_point start) {
  report["timing"] = {
      {"wall_s",
       std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 100) /
           100}};
  return report;
}

// An exploration's report, and the files written to `out` (none when not given).
struct Explored {
  nlohmann::ordered_json report;
  std::string out;
  std::vector<std::string> written;
};

// Any exploration to its end (or `stop_after_s`), progress on stderr, `after_step` after each
// step; its report, and its outputs in `out` when given.
Explored exploreToEnd(explore::Exploration& exploration, const std::string& out, double stop_after_s,
                      const std::function<void()>& after_step = {}) {
  const auto start = std::chrono::steady_clock::now();
  runToEnd(exploration, methodName(exploration.method()), stop_after_s, after_step);
  const explore::ExplorationSummary summary = explore::summarize(exploration);
  Explored explored{withTiming(reportJson(summary), start), out, {}};
  const explore::ExplorationTruth* truth = exploration.truth();
  if (!out.empty()) {
    explored.written = writeOutputs(out, exploration, explored.report, summary.shape,
                                    truth ? explore::trackingCsv(*truth) : "");
  }
  return explored;
}

// The report as JSON, or as text followed by the files written.
void printExplored(const Explored& explored, bool json) {
  if (json) {
    std::cout << explored.report.dump(2) << "\n";
    return;
  }
  printReport(explored.report);
  if (explored.written.empty()) return;
  std::cout << "  wrote ";
  for (std::size_t i = 0; i < explored.written.size(); ++i)
    std::cout << (i == 0 ? "" : i + 1 == explored.written.size() ? " and " : ", ") << explored.written[i];
  std::cout << " to " << explored.out << "\n";
}

explore::LiveSetup liveSetupOf(const ExploreOptions& options) {
  explore::LiveSetup setup;
  setup.glove = options.glove;
  setup.glove_profile = options.glove_profile;
  setup.glove_calibration = options.glove_calibration;
  if (options.calibration == "touch") {
    setup.touch_routine = explore::LiveSetup::TouchRoutine{};
    setup.touch_routine->touches = options.touches;
    setup.touch_routine->prompt_timeout_s = options.touch_timeout_s;
    setup.touch_routine->closing_touches = options.closing_touches;
  } else if (options.calibration) {
    setup.hand_calibration = *options.calibration;
  }
  setup.cameras = options.cameras;
  setup.frame_rate_hz = options.frame_rate_hz;
  setup.stereo_calibration = options.stereo;
  setup.band_colours = options.colours;
  setup.sheet = options.sheet;
  setup.method = methodFromName(options.method);
  if (options.hand_length_mm > 0.0) setup.hand.length_m = mmToM(options.hand_length_mm);
  if (options.hand_breadth_mm > 0.0) setup.hand.breadth_m = mmToM(options.hand_breadth_mm);
  setup.urdf = options.urdf;
  setup.tips = options.tips;
  setup.wrist = options.wrist;
  setup.contact_threshold = options.contact_threshold;
  return setup;
}

// A robot's encoders need no calibration; its wrist pose comes from the band or the arm.
void checkLiveRobotOptions(const ExploreOptions& options) {
  if (options.glove.empty())
    throwInvalidArgument("hx explore --live --urdf", "expected --glove (the encoders)");
  if (!options.glove_calibration.empty() || options.calibration) {
    throwInvalidArgument(
        "hx explore --live --urdf",
        "a robot's encoders read its joints: leave out --glove-calibration and --calibration");
  }
  if (options.wrist.empty() && (options.cameras.empty() || options.stereo.empty())) {
    throwInvalidArgument(
        "hx explore --live --urdf",
        "expected --wrist (the arm's wrist pose) or --cameras and --stereo (the band on its wrist)");
  }
}

void checkLivePersonOptions(const ExploreOptions& options) {
  if (!options.wrist.empty() || options.contact_threshold)
    throwInvalidArgument("hx explore --live",
                         "--wrist and --contact-threshold are a robot's: give its hand as --urdf");
  for (const auto& [value, flag] :
       {std::pair{&options.glove, "--glove"}, std::pair{&options.cameras, "--cameras"},
        std::pair{&options.stereo, "--stereo"}}) {
    if (value->empty()) throwInvalidArgument("hx explore --live", std::string("expected ") + flag);
  }
  if (options.calibration == "poses") {
    throwInvalidArgument("hx explore --live",
                         "--calibration poses: with --live the held poses' calibration is a file, from hx "
                         "glove calibrate: give it as --glove-calibration");
  }
  if (options.calibration == "touch") {
    if (options.glove_calibration.empty() || options.sheet.empty()) {
      throwInvalidArgument("hx explore --live --calibration touch",
                           "expected --glove-calibration (the held poses', from hx glove calibrate) and "
                           "--sheet (the calibration sheet on the table, whose dots are touched)");
    }
    return;
  }
  if (options.glove_calibration.empty() == !options.calibration) {
    throwInvalidArgument("hx explore --live",
                         "expected --glove-calibration (from hx glove calibrate) or --calibration (a hand "
                         "calibration by touch), one of them");
  }
}

int runExploreLive(const ExploreOptions& options) {
  std::optional<record::FrameStorage> frames;  // the session library's default when not given
  if (options.session_frames) frames = record::frameStorageFromName(*options.session_frames);
  if (frames == record::FrameStorage::kRendered) {
    throw std::invalid_argument(
        "--session-frames rendered is for simulated sessions: nothing can render a live frame again; use roi "
        "(the default) or full");
  }
  if (!options.urdf.empty()) {
    checkLiveRobotOptions(options);
  } else {
    checkLivePersonOptions(options);
  }
  const explore::LiveSetup setup = liveSetupOf(options);
  std::unique_ptr<record::SessionWriter> writer;
  if (!options.session.empty()) {
    record::SessionConfig config = session::liveSessionConfig(setup, frames);
    config.duration_s = options.seconds;
    writer = std::make_unique<record::SessionWriter>(
        options.session, config, [](long long number, const explore::ContactPoint&) {
          std::cout << "contact " << number << "\n" << std::flush;
        });
  }
  std::optional<explore::LiveExploration> exploration;
  try {
    exploration.emplace(setup, writer.get());
    // The touch routine's prompts in the terminal, as the operator follows them; on a terminal
    // each above the progress line, which goes on below it.
    exploration->onTouchRoutine([terminal = isatty(STDERR_FILENO) == 1](const std::string& line) {
      std::cerr << (terminal ? "\r" + line + "\033[K\n" : line + "\n") << std::flush;
    });
  } catch (...) {
    // Nothing was recorded: the file of a session that never started is not kept.
    writer.reset();
    std::error_code ignored;
    if (!options.session.empty()) std::filesystem::remove(options.session, ignored);
    throw;
  }
  // At a terminal, Enter skips a prompted touch the operator cannot make.
  std::function<void()> skip_on_enter;
  if (setup.touch_routine && isatty(STDIN_FILENO) == 1) {
    std::cerr << "the touch routine: press Enter to skip a touch you cannot make\n";
    skip_on_enter = [&exploration] {
      pollfd input{STDIN_FILENO, POLLIN, 0};
      if ((!exploration->touchRoutineRunning() && !exploration->closingRunning()) ||
          ::poll(&input, 1, 0) != 1)
        return;
      std::string line;
      std::getline(std::cin, line);
      exploration->skipTouch();
    };
  }
  const Explored explored = exploreToEnd(*exploration, options.out, options.seconds, skip_on_enter);
  if (writer) writer->finish();
  printExplored(explored, options.json);
  return 0;
}

// The scenario again with one source of error off at a time: the truth RMS of each run.
int runErrorBudget(const ExploreOptions& options) {
  if (options.live || !options.session.empty() || !options.out.empty()) {
    throw std::invalid_argument(
        "--error-budget runs the simulated scenario eight times and writes no files: leave out --live, "
        "--session and --out");
  }
  const sim::Scenario scenario =
      withCalibration(sim::readScenario(sim::scenarioPath(options.scenario)), options.calibration);
  const std::uint64_t seed = options.seed ? static_cast<std::uint64_t>(*options.seed) : scenario.seed;
  const Method method = methodFromName(options.method);
  const std::vector<sim::ErrorBudgetRun> runs =
      sim::errorBudget(scenario, method, seed, options.seconds,
                       [](const std::string& title) { std::cerr << "error budget: " << title << " ...\n"; });
  const double as_is_mm = mToMm(runs.front().truth_rms_m);
  nlohmann::ordered_json json;
  json["scenario"] = scenario.name;
  json["method"] = methodName(method);
  json["seed"] = seed;
  json["truth_rms_mm"] = roundTo(as_is_mm, 0.001);
  nlohmann::ordered_json without;
  std::cout << std::fixed << std::setprecision(2);
  if (!options.json) {
    std::cout << "error budget of '" << scenario.name << "' (" << methodName(method) << " method, seed "
              << seed << "): the truth RMS with one source of error off at a time\n"
              << "  as it is                          " << std::setw(7) << as_is_mm << " mm\n";
  }
  for (const sim::ErrorBudgetRun& run : runs) {
    if (run.off.empty()) continue;
    const double rms_mm = mToMm(run.truth_rms_m);
    const bool all = run.off.size() > 1;
    without[all ? "all" : sim::errorSourceName(run.off.front())] = roundTo(rms_mm, 0.001);
    if (!options.json) {
      const std::string title = all ? std::string("without any of them")
                                    : std::string("without ") + sim::errorSourceTitle(run.off.front());
      std::cout << "  " << std::left << std::setw(34) << title << std::right << std::setw(7) << rms_mm
                << " mm  (" << std::showpos << rms_mm - as_is_mm << std::noshowpos << ")\n";
    }
  }
  json["without"] = without;
  if (options.json) std::cout << json.dump(2) << "\n";
  return 0;
}

int runExplore(const ExploreOptions& options) {
  if (options.error_budget) return runErrorBudget(options);
  if (options.live) return runExploreLive(options);
  const std::filesystem::path scenario_file = sim::scenarioPath(options.scenario);
  const sim::Scenario scenario = withCalibration(sim::readScenario(scenario_file), options.calibration);
  std::unique_ptr<record::SessionWriter> writer;
  if (!options.session.empty()) {
    if (options.calibration) {
      throw std::invalid_argument(
          "--calibration with --session: a session records its scenario file as it is; give the calibration "
          "there instead (calibration: {method: poses}) and record from that file");
    }
    const std::uint64_t seed = options.seed ? static_cast<std::uint64_t>(*options.seed) : scenario.seed;
    const double duration_s =
        options.seconds > 0.0 ? std::min(options.seconds, scenario.duration_s) : scenario.duration_s;
    std::optional<record::FrameStorage> frames;  // the session library's default when not given
    if (options.session_frames) frames = record::frameStorageFromName(*options.session_frames);
    const record::SessionConfig config = session::scenarioSessionConfig(
        scenario_file, scenario, methodFromName(options.method), seed, duration_s, frames);
    // One line per contact, once it is on disk: scripts may rely on every number printed.
    writer = std::make_unique<record::SessionWriter>(
        options.session, config, [](long long number, const explore::ContactPoint&) {
          std::cout << "contact " << number << "\n" << std::flush;
        });
  }
  if (scenario.robot) {
    std::cerr << "the robot's encoders read its joints: nothing to calibrate\n";
  } else if (methodFromName(options.method) == Method::kBest &&
             scenario.calibration.method == sim::Scenario::Calibration::Method::kTouch) {
    std::cerr << "calibrating: the simulated operator holds the poses, then makes "
              << scenario.calibration.touches << " touches on the calibration sheet ...\n";
  } else {
    std::cerr << "calibrating the glove (the simulated operator holds the poses) ...\n";
  }
  sim::SimulatedExploration exploration(
      scenario, methodFromName(options.method),
      options.seed ? std::optional<std::uint64_t>(*options.seed) : std::nullopt, writer.get());
  const Explored explored = exploreToEnd(exploration, options.out, options.seconds);
  if (writer) writer->finish();
  printExplored(explored, options.json);
  return 0;
}

// The paper's table beside ours, as markdown.
struct SessionOptions {
  std::string file, out, method;
  std::string glove_calibration, stereo, hand_calibration;  // hx replay of a live session: new calibrations
  bool json = false;
};

int runSessionInfo(const SessionOptions& options) {
  const record::SessionInfo info = record::readSessionInfo(options.file);
  nlohmann::ordered_json json;
  json["file"] = options.file;
  json["contacts"] = info.contacts;
  json["complete"] = info.complete;
  json["duration_s"] = std::round(info.duration_s * 1000.0) / 1000.0;
  json["frames"] = info.frames;
  json["glove_samples"] = info.glove_samples;
  json["wrist_poses"] = info.wrist_poses;
  json["deleted_contacts"] = info.deleted;
  json["scenario"] = info.config.scenario_name;
  json["method"] = methodName(info.config.method);
  json["seed"] = info.config.seed;
  json["tool_version"] = info.config.tool_version;
  json["frames_stored_as"] = record::frameStorageName(info.config.frames);
  json["band_colours"] = {{"follows_light", info.config.learns_band_colours},
                          {"learned", info.colours_learned},
                          {"adapted", info.colours_adapted}};
  json["blob_centres"] = info.config.soft_blob_centres ? "soft" : "labelled";
  json["file_bytes"] = info.file_bytes;
  json["source"] = record::sessionSourceName(info.config.source);
  if (info.config.source == record::SessionSource::kLive) {
    const record::SessionConfig::Live& live = info.config.live;
    json["devices"] = {{"glove", live.glove}, {"cameras", live.cameras}};
    if (!live.urdf.empty()) json["devices"].update({{"urdf", live.urdf}, {"wrist", live.wrist}});
    json["world"] = live.T_world_left ? nlohmann::ordered_json{{"frame", "table"}, {"sheet", live.sheet}}
                                      : nlohmann::ordered_json{{"frame", "left_camera"}};
  }
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << options.file << ": "
              << (info.complete ? "complete"
                                : "incomplete (the recording did not end normally; what it holds is intact)")
              << "\n  " << info.config.scenario_name << ", " << methodName(info.config.method)
              << " method, seed " << info.config.seed << ", recorded by " << kProjectName << " "
              << info.config.tool_version << "\n  " << info.contacts << " contacts (" << info.deleted
              << " deleted), " << info.frames << " frames, " << info.glove_samples << " glove samples, "
              << (info.wrist_poses > 0 ? std::to_string(info.wrist_poses) + " wrist poses, " : "")
              << json["duration_s"] << " s, " << info.file_bytes / 1000000.0 << " MB\n";
    if (info.config.live.T_world_left)
      std::cout << "  its world: the table's, found on the calibration sheet " << info.config.live.sheet
                << "\n";
    if (info.colours_learned + info.colours_adapted > 0) {
      std::cout << "  the band's colours: learned " << info.colours_learned << " time(s), adapted "
                << info.colours_adapted << " times to the light\n";
    }
  }
  return 0;
}

int runReplay(const SessionOptions& options) {
  session::ReplayOptions replay_options;
  if (!options.method.empty()) replay_options.method = methodFromName(options.method);
  if (!options.glove_calibration.empty())
    replay_options.glove_calibration_yaml = readFile(options.glove_calibration);
  if (!options.stereo.empty()) replay_options.stereo_calibration_yaml = readFile(options.stereo);
  if (!options.hand_calibration.empty())
    replay_options.hand_calibration_yaml = readFile(options.hand_calibration);
  const session::Replay replay = session::openReplay(options.file, replay_options);
  if (!replay.playback->info().complete)
    std::cerr << "note: " << options.file << " is incomplete (a crash?); replaying what it holds\n";
  const Explored explored = exploreToEnd(*replay.exploration, options.out, 0.0);
  const std::vector<long long>& beyond = replay.exploration->frameCounters().beyond_kept;
  if (!beyond.empty()) {
    // A roi session keeps what its own tracker read; another method may look further.
    std::cerr << "note: " << beyond.size()
              << " frame(s) were kept as their band region only, and the tracker "
              << "read beyond it: they were tracked from the kept region (replay with the recorded method, "
              << methodName(replay.playback->info().config.method)
              << ", to read just what was kept). Frames:";
    for (const long long index : beyond) std::cerr << " " << index;
    std::cerr << "\n";
  }
  printExplored(explored, options.json);
  return 0;
}

int runPaper(const ExploreOptions& options) {
  struct Row {
    const char* scenario;
    const char* shape;
    const char* paper_points;
    const char* paper_sigma;
  };
  const Row rows[] = {{"circle", "circle", "245", "5.37"},
                      {"triangle", "isosceles triangle", "259", "6.02"},
                      {"grid", "3 x 3 grid", "1387", "5.86"},
                      {"box", "box edges", "1334", "-"}};
  std::string table =
      "| shape | paper: points | paper: sigma mm | ours (paper method): points | sigma mm | truth RMS mm | "
      "ours (best): points | "
      "sigma mm | truth RMS mm |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    const sim::Scenario scenario = sim::readScenario(sim::scenarioPath(row.scenario));
    const long long first_seed = options.seed.value_or(static_cast<long long>(scenario.seed));
    std::string line = std::string("| ") + row.shape + " | " + row.paper_points + " | " + row.paper_sigma;
    for (const char* method : {"paper", "best"}) {
      double points = 0.0, sigma_mm = 0.0, truth_rms_mm = 0.0;
      for (long long seed = first_seed; seed < first_seed + options.seeds; ++seed) {
        std::string out;
        if (!options.out.empty()) {
          std::string name = std::string(row.scenario) + "-" + method;
          if (options.seeds > 1) name += "-seed" + std::to_string(seed);
          out = (std::filesystem::path(options.out) / name).string();
        }
        sim::SimulatedExploration exploration(scenario, methodFromName(method), seed);
        const nlohmann::ordered_json report = exploreToEnd(exploration, out, options.seconds).report;
        points += report["points"].get<double>() / options.seeds;
        sigma_mm += report["plane"]["sigma_mm"].get<double>() / options.seeds;
        truth_rms_mm += report["truth"]["rms_mm"].get<double>() / options.seeds;
      }
      char cells[160];
      std::snprintf(cells, sizeof cells, " | %.0f | %.2f | %.2f", points, sigma_mm, truth_rms_mm);
      line += cells;
    }
    table += line + " |\n";
  }
  if (options.seeds > 1) {
    table += "\nOurs: the means over seeds " + std::to_string(options.seed.value_or(1)) + " to " +
             std::to_string(options.seed.value_or(1) + options.seeds - 1) + ".\n";
  }
  std::cout << table;
  if (!options.out.empty()) writeFileAtomically(std::filesystem::path(options.out) / "paper-table.md", table);
  return 0;
}

struct CloudOptions {
  std::string in, out;
  bool ascii = false;
  bool compressed = false;
  bool json = false;
};

int runConvert(const CloudOptions& options) {
  io::CloudReadReport read;
  const PointCloud cloud = io::readPointCloud(options.in, &read);
  io::writePointCloud(cloud, options.out, {.ascii = options.ascii, .compressed = options.compressed});
  std::cout << "converted " << cloud.size() << " points from " << options.in << " to " << options.out
            << (read.without_coordinates > 0 ? " (" + read.summary() + ")" : std::string()) << "\n";
  return 0;
}

int runAnalyze(const CloudOptions& options) {
  io::CloudReadReport read;
  const PointCloud cloud = io::readPointCloud(options.in, &read);
  const explore::PlaneFit plane = explore::fitPlane(cloud.positions);
  nlohmann::ordered_json json;
  json["file"] = options.in;
  json["points"] = cloud.size();
  json["points_in_file"] = read.points_in_file;
  json["points_without_coordinates"] = read.without_coordinates;
  // A fit that cannot be made reports no plane: its values are null, with the reason.
  const auto known = [&](auto value) { return plane.valid ? nlohmann::ordered_json(value) : nullptr; };
  json["plane"] = {
      {"valid", plane.valid},
      {"sigma_mm", known(std::round(plane.sigma_m * 1e6) / 1e3)},
      {"normal", known(std::vector<double>{plane.normal.x(), plane.normal.y(), plane.normal.z()})},
      {"centroid_mm", known(std::vector<double>{plane.centroid.x() * 1e3, plane.centroid.y() * 1e3,
                                                plane.centroid.z() * 1e3})},
      {"points_below", known(std::count_if(plane.signed_distances_m.begin(), plane.signed_distances_m.end(),
                                           [](double d) { return d < 0; }))}};
  if (!plane.valid) json["plane"]["reason"] = plane.reason;
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << options.in << ": " << cloud.size() << " points"
              << (read.without_coordinates > 0 ? " (" + read.summary() + ")" : std::string())
              << "; plane fit "
              << (plane.valid ? "sigma " + std::to_string(plane.sigma_m * 1e3) + " mm"
                              : "not possible (" + plane.reason + ")")
              << "\n";
  }
  return 0;
}

}  // namespace

std::vector<Command> addExploreCommands(CLI::App& app) {
  auto options = std::make_shared<ExploreOptions>();
  CLI::App* explore = app.add_subcommand(
      "explore", "Run an exploration session (a simulated scenario, or --live devices) and print its report");
  std::string shipped;  // from the folder, so that a new scenario is named here too
  for (const std::string& name : sim::shippedScenarios()) shipped += name + ", ";
  explore->add_option("--scenario", options->scenario, shipped + "or a scenario file")->capture_default_str();
  explore->add_option("--method", options->method, "paper (as the paper) or best")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "best"}));
  explore->add_option("--out", options->out,
                      "Folder for the point cloud (PLY, PCD, XYZ, CSV) and report.json");
  explore
      ->add_option("--seconds", options->seconds, "Stop after this long (default: the scenario's duration)")
      ->check(CLI::PositiveNumber);
  explore->add_flag("--json", options->json, "Print the report as JSON");
  explore
      ->add_option("--calibration", options->calibration,
                   "The best method's calibration instead of the scenario's: poses (the held poses alone, "
                   "quicker) or touch (the held poses, then touches on the calibration sheet); with --live, "
                   "a hand calibration file (hand-calibration.yaml from hx explore --out), or touch: the "
                   "terminal prompts the touch routine on the --sheet before the session, from "
                   "--glove-calibration")
      ->check(CLI::IsMember({"poses", "touch"}) | CLI::ExistingFile);
  explore
      ->add_option("--touches", options->touches,
                   "--live --calibration touch: how many touches the routine prompts (default 30)")
      ->check(CLI::Range(6, 500));
  explore
      ->add_option("--closing-touches", options->closing_touches,
                   "--live --calibration touch: how many touches close the session after exploring, the "
                   "calibration solved again from all the touches (default 12; 0: not closed)")
      ->check(CLI::Range(0, 500));
  explore
      ->add_option("--touch-timeout", options->touch_timeout_s,
                   "--live --calibration touch: seconds a prompt waits for its press before it is skipped "
                   "(default 20; at a terminal Enter skips at once)")
      ->check(CLI::PositiveNumber);
  explore->add_flag("--error-budget", options->error_budget,
                    "Run the scenario again with one source of error off at a time (glove noise, held poses, "
                    "bone lengths, band offset and slip, tracking, lag) and print each run's truth RMS");
  explore->add_option("--seed", options->seed, "Seed of the simulation (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  explore->add_option("--session", options->session,
                      "Record into this new session file (SQLite); prints 'contact N' once each is on disk");
  explore
      ->add_option("--session-frames", options->session_frames,
                   "full (or png): keep the frames' pixels, lossless; roi: keep the band's region of each "
                   "frame, lossless, and a whole frame each second and when the tracker searches (the "
                   "default for --live); rendered (the default for the simulator): keep a hash, a replay "
                   "renders them again")
      ->check(CLI::IsMember({"full", "png", "roi", "rendered"}));
  explore->add_flag("--live", options->live,
                    "Explore from devices (or recordings of them) instead of the simulator");
  explore->add_option(
      "--glove", options->glove,
      "--live: csv:FILE, cyberglove:DEVICE[@BAUD], cyberglove-poll:DEVICE, ascii:DEVICE or udp:PORT");
  explore
      ->add_option("--glove-profile", options->glove_profile,
                   "--live: paper-23, cyberglove-22, cyberglove-18 or a file")
      ->capture_default_str();
  explore
      ->add_option("--glove-calibration", options->glove_calibration,
                   "--live: from hx glove calibrate (YAML)")
      ->check(CLI::ExistingFile);
  explore->add_option(
      "--cameras", options->cameras,
      "--live: LEFT,RIGHT as device numbers (0,1), videos, image patterns (L_%04d.png,R_%04d.png), "
      "globs ('left*.jpg','right*.jpg') or image lists (.txt); images pair by number");
  explore->add_option("--frame-rate", options->frame_rate_hz, "--live: frames per second of image sequences")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  explore->add_option("--stereo", options->stereo, "--live: stereo calibration (OpenCV YAML)")
      ->check(CLI::ExistingFile);
  explore
      ->add_option("--colours", options->colours,
                   "--live: the band's colours in this room, from hx band learn-colours (YAML); recorded in "
                   "the session")
      ->check(CLI::ExistingFile);
  explore->add_option(
      "--sheet", options->sheet,
      "--live: the calibration sheet lying on the table in view (a4, or a spec file, as hx sheet "
      "template prints it): the world is its frame, z up, found before the session starts "
      "with the hand out of view (default: the left camera's frame)");
  explore
      ->add_option("--hand-length-mm", options->hand_length_mm,
                   "--live: the operator's hand length (default: the model's)")
      ->check(CLI::PositiveNumber);
  explore->add_option("--hand-breadth-mm", options->hand_breadth_mm, "--live: the operator's hand breadth")
      ->check(CLI::PositiveNumber);
  explore->add_option("--urdf", options->urdf, "--live: a robot hand (URDF); --glove is then its encoders")
      ->check(CLI::ExistingFile);
  explore->add_option(
      "--tips", options->tips,
      "--live --urdf: its fingertip links, thumb first (LINK,...; a finger it lacks left empty); "
      "default: its .tips.yaml");
  explore->add_option(
      "--wrist", options->wrist,
      "--live --urdf: the arm's wrist pose, csv:FILE (as hx retarget writes) or udp:[ADDRESS:]PORT, "
      "instead of the band on --cameras");
  explore
      ->add_option(
          "--contact-threshold", options->contact_threshold,
          "--live --urdf: the contacts are efforts, <finger>_effort, touching at or above this (their "
          "unit); switches <finger>_contact (0 or 1) otherwise")
      ->check(CLI::PositiveNumber);
  CLI::App* paper = app.add_subcommand(
      "paper", "Run the paper's four scenarios with both methods; print its table beside ours");
  paper->add_option("--out", options->out, "Folder for every run's outputs and paper-table.md");
  paper->add_option("--seconds", options->seconds, "Cut every scenario to this long (for a quick look)")
      ->check(CLI::PositiveNumber);
  paper->add_option("--seed", options->seed, "Seed of the simulation (default: the scenarios')")
      ->check(CLI::NonNegativeNumber);
  paper->add_option("--seeds", options->seeds, "Average over this many seeds, from --seed on (default 1)")
      ->check(CLI::Range(1, 100));

  auto cloud = std::make_shared<CloudOptions>();
  CLI::App* convert =
      app.add_subcommand("convert", "Convert a point cloud between PLY, PCD, XYZ and CSV (by extension)");
  convert->add_option("IN", cloud->in, "Input cloud")->required()->check(CLI::ExistingFile);
  convert->add_option("OUT", cloud->out, "Output cloud")->required();
  convert->add_flag("--ascii", cloud->ascii, "Write PLY or PCD as text instead of binary");
  convert
      ->add_flag("--compressed", cloud->compressed,
                 "Write PCD as binary_compressed (LZF), as PCL's own tools do; smaller, and PCL reads it")
      ->excludes("--ascii");
  CLI::App* analyze =
      app.add_subcommand("analyze", "The plane fit and sigma of any PLY, PCD, XYZ or CSV cloud");
  analyze->add_option("CLOUD", cloud->in, "Cloud file (millimetres)")->required()->check(CLI::ExistingFile);
  analyze->add_flag("--json", cloud->json, "Print JSON (points, plane.sigma_mm, ...)");
  auto session = std::make_shared<SessionOptions>();
  CLI::App* session_command = app.add_subcommand("session", "Inspect recorded session files");
  session_command->require_subcommand(1);
  CLI::App* info = session_command->add_subcommand(
      "info", "What a session file holds: contacts, frames, whether it is complete");
  info->add_option("FILE", session->file, "Session file")->required();
  info->add_flag("--json", session->json, "Print JSON (contacts, complete, duration_s, frames, ...)");
  CLI::App* replay = app.add_subcommand(
      "replay", "Run a recorded session through the pipeline again; same outputs as hx explore");
  replay->add_option("FILE", session->file, "Session file")->required();
  replay->add_option("--out", session->out, "Folder for the point cloud, plot and report");
  replay->add_option("--method", session->method, "paper or best (default: the method recorded)")
      ->check(CLI::IsMember({"paper", "best"}));
  replay->add_flag("--json", session->json, "Print the report as JSON");
  replay
      ->add_option("--glove-calibration", session->glove_calibration,
                   "A live session: replay with this glove calibration")
      ->check(CLI::ExistingFile);
  replay->add_option("--stereo", session->stereo, "A live session: replay with this stereo calibration")
      ->check(CLI::ExistingFile);
  replay
      ->add_option("--calibration", session->hand_calibration,
                   "A live session: replay with this hand calibration (by touch: hand-calibration.yaml from "
                   "hx explore --out), in place of the recorded glove or hand calibration")
      ->check(CLI::ExistingFile);
  return {{explore, [options] { return runExplore(*options); }},
          {info, [session] { return runSessionInfo(*session); }},
          {replay, [session] { return runReplay(*session); }},
          {paper, [options] { return runPaper(*options); }},
          {convert, [cloud] { return runConvert(*cloud); }},
          {analyze, [cloud] { return runAnalyze(*cloud); }}};
}

}  // namespace hx::cli
