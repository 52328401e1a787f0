// SPDX-License-Identifier: MIT
// Session files: a recorded session replays to the identical cloud, a journal torn anywhere
// recovers a prefix of what was acknowledged, and what is not a session is named as such.
#include "record/session_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sqlite3.h>
#include <variant>

#include "core/atomic_file.h"
#include "core/data_paths.h"
#include "core/error.h"
#include "core/units.h"
#include "explore/exploration_summary.h"
#include "sim/simulated_exploration.h"
#include "support/contacts.h"
#include "support/held_pose_scenario.h"
#include "support/temporary_directory.h"
#include "vision/frame_validator.h"

namespace hx::record {
namespace {

// The grid scenario, to be explored for `seconds` (its pace stays that of its whole duration).
sim::Scenario shortGrid(SessionConfig& config, double seconds) {
  const std::filesystem::path file = testing::heldPoseScenario("grid");
  sim::Scenario scenario = sim::readScenario(file);
  config.scenario_name = scenario.name;
  config.scenario_yaml = readFile(file);
  config.method = Method::kBest;
  config.seed = scenario.seed;
  config.duration_s = seconds;
  config.tool_version = "test";
  return scenario;
}

using testing::samePoints;

TEST(SessionFile, ARecordedSessionReplaysToTheIdenticalCloud) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 2.0);
  std::vector<long long> acknowledged;
  PointCloud recorded;
  {
    SessionWriter writer(folder / "s.hxs", config,
                         [&](long long n, const explore::ContactPoint&) { acknowledged.push_back(n); });
    sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
    while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
    }
    writer.finish();
    recorded = exploration.cloud();
  }
  ASSERT_GT(recorded.size(), 50u);
  ASSERT_EQ(acknowledged.size(), recorded.size());
  EXPECT_EQ(acknowledged.back(), static_cast<long long>(recorded.size()));

  const SessionInfo info = readSessionInfo(folder / "s.hxs");
  EXPECT_TRUE(info.complete);
  EXPECT_EQ(info.contacts, static_cast<long long>(recorded.size()));
  EXPECT_GT(info.frames, 20);

  SessionPlayback playback(folder / "s.hxs");
  const sim::Scenario replayed_scenario = sim::parseScenario(info.config.scenario_yaml, "replay");
  sim::SimulatedExploration replay(replayed_scenario, Method::kBest, info.config.seed, nullptr, &playback);
  while (replay.step()) {
  }
  const PointCloud replayed = replay.cloud();
  ASSERT_EQ(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i)
    ASSERT_EQ(replayed.positions[i], recorded.positions[i]) << i;  // bit for bit
  EXPECT_EQ(replayed.scalars, recorded.scalars);

  // Another method on the same recording gives its own result, from the same data.
  SessionPlayback again(folder / "s.hxs");
  sim::SimulatedExploration paper(replayed_scenario, Method::kPaper, info.config.seed, nullptr, &again);
  while (paper.step()) {
  }
  EXPECT_GT(paper.cloud().size(), 5u);
  EXPECT_LT(paper.cloud().size(), recorded.size());
}

