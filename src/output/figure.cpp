// Paper-style figures by gnuplot (include/gustload/output/figure.hpp).
#include "gustload/output/figure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/output/report.hpp"
#include "output/gnuplot_process.hpp"

namespace gustload {
namespace {

namespace fs = std::filesystem;

// Same colours and dash patterns as the HTML report (report/report.js).
constexpr const char* kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                    "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};
constexpr const char* kDashes[] = {"solid", "(8,4)",  "(2,3)", "(10,3,2,3)",
                                   "(4,4)", "(12,6)", "(1,2)"};

using detail::gnuplot_string;

// Inside the script's single quotes around @DATA@ and @OUTPUT@: a path with its quotes doubled.
std::string gnuplot_path(const std::string& path) {
  const std::string q = gnuplot_string(path, fmt::format("the path '{}'", one_line(path)));
  return q.substr(1, q.size() - 2);
}

std::string substitute(std::string text, std::string_view marker, const std::string& value) {
  for (std::size_t at = text.find(marker); at != std::string::npos;
       at = text.find(marker, at + value.size())) {
    text.replace(at, marker.size(), value);
  }
  return text;
}

// The time axis of the figures: the given range, the validation windows' span, or none (all).
std::optional<TimeWindow> time_axis(const ReportStudy& study, const FigureOptions& o) {
  std::optional<TimeWindow> range = o.time_range;
  if (!range && o.span_windows && study.problem && !study.problem->windows().empty()) {
    range = study.problem->windows().front();
    for (const TimeWindow& w : study.problem->windows()) {
      range->start_s = std::min(range->start_s, w.start_s);
      range->end_s = std::max(range->end_s, w.end_s);
    }
  }
  const std::vector<double>& t = study.study.t_s;
  if (range && !t.empty() && (range->end_s < t.front() || range->start_s > t.back())) {
    throw InputError(fmt::format("figure time range {}:{} s lies outside the study ({} .. {} s)",
                                 range->start_s, range->end_s, t.front(), t.back()));
  }
  return range;
}

std::string terminal_line(FigureFormat format, int w, int h) {
  switch (format) {
    case FigureFormat::svg:
      return fmt::format(
          "set terminal svg size {},{} enhanced font 'Helvetica,14' background rgb 'white'\n", w,
          h);
    case FigureFormat::png:
      return fmt::format(
          "set terminal pngcairo size {},{} enhanced font 'Helvetica,12' background rgb 'white'\n",
          w, h);
    case FigureFormat::pdf:  // 100 px per inch
      return fmt::format("set terminal pdfcairo size {}in,{}in enhanced font 'Helvetica,10'\n",
                         w / 100.0, h / 100.0);
  }
  GUSTLOAD_ASSERT(false, "figure format");
  return {};
}

// The files of one figure in an output set: the image, then with a script prefix PREFIX.csv and
// PREFIX.gp (the files a figure is drawn from, to redraw it by hand).
struct FigureFiles {
  OutputFile* image = nullptr;
  OutputFile* data = nullptr;
  OutputFile* script = nullptr;
};

FigureFiles add_figure_files(OutputSet& outputs, const std::string& image,
                             const std::string& prefix) {
  FigureFiles f;
  f.image = &outputs.add(image);
  if (!prefix.empty()) {
    f.data = &outputs.add(prefix + ".csv");
    f.script = &outputs.add(prefix + ".gp");
  }
  return f;
}

void write_figure_files(const FigureFiles& f, const FigureSource& source, FigureFormat format,
                        const std::string& gnuplot) {
  f.image->write(detail::draw_with_gnuplot(source, format, gnuplot));
  if (f.data != nullptr) {
    f.data->write(source.data_csv);
    f.script->write(source.script(f.data->path(), f.image->path()));
  }
}

std::string common_style() {
  return "set grid lc rgb '#dddddd'\nset border lw 1\nset tics out nomirror\n";
}

}  // namespace

FigureFormat figure_format(std::string_view path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".svg") return FigureFormat::svg;
  if (ext == ".png") return FigureFormat::png;
  if (ext == ".pdf") return FigureFormat::pdf;
  throw InputError(fmt::format(
      "figure file '{}': the format comes from the extension: .svg, .png or .pdf", path));
}

