#pragma once

#include <string>

namespace hypark {

// The one way hypark turns a double into text: in messages, files, tables and
// pictures alike. Always the C locale, never "-0" (a value that rounds to zero
// prints without its sign), non-finite values as "nan", "inf", "-inf".

/// The shortest text that reads back as the same double: "0.1", "12.5", "1e-05".
/// For messages that quote a value and for flags handed to another process.
std::string shortestNumber(double v);

/// `decimals` digits after the point: "3.10", "-2.0". For tables and reports.
std::string fixedNumber(double v, int decimals);

/// Rounded to `decimals` digits, then the shortest fixed-point text without an
/// exponent ("0.0001", "12.5"): for files another tool parses (SUMO's XML).
std::string roundedNumber(double v, int decimals);

}  // namespace hypark