TEST(SessionFile, FramesKeptAsRenderedReplayIdenticallyFromAFractionOfTheSpace) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 2.0);
  PointCloud recorded;
  for (const FrameStorage frames : {FrameStorage::kFull, FrameStorage::kRendered}) {
    config.frames = frames;
    SessionWriter writer(folder / (std::string(frameStorageName(frames)) + ".hxs"), config);
    sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
    while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
    }
    writer.finish();
    recorded = exploration.cloud();
  }
  const SessionInfo png = readSessionInfo(folder / "full.hxs"),
                    rendered = readSessionInfo(folder / "rendered.hxs");
  EXPECT_EQ(rendered.frames, png.frames);
  EXPECT_LT(rendered.file_bytes * 20, png.file_bytes);

  SessionPlayback playback(folder / "rendered.hxs");
  sim::SimulatedExploration replay(sim::parseScenario(rendered.config.scenario_yaml, "replay"), Method::kBest,
                                   rendered.config.seed, nullptr, &playback);
  while (replay.step()) {
  }
  const PointCloud replayed = replay.cloud();
  ASSERT_EQ(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i)
    ASSERT_EQ(replayed.positions[i], recorded.positions[i]) << i;

  // Rendered with other settings, the frames no longer match what was recorded: a clear error.
  sim::Scenario changed = sim::parseScenario(rendered.config.scenario_yaml, "replay");
  changed.image_noise_sd += 1.0;
  SessionPlayback again(folder / "rendered.hxs");
  sim::SimulatedExploration mismatched(changed, Method::kBest, rendered.config.seed, nullptr, &again);
  EXPECT_THROW(
      {
        while (mismatched.step()) {
        }
      },
      FileError);
}

// Records the first `seconds` of `scenario` into `file`, and gives the cloud.
PointCloud recordInto(const std::filesystem::path& file, const SessionConfig& config,
                      const sim::Scenario& scenario) {
  SessionWriter writer(file, config);
  sim::SimulatedExploration exploration(scenario, config.method, std::nullopt, &writer);
  while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
  }
  writer.finish();
  return exploration.cloud();
}

TEST(SessionFile, FramesKeptAsTheirBandRegionReplayBitForBitFromAQuarterOfTheSpace) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 4.0);
  config.frames = FrameStorage::kFull;
  const PointCloud full_cloud = recordInto(folder / "full.hxs", config, scenario);
  config.frames = FrameStorage::kRoi;
  const PointCloud recorded = recordInto(folder / "roi.hxs", config, scenario);
  ASSERT_GT(recorded.size(), 50u);
  ASSERT_EQ(recorded.size(), full_cloud.size());
  const SessionInfo full = readSessionInfo(folder / "full.hxs"), roi = readSessionInfo(folder / "roi.hxs");
  EXPECT_EQ(roi.config.frames, FrameStorage::kRoi);
  EXPECT_EQ(roi.frames, full.frames);
  EXPECT_LE(roi.file_bytes * 4, full.file_bytes) << roi.file_bytes << " against " << full.file_bytes;

  // What a roi frame keeps is the full recording's pixels there, and black elsewhere; some
  // frames are kept whole (the first, and one a second).
  SessionPlayback full_frames(folder / "full.hxs"), roi_frames(folder / "roi.hxs");
  long long kept = 0, whole = 0;
  while (const auto event = roi_frames.next()) {
    const auto reference = full_frames.next();
    ASSERT_TRUE(reference);
    const auto* frame = std::get_if<vision::StereoFrame>(&*event);
    if (frame == nullptr) continue;
    const auto& expected = std::get<vision::StereoFrame>(*reference);
    ASSERT_EQ(frame->index, expected.index);
    ASSERT_EQ(frame->left.size(), expected.left.size());
    if (!frame->kept) {
      ++whole;
      EXPECT_EQ(cv::norm(frame->left, expected.left, cv::NORM_INF), 0.0) << frame->index;
      continue;
    }
    ++kept;
    for (const bool right : {false, true}) {
      const cv::Rect& region = right ? frame->kept->regions.right : frame->kept->regions.left;
      const cv::Mat& image = right ? frame->right : frame->left;
      const cv::Mat& reference_image = right ? expected.right : expected.left;
      ASSERT_GT(region.area(), 0) << frame->index;
      EXPECT_EQ(cv::norm(image(region), reference_image(region), cv::NORM_INF), 0.0) << frame->index;
      cv::Mat outside = image.clone();
      outside(region).setTo(cv::Scalar::all(0));
      EXPECT_EQ(cv::countNonZero(outside.reshape(1)), 0) << frame->index;
    }
    EXPECT_EQ(frame->kept->left_levels.mean, vision::imageLevels(expected.left).mean);
  }
  EXPECT_GT(kept, 3 * whole) << kept << " kept as regions, " << whole << " whole";
  EXPECT_GE(whole, 4);

  // The recorded method reads just what was kept: the same cloud, bit for bit.
  SessionPlayback playback(folder / "roi.hxs");
  const sim::Scenario replayed_scenario = sim::parseScenario(roi.config.scenario_yaml, "replay");
  sim::SimulatedExploration replay(replayed_scenario, Method::kBest, roi.config.seed, nullptr, &playback);
  while (replay.step()) {
  }
  EXPECT_TRUE(replay.frameCounters().beyond_kept.empty());
  const PointCloud replayed = replay.cloud();
  ASSERT_EQ(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i)
    ASSERT_EQ(replayed.positions[i], recorded.positions[i]) << i;

  // The paper's tracker reads whole images: it works from what was kept, and says where.
  SessionPlayback again(folder / "roi.hxs");
  sim::SimulatedExploration paper(replayed_scenario, Method::kPaper, roi.config.seed, nullptr, &again);
  while (paper.step()) {
  }
  EXPECT_EQ(static_cast<long long>(paper.frameCounters().beyond_kept.size()), kept);
  EXPECT_GT(paper.cloud().size(), 0u);
}

