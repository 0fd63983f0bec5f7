// Statistics of a load series dn_k [g] (k = 0 .. N-1, t_k = t0 + k h): what loads studies keep.
//
//   max = max_k dn_k, min = min_k dn_k (first sample on ties), peak |dn| = max(max, -min),
//   rms = sqrt((1/N) sum_k dn_k^2)                        (about zero: dn is an increment from 1 g)
//
// The sums are compensated (Neumaier), so rms is exact to a few ulps for any N; where the squares
// would overflow (|dn| > ~1e154) they are summed scaled by the peak, so rms is finite for every
// finite series (rms <= peak |dn|). The batch engine (batch.hpp) returns the same statistics
// without materializing the series.
#pragma once

#include <cstddef>
#include <span>

namespace gustload {

/// Per record, model and station: extremes and rms of dn [g] over the record's samples.
struct LoadStatistics {
  double max_g = 0;            ///< most positive dn
  double min_g = 0;            ///< most negative dn
  std::size_t max_sample = 0;  ///< sample index k of max_g (t = t0 + k h); first one on ties
  std::size_t min_sample = 0;  ///< sample index k of min_g
  double rms_g = 0;            ///< sqrt(mean(dn^2)) about zero (dn is an increment from 1 g)
  std::size_t samples = 0;
  double peak_abs_g() const { return max_g > -min_g ? max_g : -min_g; }
};

/// The statistics of one series. InputError for an empty series or a non-finite sample.
LoadStatistics load_statistics(std::span<const double> dn_g);

/// The p-th percentile (0 <= p <= 100) of values: the linear interpolation between the order
/// statistics x_(0) <= ... <= x_(n-1) of Hyndman & Fan (1996) type 7, numpy.percentile's default
/// ('linear'), computed as NumPy computes it (so equal to it to the last bit):
///   v = (n - 1) (p / 100), i = floor(v), g = v - i, a = x_(i), b = x_(min(i + 1, n - 1)),
///   q = a + (b - a) g for g < 0.5, b - (b - a)(1 - g) otherwise.
/// p = 0 gives the least value, p = 100 the greatest. InputError for no values, a non-finite one
/// or a p outside Quantity::percentile.
double percentile(std::span<const double> values, double p);
/// The same of values already sorted ascending (no check of the order).
double sorted_percentile(std::span<const double> sorted, double p);

}  // namespace gustload
