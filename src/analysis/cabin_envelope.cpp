// Cabin load envelope (include/gustload/analysis/cabin_envelope.hpp).
#include "gustload/analysis/cabin_envelope.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/numerics/compensated_sum.hpp"

namespace gustload {
namespace {

// The lines a_k + b_k d that form the upper envelope over [lo, hi], in increasing slope, with the
// breakpoints between consecutive ones (strictly inside (lo, hi)).
struct Envelope {
  std::vector<std::size_t> lines;  // sample indices k
  std::vector<double> breaks;      // breaks[i]: where lines[i] hands over to lines[i + 1]
};

Envelope upper_envelope(std::span<const double> a, std::span<const double> b, double lo,
                        double hi) {
  const std::size_t n = a.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  // Increasing slope; equal slopes: the larger intercept first, then the earlier sample.
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    if (b[i] != b[j]) return b[i] < b[j];
    if (a[i] != a[j]) return a[i] > a[j];
    return i < j;
  });
  // The hull: a stack of lines; line m is dropped when the lines below and above it meet at or
  // before where it would take over (it is then nowhere strictly above both).
  std::vector<std::size_t> hull;
  hull.reserve(64);
  auto meet = [&](std::size_t i, std::size_t j) { return (a[i] - a[j]) / (b[j] - b[i]); };
  for (std::size_t idx = 0; idx < n; ++idx) {
    const std::size_t k = order[idx];
    if (!hull.empty() && b[hull.back()] == b[k]) continue;  // same slope, lower (or later) line
    while (hull.size() >= 2) {
      const std::size_t l1 = hull[hull.size() - 2], l2 = hull.back();
      // l2 is useless if l1 and k meet no later than l1 and l2 do.
      if ((a[l1] - a[k]) * (b[l2] - b[l1]) <= (a[l1] - a[l2]) * (b[k] - b[l1])) {
        hull.pop_back();
      } else {
        break;
      }
    }
    hull.push_back(k);
  }
  // Clip to [lo, hi]: the hull's segments in increasing d; keep those reaching into (lo, hi).
  Envelope out;
  std::size_t first = 0;
  while (first + 1 < hull.size() && meet(hull[first], hull[first + 1]) <= lo) ++first;
  out.lines.push_back(hull[first]);
  for (std::size_t i = first; i + 1 < hull.size(); ++i) {
    const double x = meet(hull[i], hull[i + 1]);
    if (x >= hi) break;
    out.breaks.push_back(x);
    out.lines.push_back(hull[i + 1]);
  }
  return out;
}

void check_series(std::span<const double> y_cg, std::span<const double> y_per_ft,
                  std::span<const double> t) {
  if (y_cg.empty()) throw InputError("cabin envelope of an empty record");
  if (y_per_ft.size() != y_cg.size() || t.size() != y_cg.size()) {
    throw InputError(fmt::format(
        "cabin envelope: y_cg ({} samples), y_per_ft ({}) and t ({}) must have one length",
        y_cg.size(), y_per_ft.size(), t.size()));
  }
  for (std::size_t k = 0; k < y_cg.size(); ++k) {
    if (!std::isfinite(y_cg[k]) || !std::isfinite(y_per_ft[k])) {
      throw InputError(fmt::format("cabin envelope: sample {} is not finite", k));
    }
  }
  check_samples(Quantity::time_stamp, t, "cabin envelope: t_s ");
}

// Where station d falls in an envelope: the segment to its right (to its left at the end).
std::size_t segment_of(const Envelope& e, double d) {
  return static_cast<std::size_t>(std::upper_bound(e.breaks.begin(), e.breaks.end(), d) -
                                  e.breaks.begin());
}

double interpolate(const std::vector<EnvelopeStation>& s, double d, double EnvelopeStation::*f) {
  const auto it = std::lower_bound(
      s.begin(), s.end(), d, [](const EnvelopeStation& e, double x) { return e.station_ft < x; });
  if (it == s.begin()) return (*it).*f;
  const EnvelopeStation& r = *it;
  const EnvelopeStation& l = *(it - 1);
  const double w = (d - l.station_ft) / (r.station_ft - l.station_ft);
  return l.*f + w * (r.*f - l.*f);
}

}  // namespace