// A session in a warm, dim room learns the band's colours when it has lost the band a second,
// then adapts them. It records each change; its roi frames keep what learning and adapting read,
// so the replay makes the same changes and gives the same cloud, bit for bit. A file from before
// sessions learned (no band_colours key) replays on the spec's colours, as it ran.
TEST(SessionFile, ColoursLearnedFromTheLightAreRecordedAndReplayBitForBit) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  shortGrid(config, 4.0);
  const std::string paper_noise = "noise: {profile: paper}";
  const std::size_t at = config.scenario_yaml.find(paper_noise);
  ASSERT_NE(at, std::string::npos);
  config.scenario_yaml.replace(
      at, paper_noise.size(),
      "noise: {profile: lab, light_k: 3000, white_balance_k: 6500, exposure_stops: -1, "
      "image_sd: 6}");
  const sim::Scenario scenario = sim::parseScenario(config.scenario_yaml, "the warm, dim grid");
  config.frames = FrameStorage::kRoi;
  SessionWriter writer(folder / "warm.hxs", config);
  sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
  while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
  }
  writer.finish();
  const std::vector<vision::ColourChange>& changes = exploration.pipeline().colourChanges();
  ASSERT_FALSE(changes.empty());
  ASSERT_EQ(changes.front().kind, vision::ColourChange::Kind::kLearned);
  const PointCloud recorded = exploration.cloud();
  ASSERT_GT(recorded.size(), 50u);
  const SessionInfo info = readSessionInfo(folder / "warm.hxs");
  EXPECT_TRUE(info.config.learns_band_colours);
  EXPECT_EQ(info.colours_learned, 1);
  EXPECT_EQ(info.colours_learned + info.colours_adapted, static_cast<long long>(changes.size()));

  SessionPlayback playback(folder / "warm.hxs");
  sim::SimulatedExploration replay(scenario, Method::kBest, info.config.seed, nullptr, &playback);
  while (replay.step()) {
  }
  EXPECT_TRUE(replay.frameCounters().beyond_kept.empty());
  const std::vector<vision::ColourChange>& replayed_changes = replay.pipeline().colourChanges();
  ASSERT_EQ(replayed_changes.size(), changes.size());
  for (std::size_t i = 0; i < changes.size(); ++i) {
    EXPECT_EQ(replayed_changes[i].frame_index, changes[i].frame_index) << i;
    EXPECT_EQ(replayed_changes[i].learned.colours.yellow.hue_deg, changes[i].learned.colours.yellow.hue_deg)
        << i;
  }
  const PointCloud replayed = replay.cloud();
  ASSERT_EQ(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i)
    ASSERT_EQ(replayed.positions[i], recorded.positions[i]) << i;

  // As a file from before: no key, so no learning, and the band stays lost in this light.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((folder / "warm.hxs").c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, "DELETE FROM meta WHERE key = 'band_colours'", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  SessionPlayback older(folder / "warm.hxs");
  EXPECT_FALSE(older.info().config.learns_band_colours);
  sim::SimulatedExploration old_replay(scenario, Method::kBest, info.config.seed, nullptr, &older);
  while (old_replay.step()) {
  }
  EXPECT_TRUE(old_replay.pipeline().colourChanges().empty());
  EXPECT_LT(old_replay.cloud().size(), recorded.size() / 2);
}

