// The study report (include/gustload/output/report.hpp): the data model as JSON, the embedded
// template, script, style and charting library (report/CMakeLists.txt), and the legends.
#include "gustload/output/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/analysis/gust_loads.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/model/frequency_response.hpp"
#include "gustload/model/model_summary.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/version.hpp"
#include "report_assets.hpp"

namespace gustload {
namespace {

using nlohmann::json;

using units::kPi;

std::string num(double v, int digits = 6) {
  if (!std::isfinite(v)) return "\u2013";
  return fmt::format("{:.{}g}", v, digits);
}

// Root lists as people read them: conjugate pairs as "a \u00b1 bj", tiny parts shown as 0.
std::string format_roots(std::vector<Complex> roots) {
  if (roots.empty()) return "none";
  double scale = 1;
  for (const Complex& r : roots) scale = std::max(scale, std::abs(r));
  const double tiny = 1e-10 * scale;
  std::sort(roots.begin(), roots.end(), [](const Complex& a, const Complex& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() > b.imag();
  });
  std::vector<std::string> parts;
  for (const Complex& r : roots) {
    const double re = std::abs(r.real()) < tiny ? 0.0 : r.real();
    const double im = std::abs(r.imag()) < tiny ? 0.0 : r.imag();
    if (im < 0) continue;  // printed with its conjugate
    parts.push_back(im == 0 ? num(re) : fmt::format("{} \u00b1 {}j", num(re), num(im)));
  }
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  return out;
}

std::string format_vector(const std::vector<double>& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + fmt::format("{:.10g}", v[i]);
  return out;
}

// A table for report.js: strings in cells, numeric columns right-aligned.
json table(std::string section, std::string title, std::vector<std::string> columns,
           std::vector<bool> numeric, const std::vector<std::vector<std::string>>& rows,
           std::string note = {}) {
  GUSTLOAD_ASSERT(numeric.size() == columns.size(), "table column flags");
  json t{{"section", std::move(section)},
         {"title", std::move(title)},
         {"columns", columns},
         {"numeric", numeric},
         {"rows", rows}};
  if (!note.empty()) t["note"] = std::move(note);
  return t;
}

// The report's frequency axis: 50 points per decade from 0.01 rad/s to the power of ten a decade
// above the decade of the fastest pole or the Nyquist frequency pi/h, at least to 1000 rad/s.
std::vector<double> report_frequency_grid(double fastest_rad_per_s) {
  const double top = std::max(3.0, std::ceil(std::log10(std::max(fastest_rad_per_s, 1.0)) + 1.0));
  return log_frequency_grid(1e-2, std::pow(10.0, top), 50);
}

json positive_or_null(double v) { return std::isfinite(v) && v > 0 ? json(v) : json(nullptr); }

// The certification tables (gust_loads.hpp) of the study's condition, models and stations:
// CS-25.341(b) continuous turbulence (default cut-off) and the CS-25.341(a) tuned gust, with the
// aircraft's F_g or, without certification data, F_g = 1 (the loads scale with F_g).
void add_certification_tables(json& tables, const ReportStudy& rs) {
  std::vector<ModelSpec> specs;
  for (const ModelCoefficients& c : rs.study.coefficients) {
    if (!c.spec.include_gravity) specs.push_back(c.spec);
  }
  std::vector<std::string> stations;
  for (double d : rs.stations_ft) stations.push_back(shortest_decimal(d));
  std::vector<std::vector<std::string>> turbulence_rows, tuned_rows;
  std::string turbulence_note, tuned_note, tuned_title = "Tuned 1-cos gust, CS-25.341(a)";
  auto model_cell = [](const ModelSpec& spec) {
    return paper_model_legend(spec, LegendText::unicode);
  };
  if (specs.empty()) {
    turbulence_note = tuned_note = "the gravity term's models have no certification loads";
  } else {
    try {
      TurbulenceLoadsRequest t;
      t.condition = rs.condition->name;
      t.models = specs;
      t.stations = stations;
      const TurbulenceLoadsResult r = turbulence_loads(*rs.aircraft, t);
      for (const TurbulenceLoadsRow& row : r.rows) {
        turbulence_rows.push_back(
            {model_cell(row.spec), station_legend(row.station_name, row.station_ft),
             num(row.a_bar_g_per_ftps), row.n0_hz ? num(*row.n0_hz, 4) : "-",
             row.a_bar_at_twice_cutoff_g_per_ftps ? num(*row.a_bar_at_twice_cutoff_g_per_ftps)
                                                  : "-",
             row.design_dn_g ? num(*row.design_dn_g, 5) : "-"});
      }
      turbulence_note = fmt::format(
          "von Karman, L = {} ft, cut-off {} Hz, continuous H(jw); design dn = A-bar U_sigma{}. "
          "docs/gust-loads.md.",
          num(r.scale_ft), num(*r.max_frequency_hz),
          r.u_sigma_ref_tas_ftps && r.condition.fg
              ? fmt::format(", U_sigma = {} ft/s TAS",
                            num(*r.u_sigma_ref_tas_ftps * *r.condition.fg))
              : " (no F_g: none)");
      TunedGustRequest g;
      g.condition = rs.condition->name;
      g.models = specs;
      g.stations = stations;
      if (!rs.aircraft->certification) g.fg = 1.0;
      const TunedGustResult tg = tuned_gust(*rs.aircraft, g);
      tuned_title += fmt::format(", F_g = {}", num(tg.fg));
      for (const TunedGustRow& row : tg.rows) {
        tuned_rows.push_back({model_cell(row.spec),
                              station_legend(row.station_name, row.station_ft),
                              num(row.critical_h_ft, 5), num(row.u_ds_tas_ftps, 5),
                              num(row.response.peak_abs_g(), 5), num(row.response.dn_max_g, 5),
                              num(row.response.dn_min_g, 5), num(row.response.t_peak_s(), 4)});
      }
      tuned_note = fmt::format(
          "U_ref = {} ft/s EAS at {} ft, H searched over 30-350 ft, exact response{}. "
          "docs/gust-loads.md.",
          num(tg.u_ref_eas_ftps), num(tg.condition.altitude_ft),
          rs.aircraft->certification ? ""
                                     : "; the aircraft has no certification data, so F_g = 1 "
                                       "(every load scales with F_g)");
    } catch (const InputError& e) {
      turbulence_note = tuned_note = std::string("not available: ") + e.what();
    }
  }
  tables.push_back(table("parameters", "Continuous turbulence, CS-25.341(b)",
                         {"Model", "Station", "A-bar [g/(ft/s)]", "N0 [Hz]",
                          "A-bar at 2x cut-off [g/(ft/s)]", "design \u0394n [g]"},
                         {false, false, true, true, true, true}, turbulence_rows, turbulence_note));
  tables.push_back(table("parameters", tuned_title,
                         {"Model", "Station", "critical H [ft]", "U_ds [ft/s TAS]",
                          "peak |\u0394n| [g]", "max \u0394n [g]", "min \u0394n [g]", "t_peak [s]"},
                         {false, false, true, true, true, true, true, true}, tuned_rows,
                         tuned_note));
}

// Table 4 and the full error metrics, from validate()'s rows (spec-major, channel, window).
void add_validation_tables(json& tables, const ReportStudy& rs) {
  const ValidationProblem& problem = *rs.problem;
  const auto& channels = problem.flight().channels;
  const auto& windows = problem.windows();
  const std::size_t n_specs = rs.validation.size() / (channels.size() * windows.size());
  const auto row_at = [&](std::size_t s, std::size_t c, std::size_t w) -> const ValidationRow& {
    return rs.validation[(s * channels.size() + c) * windows.size() + w];
  };
  const auto window_text = [](const TimeWindow& w) {
    return fmt::format("{}-{}", shortest_decimal(w.start_s), shortest_decimal(w.end_s));
  };
  std::vector<std::string> columns{"Fuselage station", "Window [s]", "Samples"};
  for (std::size_t s = 0; s < n_specs; ++s)
    columns.push_back(paper_model_legend(row_at(s, 0, 0).spec, LegendText::unicode));
  std::vector<bool> numeric(columns.size(), true);
  numeric[0] = false;
  std::vector<std::vector<std::string>> rows;
  json best = json::array();
  for (std::size_t c = 0; c < channels.size(); ++c) {
    for (std::size_t w = 0; w < windows.size(); ++w) {
      std::vector<std::string> row{station_legend(channels[c].station, channels[c].station_ft) +
                                       " \u2190 " + channels[c].column,
                                   window_text(windows[w]),
                                   fmt::format("{}", row_at(0, c, w).metrics.samples)};
      std::size_t best_s = 0;
      for (std::size_t s = 0; s < n_specs; ++s) {
        const double v = row_at(s, c, w).metrics.sigma_g;
        row.push_back(num(v, 4));
        if (v < row_at(best_s, c, w).metrics.sigma_g) best_s = s;
      }
      best.push_back({rows.size(), 3 + best_s});
      rows.push_back(std::move(row));
    }
  }
  json t4 = table("validation",
                  "Standard deviation of error difference \u03c3(\u0394n_model \u2212 "
                  "\u0394n_flight) [g] (Table 4)",
                  columns, numeric, rows,
                  fmt::format("Flight data {}; h = {} s; wind time = flight time + {} s{}. "
                              "Shaded: the lowest \u03c3 in each row.",
                              problem.flight().path, num(problem.wind().dt_s),
                              shortest_decimal(problem.time_offset_s()),
                              problem.remove_mean() ? "; window means removed" : ""));
  t4["best_cells"] = best;
  tables.push_back(t4);

  std::vector<std::vector<std::string>> all;
  for (const ValidationRow& v : rs.validation) {
    all.push_back({paper_model_legend(v.spec, LegendText::unicode),
                   station_legend(v.channel.station, v.channel.station_ft), v.channel.column,
                   window_text(v.window), fmt::format("{}", v.metrics.samples),
                   num(v.metrics.rms_g, 4), num(v.metrics.sigma_g, 4), num(v.metrics.peak_g, 4),
                   num(v.metrics.corr, 4), num(v.metrics.bias_g, 4)});
  }
  tables.push_back(
      table("validation", "Error metrics, e = \u0394n_model \u2212 \u0394n_flight",
            {"Model", "Station", "Column", "Window [s]", "Samples", "rms [g]", "\u03c3 [g]",
             "peak |e| [g]", "corr [-]", "bias [g]"},
            {false, false, false, true, true, true, true, true, true, true}, all,
            "Population moments over each window (include/gustload/analysis/validation.hpp): "
            "rms\u00b2 = \u03c3\u00b2 + bias\u00b2."));
}

// Models in request order (run_study's); series are spec-major over rs.stations_ft.
std::vector<ModelSpec> study_specs(const ReportStudy& rs) {
  std::vector<ModelSpec> specs;
  for (const auto& co : rs.study.coefficients) specs.push_back(co.spec);
  GUSTLOAD_ASSERT(rs.study.series.size() == specs.size() * rs.stations_ft.size(),
                  "series are spec-major");
  for (std::size_t j = 0; j < rs.stations_ft.size(); ++j) {
    GUSTLOAD_ASSERT(rs.study.series[j].station_ft == rs.stations_ft[j], "series are spec-major");
  }
  return specs;
}

// Title, subtitle, the time axis with the wind, and what ran: models, stations, series.
void add_study(json& data, const ReportStudy& rs, const std::vector<ModelSpec>& specs,
               std::string_view command) {
  const StudyResult& r = rs.study;
  const std::vector<double>& stations_ft = rs.stations_ft;
  data["schema"] = "gustload-report-1";
  data["generator"] = std::string("gustload ") + kVersion;
  data["command"] = std::string(command);
  data["title"] = fmt::format("{} gust response, {}", rs.condition->name, rs.aircraft->name);
  std::string models_text;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    models_text += (i ? ", " : "") + paper_model_legend(specs[i], LegendText::unicode);
  }
  data["subtitle"] =
      fmt::format("Wind {}; h = {:.6g} s, {} samples ({:.6g} s); {}.", rs.wind.description, r.dt_s,
                  r.t_s.size(), r.t_s.empty() ? 0.0 : r.t_s.back() - r.t_s.front(), models_text);
  data["dt_s"] = r.dt_s;
  data["time"] = {{"t_s", r.t_s},
                  {"wg_ftps", r.wg_ftps},
                  {"wind", rs.wind.description},
                  {"axis", rs.time_axis}};

