// Exceedance counts over records (exceedance.hpp): the streamed counts equal one pass over the
// engine's whole series, and the counted up-crossing rates of long von Karman records equal
// Rice's N0 exp(-y^2/(2 sigma^2)) within their statistical scatter, for models 1 and 4.
#include "gustload/analysis/exceedance.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "gustload/analysis/gust_loads.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/engine/batch.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {
namespace {

TEST(Exceedance, StreamedCountsEqualOnePassOverTheEnginesSeries) {
  // 70 records (two chunks at 1-2 threads: 64 + 6), two models, two stations, a level grid up
  // to each row's peak: every count equals that of the engine's series of each record counted
  // on its own and merged, and the grid reaches the row's largest |dn|.
  ExceedanceRequest q;
  q.batch.models = {ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  q.batch.stations = {"fwd", "aft"};
  q.batch.synthetic = 70;
  q.batch.duration_s = 4;
  q.batch.seed = 7;
  q.batch.threads = 2;
  q.step_g = 0.02;
  q.counting = {true, 0.01};
  const ExceedanceResult r = exceedance(boeing_757_200(), q);
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_EQ(r.records, 70u);
  const FlightPoint point = resolve(boeing_757_200(), r.point.condition_name);
  std::vector<DiscreteModel> models;
  for (const ModelSpec& spec : q.batch.models) models.push_back(discretize(point, spec, 0.02));
  const BatchEngine engine(models, {r.rows[0].station_ft, r.rows[1].station_ft});
  std::vector<WindSeries> winds;
  std::vector<std::span<const double>> spans;
  for (std::uint64_t k = 0; k < 70; ++k) {
    WindContext c;
    c.true_airspeed_ftps = point.true_airspeed_ftps;
    c.duration_s = 4;
    c.seed = 7 + k;
    winds.push_back(make_wind(q.batch.synthetic_wind, c));
  }
  for (const WindSeries& w : winds) spans.emplace_back(w.wg_ftps);
  const BatchSeries series = engine.simulate(spans);
  for (std::size_t m = 0; m < 2; ++m) {
    for (std::size_t s = 0; s < 2; ++s) {
      const ExceedanceRow& row = r.rows[m * 2 + s];
      LevelCrossings expected = empty_level_crossings(row.counts.levels_g, 0.02, q.counting);
      for (std::size_t rec = 0; rec < 70; ++rec) expected.add_record(series.at(rec, m, s));
      EXPECT_EQ(row.counts.up, expected.up) << m << s;
      EXPECT_EQ(row.counts.down, expected.down);
      EXPECT_EQ(row.counts.positive_peaks, expected.positive_peaks);
      EXPECT_EQ(row.counts.negative_peaks, expected.negative_peaks);
      EXPECT_EQ(row.counts.intervals, 70u * 200u);
      EXPECT_EQ(row.counts.max_g, expected.max_g);
      EXPECT_EQ(row.counts.min_g, expected.min_g);
      const double last = row.counts.levels_g.back();
      EXPECT_LE(last, row.counts.peak_abs_g());
      EXPECT_GT(last + 0.02, row.counts.peak_abs_g());
    }
  }
}

TEST(Exceedance, CountedUpCrossingRatesOfVonKarmanRecordsAreRices) {
  // 10 flight hours (10 records of 1 h) of von Karman turbulence, sigma_w = 6 ft/s, L = 2500 ft,
  // at R191-06, models 1 and 4 (L = 20 1/s) at fwd, cg and aft, counted at 1, 2 and 3 sigma of
  // each row (sigma = A-bar sigma_w from turbulence_loads at h = 0.02 s, computed here on its
  // own). Expected: the exact rate of the sampled Gaussian sequence; Rice's curve differs from it
  // by what the samples miss between them, |Rice - sampled|, added to the tolerance against Rice.
  // Statistical tolerance: the relative standard deviation of a 10-h count, measured over 40
  // one-hour records (seeds 2000-2039) of each row and divided by sqrt(10) (the records are
  // independent), is at most kScatter[i] at i + 1 sigma over the six rows (model 4 aft: 0.41 %,
  // 1.42 %, 6.4 %; larger than Poisson's at 3 sigma, where crossings come in clusters). The test
  // allows 4 of them; the 40-h means of counted/sampled were 0.998-1.002, 0.995-1.000 and
  // 0.983-1.029, each within one standard deviation of 1 (docs/spectra.md).
  constexpr double kScatter[3] = {0.0045, 0.0144, 0.0641};
  ExceedanceRequest q;
  q.batch.condition = "R191-06";
  q.batch.models = {ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  q.batch.stations = {"fwd", "cg", "aft"};
  q.batch.synthetic = 10;
  q.batch.duration_s = 3600;
  q.batch.synthetic_wind = WindSpec::parse("vonkarman:6,2500");
  q.batch.seed = 1000;
  TurbulenceLoadsRequest t;
  t.condition = "R191-06";
  t.models = q.batch.models;
  t.stations = q.batch.stations;
  t.dt_s = 0.02;
  const TurbulenceLoadsResult tl = turbulence_loads(boeing_757_200(), t);
  ASSERT_EQ(tl.rows.size(), 6u);
  std::vector<double> sigmas;
  for (const TurbulenceLoadsRow& row : tl.rows) {
    sigmas.push_back(row.a_bar_g_per_ftps * 6.0);
    for (int m = 1; m <= 3; ++m) q.levels_g.push_back(m * sigmas.back());
  }
  std::sort(q.levels_g.begin(), q.levels_g.end());
  const ExceedanceResult r = exceedance(boeing_757_200(), q);
  ASSERT_EQ(r.rows.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const ExceedanceRow& row = r.rows[k];
    ASSERT_TRUE(row.sigma_g && row.n0_hz);
    EXPECT_NEAR(*row.sigma_g, sigmas[k], 1e-12 * sigmas[k]);
    EXPECT_NEAR(row.counts.duration_s(), 10 * 3600.0, 1e-6);  // 180001 samples a record
    const std::vector<double> counted = row.counts.per_hour(row.counts.up);
    for (int m = 1; m <= 3; ++m) {
      const std::size_t i = static_cast<std::size_t>(
          std::find(q.levels_g.begin(), q.levels_g.end(), m * sigmas[k]) - q.levels_g.begin());
      const double rice = row.rice_up_per_hour[i], sampled = row.sampled_up_per_hour[i];
      EXPECT_NEAR(rice, 3600 * *row.n0_hz * std::exp(-0.5 * m * m), 1e-12 * rice);
      const double tolerance = 4 * kScatter[m - 1] * sampled;
      EXPECT_NEAR(counted[i], sampled, tolerance)
          << row.spec->label() << " at " << row.station_ft << " ft, " << m << " sigma";
      EXPECT_NEAR(counted[i], rice, tolerance + std::fabs(rice - sampled))
          << row.spec->label() << " at " << row.station_ft << " ft, " << m << " sigma";
    }
  }
}

TEST(Exceedance, TheSampledGaussianRateIsAcosAtZeroAndNearRiceForDenseSampling) {
  // At y = 0 the rate is arccos(rho_1)/(2 pi h) = N0 by construction; for N0 h -> 0 (rho_1 ->
  // 1) the sampled sequence sees every crossing and the rate tends to Rice's.
  const std::vector<double> levels = {0.0, 0.1, 0.2, 0.3};
  const std::vector<double> coarse = sampled_gaussian_up_per_hour(levels, 0.1, 3.0, 0.02);
  EXPECT_NEAR(coarse[0], 3600 * 3.0, 1e-9 * 3600 * 3.0);
  // Against Phi(u) - Phi2(u, u; rho) from scipy.stats.multivariate_normal (rho = cos(2 pi N0 h),
  // N0 = 3.4082 Hz, h = 0.02 s): 0.04102392407556399 at u = 1, 7.073795221264056e-4 at u = 3.
  const std::vector<double> p = sampled_gaussian_up_per_hour({0.1, 0.3}, 0.1, 3.4082, 0.02);
  EXPECT_NEAR(p[0] * 0.02 / 3600, 0.04102392407556399, 1e-12);
  EXPECT_NEAR(p[1] * 0.02 / 3600, 7.073795221264056e-4, 1e-13);
  const std::vector<double> dense = sampled_gaussian_up_per_hour(levels, 0.1, 3.0, 1e-5);
  const std::vector<double> rice = rice_up_per_hour(levels, 0.1, 3.0);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    EXPECT_NEAR(dense[i] / rice[i], 1.0, 1e-3) << levels[i];
    EXPECT_LT(coarse[i], rice[i] * (1 + 1e-12)) << levels[i];  // samples miss crossings
  }
}

TEST(Exceedance, RiceIsNullWhereTheTurbulenceIsNotKnown) {
  ExceedanceRequest q;
  q.batch.models = {ModelSpec::make(1)};
  q.batch.stations = {"cg"};
  q.batch.synthetic = 1;
  q.batch.synthetic_wind = WindSpec::parse("dryden:6,1750");
  q.levels_g = {0.0, 0.1};
  const ExceedanceResult r = exceedance(boeing_757_200(), q);
  EXPECT_FALSE(r.rows[0].sigma_g);
  EXPECT_TRUE(r.rows[0].rice_up_per_hour.empty());
  EXPECT_FALSE(r.notes.empty());
  // The built-in aircraft has no certification data: no F_g, no design value.
  EXPECT_FALSE(r.rows[0].design_dn_g);
  q.fg = 1.0;
  EXPECT_TRUE(exceedance(boeing_757_200(), q).rows[0].design_dn_g);
}

TEST(Exceedance, BadRequestsAreRefused) {
  ExceedanceRequest q;
  EXPECT_THROW(exceedance(boeing_757_200(), q), InputError);  // no record
  q.batch.models = {ModelSpec::make(1)};
  q.batch.synthetic = 1;
  q.levels_g = {0.2, 0.1};
  EXPECT_THROW(exceedance(boeing_757_200(), q), InputError);
  q.levels_g.clear();
  q.step_g = 0;
  EXPECT_THROW(exceedance(boeing_757_200(), q), InputError);
  q.step_g = 0.05;
  q.flight = "flight.csv";  // without channels
  EXPECT_THROW(exceedance(boeing_757_200(), q), InputError);
}

}  // namespace
}  // namespace gustload
