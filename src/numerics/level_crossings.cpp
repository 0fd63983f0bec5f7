// Level crossings and peak counts (include/gustload/numerics/level_crossings.hpp).
#include "gustload/numerics/level_crossings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"

namespace gustload {
namespace {

constexpr std::size_t kMaxLevels = 100000;
constexpr double kFeetPerNauticalMile = 1852.0 / 0.3048;

// Index of the first level above x: levels [upper(a), upper(b)) are those with a < y <= b.
std::size_t upper(const std::vector<double>& levels, double x) {
  return static_cast<std::size_t>(std::upper_bound(levels.begin(), levels.end(), x) -
                                  levels.begin());
}

// Difference array -> cumulative counts added to out (diff has levels + 1 entries).
void add_prefix_sums(const std::vector<std::int64_t>& diff, std::vector<std::uint64_t>& out) {
  std::int64_t running = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    running += diff[i];
    out[i] += static_cast<std::uint64_t>(running);
  }
}

}  // namespace

double LevelCrossings::rms_g() const {
  return samples == 0 ? 0.0 : std::sqrt(sum_squares_g2.value() / static_cast<double>(samples));
}

std::vector<double> LevelCrossings::per_hour(const std::vector<std::uint64_t>& counts) const {
  if (intervals == 0) throw InputError("level crossings: no duration counted: no rate per hour");
  std::vector<double> out;
  out.reserve(counts.size());
  for (std::uint64_t c : counts) out.push_back(static_cast<double>(c) * 3600.0 / duration_s());
  return out;
}

std::vector<double> LevelCrossings::per_nmi(const std::vector<std::uint64_t>& counts,
                                            double true_airspeed_ftps) const {
  if (intervals == 0) throw InputError("level crossings: no duration counted: no rate per nmi");
  check_quantity(Quantity::true_airspeed, true_airspeed_ftps, "level crossings: ");
  const double nmi = duration_s() * true_airspeed_ftps / kFeetPerNauticalMile;
  std::vector<double> out;
  out.reserve(counts.size());
  for (std::uint64_t c : counts) out.push_back(static_cast<double>(c) / nmi);
  return out;
}

void LevelCrossings::add_record(std::span<const double> dn) {
  if (dn.size() < 2) {
    throw InputError(fmt::format(
        "level crossings: a record of {} sample(s): a crossing needs at least 2", dn.size()));
  }
  for (std::size_t k = 0; k < dn.size(); ++k) {
    if (!std::isfinite(dn[k])) {
      throw InputError(fmt::format("level crossings: sample {}: dn = {} is not finite", k, dn[k]));
    }
  }
  const std::size_t L = levels_g.size();
  std::vector<std::int64_t> up_diff(L + 1, 0), down_diff(L + 1, 0);
  const double lowest = levels_g.front();
  double hi = dn[0], lo = dn[0];
  CompensatedSum squares = sum_squares_g2;
  squares.add(dn[0] * dn[0]);
  for (std::size_t k = 1; k < dn.size(); ++k) {
    const double a = dn[k - 1], b = dn[k];
    hi = std::max(hi, b), lo = std::min(lo, b);
    squares.add(b * b);
    if (a < b) {
      if (b >= lowest) {  // a < y <= b
        ++up_diff[upper(levels_g, a)];
        --up_diff[upper(levels_g, b)];
      }
    } else if (a > b && -b >= lowest) {  // a > -y >= b, i.e. -a < y <= -b
      ++down_diff[upper(levels_g, -a)];
      --down_diff[upper(levels_g, -b)];
    }
  }
  add_prefix_sums(up_diff, up);
  add_prefix_sums(down_diff, down);
  if (options.peaks) {
    // Positive peak p counts at every level y <= p: [0, upper(p)); negative q at y <= -q.
    std::vector<std::int64_t> pos_diff(L + 1, 0), neg_diff(L + 1, 0);
    const double band = options.dead_band_g;
    int state = 0;  // +1 in a positive excursion, -1 a negative one, 0 before the first
    double extreme = 0;
    auto close = [&] {
      if (state > 0) ++pos_diff[0], --pos_diff[upper(levels_g, extreme)];
      if (state < 0) ++neg_diff[0], --neg_diff[upper(levels_g, -extreme)];
    };
    for (double x : dn) {
      if (state != 1 && x > band) {
        close();
        state = 1, extreme = x;
      } else if (state != -1 && x < -band) {
        close();
        state = -1, extreme = x;
      } else if (state == 1) {
        extreme = std::max(extreme, x);
      } else if (state == -1) {
        extreme = std::min(extreme, x);
      }
    }
    close();
    add_prefix_sums(pos_diff, positive_peaks);
    add_prefix_sums(neg_diff, negative_peaks);
  }
  if (records == 0) {
    max_g = hi, min_g = lo;
  } else {
    max_g = std::max(max_g, hi), min_g = std::min(min_g, lo);
  }
  sum_squares_g2 = squares;
  ++records;
  samples += dn.size();
  intervals += dn.size() - 1;
}

