// gustload hazard: trailing-window rms and peaks of the loads per model and station, or along the
// cabin with the worst zone (hazard and cabin_hazard in hazard.hpp).
#include <fmt/format.h>

#include <cmath>

#include "commands.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/output/result_json.hpp"
#include "resources.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

struct HazardCliOptions {
  StudyOptions study;
  CabinOptions cabin_grid;
  bool cabin = false;
  double window_s = HazardOptions{}.window_s;
  std::string thresholds;
  std::string out;
  bool stations_given = false, grid_given = false;  // --station; --from, --to or --step-ft
};

// Times with the decimals of the time grid, stations with those of the listed stations (one
// column never mixes 20.1 and 20.12).
std::string rows_text(const std::vector<HazardRow>& rows, int decimals) {
  using Align = TextTable::Align;
  int station_decimals = 0;
  for (const HazardRow& r : rows) {
    station_decimals = std::max(station_decimals, decimal_places(r.station_ft));
  }
  TextTable t(TextTable::Units::in_header);
  t.column({"model", "", "", 22, Align::left})
      .column({"station", "ft", "", 12})
      .column({"rms_max", "g", "{:.5f}", 12})
      .column({"t_rms_max", "s", "", 12})
      .column({"win_max", "g", "{:.5f}", 12})
      .column({"win_min", "g", "{:.5f}", 12})
      .column({"peak|dn|", "g", "{:.5f}", 12})
      .column({"t_peak", "s", "", 10})
      .column({"severity", "", "", 0, Align::left, 2});
  for (const HazardRow& r : rows) {
    const std::string d = fmt::format("{:.{}f}", r.station_ft, station_decimals);
    const std::string station = r.station_name.empty() ? d : r.station_name + " " + d;
    const std::string t_rms_max =
        std::isnan(r.rms_max_g) ? "-" : time_text(r.t_rms_max_s, decimals);
    t.add_row({r.spec.label(), station, r.rms_max_g, t_rms_max, r.window_max_g, r.window_min_g,
               r.peak_abs_g, time_text(r.t_peak_s, decimals), r.severity.value_or("-")});
  }
  return t.str();
}

void run_hazard(const Context& ctx, const HazardCliOptions& o) {
  check_cabin_choice(o.cabin, o.stations_given, o.grid_given);
  const StudyRequest request = study_request(ctx, o.study);
  HazardOptions options;
  options.window_s = o.window_s;
  if (!o.thresholds.empty()) {
    options.thresholds =
        for_option("--thresholds", [&] { return SeverityThresholds::parse(o.thresholds); });
  }
  // Only the JSON of the stations (not --cabin) has the rolling rms of every series.
  options.keep_series = ctx.json() && !o.cabin;
  const std::optional<CabinGrid> grid =
      o.cabin ? std::optional(cabin_grid(ctx, o.cabin_grid)) : std::nullopt;
  // The study's series, their rolling rms when kept, and along the cabin one model's basis.
  const std::size_t series = request.models.size() * request.stations.size();
  const std::optional<std::size_t> samples =
      check_study_memory(ctx, request, (options.keep_series ? 2 : 1) * series + (o.cabin ? 2 : 0));
  const auto check_output = [&](std::size_t n) {
    if (options.keep_series) check_rows_output(ctx, "the JSON output", n, 1 + series);
  };
  if (samples) check_output(*samples);
  const StudyResult r = run_study(ctx.aircraft(), request);
  if (!samples) check_output(r.t_s.size());
  ctx.warn(r.warnings);
  std::string json;
  const int decimals = time_decimals(r.dt_s, r.t_s.empty() ? 0.0 : r.t_s.front());
  auto header = [&](double window_s, std::size_t samples) {
    return fmt::format(
        "# gustload hazard: {} {}, wind {}, h = {} s; trailing window {} s ({} samples); dn "
        "positive down (g); rms_max, win_max and win_min refer to the window of largest rms{}\n",
        r.point.aircraft_name, r.point.condition_name, one_line(r.wind_description), r.dt_s,
        window_s, samples,
        options.thresholds ? "; severity classes from --thresholds (rms_max)" : "");
  };
  std::string text;
  std::string summary;
  if (grid) {
    const CabinHazard c = cabin_hazard(r, *grid, options);
    if (ctx.json()) json = to_json(r, *grid, c);
    text = header(c.result.window_s, c.result.window_samples);
    text += "\nworst zone per model (largest rms_max along the cabin):\n" +
            rows_text(c.worst, decimals);
    text += fmt::format(
                "\nalong the cabin ({} .. {} ft, steps of {} ft from the c.g., and the named "
                "stations):\n",
                grid->from_ft, grid->to_ft, grid->step_ft) +
            rows_text(c.result.rows, decimals);
    summary = fmt::format("{} model(s) x {} stations, window {} s", c.worst.size(),
                          c.result.rows.size() / std::max<std::size_t>(c.worst.size(), 1),
                          c.result.window_s);
  } else {
    const HazardResult h = hazard(r, options);
    if (ctx.json()) json = to_json(r, h);
    text = header(h.window_s, h.window_samples) + rows_text(h.rows, decimals);
    summary = fmt::format("{} series, window {} s", h.rows.size(), h.window_s);
  }
  write_result(ctx, o.out, ctx.json() ? json + "\n" : text, summary, input_files({request.wind}));
}

}  // namespace

Command register_hazard_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<HazardCliOptions>();
  auto* cmd = app.add_subcommand(
      "hazard", "trailing-window rms and peak loads per station, or the worst zone of the cabin");
  add_study_options(*cmd, o->study);
  cmd->add_option("--window-s", o->window_s,
                  "trailing window of the rms, s (round(window/h) samples)")
      ->check(quantity_check(Quantity::hazard_window))
      ->capture_default_str();
  cmd->add_option("--thresholds", o->thresholds,
                  "severity classes on rms_max, NAME=G,... ascending, e.g. light=0.1,moderate=0.2 "
                  "(no default: no sourced thresholds exist; docs/turbulence.md)");
  cmd->add_flag("--cabin", o->cabin,
                "along the cabin (--from, --to, --step-ft) instead of --station: the worst zone");
  add_cabin_options(*cmd, o->cabin_grid);
  add_out_option(*cmd, o->out, "the table, or JSON with --format json");
  return {cmd, [&ctx, o, cmd] {
            o->stations_given = cmd->count("--station") > 0;
            o->grid_given = cmd->count("--from") + cmd->count("--to") + cmd->count("--step-ft") > 0;
            run_hazard(ctx, *o);
          }};
}

}  // namespace gustload::cli
