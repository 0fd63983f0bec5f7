// gustload tuned-gust and turbulence-loads: the CS-25.341(a) tuned 1-cosine gust and the
// CS-25.341(b) continuous-turbulence A-bar and N0 (gust_loads.hpp).
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "gustload/csv.hpp"
#include "gustload/figure.hpp"
#include "gustload/gust_loads.hpp"
#include "gustload/report.hpp"

namespace gustload::cli {
namespace {

/// --speed, --fg, --station, --model/--lag, --condition: shared by both commands.
struct CertificationOptions {
  std::string condition;
  ModelOptions models;
  std::vector<std::string> stations{"cg"};
  std::string speed = "vc";
  std::optional<double> fg;
};

void add_certification_options(CLI::App& cmd, CertificationOptions& o) {
  add_condition_option(cmd, o.condition);
  add_model_options(cmd, o.models);
  add_station_option(cmd, o.stations, "station: a name or d ft from the c.g. (repeatable)");
  cmd.add_option("--speed", o.speed, "design speed: vc (reference gusts) or vd (half)")
      ->check(CLI::IsMember({"vc", "vd"}))
      ->capture_default_str();
  cmd.add_option("--fg", o.fg,
                 "flight profile alleviation factor F_g (default: from the aircraft file's "
                 "[certification] weights and Z_mo)")
      ->check(quantity_check(Quantity::alleviation_factor));
}

std::string series_label(const ModelSpec& spec, const std::string& station, double d_ft) {
  return paper_model_legend(spec, LegendText::unicode) + ", " + station_legend(station, d_ft);
}

/// --plot FILE: the figure of the command (svg, png or pdf by extension), drawn by gnuplot.
void plot_if_asked(const Context& ctx, const std::string& path, const XYChart& chart) {
  if (path.empty()) return;
  write_xy_figure(chart, path, FigureOptions{});
  ctx.confirm(fmt::format("wrote {} ({} curves)", path, chart.series.size()));
}

std::string station_label(const std::string& name, double d_ft) {
  return name.empty() ? fmt::format("{:+g}", d_ft) : name;
}

std::string header(const CertificationCondition& c) {
  return fmt::format(
      "# {} {}: altitude {} ft, V = {} ft/s TAS, sigma = rho/rho0 = {:.6g}, speed {}; F_g = {} "
      "({})\n",
      c.point.aircraft_name, c.point.condition_name, c.altitude_ft, c.point.true_airspeed_ftps,
      c.density_ratio, design_speed_name(c.speed), c.fg ? fmt::format("{:.6g}", *c.fg) : "none",
      c.fg_source);
}

std::string tuned_text(const TunedGustResult& r) {
  std::string t =
      "# gustload tuned-gust (CS-25.341(a)): 1-cos gust U_ds = U_ref F_g (H/350 "
      "ft)^(1/6), exact response; dn positive down for a positive (down) gust\n";
  t += header(r.condition);
  t += fmt::format("# U_ref = {:.6g} ft/s EAS\n", r.u_ref_eas_ftps);
  constexpr const char* kRow =
      "{:>6} {:>7} {:>9} {:>8} {:>11} {:>10} {:>10} {:>10} {:>8} {:>9} {:>9}\n";
  t += fmt::format(kRow, "model", "L", "station", "H", "U_ds", "peak|dn|", "dn_max", "dn_min",
                   "t_peak", "1+|dn|", "1-|dn|");
  t += fmt::format(kRow, "", "[1/s]", "[ft]", "[ft]", "[ft/s TAS]", "[g]", "[g]", "[g]", "[s]",
                   "[g]", "[g]");
  for (const TunedGustRow& row : r.rows) {
    const double p = row.response.peak_abs_g();
    t += fmt::format(
        "{:>6} {:>7} {:>9} {:>8.2f} {:>11.4f} {:>10.5f} {:>10.5f} {:>10.5f} {:>8.4f} "
        "{:>9.5f} {:>9.5f}\n",
        row.spec.number, row.spec.number == 4 ? fmt::format("{:g}", row.spec.lag_per_s) : "-",
        station_label(row.station_name, row.station_ft), row.critical_h_ft, row.u_ds_tas_ftps, p,
        row.response.dn_max_g, row.response.dn_min_g, row.response.t_peak_s(), 1 + p, 1 - p);
  }
  for (const auto& n : r.notes) t += "# note: " + n + "\n";
  return t;
}

nlohmann::json tuned_json(const TunedGustResult& r) {
  nlohmann::json out;
  out["aircraft"] = r.condition.point.aircraft_name;
  out["condition"] = r.condition.point.condition_name;
  out["altitude_ft"] = r.condition.altitude_ft;
  out["true_airspeed_ftps"] = r.condition.point.true_airspeed_ftps;
  out["speed"] = design_speed_name(r.condition.speed);
  out["u_ref_eas_ftps"] = r.u_ref_eas_ftps;
  out["fg"] = r.fg;
  out["fg_source"] = r.condition.fg_source;
  out["sigma"] = r.condition.density_ratio;
  out["rows"] = nlohmann::json::array();
  for (const TunedGustRow& row : r.rows) {
    const double p = row.response.peak_abs_g();
    out["rows"].push_back({{"model", row.spec.number},
                           {"lag_per_s", lag_json(row.spec)},
                           {"station_ft", row.station_ft},
                           {"station", row.station_name},
                           {"critical_h_ft", row.critical_h_ft},
                           {"u_ds_tas_ftps", row.u_ds_tas_ftps},
                           {"peak_abs_g", p},
                           {"dn_max_g", row.response.dn_max_g},
                           {"dn_min_g", row.response.dn_min_g},
                           {"t_peak_s", row.response.t_peak_s()},
                           {"n_max_g", 1 + p},
                           {"n_min_g", 1 - p}});
  }
  out["curves"] = nlohmann::json::array();
  for (const TunedGustCurve& c : r.curves) {
    out["curves"].push_back({{"model", c.spec.number},
                             {"lag_per_s", lag_json(c.spec)},
                             {"station_ft", c.station_ft},
                             {"h_ft", c.h_ft},
                             {"peak_abs_g", c.peak_abs_g}});
  }
  out["notes"] = r.notes;
  return out;
}

std::string turbulence_text(const TurbulenceLoadsResult& r) {
  std::string t =
      "# gustload turbulence-loads (CS-25.341(b)): von Karman, A-bar = sqrt(int |H|^2 "
      "Phi dw), N0 [Hz], design dn = A-bar U_sigma\n";
  t += header(r.condition);
  t += fmt::format(
      "# L = {} ft; cut-off {}; {}; U_sigma_ref = {}\n", r.scale_ft,
      r.max_frequency_hz ? fmt::format("{} Hz", *r.max_frequency_hz)
                         : std::string("none (to infinity)"),
      r.dt_s ? fmt::format("discrete model, h = {} s", *r.dt_s) : std::string("continuous model"),
      r.u_sigma_ref_tas_ftps ? fmt::format("{} ft/s TAS", *r.u_sigma_ref_tas_ftps)
                             : std::string("none"));
  constexpr const char* kRow = "{:>6} {:>7} {:>9} {:>12} {:>9} {:>11} {:>10} {:>12}\n";
  t += fmt::format(kRow, "model", "L", "station", "A-bar", "N0", "U_sigma", "design dn",
                   "A-bar at 2fc");
  t += fmt::format(kRow, "", "[1/s]", "[ft]", "[g/(ft/s)]", "[Hz]", "[ft/s TAS]", "[g]",
                   "[g/(ft/s)]");
  auto opt = [](const std::optional<double>& v, const char* f) {
    return v ? fmt::format(fmt::runtime(f), *v) : std::string("-");
  };
  for (const TurbulenceLoadsRow& row : r.rows) {
    t += fmt::format("{:>6} {:>7} {:>9} {:>12.7f} {:>9} {:>11} {:>10} {:>12}\n", row.spec.number,
                     row.spec.number == 4 ? fmt::format("{:g}", row.spec.lag_per_s) : "-",
                     station_label(row.station_name, row.station_ft), row.a_bar_g_per_ftps,
                     opt(row.n0_hz, "{:.4f}"), opt(row.u_sigma_tas_ftps, "{:.3f}"),
                     opt(row.design_dn_g, "{:.5f}"),
                     opt(row.a_bar_at_twice_cutoff_g_per_ftps, "{:.7f}"));
  }
  for (const auto& n : r.notes) t += "# note: " + n + "\n";
  return t;
}

nlohmann::json turbulence_json(const TurbulenceLoadsResult& r) {
  nlohmann::json out;
  out["aircraft"] = r.condition.point.aircraft_name;
  out["condition"] = r.condition.point.condition_name;
  out["altitude_ft"] = r.condition.altitude_ft;
  out["speed"] = design_speed_name(r.condition.speed);
  out["fg"] = optional_json(r.condition.fg);
  out["fg_source"] = r.condition.fg_source;
  out["scale_ft"] = r.scale_ft;
  out["max_frequency_hz"] = optional_json(r.max_frequency_hz);
  out["dt_s"] = optional_json(r.dt_s);
  out["u_sigma_ref_tas_ftps"] = optional_json(r.u_sigma_ref_tas_ftps);
  out["rows"] = nlohmann::json::array();
  for (const TurbulenceLoadsRow& row : r.rows) {
    out["rows"].push_back({{"model", row.spec.number},
                           {"lag_per_s", lag_json(row.spec)},
                           {"station_ft", row.station_ft},
                           {"station", row.station_name},
                           {"a_bar_g_per_ftps", row.a_bar_g_per_ftps},
                           {"n0_hz", optional_json(row.n0_hz)},
                           {"u_sigma_tas_ftps", optional_json(row.u_sigma_tas_ftps)},
                           {"design_dn_g", optional_json(row.design_dn_g)},
                           {"a_bar_at_twice_cutoff_g_per_ftps",
                            optional_json(row.a_bar_at_twice_cutoff_g_per_ftps)}});
  }
  out["notes"] = r.notes;
  return out;
}

}  // namespace

Command register_tuned_gust_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<CertificationOptions>();
  auto h_range = std::make_shared<std::pair<double, double>>(30.0, 350.0);
  auto out = std::make_shared<std::string>();
  auto plot = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "tuned-gust", "CS-25.341(a) tuned 1-cosine gust: critical H and peak load per model/station");
  add_certification_options(*cmd, *o);
  cmd->add_option("--h-min", h_range->first, "smallest gust gradient distance H searched, ft")
      ->check(quantity_check(Quantity::gust_gradient))
      ->capture_default_str();
  cmd->add_option("--h-max", h_range->second, "largest gust gradient distance H searched, ft")
      ->check(quantity_check(Quantity::gust_gradient))
      ->capture_default_str();
  add_out_option(*cmd, *out, "the table, or JSON with --format json");
  cmd->add_option("--plot", *plot,
                  "also draw the tuning curves (peak |dn| against H per model and station) to "
                  "FILE.svg/.png/.pdf (gnuplot)");
  return {
      cmd, [&ctx, o, h_range, out, plot] {
        TunedGustRequest request;
        request.condition = ctx.condition(o->condition);
        request.models = o->models.specs(ctx);
        request.stations = o->stations;
        request.speed = parse_design_speed(o->speed);
        request.fg = o->fg;
        request.h_min_ft = h_range->first;
        request.h_max_ft = h_range->second;
        const TunedGustResult r = tuned_gust(ctx.aircraft(), request);
        if (!plot->empty()) {
          XYChart chart{"Gust gradient distance H, ft", "Peak |dn| over time, g", false, false, {}};
          for (std::size_t i = 0; i < r.curves.size(); ++i) {
            chart.series.push_back(
                {series_label(r.curves[i].spec, r.rows[i].station_name, r.curves[i].station_ft),
                 r.curves[i].h_ft, r.curves[i].peak_abs_g});
          }
          plot_if_asked(ctx, *plot, chart);
        }
        write_result(ctx, *out, ctx.json() ? tuned_json(r).dump(2) + "\n" : tuned_text(r),
                     fmt::format("{} row(s)", r.rows.size()));
      }};
}

