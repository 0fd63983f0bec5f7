// JSON serialisation of the result types (include/gustload/output/result_json.hpp).
#include "gustload/output/result_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/base/units.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/output/report.hpp"

namespace gustload {
namespace {

using nlohmann::json;

std::string text(const json& j, int indent) { return j.dump(indent); }

// nlohmann writes a non-finite double as null already; optional values the same way (times
// factor, e.g. a unit conversion).
json value_or_null(const std::optional<double>& v, double factor = 1.0) {
  return v ? json(*v * factor) : json(nullptr);
}

json lag_or_null(const ModelSpec& spec) {
  return spec.has_lag() ? json(spec.lag_per_s) : json(nullptr);
}

// "model" and "lag_per_s" of one spec (the rule of the header).
// Model 5's Kussner form and the plunge-only setting are written only when they apply.
void put_model(json& j, const ModelSpec& spec) {
  j["model"] = model_number(spec.kind);
  j["lag_per_s"] = lag_or_null(spec);
  if (spec.has_lift_growth()) j["kussner_terms"] = spec.kussner_terms;
  if (spec.plunge_only()) j["dof"] = dof_name(spec.dof);
}

// A row of one model at one station: model, lag_per_s, station_ft, station.
json station_row(const ModelSpec& spec, double station_ft, const std::string& station_name) {
  json j;
  put_model(j, spec);
  j["station_ft"] = station_ft;
  j["station"] = station_name;
  return j;
}

// Numbers are written in blocks of this many: the streamed writers hold one block's text.
constexpr std::size_t kBlock = std::size_t{1} << 16;

// The elements of a JSON array of values, as nlohmann writes them (shortest round-trip, null for
// a non-finite value), comma-separated, in blocks: the text between the brackets.
template <class Value>
void write_elements(std::size_t count, Value&& value, const TextSink& sink) {
  json block = json::array();
  for (std::size_t first = 0; first < count; first += kBlock) {
    const std::size_t n = std::min(kBlock, count - first);
    block.get_ref<json::array_t&>().clear();
    for (std::size_t k = 0; k < n; ++k) block.push_back(value(first + k));
    const std::string text = block.dump();
    if (first > 0) sink(",");
    sink(std::string_view(text).substr(1, text.size() - 2));
  }
}

// "\"key\":[...]" of count values.
template <class Value>
void write_array(std::string_view key, std::size_t count, Value&& value, const TextSink& sink) {
  sink(json(key).dump() + ":[");
  write_elements(count, value, sink);
  sink("]");
}

// Text dumped with an indent at depth 0, indented to sit `spaces` deeper (nlohmann's layout).
std::string indented(const std::string& text, std::size_t spaces) {
  const std::string pad(spaces, ' ');
  std::string out = pad;
  for (char c : text) {
    out += c;
    if (c == '\n') out += pad;
  }
  return out;
}

json hazard_row(const HazardRow& r) {
  json j = station_row(r.spec, r.station_ft, r.station_name);
  j["rms_max_g"] = r.rms_max_g;
  // No full window, no time of its largest rms.
  j["t_rms_max_s"] = std::isnan(r.rms_max_g) ? json(nullptr) : json(r.t_rms_max_s);
  j["window_max_g"] = r.window_max_g;
  j["window_min_g"] = r.window_min_g;
  j["peak_abs_g"] = r.peak_abs_g;
  j["t_peak_s"] = r.t_peak_s;
  if (r.severity) j["severity"] = *r.severity;
  return j;
}

json envelope(const CabinEnvelope& e) {
  json stations = json::array();
  for (const EnvelopeStation& s : e.stations) {
    stations.push_back({{"station_ft", s.station_ft},
                        {"dn_max_g", s.dn_max_g},
                        {"t_max_s", s.t_max_s},
                        {"dn_min_g", s.dn_min_g},
                        {"t_min_s", s.t_min_s},
                        {"rms_g", s.rms_g},
                        {"breakpoint", s.breakpoint}});
  }
  json j;
  put_model(j, e.spec);
  j["gravity"] = e.spec.include_gravity;
  j["samples"] = e.samples;
  j["stations"] = std::move(stations);
  j["rms_quadratic_g2"] = e.rms_quadratic_g2;
  return j;
}

json study_header(const StudyResult& s) {
  return {
      {"aircraft", s.point.aircraft_name}, {"condition", s.point.condition_name}, {"dt_s", s.dt_s}};
}

json hazard_rows(const std::vector<HazardRow>& rows) {
  json out = json::array();
  for (const HazardRow& r : rows) out.push_back(hazard_row(r));
  return out;
}

json validation_rows(const std::vector<ValidationRow>& rows) {
  json out = json::array();
  for (const ValidationRow& r : rows) {
    json j;
    put_model(j, r.spec);
    j["gravity"] = r.spec.include_gravity;
    j["station"] = r.channel.station;
    j["station_ft"] = r.channel.station_ft;
    j["column"] = r.channel.column;
    j["window_s"] = {r.window.start_s, r.window.end_s};
    j["samples"] = r.metrics.samples;
    j["rms_g"] = r.metrics.rms_g;
    j["sigma_g"] = r.metrics.sigma_g;
    j["peak_g"] = r.metrics.peak_g;
    j["corr"] = r.metrics.corr;
    j["bias_g"] = r.metrics.bias_g;
    out.push_back(std::move(j));
  }
  return out;
}

// [re, im] each.
json complex_list(const std::vector<Complex>& v) {
  json out = json::array();
  for (const Complex& c : v) out.push_back({c.real(), c.imag()});
  return out;
}

json model_summary(const ModelSummary& s) {
  const ModelCoefficients& c = s.coefficients;
  const auto& u = s.eta_units;
  json out = {
      {"gravity", s.spec.include_gravity},
      {"condition", s.condition},
      {"station_ft", s.station_ft},
      {"dt_s", s.dt_s},
      {"continuous",
       {{"K_g_s_per_ft", c.K_g_s_per_ft},
        {"mu", c.mu},
        {"ky_ft", c.ky_ft},
        {"lambda0_per_s2", c.lambda0_per_s2},
        {"lambda1_per_s", c.lambda1_per_s},
        {"eta1", c.eta1},
        {"eta2", c.eta2},
        {"eta3", c.eta3},
        {"eta2pp", c.eta2pp},
        {"eta3pp", c.eta3pp},
        {"eta2_prime", c.eta2_prime(s.station_ft)},
        {"eta3_prime", c.eta3_prime(s.station_ft)},
        {"eta_units", {u[0], u[1], u[2]}},
        {"short_period_natural_frequency_rad_per_s", s.short_period.natural_frequency_rad_per_s},
        {"short_period_damping_ratio", s.short_period.damping_ratio}}},
      {"transfer_function",
       {{"numerator_ascending_g_per_ftps", s.transfer_function.numerator.coefficients()},
        {"denominator_ascending", s.transfer_function.denominator().coefficients()},
        {"poles_per_s", complex_list(s.transfer_function.poles)},
        {"zeros_per_s", complex_list(s.zeros_per_s)}}},
      {"discrete",
       {{"a", s.difference_equation.a},
        {"b_g_per_ftps", s.difference_equation.b},
        {"gamma", s.gamma},
        {"beta_g_per_ftps", s.beta_g_per_ftps},
        {"anticipation_samples", s.anticipation_samples},
        {"poles", complex_list(s.discrete_poles)}}}};
  put_model(out, s.spec);
  out["table2_form"] = s.table2_form;
  if (s.spec.has_lift_growth()) {
    out["aerodynamic_lag"] = {{"kussner_poles_per_s", complex_list(s.kussner_poles_per_s)},
                              {"wagner_rates_per_s", s.wagner_rates_per_s}};
  }
  return out;
}

json figure_entry(const WrittenFigure& f) { return {{"out", f.path}, {"traces", f.traces}}; }

}  // namespace

std::string to_json(const TunedGustResult& r, int indent) {
  json out;
  out["aircraft"] = r.condition.point.aircraft_name;
  out["condition"] = r.condition.point.condition_name;
  out["altitude_ft"] = r.condition.altitude_ft;
  out["true_airspeed_ftps"] = r.condition.point.true_airspeed_ftps;
  out["speed"] = design_speed_name(r.condition.speed);
  out["u_ref_eas_ftps"] = r.u_ref_eas_ftps;
  out["fg"] = r.fg;
  out["fg_source"] = r.condition.fg_source;
  out["sigma"] = r.condition.density_ratio;
  out["rows"] = json::array();
  for (const TunedGustRow& row : r.rows) {
    const double p = row.response.peak_abs_g();
    json j = station_row(row.spec, row.station_ft, row.station_name);
    j["critical_h_ft"] = row.critical_h_ft;
    j["u_ds_tas_ftps"] = row.u_ds_tas_ftps;
    j["peak_abs_g"] = p;
    j["dn_max_g"] = row.response.dn_max_g;
    j["dn_min_g"] = row.response.dn_min_g;
    j["t_peak_s"] = row.response.t_peak_s();
    j["n_max_g"] = 1 + p;
    j["n_min_g"] = 1 - p;
    j["pratt_walker_dn_g"] = row.pratt_walker_dn_g;
    out["rows"].push_back(std::move(j));
  }
  const PrattWalkerLoad& pw = r.pratt_walker;
  out["pratt_walker"] = {{"mu", pw.mu},
                         {"k_g", pw.k_g},
                         {"h_ft", pw.h_ft},
                         {"u_ds_tas_ftps", pw.u_ds_tas_ftps},
                         {"dn_g", pw.dn_g}};
  out["curves"] = json::array();
  for (const TunedGustCurve& c : r.curves) {
    json j;
    put_model(j, c.spec);
    j["station_ft"] = c.station_ft;
    j["h_ft"] = c.h_ft;
    j["peak_abs_g"] = c.peak_abs_g;
    out["curves"].push_back(std::move(j));
  }
  out["notes"] = r.notes;
  return text(out, indent);
}

std::string to_json(const TurbulenceLoadsResult& r, int indent) {
  json out;
  out["aircraft"] = r.condition.point.aircraft_name;
  out["condition"] = r.condition.point.condition_name;
  out["altitude_ft"] = r.condition.altitude_ft;
  out["speed"] = design_speed_name(r.condition.speed);
  out["fg"] = value_or_null(r.condition.fg);
  out["fg_source"] = r.condition.fg_source;
  out["scale_ft"] = r.scale_ft;
  out["max_frequency_hz"] = value_or_null(r.max_frequency_hz);
  out["dt_s"] = value_or_null(r.dt_s);
  out["u_sigma_ref_tas_ftps"] = value_or_null(r.u_sigma_ref_tas_ftps);
  out["rows"] = json::array();
  for (const TurbulenceLoadsRow& row : r.rows) {
    json j = station_row(row.spec, row.station_ft, row.station_name);
    j["a_bar_g_per_ftps"] = row.a_bar_g_per_ftps;
    j["n0_hz"] = value_or_null(row.n0_hz);
    j["u_sigma_tas_ftps"] = value_or_null(row.u_sigma_tas_ftps);
    j["design_dn_g"] = value_or_null(row.design_dn_g);
    j["a_bar_at_twice_cutoff_g_per_ftps"] = value_or_null(row.a_bar_at_twice_cutoff_g_per_ftps);
    out["rows"].push_back(std::move(j));
  }
  out["notes"] = r.notes;
  return text(out, indent);
}

std::string to_json(const StudyResult& study, const std::vector<CabinEnvelope>& envelopes,
                    int indent) {
  json out = study_header(study);
  out["wind"] = study.wind_description;
  out["rows"] = json::array();
  for (const CabinEnvelope& e : envelopes) out["rows"].push_back(envelope(e));
  return text(out, indent);
}

std::string to_json(const CabinEnvelope& e, int indent) { return text(envelope(e), indent); }

std::string to_json(const EdrEstimate& e, const FlightPoint* condition, int indent) {
  json windows = json::array();
  for (const EdrWindow& w : e.windows) {
    windows.push_back(
        {{"t_start_s", w.t_start_s}, {"t_end_s", w.t_end_s}, {"edr_m23_per_s", w.edr_m23_per_s}});
  }
  json out;
  out["method"] = e.method;
  if (condition != nullptr) {
    out["condition"] = condition->condition_name;
    out["true_airspeed_ftps"] = condition->true_airspeed_ftps;
  }
  out["window_s"] = e.window_s;
  out["noise_floor"] = e.noise_floor;
  out["band_hz"] = {e.band_low_hz, e.band_high_hz};
  out["windows"] = std::move(windows);
  out["median_edr_m23_per_s"] = e.median_edr_m23_per_s;
  out["peak_edr_m23_per_s"] = e.peak_edr_m23_per_s;
  out["mean_edr_m23_per_s"] = e.mean_edr_m23_per_s;
  out["icao_category"] = icao_category_name(e.peak_category);
  return text(out, indent);
}

std::string to_json(const HazardRow& row, int indent) { return text(hazard_row(row), indent); }

std::string to_json(const StudyResult& study, const HazardResult& h, int indent) {
  json out = study_header(study);
  out["window_s"] = h.window_s;
  out["window_samples"] = h.window_samples;
  out["rows"] = hazard_rows(h.rows);
  out["t_s"] = h.t_s;
  out["rolling_rms_g"] = json::array();
  for (const HazardRow& r : h.rows) out["rolling_rms_g"].push_back(r.rolling_rms_g);
  return text(out, indent);
}

std::string to_json(const StudyResult& study, const CabinGrid& grid, const CabinHazard& c,
                    int indent) {
  json out = study_header(study);
  out["window_s"] = c.result.window_s;
  out["window_samples"] = c.result.window_samples;
  out["cabin"] = {{"from_ft", grid.from_ft}, {"to_ft", grid.to_ft}, {"step_ft", grid.step_ft}};
  out["rows"] = hazard_rows(c.result.rows);
  out["worst"] = hazard_rows(c.worst);
  return text(out, indent);
}

std::string to_json(const std::vector<ValidationRow>& rows, int indent) {
  return text(validation_rows(rows), indent);
}

std::string to_json(const ValidationProblem& p, const std::vector<ValidationRow>& rows,
                    int indent) {
  json out;
  out["aircraft"] = p.point().aircraft_name;
  out["condition"] = p.point().condition_name;
  out["wind"] = p.wind().description;
  out["flight"] = p.flight().path;
  out["dt_s"] = p.wind().dt_s;
  out["time_offset_s"] = p.time_offset_s();
  out["remove_mean"] = p.remove_mean();
  out["synthetic_data"] = p.synthetic_data();
  out["rows"] = validation_rows(rows);
  return text(out, indent);
}

std::string to_json(const ValidationProblem& p, const LagFitOptions& o, const LagFitResult& r,
                    int indent) {
  json j;
  j["condition"] = p.point().condition_name;
  j["synthetic_data"] = p.synthetic_data();
  j["lag_per_s"] = r.lag_per_s;
  j["metric"] = metric_name(r.metric);
  j[r.metric != Metric::corr ? "value_g" : "value"] = r.value;
  j["at_bound"] = r.at_bound;
  j["local_minima_per_s"] = r.local_minima_per_s;
  j["evaluations"] = r.evaluations;
  j["lag_range_per_s"] = {o.min_lag_per_s, o.max_lag_per_s};
  j["stations"] = json::array();
  for (const FlightChannel& ch : p.flight().channels)
    j["stations"].push_back({{"station", ch.station}, {"station_ft", ch.station_ft}});
  j["windows_s"] = json::array();
  for (const TimeWindow& w : p.windows()) j["windows_s"].push_back({w.start_s, w.end_s});
  j["curve"] = json::array();
  for (const auto& [lag, value] : r.curve) j["curve"].push_back({lag, value});
  return text(j, indent);
}

std::string to_json(const DerivedWind& w, int indent) {
  nlohmann::ordered_json j;
  j["source"] = w.source;
  for (const auto& [key, value] : w.directives) j["directives"][key] = value;
  j["interpolated"] = w.interpolated;
  j["mean_true_airspeed_ftps"] = w.mean_airspeed_ftps;
  j["wg_positive"] = "down";
  j["t_s"] = w.t_s;
  j["wg_ftps"] = w.wg_ftps;
  return j.dump(indent);
}

std::string to_json(const ModelSummary& s, int indent) { return text(model_summary(s), indent); }

std::string to_json(const std::vector<ModelSummary>& summaries, int indent) {
  json out = json::array();
  for (const ModelSummary& s : summaries) out.push_back(model_summary(s));
  return text(out, indent);
}

std::string to_json(const Aircraft& a, const std::vector<ConditionSummary>& rows, int indent) {
  constexpr double kDegPerRad = 1.0 / units::kRadiansPerDegree;
  json out;
  out["aircraft"] = {{"name", a.name},
                     {"source", a.source},
                     {"wing_area_ft2", a.wing_area_ft2},
                     {"mean_aerodynamic_chord_ft", a.mean_aerodynamic_chord_ft},
                     {"pitch_inertia_slugft2", value_or_null(a.pitch_inertia_slugft2)},
                     {"radius_of_gyration_ft", value_or_null(a.radius_of_gyration_ft)}};
  out["stations"] = json::array();
  for (const auto& s : a.stations) out["stations"].push_back({{"name", s.name}, {"d_ft", s.d_ft}});
  out["conditions"] = json::array();
  for (const ConditionSummary& r : rows) {
    const FlightCondition& c = r.condition;
    const StabilityDerivatives& d = c.derivatives;
    out["conditions"].push_back(
        {{"name", c.name},
         {"description", c.description},
         {"altitude_ft", value_or_null(c.altitude_ft)},
         {"weight_lbf", c.weight_lbf},
         {"cg_percent_mac", value_or_null(c.cg_percent_mac)},
         {"indicated_airspeed_kt", value_or_null(c.indicated_airspeed_kt)},
         {"true_airspeed_ftps", c.true_airspeed_ftps},
         {"angle_of_attack_deg", value_or_null(c.angle_of_attack_rad, kDegPerRad)},
         {"pitch_angle_deg", c.pitch_angle_rad * kDegPerRad},
         {"pitch_inertia_slugft2", r.point.pitch_inertia_slugft2},
         {"derivatives_per_rad",
          {{"CLa", d.CL_alpha},
           {"CLad", d.CL_alphadot},
           {"CLq", d.CL_q},
           {"CMa", d.CM_alpha},
           {"CMad", d.CM_alphadot},
           {"CMq", d.CM_q}}},
         {"density_slugft3", r.point.density_slugft3},
         {"mass_slug", r.point.mass_slug},
         {"radius_of_gyration_ft", r.point.radius_of_gyration_ft},
         {"K_g_s_per_ft", r.K_g_s_per_ft},
         {"mu", r.mu},
         {"short_period_natural_frequency_rad_per_s", r.short_period.natural_frequency_rad_per_s},
         {"short_period_damping_ratio", r.short_period.damping_ratio},
         {"short_period_stable", r.short_period.stable}});
  }
  return text(out, indent);
}

std::string to_json(const StudyResult& r, const StepStudyOutput& o, int indent) {
  GUSTLOAD_ASSERT(o.paper.size() == r.discrete.size(), "one paper value (or none) per model");
  const std::size_t stations = r.series.size() / r.discrete.size();
  json rows = json::array();
  for (std::size_t m = 0; m < r.discrete.size(); ++m) {
    const ModelSpec& spec = r.discrete[m].spec;
    const std::vector<double>& first = r.series[m * stations].dn_g;
    const auto& paper = o.paper[m];
    json row{{"dn_at_0_04_s_g", first[2]},
             {"dn_at_0_06_s_g", first[3]},
             {"paper_g", paper ? json(paper->first) : json(nullptr)},
             {"paper_t_s", paper ? json(paper->second) : json(nullptr)}};
    put_model(row, spec);
    for (std::size_t s = 0; s < stations; ++s) {
      const StudySeries& series = r.series[m * stations + s];
      const LoadStatistics st = load_statistics(series.dn_g);
      row[series.station_name + "_max_g"] = st.max_g;
      row[series.station_name + "_min_g"] = st.min_g;
    }
    rows.push_back(std::move(row));
  }
  json j{{"condition", r.point.condition_name},
         {"dt_s", r.dt_s},
         {"K_g_s_per_ft", r.coefficients.front().K_g_s_per_ft},
         {"rows", std::move(rows)},
         {"csv", o.csv_path},
         {"report", o.report_path.empty() ? json(nullptr) : json(o.report_path)}};
  return text(j, indent);
}

std::string to_json(const ReportStudy& rs, const std::vector<WrittenFigure>& figures, int indent) {
  json written = json::array();
  for (const WrittenFigure& f : figures) {
    json j = figure_entry(f);
    j["station"] = rs.station_names[f.station];
    j["station_ft"] = rs.stations_ft[f.station];
    written.push_back(std::move(j));
  }
  return text(json{{"figures", std::move(written)}}, indent);
}

std::string to_json(const CabinGrid& grid, const WrittenFigure& f, int indent) {
  json j = figure_entry(f);
  j["station"] = "cabin";
  j["from_ft"] = grid.from_ft;
  j["to_ft"] = grid.to_ft;
  return text(json{{"figures", json::array({std::move(j)})}}, indent);
}

std::string to_json(const ReportStudy& rs, const std::string& page_path, int indent) {
  return text(json{{"out", page_path},
                   {"plots", report_chart_count(rs)},
                   {"series", rs.study.series.size()},
                   {"samples", rs.study.t_s.size()}},
              indent);
}

void write_study_json(StudyStream& stream, const TextSink& sink) {
  const StudyResult& r = stream.setup();
  json head = study_header(r);
  const std::string text = head.dump();
  sink(std::string_view(text).substr(0, text.size() - 1));  // without the closing brace
  sink(",\"series\":[");
  StudyBlock block;
  for (std::size_t i = 0; i < r.series.size(); ++i) {
    const StudySeries& s = r.series[i];
    // One pass of the stream per series: its dn_g is one array, and the series come one after
    // another (keys in nlohmann's sorted order, as the whole document was written before).
    sink(i == 0 ? "{\"dn_g\":[" : ",{\"dn_g\":[");
    stream.restart();
    bool first = true;
    while (stream.next(kBlock, block)) {
      if (!first) sink(",");
      first = false;
      write_elements(
          block.dn_g[i].size(), [&](std::size_t k) { return block.dn_g[i][k]; }, sink);
    }
    json rest;
    rest["gravity"] = s.spec.include_gravity;
    put_model(rest, s.spec);
    rest["station"] = s.station_name;
    rest["station_ft"] = s.station_ft;
    sink("],");
    sink(rest.dump().substr(1));  // the object's other members and its closing brace
  }
  sink("],");
  write_array(
      "t_s", stream.samples(), [&](std::size_t k) { return stream.time_s(k); }, sink);
  sink(",");
  const std::span<const double> wg = stream.wind_ftps();
  write_array(
      "wg_ftps", wg.size(), [&](std::size_t k) { return wg[k]; }, sink);
  sink("}\n");
}

void write_wind_json(const WindSeries& w, double true_airspeed_ftps, const TextSink& sink) {
  json head;
  head["description"] = w.description;
  head["dt_s"] = w.dt_s;
  head["t0_s"] = w.t0_s;
  head["true_airspeed_ftps"] = true_airspeed_ftps;
  const std::string text = head.dump();
  sink(std::string_view(text).substr(0, text.size() - 1));  // without the closing brace
  sink(",");
  write_array(
      "wg_ftps", w.wg_ftps.size(), [&](std::size_t k) { return w.wg_ftps[k]; }, sink);
  sink(",\"wg_positive\":\"down\"}\n");
}

std::string batch_json_begin(const BatchFilesResult& r) {
  nlohmann::ordered_json j;
  j["aircraft"] = r.point.aircraft_name;
  j["condition"] = r.point.condition_name;
  j["dt_s"] = r.dt_s;
  for (const auto& spec : r.models) {
    nlohmann::ordered_json m{{"model", model_number(spec.kind)},
                             {"label", spec.label()},
                             {"lag_per_s", lag_or_null(spec)}};
    // As put_model writes them (the header's rule), in this document's key order.
    if (spec.has_lift_growth()) m["kussner_terms"] = spec.kussner_terms;
    if (spec.plunge_only()) m["dof"] = dof_name(spec.dof);
    j["models"].push_back(std::move(m));
  }
  for (std::size_t s = 0; s < r.stations_ft.size(); ++s) {
    j["stations"].push_back({{"name", r.station_names[s]}, {"d_ft", r.stations_ft[s]}});
  }
  const std::string text = j.dump(2);
  return text.substr(0, text.size() - 2) + ",\n  \"records\": [";  // "\n}" replaced
}

std::string batch_json_records(const BatchFilesResult& r, const BatchChunk& chunk) {
  std::string out;
  for (std::size_t i = 0; i < chunk.records.size(); ++i) {
    const BatchRecordInfo& rec = chunk.records[i];
    const auto time_s = [&](std::size_t k) { return rec.t0_s + static_cast<double>(k) * r.dt_s; };
    nlohmann::ordered_json o;
    o["record"] = chunk.first + i + 1;
    o["source"] = rec.source;
    o["seed"] = rec.seed ? nlohmann::ordered_json(*rec.seed) : nlohmann::ordered_json(nullptr);
    o["samples"] = rec.samples;
    o["t0_s"] = rec.t0_s;
    o["duration_s"] = static_cast<double>(rec.samples - 1) * r.dt_s;
    o["loads"] = nlohmann::ordered_json::array();
    for (std::size_t m = 0; m < r.models.size(); ++m) {
      for (std::size_t s = 0; s < r.stations_ft.size(); ++s) {
        const LoadStatistics& st =
            chunk.statistics[(i * r.models.size() + m) * r.stations_ft.size() + s];
        o["loads"].push_back({{"model", model_number(r.models[m].kind)},
                              {"label", r.models[m].label()},
                              {"station", r.station_names[s]},
                              {"d_ft", r.stations_ft[s]},
                              {"max_g", st.max_g},
                              {"t_max_s", time_s(st.max_sample)},
                              {"min_g", st.min_g},
                              {"t_min_s", time_s(st.min_sample)},
                              {"peak_abs_g", st.peak_abs_g()},
                              {"rms_g", st.rms_g}});
      }
    }
    out += chunk.first + i == 0 ? "\n" : ",\n";
    out += indented(o.dump(2), 4);
  }
  return out;
}

std::string batch_json_end() { return "\n  ]\n}\n"; }

}  // namespace gustload
