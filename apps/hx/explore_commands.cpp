// SPDX-License-Identifier: MIT
#include <chrono>
#include <cmath>
#include <filesystem>
#include <optional>
#include <iostream>
#include <memory>

#include "commands.h"
#include "core/atomic_file.h"
#include "core/version.h"
#include "explore/analysis.h"
#include "explore/cloud_plot.h"
#include "explore/simulated_exploration.h"
#include "io/point_cloud_io.h"
#include "record/session_file.h"
#include "sim/scenario.h"

namespace hx::cli {

namespace {

struct ExploreOptions {
  std::string scenario = "circle";
  std::string method = "best";
  std::string out;
  double seconds = 0.0;
  bool json = false;
  std::optional<long long> seed;
  int seeds = 1;  // hx paper: average over this many seeds from --seed on
  std::string session;  // hx explore: record into this session file
  std::string session_frames = "png";
};

void printReport(const nlohmann::ordered_json& report) {
  std::cout << "exploration '" << report["scenario"].get<std::string>() << "' (" << report["method"].get<std::string>()
            << " method, seed " << report["seed"] << "), " << report["duration_s"] << " s simulated in "
            << report["timing"]["wall_s"] << " s\n"
            << "  points: " << report["points"] << "\n"
            << "  plane fit: sigma " << report["plane"]["sigma_mm"] << " mm, " << report["plane"]["points_below"]
            << " points below the plane\n"
            << "  error against the true geometry: RMS " << report["truth"]["rms_mm"] << " mm, median "
            << report["truth"]["median_mm"] << " mm, max " << report["truth"]["max_mm"] << " mm\n"
            << "  rejected contacts: " << report["rejected_contacts"] << " (lost band " << report["rejected"]["lost_band"]
            << ", stale pose " << report["rejected"]["stale_pose"] << ", invalid joint " << report["rejected"]["invalid_joint"]
            << ")\n"
            << "  tracking: " << report["tracking"]["frames"] << " frames, " << report["tracking"]["lost_frames"]
            << " lost, position RMS " << report["tracking"]["position_rms_mm"] << " mm, rotation RMS "
            << report["tracking"]["rotation_rms_deg"] << " deg\n"
            << "  camera frames: " << report["camera_frames"]["accepted"] << " accepted, "
            << report["camera_frames"]["dropped"] << " dropped, rejected: " << report["camera_frames"]["rejected"].dump() << "\n"
            << "  glove: " << report["glove"]["samples"] << " samples (" << report["glove"]["profile"].get<std::string>() << ", "
            << report["glove"]["calibration"].get<std::string>() << " calibration), joint RMS " << report["glove"]["joint_rms_deg"]
            << " deg, " << report["glove"]["flagged_samples"] << " flagged, " << report["glove"]["bounces_filtered"]
            << " switch bounces filtered\n";
  if (report.contains("sync")) {
    const auto& sync = report["sync"];
    std::cout << "  sync: frames arrive " << sync["frame_behind_glove"]["mean_ms"] << " ms behind the glove (max "
              << sync["frame_behind_glove"]["max_ms"] << "); glove sample to band pose " << sync["pose_offset"]["mean_ms"]
              << " ms (max " << sync["pose_offset"]["max_ms"] << "); samples wait " << sync["sample_wait"]["mean_ms"]
              << " ms for their frame (max " << sync["sample_wait"]["max_ms"] << ")\n";
  }
  if (report.contains("box")) {
    const auto& edges = report["box"]["edges_mm"];
    std::cout << "  fitted box: " << edges[0] << " x " << edges[1] << " x " << edges[2] << " mm\n";
  }
}

// One simulated exploration: progress on stderr, outputs in `out` when given.
// `stop_after_s` cuts the session short; the operator keeps the scenario's pace.
// With a recorder, everything is recorded as it happens; with a playback, the input comes
// from a recorded session instead of the simulator.
nlohmann::ordered_json exploreOnce(sim::Scenario scenario, const std::string& method, std::optional<long long> seed,
                                   const std::string& out, double stop_after_s,
                                   explore::ExplorationRecorder* recorder = nullptr,
                                   explore::ExplorationPlayback* playback = nullptr) {
  const auto start = std::chrono::steady_clock::now();
  std::cerr << (playback ? "calibrating the glove from the recorded poses ...\n"
                         : "calibrating the glove (the simulated operator holds the poses) ...\n");
  explore::SimulatedExploration exploration(std::move(scenario), explore::methodFromName(method),
                                            seed ? std::optional<std::uint64_t>(*seed) : std::nullopt, recorder, playback);
  int last_percent = -1;
  const double duration_s = stop_after_s > 0.0 ? std::min(stop_after_s, exploration.scenario().duration_s)
                                               : exploration.scenario().duration_s;
  while (exploration.elapsed_s() <= duration_s && exploration.step()) {
    const int percent = static_cast<int>(std::min(1.0, exploration.elapsed_s() / duration_s) * 100.0);
    if (percent != last_percent && percent % 5 == 0) {
      std::cerr << "\rexploring " << exploration.scenario().name << " (" << method << "): " << percent << " %, "
                << exploration.session().contacts().size() << " points" << std::flush;
      last_percent = percent;
    }
  }
  std::cerr << "\n";
  nlohmann::ordered_json report = exploration.report();
  report["timing"] = {{"wall_s", std::round(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() * 100) / 100}};
  if (!out.empty()) {
    const std::filesystem::path folder = out;
    std::filesystem::create_directories(folder);
    const PointCloud cloud = exploration.cloud();
    if (cloud.size() == 0) throw std::runtime_error("the session registered no contact point: nothing to export");
    for (const char* name : {"cloud.ply", "cloud.pcd", "cloud.xyz", "cloud.csv"}) io::writePointCloud(cloud, folder / name);
    explore::writeCloudPlot(cloud.positions, exploration.truthGeometry(), folder / "plot.png");
    writeFileAtomically(folder / "report.json", report.dump(2) + "\n");
    writeFileAtomically(folder / "tracking.csv", exploration.trackingCsv());
  }
  return report;
}

int runExplore(const ExploreOptions& options) {
  const std::filesystem::path scenario_file = sim::scenarioPath(options.scenario);
  const sim::Scenario scenario = sim::readScenario(scenario_file);
  std::unique_ptr<record::SessionWriter> writer;
  if (!options.session.empty()) {
    record::SessionConfig config;
    config.scenario_name = scenario.name;
    config.scenario_yaml = readFile(scenario_file);
    config.method = options.method;
    config.seed = options.seed ? static_cast<std::uint64_t>(*options.seed) : scenario.seed;
    config.duration_s = options.seconds > 0.0 ? std::min(options.seconds, scenario.duration_s) : scenario.duration_s;
    config.tool_version = kVersion;
    config.frames = options.session_frames;
    // One line per contact, once it is on disk: scripts may rely on every number printed.
    writer = std::make_unique<record::SessionWriter>(options.session, config, [](long long number, const explore::ContactPoint&) {
      std::cout << "contact " << number << "\n" << std::flush;
    });
  }
  const nlohmann::ordered_json report =
      exploreOnce(scenario, options.method, options.seed, options.out, options.seconds, writer.get());
  if (writer) writer->finish();
  if (options.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    printReport(report);
    if (!options.out.empty()) {
      std::cout << "  wrote cloud.ply, cloud.pcd, cloud.xyz, cloud.csv, plot.png, report.json and tracking.csv to " << options.out << "\n";
    }
  }
  return 0;
}

// The paper's table beside ours, as markdown.
struct SessionOptions {
  std::string file, out, method;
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
  json["deleted_contacts"] = info.deleted;
  json["scenario"] = info.config.scenario_name;
  json["method"] = info.config.method;
  json["seed"] = info.config.seed;
  json["tool_version"] = info.config.tool_version;
  json["frames_stored_as"] = info.config.frames;
  json["file_bytes"] = info.file_bytes;
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << options.file << ": " << (info.complete ? "complete" : "incomplete (the recording did not end normally; what it holds is intact)")
              << "\n  " << info.config.scenario_name << ", " << info.config.method << " method, seed " << info.config.seed << ", recorded by "
              << kProjectName << " " << info.config.tool_version << "\n  " << info.contacts << " contacts (" << info.deleted << " deleted), "
              << info.frames << " frames, " << info.glove_samples << " glove samples, " << json["duration_s"] << " s, "
              << info.file_bytes / 1000000.0 << " MB\n";
  }
  return 0;
}

int runReplay(const SessionOptions& options) {
  record::SessionPlayback playback(options.file);
  const record::SessionInfo& info = playback.info();
  const std::string method = options.method.empty() ? info.config.method : options.method;
  const sim::Scenario scenario = sim::parseScenario(info.config.scenario_yaml, options.file + " (its scenario)");
  if (!info.complete) std::cerr << "note: " << options.file << " is incomplete (a crash?); replaying what it holds\n";
  const nlohmann::ordered_json report = exploreOnce(scenario, method, static_cast<long long>(info.config.seed), options.out,
                                                    0.0, nullptr, &playback);
  if (options.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    printReport(report);
    if (!options.out.empty()) std::cout << "  wrote the same outputs as hx explore to " << options.out << "\n";
  }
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
      "| shape | paper: points | paper: sigma mm | ours (paper method): points | sigma mm | truth RMS mm | ours (best): points | "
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
        const nlohmann::ordered_json report = exploreOnce(scenario, method, seed, out, options.seconds);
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
  bool json = false;
};

int runConvert(const CloudOptions& options) {
  const PointCloud cloud = io::readPointCloud(options.in);
  io::writePointCloud(cloud, options.out, {.ascii = options.ascii});
  std::cout << "converted " << cloud.size() << " points from " << options.in << " to " << options.out << "\n";
  return 0;
}

int runAnalyze(const CloudOptions& options) {
  const PointCloud cloud = io::readPointCloud(options.in);
  const explore::PlaneFit plane = explore::fitPlane(cloud.positions);
  nlohmann::ordered_json json;
  json["file"] = options.in;
  json["points"] = cloud.size();
  json["plane"] = {{"valid", plane.valid},
                   {"sigma_mm", std::round(plane.sigma_m * 1e6) / 1e3},
                   {"normal", {plane.normal.x(), plane.normal.y(), plane.normal.z()}},
                   {"centroid_mm", {plane.centroid.x() * 1e3, plane.centroid.y() * 1e3, plane.centroid.z() * 1e3}},
                   {"points_below", std::count_if(plane.signed_distances_m.begin(), plane.signed_distances_m.end(),
                                                  [](double d) { return d < 0; })}};
  if (options.json) {
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << options.in << ": " << cloud.size() << " points; plane fit "
              << (plane.valid ? "sigma " + std::to_string(plane.sigma_m * 1e3) + " mm" : std::string("not possible (too few points)"))
              << "\n";
  }
  return 0;
}

}  // namespace

