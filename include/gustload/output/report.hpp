// The study report: one self-contained HTML file with interactive charts and tables of a
// ReportStudy (report_study.hpp), and the paper's names for models and stations in legends.
//
// The page holds, and loads nothing beside:
//   * the time series: w_g(t_k) [ft/s] and, per station d [ft] and model, dn(t_k, d) [g] (positive
//     down, Eq. 16), with the flight record overlaid when the study has one;
//   * |H(j w, d)| [g/(ft/s)] of each model at each station from the transfer function the
//     simulation discretized (Eqs. 15-16; state space with the gravity term), and dashed the
//     difference equation's |H(exp(j w h), d)| up to pi/h (Eq. 17) -- frequency_response.hpp on a
//     log grid of 50 points per decade from 0.01 rad/s to 10^max(3, ceil(log10(w_max) + 1))
//     rad/s, w_max the fastest pole's |p| or pi/h (h = 0.02 s: 10^4 rad/s), w in rad/s;
//   * the exact load envelope along the cabin (cabin_envelope.hpp): max, min and rms of dn [g]
//     over time against station d [ft], one colour per model, the aircraft's named stations
//     marked, with a table of each model's worst stations;
//   * with the spectra section (study.spectra): per station the up-crossings per flight hour of
//     each model's dn (log count axis; Rice's curve dashed where the wind is von Karman) against
//     the level y [g], on the levels shared by every row, and the Welch PSD of dn [g^2/Hz]
//     against f [Hz], log-log (the sampled model spectrum dashed where the wind is turbulence),
//     at about 8 of its frequencies a decade, with a table of rms, Rice's sigma and N0;
//   * tables: Table 4 (sigma of dn_model - dn_flight [g] per station and window) and every error
//     metric (validation.hpp) with flight data; Table 1 values, the air density, mass, I_yy and
//     k_y; Table 3 derivatives; the dimensional derivatives (Eqs. 1-2); Table 2 coefficients
//     (Eqs. 8-16); the short period; poles and zeros of H(s, d) [1/s] with the relative degree and
//     the anticipation (model_summary.hpp); peak and rms loads (load_statistics.hpp); the
//     triangle-hold difference equations a, b_cg, b_per_ft (Eqs. 17-19).
// The charting library (uPlot, the npm package `uplot`, MIT licence, its text in the footer), the
// page's script and style are compiled into the library (report/CMakeLists.txt). The data are one
// JSON block, <script id="gustload-data" type="application/json">, schema "gustload-report-1"
// (docs/report.md), whose arrays are the study's own numbers in shortest round-trip form: t_s,
// wg_ftps and each series' dn_g read back bit for bit. Missing values are null.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/model/coefficients.hpp"
#include "gustload/output/report_study.hpp"

namespace gustload {

/// The HTML text of the report of `study`; `command` is the command line that made it (shown in
/// the header; any text).
std::string report_html(const ReportStudy& study, std::string_view command);

/// Writes report_html(study, command) to path atomically (output_file.hpp): InputError for a
/// missing directory or a target that is one of `inputs`, and nothing is left behind on failure.
void write_report(const std::string& path, const ReportStudy& study, std::string_view command,
                  const std::vector<std::string>& inputs = {});

/// The charts the page draws: the wind, per station a load chart and a |H(jw)| chart, and the
/// cabin envelope when the study has one, and with the spectra section per station an exceedance
/// and a PSD chart.
std::size_t report_chart_count(const ReportStudy& study);

/// How a legend writes exponents and Greek letters: Unicode ("s\u207b\u00b9") for HTML, gnuplot
/// enhanced text ("s^{-1}") for figures.
enum class LegendText { unicode, gnuplot };

/// A model in the paper's style (Fig. 12): "Model 1", "Model 4, L = 20 s^-1", with ", with g sin
/// theta0" for the gravity term.
std::string paper_model_legend(const ModelSpec& spec, LegendText text);

/// A station: "cg (d = 0 ft)", "fwd (d = +65.21 ft)", or "d = +12 ft" for a bare distance
/// (name "").
std::string station_legend(const std::string& name, double d_ft);

/// A station in file names and ids: its name, or the distance ("d+12.5ft").
std::string station_slug(const std::string& name, double d_ft);

/// The shortest decimal that reads back as the same double ("20", "0.06", "65.21", "1e+08"), as
/// legends and command lines write numbers.
std::string shortest_decimal(double value);

}  // namespace gustload
