// SPDX-License-Identifier: MIT
/// @file A text file read line by line for a parser that names the line of what it refuses.
#pragma once

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>

namespace hx {

class LineReader {
 public:
  /// @throws FileError naming `file` and `what_it_is` ("the glove recording") when it cannot
  ///   be opened.
  LineReader(const std::filesystem::path& file, const std::string& what_it_is, std::size_t max_length);
  /// The next line, without its '\n'; false at the end of the file.
  /// @throws FileError naming the line when it is longer than `max_length` bytes: a file
  ///   without line ends is refused, not held in memory.
  bool next(std::string& line);
  /// The line last read (1-based); 0 before the first.
  long long lineNumber() const { return line_number_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::size_t max_length_;
  long long line_number_ = 0;
};

}  // namespace hx
