// SPDX-License-Identifier: MIT
/// @file A robot's wrist pose as its arm's forward kinematics give it, `T_world_wrist`, in place
/// of a tracked band: a CSV recording (as hx retarget writes one) or lines over UDP.
///
/// A recording has the header `time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz` and a row per pose: the
/// wrist's position in millimetres and its rotation as a unit quaternion (w first, as Eigen
/// and ROS's tf write it out). Over UDP each line is such a row; it is stamped on arrival, as
/// glove samples are, so that both streams share the session's clock.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/clock.h"
#include "core/line_reader.h"
#include "core/transform.h"
#include "explore/exploration_events.h"
#include "glove/byte_stream.h"

namespace hx::explore {

/// The header of a wrist pose recording.
inline constexpr std::string_view kWristPoseHeader = "time_s,x_mm,y_mm,z_mm,qw,qx,qy,qz";

/// One row of a recording, or the reason it is none (for the message): eight numbers, all
/// finite, the quaternion of norm 1 within 1e-3 (it is normalised then).
struct ParsedWristPose {
  std::optional<WristPose> pose;
  std::string problem;
};
ParsedWristPose parseWristPoseRow(std::string_view row);

/// One row as recordings hold it: position at 4 decimals (0.1 µm), quaternion at 8.
std::string wristPoseRow(double time_s, const Transform3& T_world_wrist);

struct WristSourceCounters {
  long long poses = 0;
  long long malformed = 0;  ///< lines that are no pose, dropped (live streams only)
  long long disconnects = 0;
  std::string last_problem;  ///< why the last malformed line was dropped
};

class WristPoseSource {
 public:
  virtual ~WristPoseSource() = default;
  /// The next pose; nothing when none arrived within `timeout` (live) or at the end of a
  /// recording (finished() then says so).
  virtual std::optional<WristPose> next(Duration timeout) = 0;
  virtual bool finished() const = 0;
  virtual std::string description() const = 0;
  virtual const WristSourceCounters& counters() const = 0;
};

/// A recording. Its rows are data at rest: a malformed one is an error of the file.
class CsvWristPoseSource final : public WristPoseSource {
 public:
  /// @throws FileError naming the file when it cannot be opened or its header is not
  ///   kWristPoseHeader.
  explicit CsvWristPoseSource(const std::filesystem::path& file);
  /// @throws FileError naming the file and line of a malformed row, or of a time that goes back.
  std::optional<WristPose> next(Duration timeout) override;
  bool finished() const override { return finished_; }
  std::string description() const override { return "wrist poses " + file_.string(); }
  const WristSourceCounters& counters() const override { return counters_; }

 private:
  std::filesystem::path file_;
  LineReader lines_;
  std::optional<Timestamp> last_time_;
  bool finished_ = false;
  WristSourceCounters counters_;
};

/// Lines arriving on a byte stream (UDP), each a row as above, stamped with `clock` on
/// arrival. A line that is no pose is dropped and counted, with the reason kept.
class StreamWristPoseSource final : public WristPoseSource {
 public:
  StreamWristPoseSource(std::unique_ptr<glove::ByteStream> stream, const SessionClock& clock);
  std::optional<WristPose> next(Duration timeout) override;
  bool finished() const override { return false; }
  std::string description() const override { return "wrist poses on " + stream_->description(); }
  const WristSourceCounters& counters() const override;

 private:
  std::unique_ptr<glove::ByteStream> stream_;
  const SessionClock& clock_;
  std::string line_;
  std::vector<WristPose> pending_;
  std::size_t next_pending_ = 0;
  mutable WristSourceCounters counters_;
};

/// `csv:FILE` or `udp:[ADDRESS:]PORT[,from=HOST]`.
/// @throws std::invalid_argument naming the spec and what was expected; what the openers throw.
std::unique_ptr<WristPoseSource> openWristPoseSource(const std::string& spec, const SessionClock& clock);

}  // namespace hx::explore
