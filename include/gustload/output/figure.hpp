// Static figures of a ReportStudy (report_study.hpp) for papers, drawn by gnuplot, in the
// layouts of the paper:
//   Fig. 12      normal load dn [g] against time t [s] at one station d [ft], one line per model
//                ("Model 1", ..., "Model 4, L = 20 s^-1"), e.g. the step-gust study;
//   Figs. 15-17  the same with the flight record overlaid in black ("Flight data"), one station
//                per figure, on the validation windows;
//   cabin        the exact load envelope along the cabin (cabin_envelope.hpp): max (solid) and
//                min (dashed) of dn [g] over time against station d [ft], one colour per model,
//                the aircraft's named stations as dotted vertical lines.
// t is the study's time axis (flight-record time with flight data). The colours and dash patterns
// are the HTML report's (report.hpp), so a figure and the report read alike.
//
// gnuplot (Debian's gnuplot-nox: terminals svg, pngcairo, pdfcairo) is found as
// $GUSTLOAD_GNUPLOT or `gnuplot` on $PATH; it runs without a shell (posix_spawn) on a script and
// a data file in a private temporary directory (mkdtemp, removed afterwards), stdin /dev/null.
// Every text in a script (title, labels, station and column names, file paths) is a gnuplot
// single-quoted string, in which only a quote is special (doubled); a text with a control
// character, which could end the string and the command, is refused (InputError), so that no text
// of the user's runs as a gnuplot command.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/validation.hpp"
#include "gustload/output/report_study.hpp"

