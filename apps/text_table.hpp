// The one writer of the CLI's fixed-width text tables: columns with a header, a unit and a
// format, the units either in a row of their own ("[g]" under "dn_max") or in the header
// ("dn_max [g]"). Only the CLI prints text tables (the report draws HTML ones, Python returns
// data), so it lives here. And the one rule for times in human text (time_text).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gustload/base/text.hpp"

namespace gustload::cli {

/// Fixed decimals for times t_k = t0 + k h in human text: as many as h and t0 need (0.02 s: 2;
/// 1e-4 s: 4), at most 9, so a table reads "31.22", never "31.220000000000002" (the rule of
/// base/text.hpp: CSV and JSON print grid_time's shortest round-trip form).
using gustload::time_decimals;
/// t with `decimals` fixed decimals: "31.22".
std::string time_text(double t_s, int decimals);

class TextTable {
 public:
  enum class Align { left, right };
  enum class Units { row, in_header };

  struct Column {
    std::string header;
    std::string unit;    ///< printed "[unit]"; empty: none
    std::string format;  ///< fmt spec of a number cell without width, e.g. "{:.5f}"
    int width = 0;       ///< 0: no padding (a last free-text column)
    Align align = Align::right;
    int gap = 1;  ///< spaces before the column (none before the first)
  };

  /// One cell: a number (formatted by its column; "-" when absent or not finite) or text.
  struct Cell {
    Cell(double v) : number(v) {}  // NOLINT: implicit, so a row reads {x, y, "name"}
    Cell(std::optional<double> v) : number(v), absent(!v) {}    // NOLINT
    Cell(std::string s) : text(std::move(s)), is_text(true) {}  // NOLINT
    Cell(const char* s) : text(s), is_text(true) {}             // NOLINT
    std::optional<double> number;
    std::string text;
    bool is_text = false;
    bool absent = false;
  };

  explicit TextTable(Units units = Units::row, std::string indent = "")
      : units_(units), indent_(std::move(indent)) {}

  TextTable& column(Column c);
  void add_row(const std::vector<Cell>& cells);
  /// A line of its own between rows (a section title), printed as given plus a newline.
  void add_line(const std::string& line) { rows_ += line + "\n"; }

  /// The header line (and the unit row, with Units::row).
  std::string header() const;
  /// The data lines.
  std::string rows() const { return rows_; }
  std::string str() const { return header() + rows_; }

 private:
  std::string line(const std::vector<std::string>& cells) const;

  Units units_;
  std::string indent_;
  std::vector<Column> columns_;
  std::string rows_;
};

}  // namespace gustload::cli
