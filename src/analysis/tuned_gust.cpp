// The tuned discrete gust of CS-25.341(a) (gust_loads.hpp): the exact 1-cosine response by
// partial fractions and the search for the critical gradient.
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
#include "gustload/model/state_space.hpp"
#include "numerics/complex_expm1.hpp"
#include "numerics/golden_section.hpp"

namespace gustload {
namespace {

constexpr double kPi = units::kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The response of H to u(t) = (U/2)(1 - cos w t) on [0, T], T = 2 pi / w, then free.
class OneMinusCosine {
 public:
  OneMinusCosine(const PartialFractions& H, double V, double gradient_ft, double U)
      : H_(H), U_(U), w_(kPi * V / gradient_ft), T_(2.0 * gradient_ft / V) {
    xT_.resize(H.poles.size());
    for (std::size_t i = 0; i < H.poles.size(); ++i) xT_[i] = state(i, T_);
  }
  double duration() const { return T_; }

  double u(double t) const { return t >= T_ ? 0.0 : 0.5 * U_ * (1.0 - std::cos(w_ * t)); }
  double du(double t) const { return t >= T_ ? 0.0 : 0.5 * U_ * w_ * std::sin(w_ * t); }
  double d2u(double t) const { return t >= T_ ? 0.0 : 0.5 * U_ * w_ * w_ * std::cos(w_ * t); }

  // x_i(t) for 0 <= t <= T (closed form of the header).
  Complex state(std::size_t i, double t) const {
    const Complex p = H_.poles[i];
    const Complex e1 = complex_expm1(p * t);
    const double s = std::sin(0.5 * w_ * t);
    const Complex ramp = std::abs(p * t) < 1e-300 ? Complex(t) : e1 / p;
    const Complex osc = (w_ * std::sin(w_ * t) + p * (e1 + 2.0 * s * s)) / (w_ * w_ + p * p);
    return 0.5 * U_ * (ramp - osc);
  }
  Complex x(std::size_t i, double t) const {
    return t >= T_ ? xT_[i] * std::exp(H_.poles[i] * (t - T_)) : state(i, t);
  }
  double y(double t) const {
    Complex sum = 0;
    for (std::size_t i = 0; i < H_.poles.size(); ++i) sum += H_.residues[i] * x(i, t);
    return H_.E * du(t) + H_.D * u(t) + sum.real();
  }
  double dy(double t) const {
    Complex sum = 0;
    const double ut = u(t);
    for (std::size_t i = 0; i < H_.poles.size(); ++i)
      sum += H_.residues[i] * (H_.poles[i] * x(i, t) + ut);
    return H_.E * d2u(t) + H_.D * du(t) + sum.real();
  }
  // Bound on |y(t)| for t >= T, and on one pole's term.
  double term_bound(std::size_t i, double t) const {
    return std::abs(H_.residues[i] * xT_[i]) * std::exp(H_.poles[i].real() * (t - T_));
  }
  double free_bound(double t) const {
    double b = 0;
    for (std::size_t i = 0; i < H_.poles.size(); ++i) b += term_bound(i, t);
    return b;
  }

 private:
  const PartialFractions& H_;
  double U_, w_, T_;
  std::vector<Complex> xT_;
};

struct Extremes {
  double max = -kInf, t_max = 0, min = kInf, t_min = 0;
  void add(double t, double v) {
    if (v > max) max = v, t_max = t;
    if (v < min) min = v, t_min = t;
  }
};

// Extremes of y on [a, b] sampled at n intervals: grid values, and every sign change of y'
// refined by bisection.
void scan_piece(const OneMinusCosine& r, double a, double b, int n, Extremes& e) {
  const double step = (b - a) / n;
  double t0 = a, d0 = r.dy(a);
  e.add(a, r.y(a));
  for (int k = 1; k <= n; ++k) {
    const double t1 = k == n ? b : a + k * step;
    const double d1 = r.dy(t1);
    e.add(t1, r.y(t1));
    if ((d0 > 0 && d1 < 0) || (d0 < 0 && d1 > 0)) {
      double lo = t0, hi = t1, dlo = d0;
      for (int it = 0; it < 80 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
        const double mid = 0.5 * (lo + hi);
        const double dm = r.dy(mid);
        if ((dm > 0) == (dlo > 0)) {
          lo = mid, dlo = dm;
        } else {
          hi = mid;
        }
      }
      const double tm = 0.5 * (lo + hi);
      e.add(tm, r.y(tm));
    }
    t0 = t1, d0 = d1;
  }
}

}  // namespace

PartialFractions partial_fractions(const RationalFunction& H) {
  PartialFractions pf;
  pf.poles = H.poles;
  const std::size_t n = H.poles.size();
  const Polynomial den = H.denominator();  // monic, degree n
  std::vector<double> num = H.numerator.coefficients();
  num.resize(std::max(num.size(), n + 2), 0.0);
  for (std::size_t k = n + 2; k < num.size(); ++k) {
    if (num[k] != 0.0) throw InputError("gust response: transfer function improper by more than 1");
  }
  if (num[n + 1] != 0.0) {
    pf.E = num[n + 1];
    for (std::size_t k = 0; k <= n; ++k) num[k + 1] -= pf.E * den[k];
  }
  pf.D = num[n];
  for (std::size_t i = 0; i < n; ++i) {
    Complex prod = 1.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      // Nearly coincident relative to the pair itself: the residues lose digits as the gap
      // shrinks against the poles' size. (Relative to the largest pole, a stiff pole far away,
      // e.g. -4.5e12 1/s for a tiny pitch inertia, made -4.56 and -30 1/s "coincide".)
      const Complex gap = H.poles[i] - H.poles[j];
      if (std::abs(gap) < 1e-6 * std::max(std::abs(H.poles[i]), std::abs(H.poles[j]))) {
        throw InputError(fmt::format(
            "gust response: poles {}{:+}j and {}{:+}j 1/s nearly coincide (a critically damped "
            "short period); the exact gust response by partial fractions needs distinct poles",
            H.poles[i].real(), H.poles[i].imag(), H.poles[j].real(), H.poles[j].imag()));
      }
      prod *= gap;
    }
    pf.residues.push_back(H.numerator(H.poles[i]) / prod);
  }
  return pf;
}

