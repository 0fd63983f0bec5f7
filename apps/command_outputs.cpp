// The files of a table command (command_outputs.hpp).
#include "command_outputs.hpp"

#include <fmt/format.h>

namespace gustload::cli {

CommandOutputs::CommandOutputs(const Context& ctx, const std::string& out, const std::string& plot,
                               const std::string& csv, const std::vector<std::string>& inputs,
                               const std::string& second_plot)
    : out_(out),
      plot_(plot),
      csv_(csv),
      second_plot_(second_plot),
      files_(ctx.with_aircraft(inputs)) {
  if (!plot.empty()) {
    figure_format(plot);
    figure_ = &files_.add(plot);
  }
  if (!second_plot.empty()) {
    figure_format(second_plot);
    second_figure_ = &files_.add(second_plot);
  }
  if (!csv.empty()) csv_file_ = &files_.add(csv);
  if (!is_stdout(out)) table_ = &files_.add(out);
}

void CommandOutputs::write_figure(const XYChart& chart) {
  figure_->write(draw_xy_figure(chart, figure_format(plot_), FigureOptions{}));
  curves_ = chart.series.size();
}

void CommandOutputs::write_second_figure(const XYChart& chart) {
  second_figure_->write(draw_xy_figure(chart, figure_format(second_plot_), FigureOptions{}));
  second_curves_ = chart.series.size();
}

void CommandOutputs::write_csv(std::string_view text) { csv_file_->write(text); }

void CommandOutputs::finish(const Context& ctx, std::string_view table, std::string_view summary) {
  if (table_ != nullptr) table_->write(table);
  files_.commit();
  if (figure_ != nullptr) ctx.confirm(fmt::format("wrote {} ({} curves)", plot_, curves_));
  if (second_figure_ != nullptr) {
    ctx.confirm(fmt::format("wrote {} ({} curves)", second_plot_, second_curves_));
  }
  if (csv_file_ != nullptr) ctx.confirm(fmt::format("wrote {}", csv_));
  if (table_ != nullptr) {
    ctx.confirm(fmt::format("wrote {} ({})", out_, summary));
  } else {
    write_stdout(table);
  }
}

}  // namespace gustload::cli
