// EDR: the von Karman constant derived again from the implemented spectrum (turbulence.cpp), the
// wind-spec keyword, ICAO categories, and the recovery of a known EDR from synthetic wind and
// accelerometer records (bias and scatter per window length, with statistical tolerances).
#include "gustload/analysis/edr.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/wind/turbulence.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {
namespace {

constexpr double kM = 0.3048;

TEST(Edr, VonKarmanConstantIsTheDerivedOne) {
  // (3 pi / 8) a^(5/3) (4/3)(18/55) 1.5 evaluated by hand (Python, math.gamma): with the exact
  // a = Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.338985, K = 1.254336; with the standards' rounded
  // a = 1.339 it is 1.254358, the 1.2544 usually quoted (docs/turbulence.md).
  EXPECT_NEAR(von_karman_edr_constant(), 1.254336, 1e-6);
  EXPECT_NEAR(transverse_inertial_coefficient(), 0.6545454545454545, 1e-15);  // 36/55
}

TEST(Edr, TheImplementedVonKarmanSpectrumReachesKolmogorovsRangeAtThatSigma) {
  // Independent of the constant's formula: sigma from EDR, then the library's spatial PSD far in
  // the inertial range (a L Omega = 1e4, where it is within 2e-8 of its asymptote), converted to
  // SI, against C_T eps^(2/3) Omega^(-5/3).
  for (double edr : {0.05, 0.3, 1.0}) {
    for (double L_ft : {500.0, 2500.0, 30000.0}) {
      const double sigma = sigma_from_edr_ftps(edr, L_ft);
      const TurbulenceSpec s = TurbulenceSpec::make(TurbulenceForm::von_karman, sigma, L_ft);
      const double Omega_ft = 1e4 / (1.339 * L_ft);    // rad/ft
      const double phi_ft = spatial_psd(s, Omega_ft);  // (ft/s)^2 / (rad/ft)
      const double Omega_m = Omega_ft / kM;
      const double phi_m = phi_ft * kM * kM * kM;  // (m/s)^2 / (rad/m)
      const double kolmogorov = (4.0 / 3) * (18.0 / 55) * 1.5 * std::pow(edr * edr * edr, 2.0 / 3) *
                                std::pow(Omega_m, -5.0 / 3);
      EXPECT_NEAR(phi_m / kolmogorov, 1.0, 1e-6) << edr << " " << L_ft;
    }
  }
}

TEST(Edr, SigmaAndEdrAreInverse) {
  EXPECT_NEAR(edr_from_sigma(sigma_from_edr_ftps(0.3, 2500), 2500), 0.3, 1e-15);
  // By hand: sqrt(1.254336) * 0.3 * (762 m)^(1/3) = 3.0689 m/s = 10.0685 ft/s.
  EXPECT_NEAR(sigma_from_edr_ftps(0.3, 2500), 10.0685, 0.0005);
  EXPECT_THROW(sigma_from_edr_ftps(-0.1, 2500), InputError);
  EXPECT_THROW(sigma_from_edr_ftps(3, 2500), InputError);
}

TEST(Edr, WindSpecTakesTheEdrKeyword) {
  const WindSpec w = WindSpec::parse("vonkarman:edr=0.3,L=2500");
  const auto& t = std::get<TurbulenceWind>(w.kind).turbulence;
  EXPECT_EQ(t.form, TurbulenceForm::von_karman);
  EXPECT_DOUBLE_EQ(t.sigma_ftps, sigma_from_edr_ftps(0.3, 2500));
  EXPECT_EQ(t.scale_ft, 2500);
  const WindSpec d = WindSpec::parse("dryden:L=1750,EDR=0.2");
  EXPECT_EQ(std::get<TurbulenceWind>(d.kind).turbulence.form, TurbulenceForm::dryden);
  EXPECT_DOUBLE_EQ(std::get<TurbulenceWind>(d.kind).turbulence.sigma_ftps,
                   sigma_from_edr_ftps(0.2, 1750));
  EXPECT_DOUBLE_EQ(std::get<TurbulenceWind>(WindSpec::parse("vonkarman:sigma=6,L=2500").kind)
                       .turbulence.sigma_ftps,
                   6);
  for (const char* bad :
       {"vonkarman:edr=0.3,sigma=6,L=2500", "vonkarman:L=2500", "vonkarman:edr=5,L=2500",
        "vonkarman:edr=-1,L=2500", "vonkarman:edr=2,L=1e6", "dryden:edr=0.3"}) {
    EXPECT_THROW(WindSpec::parse(bad), InputError) << bad;
  }
}

TEST(Edr, IcaoCategoriesOfAmendment79) {
  EXPECT_EQ(icao_category(0.0999), IcaoTurbulence::nil);
  EXPECT_EQ(icao_category(0.10), IcaoTurbulence::light);
  EXPECT_EQ(icao_category(0.1999), IcaoTurbulence::light);
  EXPECT_EQ(icao_category(0.20), IcaoTurbulence::moderate);
  EXPECT_EQ(icao_category(0.4499), IcaoTurbulence::moderate);
  EXPECT_EQ(icao_category(0.45), IcaoTurbulence::severe);
  EXPECT_EQ(icao_category_name(IcaoTurbulence::severe), "severe");
}

// ---- recovery on synthetic records ----

struct Stats {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
Stats ratio_stats(const EdrEstimate& e, double truth) {
  Stats s;
  s.n = e.windows.size();
  for (const auto& w : e.windows) s.mean += w.edr_m23_per_s / truth;
  s.mean /= static_cast<double>(s.n);
  for (const auto& w : e.windows) s.sd += std::pow(w.edr_m23_per_s / truth - s.mean, 2);
  s.sd = std::sqrt(s.sd / static_cast<double>(s.n - 1));
  return s;
}

std::vector<double> von_karman_record(double edr, double L_ft, double V, double h, double T,
                                      std::uint64_t seed) {
  const TurbulenceSpec s =
      TurbulenceSpec::make(TurbulenceForm::von_karman, sigma_from_edr_ftps(edr, L_ft), L_ft);
  return generate_turbulence(s, V, h, static_cast<std::size_t>(T / h), seed);
}

// von_karman_record's samples are point samples of the field (turbulence.hpp): the estimates
// below fit the point (folded) sampling model, which EdrOptions' default (anti-aliased, what
// recorders deliver) is not; edr_sampling_test.cpp tests both models on records of both kinds.
EdrOptions point_sampled() {
  EdrOptions o;
  o.sampling.kind = SamplingKind::point;
  return o;
}

void add_noise(std::vector<double>& x, double rms, std::uint64_t seed) {
  NormalGenerator g(seed);
  for (auto& v : x) v += rms * g();
}

TEST(EdrFromWind, RecoversAKnownEdrAcrossEdrScaleAndAirspeed) {
  // 1200 s per case, 10 s windows: 120 windows. The measured scatter of one window is ~6 %
  // (docs/turbulence.md), so the mean of 120 has a standard error of ~0.6 %; the bias of the
  // estimator itself is below 1 % (the -5/3 model is within 1 % of von Karman at 200 m for these
  // scales; Jensen: E sqrt(X) ~ sqrt(E X)(1 - var/8) = -0.05 %). Tolerance 3 %: bias + 4 SE.
  const double h = 0.02;
  for (double V : {606.6, 705.26, 771.0}) {  // R233-04, R240-09, R191-06 (Table 1)
    for (double L : {1000.0, 2500.0, 5000.0}) {
      for (double edr : {0.1, 0.3, 0.6}) {
        std::vector<double> w = von_karman_record(edr, L, V, h, 1200, 17);
        const EdrEstimate e = edr_from_wind(w, h, 0, V, point_sampled());
        const Stats s = ratio_stats(e, edr);
        EXPECT_NEAR(s.mean, 1.0, 0.03) << "V " << V << " L " << L << " edr " << edr;
        EXPECT_LT(s.sd, 0.12) << "V " << V << " L " << L << " edr " << edr;
        EXPECT_EQ(e.windows.size(), 120u);
        EXPECT_NEAR(e.median_edr_m23_per_s / edr, 1.0, 0.04);
      }
    }
  }
}

TEST(EdrFromAcceleration, RecoversTheEdrOfTheWindThroughTheModel) {
  // dn at the c.g. and aft station simulated by models 1 and 4 from a known-EDR wind, then the
  // estimate through the same model: the spectral division is exact for a modelled record, so the
  // same tolerance as from the wind.
  const double h = 0.02;
  const FlightPoint p = resolve(boeing_757_200(), "R240-09");
  for (const ModelSpec& spec : {ModelSpec::make(1), ModelSpec::make(4, 20)}) {
    const DiscreteModel m = discretize(p, spec, h);
    for (double d : {0.0, -52.89}) {
      for (double edr : {0.15, 0.5}) {
        const std::vector<double> w =
            von_karman_record(edr, 2500, p.true_airspeed_ftps, h, 1200, 5);
        const std::vector<double> dn = simulate(m, w, std::vector<double>{d})[0];
        const EdrEstimate e =
            edr_from_acceleration(dn, h, 0, p.true_airspeed_ftps, m, d, point_sampled());
        const Stats s = ratio_stats(e, edr);
        EXPECT_EQ(e.method, "acceleration");
        EXPECT_NEAR(s.mean, 1.0, 0.03) << spec.label() << " d " << d << " edr " << edr;
        EXPECT_LT(s.sd, 0.12);
      }
    }
  }
}

TEST(Edr, RefusesShortRecordsAndEmptyBands) {
  const std::vector<double> w(100, 0.0);
  EXPECT_THROW(edr_from_wind(w, 0.02, 0, 700), InputError);  // 2 s < one 10 s window
  const std::vector<double> long_w = von_karman_record(0.3, 2500, 700, 0.5, 600, 1);
  EXPECT_THROW(edr_from_wind(long_w, 0.5, 0, 700), InputError);  // Nyquist 1 Hz: band below 8
  std::vector<double> nan_w(1000, 0.0);
  nan_w[500] = std::nan("");
  EXPECT_THROW(edr_from_wind(nan_w, 0.02, 0, 700), InputError);
  EdrOptions o;
  o.window_s = 0.5;
  EXPECT_THROW(edr_from_wind(long_w, 0.02, 0, 700, o), InputError);
}

}  // namespace
}  // namespace gustload