GustResponse one_minus_cosine_response(const PartialFractions& H, double V, double gradient_ft,
                                       double amplitude_ftps) {
  const OneMinusCosine r(H, V, gradient_ft, amplitude_ftps);
  const double T = r.duration();
  // The finest time scale of the response: the gust itself, each pole's time constant and
  // oscillation period.
  double fast = T, slow = T;
  for (const Complex& p : H.poles) {
    fast = std::min(fast, 1.0 / std::abs(p));
    if (p.imag() != 0) fast = std::min(fast, 2 * kPi / std::abs(p.imag()));
    slow = std::max(slow, 1.0 / std::max(-p.real(), 1e-300));
  }
  Extremes e;
  const int n_gust = static_cast<int>(std::clamp(64.0 * T / fast, 256.0, 20000.0));
  scan_piece(r, 0.0, T, n_gust, e);
  // Free response, in pieces of the slowest time constant, until no later value can matter;
  // each piece sampled finely enough for the poles still significant in it.
  const double piece = slow;
  double t = T;
  for (int k = 0; k < 100000; ++k) {
    const double peak = std::max(std::abs(e.max), std::abs(e.min));
    if (r.free_bound(t) <= 1e-7 * peak) break;
    double local = piece;
    for (std::size_t i = 0; i < H.poles.size(); ++i) {
      const Complex p = H.poles[i];
      if (r.term_bound(i, t) <= 1e-9 * peak) continue;
      local = std::min(local, 1.0 / std::abs(p));
      if (p.imag() != 0) local = std::min(local, 2 * kPi / std::abs(p.imag()));
    }
    const int n_piece = static_cast<int>(std::clamp(64.0 * piece / local, 16.0, 20000.0));
    scan_piece(r, t, t + piece, n_piece, e);
    t += piece;
  }
  GustResponse out;
  out.dn_max_g = e.max, out.t_max_s = e.t_max;
  out.dn_min_g = e.min, out.t_min_s = e.t_min;
  return out;
}

std::vector<double> one_minus_cosine_series(const PartialFractions& H, double V, double gradient_ft,
                                            double amplitude_ftps, const std::vector<double>& t_s) {
  const OneMinusCosine r(H, V, gradient_ft, amplitude_ftps);
  std::vector<double> y;
  y.reserve(t_s.size());
  for (double t : t_s) y.push_back(t < 0 ? 0.0 : r.y(t));
  return y;
}