TEST(SessionFile, ATornOrMisplacedKeptRegionIsNamedAndTheContactsStay) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 1.5);
  config.frames = FrameStorage::kRoi;
  const std::size_t recorded = recordInto(folder / "roi.hxs", config, scenario).size();
  ASSERT_GT(recorded, 0u);
  const auto damaged = [&](const std::string& name, const char* sql) {
    std::filesystem::path file = folder / name;
    std::filesystem::copy_file(folder / "roi.hxs", file);
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
    EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    EXPECT_GT(sqlite3_changes(db), 0);
    sqlite3_close(db);
    return file;
  };
  const auto replayError = [](const std::filesystem::path& file) {
    SessionPlayback playback(file);
    try {
      while (playback.next()) {
      }
    } catch (const FileError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::filesystem::path torn = damaged(
      "torn.hxs",
      "UPDATE event SET left_png = substr(left_png, 1, 40) WHERE seq = (SELECT min(seq) FROM frame_kept)");
  const std::string torn_error = replayError(torn);
  EXPECT_NE(torn_error.find("torn.hxs"), std::string::npos) << torn_error;
  EXPECT_NE(torn_error.find("the left camera's kept region"), std::string::npos) << torn_error;
  EXPECT_NE(torn_error.find("torn"), std::string::npos) << torn_error;
  EXPECT_EQ(readContacts(torn).size(), recorded);

  const std::filesystem::path outside = damaged("outside.hxs", "UPDATE frame_kept SET left_x = 5000");
  const std::string outside_error = replayError(outside);
  EXPECT_NE(outside_error.find("outside.hxs"), std::string::npos) << outside_error;
  EXPECT_NE(outside_error.find("expected kept regions inside the frame"), std::string::npos) << outside_error;
  EXPECT_EQ(readContacts(outside).size(), recorded);
}

TEST(SessionFile, AJournalTornAnywhereRecoversAPrefixOfTheContacts) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 1.5);
  SessionWriter writer(folder / "s.hxs", config);
  sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
  while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
  }
  // The writer is still open, as at a crash: the recent commits are in the journal.
  const std::vector<explore::ContactPoint> all = exploration.session().contacts();
  const auto wal_bytes = std::filesystem::file_size(folder / "s.hxs-wal");
  ASSERT_GT(wal_bytes, 100000u);
  int recovered_partially = 0;
  for (int cut = 0; cut <= 40; ++cut) {
    const std::filesystem::path torn = folder / ("torn" + std::to_string(cut) + ".hxs");
    std::filesystem::copy_file(folder / "s.hxs", torn);
    std::filesystem::copy_file(folder / "s.hxs-wal", torn.string() + "-wal");
    std::filesystem::resize_file(torn.string() + "-wal", wal_bytes * cut / 40);
    const SessionInfo info = readSessionInfo(torn);
    EXPECT_FALSE(info.complete);
    const std::vector<explore::ContactPoint> contacts = readContacts(torn);
    ASSERT_LE(contacts.size(), all.size());
    for (std::size_t i = 0; i < contacts.size(); ++i)
      ASSERT_TRUE(samePoints(contacts[i], all[i])) << "cut " << cut << ", contact " << i;
    if (!contacts.empty() && contacts.size() < all.size()) ++recovered_partially;
    if (cut == 40) {
      EXPECT_EQ(contacts.size(), all.size());
    }
  }
  EXPECT_GT(recovered_partially, 10) << "the cuts should fall between commits";
}