  json models = json::array();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    models.push_back({{"number", model_number(specs[i].kind)},
                      {"lag_per_s", specs[i].has_lag() ? json(specs[i].lag_per_s) : json(nullptr)},
                      {"gravity", specs[i].include_gravity},
                      {"legend", paper_model_legend(specs[i], LegendText::unicode)},
                      {"label", specs[i].label()},
                      {"anticipation_samples", r.discrete[i].anticipation_samples}});
  }
  data["models"] = models;
  json stations = json::array();
  for (std::size_t j = 0; j < stations_ft.size(); ++j) {
    stations.push_back({{"name", rs.station_names[j]},
                        {"d_ft", stations_ft[j]},
                        {"legend", station_legend(rs.station_names[j], stations_ft[j])}});
  }
  data["stations"] = stations;
  json series = json::array();
  for (std::size_t k = 0; k < r.series.size(); ++k) {
    series.push_back({{"model", k / stations_ft.size()},
                      {"station", k % stations_ft.size()},
                      {"dn_g", r.series[k].dn_g}});
  }
  data["series"] = series;
}

// The flight record's traces and windows, or null without a record.
json flight_data(const ReportStudy& rs) {
  if (!rs.problem) return nullptr;
  json channels = json::array();
  for (const ReportStudy::FlightTrace& f : rs.flight) {
    channels.push_back({{"station", f.station}, {"column", f.column}, {"dn_g", f.dn_g}});
  }
  json windows = json::array();
  for (const TimeWindow& w : rs.problem->windows()) windows.push_back({w.start_s, w.end_s});
  return {{"source", rs.problem->flight().path},
          {"time_offset_s", rs.problem->time_offset_s()},
          {"windows_s", windows},
          {"channels", channels}};
}

