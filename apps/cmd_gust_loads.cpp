// gustload tuned-gust and turbulence-loads: the CS-25.341(a) tuned 1-cosine gust and the
// CS-25.341(b) continuous-turbulence A-bar and N0 (gust_loads.hpp).
#include <fmt/format.h>

#include "command_outputs.hpp"
#include "commands.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/output/figure.hpp"
#include "gustload/output/report.hpp"
#include "gustload/output/result_json.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

// The frequency range of turbulence-loads' --plot when the integrals have no cut-off, Hz.
constexpr double kPlotMaxFrequencyHz = 25.0;

/// --speed, --fg, --station, --model/--lag, --condition: shared by both commands.
struct CertificationOptions {
  std::string condition;
  ModelOptions models;
  std::vector<std::string> stations;
  std::string speed;
  std::optional<double> fg;
};

/// The options of a command, their defaults its Request's.
template <class Request>
std::shared_ptr<CertificationOptions> certification_options() {
  const Request defaults;
  auto o = std::make_shared<CertificationOptions>();
  o->stations = defaults.stations;
  o->speed = design_speed_name(defaults.speed);
  o->fg = defaults.fg;
  return o;
}

void add_certification_options(CLI::App& cmd, CertificationOptions& o) {
  add_condition_option(cmd, o.condition);
  add_model_options(cmd, o.models, {.gravity = false});
  add_station_option(cmd, o.stations, "station: a name or d ft from the c.g. (repeatable)");
  cmd.add_option("--speed", o.speed, "design speed: vc (reference gusts) or vd (half)")
      ->check(CLI::IsMember({"vc", "vd"}))
      ->capture_default_str();
  cmd.add_option("--fg", o.fg,
                 "flight profile alleviation factor F_g (default: from the aircraft file's "
                 "[certification] weights and Z_mo)")
      ->check(quantity_check(Quantity::alleviation_factor));
}

/// The fields both requests share (TunedGustRequest, TurbulenceLoadsRequest), from the options.
template <class Request>
Request certification_request(const Context& ctx, const CertificationOptions& o) {
  Request request;
  request.condition = ctx.condition(o.condition);
  request.models = o.models.specs(ctx);
  request.stations = o.stations;
  check_stations(ctx, o.stations);
  request.speed = parse_design_speed(o.speed);
  request.fg = o.fg;
  return request;
}

