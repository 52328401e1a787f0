// SPDX-License-Identifier: MIT
#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <memory>

#include "command_support.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/units.h"
#include "hand/kinematics.h"
#include "hand/urdf_hand.h"
#include "inventor/hand_graph.h"
#include "inventor/urdf_graph.h"

namespace hx::cli {

namespace {

struct HandOptions {
  std::string model_file;
  std::string urdf_file;
  std::string tips;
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

nlohmann::ordered_json mmJson(const Vector3& p_m) {
  const Vector3 p_mm = p_m * 1e3;
  return {std::round(p_mm.x() * 1000) / 1000, std::round(p_mm.y() * 1000) / 1000,
          std::round(p_mm.z() * 1000) / 1000};
}

int runUrdfSummary(const HandOptions& options) {
  const hand::UrdfHand urdf =
      hand::loadUrdfHand(options.urdf_file, hand::fingertipLinksOf(options.urdf_file, options.tips));
  const hand::HandModel& model = urdf.model;
  const inventor::UrdfHandGraph drawn = inventor::makeUrdfHandGraph(urdf);
  std::vector<std::string> independent, followers;
  for (const hand::Joint& joint : model.joints()) {
    if (joint.mimic) {
      followers.push_back(joint.name + " = " + exactText(joint.mimic->multiplier) + " " +
                          model.joints()[joint.mimic->joint].name + " + " +
                          exactText(joint.mimic->offset_rad) + " rad");
    } else {
      independent.push_back(joint.name);
    }
  }
  // Every independent joint at zero; the mimic joints follow their rules (not the limits).
  const auto tips = hand::fingertipPoses(model, hand::JointVector::Zero(model.dof()));
  const std::string root = model.frames().front().name;
  if (options.json) {
    nlohmann::ordered_json json;
    json["urdf"] = options.urdf_file;
    json["dof"] = independent.size();
    json["joints"] = independent;
    json["zero"] = nlohmann::ordered_json::object();
    for (hand::Finger finger : model.fingers())
      json["zero"][hand::fingerName(finger)] = mmJson(tips[static_cast<int>(finger)].translation());
    json["missing_fingers"] = nlohmann::ordered_json::array();
    for (hand::Finger finger : hand::kAllFingers)
      if (!model.hasFinger(finger)) json["missing_fingers"].push_back(hand::fingerName(finger));
    json["frame"] = "root link '" + root + "'; positions in mm";
    json["links"] = model.frames().size();
    json["mimic_joints"] = followers;
    json["joint_limits_deg"] = nlohmann::ordered_json::object();
    for (const hand::Joint& joint : model.joints()) {
      json["joint_limits_deg"][joint.name] = {radToDeg(joint.lower_rad), radToDeg(joint.upper_rad)};
    }
    json["fingertip_links"] = nlohmann::ordered_json::object();
    for (hand::Finger finger : model.fingers())
      json["fingertip_links"][hand::fingerName(finger)] = model.frames()[model.fingertipFrame(finger)].name;
    json["visuals"] = urdf.visuals.size();
    json["warnings"] = drawn.warnings;
    std::cout << json.dump(2) << "\n";
    return 0;
  }
  for (const std::string& warning : drawn.warnings) std::cerr << "warning: " << warning << "\n";
  std::cout << "URDF hand " << options.urdf_file << "\n"
            << "  " << independent.size() << " independent joints, " << followers.size() << " mimic joints, "
            << model.frames().size() << " links, " << urdf.visuals.size() << " visuals\n";
  for (const std::string& follower : followers) std::cout << "    " << follower << "\n";
  std::cout << "  fingertips in the root link '" << root << "' with every joint at zero (mm):\n"
            << std::fixed << std::setprecision(1);
  for (hand::Finger finger : model.fingers()) {
    const Vector3 p_mm = tips[static_cast<int>(finger)].translation() * 1e3;
    std::cout << "    " << std::setw(7) << std::left << hand::fingerName(finger) << std::right << std::setw(8)
              << p_mm.x() << std::setw(8) << p_mm.y() << std::setw(8) << p_mm.z() << "  ("
              << model.frames()[model.fingertipFrame(finger)].name << ")\n";
  }
  if (const std::string missing = hand::missingFingersText(model); !missing.empty())
    std::cout << "  without a fingertip for: " << missing << "\n";
  return 0;
}

int runHandSummary(const HandOptions& options) {
  if (!options.urdf_file.empty()) return runUrdfSummary(options);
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
  const std::filesystem::path sidecar = hand::tipsSidecarPathFor(options.out);
  writeFileAtomically(sidecar, hand::urdfTipsText(loaded.model));
  std::string tips;
  for (hand::Finger finger : hand::kAllFingers)
    tips += (tips.empty() ? "" : ",") + loaded.model.frames()[loaded.model.fingertipFrame(finger)].name;
  std::cout << "wrote " << options.out << ": " << loaded.model.frames().size() << " links, "
            << loaded.model.dof() << " revolute joints; fingertip links (thumb first) " << tips
            << ", also in " << sidecar.string() << "\n";
  return 0;
}

}  // namespace

std::vector<Command> addHandCommands(CLI::App& app) {
  auto options = std::make_shared<HandOptions>();
  CLI::App* hand = app.add_subcommand("hand", "The 26-DoF hand model: summary, fingertip positions, scaling");
  hand->add_option("--model", options->model_file,
                   "Inventor hand model (default: the shipped average adult hand)")
      ->check(CLI::ExistingFile);
  hand->add_option(
          "--urdf", options->urdf_file,
          "A URDF hand (a robot's) in place of the Inventor model: its joints, mimic joints and fingertips")
      ->check(CLI::ExistingFile)
      ->excludes("--model");
  hand->add_option("--tips", options->tips,
                   "The URDF hand's fingertip links, thumb first: LINK,LINK,LINK,LINK,LINK, a finger it "
                   "lacks left empty (default: from <stem>.tips.yaml beside the URDF)")
      ->needs("--urdf");
  hand->add_flag(
      "--json", options->json,
      "Print the summary as JSON (dof, joints, flat and fist fingertips in mm; for --urdf: dof, joints "
      "and zero, the fingertips with every independent joint at zero)");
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
      "export-urdf",
      "Write the hand model as URDF, for ROS, MoveIt and robot simulators, and its fingertip links as "
      "<stem>.tips.yaml");
  export_urdf->add_option("--out", options->out, "Output URDF file")->required();

  return {{scale, [options] { return runHandScale(*options); }},
          {export_urdf, [options] { return runExportUrdf(*options); }},
          {hand, [options] { return runHandSummary(*options); }}};
}

}  // namespace hx::cli