void LevelCrossings::merge(const LevelCrossings& o) {
  if (o.dt_s != dt_s || o.options.peaks != options.peaks ||
      o.options.dead_band_g != options.dead_band_g) {
    throw InputError(fmt::format(
        "level crossings: cannot merge counts at h = {} s{} with counts at h = {} s{}", dt_s,
        options.peaks ? fmt::format(", peaks with dead band {} g", options.dead_band_g) : "",
        o.dt_s,
        o.options.peaks ? fmt::format(", peaks with dead band {} g", o.options.dead_band_g) : ""));
  }
  const bool mine_longer = levels_g.size() >= o.levels_g.size();
  const LevelCrossings& shorter = mine_longer ? o : *this;
  const std::vector<double>& longer_levels = mine_longer ? levels_g : o.levels_g;
  const std::size_t n = shorter.levels_g.size();
  const bool prefix =
      std::equal(shorter.levels_g.begin(), shorter.levels_g.end(), longer_levels.begin());
  const bool zero_beyond =
      n == longer_levels.size() || shorter.records == 0 || longer_levels[n] > shorter.peak_abs_g();
  if (!prefix || !zero_beyond) {
    throw InputError(fmt::format(
        "level crossings: cannot merge counts at {} levels with counts at {} levels: the levels "
        "differ (or the shorter list stops below its own peak |dn| {} g)",
        levels_g.size(), o.levels_g.size(), shorter.peak_abs_g()));
  }
  if (!mine_longer) {  // extend mine with the zero counts it has at the further levels
    levels_g = o.levels_g;
    const std::size_t L = levels_g.size();
    up.resize(L, 0), down.resize(L, 0);
    if (options.peaks) positive_peaks.resize(L, 0), negative_peaks.resize(L, 0);
  }
  auto add = [](std::vector<std::uint64_t>& into, const std::vector<std::uint64_t>& from) {
    for (std::size_t i = 0; i < from.size(); ++i) into[i] += from[i];
  };
  add(up, o.up), add(down, o.down);
  if (options.peaks) add(positive_peaks, o.positive_peaks), add(negative_peaks, o.negative_peaks);
  if (o.records > 0) {
    max_g = records == 0 ? o.max_g : std::max(max_g, o.max_g);
    min_g = records == 0 ? o.min_g : std::min(min_g, o.min_g);
  }
  sum_squares_g2.add(o.sum_squares_g2.sum);
  sum_squares_g2.add(o.sum_squares_g2.compensation);
  records += o.records, samples += o.samples, intervals += o.intervals;
}

LevelCrossings empty_level_crossings(std::vector<double> levels_g, double dt_s,
                                     LevelCrossingOptions options) {
  if (levels_g.empty()) throw InputError("level crossings: no level given");
  if (levels_g.size() > kMaxLevels) {
    throw InputError(
        fmt::format("level crossings: {} levels: at most {}", levels_g.size(), kMaxLevels));
  }
  for (std::size_t i = 0; i < levels_g.size(); ++i) {
    check_quantity(Quantity::load_level, levels_g[i], fmt::format("level {}: ", i + 1));
    if (i > 0 && !(levels_g[i] > levels_g[i - 1])) {
      throw InputError(fmt::format(
          "level {}: {} g is not above the level before it ({} g): levels must be strictly "
          "ascending",
          i + 1, levels_g[i], levels_g[i - 1]));
    }
  }
  check_quantity(Quantity::time_step, dt_s, "level crossings: ");
  check_quantity(Quantity::load_level, options.dead_band_g, "dead band: ");
  LevelCrossings out;
  const std::size_t L = levels_g.size();
  out.levels_g = std::move(levels_g);
  out.dt_s = dt_s;
  out.options = options;
  out.up.assign(L, 0);
  out.down.assign(L, 0);
  if (options.peaks) out.positive_peaks.assign(L, 0), out.negative_peaks.assign(L, 0);
  return out;
}

LevelCrossings count_level_crossings(std::span<const double> dn_g, double dt_s,
                                     std::vector<double> levels_g, LevelCrossingOptions options) {
  LevelCrossings out = empty_level_crossings(std::move(levels_g), dt_s, options);
  out.add_record(dn_g);
  return out;
}

std::vector<double> level_grid(double step_g, double peak_abs_g) {
  check_quantity(Quantity::load_level, step_g, "level step: ");
  if (step_g == 0) throw InputError("level step: 0 g: it must be positive");
  if (!(peak_abs_g >= 0 && std::isfinite(peak_abs_g))) {
    throw InputError(fmt::format("level grid: peak |dn| = {} g", peak_abs_g));
  }
  const double count = std::floor(peak_abs_g / step_g) + 1;
  if (count > static_cast<double>(kMaxLevels)) {
    throw InputError(
        fmt::format("level step {} g up to {} g: {} levels, at most {}: give a larger step", step_g,
                    peak_abs_g, count, kMaxLevels));
  }
  std::vector<double> out;
  for (std::size_t k = 0;; ++k) {
    const double y = static_cast<double>(k) * step_g;
    if (k > 0 && y > peak_abs_g) break;
    out.push_back(y);
  }
  return out;
}

}  // namespace gustload
