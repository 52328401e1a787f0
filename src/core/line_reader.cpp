// SPDX-License-Identifier: MIT
#include "core/line_reader.h"

#include "core/error.h"

namespace hx {

LineReader::LineReader(const std::filesystem::path& file, const std::string& what_it_is,
                       std::size_t max_length)
    : file_(file), in_(file, std::ios::binary), max_length_(max_length) {
  if (!in_) throw FileError({file, {}, {}}, "cannot open " + what_it_is);
}

bool LineReader::next(std::string& line) {
  line.clear();
  char c = 0;
  bool any = false;
  while (in_.get(c)) {
    any = true;
    if (c == '\n') break;
    if (line.size() >= max_length_) {
      throw FileError({file_, line_number_ + 1, {}},
                      "a line longer than " + std::to_string(max_length_) + " bytes");
    }
    line.push_back(c);
  }
  if (any) ++line_number_;
  return any;
}

}  // namespace hx
