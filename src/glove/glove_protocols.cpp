// SPDX-License-Identifier: MIT
#include "glove/glove_protocols.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/error.h"
#include "core/number_text.h"
#include "glove/csv_glove.h"

namespace hx::glove {

namespace {

class CyberGloveParser final : public RecordParser {
 public:
  CyberGloveParser(int sensor_count, bool status_byte)
      : sensor_count_(sensor_count),
        status_byte_(status_byte),
        record_size_(1 + static_cast<std::size_t>(sensor_count) + (status_byte ? 1 : 0) + 1) {}

  void feed(const std::vector<std::uint8_t>& bytes, std::vector<GloveRecord>& records) override {
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
    std::size_t at = 0;
    while (true) {
      // Find the next header byte.
      std::size_t header = at;
      while (header < buffer_.size() && buffer_[header] != 'G' && buffer_[header] != 'S') ++header;
      if (header > at) ++resyncs_;
      at = header;
      if (buffer_.size() - at < record_size_) break;
      if (const auto record = decode(at)) {
        records.push_back(*record);
        at += record_size_;
      } else {
        // Not a record after all (a sensor byte that looked like a header, or a torn one).
        ++malformed_;
        ++at;
      }
    }
    // What is left is shorter than a record, so garbage never grows the buffer.
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
  }

 private:
  std::optional<GloveRecord> decode(std::size_t at) const {
    GloveRecord record{Eigen::VectorXd(sensor_count_), std::nullopt};
    for (int s = 0; s < sensor_count_; ++s) {
      const std::uint8_t value = buffer_[at + 1 + static_cast<std::size_t>(s)];
      if (value == 0 || value == 255) return std::nullopt;
      record.raw[s] = value;
    }
    std::size_t end = at + 1 + static_cast<std::size_t>(sensor_count_);
    if (status_byte_) {
      const std::uint8_t status = buffer_[end++];
      if ((status & 0x80) == 0) return std::nullopt;
      record.switch_bits = static_cast<std::uint8_t>(status & 0x1f);
    }
    if (buffer_[end] != 0) return std::nullopt;
    return record;
  }

  int sensor_count_;
  bool status_byte_;
  std::size_t record_size_;
  std::vector<std::uint8_t> buffer_;
};

class AsciiLineParser final : public RecordParser {
 public:
  AsciiLineParser(int sensor_count, std::vector<std::string> channel_names,
                  std::array<std::optional<std::string>, hand::kFingerCount> contact_names,
                  std::optional<double> contact_threshold)
      : sensor_count_(sensor_count),
        channel_names_(std::move(channel_names)),
        contact_names_(std::move(contact_names)),
        contact_threshold_(contact_threshold) {}

  void feed(const std::vector<std::uint8_t>& bytes, std::vector<GloveRecord>& records) override {
    for (std::uint8_t byte : bytes) {
      if (byte == '\n') {
        parseLine(records);
        line_.clear();
        overlong_ = false;
      } else if (line_.size() < kMaxLine) {
        line_.push_back(static_cast<char>(byte));
      } else if (!overlong_) {
        overlong_ = true;
        ++malformed_;
      }
    }
  }

 private:
  static constexpr std::size_t kMaxLine = 4096;

  void parseLine(std::vector<GloveRecord>& records) {
    if (overlong_) return;
    while (!line_.empty() && (line_.back() == '\r' || line_.back() == ' ')) line_.pop_back();
    if (line_.empty() || line_[0] == '#') return;
    if (!channel_names_.empty() && line_.find('=') != std::string::npos) {
      parseNamedLine(records);
      return;
    }
    GloveRecord record{Eigen::VectorXd(sensor_count_), std::nullopt};
    int count = 0;
    std::size_t at = 0;
    while (at < line_.size()) {
      while (at < line_.size() && (line_[at] == ',' || line_[at] == ' ' || line_[at] == '\t')) ++at;
      if (at >= line_.size()) break;
      if (line_[at] == 'S') {
        unsigned bits = 0;
        const auto [end, error] = std::from_chars(line_.data() + at + 1, line_.data() + line_.size(), bits);
        if (error != std::errc() || end != line_.data() + line_.size() || bits > 31) {
          ++malformed_;
          return;
        }
        record.switch_bits = static_cast<std::uint8_t>(bits);
        break;
      }
      double value = 0.0;
      const auto [end, error] = std::from_chars(line_.data() + at, line_.data() + line_.size(), value);
      if (error != std::errc() || count >= sensor_count_) {
        ++malformed_;
        return;
      }
      record.raw[count++] = value;
      at = static_cast<std::size_t>(end - line_.data());
    }
    if (count != sensor_count_) {
      ++malformed_;
      return;
    }
    records.push_back(record);
  }