// The cabin envelope: every model's listed stations (grid and breakpoints) merged into one axis;
// between listed stations of a model its envelope is linear, so max_at/min_at at the others'
// stations is exact and the chart's straight segments are the envelope itself. Null without one.
json cabin_data(const ReportStudy& rs) {
  if (rs.cabin.empty()) return nullptr;
  const std::vector<double> d = merged_stations(rs.cabin);
  json envelopes = json::array();
  for (std::size_t i = 0; i < rs.cabin.size(); ++i) {
    const CabinEnvelope& e = rs.cabin[i];
    std::vector<double> hi, lo, rms;
    for (double x : d) {
      hi.push_back(e.max_at(x));
      lo.push_back(e.min_at(x));
      rms.push_back(e.rms_at(x));
    }
    envelopes.push_back({{"model", i}, {"dn_max_g", hi}, {"dn_min_g", lo}, {"rms_g", rms}});
  }
  json named = json::array();
  for (const Station& s : rs.aircraft->stations) {
    if (s.d_ft >= rs.cabin_grid->from_ft && s.d_ft <= rs.cabin_grid->to_ft) {
      named.push_back({{"name", s.name}, {"d_ft", s.d_ft}});
    }
  }
  return {{"from_ft", rs.cabin_grid->from_ft},
          {"to_ft", rs.cabin_grid->to_ft},
          {"step_ft", rs.cabin_grid->step_ft},
          {"stations_ft", d},
          {"named", named},
          {"envelopes", envelopes}};
}

