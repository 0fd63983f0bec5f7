// Text helpers (include/gustload/base/text.hpp).
#include "gustload/base/text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "gustload/base/errors.hpp"

namespace gustload {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::string_view trim_field(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::string ascii_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool ascii_iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::optional<double> parse_finite_double(std::string_view text) {
  text = trim_field(text);
  const bool plus = !text.empty() && text.front() == '+';  // from_chars takes only '-'
  if (plus) text.remove_prefix(1);
  if (text.empty() || (plus && text.front() == '-')) return std::nullopt;  // one sign at most
  double value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

namespace {

bool is_control(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u < 0x20 || u == 0x7f;
}

}  // namespace

std::size_t find_control_character(std::string_view text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (is_control(text[i])) return i;
  }
  return std::string_view::npos;
}

void require_no_control_characters(std::string_view text, std::string_view what) {
  const std::size_t at = find_control_character(text);
  if (at == std::string_view::npos) return;
  throw InputError(fmt::format(
      "{} contains a control character (0x{:02x} at byte {}): names, titles and labels may not "
      "contain control characters (a line break would end a CSV header or a gnuplot command)",
      what, static_cast<unsigned char>(text[at]), at + 1));
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string one_line(std::string_view text) {
  if (find_control_character(text) == std::string_view::npos) return std::string(text);
  std::string out;
  for (char c : text) {
    if (!is_control(c)) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      out += fmt::format("\\x{:02x}", static_cast<unsigned char>(c));
    }
  }
  return out;
}

// The fewest d <= 9 with x 10^d whole to 1e-9.
int decimal_places(double x) {
  if (!std::isfinite(x)) return kMaxTimeDecimals;
  x = std::abs(x);
  for (int d = 0; d < kMaxTimeDecimals; ++d) {
    const double scaled = x * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) <= 1e-9 * std::max(1.0, scaled)) return d;
  }
  return kMaxTimeDecimals;
}

int time_decimals(double dt_s, double t0_s) {
  if (!std::isfinite(dt_s)) return kMaxTimeDecimals;
  const int start = std::isfinite(t0_s) ? decimal_places(t0_s) : kMaxTimeDecimals;
  return std::max(decimal_places(dt_s), start < kMaxTimeDecimals ? start : 0);
}

int grid_time_decimals(double dt_s, double t0_s) {
  if (!std::isfinite(dt_s) || !std::isfinite(t0_s)) return kMaxTimeDecimals;
  return std::max(decimal_places(dt_s), decimal_places(t0_s));
}

double grid_time(double t_s, int decimals) {
  if (decimals >= kMaxTimeDecimals || !std::isfinite(t_s)) return t_s;
  // n = round(t 10^d) is a whole number, exact below 2^53; 10^d (d <= 8) is exact; so n / 10^d,
  // correctly rounded, is the double nearest the decimal n 10^-d.
  const double scale = std::pow(10.0, decimals);
  const double n = std::round(t_s * scale);
  if (!(std::abs(n) < 9007199254740992.0)) return t_s;
  return n / scale;
}

}  // namespace gustload
