// SPDX-License-Identifier: MIT
/// @file Glove recordings as CSV: a header `time_s,<sensor>...,<switch channel>...` and one
/// row per sample. Other tools (spreadsheets, pandas) open them as they are.
#pragma once

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "core/line_reader.h"
#include "glove/calibration.h"
#include "glove/glove_source.h"

namespace hx::glove {

/// Reads a recording. The header must name `time_s` and every sensor of the profile (in any
/// order); switch channels are optional; any other column is an error (it usually means the
/// wrong profile). Empty cells and `nan` read as NaN (the validator flags them).
class CsvGloveSource final : public GloveSource {
 public:
  /// @throws hx::FileError naming the file and line when it cannot be read or the header
  ///   does not fit the profile.
  CsvGloveSource(const std::filesystem::path& file, const GloveProfile& profile);
  /// @throws hx::FileError at a malformed row: a file is data at rest, so a bad row is an error
  ///   of the file, not a dropped packet.
  std::optional<GloveSample> next(Duration timeout) override;
  bool finished() const override { return finished_; }
  const GloveProfile& profile() const override { return profile_; }
  std::string description() const override { return "recording " + file_.string(); }
  const SourceCounters& counters() const override { return counters_; }

 private:
  std::filesystem::path file_;
  const GloveProfile& profile_;
  LineReader lines_;
  std::vector<int> column_sensor_;  // per column: sensor index, or -1
  std::vector<int> column_switch_;  // per column: finger index, or -1
  int time_column_ = -1;
  Timestamp last_time_;
  bool finished_ = false;
  SourceCounters counters_;
};

/// Writes a recording sample by sample; `close()` flushes and reports a failed write
/// (a full disk) as an error instead of losing it silently.
class CsvGloveWriter {
 public:
  /// @throws hx::FileError when the file cannot be created.
  CsvGloveWriter(const std::filesystem::path& file, const GloveProfile& profile);
  /// @throws hx::FileError when the write fails.
  void write(const GloveSample& sample);
  void close();

 private:
  std::filesystem::path file_;
  const GloveProfile& profile_;
  std::ofstream out_;
};

/// All samples of a recording as one pose recording, for calibration. Rows with a NaN or a
/// value outside a sensor's raw range are left out (and counted in `dropped`).
/// @throws hx::FileError as CsvGloveSource, or when no usable row remains.
PoseRecording readPoseRecording(const std::filesystem::path& file, const GloveProfile& profile,
                                const std::string& pose, int* dropped = nullptr);

}  // namespace hx::glove