std::vector<Command> addExploreCommands(CLI::App& app) {
  auto options = std::make_shared<ExploreOptions>();
  CLI::App* explore = app.add_subcommand("explore", "Run an exploration session (simulated scenario) and print its report");
  explore->add_option("--scenario", options->scenario, "circle, triangle, grid, box, or a scenario file")->capture_default_str();
  explore->add_option("--method", options->method, "paper (as the paper) or best")
      ->capture_default_str()
      ->check(CLI::IsMember({"paper", "best"}));
  explore->add_option("--out", options->out, "Folder for the point cloud (PLY, PCD, XYZ, CSV) and report.json");
  explore->add_option("--seconds", options->seconds, "Stop after this long (default: the scenario's duration)")
      ->check(CLI::PositiveNumber);
  explore->add_flag("--json", options->json, "Print the report as JSON");
  explore->add_option("--seed", options->seed, "Seed of the simulation (default: the scenario's)")->check(CLI::NonNegativeNumber);
  explore->add_option("--session", options->session, "Record into this new session file (SQLite); prints 'contact N' once each is on disk");
  explore->add_option("--session-frames", options->session_frames,
                      "png: keep the frames' pixels (lossless); rendered: keep a hash, a replay renders them again")
      ->capture_default_str()
      ->check(CLI::IsMember({"png", "rendered"}));
  CLI::App* paper = app.add_subcommand("paper", "Run the paper's four scenarios with both methods; print its table beside ours");
  paper->add_option("--out", options->out, "Folder for every run's outputs and paper-table.md");
  paper->add_option("--seconds", options->seconds, "Cut every scenario to this long (for a quick look)")->check(CLI::PositiveNumber);
  paper->add_option("--seed", options->seed, "Seed of the simulation (default: the scenarios')")->check(CLI::NonNegativeNumber);
  paper->add_option("--seeds", options->seeds, "Average over this many seeds, from --seed on (default 1)")->check(CLI::Range(1, 100));

  auto cloud = std::make_shared<CloudOptions>();
  CLI::App* convert = app.add_subcommand("convert", "Convert a point cloud between PLY, PCD, XYZ and CSV (by extension)");
  convert->add_option("IN", cloud->in, "Input cloud")->required()->check(CLI::ExistingFile);
  convert->add_option("OUT", cloud->out, "Output cloud")->required();
  convert->add_flag("--ascii", cloud->ascii, "Write PLY or PCD as text instead of binary");
  CLI::App* analyze = app.add_subcommand("analyze", "The plane fit and sigma of any PLY, PCD, XYZ or CSV cloud");
  analyze->add_option("CLOUD", cloud->in, "Cloud file (millimetres)")->required()->check(CLI::ExistingFile);
  analyze->add_flag("--json", cloud->json, "Print JSON (points, plane.sigma_mm, ...)");
  auto session = std::make_shared<SessionOptions>();
  CLI::App* session_command = app.add_subcommand("session", "Inspect recorded session files");
  session_command->require_subcommand(1);
  CLI::App* info = session_command->add_subcommand("info", "What a session file holds: contacts, frames, whether it is complete");
  info->add_option("FILE", session->file, "Session file")->required();
  info->add_flag("--json", session->json, "Print JSON (contacts, complete, duration_s, frames, ...)");
  CLI::App* replay = app.add_subcommand("replay", "Run a recorded session through the pipeline again; same outputs as hx explore");
  replay->add_option("FILE", session->file, "Session file")->required();
  replay->add_option("--out", session->out, "Folder for the point cloud, plot and report");
  replay->add_option("--method", session->method, "paper or best (default: the method recorded)")->check(CLI::IsMember({"paper", "best"}));
  replay->add_flag("--json", session->json, "Print the report as JSON");
  return {{explore, [options] { return runExplore(*options); }},
          {info, [session] { return runSessionInfo(*session); }},
          {replay, [session] { return runReplay(*session); }},
          {paper, [options] { return runPaper(*options); }},
          {convert, [cloud] { return runConvert(*cloud); }},
          {analyze, [cloud] { return runAnalyze(*cloud); }}};
}

}  // namespace hx::cli
