#include "number_text.h"

#include <cmath>

#include "tcc/support/number_format.h"

namespace tcc::emit {

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n'))
    s.remove_suffix(1);
  return s;
}

bool ParseOne(std::string_view s, double* out) {
  s = Trim(s);
  if (s.empty() || s.size() > 64) return false;
  double v;
  if (!ParseDecimal(s, &v) || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

}  // namespace

std::optional<NumberText> ParseNumberText(std::string_view text) {
  NumberText out;
  std::string_view t = Trim(text);
  if (!t.empty() && t.front() == '[' && t.back() == ']') {
    out.bracketed = true;
    t = t.substr(1, t.size() - 2);
    if (Trim(t).empty()) return out;
    size_t pos = 0;
    while (true) {
      size_t comma = t.find(',', pos);
      std::string_view item =
          t.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
      double v;
      if (!ParseOne(item, &v)) return std::nullopt;
      out.tokens.emplace_back(Trim(item));
      out.values.push_back(v);
      if (comma == std::string_view::npos) break;
      pos = comma + 1;
    }
    return out;
  }
  double v;
  if (!ParseOne(t, &v)) return std::nullopt;
  out.tokens.emplace_back(t);
  out.values.push_back(v);
  return out;
}

double Tidy(double v) {
  if (!std::isfinite(v)) return v;
  double r = std::round(v * 1e9) / 1e9;
  return r == 0 ? 0.0 : r;
}

}  // namespace tcc::emit
