// gustload predict: per radar scan of the wind ahead, a forecast of the loads of every model and
// station (or the cabin's worst zone), with lead times, hazard alerts and the noise's sigma
// (Predictor, analysis/forecast.hpp; scans read by io/scan_reader.hpp). Output is flushed per
// scan, so it works behind a pipe from a live feed.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/io/scan_reader.hpp"
#include "gustload/output/result_json.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

struct PredictCliOptions {
  std::string scans;
  std::string condition;
  ModelOptions models;
  std::vector<std::string> stations = ForecastRequest{}.stations;
  double dt_s = ForecastRequest{}.dt_s;
  double window_s = ForecastRequest{}.window_s;
  std::string thresholds;
  double noise_ftps = ForecastRequest{}.noise_ftps;
  bool cabin = false;
  CabinOptions cabin_grid;
  std::string out;
  bool stations_given = false, grid_given = false;
};

TextTable scan_table(bool noise) {
  using Align = TextTable::Align;
  TextTable t(TextTable::Units::in_header);
  t.column({"t", "s", "", 10})
      .column({"horizon", "s", "", 11})
      .column({"worst model", "", "", 24, Align::left, 2})
      .column({"station", "", "", 14, Align::left})
      .column({"peak|dn|", "g", "{:.4f}", 12})
      .column({"lead", "s", "", 9})
      .column({"rms_max", "g", "{:.4f}", 12});
  if (noise) t.column({"sigma", "g", "{:.4f}", 10});
  t.column({"alert", "", "", 0, Align::left, 2});
  return t;
}

std::string station_text(double d_ft, const std::string& name) {
  return name.empty() ? fmt::format("{} ft", d_ft) : fmt::format("{} {} ft", name, d_ft);
}

// One line: the row of largest peak |dn| and the highest alert (earliest among equals).
std::string scan_line(const Forecast& f, bool noise, int decimals) {
  const ForecastRow* worst = &f.rows.front();
  for (const ForecastRow& r : f.rows) {
    if (r.peak_abs_g > worst->peak_abs_g) worst = &r;
  }
  const ForecastAlert* alert = nullptr;
  for (const ForecastAlert& a : f.alerts) {
    if (!alert || a.threshold_g > alert->threshold_g ||
        (a.threshold_g == alert->threshold_g && a.lead_time_s < alert->lead_time_s)) {
      alert = &a;
    }
  }
  const std::string alert_text =
      alert ? fmt::format("{} ({} g) {} at {} in {} s", alert->level, alert->threshold_g,
                          alert->spec.label(), station_text(alert->station_ft, alert->station_name),
                          time_text(alert->lead_time_s, decimals))
            : "-";
  TextTable t = scan_table(noise);
  std::vector<TextTable::Cell> cells = {time_text(f.t_s, decimals),
                                        time_text(f.horizon_s, decimals),
                                        worst->spec.label(),
                                        station_text(worst->station_ft, worst->station_name),
                                        worst->peak_abs_g,
                                        time_text(worst->lead_time_s, decimals),
                                        worst->rms_max_g};
  if (noise) cells.emplace_back(worst->sigma_noise_g);
  cells.emplace_back(alert_text);
  t.add_row(cells);
  return t.rows();
}

