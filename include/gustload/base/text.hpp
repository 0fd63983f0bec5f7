// Text helpers shared by every reader of user text: trimming, ASCII case folding and the one
// number syntax of gustload's text inputs (wind specs, CSV fields, stations, windows, TOML
// values given as text); and the one sanitiser of user text that reaches a generated file:
//   * names, titles and labels may hold no control character (U+0000..U+001F, U+007F): refused
//     where they are read (require_no_control_characters), so that none can end a line of a
//     CSV header, a '#' comment line or a gnuplot script;
//   * a CSV field is written by RFC 4180 (csv_field): quoted when it holds a comma, a double
//     quote, CR or LF, its double quotes doubled;
//   * other text on a '#' comment line (a file path, a wind spec) has its control characters
//     written as escapes (one_line), so that the comment stays one line.
// gnuplot strings are quoted by the figures (gnuplot_string, src/output/gnuplot_process.hpp), which
// refuse a control character.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace gustload {

/// s without leading and trailing ASCII white space (std::isspace in the C locale).
std::string_view trim(std::string_view s);

/// s without leading spaces and tabs and without trailing spaces, tabs and a carriage return: the
/// padding of a CSV field (a CRLF line's last field ends in a carriage return).
std::string_view trim_field(std::string_view s);

/// s with ASCII letters in lower case (other bytes as they are).
std::string ascii_lower(std::string_view s);
/// ascii_lower(a) == ascii_lower(b), without the copies: names compared ignoring case (columns,
/// directives).
bool ascii_iequals(std::string_view a, std::string_view b);

/// Parses a whole string as a finite double: the one number syntax of gustload's text inputs
/// (std::from_chars's decimal form with one optional sign, '+' or '-'; padding as trim_field
/// removes it allowed). nullopt otherwise. Checked against a reference grammar by
/// fuzz/station_channel_window_fuzz.cpp.
std::optional<double> parse_finite_double(std::string_view text);

/// The offset of text's first control character (a byte 0x00..0x1F or 0x7F), or npos.
std::size_t find_control_character(std::string_view text);

/// InputError "WHAT contains a control character (0x0a at byte 3): ..." when text holds one;
/// `what` names where the text comes from (file, line and key, or the option).
void require_no_control_characters(std::string_view text, std::string_view what);

/// text as one CSV field (RFC 4180): as it is, or in double quotes with its double quotes
/// doubled when it holds a comma, a double quote, CR or LF.
std::string csv_field(std::string_view text);

/// The one rule for times on a grid t_k = t0 + k h (docs/cli.md, Numbers a person reads):
///   * human text prints them with fixed decimals (cli::time_text in apps/text_table.hpp), as
///     many as h needs and t0 too when it is a short decimal (time_decimals: 0.02 s: 2; 1e-4 s:
///     4; at most 9): "31.20". A start that is not one (0.025974739206308477 s, a time offset's)
///     adds none: the time is then rounded to h's decimals;
///   * CSV files print grid_time(t_k, grid_time_decimals(h, t0)) in shortest round-trip
///     form: t0 + k h rounded to the decimals of h and t0, as the nearest double, "0.7" and
///     "206.14", where the double sum t0 + k h prints "0.7000000000000001" and
///     "206.14000000000001" (the two differ by the rounding of that sum: the decimal is the grid's
///     exact time). When h or t0 is not a short decimal (1/3 s), the computed double as it is.
///     JSON keeps the computed doubles, as Python returns them.
inline constexpr int kMaxTimeDecimals = 9;
/// The decimals x needs as a short decimal (65.21: 2), at most kMaxTimeDecimals.
int decimal_places(double x);
int time_decimals(double dt_s, double t0_s = 0);
/// The decimals of h and t0 when both are short decimals; kMaxTimeDecimals otherwise.
int grid_time_decimals(double dt_s, double t0_s);
/// t rounded to `decimals` as the nearest double; t itself for decimals >= kMaxTimeDecimals.
double grid_time(double t_s, int decimals);

/// text with every control character written as an escape (`\n`, `\r`, `\t`, else `\xHH`):
/// for a line that must stay one line, such as a '#' comment line naming a file.
std::string one_line(std::string_view text);

}  // namespace gustload