// |H| per model and station on the report's frequency axis: the transfer functions the
// simulation discretized (closed form, or state space with the gravity term; poles shared by all
// stations, Eq. 16) and the discrete model up to the Nyquist frequency.
json frequency_data(const ReportStudy& rs, const std::vector<ModelSpec>& specs) {
  const StudyResult& r = rs.study;
  std::vector<StationTransferFunction> H;
  double fastest = kPi / r.dt_s;
  for (const ModelSpec& spec : specs) {
    H.push_back(model_transfer_function(r.point, spec));
    for (const Complex& pole : H.back().poles) fastest = std::max(fastest, std::abs(pole));
  }
  const std::vector<double> omega = report_frequency_grid(fastest);
  const double nyquist = kPi / r.dt_s;
  // The discrete response exists up to pi/h: the grid's first points, null beyond.
  const std::span<const double> below_nyquist(
      omega.begin(), std::upper_bound(omega.begin(), omega.end(), nyquist));
  json responses = json::array();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    for (std::size_t j = 0; j < rs.stations_ft.size(); ++j) {
      json continuous = json::array();
      for (const Complex& h : frequency_response(H[i], rs.stations_ft[j], omega)) {
        continuous.push_back(positive_or_null(std::abs(h)));
      }
      json discrete = json::array();
      for (const Complex& h : frequency_response(r.discrete[i], rs.stations_ft[j], below_nyquist)) {
        discrete.push_back(positive_or_null(std::abs(h)));
      }
      while (discrete.size() < omega.size()) discrete.push_back(nullptr);
      responses.push_back(
          {{"model", i}, {"station", j}, {"continuous", continuous}, {"discrete", discrete}});
    }
  }
  return {{"omega_rad_per_s", omega}, {"nyquist_rad_per_s", nyquist}, {"responses", responses}};
}

using Rows = std::vector<std::vector<std::string>>;

// Table 1: the aircraft, the flight condition and the stations.
void add_condition_table(json& tables, const ReportStudy& rs) {
  const FlightPoint& p = rs.study.point;
  const FlightCondition& c = *rs.condition;
  const Aircraft* aircraft = rs.aircraft;
  Rows cond;
  cond.push_back({"Aircraft", aircraft->name + " (" + aircraft->source + ")", ""});
  cond.push_back({"Condition", c.name + (c.description.empty() ? "" : ": " + c.description), ""});
  if (c.altitude_ft) cond.push_back({"Altitude h (geopotential)", num(*c.altitude_ft), "ft"});
  cond.push_back({c.density_slugft3 ? "Air density \u03c1 (given)"
                                    : "Air density \u03c1 (1976 standard atmosphere)",
                  num(p.density_slugft3), "slug/ft\u00b3"});
  cond.push_back({"True airspeed u\u2080", num(p.true_airspeed_ftps), "ft/s"});
  if (c.indicated_airspeed_kt)
    cond.push_back({"Indicated airspeed", num(*c.indicated_airspeed_kt), "kt"});
  cond.push_back({"Weight W", num(p.weight_lbf), "lbf"});
  cond.push_back({"Mass m = W/g", num(p.mass_slug), "slug"});
  if (c.angle_of_attack_rad) {
    cond.push_back(
        {"Angle of attack \u03b1", num(*c.angle_of_attack_rad / units::kRadiansPerDegree), "deg"});
  }
  cond.push_back(
      {"Trim pitch angle \u03b8\u2080", num(p.pitch_angle_rad / units::kRadiansPerDegree), "deg"});
  if (c.cg_percent_mac) cond.push_back({"Centre of gravity", num(*c.cg_percent_mac), "% MAC"});
  cond.push_back({"Wing area S", num(p.wing_area_ft2), "ft\u00b2"});
  cond.push_back({"Mean aerodynamic chord c\u0304", num(p.mean_aerodynamic_chord_ft), "ft"});
  cond.push_back({"Pitch inertia I_yy", num(p.pitch_inertia_slugft2), "slug ft\u00b2"});
  cond.push_back({"Radius of gyration k_y (Eq. 10)", num(p.radius_of_gyration_ft), "ft"});
  cond.push_back({"Gravity g", num(p.gravity_ftps2), "ft/s\u00b2"});
  for (std::size_t j = 0; j < rs.stations_ft.size(); ++j) {
    cond.push_back({"Station " + station_legend(rs.station_names[j], rs.stations_ft[j]),
                    num(rs.stations_ft[j]), "ft forward of c.g."});
  }
  tables.push_back(table("parameters", "Aircraft and flight condition (Table 1)",
                         {"Parameter", "Value", "Unit"}, {false, true, false}, cond));
}

