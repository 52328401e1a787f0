// SPDX-License-Identifier: MIT
/// @file Session files: everything needed to replay an exploration, written as it happens and
/// safe against a crash at any moment.
///
/// A session file is an SQLite database in WAL mode. The configuration (scenario text,
/// method, seed, tool version), the raw glove data of the calibration poses and touches, every glove
/// sample and every stereo frame (PNG, lossless) go in as they arrive; at every frame the
/// transaction commits with a full sync, and only then do the frame's contacts count as
/// acquired (the recorder's callback runs after the commit). A crash loses at most the frame
/// in flight. Edits are new rows (a deletion names the contact it deletes), never rewrites.
/// Opening a file a crash left behind lets SQLite roll its journal back or forward: what was
/// committed is there, nothing else.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/method.h"
#include "explore/exploration_events.h"

struct sqlite3;

namespace hx::record {

/// Closes the SQLite database it owns.
struct DatabaseCloser {
  void operator()(sqlite3* db) const;
};
/// An open session database.
using Database = std::unique_ptr<sqlite3, DatabaseCloser>;

/// How a session keeps its frames.
enum class FrameStorage {
  kFull,  ///< their pixels, lossless
  /// Simulated sessions only: a hash of their pixels; a replay renders them again from the
  /// scenario and checks every frame against its hash (a minute then takes megabytes, not a
  /// gigabyte).
  kRendered,
  /// The region of each image the tracker read, with a margin, losslessly; whole frames once a
  /// second and whenever the tracker searched a whole image (it initialized, or lost the band).
  /// A replay with the recorded method reads the same pixels, so it gives the same result.
  kRoi,
};
/// "full", "rendered" or "roi", as the session file and `--session-frames` write them.
const char* frameStorageName(FrameStorage frames);
/// Also takes "png", the name of `full` before `roi` came.
/// @throws std::invalid_argument for another name.
FrameStorage frameStorageFromName(const std::string& name);

/// What fed the session: the simulator (a scenario) or devices.
enum class SessionSource { kSimulation, kLive };
/// "simulation" or "live", as the session file writes them.
const char* sessionSourceName(SessionSource source);

/// What a session was recorded with, enough to rebuild its pipeline.
struct SessionConfig {
  std::string scenario_name;
  std::string scenario_yaml;  ///< the scenario file's text, as read
  Method method = Method::kBest;
  std::uint64_t seed = 0;
  double duration_s = 0.0;  ///< the scenario's duration as run (cut by --seconds)
  std::string tool_version;
  FrameStorage frames = FrameStorage::kFull;
  /// The simulator running the scenario above, or devices set up as below.
  SessionSource source = SessionSource::kSimulation;
  /// The session's best method learns and adapts the band's colours to its light (meta
  /// `band_colours`: `learned`). Files from before it could have no such key and replay with
  /// the spec's colours, as they ran.
  bool learns_band_colours = true;
  /// The tracker took marker centres from each pixel's share of marker colour (meta
  /// `blob_centres`: `soft`). Files from before have no such key and replay with labelled
  /// centres, as they ran.
  bool soft_blob_centres = true;
  /// A live session's setup (explore::LiveSetup), with its calibrations as their files' text.
  struct Live {
    std::string glove, glove_profile, cameras, band;
    double frame_rate_hz = 30.0;
    double hand_length_m = 0.0, hand_breadth_m = 0.0;
    std::string glove_calibration_yaml, stereo_calibration_yaml;
    /// A calibration by touch the session ran on instead of the glove calibration alone; empty
    /// when none.
    std::string hand_calibration_yaml;
    /// The band's learned colours (hx band learn-colours) the session ran with; empty: the
    /// band spec's.
    std::string band_colours_yaml;
    /// A robot's session: its URDF as given and as its text, its fingertip links (thumb
    /// first, a missing finger empty), its wrist pose stream and its contact threshold. The
    /// URDF is empty for a person's.
    std::string urdf, urdf_text, tips, wrist;
    std::optional<double> contact_threshold;
    /// Where the rig stood on the table, found on the calibration sheet of this name before the
    /// session began (meta `live.sheet`, `live.T_world_left`: the 4 x 4 matrix row by row).
    /// Recorded by SessionWriter::worldOnSheet(); none when the world was the left camera's.
    std::string sheet;
    std::optional<Transform3> T_world_left;
  } live;
};

struct SessionInfo {
  SessionConfig config;
  bool complete = false;   ///< false when the recording did not end normally (a crash)
  long long contacts = 0;  ///< acquired, minus deleted
  long long deleted = 0;
  long long frames = 0, glove_samples = 0;
  long long wrist_poses = 0;  ///< given by a robot's arm in place of frames
  /// How often the band's colours were learned from scratch and adapted (SessionConfig).
  long long colours_learned = 0, colours_adapted = 0;
  double duration_s = 0.0;      ///< of what was recorded: the last frame's or wrist pose's time
  std::int64_t file_bytes = 0;  ///< the database and its journal
};

/// An edit of the contacts: a deletion, or undoing one. Each is a new row.
enum class ContactEdit { kDelete, kRestore };

/// FNV-1a 64-bit hash of both images' pixels.
std::uint64_t pixelsHash(const vision::StereoFrame& frame);

/// Records a session into a new file. Errors (a full disk, an I/O error) throw FileError
/// naming the file; after one, nothing more is written and the contacts acknowledged so far
/// stay intact.
class SessionWriter : public explore::ExplorationRecorder {
 public:
  /// Called with each contact's number (1, 2, ...) once it is durable.
  using ContactCallback = std::function<void(long long number, const explore::ContactPoint& contact)>;
  /// @throws FileError when `file` exists or cannot be created.
  SessionWriter(const std::filesystem::path& file, const SessionConfig& config,
                ContactCallback on_durable = {});
  ~SessionWriter() override;
  SessionWriter(const SessionWriter&) = delete;
  SessionWriter& operator=(const SessionWriter&) = delete;

