// Eddy dissipation rate (include/gustload/analysis/edr.hpp, docs/turbulence.md).
#include "gustload/analysis/edr.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/frequency_response.hpp"

namespace gustload {
namespace {

constexpr double kPi = units::kPi;
constexpr double kM = units::kMetersPerFoot;

// The sampling's factor of the model, A(f) in m(f) = C_T (2 pi / V)^(-2/3) f^(-5/3) A(f):
//   point:         A(f) = sum_{m in Z} |G(f + m f_s)|^2 |1 + m r|^(-5/3),  r = f_s / f >= 2
//   anti-aliased:  A(f) = |G(f)|^2
// (G the filter, 1 without one). The folded sum takes m = +-1 .. M exactly and the rest by the
// integral of 2 (m r)^(-5/3) from M + 1/2 (midpoint rule: its error is below 1e-9 of A at M =
// 2000), times |G((M + 1/2) f_s)|^2 with a filter (that tail is then below 1e-7 of A).
double sampling_factor(double f, double fs, const Sampling& sampling) {
  if (sampling.kind == SamplingKind::anti_aliased) return sampling.filter_gain2(f);
  constexpr int kTerms = 2000;
  const double r = fs / f;
  double a = sampling.filter_gain2(f);
  for (int m = kTerms; m >= 1; --m) {  // small terms first
    a += std::pow(m * r + 1, -5.0 / 3) * sampling.filter_gain2(f + m * fs) +
         std::pow(m * r - 1, -5.0 / 3) * sampling.filter_gain2(m * fs - f);
  }
  a += 2 * std::pow(r, -5.0 / 3) * 1.5 * std::pow(kTerms + 0.5, -2.0 / 3) *
       sampling.filter_gain2((kTerms + 0.5) * fs);
  return a;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Whittle maximum likelihood of P_j ~ (e m_j + N) Exp(1) over e > 0, N >= 0 by Fisher scoring
// from the floor-free estimate: score U_a = sum x_a (P - S) / S^2, information I_ab = sum x_a x_b /
// S^2, x = (m_j, 1), S = e m_j + N. Where the optimum has N <= 0, the floor-free estimate.
double fit_with_noise_floor(const std::vector<double>& P, const std::vector<double>& m, double e0) {
  double e = e0, N = 0;
  // Start the floor at a tenth of the smallest ordinate's level: inside the feasible region.
  double pmin = P[0];
  for (double p : P) pmin = std::min(pmin, p);
  N = 0.1 * pmin;
  for (int it = 0; it < 200; ++it) {
    double U0 = 0, U1 = 0, I00 = 0, I01 = 0, I11 = 0;
    for (std::size_t j = 0; j < P.size(); ++j) {
      const double S = e * m[j] + N;
      const double r = (P[j] - S) / (S * S), w = 1 / (S * S);
      U0 += m[j] * r;
      U1 += r;
      I00 += m[j] * m[j] * w;
      I01 += m[j] * w;
      I11 += w;
    }
    const double det = I00 * I11 - I01 * I01;
    if (!(det > 0)) break;
    double de = (I11 * U0 - I01 * U1) / det, dN = (I00 * U1 - I01 * U0) / det;
    // Keep e > 0 and N >= 0: halve the step until it stays inside.
    double step = 1;
    while (step > 1e-9 && (e + step * de <= 0 || N + step * dN < 0)) step *= 0.5;
    if (e + step * de <= 0) break;     // no feasible step: keep the current point
    if (N + step * dN < 0) return e0;  // the optimum is at N = 0: the floor-free estimate
    e += step * de;
    N += step * dN;
    if (std::abs(step * de) <= 1e-12 * e && std::abs(step * dN) <= 1e-12 * (N + e * m[0])) break;
  }
  return e > 0 && std::isfinite(e) ? e : e0;
}

// gain2(f): what divides the periodogram of x to give the wind's, (x unit / (ft/s))^2; every
// sample of x is checked against the range of its quantity (a gust velocity or a load increment).
EdrEstimate estimate(std::string method, std::span<const double> x, Quantity sample_quantity,
                     double h, double t0, double V, const EdrOptions& o,
                     const std::function<double(double)>& gain2) {
  check_quantity(Quantity::time_step, h, "EDR: ");
  check_quantity(Quantity::time_stamp, t0, "EDR: start ");
  check_quantity(Quantity::true_airspeed, V, "EDR: ");
  check_quantity(Quantity::edr_window, o.window_s, "EDR: ");
  if (!(o.min_wavelength_m > 0 && o.max_wavelength_m > o.min_wavelength_m &&
        std::isfinite(o.max_wavelength_m))) {
    throw InputError(
        fmt::format("EDR: the band's wavelengths {} m .. {} m must satisfy 0 < min < max",
                    o.min_wavelength_m, o.max_wavelength_m));
  }
  check_samples(sample_quantity, x, "EDR: ");
  const double fs = 1 / h;
  const Sampling& sampling = o.sampling;
  if (sampling.kind == SamplingKind::anti_aliased && sampling.filter &&
      !(sampling.filter->corner_hz < 0.5 * fs)) {
    throw InputError(fmt::format(
        "EDR: sampling '{}': the filter's corner {} Hz is not below the Nyquist frequency {} Hz "
        "at h = {} s, so it does not anti-alias the record; for a record filtered so and then "
        "sampled say 'point, {}' (the folded spectrum of the filtered signal)",
        sampling.text(), sampling.filter->corner_hz, 0.5 * fs, h, sampling.filter->text()));
  }
  EdrEstimate out;
  out.method = std::move(method);
  out.sampling = sampling.text();
  const auto n = static_cast<std::size_t>(std::llround(o.window_s / h));
  out.window_samples = n;
  out.window_s = static_cast<double>(n) * h;
  out.noise_floor = o.noise_floor;
  if (n < 16 || x.size() < n) {
    throw InputError(fmt::format(
        "EDR: the record has {} samples ({} s at h = {} s), shorter than one window of {} s ({} "
        "samples; at least 16)",
        x.size(), static_cast<double>(x.size()) * h, h, o.window_s, n));
  }
  const double V_mps = V * kM;
  out.band_low_hz = V_mps / o.max_wavelength_m;
  out.band_high_hz = std::min(V_mps / o.min_wavelength_m, 0.8 * 0.5 * fs);
  // Above a filter's corner the fit would rest on its roll-off, i.e. on how exactly the filter is
  // known, and divide the record's noise by a small |G|^2: the band stops at the corner.
  if (sampling.filter) out.band_high_hz = std::min(out.band_high_hz, sampling.filter->corner_hz);
  // Ordinates f_j = j / (n h) in the band, and the model with eps^(2/3) = 1 there, (m/s)^2/Hz.
  std::vector<std::size_t> bins;
  std::vector<double> model;
  const double CT = transverse_inertial_coefficient();
  for (std::size_t j = 1; j < n / 2; ++j) {
    const double f = static_cast<double>(j) / out.window_s;
    if (f < out.band_low_hz || f > out.band_high_hz) continue;
    bins.push_back(j);
    model.push_back(CT * std::pow(2 * kPi / V_mps, -2.0 / 3) * std::pow(f, -5.0 / 3) *
                    sampling_factor(f, fs, sampling) * gain2(f));
  }
  out.ordinates = bins.size();
  if (bins.size() < 8) {
    throw InputError(fmt::format(
        "EDR: the inertial-range band {:.4g} .. {:.4g} Hz (wavelengths {} .. {} m at "
        "{} ft/s{}) holds {} periodogram ordinate(s) of a {} s window at h = {} s; it needs at "
        "least 8: use a longer window or a smaller time step",
        out.band_low_hz, out.band_high_hz, o.max_wavelength_m, o.min_wavelength_m, V,
        sampling.filter
            ? fmt::format(", up to the filter's corner {} Hz", sampling.filter->corner_hz)
            : std::string(),
        bins.size(), out.window_s, h));
  }
  for (std::size_t start = 0; start + n <= x.size(); start += n) {
    const PsdEstimate p = welch_psd(x.subspan(start, n), h, n);  // one Hann segment
    double sum = 0;
    std::vector<double> P(bins.size());
    for (std::size_t i = 0; i < bins.size(); ++i) {
      // psd[j - 1] is at f_j; ft -> m for the wind (gain2 carries the record's own unit).
      P[i] = p.psd[bins[i] - 1] * kM * kM;
      sum += P[i] / model[i];
    }
    double eps23 = sum / static_cast<double>(bins.size());
    if (o.noise_floor) eps23 = fit_with_noise_floor(P, model, eps23);
    out.windows.push_back({t0 + static_cast<double>(start) * h,
                           t0 + static_cast<double>(start + n - 1) * h, std::sqrt(eps23)});
  }
  std::vector<double> values;
  for (const auto& w : out.windows) values.push_back(w.edr_m23_per_s);
  out.median_edr_m23_per_s = median(values);
  out.peak_edr_m23_per_s = *std::max_element(values.begin(), values.end());
  out.mean_edr_m23_per_s =
      std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  out.peak_category = icao_category(out.peak_edr_m23_per_s);
  return out;
}

}  // namespace

IcaoTurbulence icao_category(double edr) {
  if (!(std::isfinite(edr) && edr >= 0)) {
    throw InputError(
        fmt::format("ICAO category of EDR = {} m^(2/3)/s: an EDR is a finite number "
                    ">= 0",
                    edr));
  }
  if (edr >= 0.45) return IcaoTurbulence::severe;
  if (edr >= 0.20) return IcaoTurbulence::moderate;
  if (edr >= 0.10) return IcaoTurbulence::light;
  return IcaoTurbulence::nil;
}

std::string icao_category_name(IcaoTurbulence c) {
  switch (c) {
    case IcaoTurbulence::nil:
      return "nil";
    case IcaoTurbulence::light:
      return "light";
    case IcaoTurbulence::moderate:
      return "moderate";
    case IcaoTurbulence::severe:
      return "severe";
  }
  return "nil";
}

EdrEstimate edr_from_wind(std::span<const double> wg, double h, double t0, double V,
                          const EdrOptions& o) {
  return estimate("wind", wg, Quantity::gust_velocity, h, t0, V, o, [](double) { return 1.0; });
}

EdrEstimate edr_from_acceleration(std::span<const double> dn, double h, double t0, double V,
                                  const DiscreteModel& model, double station_ft,
                                  const EdrOptions& o) {
  check_quantity(Quantity::station, station_ft, "EDR: ");
  if (std::abs(model.dt_s - h) > 1e-9 * h) {
    throw InputError(fmt::format(
        "EDR: the model is discretized at h = {} s, the accelerometer record is sampled at {} s",
        model.dt_s, h));
  }
  return estimate("acceleration", dn, Quantity::acceleration, h, t0, V, o, [&](double f_hz) {
    const double w = 2 * kPi * f_hz;  // rad/s, below pi/h (the band ends at 0.8 Nyquist)
    return std::norm(frequency_response(model, station_ft, std::span(&w, 1))[0]);  // (g/(ft/s))^2
  });
}

}  // namespace gustload