std::string series_label(const ModelSpec& spec, const std::string& station, double d_ft) {
  return paper_model_legend(spec, LegendText::unicode) + ", " + station_legend(station, d_ft);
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

// The model, L and station columns both tables start with.
TextTable model_table() {
  TextTable t;
  t.column({"model", "", "", 8}).column({"L", "1/s", "", 7}).column({"station", "ft", "", 9});
  return t;
}

std::vector<TextTable::Cell> model_cells(const ModelSpec& spec, const std::string& station,
                                         double d_ft) {
  // "5/K2": model 5 with the 2-term Kussner form; "/pl": plunge only.
  std::string model = std::to_string(model_number(spec.kind));
  if (spec.has_lift_growth() && spec.kussner_terms != 3) model += "/K2";
  if (spec.plunge_only()) model += "/pl";
  return {model, spec.has_lag() ? fmt::format("{:g}", spec.lag_per_s) : "-",
          station_label(station, d_ft)};
}

std::string tuned_text(const TunedGustResult& r) {
  std::string t =
      "# gustload tuned-gust (CS-25.341(a)): 1-cos gust U_ds = U_ref F_g (H/350 "
      "ft)^(1/6), exact response; dn positive down for a positive (down) gust\n";
  t += header(r.condition);
  t += fmt::format("# U_ref = {:.6g} ft/s EAS\n", r.u_ref_eas_ftps);
  TextTable table = model_table();
  table.column({"H", "ft", "{:.2f}", 8})
      .column({"U_ds", "ft/s TAS", "{:.4f}", 11})
      .column({"peak|dn|", "g", "{:.5f}", 10})
      .column({"dn_max", "g", "{:.5f}", 10})
      .column({"dn_min", "g", "{:.5f}", 10})
      .column({"t_peak", "s", "{:.4f}", 8})
      .column({"1+|dn|", "g", "{:.5f}", 9})
      .column({"1-|dn|", "g", "{:.5f}", 9})
      .column({"PW dn", "g", "{:.5f}", 9});
  for (const TunedGustRow& row : r.rows) {
    const double p = row.response.peak_abs_g();
    auto cells = model_cells(row.spec, row.station_name, row.station_ft);
    cells.insert(cells.end(), {row.critical_h_ft, row.u_ds_tas_ftps, p, row.response.dn_max_g,
                               row.response.dn_min_g, row.response.t_peak_s(), 1 + p, 1 - p,
                               row.pratt_walker_dn_g});
    table.add_row(cells);
  }
  t += table.str();
  const PrattWalkerLoad& pw = r.pratt_walker;
  t += fmt::format(
      "# PW dn: Pratt-Walker K_g rho V a U_ds / (2 W/S) for the row's U_ds, K_g = 0.88 mu/(5.3 + "
      "mu) = {:.5f} (mu = {:.4g}; NACA TR 1206: plunge only, unsteady lift, H = 12.5 cbar); at its "
      "own H = {:.2f} ft, U_ds = {:.4f} ft/s TAS: {:.5f} g (a c.g. load; model 5 --dof plunge is "
      "the model it was fitted to)\n",
      pw.k_g, pw.mu, pw.h_ft, pw.u_ds_tas_ftps, pw.dn_g);
  for (const auto& n : r.notes) t += "# note: " + n + "\n";
  return t;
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
  TextTable table = model_table();
  table.column({"A-bar", "g/(ft/s)", "{:.7f}", 12})
      .column({"N0", "Hz", "{:.4f}", 9})
      .column({"U_sigma", "ft/s TAS", "{:.3f}", 11})
      .column({"design dn", "g", "{:.5f}", 10})
      .column({"A-bar at 2fc", "g/(ft/s)", "{:.7f}", 12});
  for (const TurbulenceLoadsRow& row : r.rows) {
    auto cells = model_cells(row.spec, row.station_name, row.station_ft);
    cells.insert(cells.end(), {row.a_bar_g_per_ftps, row.n0_hz, row.u_sigma_tas_ftps,
                               row.design_dn_g, row.a_bar_at_twice_cutoff_g_per_ftps});
    table.add_row(cells);
  }
  t += table.str();
  for (const auto& n : r.notes) t += "# note: " + n + "\n";
  return t;
}

}  // namespace

Command register_tuned_gust_command(CLI::App& app, Context& ctx) {
  auto o = certification_options<TunedGustRequest>();
  const TunedGustRequest defaults;
  auto h_range = std::make_shared<std::pair<double, double>>(defaults.h_min_ft, defaults.h_max_ft);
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
                  "FILE.svg/.png/.pdf (gnuplot)")
      ->check(non_empty_path_check());
  return {
      cmd, [&ctx, o, h_range, out, plot] {
        auto request = certification_request<TunedGustRequest>(ctx, *o);
        request.h_min_ft = h_range->first;
        request.h_max_ft = h_range->second;
        CommandOutputs outputs(ctx, *out, *plot);
        const TunedGustResult r = tuned_gust(ctx.aircraft(), request);
        if (outputs.plot()) {
          XYChart chart{"Gust gradient distance H, ft", "Peak |dn| over time, g", false, false, {}};
          for (std::size_t i = 0; i < r.curves.size(); ++i) {
            chart.series.push_back(
                {series_label(r.curves[i].spec, r.rows[i].station_name, r.curves[i].station_ft),
                 r.curves[i].h_ft, r.curves[i].peak_abs_g});
          }
          outputs.write_figure(chart);
        }
        outputs.finish(ctx, ctx.json() ? to_json(r) + "\n" : tuned_text(r),
                       fmt::format("{} row(s)", r.rows.size()));
      }};
}

