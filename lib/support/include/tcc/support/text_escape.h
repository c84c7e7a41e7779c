// Escaping for the markup tcc writes besides JSON: XML (SVG, HTML reports) and Graphviz DOT.
#pragma once

#include <string>
#include <string_view>

namespace tcc {

/// Text or attribute content for XML 1.0 and HTML: `& < > "` as entities. Control characters
/// that XML 1.0 forbids (all below U+0020 but tab, newline and carriage return) become U+FFFD.
std::string XmlEscape(std::string_view s);

/// A DOT quoted string (an ID or a label): `"` and `\` escaped, each newline written as `\n`,
/// which Graphviz draws as a centred line break.
std::string DotQuote(std::string_view s);

}  // namespace tcc