void check_figure_options(const FigureOptions& o) {
  const auto in_range = [](int px) { return px >= 100 && px <= 10000; };
  if (!in_range(o.width_px) || !in_range(o.height_px)) {
    throw InputError(fmt::format(
        "figure size {}x{} px: the width and the height must each be within [100, 10000] px",
        o.width_px, o.height_px));
  }
  require_no_control_characters(o.title, "the figure title");
}

std::string FigureSource::script(const std::string& data_path,
                                 const std::string& image_path) const {
  return substitute(substitute(script_template, "@DATA@", gnuplot_path(data_path)), "@OUTPUT@",
                    gnuplot_path(image_path));
}

FigureSource figure_source(const ReportStudy& rs, std::size_t station, FigureFormat format,
                           const FigureOptions& o) {
  check_figure_options(o);
  const StudyResult& r = rs.study;
  const std::size_t n_stations = rs.stations_ft.size();
  if (station >= n_stations) {
    throw InputError(
        fmt::format("figure of station {}: the study has {} station(s)", station, n_stations));
  }
  const std::optional<TimeWindow> range = time_axis(rs, o);
  const std::size_t n_specs = r.coefficients.size();
  std::vector<const ReportStudy::FlightTrace*> flight;
  for (const ReportStudy::FlightTrace& f : rs.flight) {
    if (f.station == station) flight.push_back(&f);
  }
  FigureSource fig;
  fig.station = station;
  fig.station_label = station_legend(rs.station_names[station], rs.stations_ft[station]);

  // Data: t, one column per model, then flight channels; '?' where a flight sample is missing.
  std::string& csv = fig.data_csv;
  csv = "# gustload plot: t [s], dn [g] per model";
  for (std::size_t i = 0; i < n_specs; ++i) csv += ", " + r.coefficients[i].spec.label();
  for (const ReportStudy::FlightTrace* f : flight) csv += ", flight " + one_line(f->column);
  csv += "\n";
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    if (range && (r.t_s[k] < range->start_s - r.dt_s || r.t_s[k] > range->end_s + r.dt_s)) continue;
    csv += fmt::format("{}", r.t_s[k]);
    for (std::size_t i = 0; i < n_specs; ++i)
      csv += fmt::format(",{}", r.series[i * n_stations + station].dn_g[k]);
    for (const ReportStudy::FlightTrace* f : flight) {
      csv += std::isfinite(f->dn_g[k]) ? fmt::format(",{}", f->dn_g[k]) : std::string(",?");
    }
    csv += "\n";
  }

  std::string& gp = fig.script_template;
  gp = terminal_line(format, o.width_px, o.height_px);
  gp += "set output '@OUTPUT@'\n";
  gp += "set datafile separator ','\nset datafile missing '?'\n";
  gp += "set encoding utf8\n";
  if (!o.title.empty())
    gp += fmt::format("set title {} noenhanced\n", gnuplot_string(o.title, "the figure title"));
  gp += "set xlabel 'Time, s'\n";
  gp +=
      fmt::format("set ylabel {} noenhanced\n",
                  gnuplot_string("Normal load at " + fig.station_label + ", g", "a station name"));
  gp += common_style();
  // Fig. 12's key sits in the quiet upper right; dense flight overlays keep theirs above the axes.
  gp += flight.empty() ? "set key top right opaque box lc rgb '#bbbbbb' samplen 3 spacing 1.1\n"
                       : "set key outside top center horizontal samplen 3\n";
  gp += "set mxtics 2\nset mytics 2\n";
  if (range) gp += fmt::format("set xrange [{}:{}]\n", range->start_s, range->end_s);
  gp += "plot ";
  for (std::size_t i = 0; i < n_specs; ++i) {
    const std::string colour = o.mono ? "#000000" : kPalette[i % std::size(kPalette)];
    gp +=
        fmt::format("'@DATA@' using 1:{} with lines lw {} dt {} lc rgb '{}' title {}, \\\n     ",
                    i + 2, o.mono ? 1.5 : 2.0, kDashes[i % std::size(kDashes)], colour,
                    gnuplot_string(paper_model_legend(r.coefficients[i].spec, LegendText::gnuplot),
                                   "a model legend"));
  }
  for (std::size_t c = 0; c < flight.size(); ++c) {
    gp += fmt::format(
        "'@DATA@' using 1:{} with lines lw 1.5 dt solid lc rgb '{}' title {} noenhanced, \\\n     ",
        n_specs + 2 + c, o.mono ? "#777777" : "#000000",
        gnuplot_string(flight.size() == 1 ? std::string("Flight data")
                                          : "Flight data (" + flight[c]->column + ")",
                       "a flight-record column name"));
  }
  gp.resize(gp.size() - std::string(", \\\n     ").size());
  gp += "\n";
  fig.traces = n_specs + flight.size();
  return fig;
}

