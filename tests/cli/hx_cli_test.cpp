// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "io/point_cloud_io.h"
#include "support/hx_command.h"
#include "support/temporary_directory.h"

namespace hx {
namespace {

using testing::CommandResult;
using testing::runHx;

TEST(HxCli, HelpListsTheSubcommands) {
  const CommandResult run = runHx("--help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* subcommand : {"hand", "glove", "track", "stereo", "band", "explore", "convert", "analyze"})
    EXPECT_NE(run.output.find(subcommand), std::string::npos) << subcommand;
  EXPECT_EQ(runHx("--version").output.rfind("hx ", 0), 0u);
}

TEST(HxCli, HandJsonReportsTwentySixDofAndTheFingertipsOfFlatAndFist) {
  const CommandResult run = runHx("hand --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = nlohmann::json::parse(run.output);
  EXPECT_EQ(json["dof"], 26);
  EXPECT_EQ(json["joints"].size(), 26u);
  for (const char* configuration : {"flat", "fist"}) {
    for (const char* finger : {"thumb", "index", "middle", "ring", "little"}) {
      ASSERT_TRUE(json[configuration].contains(finger)) << configuration << " " << finger;
      EXPECT_EQ(json[configuration][finger].size(), 3u);
    }
  }
  const auto& index = json["flat"]["index"];
  const double reach = std::hypot(index[0].get<double>(), index[1].get<double>(), index[2].get<double>());
  EXPECT_GT(reach, 150.0) << "the flat index tip lies about a hand length (190 mm) from the wrist";
  EXPECT_LT(reach, 195.0);
}

TEST(HxCli, HandScaleWritesAModelThatHandReads) {
  const testing::TemporaryDirectory folder;
  const std::string file = (folder / "small.iv").string();
  ASSERT_EQ(runHx("hand scale --length-mm 160 --breadth-mm 70 --out " + file).exit_code, 0);
  const CommandResult run = runHx("hand --json --model " + file);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = nlohmann::json::parse(run.output);
  EXPECT_LT(json["flat"]["middle"][0].get<double>(), 160.0);
  EXPECT_GT(json["flat"]["middle"][0].get<double>(), 140.0);

  // The glove calibrates for that hand through the same door the sessions use.
  const CommandResult calibrated =
      runHx("glove calibrate --simulate --model " + file + " --out " + (folder / "glove.yaml").string());
  EXPECT_EQ(calibrated.exit_code, 0) << calibrated.output;
}

// The same kind of file has the same flag in every command; the old names still work.
TEST(HxCli, OneNameForOneKindOfFile) {
  const testing::TemporaryDirectory folder;
  const std::string dir = folder.path().string();
  EXPECT_EQ(runHx("hand scale --hand-length-mm 180 --hand-breadth-mm 80 --out " + dir + "/a.iv").exit_code,
            0);
  const std::string band = std::string(HX_SOURCE_DIR) + "/models/wristband/band.yaml";
  EXPECT_EQ(runHx("band template --band " + band + " --out " + dir + "/a.svg").exit_code, 0);
  EXPECT_EQ(runHx("band template --spec " + band + " --out " + dir + "/b.svg").exit_code, 0);
  EXPECT_EQ(runHx("glove record --source sim:flat --seconds 0.2 --glove-profile cyberglove-22 --out " + dir +
                  "/a.csv")
                .exit_code,
            0);
  EXPECT_EQ(
      runHx("glove record --source sim:flat --seconds 0.2 --profile cyberglove-22 --out " + dir + "/b.csv")
          .exit_code,
      0);
}

TEST(HxCli, RecordAndCalibrateFromSimulatedPoses) {
  const testing::TemporaryDirectory folder;
  std::string poses;
  for (const char* pose :
       {"flat", "fist", "spread", "fingers_radial", "thumb_in", "wrist_flexed", "wrist_ulnar"}) {
    const std::string file = (folder / (std::string(pose) + ".csv")).string();
    const CommandResult record =
        runHx(std::string("glove record --source sim:") + pose + " --seconds 0.5 --out " + file);
    ASSERT_EQ(record.exit_code, 0) << record.output;
    EXPECT_NE(record.output.find("wrote 51 samples"), std::string::npos) << record.output;
    poses += std::string(" --pose ") + pose + "=" + file;
  }
  const std::string out = (folder / "calibration.yaml").string();
  const CommandResult run = runHx("glove calibrate --method paper" + poses + " --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("index_pip"), std::string::npos);
  EXPECT_NE(readFile(out).find("method: paper"), std::string::npos);
}

// Reads the rows of a pose CSV (frame,status,tx_mm,ty_mm,tz_mm,qw,qx,qy,qz).
std::vector<std::vector<std::string>> readRows(const std::string& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,status,tx_mm,ty_mm,tz_mm,qw,qx,qy,qz");
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream fields(line);
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

TEST(HxCli, TrackFollowsARenderedSequenceAndWritesThePoseContract) {
  const testing::TemporaryDirectory folder;
  const std::string dir = folder.path().string();
  ASSERT_EQ(runHx("stereo render --frames 30 --seed 2 --out " + dir).exit_code, 0);
  const CommandResult run = runHx("track --stereo " + dir + "/stereo.yaml --left " + dir +
                                  "/L_%04d.png --right " + dir + "/R_%04d.png --out " + dir + "/poses.csv");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto poses = readRows(dir + "/poses.csv");
  const auto truth = readRows(dir + "/truth.csv");
  ASSERT_EQ(poses.size(), 30u);
  double worst_mm = 0.0;
  bool found = false;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    ASSERT_EQ(poses[i].size(), 9u) << i;
    if (poses[i][1] == "lost") {
      EXPECT_EQ(poses[i][2], "") << "a lost frame has no pose";
      EXPECT_FALSE(found && truth[i][1] == "visible") << "frame " << i << " lost while the band was visible";
      continue;
    }
    EXPECT_EQ(poses[i][1], found ? "tracking" : "initialized") << i;
    found = true;
    const double dx = std::stod(poses[i][2]) - std::stod(truth[i][2]);
    const double dy = std::stod(poses[i][3]) - std::stod(truth[i][3]);
    const double dz = std::stod(poses[i][4]) - std::stod(truth[i][4]);
    worst_mm = std::max(worst_mm, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  EXPECT_TRUE(found);
  EXPECT_LT(worst_mm, 5.0);
}

TEST(HxCli, ExploreWritesTheCloudThePlotAndTheReportKeys) {
  const testing::TemporaryDirectory folder;
  const std::string dir = folder.path().string();
  const CommandResult run = runHx("explore --scenario circle --seconds 3 --seed 4 --out " + dir);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* file : {"cloud.ply", "report.json", "plot.png"}) {
    EXPECT_TRUE(std::filesystem::exists(folder / file)) << file;
  }
  const nlohmann::json report = nlohmann::json::parse(readFile(folder / "report.json"));
  for (const char* key : {"scenario", "method", "seed", "duration_s", "points", "rejected_contacts"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_EQ(report["seed"], 4);
  EXPECT_TRUE(report["plane"].contains("sigma_mm"));
  for (const char* key : {"rms_mm", "median_mm", "max_mm"}) EXPECT_TRUE(report["truth"].contains(key)) << key;
  // The person in force, and what was drawn for them.
  for (const char* key :
       {"segment_sd_pct", "band_offset_sd_mm", "band_offset_sd_deg", "band_slip_mm_per_min"})
    EXPECT_TRUE(report["person"][key].is_number()) << key;
  EXPECT_EQ(report["person"]["segment_sd_pct"], 6.0);
  for (const char* key : {"bone_scale_rms_pct", "band_offset_mm", "band_offset_deg"})
    EXPECT_GT(report["truth"]["person"][key].get<double>(), 0.0) << key;
  for (const char* key : {"frames", "lost_frames", "position_rms_mm", "rotation_rms_deg"}) {
    EXPECT_TRUE(report["tracking"].contains(key)) << key;
  }
  EXPECT_TRUE(report["glove"].contains("joint_rms_deg"));
  EXPECT_TRUE(report["timing"].contains("wall_s"));
  // The tracker frame by frame against the truth: each tracked pose's error, and how far it
  // lies by the tracker's own covariance (6 on average if that is exact).
  std::istringstream tracking(readFile(folder / "tracking.csv"));
  std::string line;
  std::getline(tracking, line);
  EXPECT_EQ(line,
            "time_s,status,quality,band_visible,position_error_mm,rotation_error_deg,pose_mahalanobis_sq");
  double sum_d2 = 0.0;
  int tracked = 0;
  while (std::getline(tracking, line)) {
    if (line.find(",lost,") != std::string::npos) continue;
    const std::string d2 = line.substr(line.rfind(',') + 1);
    ASSERT_FALSE(d2.empty()) << line;
    sum_d2 += std::stod(d2);
    ++tracked;
  }
  ASSERT_GT(tracked, 20);
  EXPECT_GT(sum_d2 / tracked, 1.0);
  EXPECT_LT(sum_d2 / tracked, 20.0);
  const nlohmann::json& poses = report["truth"]["pose_covariance"];
  EXPECT_EQ(poses["poses"], tracked);
  EXPECT_NEAR(poses["mean_mahalanobis_sq"].get<double>(), sum_d2 / tracked, 0.01);
  // Each contact's covariance, whole and per finger (a calibration by touch makes them complete).
  const nlohmann::json& contacts = report["truth"]["contact_covariance"];
  EXPECT_EQ(contacts["contacts"], report["points"]);
  EXPECT_GT(contacts["inside_95_pct"].get<double>(), 50.0);
  EXPECT_EQ(contacts["by_finger"]["index"]["contacts"], report["points"]);
  // A printout's shape is its plane; no true surface to measure it against.
  EXPECT_EQ(report["shape"]["kind"], "plane");
  EXPECT_TRUE(report["shape"]["chamfer_mm"].is_null());
  EXPECT_EQ(nlohmann::json::parse(readFile(folder / "shape.json")), report["shape"]);

  // The cloud converts and analyses the same way.
  const CommandResult analyzed = runHx("analyze --json " + dir + "/cloud.ply");
  ASSERT_EQ(analyzed.exit_code, 0) << analyzed.output;
  const nlohmann::json analysis = nlohmann::json::parse(analyzed.output);
  EXPECT_EQ(analysis["points"], report["points"]);
  EXPECT_NEAR(analysis["plane"]["sigma_mm"].get<double>(), report["plane"]["sigma_mm"].get<double>(), 0.002);
  ASSERT_EQ(runHx("convert " + dir + "/cloud.ply " + dir + "/cloud.pcd").exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(runHx("analyze --json " + dir + "/cloud.pcd").output)["points"],
            report["points"]);
}

// The calibration sheet is written as a 1:1 SVG; a spec that is not there is named.
TEST(HxCli, SheetTemplateWritesThePrintableSheet) {
  const testing::TemporaryDirectory folder;
  const std::string out = (folder / "sheet.svg").string();
  const CommandResult run = runHx("sheet template --out " + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string svg = readFile(out);
  EXPECT_NE(svg.find("width=\"210.000mm\""), std::string::npos);
  EXPECT_NE(svg.find("id=\"marker-3\""), std::string::npos);
  const CommandResult missing =
      runHx("sheet template --sheet " + (folder / "none.yaml").string() + " --out " + out);
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("none.yaml"), std::string::npos) << missing.output;
}

// The error budget prints the session as it is and each source switched off, and refuses
// the options that would write files.
TEST(HxCli, ExploreErrorBudgetPrintsARowPerSourceOfError) {
  const CommandResult run = runHx("explore --scenario circle --seconds 3 --error-budget --calibration poses");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* row :
       {"as it is", "without glove noise", "without held-pose error", "without bone lengths",
        "without band offset and slip", "without tracking", "without lag", "without any of them"}) {
    EXPECT_NE(run.output.find(std::string("  ") + row), std::string::npos) << row << " in:\n" << run.output;
  }
  const testing::TemporaryDirectory folder;
  const CommandResult refused =
      runHx("explore --scenario circle --error-budget --out " + folder.path().string());
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("leave out --live, --session and --out"), std::string::npos)
      << refused.output;
}

// The box scenario says its points are fitted as an upright box (`analysis: {shape: box}`);
// the shape is written as every fitted shape is.
TEST(HxCli, ExploreOnA3DObjectFitsItsShapeAndMeasuresItAgainstTheTruth) {
  const testing::TemporaryDirectory folder;
  const CommandResult run = runHx("explore --scenario box --seconds 20 --out " + folder.path().string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("fitted shape: box"), std::string::npos) << run.output;
  const nlohmann::json report = nlohmann::json::parse(readFile(folder / "report.json"));
  const nlohmann::json& shape = report["shape"];
  EXPECT_EQ(shape["kind"], "box");
  ASSERT_GE(shape["primitives"].size(), 1u);
  for (const char* key : {"size_mm", "epsilon", "t_mm", "q_wxyz"})
    EXPECT_TRUE(shape["primitives"][0].contains(key)) << key;
  EXPECT_GT(shape["chamfer_mm"].get<double>(), 0.0);
  for (const char* key : {"f_score_5mm", "coverage"}) {
    EXPECT_GE(shape[key].get<double>(), 0.0) << key;
    EXPECT_LE(shape[key].get<double>(), 1.0) << key;
  }
  // Twenty seconds trace only the top rim: most of the box is not reached.
  EXPECT_LT(shape["coverage"].get<double>(), 0.5);
  // The touched surface against the truth: a rim is not the box, and the counts say it never
  // came within 5 mm.
  EXPECT_GE(report["touches"].get<int>(), 1);
  EXPECT_TRUE(report["touches_to_chamfer_5mm"].is_null()) << report["touches_to_chamfer_5mm"];
  EXPECT_TRUE(report["touches_to_f90_5mm"].is_null()) << report["touches_to_f90_5mm"];
  EXPECT_GT(report["chamfer_mm"].get<double>(), 5.0);
  EXPECT_GT(report["f_score_5mm"].get<double>(), 0.0);
  EXPECT_LT(report["f_score_5mm"].get<double>(), 0.9);
  EXPECT_EQ(nlohmann::json::parse(readFile(folder / "shape.json")), shape);
  EXPECT_NE(readFile(folder / "shape.iv").find("#Inventor V2.1 ascii"), std::string::npos);
}

// A depth camera's cloud with pixels without depth, and points that span no plane: the
// analysis counts what it left out and reports no plane rather than one of NaN or zeros.
TEST(HxCli, AnalyzeLeavesOutPointsWithoutCoordinatesAndSaysWhenThereIsNoPlane) {
  const testing::TemporaryDirectory folder;
  const std::string header =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 2\n"
      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA ascii\n";
  writeFileAtomically(folder / "depth.pcd",
                      header + "0 0 1\nnan nan nan\n10 0 1\n0 10 1\nnan nan nan\n10 10 1\n");
  const CommandResult depth = runHx("analyze --json " + (folder / "depth.pcd").string());
  ASSERT_EQ(depth.exit_code, 0) << depth.output;
  const nlohmann::json analysis = nlohmann::json::parse(depth.output);
  EXPECT_EQ(analysis["points"], 4);
  EXPECT_EQ(analysis["points_in_file"], 6);
  EXPECT_EQ(analysis["points_without_coordinates"], 2);
  EXPECT_TRUE(analysis["plane"]["valid"].get<bool>());
  EXPECT_EQ(analysis["plane"]["sigma_mm"].get<double>(), 0.0);
  EXPECT_NE(runHx("analyze " + (folder / "depth.pcd").string())
                .output.find("4 of 6 points kept: 2 had no coordinates"),
            std::string::npos);

  writeFileAtomically(folder / "line.pcd", header + "0 0 1\nnan nan nan\n1 0 1\n2 0 1\nnan nan nan\n3 0 1\n");
  const nlohmann::json line =
      nlohmann::json::parse(runHx("analyze --json " + (folder / "line.pcd").string()).output);
  EXPECT_FALSE(line["plane"]["valid"].get<bool>());
  EXPECT_TRUE(line["plane"]["sigma_mm"].is_null()) << "no sigma of a plane that is not there";
  EXPECT_TRUE(line["plane"]["normal"].is_null());
  EXPECT_EQ(line["plane"]["reason"], "the points lie on a line");
  EXPECT_NE(runHx("analyze " + (folder / "line.pcd").string())
                .output.find("plane fit not possible (the points lie on a line)"),
            std::string::npos);
}

TEST(HxCli, BadInputSaysWhatIsWrong) {
  const testing::TemporaryDirectory folder;
  writeFileAtomically(folder / "bad.csv", "time_s,nonsense\n0,1\n");
  const CommandResult run = runHx("glove calibrate --pose flat=" + (folder / "bad.csv").string() + " --out " +
                                  (folder / "c.yaml").string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("hx: error: "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("bad.csv:1: the column 'nonsense'"), std::string::npos) << run.output;
  EXPECT_NE(runHx("hand scale --length-mm 20 --breadth-mm 70 --out x.iv").exit_code, 0);
}

// Devices given as files: a rendered stereo sequence and a glove recording. Explored live,
// recorded, and replayed from the session file alone.
TEST(HxCli, ExploreLiveRecordsAndReplays) {
  const testing::TemporaryDirectory folder;
  const std::string dir = folder.path().string();
  ASSERT_EQ(runHx("stereo render --frames 40 --seed 3 --out " + dir).exit_code, 0);
  ASSERT_EQ(runHx("glove record --source sim:flat --seconds 1.5 --out " + dir + "/glove.csv").exit_code, 0);
  ASSERT_EQ(runHx("glove calibrate --simulate --out " + dir + "/glove.yaml").exit_code, 0);
  const std::string devices = "explore --live --glove csv:" + dir + "/glove.csv --glove-calibration " + dir +
                              "/glove.yaml --cameras " + dir + "/L_%04d.png," + dir +
                              "/R_%04d.png --stereo " + dir + "/stereo.yaml";
  const CommandResult live = runHx(devices + " --session " + dir + "/live.hxs --json");
  ASSERT_EQ(live.exit_code, 0) << live.output;
  const nlohmann::json report = nlohmann::json::parse(live.output.substr(live.output.find('{')));
  EXPECT_EQ(report["camera_frames"]["accepted"], 40);
  EXPECT_GT(report["glove"]["samples"].get<int>(), 100);
  EXPECT_EQ(report["glove"]["stream"]["malformed"], 0);
  EXPECT_FALSE(report.contains("truth")) << "no truth outside simulation";
  EXPECT_EQ(report["world"]["frame"], "left_camera") << "no sheet, no table";

  const nlohmann::json info = nlohmann::json::parse(runHx("session info --json " + dir + "/live.hxs").output);
  EXPECT_EQ(info["complete"], true);
  EXPECT_EQ(info["frames"], 40);
  EXPECT_EQ(info["source"], "live");
  EXPECT_EQ(info["world"]["frame"], "left_camera");
  // A sheet asked for and not in the images: refused before the session starts, saying why.
  const CommandResult no_sheet = runHx(devices + " --sheet a4 --session " + dir + "/sheet.hxs");
  EXPECT_EQ(no_sheet.exit_code, 1);
  EXPECT_NE(no_sheet.output.find("did not see the calibration sheet 'a4' in 40 frames"), std::string::npos)
      << no_sheet.output;
  EXPECT_FALSE(std::filesystem::exists(folder / "sheet.hxs")) << "no file is left behind";
  std::filesystem::remove(folder / "glove.csv");  // the replay needs the session file only
  const CommandResult replay = runHx("replay " + dir + "/live.hxs --json");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const nlohmann::json replayed = nlohmann::json::parse(replay.output.substr(replay.output.find('{')));
  EXPECT_EQ(replayed["points"], report["points"]);
  EXPECT_EQ(replayed["glove"]["samples"], report["glove"]["samples"]);
  // With another glove calibration the same recorded data give that calibration's result.
  ASSERT_EQ(runHx("glove calibrate --simulate --method paper --out " + dir + "/paper.yaml").exit_code, 0);
  const CommandResult recalibrated =
      runHx("replay " + dir + "/live.hxs --json --glove-calibration " + dir + "/paper.yaml");
  ASSERT_EQ(recalibrated.exit_code, 0) << recalibrated.output;
  EXPECT_EQ(nlohmann::json::parse(
                recalibrated.output.substr(recalibrated.output.find('{')))["glove"]["calibration"],
            "paper");

  // A hand calibration by touch, as a simulated session writes it, in place of the glove's: in
  // a live session and in the replay of one.
  ASSERT_EQ(runHx("explore --scenario circle --seconds 1 --out " + dir + "/sim").exit_code, 0);
  const std::string hand = dir + "/sim/hand-calibration.yaml";
  const std::string devices_by_touch = "explore --live --glove csv:" + dir + "/glove.csv --calibration " +
                                       hand + " --cameras " + dir + "/L_%04d.png," + dir +
                                       "/R_%04d.png --stereo " + dir + "/stereo.yaml";
  ASSERT_EQ(runHx("glove record --source sim:flat --seconds 1.5 --out " + dir + "/glove.csv").exit_code, 0);
  const CommandResult by_touch = runHx(devices_by_touch + " --json");
  ASSERT_EQ(by_touch.exit_code, 0) << by_touch.output;
  EXPECT_EQ(nlohmann::json::parse(by_touch.output.substr(by_touch.output.find('{')))["calibration"]["method"],
            "touch");
  const CommandResult replayed_by_touch = runHx("replay " + dir + "/live.hxs --json --calibration " + hand);
  ASSERT_EQ(replayed_by_touch.exit_code, 0) << replayed_by_touch.output;
  const nlohmann::json touch_report =
      nlohmann::json::parse(replayed_by_touch.output.substr(replayed_by_touch.output.find('{')));
  EXPECT_EQ(touch_report["calibration"]["method"], "touch");
  EXPECT_EQ(touch_report["points"], report["points"]) << "the same contacts, computed on another calibration";
  EXPECT_NE(
      runHx(devices_by_touch + " --glove-calibration " + dir + "/glove.yaml").output.find("one of them"),
      std::string::npos);
  // The touch routine in the terminal touches the sheet's dots: it needs the sheet.
  EXPECT_NE(
      runHx(devices + " --calibration touch").output.find("and --sheet (the calibration sheet on the table"),
      std::string::npos);
  EXPECT_NE(runHx(devices + " --calibration poses").output.find("give it as --glove-calibration"),
            std::string::npos);
  EXPECT_NE(
      runHx("explore --scenario circle --seconds 1 --calibration " + hand).output.find("calibrates itself"),
      std::string::npos);

  // A glove port that is not there: a clear error naming it, exit 1.
  const CommandResult missing = runHx(
      "explore --live --glove cyberglove:/dev/no-such-glove --glove-calibration " + dir +
      "/glove.yaml --cameras " + dir + "/L_%04d.png," + dir + "/R_%04d.png --stereo " + dir + "/stereo.yaml");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("/dev/no-such-glove"), std::string::npos) << missing.output;
  EXPECT_NE(runHx("explore --live --cameras 0,1").output.find("expected --glove"), std::string::npos);
}

TEST(HxCli, HandExportUrdfWritesWhatUrdfdomAccepts) {
  const testing::TemporaryDirectory folder;
  const std::string file = (folder / "hand.urdf").string();
  const CommandResult run = runHx("hand export-urdf --out " + file);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(
      run.output.find("34 links, 26 revolute joints; fingertip links (thumb first) thumb_tip,index_tip"),
      std::string::npos)
      << run.output;
  EXPECT_EQ(std::system(("check_urdf " + file + " > /dev/null 2>&1").c_str()), 0);

  // Its fingertips went into the sidecar beside it, so hx hand --urdf reads it as it is, and
  // gives the wrist-frame fingertips of the Inventor model's flat hand (zero is flat there).
  const CommandResult read = runHx("hand --urdf " + file + " --json");
  ASSERT_EQ(read.exit_code, 0) << read.output;
  const nlohmann::json urdf = nlohmann::json::parse(read.output);
  const nlohmann::json inventor = nlohmann::json::parse(runHx("hand --json").output);
  EXPECT_EQ(urdf["dof"], 26);
  EXPECT_EQ(urdf["joints"].size(), 26u);
  for (const char* finger : {"thumb", "index", "middle", "ring", "little"}) {
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_NEAR(urdf["zero"][finger][axis].get<double>(), inventor["flat"][finger][axis].get<double>(),
                  0.006)
          << finger;
    }
  }
}

// The contract of hx hand --urdf: the independent joints, and each fingertip with every one of
// them at zero, in mm in the root link. The shipped robot's index tip sits on its knuckle
// (33, 0, 95) plus the phalanges (45 + 25 mm) and the pad (6 mm palmwards, 20 mm along).
TEST(HxCli, HandUrdfJsonGivesTheIndependentJointsAndTheFingertipsAtZero) {
  const std::string robot = std::string(HX_SOURCE_DIR) + "/models/hands/five-finger-robot.urdf";
  const CommandResult run = runHx("hand --urdf " + robot + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = nlohmann::json::parse(run.output);
  EXPECT_EQ(json["dof"], 18);
  ASSERT_EQ(json["joints"].size(), 18u);
  for (const auto& joint : json["joints"]) EXPECT_NE(joint.get<std::string>(), "ff_j1") << "a mimic joint";
  const std::vector<double> index = json["zero"]["index"];
  EXPECT_EQ(index, (std::vector<double>{33.0, -6.0, 185.0}));
  EXPECT_EQ(json["mimic_joints"].size(), 4u);
  EXPECT_TRUE(json["warnings"].empty()) << json["warnings"];

  // The tips named on the command line, here the distal links instead.
  const CommandResult named =
      runHx("hand --urdf " + robot + " --json --tips th_distal,ff_distal,mf_distal,rf_distal,lf_distal");
  ASSERT_EQ(named.exit_code, 0) << named.output;
  EXPECT_EQ(nlohmann::json::parse(named.output)["zero"]["index"], (std::vector<double>{33.0, 0.0, 165.0}));
  const CommandResult four_names = runHx("hand --urdf " + robot + " --tips th_tip,ff_tip,mf_tip,rf_tip");
  EXPECT_EQ(four_names.exit_code, 1);
  EXPECT_NE(four_names.output.find("expected five fingertip link names"), std::string::npos)
      << four_names.output;
  // A hand without a little finger: its field left empty. It says which finger it lacks.
  const CommandResult four = runHx("hand --urdf " + robot + " --json --tips th_tip,ff_tip,mf_tip,rf_tip,");
  ASSERT_EQ(four.exit_code, 0) << four.output;
  const nlohmann::json four_json = nlohmann::json::parse(four.output);
  EXPECT_EQ(four_json["zero"].size(), 4u);
  EXPECT_FALSE(four_json["zero"].contains("little"));
  EXPECT_EQ(four_json["missing_fingers"], nlohmann::json::array({"little"}));
  const CommandResult four_text = runHx("hand --urdf " + robot + " --tips th_tip,ff_tip,mf_tip,rf_tip,");
  EXPECT_NE(four_text.output.find("without a fingertip for: little"), std::string::npos) << four_text.output;
  const CommandResult wrong = runHx("hand --urdf " + robot + " --tips th_tip,ff_tip,mf_tip,rf_tip,nail");
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("has no link 'nail' for the little fingertip"), std::string::npos)
      << wrong.output;
}

// Images named as cameras and other tools name them: numbered from 1 without padding, one
// left image missing, given as globs and a list file, paired by number in track, explore --live
// and the replay of that live session.
TEST(HxCli, ImagesNumberedFromOneWithAGapTrackExploreLiveAndReplay) {
  const testing::TemporaryDirectory folder;
  const std::string dir = folder.path().string();
  ASSERT_EQ(runHx("stereo render --frames 40 --seed 3 --out " + dir).exit_code, 0);
  std::filesystem::create_directories(folder / "cam");
  std::string left_list = "# left camera, 10 lost\n";
  for (int i = 0; i < 40; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", i);
    const std::string number = std::to_string(i + 1);
    if (i + 1 != 10) {
      std::filesystem::rename(folder / ("L_" + std::string(name)),
                              folder / "cam" / ("left_" + number + ".png"));
      left_list += "cam/left_" + number + ".png\n";
    }
    std::filesystem::rename(folder / ("R_" + std::string(name)),
                            folder / "cam" / ("right_" + number + ".png"));
  }
  writeFileAtomically(folder / "left.txt", left_list);
  const std::string globs = "--left '" + dir + "/cam/left_*.png' --right '" + dir + "/cam/right_*.png'";
  const CommandResult track =
      runHx("track --stereo " + dir + "/stereo.yaml " + globs + " --out " + dir + "/poses.csv");
  ASSERT_EQ(track.exit_code, 0) << track.output;
  EXPECT_NE(track.output.find("39 pairs numbered 1 to 40; right 10 has no left image"), std::string::npos)
      << track.output;
  const auto poses = readRows(dir + "/poses.csv");
  const auto truth = readRows(dir + "/truth.csv");
  ASSERT_EQ(poses.size(), 39u);
  EXPECT_EQ(poses.front()[0], "1");
  EXPECT_EQ(poses[9][0], "11") << "the frame column is the images' number";
  int compared = 0;
  for (const auto& pose : poses) {
    if (pose[1] == "lost") continue;
    const auto& true_pose = truth[static_cast<std::size_t>(std::stoi(pose[0]) - 1)];
    const double dx = std::stod(pose[2]) - std::stod(true_pose[2]);
    const double dy = std::stod(pose[3]) - std::stod(true_pose[3]);
    const double dz = std::stod(pose[4]) - std::stod(true_pose[4]);
    EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 5.0)
        << "image " << pose[0] << " paired with its own truth";
    ++compared;
  }
  EXPECT_GT(compared, 30);

  ASSERT_EQ(runHx("glove record --source sim:flat --seconds 1.5 --out " + dir + "/glove.csv").exit_code, 0);
  ASSERT_EQ(runHx("glove calibrate --simulate --out " + dir + "/glove.yaml").exit_code, 0);
  const CommandResult live =
      runHx("explore --live --glove csv:" + dir + "/glove.csv --glove-calibration " + dir +
            "/glove.yaml --cameras " + dir + "/left.txt,'" + dir + "/cam/right_*.png' --stereo " + dir +
            "/stereo.yaml --session " + dir + "/live.hxs --json");
  ASSERT_EQ(live.exit_code, 0) << live.output;
  const nlohmann::json report = nlohmann::json::parse(live.output.substr(live.output.find('{')));
  EXPECT_EQ(report["camera_frames"]["accepted"], 39);
  const CommandResult replay = runHx("replay " + dir + "/live.hxs --json");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const nlohmann::json replayed = nlohmann::json::parse(replay.output.substr(replay.output.find('{')));
  EXPECT_EQ(replayed["camera_frames"], report["camera_frames"]);
  EXPECT_EQ(replayed["points"], report["points"]);

  // Sides that share no number, and a glob that matches nothing, are named.
  const CommandResult unpaired =
      runHx("track --stereo " + dir + "/stereo.yaml --left '" + dir + "/cam/left_*.png' --right '" + dir +
            "/truth*.png' --out " + dir + "/none.csv");
  EXPECT_EQ(unpaired.exit_code, 1);
  EXPECT_NE(unpaired.output.find("no image matches the glob"), std::string::npos) << unpaired.output;
}

}  // namespace
}  // namespace hx

namespace hx {
namespace {

// A recorded human exploration of the circle retargeted onto the shipped robot hand: the
// joints file reads back as the robot's encoder recording, a row per frame beside the wrist
// poses and the errors, and the tracing fingertip lands on the person's.
TEST(HxCli, RetargetMapsARecordedExplorationOntoTheRobotHand) {
  const testing::TemporaryDirectory folder;
  const std::string session = (folder / "circle.hxs").string();
  const CommandResult explored = runHx("explore --scenario circle --seconds 8 --session " + session);
  ASSERT_EQ(explored.exit_code, 0) << explored.output;
  const std::string robot = std::string(HX_SOURCE_DIR) + "/models/hands/five-finger-robot.urdf";
  const std::string out = (folder / "out" / "robot.csv").string();
  const CommandResult run = runHx("retarget " + session + " --urdf " + robot + " --out " + out + " --json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = nlohmann::json::parse(run.output);
  const long long frames = json["frames"];
  EXPECT_GT(frames, 80);  // the paper's cameras: 12.5 Hz
  for (const char* finger : {"thumb", "index", "middle", "ring", "little"})
    EXPECT_TRUE(json["error_mm"].contains(finger)) << finger;
  EXPECT_GT(json["touching"]["frames"].get<long long>(), 20);
  EXPECT_LT(json["touching"]["rms_mm"].get<double>(), 5.0);
  EXPECT_LE(json["reachable"]["rms_mm"].get<double>(), json["all"]["rms_mm"].get<double>());

  // One header and a row per frame in each file; the joints as hx reads an encoder recording.
  const auto rows = [](const std::string& file) {
    std::istringstream in(readFile(file));
    long long count = 0;
    for (std::string line; std::getline(in, line);) count += (!line.empty() && line[0] != '#') ? 1 : 0;
    return count - 1;
  };
  EXPECT_EQ(rows(out), frames);
  EXPECT_EQ(rows(json["outputs"]["wrist"]), frames);
  EXPECT_EQ(rows(json["outputs"]["errors"]), frames);
  EXPECT_EQ(readFile(json["outputs"]["wrist"]).substr(0, 34), "time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n");

  // Onto the same hand told it has no ring or little finger: their columns and errors are not
  // there, and the person's contacts with them are counted, not lost without a word.
  const std::string three_out = (folder / "out" / "three.csv").string();
  const CommandResult three = runHx("retarget " + session + " --urdf " + robot +
                                    " --tips th_tip,ff_tip,mf_tip,, --out " + three_out + " --json");
  ASSERT_EQ(three.exit_code, 0) << three.output;
  const nlohmann::json three_json = nlohmann::json::parse(three.output);
  EXPECT_EQ(three_json["missing_fingers"], nlohmann::json::array({"ring", "little"}));
  EXPECT_FALSE(three_json["error_mm"].contains("ring"));
  EXPECT_EQ(three_json["unmapped_contacts"], 0) << "the circle is touched with the index";
  EXPECT_LT(three_json["touching"]["rms_mm"].get<double>(), 5.0);
  EXPECT_EQ(readFile(three_json["outputs"]["errors"]).substr(0, 35), "time_s,thumb_mm,index_mm,middle_mm\n");

  const CommandResult missing =
      runHx("retarget " + session + " --urdf " + robot + " --tips a,b,c,d,e --out " + out);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("has no link 'a'"), std::string::npos) << missing.output;
}

// The robot plays a retargeted exploration through the same pipeline, its encoders and the arm's
// wrist poses as live streams (recordings of them): it touches where the person touched.
TEST(HxCli, ARobotPlayingARetargetedExplorationTouchesWhereThePersonDid) {
  const testing::TemporaryDirectory folder;
  const std::string session = (folder / "circle.hxs").string();
  const CommandResult explored = runHx("explore --scenario circle --seconds 6 --session " + session +
                                       " --out " + (folder / "person").string());
  ASSERT_EQ(explored.exit_code, 0) << explored.output;
  const std::string robot = std::string(HX_SOURCE_DIR) + "/models/hands/five-finger-robot.urdf";
  const std::string joints = (folder / "robot.csv").string();
  ASSERT_EQ(runHx("retarget " + session + " --urdf " + robot + " --out " + joints + " --json").exit_code, 0);
  const std::string wrist = (folder / "robot.wrist.csv").string();
  const std::string live = "explore --live --urdf " + robot + " --glove csv:" + joints;
  // Played from a copy of the hand, recorded into a session.
  const std::filesystem::path hand = folder / "hand.urdf";
  std::filesystem::copy_file(robot, hand);
  std::filesystem::copy_file(std::filesystem::path(robot).replace_extension(".tips.yaml"),
                             folder / "hand.tips.yaml");
  const std::string session_file = (folder / "robot.hxs").string();
  const CommandResult played =
      runHx("explore --live --urdf " + hand.string() + " --glove csv:" + joints + " --wrist csv:" + wrist +
            " --session " + session_file + " --out " + (folder / "robot").string());
  ASSERT_EQ(played.exit_code, 0) << played.output;
  const nlohmann::json report = nlohmann::json::parse(readFile(folder / "robot" / "report.json"));
  EXPECT_EQ(report["calibration"]["method"], "none");
  EXPECT_EQ(report["robot"]["wrist"], "given");
  EXPECT_GT(report["robot"]["wrist_stream"]["poses"].get<long long>(), 60);
  EXPECT_EQ(report["robot"]["wrist_stream"]["malformed"], 0);

  // The session holds the arm's poses in place of frames, and the hand's URDF: its replay needs
  // neither the streams nor the hand's file, and touches where the robot did.
  const nlohmann::json info = nlohmann::json::parse(runHx("session info --json " + session_file).output);
  EXPECT_EQ(info["wrist_poses"], report["robot"]["wrist_stream"]["poses"]);
  EXPECT_EQ(info["frames"], 0);
  EXPECT_EQ(info["devices"]["urdf"], hand.string());
  std::filesystem::remove(hand);
  const CommandResult replay = runHx("replay " + session_file + " --json");
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  const nlohmann::json replayed = nlohmann::json::parse(replay.output.substr(replay.output.find('{')));
  EXPECT_EQ(replayed["points"], report["points"]);
  EXPECT_EQ(replayed["calibration"]["method"], "none");

  const PointCloud person = io::readPointCloud(folder / "person" / "cloud.ply");
  const PointCloud touched = io::readPointCloud(folder / "robot" / "cloud.ply");
  ASSERT_GT(touched.size(), 60u);
  for (const Vector3& p : touched.positions) {
    double nearest_mm = 1e9;
    for (const Vector3& q : person.positions)
      nearest_mm = std::min(nearest_mm, 1e3 * (p - q).norm());  // metres read
    ASSERT_LT(nearest_mm, 0.05) << "a robot contact where the person did not touch";
  }

  // The same contacts read as efforts against a threshold: 1 touches at 0.5, not at 2.
  std::string efforts = readFile(joints);
  for (std::size_t at = 0; (at = efforts.find("_contact", at)) != std::string::npos;)
    efforts.replace(at, 8, "_effort");
  writeFileAtomically(folder / "efforts.csv", efforts);
  std::string command = "explore --live --urdf " + robot;
  command += " --glove csv:" + (folder / "efforts.csv").string() + " --wrist csv:" + wrist;
  const std::string out = (folder / "efforts").string();
  ASSERT_EQ(runHx(command + " --contact-threshold 0.5 --out " + out).exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(readFile(out + "/report.json"))["points"].get<std::size_t>(),
            touched.size());
  const CommandResult untouched = runHx(command + " --contact-threshold 2 --out " + out + "-2");
  EXPECT_EQ(untouched.exit_code, 1);
  EXPECT_NE(untouched.output.find("registered no contact point"), std::string::npos) << untouched.output;

  // A bad wrist pose names its file and line; a wrist stream needs a robot.
  writeFileAtomically(folder / "bad.wrist.csv",
                      "time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz\n0,1,2,3,1,0,0,0\n0.1,1,2,3,1,1,0,0\n");
  const CommandResult bad = runHx(live + " --wrist csv:" + (folder / "bad.wrist.csv").string());
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.output.find("bad.wrist.csv:3: qw,qx,qy,qz: expected a unit quaternion"), std::string::npos)
      << bad.output;
  const CommandResult person_wrist = runHx("explore --live --glove csv:" + joints + " --wrist csv:" + wrist);
  EXPECT_EQ(person_wrist.exit_code, 1);
  EXPECT_NE(person_wrist.output.find("give its hand as --urdf"), std::string::npos) << person_wrist.output;
}

TEST(HxCli, TheBandsColoursAreLearnedFromAPairAndTrackWithTheirFile) {
  const testing::TemporaryDirectory folder;
  const std::string dir = folder.path().string();
  ASSERT_EQ(runHx("stereo render --out " + dir + " --frames 10").exit_code, 0);
  const CommandResult learned =
      runHx("band learn-colours --stereo " + dir + "/stereo.yaml --left " + dir + "/L_0000.png --right " +
            dir + "/R_0000.png --out " + dir + "/colours.yaml");
  ASSERT_EQ(learned.exit_code, 0) << learned.output;
  EXPECT_NE(learned.output.find("learned from pair 0"), std::string::npos) << learned.output;
  const CommandResult tracked =
      runHx("track --stereo " + dir + "/stereo.yaml --left " + dir + "/L_%04d.png --right " + dir +
            "/R_%04d.png --colours " + dir + "/colours.yaml --out " + dir + "/p.csv");
  ASSERT_EQ(tracked.exit_code, 0) << tracked.output;
  EXPECT_NE(tracked.output.find(" 0 lost"), std::string::npos) << tracked.output;

  // Files that are not images: nothing is written, and the message names them.
  const CommandResult swapped = runHx("band learn-colours --stereo " + dir + "/stereo.yaml --left " + dir +
                                      "/p.csv --right " + dir + "/p.csv --out " + dir + "/none.yaml");
  EXPECT_NE(swapped.exit_code, 0);
  EXPECT_NE(swapped.output.find("expected an image that OpenCV can read"), std::string::npos)
      << swapped.output;
  EXPECT_FALSE(std::filesystem::exists(folder.path() / "none.yaml"));
}

}  // namespace
}  // namespace hx
