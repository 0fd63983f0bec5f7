// The cabin envelope against brute force: the maximum and minimum over every sample of
// y_cg + d y_per_ft evaluated at many stations, and the rms of the load series built station by
// station (load_statistics).
#include "gustload/analysis/cabin_envelope.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/numerics/load_statistics.hpp"

namespace gustload {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Brute {
  double max, min;
  std::size_t kmax, kmin;
};
Brute brute_force(const BasisResponse& b, double d) {
  Brute r{-1e300, 1e300, 0, 0};
  for (std::size_t k = 0; k < b.cg_g.size(); ++k) {
    const double v = b.cg_g[k] + d * b.per_ft_g[k];
    if (v > r.max) r.max = v, r.kmax = k;
    if (v < r.min) r.min = v, r.kmin = k;
  }
  return r;
}

// A von Karman encounter at R240-09 (the paper's extreme case) for models 1, 3 and 4.
StudyResult turbulence_study(double duration_s, std::uint64_t seed) {
  StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(3), ModelSpec::make(4, 20)};
  q.wind = WindSpec::parse("vonkarman:sigma=6,L=2500");
  q.dt_s = 0.02;
  q.duration_s = duration_s;
  q.seed = seed;
  return run_study(boeing_757_200(), q);
}

TEST(CabinEnvelope, MaxAndMinAreLinearBetweenListedStationsAgainstBruteForce) {
  const StudyResult study = turbulence_study(60, 7);
  const CabinGrid grid{-80, 80, 10};
  const std::vector<CabinEnvelope> envelopes = cabin_envelopes(study, grid);
  ASSERT_EQ(envelopes.size(), 3u);
  for (std::size_t m = 0; m < envelopes.size(); ++m) {
    const CabinEnvelope& e = envelopes[m];
    const BasisResponse basis = simulate_basis(study.discrete[m], study.wg_ftps);
    // Every grid station is listed, sorted, ends included.
    ASSERT_GE(e.stations.size(), 17u);
    EXPECT_EQ(e.stations.front().station_ft, -80);
    EXPECT_EQ(e.stations.back().station_ft, 80);
    for (std::size_t i = 1; i < e.stations.size(); ++i) {
      EXPECT_LT(e.stations[i - 1].station_ft, e.stations[i].station_ft);
    }
    // 4001 stations, most of them between listed ones: the interpolated envelope is the brute-
    // force maximum to the rounding of one multiply-add (|a| + |d b| ~ 1 g: a few 1e-16 g).
    double worst = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double d = -80 + 160.0 * i / 4000.0;
      const Brute b = brute_force(basis, d);
      const double scale = std::abs(basis.cg_g[b.kmax]) + std::abs(d * basis.per_ft_g[b.kmax]) + 1;
      EXPECT_NEAR(e.max_at(d), b.max, 16 * kEps * scale) << "model " << m << " d " << d;
      EXPECT_NEAR(e.min_at(d), b.min, 16 * kEps * scale) << "model " << m << " d " << d;
      worst = std::max({worst, std::abs(e.max_at(d) - b.max), std::abs(e.min_at(d) - b.min)});
    }
    RecordProperty("worst_difference_g_model_" + std::to_string(m), std::to_string(worst));
    // At each listed station the reported sample attains the extreme and its time is its own.
    for (const EnvelopeStation& s : e.stations) {
      const Brute b = brute_force(basis, s.station_ft);
      EXPECT_NEAR(s.dn_max_g, b.max, 16 * kEps * (std::abs(b.max) + 1));
      EXPECT_NEAR(s.dn_min_g, b.min, 16 * kEps * (std::abs(b.min) + 1));
      EXPECT_EQ(s.t_max_s, study.t_s[s.max_sample]);
      EXPECT_EQ(s.t_min_s, study.t_s[s.min_sample]);
    }
  }
}

