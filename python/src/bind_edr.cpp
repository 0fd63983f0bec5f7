// edr.hpp: EDR both ways (sigma_w of an EDR; EDR of a wind or accelerometer record), ICAO
// categories.
#include "common.hpp"
#include "gustload/analysis/edr.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/sampling.hpp"

namespace gustload::python {
namespace {

// sampling in the text form of sampling.hpp ("point", "anti-aliased, butterworth:4,10", a
// WindSeries' sampling); filter, when given, replaces its filter (as `gustload edr --filter`).
EdrOptions options(double window_s, bool noise_floor, const std::string& sampling,
                   const std::optional<std::string>& filter) {
  EdrOptions o;
  o.window_s = window_s;
  o.noise_floor = noise_floor;
  o.sampling = parse_sampling(sampling, "sampling: ");
  if (filter) o.sampling.filter = parse_sampling_filter(*filter, "filter: ");
  return o;
}

const std::string kDefaultSampling = EdrOptions{}.sampling.text();

// A results.EdrEstimate: the windows as three arrays.
py::object edr_result(const EdrEstimate& e) {
  const auto n = static_cast<py::ssize_t>(e.windows.size());
  py::array_t<double> t_start_s(n), t_end_s(n), edr(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const EdrWindow& w = e.windows[static_cast<std::size_t>(i)];
    t_start_s.mutable_at(i) = w.t_start_s;
    t_end_s.mutable_at(i) = w.t_end_s;
    edr.mutable_at(i) = w.edr_m23_per_s;
  }
  py::dict d;
  d["method"] = e.method;
  d["window_s"] = e.window_s;
  d["noise_floor"] = e.noise_floor;
  d["sampling"] = e.sampling;
  d["band_hz"] = copy_array({e.band_low_hz, e.band_high_hz});
  d["median_edr_m23_per_s"] = e.median_edr_m23_per_s;
  d["peak_edr_m23_per_s"] = e.peak_edr_m23_per_s;
  d["mean_edr_m23_per_s"] = e.mean_edr_m23_per_s;
  d["icao_category"] = icao_category_name(e.peak_category);
  d["t_start_s"] = t_start_s;
  d["t_end_s"] = t_end_s;
  d["edr_m23_per_s"] = edr;
  d["window_samples"] = e.window_samples;
  d["ordinates"] = e.ordinates;
  return make_result("EdrEstimate", d);
}

}  // namespace

void bind_edr(py::module_& m) {
  m.def("von_karman_edr_constant", &von_karman_edr_constant,
        "K of sigma_w^2 = K eps^(2/3) L^(2/3) (SI), 1.254336 (docs/turbulence.md derives it).");
  m.def("sigma_from_edr_ftps", &sigma_from_edr_ftps, "edr_m23_per_s"_a, "scale_ft"_a,
        "sigma_w [ft/s] of a field of EDR [m^(2/3)/s] and scale L_w [ft].");
  m.def("edr_from_sigma", &edr_from_sigma, "sigma_ftps"_a, "scale_ft"_a,
        "EDR [m^(2/3)/s] of sigma_w [ft/s] and L_w [ft].");
  m.def(
      "icao_category", [](double edr) { return icao_category_name(icao_category(edr)); },
      "edr_m23_per_s"_a,
      "ICAO Annex 3 (Amendment 79) category: 'nil' < 0.10 <= 'light' < 0.20 <= 'moderate' < 0.45 "
      "<= 'severe'.");
  const char* doc =
      " An EdrEstimate (`gustload edr`): method, arrays t_start_s, t_end_s, edr_m23_per_s (one "
      "per window of window_s, consecutive), median/peak/mean_edr_m23_per_s, icao_category (of "
      "the peak), window_s, band_hz, noise_floor, sampling (the model fitted: sampling "
      "'point' or 'anti-aliased', the default, optionally ', butterworth:ORDER,CORNER_HZ', e.g. "
      "a WindSeries' sampling; filter 'butterworth:ORDER,CORNER_HZ' or 'none' replaces its "
      "filter; docs/turbulence.md).";
  m.def(
      "edr_from_wind",
      [](const py::handle& wg, double dt_s, double V, double t0_s, double window_s,
         bool noise_floor, const std::string& sampling, const std::optional<std::string>& filter) {
        const std::vector<double> w = vector_of(wg, "wg_ftps");
        const EdrOptions o = options(window_s, noise_floor, sampling, filter);
        EdrEstimate e;
        {
          py::gil_scoped_release release;
          e = edr_from_wind(w, dt_s, t0_s, V, o);
        }
        return edr_result(e);
      },
      "wg_ftps"_a, "dt_s"_a, "true_airspeed_ftps"_a, py::kw_only(), "t0_s"_a = 0.0,
      "window_s"_a = EdrOptions{}.window_s, "noise_floor"_a = EdrOptions{}.noise_floor,
      "sampling"_a = kDefaultSampling, "filter"_a = py::none(),
      (std::string("EDR of a vertical-wind record w_g [ft/s] at t = t0 + k h flown at V [ft/s]: "
                   "Whittle fit of the -5/3 law over wavelengths 200-20 m.") +
       doc)
          .c_str());
  m.def(
      "edr_from_acceleration",
      [](const py::handle& dn, double dt_s, double V, const DiscreteModel& model, double station_ft,
         double t0_s, double window_s, bool noise_floor, const std::string& sampling,
         const std::optional<std::string>& filter) {
        const std::vector<double> x = vector_of(dn, "dn_g");
        const EdrOptions o = options(window_s, noise_floor, sampling, filter);
        EdrEstimate e;
        {
          py::gil_scoped_release release;
          e = edr_from_acceleration(x, dt_s, t0_s, V, model, station_ft, o);
        }
        return edr_result(e);
      },
      "dn_g"_a, "dt_s"_a, "true_airspeed_ftps"_a, "model"_a, "station_ft"_a, py::kw_only(),
      "t0_s"_a = 0.0, "window_s"_a = EdrOptions{}.window_s,
      "noise_floor"_a = EdrOptions{}.noise_floor, "sampling"_a = kDefaultSampling,
      "filter"_a = py::none(),
      (std::string("EDR of an accelerometer record dn [g] at station d [ft]: its spectrum over "
                   "|H|^2 of the DiscreteModel (at the record's h) is the wind's.") +
       doc)
          .c_str());
}

}  // namespace gustload::python
