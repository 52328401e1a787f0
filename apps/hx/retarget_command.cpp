// SPDX-License-Identifier: MIT
// hx retarget: a recorded human exploration mapped onto a robot hand, frame by frame.
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "command_support.h"
#include "commands.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/number_text.h"
#include "core/units.h"
#include "explore/wrist_pose_source.h"
#include "glove/csv_glove.h"
#include "glove/encoders.h"
#include "hand/retarget.h"
#include "hand/urdf_hand.h"
#include "record/session_file.h"
#include "session/sessions.h"

namespace hx::cli {

namespace {

struct RetargetOptions {
  std::string session;
  std::string urdf_file;
  std::string tips;
  std::string out;
  std::string lead = "touching";
  bool json = false;
};

// A fingertip's errors, accumulated.
struct ErrorStats {
  double sum_m2 = 0.0;
  double max_m = 0.0;
  long long count = 0;
  void add(double error_m) {
    sum_m2 += error_m * error_m;
    max_m = std::max(max_m, error_m);
    ++count;
  }
  nlohmann::ordered_json json() const {
    if (count == 0) return {{"rms_mm", nullptr}, {"max_mm", nullptr}, {"frames", 0}};
    return {{"rms_mm", std::round(mToMm(std::sqrt(sum_m2 / static_cast<double>(count))) * 1000) / 1000},
            {"max_mm", std::round(mToMm(max_m) * 1000) / 1000},
            {"frames", count}};
  }
};

// `out` with its extension replaced by `suffix` ("robot.csv" -> "robot.wrist.csv").
std::filesystem::path besideOut(const std::filesystem::path& out, const std::string& suffix) {
  std::filesystem::path file = out;
  file.replace_extension();
  return file.string() + suffix;
}

int runRetarget(const RetargetOptions& options) {
  const hand::UrdfHand robot =
      hand::loadUrdfHand(options.urdf_file, hand::fingertipLinksOf(options.urdf_file, options.tips));
  const session::Replay replay = session::openReplay(options.session);
  if (!replay.playback->info().complete)
    std::cerr << "note: " << options.session << " is incomplete (a crash?); retargeting what it holds\n";
  explore::Exploration& exploration = *replay.exploration;
  if (exploration.robotHand() != nullptr)
    std::cerr << "note: " << options.session << " is a robot's session; its hand is mapped like a person's\n";
  hand::Retargeter retargeter(exploration.session().model(), robot.model);
  // The finger the wrist follows: the one that touched last (before the first contact, the one
  // that makes it), a named one, or none.
  std::optional<hand::Finger> lead;
  const bool lead_touching = options.lead == "touching";
  if (lead_touching) {
    const std::vector<explore::ContactPoint> contacts = record::readContacts(options.session);
    if (!contacts.empty()) lead = contacts.front().finger;
  } else if (options.lead != "none") {
    lead = hand::fingerFromName(options.lead);
    if (!robot.model.hasFinger(*lead))
      throwInvalidArgument("--lead", "the robot has no " + options.lead + " finger to lead with");
  }

  // The joints as the robot's encoders would record them: a recording hx reads back.
  const std::filesystem::path joints_file = options.out;
  const std::filesystem::path wrist_file = besideOut(joints_file, ".wrist.csv");
  const std::filesystem::path errors_file = besideOut(joints_file, ".errors.csv");
  const glove::GloveProfile profile =
      glove::encoderProfile(robot.model, std::filesystem::path(options.urdf_file).stem().string());
  if (joints_file.has_parent_path()) std::filesystem::create_directories(joints_file.parent_path());
  glove::CsvGloveWriter joints(joints_file, profile);
  std::string wrist = std::string(explore::kWristPoseHeader) + "\n";
  std::string errors = "time_s";
  const std::vector<hand::Finger>& fingers = robot.model.fingers();
  for (hand::Finger finger : fingers) errors += std::string(",") + hand::fingerName(finger) + "_mm";
  errors += "\n";

  std::array<ErrorStats, hand::kFingerCount> per_finger;
  ErrorStats touching;   // the finger that touched, at the frames where it did
  ErrorStats reachable;  // every fingertip the robot could reach: not held off by a limit
  ErrorStats all;
  long long within_5mm = 0, frames = 0;
  long long unmapped_contacts = 0;  // by fingers the robot does not have
  std::size_t contacts_seen = 0;
  const double duration_s = replay.playback->info().duration_s;
  int last_percent = -1;
  ProgressLine progress;
  while (exploration.step()) {
    const explore::ExplorationSession& session = exploration.session();
    // The fingers that touched since the last frame.
    std::array<bool, hand::kFingerCount> touched{};
    for (; contacts_seen < session.contacts().size(); ++contacts_seen) {
      const hand::Finger finger = session.contacts()[contacts_seen].finger;
      touched[static_cast<int>(finger)] = true;
      if (!robot.model.hasFinger(finger)) ++unmapped_contacts;
      if (lead_touching && robot.model.hasFinger(finger)) lead = finger;
    }
    const std::optional<Transform3>& T_world_wrist = session.lastWristPose();
    const hand::JointVector& theta = session.lastJointAngles();
    if (!T_world_wrist || theta.size() != session.model().dof() || !theta.allFinite()) continue;

    const hand::RetargetedPose pose = retargeter.map(*T_world_wrist, theta, lead);
    const double t_s = exploration.elapsed_s();
    glove::GloveSample sample;
    sample.time = Timestamp::fromSeconds(t_s);
    sample.raw = glove::encoderReadings(profile, robot.model, pose.theta, 1e-6);
    for (hand::Finger finger : fingers)
      sample.contact[static_cast<int>(finger)] = touched[static_cast<int>(finger)];
    joints.write(sample);
    wrist += explore::wristPoseRow(t_s, pose.T_world_wrist) + "\n";
    errors += fixedText(t_s, 6);
    bool all_within = true;
    for (hand::Finger finger : fingers) {
      const int f = static_cast<int>(finger);
      errors += "," + fixedText(mToMm(pose.error_m[f]), 3);
      per_finger[f].add(pose.error_m[f]);
      all.add(pose.error_m[f]);
      if (!pose.at_limit[f] || pose.error_m[f] <= mmToM(1.0)) reachable.add(pose.error_m[f]);
      if (touched[f]) touching.add(pose.error_m[f]);
      all_within = all_within && pose.error_m[f] <= mmToM(5.0);
    }
    errors += "\n";
    within_5mm += all_within ? 1 : 0;
    ++frames;
    const int percent = duration_s > 0.0 ? static_cast<int>(std::min(1.0, t_s / duration_s) * 100.0) : 0;
    if (!options.json && percent != last_percent && percent % 5 == 0) {
      progress.show("retargeting " + options.session + ": " + std::to_string(percent) + " %",
                    percent / 100.0);
      last_percent = percent;
    }
  }
  progress.finish();
  joints.close();
  writeFileAtomically(wrist_file, wrist);
  writeFileAtomically(errors_file, errors);
  if (frames == 0) {
    throw FileError({options.session, {}, {}},
                    "has no frame with both a band pose and valid joint angles: nothing to retarget");
  }

  nlohmann::ordered_json report;
  report["session"] = options.session;
  report["urdf"] = options.urdf_file;
  report["lead"] = options.lead;
  report["frames"] = frames;
  report["outputs"] = {
      {"joints", joints_file.string()}, {"wrist", wrist_file.string()}, {"errors", errors_file.string()}};
  report["error_mm"] = nlohmann::ordered_json::object();
  for (hand::Finger finger : fingers)
    report["error_mm"][hand::fingerName(finger)] = per_finger[static_cast<int>(finger)].json();
  report["missing_fingers"] = nlohmann::ordered_json::array();
  for (hand::Finger finger : hand::kAllFingers)
    if (!robot.model.hasFinger(finger)) report["missing_fingers"].push_back(hand::fingerName(finger));
  report["unmapped_contacts"] = unmapped_contacts;
  report["all"] = all.json();
  report["touching"] = touching.json();
  report["reachable"] = reachable.json();
  report["reachable"]["fraction"] =
      std::round(1000.0 * static_cast<double>(reachable.count) / static_cast<double>(all.count)) / 1000;
  report["all_within_5mm_fraction"] =
      std::round(1000.0 * static_cast<double>(within_5mm) / static_cast<double>(frames)) / 1000;
  if (options.json) {
    std::cout << report.dump(2) << "\n";
    return 0;
  }
  std::cout << "retargeted " << frames << " frames of " << options.session << " onto " << options.urdf_file
            << "\n"
            << "  fingertip error, RMS and max (mm):\n";
  for (hand::Finger finger : fingers) {
    const nlohmann::ordered_json& e = report["error_mm"][hand::fingerName(finger)];
    std::cout << "    " << std::setw(7) << std::left << hand::fingerName(finger) << std::right << " "
              << e["rms_mm"] << "  " << e["max_mm"] << "\n";
  }
  std::cout << "  the touching fingertip, at its contacts: RMS " << report["touching"]["rms_mm"]
            << " mm, max " << report["touching"]["max_mm"] << " mm over " << report["touching"]["frames"]
            << " frames\n"
            << "  every fingertip: RMS " << report["all"]["rms_mm"] << " mm; the "
            << report["reachable"]["fraction"].get<double>() * 100
            << " % of them the robot's limits let it reach: RMS " << report["reachable"]["rms_mm"] << " mm\n"
            << "  frames with every fingertip within 5 mm: " << report["all_within_5mm_fraction"] << "\n";
  if (const std::string missing = hand::missingFingersText(robot.model); !missing.empty()) {
    std::cout << "  the robot has no " << missing << " finger: " << unmapped_contacts
              << " of the person's contacts were made with them and are not in " << joints_file.string()
              << "\n";
  }
  std::cout << "  wrote " << joints_file.string() << " (joints, degrees), " << wrist_file.string()
            << " (T_world_wrist), " << errors_file.string() << " (per fingertip, mm)\n";
  return 0;
}

}  // namespace

std::vector<Command> addRetargetCommands(CLI::App& app) {
  auto options = std::make_shared<RetargetOptions>();
  CLI::App* retarget = app.add_subcommand(
      "retarget",
      "Map a recorded exploration onto a robot hand: its palm where the person's is, each fingertip on "
      "theirs by inverse kinematics within the robot's limits");
  retarget->add_option("SESSION", options->session, "Session file (hx explore --session, or the window's)")
      ->required()
      ->check(CLI::ExistingFile);
  retarget->add_option("--urdf", options->urdf_file, "The robot hand's URDF")
      ->required()
      ->check(CLI::ExistingFile);
  retarget->add_option("--tips", options->tips,
                       "Its fingertip links, thumb first: LINK,LINK,LINK,LINK,LINK, a finger it lacks left "
                       "empty (default: from <stem>.tips.yaml beside the URDF)");
  retarget
      ->add_option("--lead", options->lead,
                   "The finger whose fingertip the robot's wrist follows, so that it lands on the person's: "
                   "touching (the finger that touched last), thumb, index, middle, ring, little, or none "
                   "(the palm held where the person's is)")
      ->check(CLI::IsMember({"touching", "thumb", "index", "middle", "ring", "little", "none"}))
      ->capture_default_str();
  retarget
      ->add_option("--out", options->out,
                   "The robot's joint trajectory as CSV (time_s, a column per independent joint in degrees, "
                   "<finger>_contact), read by hx as an encoder recording; <stem>.wrist.csv (T_world_wrist) "
                   "and <stem>.errors.csv (per fingertip, mm) go beside it")
      ->required();
  retarget->add_flag("--json", options->json, "Print the summary as JSON");
  return {{retarget, [options] { return runRetarget(*options); }}};
}

}  // namespace hx::cli
