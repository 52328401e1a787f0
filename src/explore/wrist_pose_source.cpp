// SPDX-License-Identifier: MIT
#include "explore/wrist_pose_source.h"

#include <array>
#include <cmath>

#include "core/error.h"
#include "core/number_text.h"

namespace hx::explore {

namespace {

// No sane row is longer; a longer one is rejected instead of kept.
constexpr std::size_t kMaxLineLength = 4096;
// How far from 1 a quaternion's norm may be: eight decimals written, a little rounding read.
constexpr double kQuaternionNormTolerance = 1e-3;

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.back() == ' ' || text.back() == '\r')) text.remove_suffix(1);
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  return text;
}

}  // namespace

ParsedWristPose parseWristPoseRow(std::string_view row) {
  static constexpr std::array<const char*, 8> kNames = {"time_s", "x_mm", "y_mm", "z_mm",
                                                        "qw",     "qx",   "qy",   "qz"};
  std::array<double, 8> values{};
  std::size_t count = 0;
  while (true) {
    const std::size_t comma = row.find(',');
    const std::string_view cell = trimmed(row.substr(0, comma));
    if (count == values.size()) return {std::nullopt, expectedGot("8 values", "more")};
    const std::optional<double> value = parseNumber(cell);
    if (!value || !std::isfinite(*value)) {
      return {std::nullopt,
              std::string(kNames[count]) + ": expected a finite number, got '" + std::string(cell) + "'"};
    }
    values[count++] = *value;
    if (comma == std::string_view::npos) break;
    row.remove_prefix(comma + 1);
  }
  if (count != values.size()) return {std::nullopt, expectedGot("8 values", std::to_string(count))};
  Quaternion q(values[4], values[5], values[6], values[7]);
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    return {std::nullopt,
            "qw,qx,qy,qz: expected a unit quaternion, got one of norm " + generalText(q.norm(), 6)};
  }
  q.normalize();
  return {WristPose{Timestamp::fromSeconds(values[0]),
                    makeTransform(q, Vector3(values[1], values[2], values[3]) * 1e-3)},
          {}};
}

std::string wristPoseRow(double time_s, const Transform3& T_world_wrist) {
  const Vector3 p_mm = T_world_wrist.translation() * 1e3;
  const Quaternion q(T_world_wrist.linear());
  std::string row = fixedText(time_s, 6);
  for (double value : {p_mm.x(), p_mm.y(), p_mm.z()}) row += "," + fixedText(value, 4);
  for (double value : {q.w(), q.x(), q.y(), q.z()}) row += "," + fixedText(value, 8);
  return row;
}

CsvWristPoseSource::CsvWristPoseSource(const std::filesystem::path& file)
    : file_(file), lines_(file, "the wrist pose recording", kMaxLineLength) {
  std::string header;
  while (lines_.next(header)) {
    if (!header.empty() && header[0] != '#') break;
  }
  if (trimmed(header) != kWristPoseHeader) {
    throw FileError({file, lines_.lineNumber(), {}},
                    "expected the header '" + std::string(kWristPoseHeader) + "', got '" + header + "'");
  }
}

std::optional<WristPose> CsvWristPoseSource::next(Duration /*timeout*/) {
  std::string line;
  while (!finished_) {
    if (!lines_.next(line)) {
      finished_ = true;
      return std::nullopt;
    }
    if (trimmed(line).empty() || line[0] == '#') continue;
    ParsedWristPose parsed = parseWristPoseRow(line);
    if (!parsed.pose) throw FileError({file_, lines_.lineNumber(), {}}, parsed.problem);
    if (last_time_ && parsed.pose->time < *last_time_) {
      throw FileError({file_, lines_.lineNumber(), {}},
                      "the time runs backwards (" + fixedText(parsed.pose->time.seconds(), 6) + " s after " +
                          fixedText(last_time_->seconds(), 6) + " s)");
    }
    last_time_ = parsed.pose->time;
    ++counters_.poses;
    return parsed.pose;
  }
  return std::nullopt;
}

StreamWristPoseSource::StreamWristPoseSource(std::unique_ptr<glove::ByteStream> stream,
                                             const SessionClock& clock)
    : stream_(std::move(stream)), clock_(clock) {}

std::optional<WristPose> StreamWristPoseSource::next(Duration timeout) {
  if (next_pending_ == pending_.size()) {
    pending_.clear();
    next_pending_ = 0;
    std::vector<std::uint8_t> bytes;
    stream_->read(bytes, timeout);
    const Timestamp arrival = clock_.now();
    for (std::uint8_t byte : bytes) {
      if (byte != '\n') {
        if (line_.size() < kMaxLineLength) line_.push_back(static_cast<char>(byte));
        continue;
      }
      const std::string line = std::move(line_);
      line_.clear();
      if (trimmed(line).empty()) continue;
      ParsedWristPose parsed = line.size() >= kMaxLineLength
                                   ? ParsedWristPose{std::nullopt, "a line longer than 4096 bytes"}
                                   : parseWristPoseRow(line);
      if (!parsed.pose) {
        ++counters_.malformed;
        counters_.last_problem = parsed.problem;
        continue;
      }
      // The sender's clock is not the session's: the arrival counts.
      pending_.push_back({arrival, parsed.pose->T_world_wrist});
    }
  }
  if (next_pending_ == pending_.size()) return std::nullopt;
  ++counters_.poses;
  return pending_[next_pending_++];
}

const WristSourceCounters& StreamWristPoseSource::counters() const {
  counters_.disconnects = stream_->disconnects();
  return counters_;
}

std::unique_ptr<WristPoseSource> openWristPoseSource(const std::string& spec, const SessionClock& clock) {
  if (spec.starts_with("csv:") && spec.size() > 4)
    return std::make_unique<CsvWristPoseSource>(spec.substr(4));
  if (spec.starts_with("udp:") && spec.size() > 4) {
    return std::make_unique<StreamWristPoseSource>(glove::openUdpPort(glove::parseUdpEndpoint(spec)), clock);
  }
  throwInvalidArgument("hx::explore::openWristPoseSource()",
                       expectedGot("csv:FILE or udp:[ADDRESS:]PORT[,from=HOST]", "'" + spec + "'"));
}

}  // namespace hx::explore
