// Level crossings and peak counts (level_crossings.hpp) against brute-force counts written from
// the definitions, on random series that hit the levels exactly; merge against one pass.
#include "gustload/numerics/level_crossings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gustload/base/errors.hpp"

namespace gustload {
namespace {

// Random dn on a 0.05 g grid half of the time (so samples equal levels exactly) and uniform
// otherwise.
std::vector<double> random_series(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::uniform_int_distribution<int> grid(-8, 8), coin(0, 1);
  std::vector<double> out(n);
  for (double& x : out) x = coin(rng) ? grid(rng) * 0.05 : u(rng);
  return out;
}

const std::vector<double> kLevels = {0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.35};

// The definitions, pair by pair and level by level.
std::uint64_t brute_up(const std::vector<double>& x, double y) {
  std::uint64_t n = 0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) n += x[k] < y && y <= x[k + 1];
  return n;
}
std::uint64_t brute_down(const std::vector<double>& x, double y) {
  std::uint64_t n = 0;
  for (std::size_t k = 0; k + 1 < x.size(); ++k) n += x[k] > -y && -y >= x[k + 1];
  return n;
}

// Peaks by the definition, written independently: split into excursions by hysteresis, then
// take each excursion's extreme.
struct Peaks {
  std::vector<double> positive, negative;
};
Peaks brute_peaks(const std::vector<double>& x, double b) {
  Peaks p;
  std::vector<std::pair<int, std::vector<double>>> excursions;
  for (double v : x) {
    const int sign = v > b ? 1 : v < -b ? -1 : 0;
    if (sign != 0 && (excursions.empty() || excursions.back().first != sign)) {
      excursions.push_back({sign, {}});
    }
    if (!excursions.empty()) excursions.back().second.push_back(v);
  }
  for (const auto& [sign, values] : excursions) {
    if (sign > 0) p.positive.push_back(*std::max_element(values.begin(), values.end()));
    if (sign < 0) p.negative.push_back(*std::min_element(values.begin(), values.end()));
  }
  return p;
}

TEST(LevelCrossings, UpAndDownCrossingsEqualABruteForceCountExactly) {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const std::vector<double> x = random_series(2000, seed);
    const LevelCrossings c = count_level_crossings(x, 0.02, kLevels);
    for (std::size_t i = 0; i < kLevels.size(); ++i) {
      EXPECT_EQ(c.up[i], brute_up(x, kLevels[i])) << "seed " << seed << " level " << kLevels[i];
      EXPECT_EQ(c.down[i], brute_down(x, kLevels[i])) << "seed " << seed;
    }
    EXPECT_EQ(c.records, 1u);
    EXPECT_EQ(c.samples, 2000u);
    EXPECT_EQ(c.intervals, 1999u);
    EXPECT_DOUBLE_EQ(c.duration_s(), 1999 * 0.02);
    EXPECT_EQ(c.max_g, *std::max_element(x.begin(), x.end()));
    EXPECT_EQ(c.min_g, *std::min_element(x.begin(), x.end()));
  }
}

TEST(LevelCrossings, ASampleOnTheLevelCountsOnceAsTheDefinitionSays) {
  // 0 -> 0.1 (up at 0.05 and 0.1), 0.1 -> 0.1 (none), 0.1 -> 0 (none up), 0 -> -0.1 (down at
  // -0.05 and -0.1; not at 0: 0 > -0 is false), -0.1 -> 0.1 (up at 0, 0.05, 0.1).
  const std::vector<double> x = {0.0, 0.1, 0.1, 0.0, -0.1, 0.1};
  const LevelCrossings c = count_level_crossings(x, 0.02, {0.0, 0.05, 0.1, 0.15});
  EXPECT_EQ(c.up, (std::vector<std::uint64_t>{1, 2, 2, 0}));
  EXPECT_EQ(c.down, (std::vector<std::uint64_t>{1, 1, 1, 0}));
}

TEST(LevelCrossings, PeaksBetweenReferenceCrossingsEqualABruteForceCount) {
  for (double band : {0.0, 0.05, 0.12}) {
    for (std::uint32_t seed = 1; seed <= 10; ++seed) {
      const std::vector<double> x = random_series(1500, seed);
      const LevelCrossings c = count_level_crossings(x, 0.02, kLevels, {true, band});
      const Peaks p = brute_peaks(x, band);
      for (std::size_t i = 0; i < kLevels.size(); ++i) {
        const double y = kLevels[i];
        EXPECT_EQ(c.positive_peaks[i], std::count_if(p.positive.begin(), p.positive.end(),
                                                     [&](double v) { return v >= y; }))
            << "band " << band << " seed " << seed << " level " << y;
        EXPECT_EQ(c.negative_peaks[i], std::count_if(p.negative.begin(), p.negative.end(),
                                                     [&](double v) { return v <= -y; }))
            << "band " << band << " seed " << seed << " level " << y;
      }
    }
  }
}

TEST(LevelCrossings, TheDeadBandIgnoresNoiseInsideIt) {
  // A 0.3 g excursion up, noise of +-0.04 g about 0, then a -0.2 g excursion: with b = 0.05
  // one positive and one negative peak; with b = 0 the noise adds excursions of its own.
  const std::vector<double> x = {0.0, 0.3, 0.1, 0.04, -0.04, 0.04, -0.04, -0.2, 0.0};
  const LevelCrossings banded = count_level_crossings(x, 0.02, {0.0, 0.1}, {true, 0.05});
  EXPECT_EQ(banded.positive_peaks, (std::vector<std::uint64_t>{1, 1}));
  EXPECT_EQ(banded.negative_peaks, (std::vector<std::uint64_t>{1, 1}));
  const LevelCrossings bare = count_level_crossings(x, 0.02, {0.0, 0.1}, {true, 0.0});
  EXPECT_EQ(bare.positive_peaks, (std::vector<std::uint64_t>{2, 1}));  // 0.3, 0.04
  EXPECT_EQ(bare.negative_peaks, (std::vector<std::uint64_t>{2, 1}));  // -0.04, -0.2
}