std::optional<CabinGrid> aircraft_cabin_grid(const Aircraft& aircraft,
                                             std::optional<double> from_ft,
                                             std::optional<double> to_ft, double step_ft) {
  double aft = 0, forward = 0;  // the c.g. is a station of every aircraft
  for (const Station& s : aircraft.stations) {
    aft = std::min(aft, s.d_ft);
    forward = std::max(forward, s.d_ft);
  }
  CabinGrid g{from_ft.value_or(aft), to_ft.value_or(forward), step_ft, aircraft.stations};
  if (!from_ft && !to_ft && !(g.to_ft > g.from_ft)) return std::nullopt;
  g.stations();  // the checks, with the library's messages
  return g;
}

std::vector<double> merged_stations(const std::vector<CabinEnvelope>& envelopes) {
  std::vector<double> d;
  for (const CabinEnvelope& e : envelopes) {
    for (const EnvelopeStation& s : e.stations) d.push_back(s.station_ft);
  }
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  return d;
}

std::vector<double> CabinGrid::stations() const {
  check_quantity(Quantity::station, from_ft, "cabin envelope, first station: ");
  check_quantity(Quantity::station, to_ft, "cabin envelope, last station: ");
  check_quantity(Quantity::station_step, step_ft, "cabin envelope: ");
  if (!(to_ft > from_ft)) {
    throw InputError(
        fmt::format("cabin envelope: the last station {} ft must lie forward of the first, {} ft",
                    to_ft, from_ft));
  }
  // The steps k s, counted from the c.g., strictly inside (D1, D2) (within 1e-9 s of an end it
  // is that end).
  const double k_first = std::ceil(from_ft / step_ft - 1e-9);
  const double k_last = std::floor(to_ft / step_ft + 1e-9);
  const double count = std::max(0.0, k_last - k_first + 1) + 3 + static_cast<double>(named.size());
  if (!(count <= static_cast<double>(kMaxCabinStations))) {
    throw InputError(
        fmt::format("cabin envelope: {} ft to {} ft every {} ft is {:.3g} stations, more than {}",
                    from_ft, to_ft, step_ft, count, kMaxCabinStations));
  }
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  out.push_back(from_ft);
  out.push_back(to_ft);
  const double tolerance = 1e-9 * step_ft;
  for (double k = k_first; k <= k_last; ++k) {
    // On a 1e-9 ft lattice, so 3 x 2.37 is 7.11, not 7.109999999999999.
    const double d = std::round(k * step_ft * 1e9) / 1e9;
    if (d > from_ft + tolerance && d < to_ft - tolerance) out.push_back(d);
  }
  if (from_ft < 0 && to_ft > 0) out.push_back(0.0);
  for (const Station& s : named) {
    if (s.d_ft >= from_ft && s.d_ft <= to_ft) out.push_back(s.d_ft);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::string CabinGrid::name_at(double d_ft) const {
  for (const Station& s : named) {
    if (s.d_ft == d_ft) return s.name;
  }
  return d_ft == 0 ? "cg" : "";
}

CabinEnvelope cabin_envelope(const ModelSpec& spec, std::span<const double> y_cg,
                             std::span<const double> y_per_ft, std::span<const double> t,
                             const CabinGrid& grid) {
  const std::vector<double> grid_stations = grid.stations();
  check_series(y_cg, y_per_ft, t);
  const double lo = grid.from_ft, hi = grid.to_ft;
  const Envelope upper = upper_envelope(y_cg, y_per_ft, lo, hi);
  std::vector<double> neg_cg(y_cg.size()), neg_per_ft(y_cg.size());
  for (std::size_t k = 0; k < y_cg.size(); ++k) neg_cg[k] = -y_cg[k], neg_per_ft[k] = -y_per_ft[k];
  const Envelope lower = upper_envelope(neg_cg, neg_per_ft, lo, hi);

  CabinEnvelope out;
  out.spec = spec;
  out.samples = y_cg.size();
  CompensatedSum s_aa, s_ab, s_bb;
  for (std::size_t k = 0; k < y_cg.size(); ++k) {
    s_aa.add(y_cg[k] * y_cg[k]);
    s_ab.add(y_cg[k] * y_per_ft[k]);
    s_bb.add(y_per_ft[k] * y_per_ft[k]);
  }
  const double n = static_cast<double>(y_cg.size());
  out.rms_quadratic_g2 = {s_aa.value() / n, 2 * s_ab.value() / n, s_bb.value() / n};
  for (const double c : out.rms_quadratic_g2) {
    if (!std::isfinite(c)) {
      throw InputError(
          "cabin envelope: the loads are too large for their mean square (it overflows)");
    }
  }

  // Grid stations and breakpoints, sorted; a breakpoint within 1e-9 ft of a grid station is that
  // station.
  struct Listed {
    double d;
    bool breakpoint;
  };
  std::vector<Listed> listed;
  listed.reserve(grid_stations.size() + upper.breaks.size() + lower.breaks.size());
  for (double d : grid_stations) listed.push_back({d, false});
  for (double d : upper.breaks) listed.push_back({d, true});
  for (double d : lower.breaks) listed.push_back({d, true});
  std::sort(listed.begin(), listed.end(), [](const Listed& x, const Listed& y) {
    return x.d < y.d || (x.d == y.d && !x.breakpoint && y.breakpoint);
  });
  std::vector<Listed> merged;
  merged.reserve(listed.size());
  for (const Listed& l : listed) {
    if (!merged.empty() && std::abs(l.d - merged.back().d) <= 1e-9) continue;
    merged.push_back(l);
  }
  const auto& c = out.rms_quadratic_g2;
  out.stations.reserve(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    const double d = merged[i].d;
    // The segment to the right of d (breakpoints lie strictly inside (D1, D2), so at D2 this is
    // the last segment, the one to its left).
    const std::size_t su = segment_of(upper, d), sl = segment_of(lower, d);
    const std::size_t kmax = upper.lines[su], kmin = lower.lines[sl];
    EnvelopeStation e;
    e.station_ft = d;
    e.breakpoint = merged[i].breakpoint;
    e.max_sample = kmax;
    e.dn_max_g = y_cg[kmax] + d * y_per_ft[kmax];
    e.t_max_s = t[kmax];
    e.min_sample = kmin;
    e.dn_min_g = y_cg[kmin] + d * y_per_ft[kmin];
    e.t_min_s = t[kmin];
    e.rms_g = std::sqrt(std::max(0.0, c[0] + d * (c[1] + d * c[2])));
    out.stations.push_back(e);
  }
  return out;
}

double CabinEnvelope::max_at(double d) const {
  if (stations.empty() || !(d >= stations.front().station_ft && d <= stations.back().station_ft)) {
    throw InputError(
        fmt::format("cabin envelope: station {} ft is outside the envelope's span", d));
  }
  return interpolate(stations, d, &EnvelopeStation::dn_max_g);
}

double CabinEnvelope::min_at(double d) const {
  if (stations.empty() || !(d >= stations.front().station_ft && d <= stations.back().station_ft)) {
    throw InputError(
        fmt::format("cabin envelope: station {} ft is outside the envelope's span", d));
  }
  return interpolate(stations, d, &EnvelopeStation::dn_min_g);
}

double CabinEnvelope::rms_at(double d) const {
  const auto& c = rms_quadratic_g2;
  return std::sqrt(std::max(0.0, c[0] + d * (c[1] + d * c[2])));
}

const EnvelopeStation& CabinEnvelope::worst_max() const {
  GUSTLOAD_ASSERT(!stations.empty(), "an envelope lists at least its two ends");
  return *std::max_element(stations.begin(), stations.end(),
                           [](const auto& x, const auto& y) { return x.dn_max_g < y.dn_max_g; });
}

const EnvelopeStation& CabinEnvelope::worst_min() const {
  GUSTLOAD_ASSERT(!stations.empty(), "an envelope lists at least its two ends");
  return *std::min_element(stations.begin(), stations.end(),
                           [](const auto& x, const auto& y) { return x.dn_min_g < y.dn_min_g; });
}

std::vector<CabinEnvelope> cabin_envelopes(const StudyResult& study, const CabinGrid& grid) {
  std::vector<CabinEnvelope> out;
  for (const DiscreteModel& m : study.discrete) {
    const BasisResponse basis = simulate_basis(m, study.wg_ftps);
    out.push_back(cabin_envelope(m.spec, basis.cg_g, basis.per_ft_g, study.t_s, grid));
  }
  return out;
}

}  // namespace gustload
