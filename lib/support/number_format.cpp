#include "tcc/support/number_format.h"

#include <charconv>
#include <cmath>

namespace tcc {

namespace {

std::string NonFinite(double value) {
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

std::string ToChars(double value, std::chars_format format, int precision) {
  // Large enough for "%.*f" of 1e308 with 30 decimals.
  char buf[400];
  auto r = std::to_chars(buf, buf + sizeof buf, value, format, precision);
  return std::string(buf, r.ptr);
}

// The decimal exponent of a well-formed number's leading digit, plus one ("123" 3, "0.01" -1).
long DecimalMagnitude(std::string_view s) {
  size_t i = s[0] == '-' ? 1 : 0;
  long magnitude = 0;
  bool seen_digit = false;  // a nonzero digit
  for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
    if (s[i] != '0') seen_digit = true;
    if (seen_digit) ++magnitude;
  }
  if (i < s.size() && s[i] == '.') {
    for (++i; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i) {
      if (seen_digit) continue;
      if (s[i] != '0')
        seen_digit = true;
      else
        --magnitude;
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    long exponent = 0;
    std::string_view e = s.substr(i + 1);
    if (!e.empty() && e[0] == '+') e.remove_prefix(1);
    auto r = std::from_chars(e.data(), e.data() + e.size(), exponent);
    if (r.ec == std::errc::result_out_of_range) exponent = e[0] == '-' ? -100000 : 100000;
    magnitude += exponent;
  }
  return magnitude;
}

}  // namespace

std::string FormatDouble(double value) {
  if (!std::isfinite(value)) return NonFinite(value);
  if (value == 0) return "0";  // also folds -0, so that outputs do not flicker
  return ToChars(value, std::chars_format::general, 15);
}

std::string FormatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return NonFinite(value);
  return ToChars(value, std::chars_format::fixed, decimals);
}

namespace {
std::string MmNumber(double metres) {
  return FormatSignificant(TidyNumber(std::round(metres * 1e4) / 10), 7);
}
}  // namespace

std::string LengthMm(double metres) { return MmNumber(metres) + " mm"; }

std::string PointMm(double x, double y, double z) {
  return "[" + MmNumber(x) + ", " + MmNumber(y) + ", " + MmNumber(z) + "] mm";
}

std::string FormatSignificant(double value, int digits) {
  if (!std::isfinite(value)) return NonFinite(value);
  return ToChars(value, std::chars_format::general, digits);
}

std::string ShortestDouble(double value) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, r.ptr);
}

double TidyNumber(double value) {
  if (std::abs(value) < 1e-12) return 0;
  double rounded = value;
  ParseDecimal(FormatDouble(value), &rounded);
  return rounded;
}

bool ParseDecimal(std::string_view s, double* value) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);  // from_chars takes '-' only
  if (s.empty()) return false;
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || c == '-' || c == '.' || c == 'e' || c == 'E' || c == '+')) {
      return false;
    }
  }
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), *value);
  if (p != s.data() + s.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves the value alone; strtod gives ±HUGE_VAL on overflow, ±0 on underflow.
    bool negative = s[0] == '-';
    *value = DecimalMagnitude(s) > 0 ? (negative ? -HUGE_VAL : HUGE_VAL) : (negative ? -0.0 : 0.0);
    return true;
  }
  return ec == std::errc();
}

}  // namespace tcc