TEST(SessionFile, WhatIsNotASessionIsNamedAsSuch) {
  const testing::TemporaryDirectory folder;
  const auto errorOf = [](const std::filesystem::path& file) -> std::string {
    try {
      readSessionInfo(file);
    } catch (const FileError& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_NE(errorOf(folder / "missing.hxs").find("no such session file"), std::string::npos);
  writeFileAtomically(folder / "empty.hxs", "");
  EXPECT_NE(errorOf(folder / "empty.hxs").find("expected a session file"), std::string::npos)
      << errorOf(folder / "empty.hxs");
  writeFileAtomically(folder / "text.hxs", std::string(5000, 'x'));
  EXPECT_NE(errorOf(folder / "text.hxs").find("text.hxs"), std::string::npos);
  EXPECT_NE(errorOf(folder / "text.hxs").find("expected"), std::string::npos) << errorOf(folder / "text.hxs");
  // A session is never overwritten.
  SessionConfig config;
  shortGrid(config, 1.0);
  EXPECT_THROW(SessionWriter(folder / "text.hxs", config), FileError);
}

TEST(SessionFile, ADeletionIsANewRecordAndTheContactStaysInTheFile) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 1.0);
  {
    SessionWriter writer(folder / "s.hxs", config);
    sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
    while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
    }
    writer.finish();
  }
  const std::vector<explore::ContactPoint> before = readContacts(folder / "s.hxs");
  ASSERT_GT(before.size(), 3u);
  deleteContact(folder / "s.hxs", 2);
  const std::vector<explore::ContactPoint> after = readContacts(folder / "s.hxs");
  ASSERT_EQ(after.size(), before.size() - 1);
  EXPECT_TRUE(samePoints(after[1], before[2]));
  EXPECT_EQ(readSessionInfo(folder / "s.hxs").deleted, 1);
  EXPECT_THROW(deleteContact(folder / "s.hxs", 100000), std::invalid_argument);
  // Undo is one more record: the contact is back, in its place.
  editContacts(folder / "s.hxs", {2}, ContactEdit::kRestore);
  const std::vector<explore::ContactPoint> restored = readContacts(folder / "s.hxs");
  ASSERT_EQ(restored.size(), before.size());
  EXPECT_TRUE(samePoints(restored[1], before[1]));
  EXPECT_EQ(readSessionInfo(folder / "s.hxs").deleted, 0);
}

TEST(SessionFile, AContactsCovarianceIsKeptWhenItIsComplete) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  shortGrid(config, 1.0);
  std::vector<explore::ContactPoint> contacts(3);
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    contacts[i].p_world = Vector3(0.01 * static_cast<double>(i), 0.02, 0.0);
    contacts[i].theta = hand::JointVector::Zero(26);
    contacts[i].covariance << 4e-6, 1e-7, -2e-7, 1e-7, 9e-6, 3e-7, -2e-7, 3e-7, 1e-6;
    contacts[i].covariance *= static_cast<double>(i + 1);
  }
  contacts[1].covariance_complete = true;
  {
    SessionWriter writer(folder / "s.hxs", config);
    writer.contactsAdded(contacts, 0);
    writer.finish();
  }
  const std::vector<explore::ContactPoint> read = readContacts(folder / "s.hxs");
  ASSERT_EQ(read.size(), 3u);
  EXPECT_FALSE(read[0].covariance_complete) << "a partial covariance is not kept";
  EXPECT_TRUE(read[1].covariance_complete);
  EXPECT_EQ(read[1].covariance, contacts[1].covariance) << "bit for bit";
  EXPECT_FALSE(read[2].covariance_complete);
}

