// SPDX-License-Identifier: MIT
#include "vision/image_files.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <glob.h>
#include <map>
#include <optional>
#include <regex>

#include "core/error.h"

namespace hx::vision {

namespace {

constexpr const char* kWhere = "hx::vision::findImages()";

bool hasWildcard(const std::string& text) { return text.find_first_of("*?[") != std::string::npos; }

bool isListFile(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return (extension == ".txt" || extension == ".lst") && std::filesystem::is_regular_file(file);
}

// The one integer conversion (%d, %04d, %4d) of a printf pattern, with %% as a literal.
const std::regex& patternGrammar() {
  static const std::regex kOneInteger(R"(^[^%]*(%%[^%]*)*%0?\d*d([^%]*(%%[^%]*)*)$)");
  return kOneInteger;
}

std::string formatPattern(const std::string& pattern, long long number) {
  char name[4096];
  std::snprintf(name, sizeof name, pattern.c_str(), static_cast<int>(number));
  return name;
}

// The last run of digits in a file name's stem: left01.jpg -> 1, img_0003_L.png -> 3.
std::optional<long long> numberInName(const std::filesystem::path& file) {
  const std::string stem = file.stem().string();
  const auto last_digit =
      std::find_if(stem.rbegin(), stem.rend(), [](unsigned char c) { return std::isdigit(c); });
  if (last_digit == stem.rend()) return std::nullopt;
  const auto first_digit =
      std::find_if(last_digit, stem.rend(), [](unsigned char c) { return !std::isdigit(c); });
  const std::string digits(first_digit.base(), last_digit.base());
  if (digits.size() > 15) return std::nullopt;
  return std::stoll(digits);
}

std::filesystem::path folderOf(const std::filesystem::path& spec) {
  return spec.has_parent_path() ? spec.parent_path() : std::filesystem::path(".");
}

std::vector<NumberedImage> patternImages(const std::string& spec) {
  const std::filesystem::path pattern(spec);
  const std::string name_pattern = pattern.filename().string();
  if (!std::regex_match(name_pattern, patternGrammar()) ||
      pattern.parent_path().string().find('%') != std::string::npos) {
    throwInvalidArgument(kWhere,
                         "expected a printf pattern with one integer conversion in the file name, such as "
                         "L_%04d.png, got '" +
                             spec + "'");
  }
  const std::filesystem::path folder = folderOf(pattern);
  if (!std::filesystem::is_directory(folder)) {
    throwInvalidArgument(kWhere, "no folder " + folder.string() + " for the images " + spec);
  }
  // Candidates are names with digits where the conversion is; a name is the pattern's image
  // of its number only when printf gives that name back (so L_%04d.png takes L_0012.png and
  // not L_12.png).
  std::vector<NumberedImage> images;
  for (const std::filesystem::directory_entry& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    for (std::size_t at = 0; at < name.size(); ++at) {
      if (!std::isdigit(static_cast<unsigned char>(name[at])) ||
          (at > 0 && std::isdigit(static_cast<unsigned char>(name[at - 1]))))
        continue;
      std::size_t end = at;
      while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
      if (end - at > 9) continue;
      const long long number = std::stoll(name.substr(at, end - at));
      if (formatPattern(name_pattern, number) == name) {
        images.push_back({number, entry.path()});
        break;
      }
    }
  }
  return images;
}

std::vector<NumberedImage> globImages(const std::string& spec) {
  glob_t matches{};
  const int status = ::glob(spec.c_str(), 0, nullptr, &matches);
  std::vector<NumberedImage> images;
  if (status == 0) {
    for (std::size_t i = 0; i < matches.gl_pathc; ++i) {
      const std::filesystem::path file(matches.gl_pathv[i]);
      if (!std::filesystem::is_regular_file(file)) continue;
      const std::optional<long long> number = numberInName(file);
      if (!number) {
        ::globfree(&matches);
        throw FileError({file, {}, {}},
                        "has no number in its name to pair it by (the glob " + spec + " matched it)");
      }
      images.push_back({*number, file});
    }
  }
  ::globfree(&matches);
  return images;
}

std::vector<NumberedImage> listedImages(const std::filesystem::path& list) {
  std::ifstream in(list);
  if (!in) throw FileError({list, {}, {}}, "cannot read the image list");
  std::vector<NumberedImage> images;
  std::string line;
  for (std::int64_t line_number = 1; std::getline(in, line); ++line_number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string name = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    std::filesystem::path file(name);
    if (file.is_relative()) file = folderOf(list) / file;
    if (!std::filesystem::is_regular_file(file)) {
      throw FileError({list, line_number, {}},
                      "the image '" + name + "' does not exist (looked for " + file.string() + ")");
    }
    const std::optional<long long> number = numberInName(file);
    if (!number)
      throw FileError({list, line_number, {}},
                      "the image '" + name + "' has no number in its name to pair it by");
    images.push_back({*number, file});
  }
  return images;
}

// "1 to 14", "3", or "nothing".
std::string numberRange(const std::vector<long long>& numbers) {
  if (numbers.empty()) return "nothing";
  if (numbers.size() == 1) return std::to_string(numbers.front());
  return std::to_string(numbers.front()) + " to " + std::to_string(numbers.back());
}

// "left 15 has no right image", "right 0, 4 and 9 have no left image", "left 0, 1, 2 ... (7) have ...".
std::string unpairedText(const char* side, const char* other, const std::vector<long long>& numbers) {
  std::string text = side;
  const std::size_t shown = std::min<std::size_t>(numbers.size(), 3);
  for (std::size_t i = 0; i < shown; ++i) {
    text += i == 0 ? " " : (i + 1 == numbers.size() ? " and " : ", ");
    text += std::to_string(numbers[i]);
  }
  if (numbers.size() > shown) text += " ... (" + std::to_string(numbers.size()) + " in all)";
  text += numbers.size() == 1 ? " has no " : " have no ";
  return text + other + " image";
}

}  // namespace

ImageSpecKind imageSpecKind(const std::string& spec) {
  const std::filesystem::path path(spec);
  const std::string name = path.filename().string();
  if (name.find('%') != std::string::npos) return ImageSpecKind::kPattern;
  if (hasWildcard(name)) return ImageSpecKind::kGlob;
  if (isListFile(path)) return ImageSpecKind::kList;
  return ImageSpecKind::kNone;
}

ImageFiles findImages(const std::string& spec) {
  ImageFiles found;
  found.spec = spec;
  const char* kind = "";
  switch (imageSpecKind(spec)) {
    case ImageSpecKind::kPattern:
      found.images = patternImages(spec);
      kind = "the pattern";
      break;
    case ImageSpecKind::kGlob:
      found.images = globImages(spec);
      kind = "the glob";
      break;
    case ImageSpecKind::kList:
      found.images = listedImages(spec);
      kind = "the list";
      break;
    case ImageSpecKind::kNone:
      throwInvalidArgument(kWhere,
                           "expected images as a printf pattern (L_%04d.png), a glob ('left*.jpg') or a "
                           "list file (.txt, one image per line), got '" +
                               spec + "'");
  }
  if (found.images.empty()) {
    throwInvalidArgument(kWhere, "no image matches " + std::string(kind) + " '" + spec + "' (in " +
                                     std::filesystem::absolute(folderOf(spec)).lexically_normal().string() +
                                     ")");
  }
  std::sort(found.images.begin(), found.images.end(),
            [](const NumberedImage& a, const NumberedImage& b) { return a.number < b.number; });
  for (std::size_t i = 1; i < found.images.size(); ++i) {
    if (found.images[i].number == found.images[i - 1].number) {
      throw FileError({found.images[i].file, {}, {}},
                      "has the number " + std::to_string(found.images[i].number) + ", like " +
                          found.images[i - 1].file.string() +
                          ": images are paired by number, so each needs its own");
    }
  }
  found.gaps = found.images.back().number - found.images.front().number + 1 -
               static_cast<long long>(found.images.size());
  return found;
}

PairedImages pairImages(const ImageFiles& left, const ImageFiles& right) {
  std::map<long long, ImagePair> by_number;
  for (const NumberedImage& image : left.images) by_number[image.number].left = image.file;
  for (const NumberedImage& image : right.images) by_number[image.number].right = image.file;
  PairedImages paired;
  std::vector<long long> left_only, right_only, complete_numbers;
  for (auto& [number, pair] : by_number) {
    pair.number = number;
    if (pair.right.empty())
      left_only.push_back(number);
    else if (pair.left.empty())
      right_only.push_back(number);
    else
      complete_numbers.push_back(number);
    paired.pairs.push_back(pair);
  }
  const auto numbers = [](const ImageFiles& files) {
    std::vector<long long> out;
    for (const NumberedImage& image : files.images) out.push_back(image.number);
    return out;
  };
  if (complete_numbers.empty()) {
    throwInvalidArgument("hx::vision::pairImages()",
                         "the left and right images do not pair by number: the left ones ('" + left.spec +
                             "') are numbered " + numberRange(numbers(left)) + ", the right ones ('" +
                             right.spec + "') " + numberRange(numbers(right)));
  }
  paired.complete = static_cast<long long>(complete_numbers.size());
  paired.gaps =
      by_number.rbegin()->first - by_number.begin()->first + 1 - static_cast<long long>(by_number.size());
  paired.summary = std::to_string(paired.complete) + (paired.complete == 1 ? " pair" : " pairs") +
                   " numbered " + numberRange(complete_numbers);
  if (paired.gaps > 0)
    paired.summary +=
        ", " + std::to_string(paired.gaps) + (paired.gaps == 1 ? " number" : " numbers") + " missing";
  if (!left_only.empty()) paired.summary += "; " + unpairedText("left", "right", left_only);
  if (!right_only.empty()) paired.summary += "; " + unpairedText("right", "left", right_only);
  return paired;
}

}  // namespace hx::vision