Command register_turbulence_loads_command(CLI::App& app, Context& ctx) {
  auto o = certification_options<TurbulenceLoadsRequest>();
  const TurbulenceLoadsRequest defaults;
  auto scale = std::make_shared<double>(defaults.scale_ft);
  auto cutoff = std::make_shared<std::string>(
      defaults.max_frequency_hz ? fmt::format("{}", *defaults.max_frequency_hz) : "none");
  auto dt = std::make_shared<std::optional<double>>(defaults.dt_s);
  auto out = std::make_shared<std::string>();
  auto plot = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("turbulence-loads",
                                 "CS-25.341(b) continuous turbulence: A-bar, N0 and design load");
  add_certification_options(*cmd, *o);
  cmd->add_option("--scale-ft", *scale, "von Karman scale length L, ft")
      ->check(quantity_check(Quantity::turbulence_scale))
      ->capture_default_str();
  // One check, so that --help reads "F|none" and the range once (not "TEXT:({none}) OR (...)").
  const CLI::Validator frequency = quantity_check(Quantity::frequency);
  cmd->add_option(
         "--max-frequency-hz", *cutoff,
         fmt::format("cut-off frequency of the integrals, Hz ({} in {}), or 'none' "
                     "(docs/gust-loads.md)",
                     quantity_info(Quantity::frequency).name, range_text(Quantity::frequency)))
      ->type_name("F|none")
      ->check(CLI::Validator(
          [frequency](std::string& text) {
            return text == "none" ? std::string() : frequency(text);
          },
          ""))
      ->capture_default_str();
  cmd->add_option("--dt", *dt,
                  "integrate the triangle-hold model at this time step h (s) up to Nyquist")
      ->check(quantity_check(Quantity::time_step));
  add_out_option(*cmd, *out, "the table, or JSON with --format json");
  cmd->add_option("--plot", *plot,
                  fmt::format("also draw |H(jw)|^2 Phi(w) of the continuous models (where A-bar "
                              "comes from) up to the cut-off ({:g} Hz without one) to "
                              "FILE.svg/.png/.pdf (gnuplot)",
                              kPlotMaxFrequencyHz))
      ->check(non_empty_path_check());
  auto rad_per_s = std::make_shared<bool>(false);
  cmd->add_flag("--rad-per-s", *rad_per_s,
                "--plot's frequency axis in rad/s (circular frequency w) instead of Hz");
  return {cmd, [&ctx, o, scale, cutoff, dt, out, plot, rad_per_s] {
            auto request = certification_request<TurbulenceLoadsRequest>(ctx, *o);
            request.scale_ft = *scale;
            request.dt_s = *dt;
            if (*cutoff == "none") {
              request.max_frequency_hz.reset();
            } else {
              request.max_frequency_hz = parse_finite_double(*cutoff);
            }
            CommandOutputs outputs(ctx, *out, *plot);
            const TurbulenceLoadsResult r = turbulence_loads(ctx.aircraft(), request);
            if (outputs.plot()) {
              // In Hz unless --rad-per-s: f = w / 2 pi, and per Hz the integrand is 2 pi
              // times the one per rad/s (the same area, A-bar^2).
              const double per = *rad_per_s ? 1.0 : 2 * units::kPi;
              XYChart chart{*rad_per_s ? "Circular frequency w, rad/s" : "Frequency f, Hz",
                            *rad_per_s ? "|H(jw)|^2 Phi(w), g^2/(ft/s)^2 per rad/s"
                                       : "|H(jw)|^2 Phi, g^2/(ft/s)^2 per Hz",
                            true,
                            true,
                            {}};
              for (const TurbulenceLoadsRow& row : r.rows) {
                TurbulenceIntegrand f = turbulence_integrand(
                    ctx.aircraft(), request.condition, row.spec, row.station_ft, r.scale_ft,
                    r.max_frequency_hz.value_or(kPlotMaxFrequencyHz));
                for (double& w : f.omega_rad_per_s) w /= per;
                for (double& v : f.value) v *= per;
                chart.series.push_back({series_label(row.spec, row.station_name, row.station_ft),
                                        f.omega_rad_per_s, f.value});
              }
              outputs.write_figure(chart);
            }
            outputs.finish(ctx, ctx.json() ? to_json(r) + "\n" : turbulence_text(r),
                           fmt::format("{} row(s)", r.rows.size()));
          }};
}

}  // namespace gustload::cli
