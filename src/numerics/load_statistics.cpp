// Statistics of a load series (include/gustload/numerics/load_statistics.hpp).
#include "gustload/numerics/load_statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/numerics/compensated_sum.hpp"

namespace gustload {

double sorted_percentile(std::span<const double> x, double p) {
  if (x.empty()) throw InputError("percentile of no values");
  check_quantity(Quantity::percentile, p);
  const double v = static_cast<double>(x.size() - 1) * (p / 100);
  const double lo = std::floor(v);
  const auto i = static_cast<std::size_t>(lo);
  const double g = v - lo;
  const double a = x[i], b = x[std::min(i + 1, x.size() - 1)];
  const double d = b - a;
  return g >= 0.5 ? b - d * (1 - g) : a + d * g;
}

double percentile(std::span<const double> values, double p) {
  std::vector<double> x(values.begin(), values.end());
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!std::isfinite(x[k])) {
      throw InputError(fmt::format("percentile: value {} is not finite ({})", k, x[k]));
    }
  }
  std::sort(x.begin(), x.end());
  return sorted_percentile(x, p);
}

LoadStatistics load_statistics(std::span<const double> dn) {
  if (dn.empty()) throw InputError("load statistics of an empty series");
  LoadStatistics s;
  s.samples = dn.size();
  s.max_g = s.min_g = dn[0];
  CompensatedSum sum;
  for (std::size_t k = 0; k < dn.size(); ++k) {
    const double v = dn[k];
    if (!std::isfinite(v)) {
      throw InputError(fmt::format("load statistics: sample {} is not finite ({})", k, v));
    }
    if (v > s.max_g) s.max_g = v, s.max_sample = k;
    if (v < s.min_g) s.min_g = v, s.min_sample = k;
    sum.add(v * v);
  }
  s.rms_g = std::sqrt(sum.value() / static_cast<double>(dn.size()));
  if (!std::isfinite(s.rms_g)) {
    // The squares overflowed (|dn| above ~1e154): the same sum of (dn / peak)^2, scaled back.
    const double peak = s.peak_abs_g();
    CompensatedSum scaled;
    for (const double v : dn) scaled.add((v / peak) * (v / peak));
    s.rms_g = peak * std::sqrt(scaled.value() / static_cast<double>(dn.size()));
  }
  return s;
}

}  // namespace gustload
