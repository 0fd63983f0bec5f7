// gustload exceedance: level-crossing (exceedance) counts of the loads per model and station over
// wind records (files, folders, .npy arrays, N synthetic realizations, or one wind spec) and of
// measured accelerometer channels, per flight hour and per nautical mile, with Rice's curve where
// the input is von Karman turbulence (exceedance.hpp). A text table, CSV (--csv) or JSON; --plot
// draws the up-crossing rates on a log axis, Rice's curves dashed.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <sstream>

#include "commands.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/output/figure.hpp"
#include "gustload/output/report.hpp"
#include "gustload/output/result_json.hpp"
#include "resources.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

struct ExceedanceOptions {
  std::vector<std::string> inputs;
  std::string condition;
  ModelOptions models;
  std::vector<std::string> stations = BatchFilesRequest{}.stations;
  double dt_s = BatchFilesRequest{}.dt_s;
  std::size_t synthetic = BatchFilesRequest{}.synthetic;
  std::string wind = BatchFilesRequest{}.synthetic_wind.text;
  bool wind_given = false;  // set from the parser: --wind alone is one record
  double duration_s = BatchFilesRequest{}.duration_s;
  std::uint64_t seed = BatchFilesRequest{}.seed;
  unsigned threads = BatchFilesRequest{}.threads;
  double max_gap_s = BatchFilesRequest{}.max_gap_s;
  std::string levels;
  double step_g = ExceedanceRequest{}.step_g;
  std::string count = "crossings";
  double dead_band_g = ExceedanceRequest{}.counting.dead_band_g;
  std::optional<double> fg;
  std::string flight;
  std::vector<std::string> channels;
  bool csv = false;
  std::string out, plot;
  bool no_progress = false;
};

std::vector<double> parse_levels(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> y = parse_finite_double(item);
    if (!y) throw InputError(fmt::format("level '{}' is not a number", item));
    out.push_back(*y);
  }
  if (out.empty()) throw InputError("no level given");
  return out;
}

std::string row_label(const ExceedanceRow& row, LegendText text) {
  const std::string station = station_legend(row.station_name, row.station_ft);
  if (row.spec) return paper_model_legend(*row.spec, text) + ", " + station;
  return "Flight " + row.channel + ", " + station;
}

std::string header_line(const ExceedanceResult& r) {
  return fmt::format(
      "# gustload exceedance: aircraft {}, condition {}, V = {} ft/s TAS; {} wind record(s) at "
      "h = {} s{}{}; dn = load increment, positive down; up-crossings of +y, down-crossings of -y "
      "(docs/spectra.md)\n",
      one_line(r.point.aircraft_name), one_line(r.point.condition_name), r.point.true_airspeed_ftps,
      r.records, r.dt_s, r.turbulence ? ", " + r.turbulence->label() : "",
      r.flight.empty() ? "" : "; flight record " + one_line(r.flight));
}