FigureSource cabin_figure_source(const ReportStudy& rs, FigureFormat format,
                                 const FigureOptions& o) {
  check_figure_options(o);
  if (rs.cabin.empty() || !rs.cabin_grid) {
    throw InputError(
        "cabin figure: the study has no cabin envelope (an aircraft with no station but the c.g.: "
        "give the cabin's first and last stations)");
  }
  const std::vector<double> d = merged_stations(rs.cabin);
  FigureSource fig;
  fig.station = 0;
  fig.station_label = "cabin";
  std::string& csv = fig.data_csv;
  csv = "# gustload plot, cabin envelope: d [ft], then per model dn_max, dn_min, rms [g]";
  for (const CabinEnvelope& e : rs.cabin) csv += ", " + e.spec.label();
  csv += "\n";
  for (double x : d) {
    csv += fmt::format("{}", x);
    for (const CabinEnvelope& e : rs.cabin) {
      csv += fmt::format(",{},{},{}", e.max_at(x), e.min_at(x), e.rms_at(x));
    }
    csv += "\n";
  }
  std::string& gp = fig.script_template;
  gp = terminal_line(format, o.width_px, o.height_px);
  gp += "set output '@OUTPUT@'\nset datafile separator ','\nset encoding utf8\n";
  if (!o.title.empty())
    gp += fmt::format("set title {} noenhanced\n", gnuplot_string(o.title, "the figure title"));
  gp += "set xlabel 'Station d, ft (positive forward of the c.g.)'\n";
  gp += "set ylabel 'Largest and smallest normal load over time, g'\n";
  gp += common_style();
  gp += "set key outside top center horizontal samplen 3\nset mxtics 2\nset mytics 2\n";
  gp += fmt::format("set xrange [{}:{}]\n", rs.cabin_grid->from_ft, rs.cabin_grid->to_ft);
  for (const Station& s : rs.aircraft->stations) {
    if (s.d_ft < rs.cabin_grid->from_ft || s.d_ft > rs.cabin_grid->to_ft) continue;
    gp += fmt::format(
        "set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 3 lc rgb '#888888'\n"
        "set label {1} at {0}, graph 0.97 offset 0.4,0 noenhanced textcolor rgb '#444444'\n",
        s.d_ft, gnuplot_string(s.name, "a station name"));
  }
  gp += "plot ";
  // Colour: one per model, max solid and min dashed. Mono: one dash pattern per model, max black
  // and min grey.
  for (std::size_t i = 0; i < rs.cabin.size(); ++i) {
    const std::string legend = paper_model_legend(rs.cabin[i].spec, LegendText::gnuplot);
    const std::string max_style =
        o.mono ? fmt::format("dt {} lc rgb '#000000'", kDashes[i % std::size(kDashes)])
               : fmt::format("dt solid lc rgb '{}'", kPalette[i % std::size(kPalette)]);
    const std::string min_style =
        o.mono ? fmt::format("dt {} lc rgb '#777777'", kDashes[i % std::size(kDashes)])
               : fmt::format("dt (8,4) lc rgb '{}'", kPalette[i % std::size(kPalette)]);
    gp += fmt::format(
        "'@DATA@' using 1:{} with lines lw 2 {} title {}, \\\n     "
        "'@DATA@' using 1:{} with lines lw 2 {} notitle, \\\n     ",
        2 + 3 * i, max_style, gnuplot_string(legend, "a model legend"), 3 + 3 * i, min_style);
  }
  gp.resize(gp.size() - std::string(", \\\n     ").size());
  gp += "\n";
  fig.traces = 2 * rs.cabin.size();
  return fig;
}

