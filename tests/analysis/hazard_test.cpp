// Hazard metrics against direct computation: the trailing rms summed afresh over each window (in
// long double), the extremes by a scan of each window, the offline rows against the same scans.
#include "gustload/analysis/hazard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/wind/turbulence.hpp"
#include "test_support.hpp"

namespace gustload {
namespace {

using testing::direct_rms;

// A record that breaks naive running sums: unit noise, then a burst of 1e4 for a while, then noise
// of 1e-4 (the burst's squares, 1e8, leave the window and the rest is 1e-8: 16 digits below).
std::vector<double> burst_record(std::size_t n_total) {
  NormalGenerator g(42);
  std::vector<double> x(n_total);
  for (std::size_t k = 0; k < n_total; ++k) {
    const double scale = (k % 200000 < 1000) ? 1e4 : (k % 200000 < 100000 ? 1.0 : 1e-4);
    x[k] = scale * g();
  }
  return x;
}

TEST(TrailingWindow, RmsMatchesDirectSumsOverALongRecordWithBursts) {
  const std::vector<double> x = burst_record(2000000);
  const std::size_t n = 250;
  TrailingWindow w(n);
  double naive = 0;  // the plain running sum, to show the record defeats it
  double worst = 0, naive_worst = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    w.push(x[k]);
    naive += x[k] * x[k];
    if (k >= n) naive -= x[k - n] * x[k - n];
    if (k + 1 < n) {
      EXPECT_TRUE(std::isnan(w.rms()));
      continue;
    }
    if (k % 997 != 0 && k % 200000 != 101250) continue;  // checked samples (and one after a burst)
    const double direct = direct_rms(x, k, n);
    const double rel = std::abs(w.rms() - direct) / direct;
    worst = std::max(worst, rel);
    naive_worst =
        std::max(naive_worst, std::abs(std::sqrt(std::max(0.0, naive) / n) - direct) / direct);
  }
  // Compensated, refreshed every window: the error of one window's compensated sum (~1e-16).
  EXPECT_LT(worst, 1e-13);
  // The naive sum is wrong by orders of magnitude after a burst (the test can tell them apart).
  EXPECT_GT(naive_worst, 1e-3);
  RecordProperty("worst_relative_error", std::to_string(worst));
  RecordProperty("naive_worst_relative_error", std::to_string(naive_worst));
}

TEST(TrailingWindow, ExtremesMatchAScanOfEachWindow) {
  NormalGenerator g(5);
  std::vector<double> x(20000);
  for (auto& v : x) v = std::round(4 * g()) / 4;  // many ties
  for (std::size_t n : {1u, 2u, 7u, 100u}) {
    TrailingWindow w(n);
    for (std::size_t k = 0; k < x.size(); ++k) {
      w.push(x[k]);
      double mx = -1e300, mn = 1e300;
      for (std::size_t i = k + 1 > n ? k + 1 - n : 0; i <= k; ++i) {
        mx = std::max(mx, x[i]);
        mn = std::min(mn, x[i]);
      }
      ASSERT_EQ(w.max(), mx) << "n " << n << " k " << k;
      ASSERT_EQ(w.min(), mn) << "n " << n << " k " << k;
      ASSERT_EQ(w.peak_abs(), std::max(mx, -mn));
    }
  }
}

TEST(TrailingWindow, WithoutExtremesTheRmsIsTheSameToTheBit) {
  // The forecasts' windows (analysis/forecast.hpp) keep the rms only: the same sums, so the same
  // rms and mean square (its square before the root) at every sample; the extremes are NaN.
  TrailingWindow full(37), rms_only(37, false);
  double x = 0.3;
  for (int k = 0; k < 500; ++k) {
    x = std::fmod(x * 7.13 + 0.61, 2.0) - 1.0;
    full.push(x);
    rms_only.push(x);
    ASSERT_EQ(std::isnan(full.rms()), std::isnan(rms_only.rms()));
    if (!full.full()) continue;
    ASSERT_EQ(full.rms(), rms_only.rms()) << k;
    ASSERT_EQ(rms_only.rms(), std::sqrt(rms_only.mean_square())) << k;
  }
  EXPECT_TRUE(std::isnan(rms_only.max()));
  EXPECT_TRUE(std::isnan(rms_only.min()));
  EXPECT_FALSE(std::isnan(full.max()));
}

TEST(TrailingWindow, ResetStartsAgain) {
  TrailingWindow w(3);
  for (double v : {5.0, 5.0, 5.0, 5.0}) w.push(v);
  w.reset();
  EXPECT_TRUE(std::isnan(w.max()));
  for (double v : {1.0, 2.0, 2.0}) w.push(v);
  EXPECT_NEAR(w.rms(), std::sqrt(3.0), 1e-15);  // (1 + 4 + 4) / 3
  EXPECT_EQ(w.max(), 2.0);
  EXPECT_EQ(w.min(), 1.0);
}

StudyResult encounter() {
  StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
  q.stations = {"fwd", "cg", "aft"};
  q.wind = WindSpec::parse("vonkarman:sigma=8,L=2500");
  q.dt_s = 0.02;
  q.duration_s = 40;
  q.seed = 9;
  return run_study(boeing_757_200(), q);
}

TEST(Hazard, RowsMatchDirectWindowsOfEachSeries) {
  const StudyResult study = encounter();
  HazardOptions o;
  o.window_s = 5;
  const HazardResult h = hazard(study, o);
  ASSERT_EQ(h.window_samples, 250u);  // round(5 / 0.02)
  EXPECT_DOUBLE_EQ(h.window_s, 5.0);
  ASSERT_EQ(h.rows.size(), study.series.size());
  for (std::size_t r = 0; r < h.rows.size(); ++r) {
    const auto& x = study.series[r].dn_g;
    const HazardRow& row = h.rows[r];
    double best = -1, peak = -1;
    std::size_t kbest = 0, kpeak = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (std::abs(x[k]) > peak) peak = std::abs(x[k]), kpeak = k;
      if (k + 1 < 250) {
        ASSERT_TRUE(std::isnan(row.rolling_rms_g[k]));
        continue;
      }
      const double d = direct_rms(x, k, 250);
      ASSERT_NEAR(row.rolling_rms_g[k], d, 1e-14 * d + 1e-300);
      if (d > best) best = d, kbest = k;
    }
    EXPECT_NEAR(row.rms_max_g, best, 1e-14 * best);
    EXPECT_NEAR(row.t_rms_max_s, study.t_s[kbest], 0.021);  // same window or a rounding-tie one
    EXPECT_EQ(row.peak_abs_g, peak);
    EXPECT_EQ(row.t_peak_s, study.t_s[kpeak]);
    EXPECT_FALSE(row.severity.has_value());  // no thresholds, no classes
    // The window of the maximum: its extremes bound its rms.
    EXPECT_LE(row.window_min_g, -0.0 + row.window_max_g);
    EXPECT_LE(row.rms_max_g, std::max(row.window_max_g, -row.window_min_g));
  }
}