// Table 3 and the dimensional derivatives of Eqs. 1-2.
void add_derivative_tables(json& tables, const FlightPoint& p) {
  const StabilityDerivatives& sd = p.derivatives;
  tables.push_back(
      table("parameters", "Nondimensional stability derivatives (Table 3), per rad",
            {"C_L\u03b1", "C_L\u03b1\u0307", "C_Lq", "C_M\u03b1", "C_M\u03b1\u0307", "C_Mq"},
            std::vector<bool>(6, true),
            Rows{{num(sd.CL_alpha), num(sd.CL_alphadot), num(sd.CL_q), num(sd.CM_alpha),
                  num(sd.CM_alphadot), num(sd.CM_q)}}));

  const DimensionalDerivatives dd = dimensional_derivatives(p);
  tables.push_back(table("parameters", "Dimensional derivatives (Eqs. 1-2)",
                         {"Z_w [1/s]", "Z_\u1e87 [-]", "Z_q [ft/(rad s)]", "M_w [1/(ft s)]",
                          "M_\u1e87 [1/ft]", "M_q [1/s]"},
                         std::vector<bool>(6, true),
                         Rows{{num(dd.Z_w_per_s), num(dd.Z_wdot), num(dd.Z_q_ft_per_s),
                               num(dd.M_w_per_ft_s), num(dd.M_wdot_per_ft), num(dd.M_q_per_s)}}));
}

// Poles, zeros, short period and anticipation per model and station, as `gustload model` shows
// them (model_summary.hpp): summaries[i * stations + j].
std::vector<ModelSummary> model_summaries(const ReportStudy& rs,
                                          const std::vector<ModelSpec>& specs) {
  std::vector<ModelSummary> summaries;
  for (const ModelSpec& spec : specs) {
    for (double d : rs.stations_ft)
      summaries.push_back(describe_model(rs.study.point, spec, d, rs.study.dt_s));
  }
  return summaries;
}

// Per model: the coefficients and the short period.
void add_model_tables(json& tables, const ReportStudy& rs, const std::vector<ModelSpec>& specs,
                      const std::vector<ModelSummary>& summaries) {
  const std::size_t n_stations = rs.stations_ft.size();
  Rows coefficient_rows;
  Rows short_period_rows;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string legend = paper_model_legend(specs[i], LegendText::unicode);
    const ModelCoefficients& co = rs.study.coefficients[i];
    coefficient_rows.push_back({legend, num(co.K_g_s_per_ft), num(co.mu), num(co.ky_ft),
                                num(co.lambda0_per_s2), num(co.lambda1_per_s), num(co.eta1),
                                num(co.eta2), num(co.eta3), num(co.eta2pp), num(co.eta3pp)});
    const ShortPeriod& sp = summaries[i * n_stations].short_period;
    short_period_rows.push_back({legend, num(sp.natural_frequency_rad_per_s), num(sp.damping_ratio),
                                 format_roots({sp.pole_1, sp.pole_2}), sp.stable ? "yes" : "NO",
                                 sp.oscillatory ? "yes" : "no"});
  }
  tables.push_back(table("parameters", "Model coefficients (Table 2 family, Eqs. 8-16)",
                         {"Model", "K [g s/ft]", "\u03bc [-]", "k_y [ft]",
                          "\u03bb\u2080 [1/s\u00b2]", "\u03bb\u2081 [1/s]", "\u03b7\u2081",
                          "\u03b7\u2082", "\u03b7\u2083", "\u03b7\u2082''", "\u03b7\u2083''"},
                         {false, true, true, true, true, true, true, true, true, true, true},
                         coefficient_rows,
                         "K and \u03bc from Eqs. 10-11; \u03b7 normalised as in "
                         "include/gustload/model/coefficients.hpp, "
                         "station numerators \u03b7' = \u03b7 - (d/c\u0304) \u03b7'' (Eq. 16)."));
  tables.push_back(
      table("parameters", "Short period (s\u00b2 + \u03bb\u2081 s + \u03bb\u2080)",
            {"Model", "\u03c9_n [rad/s]", "\u03b6 [-]", "Poles [1/s]", "Stable", "Oscillatory"},
            {false, true, true, true, false, false}, short_period_rows));
}

// Per model and station: poles and zeros, peak loads; per model the difference equations.
void add_station_tables(json& tables, const ReportStudy& rs, const std::vector<ModelSpec>& specs,
                        const std::vector<ModelSummary>& summaries) {
  const StudyResult& r = rs.study;
  const std::vector<double>& stations_ft = rs.stations_ft;
  const std::vector<std::string>& station_names = rs.station_names;
  Rows pz_rows;
  Rows peak_rows;
  Rows difference_rows;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const std::string legend = paper_model_legend(specs[i], LegendText::unicode);
    for (std::size_t j = 0; j < stations_ft.size(); ++j) {
      const std::string station = station_legend(station_names[j], stations_ft[j]);
      const ModelSummary& s = summaries[i * stations_ft.size() + j];
      const int excess = s.transfer_function.excess_degree();
      pz_rows.push_back(
          {legend, station, format_roots(s.transfer_function.poles), format_roots(s.zeros_per_s),
           excess > 0 ? fmt::format("improper by {}", excess) : fmt::format("{}", -excess),
           fmt::format("{}", s.anticipation_samples)});
      const LoadStatistics st = load_statistics(r.series[i * stations_ft.size() + j].dn_g);
      peak_rows.push_back({legend, station, num(st.max_g, 5), num(r.t_s[st.max_sample], 5),
                           num(st.min_g, 5), num(r.t_s[st.min_sample], 5), num(st.rms_g, 5)});
    }
    difference_rows.push_back({legend, format_vector(r.discrete[i].a),
                               format_vector(r.discrete[i].b_cg),
                               format_vector(r.discrete[i].b_per_ft)});
  }
  tables.push_back(
      table("parameters", "Poles and zeros of H(s, d) [1/s]",
            {"Model", "Station", "Poles", "Zeros", "Relative degree", "Anticipation [samples]"},
            {false, false, true, true, true, true}, pz_rows,
            "A model improper at a station (numerator degree above the denominator's) "
            "anticipates the wind by one sample after the triangle hold (Fig. 12)."));
  tables.push_back(table("parameters", "Peak loads (positive down)",
                         {"Model", "Station", "max \u0394n [g]", "at t [s]", "min \u0394n [g]",
                          "at t [s]", "rms \u0394n [g]"},
                         {false, false, true, true, true, true, true}, peak_rows));
  tables.push_back(table(
      "parameters",
      fmt::format("Triangle-hold difference equations (Eqs. 17-19), h = {} s", num(r.dt_s)),
      {"Model", "a (a[0] = 1)", "b_cg", "b_per_ft"}, {false, true, true, true}, difference_rows,
      "sum_i a[i] y[k-i] = sum_j b[j] u[k+1-j], with b(d) = b_cg + d b_per_ft (d in ft)."));
}