namespace gustload {
namespace {

// The accuracy table of docs/turbulence.md: bias (mean ratio - 1) and scatter (sd of the ratio) of
// one window's EDR, per window length, method, noise and EDR, pooled over L_w = 1000, 2500, 5000
// ft and the conditions R233-04, R240-09, R191-06 (V = 606.6, 705.26, 771 ft/s), 600 s records.
// Printed for the docs; the assertions are the claims the docs make.
TEST(EdrAccuracy, BiasAndScatterPerWindowLength) {
  const double h = 0.02;
  const std::vector<double> windows = {5, 10, 30, 60};
  const std::vector<double> edrs = {0.1, 0.3, 0.6};
  const std::vector<std::string> conditions = {"R233-04", "R240-09", "R191-06"};
  const std::vector<double> scales = {1000, 2500, 5000};
  struct Case {
    std::string method;
    double noise;  // ft/s (wind) or g (acceleration)
    bool floor;    // EdrOptions::noise_floor
  };
  const std::vector<Case> cases = {{"wind", 0, false},
                                   {"wind", 0.5, false},
                                   {"wind", 2, false},
                                   {"acceleration", 0, false},
                                   {"acceleration", 0.005, false},
                                   {"acceleration", 0.02, false},
                                   {"wind", 0, true},
                                   {"wind", 2, true},
                                   {"acceleration", 0, true},
                                   {"acceleration", 0.02, true}};
  std::printf("| method | noise | floor fit | EDR |");
  for (double T : windows) std::printf(" T = %g s: bias | scatter |", T);
  std::printf("\n|---|---|---|---|");
  for (std::size_t i = 0; i < windows.size(); ++i) std::printf("---|---|");
  std::printf("\n");
  const ModelSpec spec = ModelSpec::make(4, 20);
  // The records: one per EDR, condition and scale (27 of 600 s), shared by every case and window.
  struct Record {
    double edr, V;
    DiscreteModel model;
    std::vector<double> wind, dn;
  };
  std::vector<Record> records;
  std::uint64_t seed = 100;
  for (double edr : edrs) {
    for (const std::string& cond : conditions) {
      const FlightPoint p = resolve(boeing_757_200(), cond);
      const DiscreteModel m = discretize(p, spec, h);
      for (double L : scales) {
        Record r{edr,
                 p.true_airspeed_ftps,
                 m,
                 von_karman_record(edr, L, p.true_airspeed_ftps, h, 600, ++seed),
                 {}};
        r.dn = simulate(m, r.wind, std::vector<double>{0.0})[0];
        records.push_back(std::move(r));
      }
    }
  }
  for (const Case& c : cases) {
    for (double edr : edrs) {
      std::vector<Stats> cells;
      for (double T : windows) {
        std::vector<double> ratios;
        std::uint64_t noise_seed = 5000;
        for (const Record& r : records) {
          if (r.edr != edr) continue;
          EdrOptions o = point_sampled();
          o.window_s = T;
          o.noise_floor = c.floor;
          std::vector<double> x = c.method == "wind" ? r.wind : r.dn;
          add_noise(x, c.noise, ++noise_seed);
          const EdrEstimate e = c.method == "wind"
                                    ? edr_from_wind(x, h, 0, r.V, o)
                                    : edr_from_acceleration(x, h, 0, r.V, r.model, 0.0, o);
          for (const auto& w : e.windows) {
            ASSERT_TRUE(std::isfinite(w.edr_m23_per_s) && w.edr_m23_per_s > 0);
            ratios.push_back(w.edr_m23_per_s / edr);
          }
        }
        Stats s;
        s.n = ratios.size();
        for (double v : ratios) s.mean += v;
        s.mean /= static_cast<double>(s.n);
        for (double v : ratios) s.sd += (v - s.mean) * (v - s.mean);
        s.sd = std::sqrt(s.sd / static_cast<double>(s.n - 1));
        cells.push_back(s);
      }
      std::printf("| %s | %g %s | %s | %g |", c.method.c_str(), c.noise,
                  c.method == "wind" ? "ft/s" : "g", c.floor ? "yes" : "no", edr);
      for (const Stats& s : cells)
        std::printf(" %+.1f %% | %.1f %% |", 100 * (s.mean - 1), 100 * s.sd);
      std::printf("\n");
      if (c.floor && c.noise > 0 && edr <= 0.3) {
        // The floor fit removes most of the noise bias that the plain fit has (+13 % to +119 %
        // here): within 6 % for windows of 30 s and more.
        EXPECT_NEAR(cells[2].mean, 1.0, 0.06) << c.method << " edr " << edr;
        EXPECT_NEAR(cells[3].mean, 1.0, 0.06) << c.method << " edr " << edr;
      }
      if (c.noise == 0 && !c.floor) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
          // Noise-free: unbiased to within 2 % plus 4 standard errors of the pooled mean.
          const double se = cells[i].sd / std::sqrt(static_cast<double>(cells[i].n));
          EXPECT_NEAR(cells[i].mean, 1.0, 0.02 + 4 * se)
              << c.method << " edr " << edr << " T " << windows[i];
        }
        // Scatter falls like 1/sqrt(T) (the band's ordinates grow with T): 60 s vs 5 s is
        // sqrt(12) = 3.5 times smaller, within 30 %.
        EXPECT_NEAR(cells[0].sd / cells[3].sd, std::sqrt(12.0), 0.3 * std::sqrt(12.0));
      }
    }
  }
}

}  // namespace
}  // namespace gustload