namespace gustload {

enum class FigureFormat { svg, png, pdf };

/// The format a figure file's extension names: .svg, .png (pngcairo) or .pdf (pdfcairo), any
/// case. InputError otherwise.
FigureFormat figure_format(std::string_view path);

struct FigureOptions {
  /// The time axis [s]. None: with span_windows and flight data the span of the validation
  /// windows, otherwise the whole study.
  std::optional<TimeWindow> time_range;
  bool span_windows = false;
  std::string title;  ///< above the plot; "" for none (papers put the caption below); no control
                      ///< character
  int width_px = 800, height_px = 500;  ///< 100 .. 10000 each; pdf: 100 px per inch
  bool mono = false;                    ///< black lines told apart by dash patterns (grey print)
};

/// InputError for a size outside 100 .. 10000 px or a title with a control character.
/// write_figures and draw_figure check it too; callers check early, before computing a long study.
void check_figure_options(const FigureOptions& options);

/// One station's figure before gnuplot runs: its data and script.
struct FigureSource {
  std::size_t station = 0;    ///< index into ReportStudy::stations_ft
  std::string station_label;  ///< "cg (d = 0 ft)" (station_legend)
  std::size_t traces = 0;     ///< models, then flight channels at the station
  /// CSV: t [s], dn [g] per model, then the station's flight channels ('?': no flight sample);
  /// only the rows within the time range (and one sample beyond each end).
  std::string data_csv;
  /// The gnuplot script with the placeholders `@DATA@` (the data file) and `@OUTPUT@` (the figure).
  std::string script_template;
  /// The script reading data_path and writing image_path (quotes in the paths doubled).
  std::string script(const std::string& data_path, const std::string& image_path) const;
};

/// The data and script of station `station`'s figure. InputError for a station index out of
/// range, bad options, or a time range outside the study.
FigureSource figure_source(const ReportStudy& study, std::size_t station, FigureFormat format,
                           const FigureOptions& options);

/// The cabin envelope figure's data and script (its `station` is 0, its label "cabin"). Data:
/// d [ft], then per model dn_max, dn_min, rms [g] at merged_stations(study.cabin). InputError
/// when the study has no cabin envelope or for bad options.
FigureSource cabin_figure_source(const ReportStudy& study, FigureFormat format,
                                 const FigureOptions& options);

/// gnuplot's path: $GUSTLOAD_GNUPLOT (which must be executable) or the first `gnuplot` on $PATH.
/// InputError saying how to install it otherwise.
std::string find_gnuplot();

struct Figure {
  FigureSource source;
  std::string image;  ///< the figure file's bytes (svg text, png, pdf)
};

/// Draws station `station`'s figure with gnuplot. InputError when gnuplot is missing, fails
/// (its log in the message) or writes nothing.
Figure draw_figure(const ReportStudy& study, std::size_t station, FigureFormat format,
                   const FigureOptions& options);

struct WrittenFigure {
  std::size_t station = 0;  ///< index into ReportStudy::stations_ft
  std::string path;         ///< as given, {station} replaced
  std::string station_label;
  std::size_t traces = 0;
};

/// One figure per station to path_pattern (format from its extension), where "{station}" is
/// replaced by station_slug (required with several stations); with script_prefix also
/// PREFIX.gp and PREFIX.csv ({station} replaced too), a script that redraws the figure with
/// `gnuplot PREFIX.gp`. Every target is checked (against `inputs` too) and every figure drawn
/// before any file is written, and all are committed together: a failure leaves none behind.
std::vector<WrittenFigure> write_figures(const ReportStudy& study, const std::string& path_pattern,
                                         const FigureOptions& options,
                                         const std::string& script_prefix = {},
                                         const std::vector<std::string>& inputs = {});

/// The cabin envelope figure to path (format from its extension), with script_prefix also
/// PREFIX.gp and PREFIX.csv; all or nothing, as write_figures.
WrittenFigure write_cabin_figure(const ReportStudy& study, const std::string& path,
                                 const FigureOptions& options,
                                 const std::string& script_prefix = {},
                                 const std::vector<std::string>& inputs = {});

/// A line chart of x-y data with its own x per series (the certification figures: the tuning
/// curve peak |dn| [g] against the gust gradient H [ft], and |H(jw)|^2 Phi(w) against w [rad/s],
/// gust_loads.hpp), in the same style as the load figures.
struct XYSeries {
  std::string label;
  std::vector<double> x, y;
};
/// A series' palette colour and line, where a chart sets them (the exceedance figure pairs a
/// solid count with its dashed Rice curve in one colour); without styles the series' index picks
/// both.
struct XYStyle {
  std::size_t colour = 0;
  bool dashed = false;
};
struct XYChart {
  std::string x_label, y_label;  ///< with their units, e.g. "Gust gradient H, ft"
  bool log_x = false, log_y = false;
  std::vector<XYSeries> series;  ///< at least one, each with x.size() == y.size() >= 2
};
/// Data (one gnuplot block per series) and script of the chart. InputError for an empty chart,
/// mismatched sizes, non-finite values or non-positive values on a log axis.
/// styles: one per series, or none.
FigureSource xy_figure_source(const XYChart& chart, FigureFormat format,
                              const FigureOptions& options,
                              const std::vector<XYStyle>& styles = {});
/// The chart's image drawn by gnuplot (the figure file's bytes). InputError as xy_figure_source,
/// or when gnuplot is missing or fails.
std::string draw_xy_figure(const XYChart& chart, FigureFormat format, const FigureOptions& options,
                           const std::vector<XYStyle>& styles = {});
/// Draws the chart with gnuplot to path (format from its extension), written atomically; never
/// onto one of `inputs`.
void write_xy_figure(const XYChart& chart, const std::string& path, const FigureOptions& options,
                     const std::vector<std::string>& inputs = {});

/// The hazard map (hazard_map.hpp) as a radar display draws it: the aircraft at the centre,
/// azimuth 0 (ahead) up and increasing clockwise, each cell an annular sector between the
/// midpoints of its neighbouring ranges and azimuths, coloured by the worst zone's sigma_dn [g]
/// (the colour box, with the thresholds' names at their loads), missing cells left blank, range
/// rings labelled in the range's own units (km for metric ranges, nmi or ft otherwise). With
/// elevation or time axes, a cell shows the largest load over them (a composite). Data: x, y,
/// sigma_dn, one block per run of present cells along a ray, then the rings. InputError for bad
/// options or a map with no present cell.
FigureSource hazard_map_figure_source(const TurbulenceField& field, const HazardMapResult& map,
                                      FigureFormat format, const FigureOptions& options);
/// The map's image drawn by gnuplot (the figure file's bytes).
std::string draw_hazard_map_figure(const TurbulenceField& field, const HazardMapResult& map,
                                   FigureFormat format, const FigureOptions& options);

}  // namespace gustload