  void reject(const std::string& problem) {
    ++malformed_;
    last_problem_ = problem;
  }

  // `name=value` tokens in any order, then optionally `S<bits>`.
  void parseNamedLine(std::vector<GloveRecord>& records) {
    GloveRecord record{Eigen::VectorXd::Constant(sensor_count_, std::nan("")), std::nullopt};
    std::size_t at = 0;
    while (at < line_.size()) {
      while (at < line_.size() && (line_[at] == ',' || line_[at] == ' ' || line_[at] == '\t')) ++at;
      if (at >= line_.size()) break;
      std::size_t end = at;
      while (end < line_.size() && line_[end] != ',' && line_[end] != ' ' && line_[end] != '\t') ++end;
      const std::string_view token(line_.data() + at, end - at);
      at = end;
      const std::size_t equals = token.find('=');
      if (equals == std::string_view::npos) {
        unsigned bits = 0;
        const auto [last, error] = std::from_chars(token.data() + 1, token.data() + token.size(), bits);
        if (token[0] != 'S' || error != std::errc() || last != token.data() + token.size() || bits > 31)
          return reject("expected name=value or S<switch bits>, got '" + std::string(token) + "'");
        record.switch_bits = static_cast<std::uint8_t>(bits);
        continue;
      }
      const std::string_view name = token.substr(0, equals);
      if (const auto contact = std::find(contact_names_.begin(), contact_names_.end(), name);
          contact != contact_names_.end()) {
        const std::optional<double> value = parseNumber(token.substr(equals + 1));
        if (!value || std::isnan(*value) || (!contact_threshold_ && *value != 0.0 && *value != 1.0)) {
          return reject("the value of '" + std::string(name) + "' is no " +
                        (contact_threshold_ ? "number" : "switch state 0 or 1"));
        }
        record.contacts[contact - contact_names_.begin()] =
            contact_threshold_ ? *value >= *contact_threshold_ : *value == 1.0;
        continue;
      }
      const auto channel = std::find(channel_names_.begin(), channel_names_.end(), name);
      if (channel == channel_names_.end())
        return reject("'" + std::string(name) +
                      "' is no joint of this hand; expected one of its encoders' names");
      double value = 0.0;
      const auto [last, error] =
          std::from_chars(token.data() + equals + 1, token.data() + token.size(), value);
      if (error != std::errc() || last != token.data() + token.size())
        return reject("the value of '" + std::string(name) + "' is no number");
      record.raw[channel - channel_names_.begin()] = value;
    }
    records.push_back(record);
  }

