// gustload report: one self-contained HTML file with the study's interactive charts and tables
// (the library's report_html, report.hpp), written to --out.
#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "gustload/analysis/hazard_map_file.hpp"
#include "gustload/output/report.hpp"
#include "gustload/output/result_json.hpp"
#include "report_common.hpp"
#include "resources.hpp"

namespace gustload::cli {
namespace {

struct ReportOptions {
  StudyOptions study;
  FlightOptions flight;
  CabinOptions cabin;
  std::string out = "report.html";
  std::string scan, scan_variable = "sigma_w", scan_thresholds;  // the scan section
  bool spectra = false;                                          // the spectra section
};

// The command line shown in the report: the study's, and the sections' options.
std::string section_arguments(const ReportOptions& o) {
  std::string out = o.spectra ? " --spectra" : "";
  if (o.scan.empty()) return out;
  out += " --scan " + shell_word(o.scan);
  if (o.scan_variable != ReportOptions{}.scan_variable) {
    out += " --scan-variable " + shell_word(o.scan_variable);
  }
  if (!o.scan_thresholds.empty()) out += " --scan-thresholds " + shell_word(o.scan_thresholds);
  return out;
}

// The study of the report, refused (unless --force) when its page would pass kPageLimitBytes: the
// page holds every sample of t, w_g and each series and flight channel. Checked before the study
// runs when its samples are known then (a synthetic wind), else once it has.
ReportStudy page_limited_study(const Context& ctx, const ReportOptions& o, bool dt_given,
                               bool stations_given) {
  const auto check_page = [&ctx](std::size_t samples, std::size_t series) {
    check_rows_output(ctx, "the report page", samples, 2 + series, kPageLimitBytes);
  };
  ReportStudy rs =
      report_study(ctx, o.study, o.flight, dt_given, stations_given, o.cabin, check_page);
  check_page(rs.study.t_s.size(), rs.study.series.size() + rs.flight.size());
  return rs;
}

}  // namespace

Command register_report_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write one self-contained HTML report (opens offline): interactive wind and load charts per "
      "station and model, the load envelope along the cabin, |H(jw)|, Table 1-3 parameters, short "
      "period, poles and zeros");
  add_study_options(*cmd, o->study);
  // Not add_out_option: the report goes to a file by default (--out - for stdout).
  cmd->add_option("--out", o->out, "output HTML file (written atomically; - for stdout)")
      ->check(non_empty_path_check())
      ->capture_default_str();
  add_flight_options(*cmd, o->flight, false);
  add_cabin_options(*cmd, o->cabin);
  cmd->add_option("--scan", o->scan,
                  "add the hazard map of a radar turbulence field (as hazard-map --field: "
                  "NetCDF or CSV) at the report's condition, models and stations")
      ->check(non_empty_path_check());
  cmd->add_option("--scan-variable", o->scan_variable,
                  "the scan's sigma_w variable (NetCDF) or column (CSV)")
      ->capture_default_str();
  cmd->add_option("--scan-thresholds", o->scan_thresholds,
                  "severity classes of the scan's cells, NAME=G,... (as hazard-map --thresholds)");
  cmd->add_flag("--spectra", o->spectra,
                "add the load spectra: exceedances per flight hour (with Rice's curve for von "
                "Karman turbulence) and the Welch PSD of the loads (with the model's spectrum "
                "for turbulence), per station, as exceedance and psd give them");
  return {
      cmd, [o, &ctx, cmd]() {
        const bool dt_given = cmd->count("--dt") > 0;
        const bool stations_given = cmd->count("--station") > 0;
        if (o->scan.empty() && cmd->count("--scan-variable") + cmd->count("--scan-thresholds")) {
          throw InputError("--scan-variable and --scan-thresholds need --scan FILE");
        }
        // The scan read first: a bad file fails before the study runs.
        std::optional<TurbulenceField> field;
        if (!o->scan.empty()) {
          field = for_option("--scan",
                             [&] { return read_turbulence_field(o->scan, o->scan_variable); });
        }
        std::optional<SeverityThresholds> thresholds;
        if (!o->scan_thresholds.empty()) {
          thresholds = for_option("--scan-thresholds",
                                  [&] { return SeverityThresholds::parse(o->scan_thresholds); });
        }
        ReportStudy rs = page_limited_study(ctx, *o, dt_given, stations_given);
        if (field) rs.scan = report_scan(rs, std::move(*field), thresholds);
        if (o->spectra) {
          const WindSpec wind = WindSpec::parse(o->study.wind);
          std::optional<TurbulenceSpec> turbulence;
          if (const auto* t = std::get_if<TurbulenceWind>(&wind.kind)) turbulence = t->turbulence;
          rs.spectra = for_option("--spectra", [&] { return report_spectra(rs, turbulence); });
        }
        const std::string html =
            report_html(rs, report_command_line(ctx, o->study, o->flight, dt_given, stations_given,
                                                o->out, o->cabin) +
                                section_arguments(*o));
        const std::size_t charts = report_chart_count(rs);
        write_result(ctx, o->out, html,
                     fmt::format("{} charts, {} load series of {} samples; open it in a "
                                 "browser (works offline)",
                                 charts, rs.study.series.size(), rs.study.t_s.size()),
                     input_files({WindSpec::parse(o->study.wind)}, {o->flight.flight, o->scan}));
        // JSON: the summary on stdout; with --out - stdout is the page and holds nothing
        // else (a summary after it would make it neither HTML nor JSON).
        if (ctx.json() && o->out != "-") {
          const std::string where = std::filesystem::absolute(o->out).lexically_normal().string();
          write_stdout(to_json(rs, where) + "\n");
        }
      }};
}

}  // namespace gustload::cli