// The worst stations along the cabin, when the study has an envelope.
void add_cabin_table(json& tables, const ReportStudy& rs, const std::vector<ModelSpec>& specs) {
  if (rs.cabin.empty()) return;
  Rows cabin_rows;
  for (std::size_t i = 0; i < rs.cabin.size(); ++i) {
    const CabinEnvelope& e = rs.cabin[i];
    const EnvelopeStation &hi = e.worst_max(), &lo = e.worst_min();
    cabin_rows.push_back({paper_model_legend(specs[i], LegendText::unicode),
                          station_legend(rs.aircraft->station_name(hi.station_ft), hi.station_ft),
                          num(hi.dn_max_g), num(hi.t_max_s),
                          station_legend(rs.aircraft->station_name(lo.station_ft), lo.station_ft),
                          num(lo.dn_min_g), num(lo.t_min_s)});
  }
  tables.push_back(table(
      "cabin",
      fmt::format("Worst stations along the cabin, {} to {} ft (exact envelope)",
                  num(rs.cabin_grid->from_ft), num(rs.cabin_grid->to_ft)),
      {"Model", "Largest \u0394n at", "max \u0394n [g]", "at t [s]", "Smallest \u0394n at",
       "min \u0394n [g]", "at t [s]"},
      {false, false, true, true, false, true, true}, cabin_rows,
      "dn(t, d) = y_cg(t) + d y_per_ft(t) (Eq. 16) is affine in d, so max over t is convex and "
      "piecewise linear in d: its largest value lies at an end of the cabin unless it is flat."));
}

// The scan section: the map's figure (SVG text, drawn as an image by report.js) and its tables.
json scan_data(const ReportStudy& rs, json& tables) {
  if (!rs.scan) return nullptr;
  const TurbulenceField& f = rs.scan->field;
  const HazardMapResult& m = rs.scan->map;
  Rows zone_rows;
  for (std::size_t z : m.zones) {
    const TurbulenceLoadsRow& row = m.factors.rows[z];
    zone_rows.push_back({paper_model_legend(row.spec, LegendText::unicode),
                         station_legend(row.station_name, row.station_ft),
                         num(row.a_bar_g_per_ftps), z == m.worst_row ? "worst zone" : ""});
  }
  tables.push_back(
      table("scan", "A-bar per model and station (the map's factors)",
            {"Model", "Station", "A-bar [g/(ft/s)]", ""}, {false, false, true, false}, zone_rows,
            fmt::format("sigma_dn = A-bar sigma_w per cell; von Karman, L = {} ft, cut-off {}. "
                        "docs/turbulence.md.",
                        num(m.factors.scale_ft),
                        m.factors.max_frequency_hz ? num(*m.factors.max_frequency_hz) + " Hz"
                                                   : std::string("none"))));
  Rows cells;
  cells.push_back({"cells", std::to_string(m.cells)});
  cells.push_back({"missing cells", std::to_string(m.missing_cells)});
  for (std::size_t k = 0; k < m.class_names.size(); ++k) {
    cells.push_back(
        {fmt::format("class {}{}", m.class_names[k],
                     k == 0 ? "" : fmt::format(" (from {} g)", num(m.class_thresholds_g[k - 1]))),
         std::to_string(m.class_counts[k])});
  }
  if (m.worst_cell) {
    const std::vector<double> at = cell_coordinates(f, *m.worst_cell);
    std::string where;
    for (std::size_t k = 0; k < f.axes.size(); ++k) {
      const ScanAxisRole role = f.axes[k].role;
      where += fmt::format("{}{} {} {}", where.empty() ? "" : ", ", scan_axis_role_name(role),
                           num(at[k]),
                           role == ScanAxisRole::range  ? "ft"
                           : role == ScanAxisRole::time ? "s"
                                                        : "deg");
    }
    cells.push_back({"worst cell", where});
    cells.push_back({"its sigma_w [ft/s]", num(f.sigma_w_ftps[*m.worst_cell], 4)});
    cells.push_back({"its worst sigma_dn [g]", num(m.worst_sigma_dn_g[*m.worst_cell], 4)});
  }
  tables.push_back(table("scan", "Cells of the scan", {"", "Value"}, {false, true}, cells));
  return json{{"svg", rs.scan->figure_svg},
              {"source", f.source},
              {"variable", f.variable},
              {"units", f.units}};
}

