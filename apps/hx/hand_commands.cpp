// SPDX-License-Identifier: MIT
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <memory>

#include "command_support.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/units.h"
#include "hand/kinematics.h"
#include "hand/urdf_hand.h"
#include "inventor/hand_graph.h"

namespace hx::cli {

namespace {

struct HandOptions {
  std::string model_file;
  bool json = false;
  double length_mm = 0.0;
  double breadth_mm = 0.0;
  std::string out;
};

nlohmann::ordered_json tipsJson(const hand::HandModel& model, const std::string& configuration) {
  const auto tips = hand::fingertipPoses(model, model.configuration(configuration));
  nlohmann::ordered_json json;
  for (hand::Finger finger : hand::kAllFingers) {
    const Vector3 p_mm = tips[static_cast<int>(finger)].translation() * 1e3;
    json[hand::fingerName(finger)] = {std::round(p_mm.x() * 100) / 100, std::round(p_mm.y() * 100) / 100,
                                      std::round(p_mm.z() * 100) / 100};
  }
  return json;
}

int runHandSummary(const HandOptions& options) {
  const std::filesystem::path file =
      options.model_file.empty() ? modelFile("hand/hand.iv") : std::filesystem::path(options.model_file);
  const inventor::LoadedHand loaded = loadHand(options.model_file);
  const hand::HandModel& model = loaded.model;
  if (options.json) {
    nlohmann::ordered_json json;
    json["model"] = file.string();
    json["dof"] = model.dof();
    json["frames"] = model.frames().size();
    json["joints"] = nlohmann::ordered_json::array();
    for (const hand::Joint& joint : model.joints()) json["joints"].push_back(joint.name);
    json["joint_limits_deg"] = nlohmann::ordered_json::object();
    for (const hand::Joint& joint : model.joints()) {
      json["joint_limits_deg"][joint.name] = {radToDeg(joint.lower_rad), radToDeg(joint.upper_rad)};
    }
    json["frame"] = "wrist; positions in mm";
    json["flat"] = tipsJson(model, "flat");
    json["fist"] = tipsJson(model, "fist");
    std::cout << json.dump(2) << "\n";
    return 0;
  }
  std::cout << "hand model " << file.string() << "\n"
            << "  " << model.dof() << " DoF, " << model.frames().size() << " frames\n"
            << "  fingertip sensors in the wrist frame (mm):\n";
  std::cout << std::fixed << std::setprecision(1);
  for (const char* configuration : {"flat", "fist"}) {
    const auto tips = hand::fingertipPoses(model, model.configuration(configuration));
    std::cout << "    " << configuration << ":\n";
    for (hand::Finger finger : hand::kAllFingers) {
      const Vector3 p_mm = tips[static_cast<int>(finger)].translation() * 1e3;
      std::cout << "      " << std::setw(7) << std::left << hand::fingerName(finger) << std::right
                << std::setw(8) << p_mm.x() << std::setw(8) << p_mm.y() << std::setw(8) << p_mm.z() << "\n";
    }
  }
  return 0;
}

int runHandScale(const HandOptions& options) {
  const hand::HumanHand human = hand::makeHumanHand({mmToM(options.length_mm), mmToM(options.breadth_mm)});
  inventor::writeHandModel(human, options.out);
  std::cout << "wrote " << options.out << " and " << hand::sidecarPathFor(options.out).string() << " ("
            << options.length_mm << " x " << options.breadth_mm << " mm hand)\n";
  return 0;
}

int runExportUrdf(const HandOptions& options) {
  const inventor::LoadedHand loaded = loadHand(options.model_file);
  writeFileAtomically(options.out, hand::handModelUrdf(loaded.model, "haptic_explorer_human_hand"));
  std::string tips;
  for (hand::Finger finger : hand::kAllFingers)
    tips += (tips.empty() ? "" : ",") + loaded.model.frames()[loaded.model.fingertipFrame(finger)].name;
  std::cout << "wrote " << options.out << ": " << loaded.model.frames().size() << " links, "
            << loaded.model.dof() << " revolute joints; fingertip links (thumb first) " << tips << "\n";
  return 0;
}

}  // namespace

std::vector<Command> addHandCommands(CLI::App& app) {
  auto options = std::make_shared<HandOptions>();
  CLI::App* hand = app.add_subcommand("hand", "The 26-DoF hand model: summary, fingertip positions, scaling");
  hand->add_option("--model", options->model_file,
                   "Inventor hand model (default: the shipped average adult hand)")
      ->check(CLI::ExistingFile);
  hand->add_flag("--json", options->json,
                 "Print the summary as JSON (dof, joints, flat and fist fingertips in mm)");
  hand->require_subcommand(0, 1);

  CLI::App* scale = hand->add_subcommand(
      "scale",
      "Write a hand model sized from hand length and breadth (Buchholz, Armstrong and Goldstein 1992)");
  scale
      ->add_option("--hand-length-mm,--length-mm", options->length_mm,
                   "Hand length: distal wrist crease to middle fingertip")
      ->required()
      ->check(CLI::Range(100.0, 300.0));
  scale
      ->add_option("--hand-breadth-mm,--breadth-mm", options->breadth_mm,
                   "Hand breadth across the metacarpal heads")
      ->required()
      ->check(CLI::Range(30.0, 195.0));
  scale
      ->add_option("--out", options->out,
                   "Output Inventor file; the joint sidecar <stem>.joints.yaml goes beside it")
      ->required();

  CLI::App* export_urdf = hand->add_subcommand(
      "export-urdf", "Write the hand model as URDF, for ROS, MoveIt and robot simulators");
  export_urdf->add_option("--out", options->out, "Output URDF file")->required();

  return {{scale, [options] { return runHandScale(*options); }},
          {export_urdf, [options] { return runExportUrdf(*options); }},
          {hand, [options] { return runHandSummary(*options); }}};
}

}  // namespace hx::cli
