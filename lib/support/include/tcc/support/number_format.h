// tcc's one number policy, for every output and every number read from text: std::to_chars
// and std::from_chars, which never look at the locale (printf and strtod do).
#pragma once

#include <string>
#include <string_view>

namespace tcc {

/// The float format of every tcc output: 15 significant digits, trailing zeros dropped ("0.1",
/// "1e-06", "-31.1"), -0 as "0"; "nan", "inf", "-inf" for non-finite values. 15 digits bring
/// every decimal a user writes back as written and hide arithmetic noise (0.05 + 0.01).
std::string FormatDouble(double value);

/// A fixed number of decimals (printf's "%.*f"); "nan", "inf", "-inf" for non-finite values.
std::string FormatFixed(double value, int decimals);

/// \p digits significant digits (printf's "%.*g"), for measured values in messages.
std::string FormatSignificant(double value, int digits);

/// A length in metres as messages give it in millimetres, to 0.1 µm: "12.3 mm"; and a point
/// the same way: "[0, 300, 87] mm".
std::string LengthMm(double metres);
std::string PointMm(double x, double y, double z);

/// The shortest text that reads back as exactly \p value ("0.1", "-90", "1e-06").
std::string ShortestDouble(double value);

/// \p value as the outputs show it, read back: rounded to FormatDouble's 15 digits, with -0
/// and noise below 1e-12 as 0. Values computed from it then agree with what was printed.
double TidyNumber(double value);

/// Reads a decimal number as JSON and YAML write it: an optional sign, digits, an optional
/// fraction and exponent. No hexadecimal, no "inf", no surrounding space. Out-of-range
/// magnitudes become ±HUGE_VAL (and still return true), as strtod does.
bool ParseDecimal(std::string_view text, double* value);

}  // namespace tcc