Command register_turbulence_loads_command(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<CertificationOptions>();
  auto scale = std::make_shared<double>(2500.0);
  auto cutoff = std::make_shared<std::string>("25");
  auto dt = std::make_shared<std::optional<double>>();
  auto out = std::make_shared<std::string>();
  auto plot = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("turbulence-loads",
                                 "CS-25.341(b) continuous turbulence: A-bar, N0 and design load");
  add_certification_options(*cmd, *o);
  cmd->add_option("--scale-ft", *scale, "von Karman scale length L, ft")
      ->check(quantity_check(Quantity::turbulence_scale))
      ->capture_default_str();
  cmd->add_option("--max-frequency-hz", *cutoff,
                  "cut-off frequency of the integrals, Hz, or 'none' (docs/gust-loads.md)")
      ->check(CLI::IsMember({"none"}) | quantity_check(Quantity::frequency))
      ->capture_default_str();
  cmd->add_option("--dt", *dt,
                  "integrate the triangle-hold model at this time step h (s) up to Nyquist")
      ->check(quantity_check(Quantity::time_step));
  add_out_option(*cmd, *out, "the table, or JSON with --format json");
  cmd->add_option("--plot", *plot,
                  "also draw |H(jw)|^2 Phi(w) of the continuous models (where A-bar comes from) "
                  "up to the cut-off (25 Hz without one) to FILE.svg/.png/.pdf (gnuplot)");
  return {
      cmd, [&ctx, o, scale, cutoff, dt, out, plot] {
        TurbulenceLoadsRequest request;
        request.condition = ctx.condition(o->condition);
        request.models = o->models.specs(ctx);
        request.stations = o->stations;
        request.speed = parse_design_speed(o->speed);
        request.fg = o->fg;
        request.scale_ft = *scale;
        request.dt_s = *dt;
        if (*cutoff == "none") {
          request.max_frequency_hz.reset();
        } else {
          request.max_frequency_hz = parse_finite_double(*cutoff);
        }
        const TurbulenceLoadsResult r = turbulence_loads(ctx.aircraft(), request);
        if (!plot->empty()) {
          XYChart chart{"Circular frequency w, rad/s",
                        "|H(jw)|^2 Phi(w), g^2/(ft/s)^2 per rad/s",
                        true,
                        true,
                        {}};
          for (const TurbulenceLoadsRow& row : r.rows) {
            const TurbulenceIntegrand f =
                turbulence_integrand(ctx.aircraft(), request.condition, row.spec, row.station_ft,
                                     r.scale_ft, r.max_frequency_hz.value_or(25.0));
            chart.series.push_back({series_label(row.spec, row.station_name, row.station_ft),
                                    f.omega_rad_per_s, f.value});
          }
          plot_if_asked(ctx, *plot, chart);
        }
        write_result(ctx, *out, ctx.json() ? turbulence_json(r).dump(2) + "\n" : turbulence_text(r),
                     fmt::format("{} row(s)", r.rows.size()));
      }};
}

}  // namespace gustload::cli
