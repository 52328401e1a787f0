// SPDX-License-Identifier: MIT
#include "record/frame_codec.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <zstd.h>

#include "core/error.h"

namespace hx::record {

namespace {

constexpr std::array<unsigned char, 4> kMagic{'H', 'X', 'Z', '1'};
constexpr std::size_t kHeaderBytes = 12;
// Zstandard's quickest level with its entropy stage; the residuals of noise gain nothing from
// a longer search (level 3 is four times slower and no smaller).
constexpr int kLevel = 1;

void putU32(unsigned char* out, std::uint32_t value) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<unsigned char>(value >> (8 * i));
}

std::uint32_t getU32(const unsigned char* in) {
  std::uint32_t value = 0;
  for (int i = 0; i < 4; ++i) value |= static_cast<std::uint32_t>(in[i]) << (8 * i);
  return value;
}

// The prediction of a byte: the mean of its left and upper neighbours in its channel, as
// PNG's "average" filter (a missing neighbour counts as zero).
inline unsigned char predicted(const unsigned char* row, const unsigned char* up, int x) {
  const int left = x >= 3 ? row[x - 3] : 0, above = up != nullptr ? up[x] : 0;
  return static_cast<unsigned char>((left + above) >> 1);
}

}  // namespace

std::vector<unsigned char> encodeFrameImage(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3)
    throwInvalidArgument("hx::record::encodeFrameImage()", "expected an 8-bit BGR image");
  const int stride = bgr.cols * 3;
  const std::size_t raw_bytes = static_cast<std::size_t>(stride) * static_cast<std::size_t>(bgr.rows);
  std::vector<unsigned char> residuals(raw_bytes);
  for (int y = 0; y < bgr.rows; ++y) {
    const unsigned char* row = bgr.ptr<unsigned char>(y);
    const unsigned char* up = y > 0 ? bgr.ptr<unsigned char>(y - 1) : nullptr;
    unsigned char* out = residuals.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(stride);
    for (int x = 0; x < stride; ++x) out[x] = static_cast<unsigned char>(row[x] - predicted(row, up, x));
  }
  std::vector<unsigned char> bytes(kHeaderBytes + ZSTD_compressBound(raw_bytes));
  std::memcpy(bytes.data(), kMagic.data(), kMagic.size());
  putU32(bytes.data() + 4, static_cast<std::uint32_t>(bgr.cols));
  putU32(bytes.data() + 8, static_cast<std::uint32_t>(bgr.rows));
  const std::size_t packed = ZSTD_compress(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes,
                                           residuals.data(), raw_bytes, kLevel);
  if (ZSTD_isError(packed) != 0)
    throwInvalidArgument("hx::record::encodeFrameImage()", ZSTD_getErrorName(packed));
  bytes.resize(kHeaderBytes + packed);
  return bytes;
}

bool isFrameImage(const std::vector<unsigned char>& bytes) {
  return bytes.size() >= kHeaderBytes && std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) == 0;
}

cv::Mat decodeFrameImage(const std::vector<unsigned char>& bytes) {
  const char* where = "hx::record::decodeFrameImage()";
  if (!isFrameImage(bytes)) throwInvalidArgument(where, "expected an image beginning 'HXZ1'");
  const std::uint32_t width = getU32(bytes.data() + 4), height = getU32(bytes.data() + 8);
  if (width == 0 || height == 0 || width > 1U << 15 || height > 1U << 15) {
    throwInvalidArgument(where, "expected an image of 1 to 32768 pixels a side, got " +
                                    std::to_string(width) + " x " + std::to_string(height));
  }
  const std::size_t raw_bytes = std::size_t{width} * height * 3;
  const unsigned long long content =
      ZSTD_getFrameContentSize(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes);
  if (content != raw_bytes) {
    throwInvalidArgument(
        where, expectedGot(std::to_string(raw_bytes) + " bytes of " + std::to_string(width) + " x " +
                               std::to_string(height) + " pixels",
                           content == ZSTD_CONTENTSIZE_ERROR ? std::string("no Zstandard frame")
                                                             : std::to_string(content)));
  }
  cv::Mat bgr(static_cast<int>(height), static_cast<int>(width), CV_8UC3);
  const std::size_t unpacked =
      ZSTD_decompress(bgr.data, raw_bytes, bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes);
  if (ZSTD_isError(unpacked) != 0 || unpacked != raw_bytes) {
    throwInvalidArgument(where,
                         std::string("a torn Zstandard frame: ") +
                             (ZSTD_isError(unpacked) != 0 ? ZSTD_getErrorName(unpacked) : "too short"));
  }
  const int stride = bgr.cols * 3;
  for (int y = 0; y < bgr.rows; ++y) {
    unsigned char* row = bgr.ptr<unsigned char>(y);
    const unsigned char* up = y > 0 ? bgr.ptr<unsigned char>(y - 1) : nullptr;
    for (int x = 0; x < stride; ++x) row[x] = static_cast<unsigned char>(row[x] + predicted(row, up, x));
  }
  return bgr;
}

}  // namespace hx::record
