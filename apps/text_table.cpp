// The CLI's text tables (text_table.hpp).
#include "text_table.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gustload/base/errors.hpp"

namespace gustload::cli {

std::string time_text(double t_s, int decimals) { return fmt::format("{:.{}f}", t_s, decimals); }

TextTable& TextTable::column(Column c) {
  columns_.push_back(std::move(c));
  return *this;
}

std::string TextTable::line(const std::vector<std::string>& cells) const {
  GUSTLOAD_ASSERT(cells.size() == columns_.size(), "one cell per column");
  std::string out = indent_;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Column& c = columns_[i];
    if (i > 0) out.append(static_cast<std::size_t>(c.gap), ' ');
    out += c.align == Align::left ? fmt::format("{:<{}}", cells[i], c.width)
                                  : fmt::format("{:>{}}", cells[i], c.width);
  }
  return out + "\n";
}

std::string TextTable::header() const {
  std::vector<std::string> names, units;
  bool any_unit = false;
  for (const Column& c : columns_) {
    const std::string unit = c.unit.empty() ? "" : "[" + c.unit + "]";
    any_unit = any_unit || !unit.empty();
    names.push_back(units_ == Units::in_header && !unit.empty() ? c.header + " " + unit : c.header);
    units.push_back(unit);
  }
  std::string out = line(names);
  if (units_ == Units::row && any_unit) out += line(units);
  return out;
}

void TextTable::add_row(const std::vector<Cell>& cells) {
  std::vector<std::string> text;
  for (std::size_t i = 0; i < cells.size() && i < columns_.size(); ++i) {
    const Cell& cell = cells[i];
    if (cell.is_text) {
      text.push_back(cell.text);
    } else if (cell.absent || !std::isfinite(*cell.number)) {
      text.push_back("-");
    } else {
      text.push_back(fmt::format(fmt::runtime(columns_[i].format), *cell.number));
    }
  }
  rows_ += line(text);
}

}  // namespace gustload::cli
