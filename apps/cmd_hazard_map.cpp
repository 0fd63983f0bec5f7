// gustload hazard-map: a radar's turbulence field sigma_w to the rms cabin load per cell,
// sigma_dn = A-bar sigma_w (hazard_map.hpp), with the map as CF NetCDF, JSON and a radar-style
// figure.
#include <fmt/format.h>

#include "commands.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/hazard_map_file.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/output/figure.hpp"
#include "gustload/output/result_json.hpp"
#include "resources.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

struct HazardMapCliOptions {
  std::string field;
  std::string variable = "sigma_w";
  std::string condition;
  ModelOptions models;
  std::vector<std::string> stations = HazardMapRequest{}.stations;
  bool cabin = false;
  CabinOptions cabin_grid;
  double scale_ft = HazardMapRequest{}.scale_ft;
  std::string cutoff = fmt::format("{}", *HazardMapRequest{}.max_frequency_hz);
  std::string thresholds;
  std::string out, netcdf, plot;
  bool stations_given = false, grid_given = false;
};

std::string zone_label(const TurbulenceLoadsRow& row) {
  const std::string d = row.station_ft == 0 ? "0" : fmt::format("{:+g}", row.station_ft);
  return row.station_name.empty() ? d : row.station_name + " " + d;
}

std::string map_text(const TurbulenceField& field, const HazardMapResult& r) {
  const CertificationCondition& c = r.factors.condition;
  std::string t = fmt::format(
      "# gustload hazard-map: sigma_dn = A-bar sigma_w per cell; {} {}: V = {} ft/s TAS; von "
      "Karman L = {} ft, cut-off {}\n",
      c.point.aircraft_name, c.point.condition_name, c.point.true_airspeed_ftps, r.factors.scale_ft,
      r.factors.max_frequency_hz ? fmt::format("{} Hz", *r.factors.max_frequency_hz)
                                 : std::string("none"));
  std::string grid;
  for (const ScanAxis& a : field.axes) {
    grid += fmt::format("{}{} {} ({}, {})", grid.empty() ? "" : " x ", a.values.size(), a.name,
                        scan_axis_role_name(a.role), a.units);
  }
  t += fmt::format("# field {} '{}' [{}]: {} = {} cells, {} missing\n", field.source,
                   field.variable, field.units, grid, r.cells, r.missing_cells);
  TextTable factors(TextTable::Units::in_header);
  factors.column({"model", "", "", 22, TextTable::Align::left})
      .column({"station", "ft", "", 14})
      .column({"A-bar", "g/(ft/s)", "{:.7f}", 18})
      .column({"map", "", "", 0, TextTable::Align::left, 2});
  for (std::size_t k = 0; k < r.factors.rows.size(); ++k) {
    const TurbulenceLoadsRow& row = r.factors.rows[k];
    const bool kept = std::find(r.zones.begin(), r.zones.end(), k) != r.zones.end();
    factors.add_row({row.spec.label(), zone_label(row), row.a_bar_g_per_ftps,
                     k == r.worst_row ? "worst zone" : (kept ? "kept" : "-")});
  }
  t += "\nA-bar per model and station (computed once each):\n" + factors.str();
  if (!r.class_names.empty()) {
    TextTable classes(TextTable::Units::in_header);
    classes.column({"class", "", "", 12, TextTable::Align::left})
        .column({"from", "g", "{:.4f}", 10})
        .column({"cells", "", "{:.0f}", 10});
    for (std::size_t k = 0; k < r.class_names.size(); ++k) {
      classes.add_row({r.class_names[k],
                       k == 0 ? std::optional<double>() : r.class_thresholds_g[k - 1],
                       static_cast<double>(r.class_counts[k])});
    }
    classes.add_row({"missing", std::optional<double>(), static_cast<double>(r.missing_cells)});
    t += "\ncells per class of the worst zone's sigma_dn:\n" + classes.str();
  }
  if (r.worst_cell) {
    const std::size_t cell = *r.worst_cell;
    // The cell's coordinates as the file gives them.
    std::string where;
    std::size_t rest = cell;
    for (std::size_t k = field.axes.size(); k-- > 0;) {
      const ScanAxis& a = field.axes[k];
      where =
          fmt::format("{} {:.6g} {}{}{}", scan_axis_role_name(a.role),
                      a.values[rest % a.values.size()], a.units, where.empty() ? "" : ", ", where);
      rest /= a.values.size();
    }
    const TurbulenceLoadsRow& w = r.factors.rows[r.worst_row];
    t += fmt::format(
        "\nworst cell: {} (cell {}): sigma_w = {:.4f} ft/s, sigma_dn = {:.4f} g at {} ({})\n",
        where, cell, field.sigma_w_ftps[cell], r.worst_sigma_dn_g[cell], zone_label(w),
        w.spec.label());
  } else {
    t += "\nworst cell: none (every cell is missing)\n";
  }
  return t;  // the factors' notes (F_g, N0) concern turbulence-loads' other columns: JSON only
}