TEST(CabinEnvelope, OneLineServesEachSegmentBetweenListedStations) {
  // Between consecutive listed stations the brute-force argmax at the midpoint is the sample
  // listed at the segment's left end (a segment has one line): the piecewise-linear claim itself.
  const StudyResult study = turbulence_study(30, 11);
  const std::vector<CabinEnvelope> envelopes = cabin_envelopes(study, CabinGrid{-60, 70, 5});
  for (std::size_t m = 0; m < envelopes.size(); ++m) {
    const BasisResponse basis = simulate_basis(study.discrete[m], study.wg_ftps);
    const auto& s = envelopes[m].stations;
    for (std::size_t i = 0; i + 1 < s.size(); ++i) {
      const double mid = 0.5 * (s[i].station_ft + s[i + 1].station_ft);
      const Brute b = brute_force(basis, mid);
      const double vmax = basis.cg_g[s[i].max_sample] + mid * basis.per_ft_g[s[i].max_sample];
      const double vmin = basis.cg_g[s[i].min_sample] + mid * basis.per_ft_g[s[i].min_sample];
      EXPECT_NEAR(vmax, b.max, 8 * kEps * (std::abs(b.max) + 1)) << "segment " << i;
      EXPECT_NEAR(vmin, b.min, 8 * kEps * (std::abs(b.min) + 1)) << "segment " << i;
    }
  }
}

TEST(CabinEnvelope, BreakpointsOfThreeLinesAreWhereTheyMeet) {
  // Lines 1 - 0.01 d (k=0), 0.5 (k=1), 0.02 d (k=2), 0.2 (k=3) on [-50, 100], by hand:
  // max: line 0 up to where it meets line 2, 1 - 0.01 d = 0.02 d at d = 100/3 (value 2/3), line 2
  // after; line 1 is never on top (0.5 < 2/3 at the corner).
  const std::vector<double> a = {1, 0.5, 0, 0.2}, b = {-0.01, 0, 0.02, 0}, t = {0, 1, 2, 3};
  const CabinEnvelope e = cabin_envelope(ModelSpec::make(1), a, b, t, CabinGrid{-50, 100, 50});
  // min of the lines: line 2 (0.02 d) for d < 10 (where it meets 0.2), line 3 (0.2) on [10, 80],
  // line 0 (1 - 0.01 d) beyond 80.
  std::vector<double> expected = {-50, 0, 10, 100.0 / 3, 50, 80, 100};
  ASSERT_EQ(e.stations.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(e.stations[i].station_ft, expected[i], 1e-12) << i;
  }
  EXPECT_TRUE(e.stations[2].breakpoint);
  EXPECT_TRUE(e.stations[3].breakpoint);
  EXPECT_FALSE(e.stations[4].breakpoint);
  EXPECT_NEAR(e.stations[3].dn_max_g, 2.0 / 3, 1e-15);
  EXPECT_EQ(e.stations[0].max_sample, 0u);  // left of the corner: line 0
  EXPECT_EQ(e.stations[3].max_sample, 2u);  // at and right of it: line 2
  EXPECT_EQ(e.stations[0].min_sample, 2u);
  EXPECT_EQ(e.stations[2].min_sample, 3u);
  EXPECT_EQ(e.stations[6].min_sample, 0u);
  EXPECT_NEAR(e.stations[6].dn_min_g, 0.0, 1e-15);
}

TEST(CabinEnvelope, RmsQuadraticIsTheDirectRmsAtEveryStation) {
  const StudyResult study = turbulence_study(120, 3);
  const std::vector<CabinEnvelope> envelopes = cabin_envelopes(study, CabinGrid{-70, 70, 7});
  for (std::size_t m = 0; m < envelopes.size(); ++m) {
    const BasisResponse basis = simulate_basis(study.discrete[m], study.wg_ftps);
    for (double d : {-70.0, -52.89, -13.0, 0.0, 0.5, 33.3, 65.21, 70.0}) {
      // Direct: the series at d and its compensated rms (load_statistics), an independent sum.
      const double direct = load_statistics(basis.at(d)).rms_g;
      EXPECT_NEAR(envelopes[m].rms_at(d), direct, 1e-13 * direct) << "model " << m << " d " << d;
    }
    for (const EnvelopeStation& s : envelopes[m].stations) {
      EXPECT_NEAR(s.rms_g, load_statistics(basis.at(s.station_ft)).rms_g, 1e-13 * s.rms_g);
    }
  }
}

