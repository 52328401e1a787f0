// SPDX-License-Identifier: MIT
#include "glove/csv_glove.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/number_text.h"

namespace hx::glove {

namespace {

// No sane row is longer; a longer one is rejected instead of allocated.
constexpr std::size_t kMaxLineLength = 1 << 16;

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(std::move(cell));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

// A number, or NaN for an empty cell or "nan"; nothing for anything else.
std::optional<double> parseCell(const std::string& cell) {
  if (cell.empty() || cell == "nan" || cell == "NaN" || cell == "NAN") return std::nan("");
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

}  // namespace

CsvGloveSource::CsvGloveSource(const std::filesystem::path& file, const GloveProfile& profile)
    : file_(file), profile_(profile), lines_(file, "the glove recording", kMaxLineLength) {
  std::string header;
  while (lines_.next(header)) {
    if (!header.empty() && header[0] != '#') break;
    header.clear();
  }
  if (header.empty())
    throw FileError({file, lines_.lineNumber(), {}}, "expected a header line 'time_s,<sensor names>...'");
  const std::vector<std::string> names = splitCells(header);
  std::vector<bool> sensor_seen(static_cast<std::size_t>(profile.sensorCount()), false);
  for (std::size_t c = 0; c < names.size(); ++c) {
    column_sensor_.push_back(-1);
    column_switch_.push_back(-1);
    if (names[c] == "time_s") {
      time_column_ = static_cast<int>(c);
      continue;
    }
    if (const auto s = profile.findSensor(names[c])) {
      column_sensor_.back() = *s;
      sensor_seen[*s] = true;
      continue;
    }
    bool is_switch = false;
    for (int f = 0; f < hand::kFingerCount; ++f) {
      if (profile.switchChannels()[f] == names[c]) {
        column_switch_.back() = f;
        is_switch = true;
      }
    }
    if (!is_switch) {
      throw FileError({file, lines_.lineNumber(), {}},
                      "the column '" + names[c] + "' is no sensor or switch of the glove profile '" +
                          profile.name() + "'; is this a recording of another glove?");
    }
  }
  if (time_column_ < 0) throw FileError({file, lines_.lineNumber(), {}}, "expected a column 'time_s'");
  for (int s = 0; s < profile.sensorCount(); ++s) {
    if (!sensor_seen[s]) {
      throw FileError({file, lines_.lineNumber(), {}},
                      "missing the column of the sensor '" + profile.sensors()[s].name + "'");
    }
  }
}

std::optional<GloveSample> CsvGloveSource::next(Duration /*timeout*/) {
  std::string line;
  while (!finished_) {
    if (!lines_.next(line)) {
      finished_ = true;
      return std::nullopt;
    }
    if (line.empty() || line[0] == '#' || line == "\r") continue;
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != column_sensor_.size()) {
      throw FileError(
          {file_, lines_.lineNumber(), {}},
          expectedGot(std::to_string(column_sensor_.size()) + " cells", std::to_string(cells.size())));
    }
    GloveSample sample{Timestamp(), Eigen::VectorXd::Constant(profile_.sensorCount(), std::nan("")), {}};
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> value = parseCell(cells[c]);
      if (!value) {
        throw FileError({file_, lines_.lineNumber(), {}},
                        "column " + std::to_string(c + 1) + ": expected a number, got '" + cells[c] + "'");
      }
      if (static_cast<int>(c) == time_column_) {
        if (!std::isfinite(*value))
          throw FileError({file_, lines_.lineNumber(), {}}, "expected a time in seconds");
        sample.time = Timestamp::fromSeconds(*value);
      } else if (column_sensor_[c] >= 0) {
        sample.raw[column_sensor_[c]] = *value;
      } else if (column_switch_[c] >= 0 && profile_.contactThreshold()) {
        // An effort: NaN is a reading missing, and says nothing of the contact.
        if (!std::isnan(*value)) sample.contact[column_switch_[c]] = *value >= *profile_.contactThreshold();
      } else if (column_switch_[c] >= 0) {
        if (*value != 0.0 && *value != 1.0) {
          throw FileError({file_, lines_.lineNumber(), {}},
                          "column " + std::to_string(c + 1) + ": expected a switch state 0 or 1");
        }
        sample.contact[column_switch_[c]] = *value == 1.0;
      }
    }
    if (counters_.samples > 0 && sample.time < last_time_) {
      throw FileError({file_, lines_.lineNumber(), {}},
                      "the time runs backwards (" + std::to_string(sample.time.seconds()) + " s after " +
                          std::to_string(last_time_.seconds()) + " s)");
    }
    last_time_ = sample.time;
    ++counters_.samples;
    return sample;
  }
  return std::nullopt;
}

CsvGloveWriter::CsvGloveWriter(const std::filesystem::path& file, const GloveProfile& profile)
    : file_(file), profile_(profile), out_(file, std::ios::binary | std::ios::trunc) {
  if (!out_) throw FileError({file, {}, {}}, "cannot create the glove recording");
  out_ << "# Haptic Explorer glove recording; profile " << profile.name() << "\n";
  out_ << "time_s";
  for (const SensorSpec& sensor : profile.sensors()) out_ << "," << sensor.name;
  for (const auto& channel : profile.switchChannels()) {
    if (channel) out_ << "," << *channel;
  }
  out_ << "\n";
  if (!out_) throw FileError({file, {}, {}}, "cannot write the glove recording");
}

void CsvGloveWriter::write(const GloveSample& sample) {
  out_ << fixedText(sample.time.seconds(), 6);
  for (int s = 0; s < sample.raw.size(); ++s) {
    out_ << ",";
    if (!std::isnan(sample.raw[s])) out_ << generalText(sample.raw[s], 10);
  }
  for (int f = 0; f < hand::kFingerCount; ++f) {
    if (profile_.switchChannels()[f]) out_ << "," << (sample.contact[f].value_or(false) ? 1 : 0);
  }
  out_ << "\n";
  if (!out_) throw FileError({file_, {}, {}}, "cannot write the glove recording (is the disk full?)");
}

void CsvGloveWriter::close() {
  out_.flush();
  if (!out_) throw FileError({file_, {}, {}}, "cannot write the glove recording (is the disk full?)");
  out_.close();
}

PoseRecording readPoseRecording(const std::filesystem::path& file, const GloveProfile& profile,
                                const std::string& pose, int* dropped) {
  CsvGloveSource source(file, profile);
  PoseRecording recording{pose, {}};
  int left_out = 0;
  while (const auto sample = source.next(Duration::zero())) {
    bool usable = sample->raw.allFinite();
    for (int s = 0; usable && s < sample->raw.size(); ++s) {
      usable =
          sample->raw[s] >= profile.sensors()[s].raw_min && sample->raw[s] <= profile.sensors()[s].raw_max;
    }
    if (usable) {
      recording.raw.push_back(sample->raw);
    } else {
      ++left_out;
    }
  }
  if (dropped != nullptr) *dropped = left_out;
  if (recording.raw.empty())
    throw FileError({file, {}, {}}, "no complete sample to calibrate the pose '" + pose + "' with");
  return recording;
}

}  // namespace hx::glove