TEST(LevelCrossings, MergedRecordsEqualOnePassOverTheRecordsInAnyGrouping) {
  std::vector<std::vector<double>> records;
  for (std::uint32_t seed = 1; seed <= 9; ++seed)
    records.push_back(random_series(300 + seed * 7, seed));
  const LevelCrossingOptions options{true, 0.05};
  LevelCrossings one_pass = empty_level_crossings(kLevels, 0.02, options);
  for (const auto& r : records) one_pass.add_record(r);
  // Groups of 1, 3 and 5 records, merged in reverse order.
  LevelCrossings merged = empty_level_crossings(kLevels, 0.02, options);
  for (std::size_t begin : {6u, 1u, 0u}) {
    const std::size_t end = begin == 6 ? 9 : begin == 1 ? 6 : 1;
    LevelCrossings group = empty_level_crossings(kLevels, 0.02, options);
    for (std::size_t r = begin; r < end; ++r) group.add_record(records[r]);
    merged.merge(group);
  }
  EXPECT_EQ(merged.up, one_pass.up);
  EXPECT_EQ(merged.down, one_pass.down);
  EXPECT_EQ(merged.positive_peaks, one_pass.positive_peaks);
  EXPECT_EQ(merged.negative_peaks, one_pass.negative_peaks);
  EXPECT_EQ(merged.records, 9u);
  EXPECT_EQ(merged.intervals, one_pass.intervals);
  EXPECT_EQ(merged.duration_s(), one_pass.duration_s());
  EXPECT_EQ(merged.max_g, one_pass.max_g);
  EXPECT_EQ(merged.min_g, one_pass.min_g);
  EXPECT_NEAR(merged.rms_g(), one_pass.rms_g(), 1e-15);
  // And each record on its own: the pair joining two records is not a crossing.
  std::uint64_t up0 = 0;
  for (const auto& r : records) up0 += brute_up(r, 0.0);
  EXPECT_EQ(one_pass.up[0], up0);
}

TEST(LevelCrossings, GridsUpToEachRecordsPeakMergeAsPrefixes) {
  const std::vector<double> small = {0.0, 0.12, -0.07, 0.0};
  const std::vector<double> large = {0.0, 0.31, -0.26, 0.05};
  LevelCrossings a = count_level_crossings(small, 0.02, level_grid(0.05, 0.12));
  const LevelCrossings b = count_level_crossings(large, 0.02, level_grid(0.05, 0.31));
  ASSERT_EQ(a.levels_g.size(), 3u);  // 0, 0.05, 0.1
  ASSERT_EQ(b.levels_g.size(), 7u);  // 0 .. 0.3
  a.merge(b);
  const LevelCrossings both_small = count_level_crossings(small, 0.02, b.levels_g);
  LevelCrossings expected = both_small;
  expected.merge(b);
  EXPECT_EQ(a.levels_g, b.levels_g);
  EXPECT_EQ(a.up, expected.up);
  EXPECT_EQ(a.down, expected.down);
  // A list that stops below its own peak cannot be padded with zeros.
  LevelCrossings cut = count_level_crossings(large, 0.02, {0.0, 0.05});
  EXPECT_THROW(cut.merge(b), InputError);
  LevelCrossings other_h = count_level_crossings(small, 0.01, {0.0, 0.05});
  EXPECT_THROW(other_h.merge(a), InputError);
}

TEST(LevelCrossings, RatesPerHourAndPerNauticalMileComeFromTheDuration) {
  std::vector<double> x(3601, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(0.05 * static_cast<double>(k));
  const LevelCrossings c = count_level_crossings(x, 1.0, {0.5});  // 3600 s = 1 h
  EXPECT_EQ(c.per_hour(c.up)[0], static_cast<double>(c.up[0]));
  // 1 h at 607.6115 ft/s (360 kt) = 360 nmi.
  EXPECT_NEAR(c.per_nmi(c.up, 360 * 1852.0 / 3600 / 0.3048)[0], c.up[0] / 360.0, 1e-12);
}

TEST(LevelCrossings, BadInputIsRefusedByName) {
  const std::vector<double> x = {0.0, 0.1, 0.2};
  EXPECT_THROW(count_level_crossings(x, 0.02, {}), InputError);
  EXPECT_THROW(count_level_crossings(x, 0.02, {0.1, 0.1}), InputError);
  EXPECT_THROW(count_level_crossings(x, 0.02, {-0.1}), InputError);
  EXPECT_THROW(count_level_crossings(x, 0.02, {0.1}, {true, -1.0}), InputError);
  EXPECT_THROW(count_level_crossings(std::vector<double>{0.1}, 0.02, {0.1}), InputError);
  const std::vector<double> bad = {0.0, NAN, 0.1};
  try {
    (void)count_level_crossings(bad, 0.02, {0.1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(level_grid(0.0, 1.0), InputError);
  EXPECT_EQ(level_grid(0.1, 0.0), std::vector<double>{0.0});
}

}  // namespace
}  // namespace gustload