TEST(CabinEnvelope, TiesGoToTheEarliestSample) {
  // A record at rest then a step: the first samples are identical lines (0 + 0 d).
  const std::vector<double> a = {0, 0, 0, -1, 0.5}, b = {0, 0, 0, 0, 0}, t = {0, 1, 2, 3, 4};
  const CabinEnvelope e = cabin_envelope(ModelSpec::make(1), a, b, t, CabinGrid{-1, 1, 1});
  for (const auto& s : e.stations) {
    EXPECT_EQ(s.max_sample, 4u);
    EXPECT_EQ(s.min_sample, 3u);
  }
  const std::vector<double> zero(4, 0.0), t4 = {0, 1, 2, 3};
  const CabinEnvelope z = cabin_envelope(ModelSpec::make(1), zero, zero, t4, CabinGrid{0, 1, 1});
  EXPECT_EQ(z.stations.front().max_sample, 0u);
  EXPECT_EQ(z.stations.front().min_sample, 0u);
}

TEST(CabinEnvelope, BadGridsAndSeriesAreRefused) {
  const std::vector<double> a = {0, 1}, t = {0, 1};
  EXPECT_THROW(cabin_envelope(ModelSpec::make(1), a, a, t, CabinGrid{10, 10, 1}), InputError);
  EXPECT_THROW(cabin_envelope(ModelSpec::make(1), a, a, t, CabinGrid{0, 10, 0}), InputError);
  EXPECT_THROW(cabin_envelope(ModelSpec::make(1), a, a, t, CabinGrid{-2000, 10, 1}), InputError);
  EXPECT_THROW(cabin_envelope(ModelSpec::make(1), a, a, t, CabinGrid{-1000, 1000, 1e-3}),
               InputError);  // 2e6 stations
  const std::vector<double> nan = {0, std::nan("")};
  EXPECT_THROW(cabin_envelope(ModelSpec::make(1), nan, a, t, CabinGrid{0, 1, 1}), InputError);
  const std::vector<double> empty;
  EXPECT_THROW(cabin_envelope(ModelSpec::make(1), empty, empty, empty, CabinGrid{0, 1, 1}),
               InputError);
  const CabinEnvelope e = cabin_envelope(ModelSpec::make(1), a, a, t, CabinGrid{0, 1, 1});
  EXPECT_THROW(e.max_at(2), InputError);
}

// Issue 25: the steps are counted from the c.g. (before, from the first station: -52.89, -42.89,
// ..., 57.11, 65.21, with no row at the c.g.).
TEST(CabinEnvelope, GridStepsAreCountedFromTheCgBetweenBothEnds) {
  const std::vector<double> s = CabinGrid{-52.89, 65.21, 10}.stations();
  ASSERT_EQ(s.size(), 14u);  // -52.89, -50, -40, ..., 0, ..., 60, and 65.21
  EXPECT_EQ(s.front(), -52.89);
  EXPECT_EQ(s[1], -50.0);
  EXPECT_EQ(s[6], 0.0);
  EXPECT_EQ(s[12], 60.0);
  EXPECT_EQ(s.back(), 65.21);
  // On the 1e-9 ft lattice: 3 x 2.37 is 7.11, not 7.109999999999999.
  const std::vector<double> fine = CabinGrid{0.5, 8, 2.37}.stations();
  EXPECT_EQ(fine, (std::vector<double>{0.5, 2.37, 4.74, 7.11, 8}));
}

TEST(CabinEnvelope, AircraftGridHoldsEveryNamedStationAndTheCgWithTheirNames) {
  const std::optional<CabinGrid> grid = aircraft_cabin_grid(boeing_757_200(), -60.0, 70.0, 25);
  ASSERT_TRUE(grid.has_value());
  // -60, -50, -25, 0, 25, 50, 70 and the B757's aft (-52.89) and fwd (+65.21) stations.
  EXPECT_EQ(grid->stations(), (std::vector<double>{-60, -52.89, -50, -25, 0, 25, 50, 65.21, 70}));
  EXPECT_EQ(grid->name_at(-52.89), "aft");
  EXPECT_EQ(grid->name_at(65.21), "fwd");
  EXPECT_EQ(grid->name_at(0), "cg");
  EXPECT_EQ(grid->name_at(25), "");
  // A named station outside [D1, D2] stays out.
  const std::vector<double> inner =
      aircraft_cabin_grid(boeing_757_200(), -10.0, 10.0, 5)->stations();
  EXPECT_EQ(inner, (std::vector<double>{-10, -5, 0, 5, 10}));
}

}  // namespace
}  // namespace gustload