WrittenFigure write_cabin_figure(const ReportStudy& study, const std::string& path,
                                 const FigureOptions& options, const std::string& script_prefix,
                                 const std::vector<std::string>& inputs) {
  const FigureFormat format = figure_format(path);
  OutputSet outputs(inputs);
  const FigureFiles files = add_figure_files(outputs, path, script_prefix);
  const FigureSource source = cabin_figure_source(study, format, options);
  write_figure_files(files, source, format, find_gnuplot());
  outputs.commit();
  return {0, path, source.station_label, source.traces};
}

Figure draw_figure(const ReportStudy& study, std::size_t station, FigureFormat format,
                   const FigureOptions& options) {
  Figure fig;
  fig.source = figure_source(study, station, format, options);
  fig.image = detail::draw_with_gnuplot(fig.source, format, find_gnuplot());
  return fig;
}

std::vector<WrittenFigure> write_figures(const ReportStudy& study, const std::string& pattern,
                                         const FigureOptions& options,
                                         const std::string& script_prefix,
                                         const std::vector<std::string>& inputs) {
  const FigureFormat format = figure_format(pattern);
  check_figure_options(options);
  const std::size_t n_stations = study.stations_ft.size();
  if (n_stations > 1 && pattern.find("{station}") == std::string::npos) {
    throw InputError(fmt::format(
        "{} stations give {} figures (one per station, as Figs. 15-17): the figure path '{}' must "
        "contain {{station}}, e.g. fig-{{station}}.svg",
        n_stations, n_stations, pattern));
  }
  // Every target, then every figure, then all files: a failure leaves none of them behind.
  OutputSet outputs(inputs);
  std::vector<FigureFiles> files;
  std::vector<FigureSource> sources;
  for (std::size_t j = 0; j < n_stations; ++j) {
    const std::string slug = station_slug(study.station_names[j], study.stations_ft[j]);
    if (slug.find('/') != std::string::npos) {
      throw InputError(fmt::format(
          "station '{}': a name with '/' cannot stand for {{station}} in a figure's file name",
          slug));
    }
    files.push_back(add_figure_files(
        outputs, substitute(pattern, "{station}", slug),
        script_prefix.empty() ? std::string() : substitute(script_prefix, "{station}", slug)));
    sources.push_back(figure_source(study, j, format, options));
  }
  const std::string gnuplot = find_gnuplot();
  std::vector<WrittenFigure> written;
  for (std::size_t j = 0; j < n_stations; ++j) {
    write_figure_files(files[j], sources[j], format, gnuplot);
    written.push_back({j, files[j].image->path(), sources[j].station_label, sources[j].traces});
  }
  outputs.commit();
  return written;
}

