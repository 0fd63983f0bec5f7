// Power spectral densities of winds and loads (include/gustload/analysis/psd.hpp).
#include "gustload/analysis/psd.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/frequency_response.hpp"
#include "gustload/model/state_space.hpp"

namespace gustload {
namespace {

constexpr double kPi = units::kPi;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

PsdSeries estimate(PsdSeriesKind kind, std::string unit, std::span<const double> x, double h,
                   const PsdOptions& options) {
  PsdSeries s;
  s.kind = kind;
  s.unit = std::move(unit);
  s.dt_s = h;
  s.samples = x.size();
  s.welch = psd(x, h, options);
  const double df = 1 / (static_cast<double>(s.welch.segment) * h);
  for (double p : s.welch.psd) s.band_variance += p * df;
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  for (double v : x) s.variance += (v - mean) * (v - mean);
  s.variance /= static_cast<double>(x.size());
  return s;
}

}  // namespace

std::string frequency_unit_name(FrequencyUnit unit) {
  return unit == FrequencyUnit::hz ? "Hz" : "rad/s";
}

FrequencyUnit parse_frequency_unit(const std::string& name) {
  const std::string n = lower(name);
  if (n == "hz") return FrequencyUnit::hz;
  if (n == "rad/s" || n == "rad_per_s") return FrequencyUnit::rad_per_s;
  throw InputError(fmt::format("frequency unit '{}' is not known: it must be Hz or rad/s", name));
}

double frequency_in(FrequencyUnit unit, double f_hz) {
  return unit == FrequencyUnit::hz ? f_hz : 2 * kPi * f_hz;
}

double density_in(FrequencyUnit unit, double per_hz) {
  return unit == FrequencyUnit::hz ? per_hz : per_hz / (2 * kPi);
}

WelchOptions welch_options(const PsdOptions& o, std::size_t n, double h) {
  WelchOptions w;
  w.window = o.window;
  w.detrend = o.detrend;
  w.overlap = check_quantity(Quantity::psd_overlap, o.overlap_percent, "overlap_percent: ") / 100;
  if (o.segment_samples > 0) {
    w.segment = o.segment_samples;
  } else if (o.segment_s != 0) {  // a negative or NaN one refused by the check
    check_quantity(Quantity::psd_segment, o.segment_s, "segment_s: ");
    w.segment = static_cast<std::size_t>(std::llround(o.segment_s / h));
  } else {
    w.segment = 8;
    while (w.segment * 2 <= n / 8) w.segment *= 2;
  }
  const char* option = o.segment_samples > 0 ? "segment_samples" : "segment_s";
  if (w.segment < 8) {
    throw InputError(fmt::format(
        "{}: a segment of {} sample(s) at h = {} s is too short: it needs at least 8 samples "
        "({} s)",
        option, w.segment, h, 8 * h));
  }
  if (w.segment > n) {
    throw InputError(fmt::format(
        "{}: a segment of {} samples ({} s at h = {} s) is longer than the record ({} samples, "
        "{} s)",
        option, w.segment, static_cast<double>(w.segment) * h, h, n, static_cast<double>(n) * h));
  }
  return w;
}

PsdEstimate psd(std::span<const double> x, double h, const PsdOptions& options) {
  return welch_psd(x, h, welch_options(options, x.size(), h));
}

std::string psd_series_kind_name(PsdSeriesKind kind) {
  switch (kind) {
    case PsdSeriesKind::wind:
      return "wind";
    case PsdSeriesKind::load:
      return "load";
    case PsdSeriesKind::measured:
      return "measured";
  }
  return "?";
}

std::vector<std::size_t> log_spaced_indices(const std::vector<double>& f, double per_decade) {
  std::vector<std::size_t> rows;
  if (f.empty()) return rows;
  GUSTLOAD_ASSERT(f.front() > 0 && per_decade > 0, "log_spaced_indices: f > 0");
  const double step = std::pow(10.0, 1 / per_decade);
  for (double target = f.front(); target <= f.back() * (1 + 1e-12); target *= step) {
    const auto it = std::lower_bound(f.begin(), f.end(), target * (1 - 1e-12));
    const auto j = static_cast<std::size_t>(std::distance(f.begin(), it));
    if (j < f.size() && (rows.empty() || rows.back() != j)) rows.push_back(j);
  }
  if (rows.back() != f.size() - 1) rows.push_back(f.size() - 1);
  return rows;
}

PsdResult study_psd(const StudyResult& study, const std::optional<TurbulenceSpec>& turbulence,
                    const PsdOptions& options) {
  PsdResult r;
  r.point = study.point;
  r.wind_description = study.wind_description;
  r.turbulence = turbulence;
  r.options = options;
  const double h = study.dt_s, V = study.point.true_airspeed_ftps;
  PsdSeries wind = estimate(PsdSeriesKind::wind, "ft/s", study.wg_ftps, h, options);
  const std::vector<double> f = wind.welch.frequency_hz;  // wind is moved into the result
  std::vector<double> omega(f.size()), phi(f.size()), sampled;
  if (turbulence) {
    for (std::size_t j = 0; j < f.size(); ++j) {
      omega[j] = 2 * kPi * f[j];
      phi[j] = 2 * kPi * temporal_psd(*turbulence, omega[j], V);  // per rad/s -> per Hz
    }
    sampled = sampled_psd(*turbulence, V, h, f);
    wind.continuous = phi;
    wind.sampled = sampled;
  }
  r.series.push_back(std::move(wind));
  for (const StudySeries& ss : study.series) {
    PsdSeries s = estimate(PsdSeriesKind::load, "g", ss.dn_g, h, options);
    s.spec = ss.spec;
    s.station_name = ss.station_name;
    s.station_ft = ss.station_ft;
    std::size_t m = 0;
    while (m + 1 < study.discrete.size() && !(study.discrete[m].spec == ss.spec)) ++m;
    const DiscreteModel& dm = study.discrete[m];
    if (turbulence && !(dm.growth_rate_per_s > 0)) {
      const StationTransferFunction tf = model_transfer_function(study.point, ss.spec);
      const std::vector<Complex> Hc = frequency_response(tf, ss.station_ft, omega);
      const std::vector<Complex> Hd = frequency_response(dm, ss.station_ft, omega);
      s.continuous.resize(f.size());
      s.sampled.resize(f.size());
      for (std::size_t j = 0; j < f.size(); ++j) {
        s.continuous[j] = std::norm(Hc[j]) * phi[j];
        s.sampled[j] = std::norm(Hd[j]) * sampled[j];
      }
    }
    r.series.push_back(std::move(s));
  }
  return r;
}

void add_measured_psd(PsdResult& result, std::span<const double> dn_g, double dt_s,
                      const std::string& station_name, double station_ft,
                      const std::string& column) {
  PsdSeries s = estimate(PsdSeriesKind::measured, "g", dn_g, dt_s, result.options);
  s.station_name = station_name;
  s.station_ft = station_ft;
  s.column = column;
  result.series.push_back(std::move(s));
}

}  // namespace gustload