TEST(SessionFile, EditsWhileRecordingAreDurableAtOnce) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  const sim::Scenario scenario = shortGrid(config, 1.0);
  SessionWriter writer(folder / "s.hxs", config);
  EXPECT_FALSE(std::filesystem::exists(folder / "s.hxs.part"))
      << "the set-up name is gone once the session exists";
  sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
  while (exploration.session().contacts().size() < 5 && exploration.step()) {
  }
  ASSERT_GE(exploration.session().contacts().size(), 5u);
  writer.editContacts({1, 3}, ContactEdit::kDelete);
  writer.editContacts({3}, ContactEdit::kRestore);
  EXPECT_THROW(writer.editContacts({100000}, ContactEdit::kDelete), std::invalid_argument);
  // Another reader sees the edits while the writer still records (the file is not finished).
  const SessionInfo info = readSessionInfo(folder / "s.hxs");
  EXPECT_FALSE(info.complete);
  EXPECT_EQ(info.deleted, 1);
  EXPECT_EQ(readContacts(folder / "s.hxs").size(), exploration.session().contacts().size() - 1);
}

// A failing camera: black, saturated, wrong-size and dropped frames. Each is rejected with
// its counter, no contact uses one, and the recording (rendered frames) replays identically.
TEST(SessionFile, BadCameraFramesAreRejectedCountedAndReplayedAlike) {
  const testing::TemporaryDirectory folder;
  SessionConfig config;
  shortGrid(config, 6.0);
  config.frames = FrameStorage::kRendered;
  config.scenario_yaml +=
      "\ncamera_faults: {black_every: 7, saturated_every: 11, wrong_size_every: 13, drop_every: 17}\n";
  const sim::Scenario scenario = sim::parseScenario(config.scenario_yaml, "faulty grid");
  ASSERT_EQ(scenario.camera_faults.black_every, 7);
  explore::ExplorationSummary summary;
  std::vector<explore::ContactPoint> recorded;
  {
    SessionWriter writer(folder / "s.hxs", config);
    sim::SimulatedExploration exploration(scenario, Method::kBest, std::nullopt, &writer);
    while (exploration.elapsed_s() < config.duration_s && exploration.step()) {
    }
    writer.finish();
    summary = explore::summarize(exploration);
    recorded = exploration.session().contacts();
    // The frames the camera spoiled, counted independently of the validator.
    const vision::FrameCounters& counters = exploration.frameCounters();
    const long long last = exploration.lastFrame().index + 1;
    long long black = 0, saturated = 0, wrong_size = 0, dropped = 0;
    for (long long n = 1; n <= last; ++n) {
      if (n % 17 == 0)
        ++dropped;
      else if (n % 7 == 0)
        ++black;
      else if (n % 11 == 0)
        ++saturated;
      else if (n % 13 == 0)
        ++wrong_size;
    }
    EXPECT_EQ(counters.black, black);
    EXPECT_EQ(counters.saturated, saturated);
    EXPECT_EQ(counters.wrong_size, wrong_size);
    EXPECT_EQ(counters.dropped, dropped);
    EXPECT_EQ(counters.accepted + counters.rejected() + counters.dropped, last);
    EXPECT_GE(exploration.session().counters().frames_lost, counters.rejected())
        << "a rejected frame gives no pose";
  }
  ASSERT_GT(recorded.size(), 30u) << "the session goes on between bad frames";
  EXPECT_GT(summary.frames.black, 0);
  EXPECT_LT(mToMm(summary.simulation->truth.rms_m), 30.0) << "no contact took a pose from a spoiled frame";

  SessionPlayback playback(folder / "s.hxs");
  sim::SimulatedExploration replay(scenario, Method::kBest, config.seed, nullptr, &playback);
  while (replay.step()) {
  }
  const std::vector<explore::ContactPoint>& replayed = replay.session().contacts();
  ASSERT_EQ(replayed.size(), recorded.size());
  for (std::size_t i = 0; i < recorded.size(); ++i) EXPECT_TRUE(samePoints(replayed[i], recorded[i])) << i;
}

}  // namespace
}  // namespace hx::record