FigureSource xy_figure_source(const XYChart& chart, FigureFormat format, const FigureOptions& o,
                              const std::vector<XYStyle>& styles) {
  check_figure_options(o);
  if (!styles.empty() && styles.size() != chart.series.size()) {
    throw InputError(fmt::format("chart '{}': {} styles for {} series", chart.y_label,
                                 styles.size(), chart.series.size()));
  }
  if (chart.series.empty()) throw InputError("chart '" + chart.y_label + "': no series");
  FigureSource fig;
  fig.station_label = chart.y_label;
  fig.traces = chart.series.size();
  std::string& csv = fig.data_csv;
  csv = fmt::format("# gustload chart: {} against {}; one block per series\n",
                    one_line(chart.y_label), one_line(chart.x_label));
  for (const XYSeries& s : chart.series) {
    if (s.x.size() != s.y.size() || s.x.size() < 2) {
      throw InputError(fmt::format("chart series '{}': {} x and {} y values (at least 2 each)",
                                   s.label, s.x.size(), s.y.size()));
    }
    csv += "# " + one_line(s.label) + "\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      const bool bad = !std::isfinite(s.x[k]) || !std::isfinite(s.y[k]) ||
                       (chart.log_x && !(s.x[k] > 0)) || (chart.log_y && !(s.y[k] > 0));
      if (bad) {
        throw InputError(fmt::format("chart series '{}': point ({}, {}) cannot be drawn{}", s.label,
                                     s.x[k], s.y[k],
                                     chart.log_x || chart.log_y ? " on a log axis" : ""));
      }
      csv += fmt::format("{},{}\n", s.x[k], s.y[k]);
    }
    csv += "\n\n";
  }
  std::string& gp = fig.script_template;
  gp = terminal_line(format, o.width_px, o.height_px);
  gp += "set output '@OUTPUT@'\n";
  gp += "set datafile separator ','\n";
  gp += "set encoding utf8\n";
  if (!o.title.empty())
    gp += fmt::format("set title {} noenhanced\n", gnuplot_string(o.title, "the figure title"));
  gp += fmt::format("set xlabel {} noenhanced\n", gnuplot_string(chart.x_label, "the x label"));
  gp += fmt::format("set ylabel {} noenhanced\n", gnuplot_string(chart.y_label, "the y label"));
  if (chart.log_x) gp += "set logscale x\nset format x '10^{%L}'\n";
  if (chart.log_y) gp += "set logscale y\nset format y '10^{%L}'\n";
  gp += "set grid lc rgb '#dddddd'\nset border lw 1\nset tics out nomirror\n";
  gp += "set key below samplen 3 noenhanced\n";
  gp += "plot ";
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const XYSeries& series = chart.series[i];
    const std::size_t c = styles.empty() ? i : styles[i].colour;
    const std::string colour = o.mono ? "#000000" : kPalette[c % std::size(kPalette)];
    const char* dash = styles.empty()     ? kDashes[i % std::size(kDashes)]
                       : styles[i].dashed ? kDashes[1]
                                          : kDashes[0];
    gp += fmt::format("'@DATA@' index {} using 1:2 with lines lw {} dt {} lc rgb '{}' title {}", i,
                      o.mono ? 1.5 : 2.0, dash, colour,
                      gnuplot_string(series.label, "a series label"));
    gp += i + 1 < chart.series.size() ? ", \\\n     " : "\n";
  }
  return fig;
}

std::string draw_xy_figure(const XYChart& chart, FigureFormat format, const FigureOptions& options,
                           const std::vector<XYStyle>& styles) {
  return detail::draw_with_gnuplot(xy_figure_source(chart, format, options, styles), format,
                                   find_gnuplot());
}

void write_xy_figure(const XYChart& chart, const std::string& path, const FigureOptions& options,
                     const std::vector<std::string>& inputs) {
  const FigureFormat format = figure_format(path);
  OutputFile out(path, inputs);
  out.write(draw_xy_figure(chart, format, options));
  out.commit();
}

