// gust_loads.hpp: the CS-25.341 tuned 1-cosine gust and continuous-turbulence loads, returning the
// rows `gustload tuned-gust` and `gustload turbulence-loads` print, as results.TunedGustResult and
// results.TurbulenceLoadsResult (the commands' JSON keys: output/result_json.cpp).
#include "common.hpp"
#include "gustload/analysis/gust_loads.hpp"

namespace gustload::python {
namespace {

// The fields both requests share (TunedGustRequest, TurbulenceLoadsRequest), from the keywords.
template <class Request>
Request certification_request(std::string condition, std::vector<ModelSpec> models,
                              const py::handle& stations, const std::string& speed,
                              std::optional<double> fg) {
  Request request;
  request.condition = std::move(condition);
  request.models = std::move(models);
  request.stations = station_names_arg(stations);
  request.speed = parse_design_speed(speed);
  request.fg = fg;
  return request;
}

// The fields of a row of one model at one station: model, lag_per_s, spec, station_ft, station.
py::dict station_row(const ModelSpec& spec, double station_ft, const std::string& station) {
  py::dict d;
  put_model(d, spec);
  d["station_ft"] = station_ft;
  d["station"] = station;
  return d;
}

// aircraft, condition, altitude_ft, speed, fg_source of both results.
py::dict certification_fields(const CertificationCondition& c) {
  py::dict d;
  d["aircraft"] = c.point.aircraft_name;
  d["condition"] = c.point.condition_name;
  d["altitude_ft"] = c.altitude_ft;
  d["speed"] = design_speed_name(c.speed);
  d["fg_source"] = c.fg_source;
  return d;
}

py::object tuned_gust_result(const TunedGustResult& r) {
  py::list rows, curves;
  for (const TunedGustRow& row : r.rows) {
    const double p = row.response.peak_abs_g();
    py::dict d = station_row(row.spec, row.station_ft, row.station_name);
    d["critical_h_ft"] = row.critical_h_ft;
    d["u_ds_tas_ftps"] = row.u_ds_tas_ftps;
    d["peak_abs_g"] = p;
    d["dn_max_g"] = row.response.dn_max_g;
    d["dn_min_g"] = row.response.dn_min_g;
    d["t_peak_s"] = row.response.t_peak_s();
    d["n_max_g"] = 1 + p;
    d["n_min_g"] = 1 - p;
    d["pratt_walker_dn_g"] = row.pratt_walker_dn_g;
    rows.append(make_result("TunedGustRow", d));
  }
  for (const TunedGustCurve& c : r.curves) {
    py::dict d;
    put_model(d, c.spec);
    d["station_ft"] = c.station_ft;
    d["h_ft"] = copy_array(c.h_ft);
    d["peak_abs_g"] = copy_array(c.peak_abs_g);
    curves.append(make_result("TunedGustCurve", d));
  }
  py::dict d = certification_fields(r.condition);
  d["true_airspeed_ftps"] = r.condition.point.true_airspeed_ftps;
  d["u_ref_eas_ftps"] = r.u_ref_eas_ftps;
  d["fg"] = r.fg;
  d["sigma"] = r.condition.density_ratio;
  d["rows"] = rows;
  d["curves"] = curves;
  py::dict pw;
  pw["mu"] = r.pratt_walker.mu;
  pw["k_g"] = r.pratt_walker.k_g;
  pw["h_ft"] = r.pratt_walker.h_ft;
  pw["u_ds_tas_ftps"] = r.pratt_walker.u_ds_tas_ftps;
  pw["dn_g"] = r.pratt_walker.dn_g;
  d["pratt_walker"] = make_result("PrattWalkerLoad", pw);
  d["notes"] = r.notes;
  return make_result("TunedGustResult", d);
}

}  // namespace

py::object turbulence_loads_result(const TurbulenceLoadsResult& r) {
  py::list rows;
  for (const TurbulenceLoadsRow& row : r.rows) {
    py::dict d = station_row(row.spec, row.station_ft, row.station_name);
    d["a_bar_g_per_ftps"] = row.a_bar_g_per_ftps;
    d["n0_hz"] = row.n0_hz;
    d["u_sigma_tas_ftps"] = row.u_sigma_tas_ftps;
    d["design_dn_g"] = row.design_dn_g;
    d["a_bar_at_twice_cutoff_g_per_ftps"] = row.a_bar_at_twice_cutoff_g_per_ftps;
    d["high_frequency_power"] = row.high_frequency_power;
    rows.append(make_result("TurbulenceLoadsRow", d));
  }
  py::dict d = certification_fields(r.condition);
  d["fg"] = r.condition.fg;
  d["scale_ft"] = r.scale_ft;
  d["max_frequency_hz"] = r.max_frequency_hz;
  d["dt_s"] = r.dt_s;
  d["u_sigma_ref_tas_ftps"] = r.u_sigma_ref_tas_ftps;
  d["rows"] = rows;
  d["notes"] = r.notes;
  return make_result("TurbulenceLoadsResult", d);
}

void bind_gust_loads(py::module_& m) {
  m.def(
      "tuned_gust",
      [](const Aircraft& aircraft, std::string condition, std::vector<ModelSpec> models,
         const py::handle& stations, const std::string& speed, std::optional<double> fg,
         double h_min_ft, double h_max_ft) {
        auto request = certification_request<TunedGustRequest>(
            std::move(condition), std::move(models), stations, speed, fg);
        request.h_min_ft = h_min_ft;
        request.h_max_ft = h_max_ft;
        return tuned_gust_result(tuned_gust(aircraft, request));
      },
      "aircraft"_a, py::kw_only(), "condition"_a = "", "models"_a,
      "stations"_a = TunedGustRequest{}.stations,
      "speed"_a = design_speed_name(TunedGustRequest{}.speed), "fg"_a = TunedGustRequest{}.fg,
      "h_min_ft"_a = TunedGustRequest{}.h_min_ft, "h_max_ft"_a = TunedGustRequest{}.h_max_ft,
      "CS-25.341(a) tuned 1-cosine gust (`gustload tuned-gust`): a TunedGustResult with "
      "u_ref_eas_ftps, fg, sigma, rows (model, lag_per_s, station_ft, critical_h_ft, "
      "u_ds_tas_ftps, peak_abs_g, dn_max_g, dn_min_g, t_peak_s, n_max_g, n_min_g, "
      "pratt_walker_dn_g), curves (h_ft, peak_abs_g arrays) and pratt_walker (the formula at "
      "H = 12.5 cbar). "
      "fg=None takes F_g from the aircraft's certification data (InputError without).");
  m.def(
      "turbulence_loads",
      [](const Aircraft& aircraft, std::string condition, std::vector<ModelSpec> models,
         const py::handle& stations, const std::string& speed, std::optional<double> fg,
         double scale_ft, std::optional<double> max_frequency_hz, std::optional<double> dt_s) {
        auto request = certification_request<TurbulenceLoadsRequest>(
            std::move(condition), std::move(models), stations, speed, fg);
        request.scale_ft = scale_ft;
        request.max_frequency_hz = max_frequency_hz;
        request.dt_s = dt_s;
        return turbulence_loads_result(turbulence_loads(aircraft, request));
      },
      "aircraft"_a, py::kw_only(), "condition"_a = "", "models"_a,
      "stations"_a = TurbulenceLoadsRequest{}.stations,
      "speed"_a = design_speed_name(TurbulenceLoadsRequest{}.speed),
      "fg"_a = TurbulenceLoadsRequest{}.fg, "scale_ft"_a = TurbulenceLoadsRequest{}.scale_ft,
      "max_frequency_hz"_a = TurbulenceLoadsRequest{}.max_frequency_hz,
      "dt_s"_a = TurbulenceLoadsRequest{}.dt_s,
      "CS-25.341(b) continuous turbulence (`gustload turbulence-loads`): a "
      "TurbulenceLoadsResult with scale_ft, "
      "max_frequency_hz (None: to infinity, refused where A-bar diverges), rows (model, "
      "lag_per_s, station_ft, a_bar_g_per_ftps, n0_hz, u_sigma_tas_ftps, design_dn_g, "
      "a_bar_at_twice_cutoff_g_per_ftps).");
}

}  // namespace gustload::python
