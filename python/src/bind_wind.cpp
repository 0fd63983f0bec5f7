// wind.hpp (wind specs parsed in one place, sampled winds, wind files) and the turbulence spec of
// turbulence.hpp that a dryden:/vonkarman: spec holds.
#include "common.hpp"
#include "gustload/wind/turbulence.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload::python {
namespace {

WindContext context(double dt_s, double duration_s, double true_airspeed_ftps, std::uint64_t seed,
                    double max_gap_s) {
  WindContext c;
  c.dt_s = dt_s;
  c.duration_s = duration_s;
  c.true_airspeed_ftps = true_airspeed_ftps;
  c.seed = seed;
  c.max_gap_s = max_gap_s;
  return c;
}

// A wind made here: its findings (wind-file directives) are warned about and kept in .warnings.
WindSeries warned(WindSeries w) {
  warn(w.warnings);
  return w;
}

}  // namespace

void bind_wind(py::module_& m) {
  py::enum_<TurbulenceForm>(m, "TurbulenceForm", "MIL-HDBK-1797 vertical turbulence form.")
      .value("dryden", TurbulenceForm::dryden)
      .value("von_karman", TurbulenceForm::von_karman);
  py::class_<TurbulenceSpec>(m, "TurbulenceSpec", "Vertical turbulence: sigma_w [ft/s], L_w [ft].")
      .def_readonly("form", &TurbulenceSpec::form)
      .def_readonly("sigma_ftps", &TurbulenceSpec::sigma_ftps, "sigma_w, rms vertical gust, ft/s")
      .def_readonly("scale_ft", &TurbulenceSpec::scale_ft, "L_w, ft")
      .def_property_readonly("label", &TurbulenceSpec::label);

  // The kinds of a WindSpec (WindSpec.kind is one of them); made only by WindSpec.parse, which
  // checks every number against its quantity.
  py::class_<StepGust>(m, "StepGust", "step:A@T: A ft/s from time T s on (0 before).")
      .def_readonly("amplitude_ftps", &StepGust::amplitude_ftps)
      .def_readonly("start_s", &StepGust::start_s);
  py::class_<RampGust>(m, "RampGust", "ramp:A@T0..T1: 0 up to T0, linear to A at T1, A after.")
      .def_readonly("amplitude_ftps", &RampGust::amplitude_ftps)
      .def_readonly("start_s", &RampGust::start_s)
      .def_readonly("end_s", &RampGust::end_s);
  py::class_<SineGust>(m, "SineGust", "sine:A,F[@T]: A sin(2 pi F (t - T)) for t >= T, F in Hz.")
      .def_readonly("amplitude_ftps", &SineGust::amplitude_ftps)
      .def_readonly("frequency_hz", &SineGust::frequency_hz)
      .def_readonly("start_s", &SineGust::start_s);
  py::class_<OneMinusCosineGust>(
      m, "OneMinusCosineGust",
      "1-cos:U,H[@T]: (U/2)(1 - cos(pi x/H)), 0 <= x <= 2H, x = V (t - T) "
      "(CS-25.341(a)).")
      .def_readonly("amplitude_ftps", &OneMinusCosineGust::amplitude_ftps, "U_ds, the peak, ft/s")
      .def_readonly("gradient_ft", &OneMinusCosineGust::gradient_ft, "H, ft")
      .def_readonly("start_s", &OneMinusCosineGust::start_s);
  py::class_<TurbulenceWind>(m, "TurbulenceWind", "dryden:SIGMA,L or vonkarman:SIGMA,L.")
      .def_readonly("turbulence", &TurbulenceWind::turbulence);
  py::class_<FileWind>(m, "FileWind", "file:PATH: a wind record file.")
      .def_readonly("path", &FileWind::path);

  py::class_<WindSpec>(m, "WindSpec",
                       "A parsed wind spec (docs/wind.md): step, ramp, sine, 1-cos, dryden, "
                       "vonkarman or file, in positional or keyword form; ft/s, ft, s, Hz.")
      .def_static("parse", &parse_wind_spec, "text"_a,
                  "Parses a spec string; InputError naming the spec and what is wrong (every "
                  "number is checked against its quantity).")
      .def_property_readonly(
          "kind", [](const WindSpec& s) { return s.kind; },
          "StepGust, RampGust, SineGust, OneMinusCosineGust, TurbulenceWind or FileWind")
      .def_readonly("text", &WindSpec::text, "the string it was parsed from")
      .def_property_readonly("is_file", &WindSpec::is_file)
      .def_property_readonly("is_random", &WindSpec::is_random)
      .def_property_readonly("needs_airspeed", &WindSpec::needs_airspeed,
                             "distance is turned into time with the true airspeed")
      .def("natural_duration_s", &WindSpec::natural_duration_s, "true_airspeed_ftps"_a,
           "The length it naturally has, s (None for a file: its own span).")
      .def("__repr__", [](const WindSpec& s) {
        return "WindSpec.parse(" + py::repr(py::str(s.text)).cast<std::string>() + ")";
      });

  py::class_<WindSeries>(m, "WindSeries", "w_g [ft/s, positive down] at t_k = t0_s + k dt_s.")
      .def(py::init([](const py::handle& wg, double dt_s, double t0_s, std::string description) {
             return wind_from_samples(vector_of(wg, "wg_ftps"), dt_s, t0_s, std::move(description));
           }),
           "wg_ftps"_a, "dt_s"_a, "t0_s"_a = 0.0, "description"_a = "array",
           "A wind from samples; InputError unless h and t0 are in range and every sample is a "
           "gust velocity in range.")
      .def_readonly("dt_s", &WindSeries::dt_s)
      .def_readonly("t0_s", &WindSeries::t0_s)
      .def_readonly("description", &WindSeries::description)
      .def_property_readonly("wg_ftps", [](const WindSeries& w) { return copy_array(w.wg_ftps); })
      .def_property_readonly("t_s",
                             [](const WindSeries& w) {
                               std::vector<double> t(w.wg_ftps.size());
                               for (std::size_t k = 0; k < t.size(); ++k) t[k] = w.time_s(k);
                               return owning_array(std::move(t),
                                                   {static_cast<py::ssize_t>(w.wg_ftps.size())});
                             })
      .def_readonly("directives", &WindSeries::directives,
                    "a wind file's directives as (key, value) pairs")
      .def_readonly("warnings", &WindSeries::warnings, "non-fatal findings (issued when made)")
      .def_readonly("labelled_synthetic", &WindSeries::labelled_synthetic,
                    "a file whose comments say SYNTHETIC")
      .def_property_readonly(
          "sampling",
          [](const WindSeries& w) {
            return w.sampling ? std::optional(w.sampling->text()) : std::nullopt;
          },
          "how it was sampled ('point', 'anti-aliased, butterworth:4,10'; None when unknown): "
          "the sampling of edr_from_wind")
      .def_property_readonly("recorded_airspeed_ftps", &WindSeries::recorded_airspeed_ftps,
                             "a file's '# true airspeed' directive, ft/s (None without)")
      .def("__len__", [](const WindSeries& w) { return w.wg_ftps.size(); })
      .def(
          "__iter__",
          [](const WindSeries& w) { return py::make_iterator(w.wg_ftps.begin(), w.wg_ftps.end()); },
          py::keep_alive<0, 1>(), "The samples w_g [ft/s].")
      .def(
          "__array__",
          [](const WindSeries& w, const py::object& dtype, const py::object&) {
            const py::array_t<double> a = copy_array(w.wg_ftps);
            return dtype.is_none() ? py::object(a) : a.attr("astype")(dtype);
          },
          "dtype"_a = py::none(), "copy"_a = py::none(), "numpy.asarray(wind): wg_ftps.")
      .def("__repr__", [](const WindSeries& w) {
        return "<WindSeries '" + w.description + "', " + std::to_string(w.wg_ftps.size()) +
               " samples>";
      });

  m.def(
      "make_wind",
      [](const py::handle& spec, double dt_s, double duration_s, double true_airspeed_ftps,
         std::uint64_t seed, double max_gap_s) {
        const WindSpec parsed = wind_spec_arg(spec);
        const WindContext c = context(dt_s, duration_s, true_airspeed_ftps, seed, max_gap_s);
        WindSeries w;
        {
          py::gil_scoped_release release;
          w = make_wind(parsed, c);
        }
        return warned(std::move(w));
      },
      "spec"_a, py::kw_only(), "dt_s"_a = WindContext{}.dt_s,
      "duration_s"_a = WindContext{}.duration_s,
      "true_airspeed_ftps"_a = WindContext{}.true_airspeed_ftps, "seed"_a = WindContext{}.seed,
      "max_gap_s"_a = WindContext{}.max_gap_s,
      "The wind of a spec (a string or WindSpec, docs/wind.md): step:A@T, ramp:A@T0..T1, "
      "sine:A,F[@T], 1-cos:U,H[@T], dryden:SIGMA,L, vonkarman:SIGMA,L, file:PATH; ft/s, ft, s, "
      "Hz. duration_s 0: the spec's natural length. true_airspeed_ftps: needed by 1-cos, "
      "turbulence and x-indexed files (e.g. point.true_airspeed_ftps). A wind file's findings "
      "are issued as GustloadWarning.");
  m.def(
      "read_wind_file",
      [](const std::string& path, double dt_s, double true_airspeed_ftps, double max_gap_s) {
        const WindContext c = context(dt_s, 0.0, true_airspeed_ftps, 1, max_gap_s);
        const std::string file = path_arg(path, "path");
        WindSeries w;
        {
          py::gil_scoped_release release;
          w = read_wind_file(file, c);
        }
        return warned(std::move(w));
      },
      "path"_a, py::kw_only(), "dt_s"_a = WindContext{}.dt_s,
      "true_airspeed_ftps"_a = WindContext{}.true_airspeed_ftps,
      "max_gap_s"_a = WindContext{}.max_gap_s,
      "Reads a wind CSV (t [s] or x [ft]/[m], wg [ft/s] or [m/s]) resampled to h = dt_s.");
  m.def("wind_csv", &wind_csv, "wind"_a, "true_airspeed_ftps"_a = py::none(),
        "The wind as CSV text (t [s], wg [ft/s], positive down); it reads back bit for bit.");
  m.attr("MAX_WIND_SAMPLES") = kMaxWindSamples;
}

}  // namespace gustload::python
