// base/text.hpp: case folding (ascii_iequals against the comparison of ascii_lower copies, over
// every pair of bytes), and the sanitiser of user text in generated files: control characters
// found and refused with their byte, CSV fields quoted by RFC 4180 (checked against the RFC's own
// rules, section 2, items 5-7), and comment text kept on one line.
#include "gustload/base/text.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "cli_support.hpp"

namespace gustload {
namespace {

using testing::error_of;

TEST(Text, ControlCharactersAreEveryC0ByteAndDelete) {
  for (int c = 0; c < 256; ++c) {
    const std::string text = std::string("ab") + static_cast<char>(c);
    const bool control = c < 0x20 || c == 0x7f;
    EXPECT_EQ(find_control_character(text), control ? 2u : std::string_view::npos) << c;
  }
  EXPECT_EQ(find_control_character(""), std::string_view::npos);
  // UTF-8 text (bytes >= 0x80) is not a control character: "θ₀".
  EXPECT_EQ(find_control_character("\xce\xb8\xe2\x82\x80"), std::string_view::npos);
}

TEST(Text, ATextWithAControlCharacterIsRefusedNamingWhereItComesFrom) {
  EXPECT_EQ(error_of([] { require_no_control_characters("fine, 'quoted' \"text\"", "--title"); }),
            "");
  const std::string m =
      error_of([] { require_no_control_characters("x\nsystem \"touch F\"", "--title"); });
  EXPECT_EQ(m.rfind("--title contains a control character (0x0a at byte 2)", 0), 0u) << m;
  EXPECT_NE(error_of([] {
              require_no_control_characters(std::string("a\0b", 3), "name");
            }).find("(0x00 at byte 2)"),
            std::string::npos);
}

TEST(Text, CsvFieldsAreQuotedByRfc4180) {
  // RFC 4180 section 2: fields with commas, double quotes or line breaks are enclosed in double
  // quotes (items 5 and 6), and a double quote inside is escaped by another one (item 7).
  EXPECT_EQ(csv_field("dn_m1_fwd [g]"), "dn_m1_fwd [g]");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv_field("semi;colon 'single'"), "semi;colon 'single'");
}

TEST(Text, OneLineEscapesEveryControlCharacter) {
  EXPECT_EQ(one_line("file:w.csv"), "file:w.csv");
  EXPECT_EQ(one_line("a\nb\rc\td"), "a\\nb\\rc\\td");
  EXPECT_EQ(one_line(std::string("\x1b[0m\x7f", 5)), "\\x1b[0m\\x7f");
  EXPECT_EQ(one_line(std::string("nul\0", 4)), "nul\\x00");
  for (int c = 0; c < 256; ++c) {  // the result never holds a control character
    EXPECT_EQ(find_control_character(one_line(std::string(1, static_cast<char>(c)))),
              std::string_view::npos)
        << c;
  }
}

TEST(Text, AsciiIequalsIsTheComparisonOfLowerCaseCopies) {
  int equal_pairs = 0;
  for (int x = 0; x < 256; ++x) {
    for (int y = 0; y < 256; ++y) {
      const std::string a{'w', static_cast<char>(x)}, b{'W', static_cast<char>(y)};
      const bool expected = ascii_lower(a) == ascii_lower(b);
      ASSERT_EQ(ascii_iequals(a, b), expected) << x << ", " << y;
      equal_pairs += expected;
    }
  }
  // 256 pairs x == y, and 26 x 2 pairs of a letter in both cases.
  EXPECT_EQ(equal_pairs, 256 + 52);
  EXPECT_TRUE(ascii_iequals("WG Positive", "wg positive"));
  EXPECT_FALSE(ascii_iequals("wg", "wg "));
  EXPECT_TRUE(ascii_iequals("", ""));
}

// Issue 25: the times of a grid as files print them (docs/cli.md, Numbers a person reads).
TEST(Text, GridTimesAreTheGridsDecimalsAsTheNearestDouble) {
  // 7 x 0.1 and 20614 x 0.01 are not the decimals 0.7 and 206.14 in doubles.
  ASSERT_NE(7 * 0.1, 0.7);
  ASSERT_NE(20614 * 0.01, 206.14);
  EXPECT_EQ(grid_time(7 * 0.1, grid_time_decimals(0.1, 0)), 0.7);
  EXPECT_EQ(grid_time(20614 * 0.01, grid_time_decimals(0.01, 0)), 206.14);
  EXPECT_EQ(grid_time(0.005 + 3 * 0.01, grid_time_decimals(0.01, 0.005)), 0.035);
  // A step or start that is no short decimal: the computed double, unchanged.
  EXPECT_EQ(grid_time_decimals(1.0 / 3, 0), kMaxTimeDecimals);
  EXPECT_EQ(grid_time(7.0 / 3, grid_time_decimals(1.0 / 3, 0)), 7.0 / 3);
  const double start = 0.025974739206308477;
  EXPECT_EQ(grid_time(start + 0.02, grid_time_decimals(0.02, start)), start + 0.02);
  // Human text: that start adds no decimals (time_text rounds to h's).
  EXPECT_EQ(time_decimals(0.02, start), 2);
  EXPECT_EQ(time_decimals(0.02, 0.005), 3);
  EXPECT_EQ(time_decimals(1e-4), 4);
}

}  // namespace
}  // namespace gustload