  int sensor_count_;
  std::vector<std::string> channel_names_;
  std::array<std::optional<std::string>, hand::kFingerCount> contact_names_;
  std::optional<double> contact_threshold_;
  std::string line_;
  bool overlong_ = false;
};

// An encoders' profile's channels may be named in a line; a glove's are given in order.
std::vector<std::string> channelNames(const GloveProfile& profile) {
  std::vector<std::string> names;
  if (profile.kind() != SensorKind::kEncoders) return names;
  for (const SensorSpec& channel : profile.sensors()) names.push_back(channel.name);
  return names;
}

}  // namespace

std::unique_ptr<RecordParser> makeCyberGloveParser(int sensor_count, bool status_byte) {
  return std::make_unique<CyberGloveParser>(sensor_count, status_byte);
}

std::unique_ptr<RecordParser> makeAsciiLineParser(
    int sensor_count, std::vector<std::string> channel_names,
    std::array<std::optional<std::string>, hand::kFingerCount> contact_names,
    std::optional<double> contact_threshold) {
  return std::make_unique<AsciiLineParser>(sensor_count, std::move(channel_names), std::move(contact_names),
                                           contact_threshold);
}

std::string encodeCyberGloveRecord(char command, const std::vector<std::uint8_t>& values,
                                   std::optional<std::uint8_t> switch_bits) {
  std::string bytes(1, command);
  for (std::uint8_t value : values) bytes.push_back(static_cast<char>(value));
  if (switch_bits) bytes.push_back(static_cast<char>(0x80 | (*switch_bits & 0x1f)));
  bytes.push_back('\0');
  return bytes;
}

LiveGloveSource::LiveGloveSource(const GloveProfile& profile, std::unique_ptr<ByteStream> stream,
                                 LiveProtocol protocol, const SessionClock& clock)
    : profile_(profile), stream_(std::move(stream)), protocol_(protocol), clock_(clock) {
  bool has_switches = false;
  for (const auto& channel : profile.switchChannels()) has_switches = has_switches || channel.has_value();
  parser_ = protocol == LiveProtocol::kAscii
                ? makeAsciiLineParser(profile.sensorCount(), channelNames(profile),
                                      profile.kind() == SensorKind::kEncoders
                                          ? profile.switchChannels()
                                          : decltype(profile.switchChannels()){},
                                      profile.contactThreshold())
                : makeCyberGloveParser(profile.sensorCount(), has_switches);
}

std::optional<GloveSample> LiveGloveSource::next(Duration timeout) {
  if (pending_.empty()) {
    if (protocol_ == LiveProtocol::kCyberGlovePoll) {
      stream_->write("G");
    } else if (protocol_ == LiveProtocol::kCyberGloveStream && !streaming_requested_) {
      streaming_requested_ = stream_->write("S");
    }
    std::vector<std::uint8_t> bytes;
    if (!stream_->read(bytes, timeout)) streaming_requested_ = false;  // ask again after a reconnect
    std::vector<GloveRecord> records;
    parser_->feed(bytes, records);
    pending_.insert(pending_.end(), records.begin(), records.end());
  }
  if (pending_.empty()) return std::nullopt;
  GloveSample sample = toSample(pending_.front());
  pending_.pop_front();
  ++counters_.samples;
  return sample;
}

GloveSample LiveGloveSource::toSample(const GloveRecord& record) const {
  GloveSample sample{clock_.now(), record.raw, {}};
  for (int f = 0; f < hand::kFingerCount; ++f) {
    if (profile_.switchChannels()[f] && record.switch_bits)
      sample.contact[f] = ((*record.switch_bits >> f) & 1) != 0;
    if (record.contacts[f]) sample.contact[f] = *record.contacts[f];
  }
  return sample;
}

std::string LiveGloveSource::description() const {
  const char* protocol = protocol_ == LiveProtocol::kAscii ? "ASCII lines" : "CyberGlove protocol";
  return profile_.name() + " glove, " + protocol + " on " + stream_->description();
}

const SourceCounters& LiveGloveSource::counters() const {
  counters_.malformed = parser_->malformed();
  counters_.resyncs = parser_->resyncs();
  counters_.last_problem = parser_->lastProblem();
  counters_.disconnects = stream_->disconnects();
  counters_.refused = stream_->refused();
  return counters_;
}

std::unique_ptr<GloveSource> openGloveDevice(const std::string& spec, const GloveProfile& profile,
                                             const SessionClock& clock) {
  const auto colon = spec.find(':');
  const std::string kind = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? std::string() : spec.substr(colon + 1);
  const auto number = [&spec](const std::string& text, const char* what) {
    try {
      std::size_t used = 0;
      const int value = std::stoi(text, &used);
      if (used == text.size() && value > 0) return value;
    } catch (const std::logic_error&) {
    }
    throwInvalidArgument("hx::glove::openGloveDevice()",
                         expectedGot(std::string("a ") + what + " in '" + spec + "'", "'" + text + "'"));
  };
  if (kind == "csv" && !rest.empty()) return std::make_unique<CsvGloveSource>(rest, profile);
  if ((kind == "cyberglove" || kind == "cyberglove-poll" || kind == "ascii") && !rest.empty()) {
    const auto at = rest.rfind('@');
    const std::string device = rest.substr(0, at);
    const int baud = at == std::string::npos ? 115200 : number(rest.substr(at + 1), "baud rate");
    const LiveProtocol protocol = kind == "ascii"        ? LiveProtocol::kAscii
                                  : kind == "cyberglove" ? LiveProtocol::kCyberGloveStream
                                                         : LiveProtocol::kCyberGlovePoll;
    return std::make_unique<LiveGloveSource>(profile, openSerialPort(device, baud), protocol, clock);
  }
  if (kind == "udp" && !rest.empty()) {
    return std::make_unique<LiveGloveSource>(profile, openUdpPort(parseUdpEndpoint(spec)),
                                             LiveProtocol::kAscii, clock);
  }
  throwInvalidArgument(
      "hx::glove::openGloveDevice()",
      expectedGot("csv:FILE, cyberglove:DEVICE[@BAUD], cyberglove-poll:DEVICE, ascii:DEVICE or "
                  "udp:[ADDRESS:]PORT[,from=HOST]",
                  "'" + spec + "'"));
}

}  // namespace hx::glove
