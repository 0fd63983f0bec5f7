// Predictor (analysis/forecast.hpp): the perfect-radar identity against an offline simulate() of
// the flown wind (models 1-5, three stations, the cabin envelope), the noise propagation against
// the bin-by-bin response and a Monte Carlo of the same forecast, and every edge case of the scan
// stream (late, duplicate, gaps, a changed grid, NaN bins, a short reach).
#include "gustload/analysis/forecast.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/wind/turbulence.hpp"

namespace gustload {
namespace {

constexpr double kDt = 0.02;
const char* const kCondition = "R240-09";  // V = 705.26 ft/s
const std::vector<std::string> kStations = {"fwd", "cg", "aft"};
const std::vector<double> kStationsFt = {65.21, 0.0, -52.89};

std::vector<ModelSpec> all_models() {
  return {ModelSpec::make(1), ModelSpec::make(2), ModelSpec::make(3), ModelSpec::make(4, 20),
          ModelSpec::make(5)};
}

double airspeed() { return resolve(boeing_757_200(), kCondition).true_airspeed_ftps; }

std::vector<double> long_wind(std::size_t n, std::uint64_t seed = 7) {
  const TurbulenceSpec t = TurbulenceSpec::make(TurbulenceForm::von_karman, 8, 2500);
  return generate_turbulence(t, airspeed(), kDt, n, seed);
}

// A perfect scan: the wind samples k_n .. k_n + bins - 1 at their ranges ahead of the c.g. at t_n
// (sample k at t0 + k h, so its range is V (t0 + k h - t_n)).
struct Scan {
  double t_s = 0;
  std::vector<double> range_ft, wg_ftps;
};
Scan perfect_scan(const std::vector<double>& w, double t0, double t_s, std::size_t k_n,
                  std::size_t bins) {
  Scan s;
  s.t_s = t_s;
  const double V = airspeed();
  for (std::size_t j = 0; j < bins && k_n + j < w.size(); ++j) {
    s.range_ft.push_back(V * (t0 + static_cast<double>(k_n + j) * kDt - t_s));
    s.wg_ftps.push_back(w[k_n + j]);
  }
  return s;
}

ForecastRequest request(std::vector<ModelSpec> models, double window_s = 2) {
  ForecastRequest q;
  q.condition = kCondition;
  q.models = std::move(models);
  q.stations = kStations;
  q.dt_s = kDt;
  q.window_s = window_s;
  q.keep_series = true;
  return q;
}

bool has_note(const Forecast& f, std::string_view text) {
  return std::any_of(f.notes.begin(), f.notes.end(),
                     [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

double forecast_direct_rms(const std::vector<double>& x, std::size_t last, std::size_t n) {
  long double s = 0;
  for (std::size_t i = last + 1 - n; i <= last; ++i) s += static_cast<long double>(x[i]) * x[i];
  return static_cast<double>(std::sqrt(s / n));
}

// Scans every 1 s (+ offset_s after the first), each reaching 10 s: every forecast equals
// simulate() of the wind up to the scan's last sample (the held last sample past it, as the
// forecast holds it), sample for sample, and so do its peak, extremes and windowed rms.
void check_perfect_radar(double offset_s) {
  const std::vector<double> w = long_wind(2000);
  const std::vector<ModelSpec> models = all_models();
  Predictor p(boeing_757_200(), request(models));
  const FlightPoint point = p.point();
  const double t0 = 3.0;
  const std::size_t window = p.window_samples();
  ASSERT_EQ(window, 100u);
  for (int n = 0; n < 25; ++n) {
    const double t_s = t0 + n + (n > 0 ? offset_s : 0.0);
    const auto k_n = static_cast<std::size_t>(std::ceil((t_s - t0) / kDt - 1e-9));
    const Scan s = perfect_scan(w, t0, t_s, k_n, 501);
    const Forecast f = p.update(s.t_s, s.range_ft, s.wg_ftps);
    ASSERT_EQ(f.first_sample, static_cast<std::int64_t>(k_n));
    ASSERT_EQ(f.samples, 501u);
    EXPECT_NEAR(f.horizon_s, 10.0, 1e-12);
    const std::vector<double> flown(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(k_n + 501));
    ASSERT_EQ(f.rows.size(), models.size() * 3);
    for (std::size_t m = 0; m < models.size(); ++m) {
      const auto ref = simulate(discretize(point, models[m], kDt), flown, kStationsFt);
      for (std::size_t st = 0; st < 3; ++st) {
        const ForecastRow& row = f.rows[m * 3 + st];
        ASSERT_EQ(row.dn_g.size(), 501u);
        double worst = 0, peak = 0;
        std::size_t at = 0;
        for (std::size_t i = 0; i < 501; ++i) {
          worst = std::max(worst, std::abs(row.dn_g[i] - ref[st][k_n + i]));
          if (std::abs(ref[st][k_n + i]) > peak) {
            peak = std::abs(ref[st][k_n + i]);
            at = i;
          }
        }
        EXPECT_LE(worst, 1e-9) << models[m].label() << " station " << kStationsFt[st] << " scan "
                               << n;
        EXPECT_NEAR(row.peak_abs_g, peak, 1e-9);
        EXPECT_NEAR(row.t_peak_s, t0 + static_cast<double>(k_n + at) * kDt, 1e-9);
        EXPECT_NEAR(row.lead_time_s, row.t_peak_s - t_s, 1e-12);
        // rms over past and forecast: the largest trailing rms of windows ending in the forecast.
        double rms = std::numeric_limits<double>::quiet_NaN();
        for (std::size_t k = k_n; k < k_n + 501; ++k) {
          if (k + 1 < window) continue;
          const double r = forecast_direct_rms(ref[st], k, window);
          if (!(r <= rms)) rms = r;
        }
        EXPECT_NEAR(row.rms_max_g, rms, 1e-9);
        EXPECT_EQ(row.station_name, kStations[st]);
      }
    }
  }
}

TEST(Predictor, PerfectRadarEqualsSimulateOfTheFlownWindForModels1To5) { check_perfect_radar(0); }

TEST(Predictor, PerfectRadarEqualsSimulateForScanTimesBetweenSamples) {
  check_perfect_radar(0.0071);  // scans 0.0071 s after a sample: the ranges shift by V 0.0071 s
}

TEST(Predictor, PerfectRadarCabinWorstZoneEqualsTheOfflineEnvelope) {
  const std::vector<double> w = long_wind(1200, 11);
  const std::vector<ModelSpec> models = {ModelSpec::make(1), ModelSpec::make(3),
                                         ModelSpec::make(4, 20), ModelSpec::make(5)};
  ForecastRequest q = request(models);
  q.stations.clear();
  q.cabin = aircraft_cabin_grid(boeing_757_200());
  ASSERT_TRUE(q.cabin);
  Predictor p(boeing_757_200(), q);
  for (int n = 0; n < 8; ++n) {
    const std::size_t k_n = 50 * static_cast<std::size_t>(n);
    const Scan s = perfect_scan(w, 0, k_n * kDt, k_n, 400);
    const Forecast f = p.update(s.t_s, s.range_ft, s.wg_ftps);
    ASSERT_EQ(f.rows.size(), models.size());
    const std::vector<double> flown(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(k_n + 400));
    for (std::size_t m = 0; m < models.size(); ++m) {
      const BasisResponse b = simulate_basis(discretize(p.point(), models[m], kDt), flown, 65.21);
      std::vector<double> t(400);
      for (std::size_t i = 0; i < 400; ++i) t[i] = static_cast<double>(k_n + i) * kDt;
      const CabinEnvelope env =
          cabin_envelope(models[m], std::span(b.cg_g).subspan(k_n, 400),
                         std::span(b.per_ft_g).subspan(k_n, 400), t, *q.cabin);
      const double peak = std::max(env.worst_max().dn_max_g, -env.worst_min().dn_min_g);
      const double station = env.worst_max().dn_max_g >= -env.worst_min().dn_min_g
                                 ? env.worst_max().station_ft
                                 : env.worst_min().station_ft;
      EXPECT_NEAR(f.rows[m].peak_abs_g, peak, 1e-9) << models[m].label() << " scan " << n;
      EXPECT_EQ(f.rows[m].station_ft, station) << models[m].label();
      for (std::size_t i = 0; i < 400; ++i) {
        ASSERT_NEAR(f.rows[m].dn_g[i], b.cg_g[k_n + i] + station * b.per_ft_g[k_n + i], 1e-9);
      }
    }
  }
}

// A predictor that has taken one noise-free scan, and a second scan on a coarse grid (30 bins,
// one NaN) whose noise is to be propagated.
struct NoiseSetup {
  Predictor p;
  Scan second;
};
NoiseSetup noise_setup(double noise_ftps) {
  const std::vector<double> w = long_wind(1000, 3);
  ForecastRequest q = request({ModelSpec::make(2), ModelSpec::make(4, 2), ModelSpec::make(5)});
  q.noise_ftps = noise_ftps;
  Predictor p(boeing_757_200(), q);
  const Scan first = perfect_scan(w, 0, 0, 0, 300);
  p.update(first.t_s, first.range_ft, first.wg_ftps);
  Scan s;
  s.t_s = 1.01;
  for (int j = 0; j < 30; ++j) {
    s.range_ft.push_back(20.0 + 150.0 * j);
    s.wg_ftps.push_back(w[static_cast<std::size_t>(60 + 7 * j)]);
  }
  s.wg_ftps[11] = std::numeric_limits<double>::quiet_NaN();
  return {p, s};
}

TEST(Predictor, NoiseSigmaIsTheNormOfTheBinByBinResponse) {
  // Independent of the impulse responses: w_j from the forecast itself, bin j raised by 1 ft/s.
  const double S = 1.5;
  NoiseSetup base = noise_setup(S);
  Predictor p0 = base.p;
  const Forecast f0 = p0.update(base.second.t_s, base.second.range_ft, base.second.wg_ftps);
  for (std::size_t r = 0; r < f0.rows.size(); ++r) {
    const ForecastRow& row = f0.rows[r];
    const auto i_peak = static_cast<std::size_t>(std::llround((row.t_peak_s - f0.t_first_s) / kDt));
    double sum = 0;
    for (std::size_t j = 0; j < base.second.wg_ftps.size(); ++j) {
      if (std::isnan(base.second.wg_ftps[j])) continue;
      Predictor pj = base.p;
      Scan s = base.second;
      s.wg_ftps[j] += 1.0;
      const Forecast fj = pj.update(s.t_s, s.range_ft, s.wg_ftps);
      const double wj = fj.rows[r].dn_g[i_peak] - row.dn_g[i_peak];
      sum += wj * wj;
    }
    EXPECT_NEAR(row.sigma_noise_g, S * std::sqrt(sum), 1e-10 + 1e-8 * row.sigma_noise_g)
        << row.spec.label() << " at " << row.station_ft << " ft";
    EXPECT_GT(row.sigma_noise_g, 0);
  }
}

TEST(Predictor, NoiseSigmaMatchesAMonteCarloOfTheSameForecast) {
  // N runs with N(0, S^2) added to every finite bin; the sample standard deviation of the load at
  // the noise-free peak sample has a relative standard error of 1/sqrt(2 (N - 1)) = 1.6 % for
  // N = 2000 (Gaussian loads: the load is linear in the bins), so 5 standard errors: 8 %.
  const double S = 2.0;
  const int N = 2000;
  NoiseSetup base = noise_setup(S);
  Predictor p0 = base.p;
  const Forecast f0 = p0.update(base.second.t_s, base.second.range_ft, base.second.wg_ftps);
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, S);
  std::vector<double> sum(f0.rows.size(), 0.0), sum2(f0.rows.size(), 0.0);
  std::vector<std::size_t> peak(f0.rows.size());
  for (std::size_t r = 0; r < f0.rows.size(); ++r) {
    peak[r] = static_cast<std::size_t>(std::llround((f0.rows[r].t_peak_s - f0.t_first_s) / kDt));
  }
  for (int run = 0; run < N; ++run) {
    Predictor p = base.p;
    Scan s = base.second;
    for (double& x : s.wg_ftps) {
      if (!std::isnan(x)) x += noise(rng);
    }
    const Forecast f = p.update(s.t_s, s.range_ft, s.wg_ftps);
    for (std::size_t r = 0; r < f.rows.size(); ++r) {
      const double e = f.rows[r].dn_g[peak[r]] - f0.rows[r].dn_g[peak[r]];
      sum[r] += e;
      sum2[r] += e * e;
    }
  }
  for (std::size_t r = 0; r < f0.rows.size(); ++r) {
    const double mean = sum[r] / N;
    const double sd = std::sqrt((sum2[r] - N * mean * mean) / (N - 1));
    EXPECT_NEAR(sd / f0.rows[r].sigma_noise_g, 1.0, 0.08) << f0.rows[r].spec.label();
  }
}

// ---- edge cases ----

TEST(Predictor, LateAndDuplicateScansAreRefusedAndLeaveTheStateUnchanged) {
  const std::vector<double> w = long_wind(800);
  Predictor p(boeing_757_200(), request({ModelSpec::make(3)}));
  Predictor q = p;
  for (Predictor* x : {&p, &q}) {
    const Scan s0 = perfect_scan(w, 0, 0, 0, 300), s1 = perfect_scan(w, 0, 2, 100, 300);
    x->update(s0.t_s, s0.range_ft, s0.wg_ftps);
    x->update(s1.t_s, s1.range_ft, s1.wg_ftps);
  }
  const Scan late = perfect_scan(w, 0, 1, 50, 300), dup = perfect_scan(w, 0, 2, 100, 300);
  EXPECT_THROW(p.update(late.t_s, late.range_ft, late.wg_ftps), InputError);
  EXPECT_THROW(p.update(dup.t_s, dup.range_ft, dup.wg_ftps), InputError);
  EXPECT_EQ(p.scans(), 2u);
  const Scan next = perfect_scan(w, 0, 3, 150, 300);
  const Forecast a = p.update(next.t_s, next.range_ft, next.wg_ftps);
  const Forecast b = q.update(next.t_s, next.range_ft, next.wg_ftps);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t r = 0; r < a.rows.size(); ++r) EXPECT_EQ(a.rows[r].dn_g, b.rows[r].dn_g);
}

TEST(Predictor, AGapBeyondTheReachHoldsThePreviousScansLastValue) {
  const std::vector<double> w = long_wind(2000);
  Predictor p(boeing_757_200(), request({ModelSpec::make(1), ModelSpec::make(3)}));
  const Scan s0 = perfect_scan(w, 0, 0, 0, 101);  // reaches 2 s
  const Scan s1 = perfect_scan(w, 0, 5, 250, 200);
  p.update(s0.t_s, s0.range_ft, s0.wg_ftps);
  const Forecast f = p.update(s1.t_s, s1.range_ft, s1.wg_ftps);
  EXPECT_TRUE(has_note(f, "a gap of 5 s since the previous scan (at 0 s)")) << f.notes.size();
  // The flown wind: w[0 .. 100], then w[100] held to sample 249, then the second scan.
  std::vector<double> flown(w.begin(), w.begin() + 101);
  flown.resize(250, w[100]);
  flown.insert(flown.end(), s1.wg_ftps.begin(), s1.wg_ftps.end());
  for (std::size_t m = 0; m < 2; ++m) {
    const auto ref = simulate(discretize(p.point(), p.specs()[m], kDt), flown, kStationsFt);
    for (std::size_t i = 0; i < 200; ++i) ASSERT_NEAR(f.rows[m * 3].dn_g[i], ref[0][250 + i], 1e-9);
  }
}

TEST(Predictor, NaNBinsAreInterpolatedAsIfLeftOutAndSaidSo) {
  const std::vector<double> w = long_wind(800);
  Scan s = perfect_scan(w, 0, 0, 0, 300);
  Scan holes = s, cut = s;
  holes.wg_ftps[40] = holes.wg_ftps[41] = std::numeric_limits<double>::quiet_NaN();
  cut.range_ft.erase(cut.range_ft.begin() + 40, cut.range_ft.begin() + 42);
  cut.wg_ftps.erase(cut.wg_ftps.begin() + 40, cut.wg_ftps.begin() + 42);
  Predictor a(boeing_757_200(), request({ModelSpec::make(4, 20)}));
  Predictor b = a;
  const Forecast fa = a.update(holes.t_s, holes.range_ft, holes.wg_ftps);
  const Forecast fb = b.update(cut.t_s, cut.range_ft, cut.wg_ftps);
  EXPECT_EQ(fa.rows[0].dn_g, fb.rows[0].dn_g);
  EXPECT_TRUE(has_note(fa, "2 NaN bin(s) of 300"));
  EXPECT_FALSE(has_note(fb, "NaN"));
  // Trailing NaN bins shorten the reach; a scan of NaN only is refused.
  Scan tail = s;
  for (std::size_t j = 250; j < 300; ++j) tail.wg_ftps[j] = std::nan("");
  Predictor c(boeing_757_200(), request({ModelSpec::make(1)}));
  EXPECT_EQ(c.update(tail.t_s, tail.range_ft, tail.wg_ftps).samples, 250u);
  Scan none = perfect_scan(w, 0, 1, 50, 300);
  std::fill(none.wg_ftps.begin(), none.wg_ftps.end(), std::nan(""));
  EXPECT_THROW(c.update(none.t_s, none.range_ft, none.wg_ftps), InputError);
  EXPECT_EQ(c.scans(), 1u);
}

TEST(Predictor, AChangedRangeGridIsTakenAsGivenAndNoted) {
  const std::vector<double> w = long_wind(1200);
  Predictor p(boeing_757_200(), request({ModelSpec::make(1)}));
  const Scan s0 = perfect_scan(w, 0, 0, 0, 300);
  Scan s1 = perfect_scan(w, 0, 1, 50, 600);  // twice the reach: a new grid
  p.update(s0.t_s, s0.range_ft, s0.wg_ftps);
  const Forecast f = p.update(s1.t_s, s1.range_ft, s1.wg_ftps);
  EXPECT_TRUE(has_note(f, "the range grid changed (600 bins"));
  const std::vector<double> flown(w.begin(), w.begin() + 650);
  const auto ref = simulate(discretize(p.point(), p.specs()[0], kDt), flown, kStationsFt);
  for (std::size_t i = 0; i < 600; ++i) ASSERT_NEAR(f.rows[1].dn_g[i], ref[1][50 + i], 1e-9);
}

TEST(Predictor, AReachShorterThanTheWindowTakesPastLoadsIntoTheRms) {
  const std::vector<double> w = long_wind(1200);
  Predictor p(boeing_757_200(), request({ModelSpec::make(1)}, 2.0));  // 100 samples
  const Scan s0 = perfect_scan(w, 0, 0, 0, 60);                       // 1.18 s of reach
  const Forecast f0 = p.update(s0.t_s, s0.range_ft, s0.wg_ftps);
  EXPECT_TRUE(std::isnan(f0.rows[0].rms_max_g));  // 60 loads: no window is full
  EXPECT_TRUE(has_note(f0, "shorter than the window"));
  const Scan s1 = perfect_scan(w, 0, 1.2, 60, 60);
  const Forecast f1 = p.update(s1.t_s, s1.range_ft, s1.wg_ftps);
  const std::vector<double> flown(w.begin(), w.begin() + 120);
  const auto ref = simulate(discretize(p.point(), p.specs()[0], kDt), flown, kStationsFt);
  double rms = 0;
  for (std::size_t k = 99; k < 120; ++k) rms = std::max(rms, forecast_direct_rms(ref[0], k, 100));
  EXPECT_NEAR(f1.rows[0].rms_max_g, rms, 1e-12);
  // A scan reaching less than the next sample is refused.
  EXPECT_THROW(p.update(1.21, std::vector<double>{0.0, 1.0}, std::vector<double>{1.0, 2.0}),
               InputError);
}

TEST(Predictor, ThresholdsRaiseAlertsWithTheirLeadTime) {
  // A step of 20 ft/s at 3 s ahead: the rms of model 1 at the c.g. crosses 0.05 g at a known
  // sample (from the offline simulation), the alert's lead time is its time minus the scan's.
  std::vector<double> w(1000, 0.0);
  for (std::size_t k = 150; k < w.size(); ++k) w[k] = 20.0;
  ForecastRequest q = request({ModelSpec::make(1)}, 1.0);
  q.stations = {"cg"};
  q.thresholds = SeverityThresholds::parse("light=0.05,severe=9");
  Predictor p(boeing_757_200(), q);
  const Scan s = perfect_scan(w, 0, 0, 0, 500);
  const Forecast f = p.update(s.t_s, s.range_ft, s.wg_ftps);
  const auto ref =
      simulate(discretize(p.point(), p.specs()[0], kDt),
               std::vector<double>(w.begin(), w.begin() + 500), std::vector<double>{0.0});
  std::size_t first = 0;
  for (std::size_t k = 49; k < 500; ++k) {
    if (forecast_direct_rms(ref[0], k, 50) >= 0.05) {
      first = k;
      break;
    }
  }
  ASSERT_GE(first, 150u);  // not before the step
  ASSERT_EQ(f.alerts.size(), 1u);
  EXPECT_EQ(f.alerts[0].level, "light");
  EXPECT_EQ(f.alerts[0].threshold_g, 0.05);
  EXPECT_NEAR(f.alerts[0].lead_time_s, static_cast<double>(first) * kDt, 1e-9);
  EXPECT_EQ(f.rows[0].severity, "light");
}

TEST(Predictor, BadScansAndRequestsAreInputErrors) {
  Predictor p(boeing_757_200(), request({ModelSpec::make(1)}));
  const std::vector<double> r = {0, 100, 200}, wg = {1, 2, 3};
  EXPECT_THROW(p.update(0, r, std::vector<double>{1, 2}), InputError);
  EXPECT_THROW(p.update(0, std::vector<double>{0, 200, 100}, wg), InputError);
  EXPECT_THROW(p.update(0, std::vector<double>{-5, 100, 200}, wg), InputError);
  EXPECT_THROW(p.update(0, r, std::vector<double>{1, 2e4, 3}), InputError);
  EXPECT_THROW(p.update(std::nan(""), r, wg), InputError);
  EXPECT_EQ(p.scans(), 0u);
  ForecastRequest q = request({});
  EXPECT_THROW(Predictor(boeing_757_200(), q), InputError);
  q = request({ModelSpec::make(1)});
  q.noise_ftps = -1;
  EXPECT_THROW(Predictor(boeing_757_200(), q), InputError);
}

}  // namespace
}  // namespace gustload
