// SPDX-License-Identifier: MIT
#include "core/number_text.h"

#include <charconv>
#include <system_error>

namespace hx {

namespace {

template <typename... Format>
std::string toChars(double value, Format... format) {
  char text[400];  // "%.6f" of the largest double has 309 digits before the point
  const auto [end, error] = std::to_chars(text, text + sizeof text, value, format...);
  return error == std::errc() ? std::string(text, end) : std::string("nan");
}

}  // namespace

std::string fixedText(double value, int decimals) {
  return toChars(value, std::chars_format::fixed, decimals);
}

std::string generalText(double value, int digits) {
  return toChars(value, std::chars_format::general, digits);
}

std::string exactText(double value) { return toChars(value); }

std::optional<double> parseNumber(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace hx
