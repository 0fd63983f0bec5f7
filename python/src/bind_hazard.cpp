// hazard.hpp: trailing-window rms and peaks of the loads, offline, along the cabin, and streaming
// (StreamingHazard fed by a StreamingEngine, the look-ahead use).
#include <algorithm>
#include <cmath>
#include <optional>

#include "common.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/engine/study.hpp"

namespace gustload::python {
namespace {

HazardOptions options_of(double window_s, const std::optional<std::string>& thresholds) {
  HazardOptions o;
  o.window_s = window_s;
  if (thresholds) o.thresholds = SeverityThresholds::parse(*thresholds);
  return o;
}

// A results.HazardRow; with_series: its rolling rms too (one series given), else None.
py::object hazard_row_result(const HazardRow& r, bool with_series) {
  py::dict d;
  put_model(d, r.spec);
  d["station_ft"] = r.station_ft;
  d["station"] = r.station_name;
  d["rms_max_g"] = r.rms_max_g;
  // No full window, no time of its largest rms (result_json.cpp writes null).
  d["t_rms_max_s"] = std::isnan(r.rms_max_g) ? r.rms_max_g : r.t_rms_max_s;
  d["window_max_g"] = r.window_max_g;
  d["window_min_g"] = r.window_min_g;
  d["peak_abs_g"] = r.peak_abs_g;
  d["t_peak_s"] = r.t_peak_s;
  d["severity"] = r.severity;
  d["rolling_rms_g"] = with_series ? py::object(copy_array(r.rolling_rms_g)) : py::none();
  return make_result("HazardRow", d);
}

py::list hazard_rows(const std::vector<HazardRow>& rows) {
  py::list out;
  for (const HazardRow& r : rows) out.append(hazard_row_result(r, false));
  return out;
}

}  // namespace

void bind_hazard(py::module_& m) {
  m.def(
      "hazard",
      [](const Aircraft& aircraft, std::string condition, std::vector<ModelSpec> models,
         const py::handle& stations, const py::handle& wind, double dt_s, double duration_s,
         std::uint64_t seed, double max_gap_s, double window_s,
         std::optional<std::string> thresholds, std::optional<double> from_ft,
         std::optional<double> to_ft, double step_ft) {
        const StudyRequest q = make_request(std::move(condition), std::move(models), stations, wind,
                                            dt_s, duration_s, seed, max_gap_s);
        const HazardOptions o = options_of(window_s, thresholds);
        if (from_ft.has_value() != to_ft.has_value()) {
          throw InputError("hazard: give both from_ft and to_ft (the cabin mode) or neither");
        }
        StudyResult r;
        std::optional<HazardResult> h;
        std::optional<CabinHazard> c;
        {
          py::gil_scoped_release release;
          r = run_study(aircraft, q);
          if (from_ft) {
            c = cabin_hazard(r, *aircraft_cabin_grid(aircraft, from_ft, to_ft, step_ft), o);
          } else {
            h = hazard(r, o);
          }
        }
        warn(r.warnings);
        py::dict d;
        d["aircraft"] = r.point.aircraft_name;
        d["condition"] = r.point.condition_name;
        d["dt_s"] = r.dt_s;
        if (c) {
          py::dict cabin;
          cabin["from_ft"] = *from_ft;
          cabin["to_ft"] = *to_ft;
          cabin["step_ft"] = step_ft;
          d["window_s"] = c->result.window_s;
          d["window_samples"] = c->result.window_samples;
          d["cabin"] = make_result("CabinSpan", cabin);
          d["rows"] = hazard_rows(c->result.rows);
          d["worst"] = hazard_rows(c->worst);
          return make_result("CabinHazardResult", d);
        }
        // One rolling rms per row, all of the record's length: one array [row, sample], each
        // row's own series freed as it is copied (peak memory one series above the array).
        const std::size_t N = h->t_s.size(), R = h->rows.size();
        std::vector<double> rolling(R * N);
        for (std::size_t i = 0; i < R; ++i) {
          std::copy(h->rows[i].rolling_rms_g.begin(), h->rows[i].rolling_rms_g.end(),
                    rolling.begin() + static_cast<std::ptrdiff_t>(i * N));
          std::vector<double>().swap(h->rows[i].rolling_rms_g);
        }
        d["window_s"] = h->window_s;
        d["window_samples"] = h->window_samples;
        d["rows"] = hazard_rows(h->rows);
        d["t_s"] = owning_array(std::move(h->t_s), {static_cast<py::ssize_t>(N)});
        d["rolling_rms_g"] = owning_array(
            std::move(rolling), {static_cast<py::ssize_t>(R), static_cast<py::ssize_t>(N)});
        return make_result("HazardResult", d);
      },
      "aircraft"_a, py::kw_only(), "condition"_a = "", "models"_a,
      "stations"_a = StudyRequest{}.stations, "wind"_a = StudyRequest{}.wind.text,
      "dt_s"_a = StudyRequest{}.dt_s, "duration_s"_a = StudyRequest{}.duration_s,
      "seed"_a = StudyRequest{}.seed, "max_gap_s"_a = StudyRequest{}.max_gap_s,
      "window_s"_a = HazardOptions{}.window_s, "thresholds"_a = py::none(),
      "from_ft"_a = py::none(), "to_ft"_a = py::none(), "step_ft"_a = CabinGrid{}.step_ft,
      "Hazard metrics of a study (run_study's keywords): per model and station the trailing "
      "rms over round(window_s/h) samples (rolling_rms_g, NaN until full), rms_max_g and "
      "t_rms_max_s, window_max_g / window_min_g in that window, peak_abs_g and t_peak_s; "
      "severity only with thresholds 'NAME=G,...' (no default). With from_ft and to_ft: along "
      "the cabin every step_ft and 'worst' per model. A HazardResult (`gustload hazard`): "
      "aircraft, condition, dt_s, window_s, window_samples, rows (HazardRow: model, lag_per_s, "
      "station_ft, station, rms_max_g, ...; NaN where not defined), t_s and rolling_rms_g "
      "[row, sample] (NaN until full); along the cabin a CabinHazardResult with cabin, rows and "
      "worst.");
  m.def(
      "hazard",
      [](const py::handle& t, const py::handle& dn, double window_s,
         std::optional<std::string> thresholds) {
        const std::vector<double> ts = vector_of(t, "t_s"), x = vector_of(dn, "dn_g");
        if (ts.size() < 2) throw InputError("hazard: t_s needs at least 2 times (h = t_1 - t_0)");
        const HazardOptions o = options_of(window_s, thresholds);
        const std::size_t n = hazard_window_samples(window_s, ts[1] - ts[0]);
        return hazard_row_result(hazard_row(ts, x, n, o), true);
      },
      "t_s"_a, "dn_g"_a, py::kw_only(), "window_s"_a = HazardOptions{}.window_s,
      "thresholds"_a = py::none(),
      "Hazard metrics of one load series dn [g] at times t_s (uniform; h = t_1 - t_0): a "
      "HazardRow as above with its rolling_rms_g array.");

  py::class_<TrailingWindow>(m, "TrailingWindow",
                             "rms (compensated, refreshed every window), max and min of the last "
                             "n samples of one stream.")
      .def(py::init<std::size_t>(), "samples"_a)
      .def(
          "push",
          [](TrailingWindow& w, double x) {
            w.push(check_quantity(Quantity::acceleration, x, "TrailingWindow.push: "));
          },
          "x"_a, "Adds one load increment dn [g] (Quantity::acceleration's range).")
      .def("reset", &TrailingWindow::reset)
      .def_property_readonly("window", &TrailingWindow::window)
      .def_property_readonly("full", &TrailingWindow::full)
      .def_property_readonly("rms", &TrailingWindow::rms, "g; NaN until the window is full")
      .def_property_readonly("max", &TrailingWindow::max)
      .def_property_readonly("min", &TrailingWindow::min)
      .def_property_readonly("peak_abs", &TrailingWindow::peak_abs);

  py::class_<StreamingHazard> hazard(
      m, "StreamingHazard",
      "Hazard metrics of every load of a StreamingEngine, sample by sample: call update(engine) "
      "after each push (and after finish()). For look-ahead, push the wind M samples before the "
      "aircraft reaches it: the windows then hold the predicted loads (docs/turbulence.md).");
  hazard
      // The engine is kept alive as long as the hazard: update() checks it is that one engine.
      .def(py::init<const StreamingEngine&, double>(), "engine"_a,
           "window_s"_a = HazardOptions{}.window_s, py::keep_alive<1, 2>())
      .def("update", &StreamingHazard::update, "engine"_a,
           "Takes the engine's new loads; InputError for another engine than this hazard's.")
      .def("reset", &StreamingHazard::reset)
      .def_property_readonly("window_samples", &StreamingHazard::window_samples)
      .def_property_readonly("models", &StreamingHazard::models)
      .def_property_readonly("stations", &StreamingHazard::stations)
      .def(
          "newest_sample",
          [](const StreamingHazard& h, py::ssize_t m) {
            return h.newest_sample(index_arg(m, h.models(), "model"));
          },
          "model"_a, "Sample index of the newest load taken for the model (-1: none yet).");
  // The trailing window's metrics of one (model, station), IndexError outside the engine's.
  const auto metric = [&hazard](const char* name, double (TrailingWindow::*f)() const,
                                const char* doc) {
    hazard.def(
        name,
        [f](const StreamingHazard& h, py::ssize_t m, py::ssize_t s) {
          return (
              h.window(index_arg(m, h.models(), "model"), index_arg(s, h.stations(), "station")).*
              f)();
        },
        "model"_a, "station"_a, doc);
  };
  metric("rms_g", &TrailingWindow::rms, "rms of the window, g (NaN until it is full)");
  metric("peak_abs_g", &TrailingWindow::peak_abs, "largest |dn| in the window, g");
  metric("max_g", &TrailingWindow::max, "largest dn in the window, g");
  metric("min_g", &TrailingWindow::min, "smallest dn in the window, g");
}

}  // namespace gustload::python