void run_hazard_map(const Context& ctx, const HazardMapCliOptions& o) {
  check_cabin_choice(o.cabin, o.stations_given, o.grid_given);
  HazardMapRequest request;
  request.condition = ctx.condition(o.condition);
  request.models = o.models.specs(ctx);
  if (o.cabin) {
    request.cabin = cabin_grid(ctx, o.cabin_grid);
  } else {
    check_stations(ctx, o.stations);
    request.stations = o.stations;
  }
  request.scale_ft = o.scale_ft;
  if (o.cutoff == "none") {
    request.max_frequency_hz.reset();
  } else {
    request.max_frequency_hz = parse_finite_double(o.cutoff);
  }
  if (!o.thresholds.empty()) {
    request.thresholds =
        for_option("--thresholds", [&] { return SeverityThresholds::parse(o.thresholds); });
  }
  // Every target checked (and opened) before the computation; committed together.
  OutputSet files(ctx.with_aircraft({o.field}));
  OutputFile* netcdf = o.netcdf.empty() ? nullptr : &files.add(o.netcdf);
  OutputFile* plot = nullptr;
  if (!o.plot.empty()) {
    for_option("--plot", [&] { return figure_format(o.plot); });
    plot = &files.add(o.plot);
  }
  OutputFile* table = is_stdout(o.out) ? nullptr : &files.add(o.out);
  const TurbulenceField field =
      for_option("--field", [&] { return read_turbulence_field(o.field, o.variable); });
  if (ctx.json()) {
    check_rows_output(
        ctx, "the JSON output", field.cells(),
        3 + (o.cabin ? request.models.size() : request.models.size() * request.stations.size()));
  }
  const HazardMapResult r = hazard_map(ctx.aircraft(), field, request);
  std::string models;
  for (const ModelSpec& spec : request.models)
    models += (models.empty() ? "" : ", ") + spec.label();
  const std::string history =
      fmt::format("hazard-map --field {} --condition {}: {}; L = {} ft, cut-off {}", o.field,
                  r.factors.condition.point.condition_name, models, r.factors.scale_ft, o.cutoff);
  if (netcdf != nullptr) netcdf->write(hazard_map_netcdf_bytes(field, r, history));
  if (plot != nullptr) {
    plot->write(draw_hazard_map_figure(field, r, figure_format(o.plot), FigureOptions{}));
  }
  const std::string data = ctx.json() ? to_json(field, r) + "\n" : map_text(field, r);
  if (table != nullptr) table->write(data);
  files.commit();
  if (netcdf != nullptr) {
    ctx.confirm(fmt::format("wrote {} (CF NetCDF, {} cells x {} zone(s))", o.netcdf, r.cells,
                            r.zones.size()));
  }
  if (plot != nullptr) ctx.confirm(fmt::format("wrote {} (radar display of the map)", o.plot));
  if (table != nullptr) {
    ctx.confirm(fmt::format("wrote {} ({} cells, {} missing)", o.out, r.cells, r.missing_cells));
  } else {
    write_stdout(data);
  }
}

}  // namespace

Command register_hazard_map_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<HazardMapCliOptions>();
  auto* cmd = app.add_subcommand(
      "hazard-map",
      "rms cabin load per cell of a radar turbulence field: sigma_dn = A-bar sigma_w, classes, "
      "CF NetCDF and a radar-display figure");
  cmd->add_option("--field", o->field,
                  "the turbulence field: NetCDF sigma_w(range, azimuth[, elevation, time]) or a "
                  "CSV of cells (docs/turbulence.md)")
      ->required()
      ->check(non_empty_path_check());
  cmd->add_option("--variable", o->variable, "the sigma_w variable (NetCDF) or column (CSV)")
      ->capture_default_str();
  add_condition_option(*cmd, o->condition);
  add_model_options(*cmd, o->models, {.gravity = false});  // refused: theta0 = 0 (turbulence-loads)
  add_station_option(*cmd, o->stations, "station: a name or d ft from the c.g. (repeatable)");
  cmd->add_flag("--cabin", o->cabin,
                "along the cabin (--from, --to, --step-ft) instead of --station: each model's "
                "worst station");
  add_cabin_options(*cmd, o->cabin_grid);
  cmd->add_option("--scale-ft", o->scale_ft, "von Karman scale length L of A-bar, ft")
      ->check(quantity_check(Quantity::turbulence_scale))
      ->capture_default_str();
  cmd->add_option("--max-frequency-hz", o->cutoff,
                  "cut-off frequency of A-bar's integral, Hz, or 'none' (docs/gust-loads.md)")
      ->check(CLI::IsMember({"none"}) | quantity_check(Quantity::frequency))
      ->capture_default_str();
  cmd->add_option("--thresholds", o->thresholds,
                  "severity classes on the worst zone's sigma_dn, NAME=G,... ascending, e.g. "
                  "light=0.05,moderate=0.1 (no default: docs/turbulence.md)");
  add_out_option(*cmd, o->out, "the summary, or JSON with --format json");
  cmd->add_option("--netcdf", o->netcdf, "also write the map as CF NetCDF to FILE.nc")
      ->check(non_empty_path_check());
  cmd->add_option("--plot", o->plot,
                  "also draw the map as a radar display (polar range-azimuth) to "
                  "FILE.svg/.png/.pdf (gnuplot)")
      ->check(non_empty_path_check());
  return {cmd, [&ctx, o, cmd] {
            o->stations_given = cmd->count("--station") > 0;
            o->grid_given = cmd->count("--from") + cmd->count("--to") + cmd->count("--step-ft") > 0;
            run_hazard_map(ctx, *o);
          }};
}

}  // namespace gustload::cli