std::string exceedance_text(const ExceedanceResult& r) {
  std::string text = header_line(r);
  for (const ExceedanceRow& row : r.rows) {
    const LevelCrossings& c = row.counts;
    text += fmt::format("\n{}: {} record(s), {:.4f} h, max {:.4f} g, min {:.4f} g, rms {:.4f} g",
                        row_label(row, LegendText::unicode), c.records, c.duration_s() / 3600,
                        c.max_g, c.min_g, c.rms_g());
    if (row.sigma_g)
      text += fmt::format("; Rice: sigma {:.4f} g, N0 {:.4f} Hz", *row.sigma_g, *row.n0_hz);
    if (row.design_dn_g) text += fmt::format("; CS-25.341(b) design dn {:.4f} g", *row.design_dn_g);
    text += "\n";
    TextTable t(TextTable::Units::row, "  ");
    t.column({"level", "g", "{:.4f}", 8});
    t.column({"up", "count", "{:.0f}", 9});
    t.column({"down", "count", "{:.0f}", 9});
    t.column({"up", "1/h", "{:.4g}", 10});
    t.column({"down", "1/h", "{:.4g}", 10});
    t.column({"up", "1/nmi", "{:.4g}", 10});
    if (c.options.peaks) {
      t.column({"peaks+", "count", "{:.0f}", 9});
      t.column({"peaks-", "count", "{:.0f}", 9});
    }
    if (!row.rice_up_per_hour.empty()) {
      t.column({"Rice up", "1/h", "{:.4g}", 10});
      t.column({"sampled", "1/h", "{:.4g}", 10});
    }
    const auto up_h = c.per_hour(c.up), down_h = c.per_hour(c.down);
    const auto up_nmi = c.per_nmi(c.up, r.point.true_airspeed_ftps);
    for (std::size_t i = 0; i < c.levels_g.size(); ++i) {
      std::vector<TextTable::Cell> cells = {c.levels_g[i],
                                            static_cast<double>(c.up[i]),
                                            static_cast<double>(c.down[i]),
                                            up_h[i],
                                            down_h[i],
                                            up_nmi[i]};
      if (c.options.peaks) {
        cells.emplace_back(static_cast<double>(c.positive_peaks[i]));
        cells.emplace_back(static_cast<double>(c.negative_peaks[i]));
      }
      if (!row.rice_up_per_hour.empty()) {
        cells.emplace_back(row.rice_up_per_hour[i]);
        cells.emplace_back(row.sampled_up_per_hour[i]);
      }
      t.add_row(cells);
    }
    text += t.str();
  }
  for (const std::string& note : r.notes) text += "# note: " + note + "\n";
  return text;
}

std::string exceedance_csv(const ExceedanceResult& r) {
  std::string text = header_line(r);
  text +=
      "model,lag [1/s],channel,station,d [ft],duration [s],level [g],up,down,up [1/h],"
      "down [1/h],up [1/nmi],down [1/nmi],positive_peaks,negative_peaks,rice_up [1/h],"
      "sampled_gaussian_up [1/h]\n";
  auto it = std::back_inserter(text);
  for (const ExceedanceRow& row : r.rows) {
    const LevelCrossings& c = row.counts;
    const auto up_h = c.per_hour(c.up), down_h = c.per_hour(c.down);
    const auto up_nmi = c.per_nmi(c.up, r.point.true_airspeed_ftps);
    const auto down_nmi = c.per_nmi(c.down, r.point.true_airspeed_ftps);
    const std::string model = row.spec ? fmt::format("{}", model_number(row.spec->kind)) : "";
    const std::string lag =
        row.spec && row.spec->has_lag() ? fmt::format("{}", row.spec->lag_per_s) : "";
    for (std::size_t i = 0; i < c.levels_g.size(); ++i) {
      fmt::format_to(
          it, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", model, lag,
          csv_field(row.channel), csv_field(row.station_name), row.station_ft, c.duration_s(),
          c.levels_g[i], c.up[i], c.down[i], up_h[i], down_h[i], up_nmi[i], down_nmi[i],
          c.options.peaks ? fmt::format("{}", c.positive_peaks[i]) : "",
          c.options.peaks ? fmt::format("{}", c.negative_peaks[i]) : "",
          row.rice_up_per_hour.empty() ? "" : fmt::format("{}", row.rice_up_per_hour[i]),
          row.sampled_up_per_hour.empty() ? "" : fmt::format("{}", row.sampled_up_per_hour[i]));
    }
  }
  return text;
}

// Up-crossings per flight hour against the level, solid, and Rice's curve in the same colour,
// dashed, down to a tenth of the smallest rate counted (below it the curve only squeezes the
// axis).
XYChart exceedance_chart(const ExceedanceResult& r, std::vector<XYStyle>& styles) {
  XYChart chart{"Load level y, g", "Up-crossings of +y per hour", false, true, {}};
  for (std::size_t k = 0; k < r.rows.size(); ++k) {
    const ExceedanceRow& row = r.rows[k];
    const LevelCrossings& c = row.counts;
    const auto rate = c.per_hour(c.up);
    XYSeries counted{row_label(row, LegendText::unicode), {}, {}};
    double lowest = 0;
    for (std::size_t i = 0; i < rate.size(); ++i) {
      if (rate[i] <= 0) continue;
      counted.x.push_back(c.levels_g[i]);
      counted.y.push_back(rate[i]);
      lowest = lowest == 0 ? rate[i] : std::min(lowest, rate[i]);
    }
    if (counted.x.size() >= 2) {
      chart.series.push_back(std::move(counted));
      styles.push_back({k, false});
    }
    if (row.rice_up_per_hour.empty()) continue;
    XYSeries rice{"Rice, " + row_label(row, LegendText::unicode), {}, {}};
    for (std::size_t i = 0; i < rate.size(); ++i) {
      if (row.rice_up_per_hour[i] < 0.1 * lowest) break;
      rice.x.push_back(c.levels_g[i]);
      rice.y.push_back(row.rice_up_per_hour[i]);
    }
    if (rice.x.size() >= 2) {
      chart.series.push_back(std::move(rice));
      styles.push_back({k, true});
    }
  }
  if (chart.series.empty()) {
    throw InputError("--plot: no curve of at least two levels with crossings to draw");
  }
  return chart;
}

