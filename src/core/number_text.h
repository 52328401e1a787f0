// SPDX-License-Identifier: MIT
/// @file Numbers as files hold them: a point before the decimals in every locale.
///
/// A Qt application sets the C library's numeric locale from the environment, and under
/// de_DE `snprintf("%f")` writes "74,012025", which no reader (ours included) takes. These
/// use std::to_chars and std::from_chars, which never look at the locale.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hx {

/// `value` with `decimals` digits after the point, as printf's "%.<decimals>f".
std::string fixedText(double value, int decimals);
/// `value` with at most `digits` significant digits, as printf's "%.<digits>g".
std::string generalText(double value, int digits);
/// The shortest text that reads back to exactly `value`.
std::string exactText(double value);
/// The whole of `text` as a number ("nan" and "inf" included), or nothing.
std::optional<double> parseNumber(std::string_view text);

}  // namespace hx
