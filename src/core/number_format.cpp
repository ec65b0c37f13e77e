#include "core/number_format.h"

#include <charconv>
#include <cmath>

namespace hypark {

namespace {

std::string nonFinite(double v) { return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"); }

// "-0.00" and "-0" carry a sign that the value no longer has.
std::string withoutNegativeZero(std::string s) {
  if (!s.empty() && s.front() == '-' && s.find_first_of("123456789") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace

std::string shortestNumber(double v) {
  if (!std::isfinite(v)) return nonFinite(v);
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v + 0.0);
  return withoutNegativeZero(std::string(buf, r.ptr));
}

std::string fixedNumber(double v, int decimals) {
  if (!std::isfinite(v)) return nonFinite(v);
  char buf[400];  // 1e308 in fixed notation has 309 digits
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return withoutNegativeZero(std::string(buf, r.ptr));
}

std::string roundedNumber(double v, int decimals) {
  if (!std::isfinite(v)) return nonFinite(v);
  const double scale = std::pow(10.0, decimals);
  char buf[400];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::round(v * scale) / scale + 0.0, std::chars_format::fixed);
  return withoutNegativeZero(std::string(buf, r.ptr));
}

}  // namespace hypark
