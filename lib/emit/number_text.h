// The numbers of constant expression texts ("0.013", "[0.4, 0.2, 0.872, 0, 0, -90]") as
// written, for writers that keep imported numbers exactly. Private to lib/emit.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tcc::emit {

struct NumberText {
  std::vector<std::string> tokens;  // each a finite number as written
  std::vector<double> values;
  bool bracketed = false;  // "[...]" rather than one number
};

/// Splits a plain number or a bracketed, comma-separated list of plain numbers; nullopt for
/// anything else (names, operators, units).
std::optional<NumberText> ParseNumberText(std::string_view text);

/// Rounds to 1e-9 (nanometres for lengths), so that differences like 0.0611 - 0.061 print
/// as 0.0001; -0 becomes 0.
double Tidy(double v);

}  // namespace tcc::emit