void run_exceedance(const Context& ctx, const ExceedanceOptions& o) {
  ExceedanceRequest q;
  BatchFilesRequest& b = q.batch;
  b.condition = ctx.condition(o.condition);
  b.models = o.models.models.empty() ? std::vector<ModelSpec>{} : o.models.specs(ctx);
  b.stations = o.stations;
  check_stations(ctx, b.stations);
  b.dt_s = o.dt_s;
  b.inputs = o.inputs;
  // --wind alone is one record, as simulate takes it; --synthetic N gives N of it.
  b.synthetic = o.synthetic > 0 ? o.synthetic : (o.wind_given && o.inputs.empty() ? 1 : 0);
  b.synthetic_wind = for_option("--wind", [&] { return WindSpec::parse(o.wind); });
  b.duration_s = o.duration_s;
  b.seed = o.seed;
  b.threads = o.threads;
  b.max_gap_s = o.max_gap_s;
  b.force = ctx.force;
  const bool winds = b.synthetic > 0 || !b.inputs.empty();
  if (winds && b.models.empty()) throw InputError("--model: wind records need at least one model");
  if (!winds && !o.models.models.empty()) {
    throw InputError(
        "--model: no wind record to run the models on (give --wind, --synthetic or "
        "wind files)");
  }
  if (!o.levels.empty()) {
    q.levels_g = for_option("--levels-g", [&] {
      std::vector<double> levels = parse_levels(o.levels);
      (void)empty_level_crossings(levels, o.dt_s);  // each in range, strictly ascending
      return levels;
    });
  }
  q.step_g = o.step_g;
  q.counting.peaks = o.count == "peaks";
  q.counting.dead_band_g = o.dead_band_g;
  q.fg = o.fg;
  q.flight = o.flight;
  if (!o.channels.empty()) {
    if (o.flight.empty()) throw InputError("--channel: needs --flight");
    q.channels =
        for_option("--channel", [&] { return parse_channels(ctx.aircraft(), o.channels); });
  } else if (!o.flight.empty()) {
    throw InputError("--flight: give its channels with --channel STATION=COLUMN");
  }
  std::vector<std::string> read = winds ? batch_input_files(b) : std::vector<std::string>{};
  if (b.synthetic > 0) {
    for (const std::string& f : input_files({b.synthetic_wind})) read.push_back(f);
  }
  if (!o.flight.empty()) read.push_back(o.flight);
  OutputSet files(ctx.with_aircraft(read));
  OutputFile* figure = nullptr;
  if (!o.plot.empty()) {
    figure_format(o.plot);
    figure = &files.add(o.plot);
  }
  OutputFile* table = is_stdout(o.out) ? nullptr : &files.add(o.out);
  ProgressBar bar("exceedance records", !o.no_progress);
  const ExceedanceResult r = exceedance(
      ctx.aircraft(), q, [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.finish();
  ctx.warn(r.warnings);
  const std::string data = ctx.json() ? to_json(r) + "\n"
                           : o.csv    ? exceedance_csv(r)
                                      : exceedance_text(r);
  std::size_t curves = 0;
  if (figure) {
    std::vector<XYStyle> styles;
    const XYChart chart = exceedance_chart(r, styles);
    curves = chart.series.size();
    FigureOptions options;
    options.height_px = 500 + 20 * static_cast<int>(std::min<std::size_t>(curves, 200));  // key
    figure->write(draw_xy_figure(chart, figure_format(o.plot), options, styles));
  }
  if (table) table->write(data);
  files.commit();
  if (figure) ctx.confirm(fmt::format("wrote {} ({} curves)", o.plot, curves));
  if (table) {
    ctx.confirm(fmt::format("wrote {} ({} rows)", o.out, r.rows.size()));
  } else {
    write_stdout(data);
  }
}

}  // namespace

Command register_exceedance_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ExceedanceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "exceedance",
      "exceedance (level-crossing) counts per flight hour of the loads of wind records per model "
      "and station, and of measured accelerometer channels, with Rice's curve for turbulence");
  cmd->add_option("inputs", o->inputs,
                  "wind files (CSV, NetCDF, .npy arrays [records, samples] at --dt) or "
                  "directories of them, as batch takes them");
  add_condition_option(*cmd, o->condition);
  add_model_options(*cmd, o->models, {.required = false});
  add_station_option(*cmd, o->stations,
                     "station: cg, fwd, aft, a TOML name, or d in ft, positive forward "
                     "(repeatable; default: every station of the aircraft)");
  add_dt_option(*cmd, o->dt_s);
  CLI::Option* wind = add_wind_option(
      *cmd, o->wind, "wind spec (docs/wind.md): one record, or the --synthetic records' spec");
  wind->capture_default_str();
  cmd->add_option("--synthetic", o->synthetic,
                  "N synthetic realizations of --wind, seeds --seed, --seed + 1, ...")
      ->check(quantity_check(Quantity::record_count));
  add_duration_option(*cmd, o->duration_s,
                      "length of each synthetic record, s (0: its natural length); truncates "
                      "files");
  add_seed_option(*cmd, o->seed, "seed of the (first) synthetic record");
  cmd->add_option("--threads", o->threads, "worker threads (0: every core)")
      ->check(quantity_check(Quantity::threads))
      ->capture_default_str();
  add_max_gap_option(*cmd, o->max_gap_s);
  cmd->add_option("--levels-g", o->levels,
                  "levels y >= 0, g, comma-separated and ascending (e.g. 0.05,0.1,0.2)");
  cmd->add_option("--step-g", o->step_g,
                  "without --levels-g: levels 0, S, 2S, ... up to each row's largest |dn|, g")
      ->check(quantity_check(Quantity::load_level))
      ->capture_default_str();
  cmd->add_option("--count", o->count,
                  "crossings (up- and down-crossings), or peaks (also peaks between crossings of "
                  "dn = 0)")
      ->check(CLI::IsMember({"crossings", "peaks"}))
      ->capture_default_str();
  cmd->add_option("--dead-band-g", o->dead_band_g,
                  "dead band b of the peak count, g: an excursion ends only beyond -b or +b")
      ->check(quantity_check(Quantity::load_level))
      ->capture_default_str();
  cmd->add_option("--fg", o->fg,
                  "alleviation factor F_g for the CS-25.341(b) design dn (default: the aircraft "
                  "file's [certification])")
      ->check(quantity_check(Quantity::alleviation_factor));
  cmd->add_option("--flight", o->flight,
                  "measured accelerometer record (docs/validation.md) to count next to the "
                  "predictions")
      ->check(non_empty_path_check());
  cmd->add_option("--channel", o->channels,
                  "STATION=COLUMN: a station and the --flight record's column for it "
                  "(repeatable)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_flag("--csv", o->csv, "CSV instead of the text table (one row per row and level)");
  add_out_option(*cmd, o->out, "the table (text or CSV), or JSON with --format json");
  cmd->add_option("--plot", o->plot,
                  "also draw the up-crossing rates per flight hour on a log axis, Rice's curves "
                  "dashed, to FILE.svg/.png/.pdf (gnuplot)")
      ->check(non_empty_path_check());
  cmd->add_flag("--no-progress", o->no_progress, "no progress bar even on a terminal");
  return {cmd, [&ctx, o, wind] {
            o->wind_given = wind->count() > 0;
            run_exceedance(ctx, *o);
          }};
}

}  // namespace gustload::cli