void run_predict(const Context& ctx, const PredictCliOptions& o) {
  check_cabin_choice(o.cabin, o.stations_given, o.grid_given);
  ForecastRequest q;
  q.condition = ctx.condition(o.condition);
  q.models = o.models.specs(ctx);
  q.dt_s = o.dt_s;
  q.window_s = o.window_s;
  q.noise_ftps = o.noise_ftps;
  if (!o.thresholds.empty()) {
    q.thresholds =
        for_option("--thresholds", [&] { return SeverityThresholds::parse(o.thresholds); });
  }
  if (o.cabin) {
    q.stations.clear();
    q.cabin = cabin_grid(ctx, o.cabin_grid);
  } else {
    check_stations(ctx, o.stations);
    q.stations = o.stations;
  }
  Predictor predictor(ctx.aircraft(), q);
  std::unique_ptr<ScanReader> reader =
      o.scans == "-" ? json_lines_scan_reader(std::cin, "standard input")
                     : for_option("--scans", [&] { return open_scan_file(o.scans); });
  StreamedOutput out(
      ctx, o.out, o.scans == "-" ? std::vector<std::string>{} : std::vector<std::string>{o.scans});
  const bool noise = q.noise_ftps > 0;
  const int decimals = time_decimals(q.dt_s);
  if (!ctx.json()) {
    const FlightPoint& p = predictor.point();
    out.write(fmt::format(
        "# gustload predict: {} {}, V = {} ft/s, h = {} s, trailing window {} s; scans from {}; "
        "dn positive down (g); per scan the row of largest peak |dn| over the forecast, lead = "
        "t_peak - t; rms_max over past and forecast loads{}{}\n",
        p.aircraft_name, p.condition_name, p.true_airspeed_ftps, q.dt_s, predictor.window_s(),
        reader->name(),
        noise ? fmt::format("; sigma: radar noise {} ft/s per bin", q.noise_ftps) : "",
        q.thresholds ? "; alerts from --thresholds (rms)" : ""));
    out.write(scan_table(noise).header());
    if (out.to_stdout()) finish_stdout();
  }
  std::size_t forecasts = 0;
  std::size_t refused = 0;
  RadarScan scan;
  for (;;) {
    try {
      if (!reader->next(scan)) break;
    } catch (const InputError& e) {
      if (!reader->recoverable()) throw;
      ctx.warn(fmt::format("{}; line skipped, the stream goes on", e.what()));
      ++refused;
      continue;
    }
    Forecast f;
    try {
      f = predictor.update(scan.t_s, scan.range_ft, scan.wg_ftps);
    } catch (const InputError& e) {
      ctx.warn(fmt::format("{}, line {}: {}; scan skipped", reader->name(), scan.line, e.what()));
      ++refused;
      continue;
    }
    for (const std::string& note : f.notes) {
      ctx.note(
          fmt::format("{}, line {} (t = {} s): {}", reader->name(), scan.line, scan.t_s, note));
    }
    out.write(ctx.json() ? to_json(f) + "\n" : scan_line(f, noise, decimals));
    if (out.to_stdout()) finish_stdout();  // flushed per scan: a pipe sees each forecast at once
    ++forecasts;
  }
  const std::string summary = fmt::format("{} forecast(s), {} scan(s) skipped", forecasts, refused);
  out.finish(ctx, summary);
  if (refused > 0) {
    throw InputError(fmt::format("{}: {} (see the warnings above)", reader->name(), summary));
  }
}

}  // namespace

Command register_predict_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<PredictCliOptions>();
  auto* cmd = app.add_subcommand(
      "predict",
      "forecast the loads per radar scan of the wind ahead: lead times, alerts, noise sigma");
  cmd->add_option("--scans", o->scans,
                  "scans: a JSON-lines, CSV or NetCDF file, or - for JSON lines on standard input "
                  "(docs/turbulence.md)")
      ->required()
      ->check(non_empty_path_check());
  add_condition_option(*cmd, o->condition);
  add_model_options(*cmd, o->models);
  add_station_option(*cmd, o->stations, "station: name or ft, positive forward (repeatable)")
      ->capture_default_str();
  add_dt_option(*cmd, o->dt_s);
  cmd->add_option("--window-s", o->window_s,
                  "trailing window of the rms over past and forecast loads, s")
      ->check(quantity_check(Quantity::hazard_window))
      ->capture_default_str();
  cmd->add_option("--thresholds", o->thresholds,
                  "alert levels on the trailing rms, NAME=G,... ascending (no default)");
  cmd->add_option("--noise-ftps", o->noise_ftps,
                  "radar noise per bin (white), ft/s: each forecast's sigma at its peak")
      ->check(quantity_check(Quantity::gust_velocity))
      ->capture_default_str();
  cmd->add_flag("--cabin", o->cabin,
                "along the cabin (--from, --to, --step-ft): the exact envelope's worst zone");
  add_cabin_options(*cmd, o->cabin_grid);
  add_out_option(*cmd, o->out, "the per-scan lines, or JSON lines with --format json");
  return {cmd, [&ctx, o, cmd] {
            o->stations_given = cmd->count("--station") > 0;
            o->grid_given = cmd->count("--from") + cmd->count("--to") + cmd->count("--step-ft") > 0;
            run_predict(ctx, *o);
          }};
}

}  // namespace gustload::cli