TEST(Hazard, ARecordShorterThanTheWindowHasNoRms) {
  StudyResult study = encounter();
  HazardOptions o;
  o.window_s = 60;  // the record is 40 s
  const HazardResult h = hazard(study, o);
  EXPECT_TRUE(std::isnan(h.rows[0].rms_max_g));
  EXPECT_GT(h.rows[0].peak_abs_g, 0);
}

TEST(Hazard, WindowMustHoldTwoSamples) {
  EXPECT_EQ(hazard_window_samples(5, 0.02), 250u);
  EXPECT_EQ(hazard_window_samples(0.04, 0.02), 2u);
  EXPECT_EQ(hazard_window_samples(0.06, 0.02), 3u);
  EXPECT_THROW(hazard_window_samples(0.02, 0.02), InputError);
  EXPECT_THROW(hazard_window_samples(0, 0.02), InputError);
  EXPECT_THROW(hazard_window_samples(1e5, 0.02), InputError);   // out of the quantity's range
  EXPECT_THROW(hazard_window_samples(3600, 1e-5), InputError);  // 3.6e8 samples
  EXPECT_EQ(hazard_window_samples(3600, 0.02), 180000u);
}

TEST(SeverityThresholds, ParsesAndClassifiesInOrder) {
  const auto t = SeverityThresholds::parse("light=0.05, moderate=0.1,severe=0.2");
  ASSERT_EQ(t.classes.size(), 3u);
  EXPECT_EQ(t.classify(0.01), "none");
  EXPECT_EQ(t.classify(0.05), "light");
  EXPECT_EQ(t.classify(0.15), "moderate");
  EXPECT_EQ(t.classify(3), "severe");
  EXPECT_THROW(SeverityThresholds::parse(""), InputError);
  EXPECT_THROW(SeverityThresholds::parse("light"), InputError);
  EXPECT_THROW(SeverityThresholds::parse("light=x"), InputError);
  EXPECT_THROW(SeverityThresholds::parse("light=0.2,moderate=0.1"), InputError);
  EXPECT_THROW(SeverityThresholds::parse("light=0.1,light=0.2"), InputError);
  EXPECT_THROW(SeverityThresholds::parse("light=-1"), InputError);
  EXPECT_THROW(SeverityThresholds::parse("=0.1"), InputError);
  EXPECT_THROW(SeverityThresholds::parse("none=0.1"), InputError);
}

TEST(Hazard, CabinWorstZoneIsTheBruteForceWorstAndAnEnd) {
  const StudyResult study = encounter();
  HazardOptions o;
  o.window_s = 5;
  const CabinHazard c = cabin_hazard(study, CabinGrid{-60, 70, 10}, o);
  ASSERT_EQ(c.worst.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    const BasisResponse basis = simulate_basis(study.discrete[m], study.wg_ftps);
    double best = -1, best_d = 0;
    for (double d : CabinGrid{-60, 70, 10}.stations()) {
      const std::vector<double> x = basis.at(d);
      for (std::size_t k = 249; k < x.size(); k += 1) {
        const double r = direct_rms(x, k, 250);
        if (r > best) best = r, best_d = d;
      }
    }
    EXPECT_NEAR(c.worst[m].rms_max_g, best, 1e-13 * best);
    EXPECT_EQ(c.worst[m].station_ft, best_d);
    // Convexity in d: the worst station is an end of the cabin.
    EXPECT_TRUE(best_d == -60 || best_d == 70) << best_d;
  }
  EXPECT_EQ(c.result.rows.size(), 2u * 14u);
  EXPECT_TRUE(c.result.rows[0].rolling_rms_g.empty());
}

}  // namespace
}  // namespace gustload
