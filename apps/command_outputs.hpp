// The files of a command that prints a table and may also draw figures and write a CSV: the
// table (--out, unless stdout), a figure (--plot FILE, svg, png or pdf by extension, drawn by
// gnuplot) and a second one (psd's --plot-wind), and the CSV (--csv FILE), checked before the
// computation (not the same file, not an input, a known figure format) and committed together (all
// or none).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/output/figure.hpp"

namespace gustload::cli {

class CommandOutputs {
 public:
  /// "" for a file not asked for (out "" or "-": the table to stdout).
  CommandOutputs(const Context& ctx, const std::string& out, const std::string& plot,
                 const std::string& csv = {}, const std::vector<std::string>& inputs = {},
                 const std::string& second_plot = {});
  bool plot() const { return figure_ != nullptr; }
  bool second_plot() const { return second_figure_ != nullptr; }
  bool csv() const { return csv_file_ != nullptr; }
  void write_figure(const XYChart& chart);
  void write_second_figure(const XYChart& chart);
  void write_csv(std::string_view text);
  /// Writes the table, commits the files, confirms them; the table to stdout without --out.
  void finish(const Context& ctx, std::string_view table, std::string_view summary);

 private:
  std::string out_, plot_, csv_, second_plot_;
  OutputSet files_;
  OutputFile* table_ = nullptr;
  OutputFile* figure_ = nullptr;
  OutputFile* second_figure_ = nullptr;
  OutputFile* csv_file_ = nullptr;
  std::size_t curves_ = 0, second_curves_ = 0;
};

}  // namespace gustload::cli
