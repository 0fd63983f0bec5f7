// StreamingHazard composed with a StreamingEngine: equal to the offline hazard() sample for sample,
// the look-ahead use (the wind pushed ahead of the aircraft gives the next window's loads) against
// direct sums over an offline simulation, and no allocation after construction (counted by a
// replaced global operator new, as tests/engine/streaming_test.cpp does).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "allocation_counter.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/engine/streaming.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/wind/turbulence.hpp"
#include "test_support.hpp"

namespace gustload {
namespace {

using testing::direct_rms;

constexpr double kDt = 0.02;
const std::vector<double> kStations = {65.21, 0.0, -52.89};  // fwd, cg, aft (Table 1)

std::vector<ModelSpec> specs() {
  return {ModelSpec::make(1), ModelSpec::make(3), ModelSpec::make(4, 20)};  // 3 anticipates
}

std::vector<double> wind(std::size_t n) {
  const TurbulenceSpec t = TurbulenceSpec::make(TurbulenceForm::von_karman, 8, 2500);
  return generate_turbulence(t, 705.26, kDt, n, 21);  // R240-09's true airspeed
}

TEST(StreamingHazard, EqualsTheOfflineMetricsSampleBySample) {
  const FlightPoint p = resolve(boeing_757_200(), "R240-09");
  StreamingEngine engine = StreamingEngine::for_condition(p, specs(), kStations, kDt);
  StreamingHazard hz(engine, 2.0);
  ASSERT_EQ(hz.window_samples(), 100u);
  const std::vector<double> w = wind(1500);
  // Offline: simulate() of each model at each station, then hazard_row (independent path).
  std::vector<std::vector<std::vector<double>>> offline;  // [model][station][k]
  std::vector<std::vector<HazardRow>> rows;
  for (const ModelSpec& s : specs()) {
    const DiscreteModel m = discretize(p, s, kDt);
    offline.push_back(simulate(m, w, kStations));
    rows.emplace_back();
    for (const auto& x : offline.back()) {
      std::vector<double> t(x.size());
      for (std::size_t k = 0; k < t.size(); ++k) t[k] = kDt * static_cast<double>(k);
      rows.back().push_back(hazard_row(t, x, 100, HazardOptions{}));
    }
  }
  auto check = [&] {
    for (std::size_t m = 0; m < 3; ++m) {
      const std::int64_t k = hz.newest_sample(m);
      if (k < 0) continue;
      const auto kk = static_cast<std::size_t>(k);
      for (std::size_t s = 0; s < 3; ++s) {
        const TrailingWindow& tw = hz.window(m, s);
        const double expect = rows[m][s].rolling_rms_g[kk];
        if (std::isnan(expect)) {
          ASSERT_TRUE(std::isnan(tw.rms()));
        } else {
          // The streaming loads equal simulate() to rounding (streaming_test: 1e-12 g).
          ASSERT_NEAR(tw.rms(), expect, 1e-12) << m << " " << s << " " << k;
        }
        double mx = -1e300;
        for (std::size_t i = kk + 1 > 100 ? kk + 1 - 100 : 0; i <= kk; ++i) {
          mx = std::max(mx, offline[m][s][i]);
        }
        ASSERT_NEAR(tw.max(), mx, 1e-12);
      }
    }
  };
  for (double u : w) {
    ASSERT_TRUE(engine.push(u));
    hz.update(engine);
    check();
  }
  engine.finish();
  hz.update(engine);
  check();
  for (std::size_t m = 0; m < 3; ++m) EXPECT_EQ(hz.newest_sample(m), 1499);
}

TEST(StreamingHazard, LookAheadPredictsTheNextWindow) {
  // The radar measures the wind M = n samples ahead of the aircraft: at "now" (the aircraft at
  // sample j) the engine has been pushed samples up to j + M. The hazard's window then holds the
  // loads of samples j + 1 .. j + M: the next window. Compared with direct sums over an offline
  // simulation of the whole record.
  const FlightPoint p = resolve(boeing_757_200(), "R240-09");
  const std::vector<ModelSpec> s = {ModelSpec::make(4, 20)};
  StreamingEngine engine = StreamingEngine::for_condition(p, s, kStations, kDt);
  StreamingHazard hz(engine, 5.0);
  const std::size_t M = hz.window_samples();  // 250 samples = 5 s = 3.5 km at 705 ft/s
  const std::vector<double> w = wind(3000);
  const DiscreteModel m = discretize(p, s[0], kDt);
  const auto offline = simulate(m, w, kStations);
  for (std::size_t i = 0; i < M; ++i) {  // the radar's first look: the wind up to M ahead
    ASSERT_TRUE(engine.push(w[i]));
    hz.update(engine);
  }
  for (std::size_t j = 0; j + M < w.size(); ++j) {  // the aircraft at sample j - 1 .. j
    ASSERT_TRUE(engine.push(w[j + M]));
    hz.update(engine);
    if (j % 50 != 0) continue;
    // Sample j + M is pushed: the window holds samples j + 1 .. j + M (model 4 has no latency).
    ASSERT_EQ(hz.newest_sample(0), static_cast<std::int64_t>(j + M));
    for (std::size_t st = 0; st < 3; ++st) {
      const double predicted = hz.window(0, st).rms();
      EXPECT_NEAR(predicted, direct_rms(offline[st], j + M, M), 1e-12) << j << " " << st;
      double peak = 0;
      for (std::size_t i = j + 1; i <= j + M; ++i) peak = std::max(peak, std::abs(offline[st][i]));
      EXPECT_NEAR(hz.window(0, st).peak_abs(), peak, 1e-12);
    }
  }
}

TEST(StreamingHazard, UpdateAllocatesNothing) {
  const FlightPoint p = resolve(boeing_757_200(), "R240-09");
  StreamingEngine engine = StreamingEngine::for_condition(p, specs(), kStations, kDt);
  StreamingHazard hz(engine, 5.0);
  const std::vector<double> w = wind(20000);
  const long before = testing::g_allocations.load();
  double sink = 0;
  for (double u : w) {
    if (!engine.push(u)) break;
    hz.update(engine);
    sink += hz.window(2, 0).rms() > 0 ? 1 : 0;
  }
  engine.finish();
  hz.update(engine);
  hz.reset();
  const long after = testing::g_allocations.load();
  EXPECT_EQ(after, before);
  EXPECT_GT(sink, 0);
  // The counter works: an allocation is seen.
  std::vector<double>* v = new std::vector<double>(3);
  EXPECT_GT(testing::g_allocations.load(), after);
  delete v;
}

TEST(StreamingHazard, IndicesAreBoundsCheckedAndAnotherEngineIsRefused) {
  const FlightPoint p = resolve(boeing_757_200(), "R240-09");
  StreamingEngine engine = StreamingEngine::for_condition(p, specs(), kStations, kDt);
  StreamingHazard hz(engine, 1.0);
  EXPECT_NO_THROW((void)hz.window(2, 2));
  EXPECT_THROW((void)hz.window(3, 0), std::out_of_range);  // 3 models, 3 stations
  EXPECT_THROW((void)hz.window(0, 3), std::out_of_range);
  EXPECT_THROW((void)hz.window(1000000, 0), std::out_of_range);
  EXPECT_THROW((void)hz.newest_sample(3), std::out_of_range);
  // An engine of another shape would be read out of bounds, one of the same shape would feed
  // another stream's loads: both are refused, and the hazard is unchanged. Two pushes each: model
  // 3 anticipates, so the common loads refer to sample 0 after the second.
  StreamingEngine narrower = StreamingEngine::for_condition(p, specs(), {0.0}, kDt);
  StreamingEngine twin = StreamingEngine::for_condition(p, specs(), kStations, kDt);
  for (StreamingEngine* e : {&engine, &narrower, &twin}) ASSERT_TRUE(e->push(1.0) && e->push(2.0));
  EXPECT_THROW(hz.update(narrower), InputError);
  EXPECT_THROW(hz.update(twin), InputError);
  EXPECT_EQ(hz.newest_sample(0), -1);
  hz.update(engine);
  EXPECT_EQ(hz.newest_sample(0), 0);
}

}  // namespace
}  // namespace gustload
