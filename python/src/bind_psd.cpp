// psd.hpp: the Welch PSD of a record (`gustload psd`'s estimate, docs/spectra.md).
#include "common.hpp"
#include "gustload/analysis/psd.hpp"

namespace gustload::python {

void bind_psd(py::module_& m) {
  m.def(
      "psd",
      [](const py::handle& x, double dt_s, const std::string& window,
         std::optional<double> segment_s, std::optional<std::size_t> segment_samples,
         double overlap_percent, const std::string& detrend, const std::string& frequency_unit) {
        const std::vector<double> v = vector_of(x, "x");
        PsdOptions o;
        o.window = parse_welch_window(window);
        o.detrend = parse_detrend(detrend);
        o.frequency_unit = parse_frequency_unit(frequency_unit);
        o.overlap_percent = overlap_percent;
        if (segment_s) o.segment_s = *segment_s;
        if (segment_samples) o.segment_samples = *segment_samples;
        PsdEstimate e;
        {
          py::gil_scoped_release release;
          e = psd(v, dt_s, o);
        }
        const FrequencyUnit u = o.frequency_unit;
        std::vector<double> f, p;
        for (double fj : e.frequency_hz) f.push_back(frequency_in(u, fj));
        for (double pj : e.psd) p.push_back(density_in(u, pj));
        double band = 0;
        for (double pj : e.psd) band += pj / (static_cast<double>(e.segment) * dt_s);
        py::dict d;
        d["frequency"] = copy_array(f);
        d["psd"] = copy_array(p);
        d["frequency_unit"] = frequency_unit_name(u);
        d["window"] = welch_window_name(e.window);
        d["detrend"] = detrend_name(e.detrend);
        d["overlap_percent"] = overlap_percent;
        d["dt_s"] = dt_s;
        d["samples"] = v.size();
        d["segment_samples"] = e.segment;
        d["segment_s"] = static_cast<double>(e.segment) * dt_s;
        d["overlap_samples"] = e.overlap_samples;
        d["segments"] = e.segments;
        d["degrees_of_freedom"] = e.degrees_of_freedom;
        d["bin_correlation"] = e.bin_correlation;
        d["enbw"] = frequency_in(u, e.enbw_hz);
        d["band_variance"] = band;
        return make_result("PsdEstimate", d);
      },
      "x"_a, "dt_s"_a, py::kw_only(), "window"_a = welch_window_name(PsdOptions{}.window),
      "segment_s"_a = py::none(), "segment_samples"_a = py::none(),
      "overlap_percent"_a = PsdOptions{}.overlap_percent,
      "detrend"_a = detrend_name(PsdOptions{}.detrend),
      "frequency_unit"_a = frequency_unit_name(PsdOptions{}.frequency_unit),
      "One-sided Welch PSD of x (any unit) sampled every dt_s [s]: segments of segment_s [s] or "
      "segment_samples (default: the largest power of two within an eighth of the record), "
      "overlap_percent [0, 99], window 'hann', 'hamming', 'blackman' or 'rectangular', detrend "
      "'none', 'mean' or 'linear' per segment. Returns a PsdEstimate: frequency (bins 1 .. N/2 - "
      "1) and psd (units^2 per frequency_unit: 'Hz', or 'rad/s' with omega = 2 pi f and the "
      "density per rad/s), segments, degrees_of_freedom (of a bin: psd / S ~ chi^2_nu / nu), "
      "bin_correlation, enbw, band_variance (the psd's integral) and the settings. The scaling "
      "is scipy.signal.welch's 'density' (docs/spectra.md).");
}

}  // namespace gustload::python
