// Level crossings and peak counts of a load series dn_k [g] (k = 0 .. N-1, t_k = t0 + k h): the
// cumulative exceedance counts of the VGH programmes (docs/spectra.md), per level y >= 0.
//
//   up-crossing of +y   (y >= 0): a pair of consecutive samples with dn_k < y <= dn_{k+1}
//   down-crossing of -y (y >= 0): a pair with dn_k > -y >= dn_{k+1}
//
// Peaks between reference crossings (options.peaks), with a dead band b >= 0 (hysteresis):
//   the reference is dn = 0, the 1-g flight (dn is the increment from 1 g), not the record's
//   mean: it is what the VGH counting rules count about, it needs no second pass over a record
//   (so counting streams), and it keeps the counts of every record on one reference (so they
//   merge). An excursion is positive from the first sample with dn > b until the first later
//   sample with dn < -b, which begins a negative excursion (and conversely); the samples before
//   the first |dn| > b belong to none. Its peak is its largest dn (positive) or smallest
//   (negative); the excursion open at the record's end ends there, with the extreme reached.
//   Counted: positive_peaks[i] = positive excursions with peak >= y_i, negative_peaks[i] =
//   negative excursions with peak <= -y_i. A wiggle that stays inside [-b, b] ends no excursion:
//   noise of amplitude below b adds no peaks. With b = 0 an excursion ends at each change of sign
//   (a sample exactly 0 continues the excursion it is in).
//
// Durations: a record of N samples spans (N - 1) h, the N - 1 pairs where a crossing can lie; a
// rate per flight hour is count * 3600 s / duration, per nautical mile count / (duration V).
// Merge: counts, records, samples and intervals are integers and add; the extremes combine; the
// sum of squares (for the rms) adds to rounding. A crossing between the last sample of one record
// and the first of the next is never counted (the records are separate flights or realizations,
// not one signal), so merging the counts of records is exactly one pass over the records, each
// counted on its own, in any grouping and order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gustload/numerics/compensated_sum.hpp"

namespace gustload {

struct LevelCrossingOptions {
  bool peaks = false;      ///< also count peaks between reference crossings
  double dead_band_g = 0;  ///< b of the peak count's hysteresis, g (Quantity::load_level)
};

/// Counts of one or more records (merge): arrays per level, levels ascending.
struct LevelCrossings {
  std::vector<double> levels_g;  ///< y >= 0, strictly ascending
  double dt_s = 0;               ///< h of every record counted
  LevelCrossingOptions options;
  std::vector<std::uint64_t> up;              ///< up-crossings of +y
  std::vector<std::uint64_t> down;            ///< down-crossings of -y
  std::vector<std::uint64_t> positive_peaks;  ///< empty unless options.peaks
  std::vector<std::uint64_t> negative_peaks;  ///< empty unless options.peaks
  std::uint64_t records = 0;
  std::uint64_t samples = 0;
  std::uint64_t intervals = 0;  ///< sum over the records of N - 1
  double max_g = 0;             ///< largest dn seen (0 before any record)
  double min_g = 0;             ///< smallest dn seen
  CompensatedSum sum_squares_g2;

  double duration_s() const { return static_cast<double>(intervals) * dt_s; }
  double peak_abs_g() const { return max_g > -min_g ? max_g : -min_g; }
  double rms_g() const;  ///< sqrt(sum dn^2 / samples) about zero; 0 before any record
  /// count * 3600 / duration per level, 1/h (InputError for a zero duration).
  std::vector<double> per_hour(const std::vector<std::uint64_t>& counts) const;
  /// count / (duration V) per level, 1/nmi, V the true airspeed [ft/s].
  std::vector<double> per_nmi(const std::vector<std::uint64_t>& counts,
                              double true_airspeed_ftps) const;

  /// Adds one record's counts (a record on its own: no crossing joins it to another).
  /// InputError for fewer than 2 samples or a non-finite one (naming its index).
  void add_record(std::span<const double> dn_g);
  /// Adds another's counts. Same h and options; the levels equal, or one list a prefix of the
  /// other whose further levels lie above every |dn| the shorter one counted (its counts there
  /// are exactly 0: what a level grid up to each record's own peak gives, level_grid). InputError
  /// otherwise.
  void merge(const LevelCrossings& other);
};

/// No record yet. InputError for no level, a level not in [0, 100] g (Quantity::load_level) or
/// not strictly ascending, h out of range, or a dead band out of range.
LevelCrossings empty_level_crossings(std::vector<double> levels_g, double dt_s,
                                     LevelCrossingOptions options = {});

/// One record counted (empty_level_crossings + add_record).
LevelCrossings count_level_crossings(std::span<const double> dn_g, double dt_s,
                                     std::vector<double> levels_g,
                                     LevelCrossingOptions options = {});

/// The levels k S, k = 0, 1, ... up to the largest not above peak_abs_g (at least level 0), each
/// computed as k * S so that grids of different peaks are prefixes of one another. InputError
/// for S out of range (Quantity::load_level, > 0) or more than 100,000 levels.
std::vector<double> level_grid(double step_g, double peak_abs_g);

}  // namespace gustload
