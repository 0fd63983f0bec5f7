// forecast.hpp: Predictor, per radar scan a forecast of the loads (`gustload predict`), returning
// the typed results Forecast, ForecastRow and ForecastAlert (python/gustload/results.py).
#include <optional>

#include "common.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/base/errors.hpp"

namespace gustload::python {
namespace {

py::object forecast_result(const Forecast& f) {
  py::list rows, alerts;
  for (const ForecastRow& r : f.rows) {
    py::dict d;
    put_model(d, r.spec);
    d["station_ft"] = r.station_ft;
    d["station"] = r.station_name;
    d["peak_abs_g"] = r.peak_abs_g;
    d["t_peak_s"] = r.t_peak_s;
    d["lead_time_s"] = r.lead_time_s;
    d["dn_max_g"] = r.dn_max_g;
    d["dn_min_g"] = r.dn_min_g;
    d["rms_max_g"] = r.rms_max_g;
    d["sigma_noise_g"] = r.sigma_noise_g;
    d["severity"] = r.severity;
    d["dn_g"] = r.dn_g.empty() ? py::object(py::none()) : py::object(copy_array(r.dn_g));
    rows.append(make_result("ForecastRow", d));
  }
  for (const ForecastAlert& a : f.alerts) {
    py::dict d;
    put_model(d, a.spec);
    d["station_ft"] = a.station_ft;
    d["station"] = a.station_name;
    d["level"] = a.level;
    d["threshold_g"] = a.threshold_g;
    d["t_s"] = a.t_s;
    d["lead_time_s"] = a.lead_time_s;
    alerts.append(make_result("ForecastAlert", d));
  }
  py::dict d;
  d["t_s"] = f.t_s;
  d["t_first_s"] = f.t_first_s;
  d["horizon_s"] = f.horizon_s;
  d["samples"] = f.samples;
  d["rows"] = rows;
  d["alerts"] = alerts;
  d["notes"] = f.notes;
  return make_result("Forecast", d);
}

}  // namespace

void bind_forecast(py::module_& m) {
  py::class_<Predictor>(
      m, "Predictor",
      "Forecasts of the loads from radar scans of the wind ahead (`gustload predict`; "
      "docs/turbulence.md, 'Forecasts from radar scans'): update(t_s, range_ft, wg_ftps) carries "
      "the state through the flown wind (from the previous scans) and forecasts every model at "
      "every station (or, with cabin=True, the exact envelope's worst zone) over the scan's "
      "reach.")
      .def(py::init([](const Aircraft& aircraft, std::string condition,
                       std::vector<ModelSpec> models, const py::handle& stations, double dt_s,
                       double window_s, std::optional<std::string> thresholds, double noise_ftps,
                       bool cabin, std::optional<double> from_ft, std::optional<double> to_ft,
                       double step_ft, bool keep_series) {
             ForecastRequest q;
             q.condition = std::move(condition);
             q.models = std::move(models);
             q.dt_s = dt_s;
             q.window_s = window_s;
             if (thresholds) q.thresholds = SeverityThresholds::parse(*thresholds);
             q.noise_ftps = noise_ftps;
             q.keep_series = keep_series;
             if (cabin) {
               // As the CLI refuses --station with --cabin: a station list would be ignored.
               if (!stations.is_none())
                 throw InputError("Predictor: stations and cabin=True exclude each other");
               q.stations.clear();
               q.cabin = aircraft_cabin_grid(aircraft, from_ft, to_ft, step_ft);
               if (!q.cabin) throw InputError("Predictor: the aircraft has no cabin span");
             } else {
               if (from_ft || to_ft)
                 throw InputError("Predictor: from_ft and to_ft need cabin=True");
               if (!stations.is_none()) q.stations = station_names_arg(stations);
             }
             return Predictor(aircraft, q);
           }),
           "aircraft"_a, py::kw_only(), "condition"_a = "", "models"_a, "stations"_a = py::none(),
           "dt_s"_a = ForecastRequest{}.dt_s, "window_s"_a = ForecastRequest{}.window_s,
           "thresholds"_a = py::none(), "noise_ftps"_a = ForecastRequest{}.noise_ftps,
           "cabin"_a = false, "from_ft"_a = py::none(), "to_ft"_a = py::none(),
           "step_ft"_a = CabinGrid{}.step_ft, "keep_series"_a = ForecastRequest{}.keep_series)
      .def(
          "update",
          [](Predictor& p, double t_s, const py::handle& range_ft, const py::handle& wg_ftps) {
            const std::vector<double> r = vector_of(range_ft, "range_ft");
            const std::vector<double> w = vector_of(wg_ftps, "wg_ftps");
            Forecast f;
            {
              py::gil_scoped_release release;
              f = p.update(t_s, r, w);
            }
            return forecast_result(f);
          },
          "t_s"_a, "range_ft"_a, "wg_ftps"_a,
          "One scan (ranges ahead of the c.g. [ft], w_g [ft/s] positive down, NaN: missing): a "
          "Forecast (t_s, t_first_s, horizon_s, samples, rows, alerts, notes), the numbers of "
          "`gustload predict --format json`. InputError, the state unchanged, for a refused scan "
          "(late, duplicate, no finite bin, ...).")
      .def_property_readonly("dt_s", &Predictor::dt_s)
      .def_property_readonly("window_s", &Predictor::window_s)
      .def_property_readonly("window_samples", &Predictor::window_samples)
      .def_property_readonly("stations_ft", &Predictor::stations_ft,
                             "the engine's stations (the cabin grid's ends with cabin=True)")
      .def_property_readonly("scans", &Predictor::scans, "scans accepted so far");
}

}  // namespace gustload::python