// The spectra section: per model and station (the study's series order) the exceedance rates on
// the levels shared by every row and the PSD at about kSpectraPointsPerDecade frequencies of the
// Welch grid (the `psd` text table's decimation: the page stays small), with a summary table.
constexpr double kSpectraPointsPerDecade = 8;

json spectra_data(const ReportStudy& rs, json& tables) {
  if (!rs.spectra) return nullptr;
  const ExceedanceResult& e = rs.spectra->exceedance;
  const PsdResult& p = rs.spectra->psd;
  const std::size_t S = rs.stations_ft.size();
  GUSTLOAD_ASSERT(e.rows.size() == rs.study.series.size() && p.series.size() == e.rows.size() + 1,
                  "spectra rows follow the study's series");
  const auto optional_number = [](const std::optional<double>& v) {
    return v ? json(*v) : json(nullptr);
  };
  const auto array_or_null = [](const std::vector<double>& v) {
    return v.empty() ? json(nullptr) : json(v);
  };
  json exceedance = json::array();
  Rows summary;
  for (std::size_t k = 0; k < e.rows.size(); ++k) {
    const ExceedanceRow& row = e.rows[k];
    const LevelCrossings& c = row.counts;
    GUSTLOAD_ASSERT(c.levels_g == e.rows.front().counts.levels_g, "one level grid");
    exceedance.push_back({{"model", k / S},
                          {"station", k % S},
                          {"up_per_hour", c.per_hour(c.up)},
                          {"down_per_hour", c.per_hour(c.down)},
                          {"sigma_g", optional_number(row.sigma_g)},
                          {"n0_hz", optional_number(row.n0_hz)},
                          {"rice_up_per_hour", array_or_null(row.rice_up_per_hour)}});
    const PsdSeries& ps = p.series[k + 1];
    summary.push_back({paper_model_legend(*row.spec, LegendText::unicode),
                       station_legend(row.station_name, row.station_ft), num(c.rms_g(), 4),
                       row.sigma_g ? num(*row.sigma_g, 4) : "-",
                       row.n0_hz ? num(*row.n0_hz, 4) : "-", num(ps.variance, 4),
                       num(ps.band_variance, 4)});
  }
  const PsdSeries& wind = p.series.front();
  const std::vector<std::size_t> shown =
      log_spaced_indices(wind.welch.frequency_hz, kSpectraPointsPerDecade);
  const auto pick = [&shown](const std::vector<double>& v) {
    json out = json::array();
    if (v.empty()) return json(nullptr);
    for (std::size_t j : shown) out.push_back(v[j]);
    return out;
  };
  json psd = json::array();
  for (std::size_t k = 0; k < e.rows.size(); ++k) {
    const PsdSeries& ps = p.series[k + 1];
    GUSTLOAD_ASSERT(ps.welch.frequency_hz == wind.welch.frequency_hz, "one frequency grid");
    psd.push_back({{"model", k / S},
                   {"station", k % S},
                   {"psd", pick(ps.welch.psd)},
                   {"sampled", pick(ps.sampled)}});
  }
  const double duration_h = e.rows.empty() ? 0.0 : e.rows.front().counts.duration_s() / 3600;
  std::string notes;
  for (std::string n : e.notes) {  // sentences of the table's note
    n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
    notes += " " + n + ".";
  }
  tables.push_back(
      table("spectra", "Load spectra: rms, Rice's parameters and the PSD's variance",
            {"Model", "Station", "rms Δn [g]", "Rice σ [g]", "Rice N0 [Hz]", "variance [g²]",
             "PSD in band [g²]"},
            {false, false, true, true, true, true, true}, summary,
            fmt::format("One record of {} h; rms about 0, variance about the mean; Rice: σ = A-bar "
                        "σ_w, N0 of the sampled sequence (docs/spectra.md).{}",
                        num(duration_h, 4), notes)));
  return json{{"levels_g", e.rows.empty() ? json::array() : json(e.rows.front().counts.levels_g)},
              {"duration_s", duration_h * 3600},
              {"turbulence", e.turbulence ? json(e.turbulence->label()) : json(nullptr)},
              {"exceedance", exceedance},
              {"psd",
               {{"frequency_hz", pick(wind.welch.frequency_hz)},
                {"frequencies", wind.welch.frequency_hz.size()},
                {"window", welch_window_name(wind.welch.window)},
                {"segment", wind.welch.segment},
                {"segments", wind.welch.segments},
                {"overlap_samples", wind.welch.overlap_samples},
                {"degrees_of_freedom", wind.welch.degrees_of_freedom},
                {"series", psd}}}};
}

