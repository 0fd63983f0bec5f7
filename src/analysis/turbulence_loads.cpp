// The continuous-turbulence loads of CS-25.341(b) (gust_loads.hpp): A-bar and N0 from the spectral
// moments of |H|^2 Phi, continuous or through the triangle-hold model at a time step.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/gust_loads_internal.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/units.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/model/frequency_response.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/model/triangle_hold.hpp"
#include "numerics/quadrature.hpp"

namespace gustload {
namespace {

constexpr double kPi = units::kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double aliased_psd(const TurbulenceSpec& spectrum, double V, double dt_s, double omega) {
  // S(w) = Phi(w) + sum_{k>=1} [Phi(k ws - w) + Phi(k ws + w)], ws = 2 pi/h, 0 <= w <= pi/h;
  // the terms beyond k = K by the midpoint rule's integral of the asymptote
  // Phi ~ C w^(-5/3) (von Karman; Dryden's w^-2 tail is summed the same way, conservatively).
  const double ws = 2 * kPi / dt_s;
  constexpr int K = 64;
  double sum = temporal_psd(spectrum, omega, V);
  for (int k = 1; k <= K; ++k) {
    sum += temporal_psd(spectrum, k * ws - omega, V) + temporal_psd(spectrum, k * ws + omega, V);
  }
  // C from the last term: Phi(K ws) (K ws)^(5/3); 2 sum_{k>K} C (k ws)^(-5/3) ~ 2 C ws^(-5/3)
  // (3/2) (K + 1/2)^(-2/3).
  const double c = temporal_psd(spectrum, K * ws, V) * std::pow(K * ws, 5.0 / 3.0);
  sum += 2 * c * std::pow(ws, -5.0 / 3.0) * 1.5 * std::pow(K + 0.5, -2.0 / 3.0);
  return sum;
}

int high_frequency_power(const RationalFunction& H) {
  const auto& c = H.numerator.coefficients();
  double scale = 1;
  for (const Complex& p : H.poles) scale = std::max(scale, std::abs(p));
  int m = static_cast<int>(c.size()) - 1;
  double largest = 0;
  for (int k = 0; k <= m; ++k) largest = std::max(largest, std::abs(c[k]) * std::pow(scale, k));
  while (m > 0 && std::abs(c[m]) * std::pow(scale, m) <= 1e-12 * largest) --m;
  return 2 * (m - static_cast<int>(H.poles.size()));
}

SpectralMoments spectral_moments(const std::function<double(double)>& gain2,
                                 const std::function<double(double)>& psd, double cutoff, int power,
                                 const std::vector<double>& breakpoints) {
  // psd ~ w^(-5/3) at high frequency: int gain2 psd converges for power < 2/3, the second
  // moment for power < -4/3.
  const bool unlimited = std::isinf(cutoff);
  GUSTLOAD_ASSERT(!unlimited || power < 1, "divergent A-bar integral without a cut-off");
  double lo = kInf, hi = 0;
  for (double b : breakpoints) lo = std::min(lo, b), hi = std::max(hi, b);
  lo = std::min(lo, cutoff) * 1e-7;
  // Below lo the integrand is its value at 0 to O(lo^2): added in closed form.
  const double low_part0 = gain2(0.0) * psd(0.0) * lo;
  auto f0 = [&](double w) { return gain2(w) * psd(w); };
  auto f2 = [&](double w) { return w * w * gain2(w) * psd(w); };
  const double tail_from = hi * 1e3;
  const Quadrature q0 = integrate_log_frequency(f0, lo, cutoff, breakpoints, 1e-10, tail_from);
  SpectralMoments m;
  m.m0 = q0.value + low_part0;
  m.a_bar = std::sqrt(m.m0);
  if (!unlimited || power < -1) {
    const Quadrature q2 = integrate_log_frequency(f2, lo, cutoff, breakpoints, 1e-10, tail_from);
    m.m2 = q2.value;
    m.n0_hz = std::sqrt(m.m2 / m.m0) / (2 * kPi);
  }
  return m;
}

TurbulenceLoadsResult turbulence_loads(const Aircraft& aircraft,
                                       const TurbulenceLoadsRequest& request) {
  if (request.models.empty()) throw InputError("turbulence loads: no model given");
  TurbulenceLoadsResult out;
  out.condition = certification_condition(aircraft, request.condition, request.speed, request.fg);
  const CertificationCondition& cc = out.condition;
  out.scale_ft = check_quantity(Quantity::turbulence_scale, request.scale_ft);
  const double V = cc.point.true_airspeed_ftps;
  double cutoff = kInf;
  if (request.max_frequency_hz) {
    cutoff = 2 * kPi * check_quantity(Quantity::frequency, *request.max_frequency_hz);
  }
  if (request.dt_s) {
    out.dt_s = check_quantity(Quantity::time_step, *request.dt_s);
    const double nyquist = kPi / *out.dt_s;
    if (nyquist < cutoff) {
      if (std::isfinite(cutoff)) {
        out.notes.push_back(fmt::format(
            "the cut-off {} Hz is above the Nyquist frequency {} Hz of h = {} s: integrated to "
            "the Nyquist frequency",
            cutoff / (2 * kPi), nyquist / (2 * kPi), *out.dt_s));
      }
      cutoff = nyquist;
    }
  }
  if (std::isfinite(cutoff)) out.max_frequency_hz = cutoff / (2 * kPi);
  // U_sigma_ref depends on the altitude and the speed alone; U_sigma = U_sigma_ref F_g needs F_g.
  out.u_sigma_ref_tas_ftps = reference_turbulence_intensity_tas_ftps(cc.altitude_ft, cc.speed);
  if (!cc.fg) {
    out.notes.push_back(
        "F_g is unknown (neither given nor in the aircraft file): U_sigma and the design dn are "
        "null; A-bar and N0 do not depend on it");
  }
  const TurbulenceSpec spectrum =
      TurbulenceSpec::make(TurbulenceForm::von_karman, 1.0, out.scale_ft);
  // The continuous model sees Phi; the discrete one the spectrum of the sampled input, Phi
  // folded about the Nyquist frequency (aliased_psd), which is what a simulation at h sees.
  std::function<double(double)> psd = [&](double w) { return temporal_psd(spectrum, w, V); };
  if (out.dt_s) {
    psd = [&](double w) { return aliased_psd(spectrum, V, *out.dt_s, w); };
  }
  const std::vector<double> stations = resolve_stations(aircraft, request.stations);
  bool n0_note = false;
  for (const ModelSpec& spec : request.models) {
    refuse_gravity(spec, "turbulence loads");
    const StationTransferFunction tf = model_transfer_function(cc.point, spec);
    std::optional<DiscreteModel> discrete;
    if (out.dt_s) discrete = discretize(tf, spec, *out.dt_s);
    std::vector<double> breakpoints{V / out.scale_ft};
    for (const Complex& p : tf.poles) breakpoints.push_back(std::abs(p));
    for (double d : stations) {
      const RationalFunction H = tf.at(d);
      const int power = discrete ? -10 : high_frequency_power(H);
      std::function<double(double)> gain2;
      if (discrete) {
        gain2 = [&, d](double w) {
          const double ws[1] = {std::min(w, kPi / *out.dt_s)};
          return std::norm(frequency_response(*discrete, d, ws)[0]);
        };
      } else {
        gain2 = [&H](double w) { return std::norm(H(Complex(0, w))); };
      }
      if (std::isinf(cutoff) && power >= 1) {
        throw QuantityError(Quantity::frequency,
                            fmt::format("turbulence loads: {} at station {} ft is improper "
                                        "(|H(jw)| grows like w: the gust's "
                                        "rate w_g' reaches the load directly), so with the von "
                                        "Karman spectrum (~ w^(-5/3)) "
                                        "the A-bar integral diverges: A-bar grows like w_c^(2/3) "
                                        "with the cut-off w_c; give "
                                        "a cut-off frequency",
                                        spec.label(), d));
      }
      TurbulenceLoadsRow row;
      row.spec = spec;
      row.station_ft = d;
      row.station_name = aircraft.station_name(d);
      row.high_frequency_power = power;
      const SpectralMoments m = spectral_moments(gain2, psd, cutoff, power, breakpoints);
      row.a_bar_g_per_ftps = m.a_bar;
      row.n0_hz = m.n0_hz;
      if (!m.n0_hz) n0_note = true;
      if (discrete) {
        // (2/h)^2 sin^2(w h/2) in place of w^2: the difference of consecutive samples.
        const double h = *out.dt_s;
        auto f2h = [&](double w) {
          const double s = 2 * std::sin(0.5 * w * h) / h;
          return s * s * gain2(w) * psd(w);
        };
        double lo = cutoff;
        for (double b : breakpoints) lo = std::min(lo, b);
        const double m2h = integrate_log_frequency(f2h, lo * 1e-7, cutoff, breakpoints).value;
        const double rho = std::max(-1.0, 1 - 0.5 * h * h * m2h / m.m0);
        row.sampled_n0_hz = std::acos(rho) / (2 * kPi * h);
      }
      if (std::isfinite(cutoff)) {
        const double twice = discrete ? cutoff : 2 * cutoff;
        if (!discrete) {
          row.a_bar_at_twice_cutoff_g_per_ftps =
              spectral_moments(gain2, psd, twice, power, breakpoints).a_bar;
        }
      }
      if (out.u_sigma_ref_tas_ftps && cc.fg) {
        row.u_sigma_tas_ftps = *out.u_sigma_ref_tas_ftps * *cc.fg;
        row.design_dn_g = row.a_bar_g_per_ftps * *row.u_sigma_tas_ftps;
      }
      out.rows.push_back(std::move(row));
    }
  }
  if (n0_note) {
    out.notes.push_back(
        "N0 is null without a cut-off: every model has direct feedthrough (|H| -> const), so "
        "int w^2 |H|^2 Phi dw grows like w_c^(4/3) and N0 like w_c^(2/3) with the cut-off "
        "w_c");
  }
  if (out.dt_s) {
    out.notes.push_back(
        "discrete model: A-bar at twice the cut-off is null (the triangle hold is defined up to "
        "the Nyquist frequency only)");
  }
  return out;
}

TurbulenceIntegrand turbulence_integrand(const Aircraft& aircraft, const std::string& condition,
                                         const ModelSpec& spec, double station_ft, double scale_ft,
                                         double max_frequency_hz, int points) {
  const FlightPoint point = resolve(aircraft, condition);
  const double V = point.true_airspeed_ftps;
  const TurbulenceSpec spectrum = TurbulenceSpec::make(
      TurbulenceForm::von_karman, 1.0, check_quantity(Quantity::turbulence_scale, scale_ft));
  const RationalFunction H = model_transfer_function(point, spec).at(station_ft);
  const double hi = 2 * kPi * check_quantity(Quantity::frequency, max_frequency_hz);
  const double lo = std::min(1e-2 * V / scale_ft, hi * 1e-3);
  TurbulenceIntegrand out;
  for (int k = 0; k < points; ++k) {
    const double w = lo * std::pow(hi / lo, static_cast<double>(k) / (points - 1));
    out.omega_rad_per_s.push_back(w);
    out.value.push_back(std::norm(H(Complex(0, w))) * temporal_psd(spectrum, w, V));
  }
  return out;
}

}  // namespace gustload
