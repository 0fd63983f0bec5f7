// Cabin load envelope: the extremes and rms of the load along the whole cabin, exactly.
//
// A model's load at station d [ft, positive forward] is affine in d (Eq. 16 of the paper):
// clang-format off
//   dn(t_k, d) = a_k + b_k d,        a_k = y_cg[k] [g],  b_k = y_per_ft[k] [g/ft]
// so over the record k = 0 .. N-1
//   dn_max(d) = max_k (a_k + b_k d)   upper envelope of N lines: convex, piecewise linear in d
//   dn_min(d) = min_k (a_k + b_k d)   lower envelope: concave, piecewise linear in d
//   rms(d)^2  = (1/N) sum_k (a_k + b_k d)^2 = c0 + c1 d + c2 d^2,
//               c0 = mean(a^2), c1 = 2 mean(a b), c2 = mean(b^2)      [g^2, g^2/ft, g^2/ft^2]
// clang-format on
// The lines of the upper envelope are those of the upper convex hull of the points (b_k, a_k),
// taken in increasing slope b; consecutive hull lines i, j meet at d = (a_i - a_j) / (b_j - b_i).
// Sorting the slopes and one monotone-chain pass give the envelope in O(N log N) per model,
// whatever the number of stations asked for (not one simulation per station).
//
// The result lists, per model, the grid stations D1, D1 + s, ..., D2 and every breakpoint of the
// max and min envelopes inside [D1, D2], sorted by station. Between two consecutive listed
// stations one line (one sample k) attains dn_max and one attains dn_min, so both are exactly
// linear there: linear interpolation between listed stations is the envelope (to the rounding
// of one multiply-add; tests/analysis/cabin_envelope_test.cpp checks it against a brute-force
// maximum over all samples at many stations). rms at a listed station is the quadratic's value; the
// quadratic's sums are compensated (Neumaier), so it matches a direct rms to a few ulps.
//
// Ties: among lines with the same slope the larger intercept wins, and among identical lines the
// earliest sample; t_max_s (t_min_s) is the time of the line that attains the extreme on the
// segment to the right of the station (to the left at D2).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "gustload/engine/study.hpp"
#include "gustload/model/coefficients.hpp"

namespace gustload {

/// The stations asked for: D1, D2, the steps k s counted from the c.g. (k integer) between them,
/// the c.g. and every named station between them.
struct CabinGrid {
  CabinGrid() = default;
  CabinGrid(double from, double to, double step, std::vector<Station> named_stations = {})
      : from_ft(from), to_ft(to), step_ft(step), named(std::move(named_stations)) {}

  double from_ft = 0;  ///< D1, checked against Quantity::station
  double to_ft = 0;    ///< D2 > D1
  double step_ft = 1;  ///< s, checked against Quantity::station_step
  /// Named stations merged into the grid where they lie in [D1, D2] (aircraft_cabin_grid: the
  /// aircraft's), so that every row at one carries its name.
  std::vector<Station> named;
  /// D1, every k s in (D1, D2), the c.g. (d = 0) and the named stations in [D1, D2], and D2:
  /// sorted, each once (the steps on a 1e-9 ft lattice: 7.11, not 7.109999999999999). InputError
  /// for D2 <= D1 or more than kMaxCabinStations points.
  std::vector<double> stations() const;
  /// The name of the named station at d (the c.g.'s, "cg", at 0 when none is named there), or "".
  std::string name_at(double d_ft) const;
};
inline constexpr std::size_t kMaxCabinStations = 1000000;

/// The cabin of an aircraft: from its most aft to its most forward named station (the c.g. counts,
/// d = 0), unless from_ft / to_ft are given; its named stations merged in (CabinGrid::named).
/// std::nullopt when that span is empty (an aircraft with no station but the c.g. and no bounds
/// given); InputError when the given bounds, the step or the station count are out of range
/// (CabinGrid::stations()).
std::optional<CabinGrid> aircraft_cabin_grid(const Aircraft& aircraft,
                                             std::optional<double> from_ft = std::nullopt,
                                             std::optional<double> to_ft = std::nullopt,
                                             double step_ft = 1);

struct EnvelopeStation {
  double station_ft = 0;
  double dn_max_g = 0;
  double t_max_s = 0;
  std::size_t max_sample = 0;  ///< k of the line attaining dn_max on the segment to the right
  double dn_min_g = 0;
  double t_min_s = 0;
  std::size_t min_sample = 0;
  double rms_g = 0;
  bool breakpoint = false;  ///< a corner of the max or min envelope (not a grid station)
};

struct CabinEnvelope {
  ModelSpec spec;
  std::vector<EnvelopeStation> stations;     ///< grid + breakpoints, sorted by station_ft
  std::array<double, 3> rms_quadratic_g2{};  ///< c0, c1, c2: rms(d)^2 = c0 + c1 d + c2 d^2
  std::size_t samples = 0;

  /// dn_max, dn_min and rms at any d in [D1, D2] from the listed stations (linear interpolation,
  /// exact by the construction above; the quadratic for rms). InputError outside [D1, D2].
  double max_at(double d_ft) const;
  double min_at(double d_ft) const;
  double rms_at(double d_ft) const;
  /// The listed station where dn_max (dn_min) is largest (smallest): the envelope is convex, so
  /// its maximum over [D1, D2] lies at a listed station (an end, for a non-flat envelope).
  const EnvelopeStation& worst_max() const;
  const EnvelopeStation& worst_min() const;
};

/// The envelope of one model's basis responses (y_cg, y_per_ft at t_k). InputError for empty or
/// unequal series, non-finite samples, times out of range (Quantity::time_stamp), loads whose
/// mean square overflows, or a bad grid.
CabinEnvelope cabin_envelope(const ModelSpec& spec, std::span<const double> y_cg_g,
                             std::span<const double> y_per_ft_g, std::span<const double> t_s,
                             const CabinGrid& grid);

/// Every listed station of the envelopes (grids and breakpoints), sorted, once each: the axis on
/// which several models' envelopes are drawn together. Each envelope is linear between its own
/// listed stations, so max_at/min_at at the merged stations keep every corner of every model.
std::vector<double> merged_stations(const std::vector<CabinEnvelope>& envelopes);

/// One envelope per model of a study (each model's basis responses recomputed from its discrete
/// model and the study's wind: one simulation per model).
std::vector<CabinEnvelope> cabin_envelopes(const StudyResult& study, const CabinGrid& grid);

}  // namespace gustload