json report_data(const ReportStudy& rs, std::string_view command) {
  const std::vector<ModelSpec> specs = study_specs(rs);
  json data;
  add_study(data, rs, specs, command);
  data["flight"] = flight_data(rs);
  data["cabin"] = cabin_data(rs);
  data["frequency"] = frequency_data(rs, specs);
  json tables = json::array();
  if (rs.problem) add_validation_tables(tables, rs);
  add_condition_table(tables, rs);
  add_derivative_tables(tables, rs.study.point);
  const std::vector<ModelSummary> summaries = model_summaries(rs, specs);
  add_model_tables(tables, rs, specs, summaries);
  add_station_tables(tables, rs, specs, summaries);
  add_cabin_table(tables, rs, specs);
  add_certification_tables(tables, rs);
  data["scan"] = scan_data(rs, tables);
  data["spectra"] = spectra_data(rs, tables);
  data["tables"] = tables;
  return data;
}

// JSON inside <script type="application/json">: every '<' becomes \u003c (it can only occur
// inside strings), so no "</script>" or "<!--" in a name can end the block early.
std::string script_safe_json(const json& data) {
  const std::string text =
      data.dump(-1, ' ', /*ensure_ascii=*/false, json::error_handler_t::replace);
  std::string out;
  out.reserve(text.size() + 64);
  for (char ch : text) {
    if (ch == '<') {
      out += "\\u003c";
    } else {
      out += ch;
    }
  }
  return out;
}

std::string html_escape(std::string_view text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      default:
        out += ch;
    }
  }
  return out;
}

void replace_marker(std::string& html, std::string_view marker, std::string_view content) {
  const std::size_t at = html.find(marker);
  GUSTLOAD_ASSERT(at != std::string::npos, fmt::format("report template lacks {}", marker));
  html.replace(at, marker.size(), content);
  GUSTLOAD_ASSERT(html.find(marker, at + content.size()) == std::string::npos,
                  fmt::format("report template has {} twice", marker));
}

bool contains_script_end(std::string_view text) {
  return ascii_lower(text).find("</script") != std::string::npos;
}

std::string render_html(const json& data) {
  namespace assets = report_assets;
  GUSTLOAD_ASSERT(
      !contains_script_end(assets::uplot_js()) && !contains_script_end(assets::report_js()),
      "embedded scripts must not contain </script>");
  std::string html(assets::template_html());
  // Data last: markers inside the library or the data can then never be mistaken for ours.
  replace_marker(html, "/*GUSTLOAD:UPLOT_CSS*/", assets::uplot_css());
  replace_marker(html, "/*GUSTLOAD:REPORT_CSS*/", assets::report_css());
  replace_marker(html, "/*GUSTLOAD:UPLOT_LICENSE*/", html_escape(assets::uplot_license()));
  replace_marker(html, "/*GUSTLOAD:REPORT_JS*/", assets::report_js());
  replace_marker(html, "/*GUSTLOAD:UPLOT_JS*/", assets::uplot_js());
  replace_marker(html, "/*GUSTLOAD:DATA*/", script_safe_json(data));
  return html;
}

}  // namespace

std::string report_html(const ReportStudy& study, std::string_view command) {
  GUSTLOAD_ASSERT(study.aircraft && study.condition, "report_html: a computed ReportStudy");
  return render_html(report_data(study, command));
}

void write_report(const std::string& path, const ReportStudy& study, std::string_view command,
                  const std::vector<std::string>& inputs) {
  check_output_path(path, inputs);  // before the (possibly long) rendering
  write_file_atomically(path, report_html(study, command), inputs);
}

std::size_t report_chart_count(const ReportStudy& study) {
  // The spectra section adds an exceedance and a PSD chart per station.
  return 1 + (study.spectra ? 4 : 2) * study.stations_ft.size() + (study.cabin.empty() ? 0 : 1);
}

std::string shortest_decimal(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  GUSTLOAD_ASSERT(ec == std::errc(), "to_chars of a double fits 64 chars");
  return std::string(buffer, end);
}

std::string paper_model_legend(const ModelSpec& spec, LegendText text) {
  const bool unicode = text == LegendText::unicode;
  std::string out = fmt::format("Model {}", model_number(spec.kind));
  if (spec.has_lag()) {
    out += fmt::format(", L = {} s{}", shortest_decimal(spec.lag_per_s),
                       unicode ? "\u207b\u00b9" : "^{-1}");
  }
  if (spec.has_lift_growth() && spec.kussner_terms != 3)
    out += fmt::format(", {}-term K\u00fcssner", spec.kussner_terms);
  if (spec.include_gravity)
    out += unicode ? ", with g sin \u03b8\u2080" : ", with g sin {/Symbol q}_0";
  if (spec.plunge_only()) out += ", plunge only";
  return out;
}

std::string station_legend(const std::string& name, double d_ft) {
  const std::string d =
      d_ft == 0 ? "0" : fmt::format("{}{}", d_ft > 0 ? "+" : "", shortest_decimal(d_ft));
  if (name.empty()) return fmt::format("d = {} ft", d);
  return fmt::format("{} (d = {} ft)", name, d);
}

std::string station_slug(const std::string& name, double d_ft) {
  if (!name.empty()) return name;
  return fmt::format("d{}{}ft", d_ft >= 0 ? "+" : "", shortest_decimal(d_ft));
}

}  // namespace gustload
