// SPDX-License-Identifier: MIT
/// @file Images as people have them: named by a printf pattern (`L_%04d.png`), a glob
/// (`'left*.jpg'`) or a list file (one image per line), numbered by the digits in their names
/// from wherever the numbering starts, with gaps, and paired left to right by number.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hx::vision {

enum class ImageSpecKind {
  kPattern,  ///< one printf integer conversion in the file name: L_%04d.png
  kGlob,     ///< shell wildcards (* ? [...]) in the file name: left*.jpg
  kList,     ///< an existing .txt or .lst file naming one image per line
  kNone,     ///< none of these (a video file, a device)
};

ImageSpecKind imageSpecKind(const std::string& spec);

struct NumberedImage {
  long long number = 0;
  std::filesystem::path file;
};

/// The images one spec names, in the order of their numbers (left2 before left10).
struct ImageFiles {
  std::string spec;
  std::vector<NumberedImage> images;
  long long gaps = 0;  ///< numbers missing between the first image and the last
};

/// Finds the images `spec` names. A pattern's number is its conversion; a glob's or a list's
/// is the last run of digits in the file name. A list's relative names are relative to the
/// list's folder; blank lines and lines starting with '#' are skipped.
/// @throws FileError when a list names a file that does not exist or one without a number,
///   or two images have the same number; std::invalid_argument when a pattern has no single
///   integer conversion in its file name, when `spec` is of none of the kinds, or when it
///   matches no image (naming the folder searched).
ImageFiles findImages(const std::string& spec);

/// One number's pair; a side without an image of that number is empty.
struct ImagePair {
  long long number = 0;
  std::filesystem::path left, right;
};

struct PairedImages {
  std::vector<ImagePair> pairs;  ///< every number either side has, in order
  long long complete = 0;        ///< pairs with both images
  long long gaps = 0;            ///< numbers between the first and the last that neither side has
  /// For a person: "13 pairs numbered 1 to 14, 1 number missing; left 15 has no right image".
  std::string summary;
};

/// Pairs left and right images by number.
/// @throws std::invalid_argument when no number has both images, naming both sides' numbers.
PairedImages pairImages(const ImageFiles& left, const ImageFiles& right);

}  // namespace hx::vision