TunedGustSearch search_critical_gradient(const PartialFractions& H, double V, double h_min_ft,
                                         double h_max_ft,
                                         const std::function<double(double)>& amplitude_of_h,
                                         int scan) {
  TunedGustSearch s;
  auto peak = [&](double h) {
    return one_minus_cosine_response(H, V, h, amplitude_of_h(h)).peak_abs_g();
  };
  const int n = h_max_ft > h_min_ft ? std::max(scan, 3) : 1;
  for (int k = 0; k < n; ++k) {
    const double h = n == 1 ? h_min_ft : h_min_ft + (h_max_ft - h_min_ft) * k / (n - 1);
    s.curve.h_ft.push_back(h);
    s.curve.peak_abs_g.push_back(peak(h));
  }
  const auto& P = s.curve.peak_abs_g;
  const auto& Hs = s.curve.h_ft;
  double best_h = Hs[0], best = P[0];
  // Every local maximum of the scan (the ends included) is refined by golden section inside its
  // bracket of neighbouring scan points.
  for (int k = 0; k < n; ++k) {
    const bool left_ok = k == 0 || P[k] >= P[k - 1];
    const bool right_ok = k == n - 1 || P[k] >= P[k + 1];
    if (!(left_ok && right_ok)) continue;
    double a = Hs[std::max(k - 1, 0)], b = Hs[std::min(k + 1, n - 1)];
    if (n == 1) {
      best_h = a, best = P[0];
      break;
    }
    const GoldenSectionBracket g =
        golden_section_minimum([&](double h) { return -peak(h); }, a, b, 0.01);
    // The bracket's interior points and the scan point are candidates (the ends of the range
    // below: a maximum at h_min).
    for (const auto& [h, v] :
         {std::pair{g.c, -g.fc}, std::pair{g.d, -g.fd}, std::pair{Hs[k], P[k]}}) {
      if (v > best) best = v, best_h = h;
    }
    if (k == 0 && peak(h_min_ft) > best) best = peak(h_min_ft), best_h = h_min_ft;
    if (k == n - 1 && peak(h_max_ft) > best) best = peak(h_max_ft), best_h = h_max_ft;
  }
  s.critical_h_ft = best_h;
  s.response = one_minus_cosine_response(H, V, best_h, amplitude_of_h(best_h));
  return s;
}

TunedGustResult tuned_gust(const Aircraft& aircraft, const TunedGustRequest& request) {
  if (request.models.empty()) throw InputError("tuned gust: no model given");
  const double h_min = check_quantity(Quantity::gust_gradient, request.h_min_ft);
  const double h_max = check_quantity(Quantity::gust_gradient, request.h_max_ft);
  if (h_max < h_min) {
    throw InputError(
        fmt::format("gust gradient range {} .. {} ft: the largest H must not be below the smallest",
                    h_min, h_max));
  }
  TunedGustResult out;
  out.condition = certification_condition(aircraft, request.condition, request.speed, request.fg);
  const CertificationCondition& cc = out.condition;
  if (!cc.fg) {
    constexpr std::string_view table =
        "a [certification] table (max_takeoff_weight, max_landing_weight, max_zero_fuel_weight, "
        "max_operating_altitude)";
    throw QuantityError(
        Quantity::alleviation_factor,
        fmt::format("tuned gust: the flight profile alleviation factor F_g is unknown: give F_g "
                    "within {}, or {}",
                    range_text(Quantity::alleviation_factor),
                    aircraft.built_in()
                        ? fmt::format("use an aircraft file with {} ({} has none)", table,
                                      aircraft.description())
                        : fmt::format("add {} to the aircraft file '{}'", table, aircraft.source)));
  }
  out.fg = *cc.fg;
  out.u_ref_eas_ftps = reference_gust_velocity_eas_ftps(cc.altitude_ft, cc.speed);
  const double eas_to_tas = 1.0 / std::sqrt(cc.density_ratio);
  const double V = cc.point.true_airspeed_ftps;
  auto u_ds_tas = [&](double h) {
    return out.u_ref_eas_ftps * out.fg * std::pow(h / 350.0, 1.0 / 6.0) * eas_to_tas;
  };
  if (h_min < 30 || h_max > 350) {
    out.notes.push_back(
        fmt::format("the H range {} .. {} ft leaves CS-25.341(a)(3)'s 30 .. 350 ft", h_min, h_max));
  }
  const FlightPoint& p = cc.point;
  out.pratt_walker.mu = model_coefficients(p, ModelSpec::make(ModelKind::gust_point)).mu;
  out.pratt_walker.k_g = pratt_walker_factor(out.pratt_walker.mu);
  out.pratt_walker.h_ft = 12.5 * p.mean_aerodynamic_chord_ft;
  out.pratt_walker.u_ds_tas_ftps = u_ds_tas(out.pratt_walker.h_ft);
  out.pratt_walker.dn_g = pratt_walker_dn(p, out.pratt_walker.u_ds_tas_ftps);
  const std::vector<double> stations = resolve_stations(aircraft, request.stations);
  for (const ModelSpec& spec : request.models) {
    refuse_gravity(spec, "tuned gust");
    const StationTransferFunction tf = model_transfer_function(cc.point, spec);
    for (double d : stations) {
      const PartialFractions pf = partial_fractions(tf.at(d));
      TunedGustSearch s = search_critical_gradient(pf, V, h_min, h_max, u_ds_tas);
      s.curve.spec = spec;
      s.curve.station_ft = d;
      out.rows.push_back({spec, d, aircraft.station_name(d), s.critical_h_ft,
                          u_ds_tas(s.critical_h_ft), s.response,
                          pratt_walker_dn(cc.point, u_ds_tas(s.critical_h_ft))});
      out.curves.push_back(std::move(s.curve));
    }
  }
  return out;
}

}  // namespace gustload
