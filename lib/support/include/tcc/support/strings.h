// Small text utilities shared by every stage.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tcc/support/number_format.h"  // the number policy, used with these everywhere

namespace tcc {

/// Edit distance with adjacent transpositions (for did-you-mean suggestions).
size_t EditDistance(std::string_view a, std::string_view b);

/// The candidate closest to \p word when it is close enough to be a plausible typo, else "".
std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates);

/// Quotes for messages: 'name'.
std::string Quote(std::string_view s);

/// Joins with \p sep.
std::string Join(const std::vector<std::string>& parts, std::string_view sep);

bool IsIdentifier(std::string_view s);

/// "a length", "an angle".
std::string WithArticle(std::string_view noun);

/// "1 task", "2 tasks": \p n and the noun, plural (an appended s) unless n is 1.
std::string Counted(size_t n, std::string_view noun);

}  // namespace tcc
