// SPDX-License-Identifier: MIT
/// @file Wire protocols of live gloves, and the source that reads them from a byte stream.
///
/// **CyberGlove (8-bit).** The host sends `G` for one record or `S` to start streaming. Each
/// record is the echoed command byte (`G` or `S`), one byte per sensor in 1..254, an optional
/// status byte, and a NUL terminator. Our gloves' status byte carries the fingertip switches:
/// bit 7 always set (so it is never NUL), bits 0-4 thumb to little. Garbage and torn records
/// are dropped and the parser resynchronises on the next header.
///
/// **ASCII lines (DIY gloves).** One line per sample: the sensor values in profile order,
/// separated by commas or spaces, then optionally `S` and the switch bits as a decimal number
/// (bit 0 thumb ... bit 4 little), e.g. `512,498,...,301 S2`. Lines starting with `#` are
/// comments. Over a serial device or UDP (one or more lines per datagram). A robot hand's
/// encoders (encoders.h) may name their joints instead, in any order, in degrees:
/// `ff_j4=-2.5 ff_j3=31.0 ... S2`, and their contacts too, `index_contact=1` or, read as efforts
/// against a threshold, `index_effort=0.8`; a joint the line leaves out reads NaN (the validator
/// flags it), and a name that is no joint of the hand drops the line, and is said.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "glove/byte_stream.h"
#include "glove/glove_source.h"

namespace hx::glove {

/// One decoded record: raw values and, if the record carries them, the switch bits.
struct GloveRecord {
  Eigen::VectorXd raw;
  std::optional<std::uint8_t> switch_bits;
  /// Contacts a line gave by name (`index_contact=1`, `index_effort=0.8`); they override the bits.
  std::array<std::optional<bool>, hand::kFingerCount> contacts{};
};

class RecordParser {
 public:
  virtual ~RecordParser() = default;
  /// Consumes bytes; complete records are appended to `records`.
  virtual void feed(const std::vector<std::uint8_t>& bytes, std::vector<GloveRecord>& records) = 0;
  long long malformed() const { return malformed_; }
  long long resyncs() const { return resyncs_; }
  /// Why the last malformed record was dropped, in words; empty when none was or no reason is known.
  const std::string& lastProblem() const { return last_problem_; }

 protected:
  long long malformed_ = 0;
  long long resyncs_ = 0;
  std::string last_problem_;
};

std::unique_ptr<RecordParser> makeCyberGloveParser(int sensor_count, bool status_byte);
/// `channel_names`, when given, are the names a line may give its values by (`name=value`);
/// `contact_names`, those of the fingers' contact channels, switches (0 or 1) or, with a
/// `contact_threshold`, efforts that touch at or above it.
std::unique_ptr<RecordParser> makeAsciiLineParser(
    int sensor_count, std::vector<std::string> channel_names = {},
    std::array<std::optional<std::string>, hand::kFingerCount> contact_names = {},
    std::optional<double> contact_threshold = std::nullopt);

/// The bytes of one CyberGlove record, as a glove sends it (for tests and the simulator).
std::string encodeCyberGloveRecord(char command, const std::vector<std::uint8_t>& values,
                                   std::optional<std::uint8_t> switch_bits);

enum class LiveProtocol { kCyberGloveStream, kCyberGlovePoll, kAscii };

/// A live glove: a byte stream decoded by a protocol, stamped with the session clock on
/// arrival. A device that goes away is reopened; the session goes on.
class LiveGloveSource final : public GloveSource {
 public:
  LiveGloveSource(const GloveProfile& profile, std::unique_ptr<ByteStream> stream, LiveProtocol protocol,
                  const SessionClock& clock);
  std::optional<GloveSample> next(Duration timeout) override;
  bool finished() const override { return false; }
  const GloveProfile& profile() const override { return profile_; }
  std::string description() const override;
  const SourceCounters& counters() const override;

 private:
  GloveSample toSample(const GloveRecord& record) const;

  const GloveProfile& profile_;
  std::unique_ptr<ByteStream> stream_;
  LiveProtocol protocol_;
  const SessionClock& clock_;
  std::unique_ptr<RecordParser> parser_;
  std::deque<GloveRecord> pending_;
  bool streaming_requested_ = false;
  mutable SourceCounters counters_;
};

/// A glove device or a recording of one, by spec: `csv:FILE`, `cyberglove:DEVICE[@BAUD]`
/// (streaming), `cyberglove-poll:DEVICE[@BAUD]`, `ascii:DEVICE[@BAUD]` or `udp:[ADDRESS:]PORT[,from=HOST]`
/// (loopback unless an address is given).
/// @throws std::invalid_argument for another spec, naming the ones known; hx::FileError or
///   std::runtime_error naming the device when it cannot be opened.
std::unique_ptr<GloveSource> openGloveDevice(const std::string& spec, const GloveProfile& profile,
                                             const SessionClock& clock);

}  // namespace hx::glove