  void calibrationPoses(const std::vector<glove::PoseRecording>& poses) override;
  void calibrationTouches(const std::vector<calibration::Touch>& touches) override;
  void closingTouches(const std::vector<calibration::Touch>& touches) override;
  void worldOnSheet(const std::string& sheet, const Transform3& T_world_left) override;
  void gloveSample(const glove::GloveSample& sample) override;
  void frame(const vision::StereoFrame& frame, const std::optional<vision::FrameRead>& read) override;
  void wristPose(const explore::WristPose& pose) override;
  void bandColours(const vision::ColourChange& change) override;
  void contactsAdded(const std::vector<explore::ContactPoint>& contacts, std::size_t first_new) override;
  /// Deletes contacts (1-based numbers) or undoes their deletion, durably at once.
  /// @throws std::invalid_argument for a number not acquired; FileError as above.
  void editContacts(const std::vector<long long>& numbers, ContactEdit edit);
  /// Marks the session complete. Without it (a crash) the file opens as incomplete.
  void finish();
  const std::filesystem::path& file() const { return file_; }

 private:
  void fail(const std::string& what);
  /// The touches into `table` (calibration_touch, closing_touch).
  void writeTouches(const std::string& table, const std::vector<calibration::Touch>& touches);
  std::filesystem::path file_;
  Database db_;
  ContactCallback on_durable_;
  long long sequence_ = 0, contacts_ = 0;
  FrameStorage frames_ = FrameStorage::kFull;
  std::optional<Timestamp> last_whole_frame_;  // roi frames: when a whole frame was last kept
  bool failed_ = false;
};

/// @throws FileError naming the file for anything that is not a readable session.
SessionInfo readSessionInfo(const std::filesystem::path& file);
/// The acquired contacts, in order, without the deleted ones.
std::vector<explore::ContactPoint> readContacts(const std::filesystem::path& file);
/// Deletes contacts (1-based numbers) or undoes their deletion by adding edit rows; the
/// contact rows stay. @throws std::invalid_argument for a number the session has not.
void editContacts(const std::filesystem::path& file, const std::vector<long long>& numbers, ContactEdit edit);
void deleteContact(const std::filesystem::path& file, long long number);

/// Plays a session file back: its calibration poses, then glove samples, frames and wrist
/// poses in the recorded order.
class SessionPlayback : public explore::ExplorationPlayback {
 public:
  /// @throws FileError naming the file.
  explicit SessionPlayback(const std::filesystem::path& file);
  ~SessionPlayback() override;
  SessionPlayback(const SessionPlayback&) = delete;
  SessionPlayback& operator=(const SessionPlayback&) = delete;
  const SessionInfo& info() const { return info_; }
  std::vector<glove::PoseRecording> calibrationPoses() override;
  std::optional<std::vector<calibration::Touch>> calibrationTouches() override;
  std::optional<std::vector<calibration::Touch>> closingTouches() override;
  std::optional<Event> next() override;
  void checkRendered(const vision::StereoFrame& frame) override;
  bool learnsBandColours() const override { return info_.config.learns_band_colours; }
  bool softBlobCentres() const override { return info_.config.soft_blob_centres; }

 private:
  /// The touches of `table`, `what` naming one in messages ("closing touch "); nothing without the table.
  std::optional<std::vector<calibration::Touch>> readTouches(const std::string& table,
                                                             const std::string& what);
  std::filesystem::path file_;
  Database db_;
  SessionInfo info_;
  struct Kept : vision::FrameRead {
    cv::Size size;  // of the whole images
  };
  /// An image as the session keeps it (PNG, or frame_codec.h); empty for no bytes.
  cv::Mat imageOf(const std::vector<unsigned char>& bytes, const std::string& what) const;
  /// A roi frame's kept regions; none for a whole frame.
  std::optional<Kept> keptRegions(std::int64_t seq);
  long long next_sequence_ = 0;
  std::optional<std::int64_t> expected_hash_;  // of the last frame recorded as rendered
  bool with_kept_regions_ = false;             // files before roi frames have no frame_kept
};

}  // namespace hx::record