namespace {

// The cell edges of a coordinate: midpoints between neighbours, the ends half a step out (a
// single value: half its own size, or 0.5, either side); ranges never below 0.
std::vector<double> cell_edges(const std::vector<double>& x, bool non_negative) {
  std::vector<double> e(x.size() + 1);
  for (std::size_t i = 1; i < x.size(); ++i) e[i] = 0.5 * (x[i - 1] + x[i]);
  const double half_first = x.size() > 1 ? 0.5 * (x[1] - x[0]) : std::max(0.5, 0.5 * x[0]);
  const double half_last = x.size() > 1 ? 0.5 * (x.back() - x[x.size() - 2]) : half_first;
  e.front() = x.front() - half_first;
  e.back() = x.back() + half_last;
  if (non_negative) e.front() = std::max(0.0, e.front());
  return e;
}

// How the rings are labelled: the range's own system (km for metric units; nmi, or ft below one
// nautical mile, otherwise), as a factor from ft.
struct RangeDisplay {
  const char* unit;
  double per_ft;
};
RangeDisplay range_display(const ScanAxis& range, double max_ft) {
  const std::string u = ascii_lower(range.units);
  if (u.find("nmi") == std::string::npos && !u.empty() && (u[0] == 'm' || u[0] == 'k')) {
    return {"km", units::kMetersPerFoot / 1000};
  }
  const double ft_per_nmi = 1852 / units::kMetersPerFoot;
  if (max_ft >= ft_per_nmi) return {"nmi", 1 / ft_per_nmi};
  return {"ft", 1.0};
}

// 1, 2 or 5 times a power of ten, the step giving about four rings up to `top`.
double ring_step(double top) {
  const double raw = top / 4;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

}  // namespace

FigureSource hazard_map_figure_source(const TurbulenceField& field, const HazardMapResult& map,
                                      FigureFormat format, const FigureOptions& o) {
  check_figure_options(o);
  GUSTLOAD_ASSERT(map.cells == field.cells(), "hazard map of another field");
  const ScanAxis* range = field.axis(ScanAxisRole::range);
  const ScanAxis* azimuth = field.axis(ScanAxisRole::azimuth);
  GUSTLOAD_ASSERT(range && azimuth, "a checked field has range and azimuth");
  const std::size_t nr = range->values.size(), na = azimuth->values.size();
  // The composite: per (range, azimuth) the largest load over the other axes (NaN: none present).
  std::vector<double> shown(nr * na, std::numeric_limits<double>::quiet_NaN());
  std::size_t range_pos = 0, azimuth_pos = 0;
  for (std::size_t k = 0; k < field.axes.size(); ++k) {
    if (&field.axes[k] == range) range_pos = k;
    if (&field.axes[k] == azimuth) azimuth_pos = k;
  }
  std::vector<std::size_t> index(field.axes.size());
  for (std::size_t c = 0; c < map.cells; ++c) {
    std::size_t rest = c;
    for (std::size_t k = field.axes.size(); k-- > 0;) {
      index[k] = rest % field.axes[k].values.size();
      rest /= field.axes[k].values.size();
    }
    const double v = map.worst_sigma_dn_g[c];
    double& cell = shown[index[range_pos] * na + index[azimuth_pos]];
    if (!std::isnan(v) && !(v <= cell)) cell = v;
  }
  std::vector<double> r_ft(nr), az_deg(na);
  for (std::size_t i = 0; i < nr; ++i) r_ft[i] = range->values[i] * range->to_library;
  for (std::size_t j = 0; j < na; ++j) az_deg[j] = azimuth->values[j] * azimuth->to_library;
  const std::vector<double> re = cell_edges(r_ft, true), ae = cell_edges(az_deg, false);
  const RangeDisplay display = range_display(*range, re.back());
  FigureSource fig;
  fig.station_label = "hazard map";
  std::string& data = fig.data_csv;
  data = fmt::format(
      "# gustload hazard map: x (right), y (ahead) [{}], worst-zone sigma_dn [g]; one block "
      "per run of present cells along a ray, then one per range ring\n",
      display.unit);
  // One block per run of present cells along a ray (azimuth): scans at the run's range edges,
  // each with the value of the cell outward of it; pm3d's corners2color c1 colours the sector
  // between two scans by the inner one's (the outer edge's value only closes the run).
  double top_g = 0;
  std::size_t blocks = 0;
  for (std::size_t j = 0; j < na; ++j) {
    const int segments = std::max(1, static_cast<int>(std::ceil((ae[j + 1] - ae[j]) / 6.0)));
    for (std::size_t i = 0; i < nr; ++i) {
      if (std::isnan(shown[i * na + j])) continue;  // missing: left blank
      std::size_t end = i;
      while (end + 1 < nr && !std::isnan(shown[(end + 1) * na + j])) ++end;
      for (std::size_t k = i; k <= end + 1; ++k) {
        const double v = shown[std::min(k, end) * na + j];
        top_g = std::max(top_g, v);
        const double rd = re[k] * display.per_ft;
        for (int s = 0; s <= segments; ++s) {
          const double a = (ae[j] + (ae[j + 1] - ae[j]) * s / segments) * units::kRadiansPerDegree;
          data += fmt::format("{:.6g} {:.6g} {}\n", rd * std::sin(a), rd * std::cos(a), v);
        }
        data += "\n";
      }
      data += "\n";
      ++blocks;
      i = end;
    }
  }
  if (blocks == 0) throw InputError("hazard map figure: every cell is missing");
  const double top = re.back() * display.per_ft;
  const double step = ring_step(top);
  std::vector<double> rings;
  for (int k = 1; k * step <= top * (1 + 1e-9); ++k) rings.push_back(k * step);
  for (double R : rings) {
    for (int t = 0; t <= 360; t += 3) {
      const double a = t * units::kRadiansPerDegree;
      data += fmt::format("{:.6g} {:.6g} 0\n", R * std::sin(a), R * std::cos(a));
    }
    data += "\n\n";  // a block of its own: splot would join the rings' points into a mesh
  }
  std::string& gp = fig.script_template;
  gp = terminal_line(format, o.width_px, o.height_px);
  gp += "set output '@OUTPUT@'\nset encoding utf8\n";
  const TurbulenceLoadsRow& w = map.factors.rows[map.worst_row];
  const std::string title =
      o.title.empty()
          ? fmt::format("rms load at the worst zone: {}, {}{}",
                        paper_model_legend(w.spec, LegendText::unicode),
                        station_legend(w.station_name, w.station_ft),
                        field.axes.size() > 2 ? " (largest over elevation and time)" : "")
          : o.title;
  gp += fmt::format("set title {} noenhanced\n", gnuplot_string(title, "the figure title"));
  gp += "set view map\nset size ratio -1\nunset key\nset pm3d map corners2color c1\n";
  gp +=
      "set palette defined (0 '#ffffcc', 0.25 '#fed976', 0.5 '#fd8d3c', 0.75 '#e31a1c', 1 "
      "'#800026')\n";
  gp += fmt::format("set cbrange [0:{}]\n", top_g > 0 ? top_g : 1.0);
  gp += "set cblabel 'rms load {/Symbol s}_{/Symbol D}_n at the worst zone, g'\n";
  for (std::size_t k = 0; k < map.class_thresholds_g.size(); ++k) {
    if (map.class_thresholds_g[k] > top_g) continue;
    gp += fmt::format(
        "set cbtics add ({} {})\n",
        gnuplot_string(fmt::format("{} {}", map.class_names[k + 1], map.class_thresholds_g[k]),
                       "a class name"),
        map.class_thresholds_g[k]);
  }
  gp += fmt::format("set xlabel 'right of track, {}'\nset ylabel 'ahead, {}'\n", display.unit,
                    display.unit);
  gp += fmt::format("set xrange [{}:{}]\nset yrange [{}:{}]\n", -top, top, -top, top);
  gp += "set tics out nomirror\n";
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const double a = 45 * units::kRadiansPerDegree;
    gp +=
        fmt::format("set label {} '{:g} {}' at {},{},0 front font ',10' tc rgb '#333333'\n", k + 1,
                    rings[k], display.unit, rings[k] * std::sin(a), rings[k] * std::cos(a));
  }
  gp += fmt::format(
      "set label {} 'aircraft' at 0,0,0 point pt 9 ps 1.6 lc rgb '#000000' offset 0.8,-0.8 front "
      "font ',10'\n",
      rings.size() + 1);
  gp += fmt::format(
      "splot '@DATA@' index 0:{} using 1:2:3 with pm3d, '' index {}:{} using 1:2:3 with lines "
      "lc rgb '#555555' lw 0.8 nocontour\n",
      blocks - 1, blocks, blocks + rings.size() - 1);
  return fig;
}

std::string draw_hazard_map_figure(const TurbulenceField& field, const HazardMapResult& map,
                                   FigureFormat format, const FigureOptions& options) {
  return detail::draw_with_gnuplot(hazard_map_figure_source(field, map, format, options), format,
                                   find_gnuplot());
}

}  // namespace gustload
