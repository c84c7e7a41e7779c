// The text-output layer: JSON strings as nlohmann writes and reads them, the number policy
// against printf and strtod in the C locale, UTF-8 validation against RFC 3629's table.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "tcc/support/json_out.h"
#include "tcc/support/number_format.h"
#include "tcc/support/text_escape.h"
#include "tcc/support/utf8.h"

using namespace tcc;  // NOLINT(google-build-using-namespace): test file

TEST_CASE("JSON strings are escaped exactly as nlohmann's dump() escapes them", "[support]") {
  std::string all;
  for (int c = 1; c < 0x80; ++c) all += static_cast<char>(c);
  all += "\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x94\xA9";  // é € 🔩
  for (const std::string& s :
       {std::string(), all, std::string("a\"b\\c/d"), std::string(1, '\0')}) {
    CHECK(JsonQuote(s) == nlohmann::json(s).dump());
    CHECK(nlohmann::json::parse(JsonQuote(s)).get<std::string>() == s);
  }
}

TEST_CASE("invalid UTF-8 becomes U+FFFD instead of an exception", "[support]") {
  std::string bad =
      "a\xFF"
      "b\xC3";  // a stray byte and a truncated sequence
  CHECK(JsonQuote(bad) ==
        "\"a\xEF\xBF\xBD"
        "b\xEF\xBF\xBD\"");
  CHECK(JsonQuote(bad) ==
        nlohmann::json(bad).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  CHECK_NOTHROW(nlohmann::json::parse(JsonQuote(bad)));
}

TEST_CASE("the JSON writer pretty-prints like nlohmann's dump(2)", "[support]") {
  JsonWriter w;
  w.BeginObject();
  w.Key("a");
  w.Number(0.1);
  w.Key("b");
  w.BeginArray();
  w.String("x");
  w.Null();
  w.Bool(true);
  w.EndArray();
  w.Key("c");
  w.BeginObject();
  w.EndObject();
  w.Key("nan");
  w.Number(std::nan(""));
  w.EndObject();
  nlohmann::json j = nlohmann::json::parse(w.str());
  CHECK(w.str() == j.dump(2) + "\n");
  CHECK(j["nan"].is_null());
}

TEST_CASE("numbers are formatted as printf formats them in the C locale", "[support]") {
  const double values[] = {
      0.1,           -31.1,     1e-6,   123456789012345678.0,  0.060000000000000005, 1.0 / 3,
      6.02214076e23, -2.5e-300, 5e-324, 1.7976931348623157e308};
  for (double v : values) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    CHECK(FormatDouble(v) == buf);
    std::snprintf(buf, sizeof buf, "%.9g", v);
    CHECK(FormatSignificant(v, 9) == buf);
    std::snprintf(buf, sizeof buf, "%.3f", v);
    CHECK(FormatFixed(v, 3) == buf);
    double back = 0;
    REQUIRE(ParseDecimal(ShortestDouble(v), &back));
    CHECK(back == v);
  }
  CHECK(FormatDouble(-0.0) == "0");
  CHECK(FormatDouble(HUGE_VAL) == "inf");
  CHECK(FormatFixed(-HUGE_VAL, 2) == "-inf");
  CHECK(FormatSignificant(std::nan(""), 4) == "nan");
}

TEST_CASE("decimal numbers are read as strtod reads them, and nothing else", "[support]") {
  for (const char* text : {"0", "-0", "+1.5", "1e5", "1E-5", "0.000123", "123456789.125e-3",
                           "1e400", "-1e400", "1e-400", "0.5e-330"}) {
    double v = 1;
    INFO(text);
    REQUIRE(ParseDecimal(text, &v));
    double expected = std::strtod(text, nullptr);
    CHECK(std::signbit(v) == std::signbit(expected));
    CHECK((v == expected || (std::isinf(v) && std::isinf(expected))));
  }
  double v;
  for (const char* text : {"", "+", "0x10", "inf", "nan", " 1", "1 ", "1,5", "1e", "--1"}) {
    INFO(text);
    CHECK_FALSE(ParseDecimal(text, &v));
  }
}

TEST_CASE("UTF-8 validation follows RFC 3629", "[support]") {
  CHECK(FirstInvalidUtf8("plain ASCII") == std::string_view::npos);
  CHECK(FirstInvalidUtf8("\xC3\xA9\xE2\x82\xAC\xF0\x9F\x94\xA9\xF4\x8F\xBF\xBF") ==
        std::string_view::npos);
  CHECK(FirstInvalidUtf8("ab\xFF") == 2);
  // Past and inside the eight-byte ASCII steps.
  CHECK(FirstInvalidUtf8("01234567\xFF") == 8);
  CHECK(FirstInvalidUtf8("0123456789abcd\xFFxxxxxxxx") == 14);
  CHECK(FirstInvalidUtf8("01234567\xC3\xA9 89abcdef\xC3") == 19);
  CHECK(FirstInvalidUtf8("\xC0\xAF") == 0);          // overlong '/'
  CHECK(FirstInvalidUtf8("\xE0\x80\xAF") == 0);      // overlong
  CHECK(FirstInvalidUtf8("x\xED\xA0\x80") == 1);     // a surrogate
  CHECK(FirstInvalidUtf8("\xF4\x90\x80\x80") == 0);  // above U+10FFFF
  CHECK(FirstInvalidUtf8("\xE2\x82") == 0);          // truncated
  CHECK(FirstInvalidUtf8("\x80") == 0);              // a lone continuation byte
  CHECK(ReplaceInvalidUtf8("a\xFF\xC3\xA9\x80", '?') == "a?\xC3\xA9?");
}

TEST_CASE("code-point columns count characters, not bytes", "[support]") {
  std::string_view line = "  w\xC3\xBCr: {fixd: 1}";  // "  wür: {fixd: 1}"
  CHECK(CodePointColumn(line, 1) == 1);
  CHECK(CodePointColumn(line, 4) == 4);                                        // the ü
  CHECK(CodePointColumn(line, 6) == 5);                                        // the r
  CHECK(CodePointColumn(line, 10) == 9);                                       // the f of fixd
  CHECK(CodePointColumn(line, static_cast<uint32_t>(line.size()) + 3) == 19);  // 2 past the end
}

TEST_CASE("XML and DOT escaping", "[support]") {
  CHECK(XmlEscape("a<b & \"c\">") == "a&lt;b &amp; &quot;c&quot;&gt;");
  CHECK(XmlEscape("tab\tok\x01") == "tab\tok\xEF\xBF\xBD");
  CHECK(DotQuote("say \"hi\"\\\nnext") == "\"say \\\"hi\\\"\\\\\\nnext\"");
}
