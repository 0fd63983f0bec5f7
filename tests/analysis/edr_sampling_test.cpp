// EDR and the record's sampling (edr.hpp, sampling.hpp): the text form of a sampling model, the
// refusals, and the recovery of a known EDR from records synthesised HERE, not by gustload's
// generator: von Karman turbulence of known EDR made in the frequency domain (Gaussian amplitudes,
// uniform phases) on a grid 16 times finer than the record and point-sampled from it, the same
// field Butterworth-filtered before sampling, and the same field band-limited at the record's
// Nyquist frequency. Each is estimated with the matching and the mismatched sampling model, from
// the wind and from the loads of model 4 (simulate), over 1310.72 s records (131 windows of 10 s).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <unsupported/Eigen/FFT>
#include <vector>

#include "gustload/analysis/edr.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/sampling.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/wind/turbulence.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Sampling, TextFormReadsBackAndRefusesTypos) {
  const Sampling s = parse_sampling("Anti-Aliased ,  Butterworth:4,10");
  EXPECT_EQ(s.kind, SamplingKind::anti_aliased);
  ASSERT_TRUE(s.filter.has_value());
  EXPECT_EQ(s.filter->order, 4);
  EXPECT_EQ(s.filter->corner_hz, 10);
  EXPECT_EQ(s.text(), "anti-aliased, butterworth:4,10");
  EXPECT_EQ(parse_sampling(s.text()).text(), s.text());
  EXPECT_EQ(parse_sampling("point").text(), "point");
  EXPECT_FALSE(parse_sampling_filter("none").has_value());
  // |G|^2 at the corner is 1/2, an octave above 1/(1 + 2^8) for order 4.
  EXPECT_DOUBLE_EQ(s.filter->gain2(10), 0.5);
  EXPECT_DOUBLE_EQ(s.filter->gain2(20), 1.0 / 257);
  for (const char* bad :
       {"pointy", "anti-aliased, butterworth:0,10", "point, butterworth:2.5,10",
        "point, butterworth:4,-1", "point, chebyshev:4,10", "point, butterworth:4"}) {
    EXPECT_THROW(parse_sampling(bad), InputError) << bad;
  }
  try {
    parse_sampling("pont", "w.csv, line 3: ");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("w.csv, line 3: sampling 'pont': expected 'point' or "
                                         "'anti-aliased'"),
              std::string::npos)
        << e.what();
  }
}

// ---- the records of this test's own synthesis ----

// One-sided von Karman spectrum of the frozen field flown at V, (ft/s)^2/Hz, written here from
// MIL-HDBK-1797's formula (turbulence.hpp's header) with the exact a, not through the library.
double von_karman_psd_hz(double sigma_ftps, double L_ft, double V, double f_hz) {
  const double a = std::tgamma(1.0 / 3) / (std::sqrt(kPi) * std::tgamma(5.0 / 6));
  const double u2 = std::pow(a * L_ft * 2 * kPi * f_hz / V, 2);
  return 2 * kPi / V * sigma_ftps * sigma_ftps * (L_ft / kPi) * (1 + (8.0 / 3) * u2) /
         std::pow(1 + u2, 11.0 / 6);
}

struct Records {
  std::vector<double> point;         // point samples of the field (aliased)
  std::vector<double> filtered;      // the field through the filter, then point-sampled
  std::vector<double> band_limited;  // the field cut at the record's Nyquist frequency
};

// n = 2^16 samples at h of one realization in three forms. The fine grid (h/16, 2^20 samples) is
// itself point samples of the continuous field: its spectrum is the continuous one folded at the
// fine rate F = 16/h (terms m = -4 .. 4 and the -5/3 integral of the rest; the fold at F changes
// the band's spectrum by ~5 % at its top, so it is not left out). Every 16th fine sample is then a
// point sample of the field. The coefficients z_j of frequency j / (n h) are shared: the filtered
// record has |G|^2 in every folded term, the band-limited one is the n-point synthesis of the
// unfolded spectrum below 1/(2h).
Records synthesise(double edr, double L_ft, double V, double h, std::uint64_t seed,
                   const ButterworthFilter& g) {
  constexpr std::size_t kFine = 16, n = std::size_t{1} << 16, nf = n * kFine;
  const double sigma = sigma_from_edr_ftps(edr, L_ft);
  const double df = 1 / (static_cast<double>(n) * h), F = static_cast<double>(kFine) / h;
  const auto folded = [&](double f, bool filter) {
    constexpr int K = 4;
    const auto term = [&](double x) {
      return von_karman_psd_hz(sigma, L_ft, V, x) * (filter ? g.gain2(x) : 1.0);
    };
    double s = term(f);
    for (int m = 1; m <= K; ++m) s += term(m * F + f) + term(m * F - f);
    return s + 2 * 1.5 * (K + 0.5) * term((K + 0.5) * F);  // the tail, ~ x^(-5/3)
  };
  NormalGenerator normal(seed);
  std::vector<std::complex<double>> z(nf / 2);
  for (auto& v : z) v = {normal(), normal()};
  std::vector<std::complex<double>> c(nf), cf(nf), cb(n), out;
  for (std::size_t j = 1; j < nf / 2; ++j) {
    const double f = static_cast<double>(j) * df;
    c[j] = std::sqrt(folded(f, false) * df) * z[j];
    cf[j] = std::sqrt(folded(f, true) * df) * z[j];
    if (j < n / 2) cb[j] = std::sqrt(von_karman_psd_hz(sigma, L_ft, V, f) * df) * z[j];
  }
  // x_k = Re sum_j c_j exp(-2 pi i j k / N): variance sum_j S(f_j) df, power S(f_j) df at f_j.
  Eigen::FFT<double> fft;
  Records r;
  fft.fwd(out, c);
  for (std::size_t k = 0; k < n; ++k) r.point.push_back(out[k * kFine].real());
  fft.fwd(out, cf);
  for (std::size_t k = 0; k < n; ++k) r.filtered.push_back(out[k * kFine].real());
  fft.fwd(out, cb);
  for (std::size_t k = 0; k < n; ++k) r.band_limited.push_back(out[k].real());
  return r;
}

struct Ratio {
  double mean = 0, sd = 0, se = 0;
};
Ratio ratio(const EdrEstimate& e, double truth) {
  Ratio r;
  const auto n = static_cast<double>(e.windows.size());
  for (const auto& w : e.windows) r.mean += w.edr_m23_per_s / truth / n;
  for (const auto& w : e.windows) r.sd += std::pow(w.edr_m23_per_s / truth - r.mean, 2) / (n - 1);
  r.sd = std::sqrt(r.sd);
  r.se = r.sd / std::sqrt(n);
  return r;
}

// The two conditions of the issue: light turbulence of a short scale, severe of a long one.
struct Condition {
  const char* name;
  double edr, L_ft;
  std::uint64_t seed;
};
constexpr Condition kConditions[] = {{"R240-09", 0.12, 1200, 271}, {"R191-06", 0.4, 5000, 272}};

// Printed for docs/turbulence.md ("records made outside gustload"); the assertions: the matching
// model within 3 % of the truth (5 standard errors and more of the 131-window mean), the
// mismatched one off by the folded power of the band (stated in the docs).
TEST(EdrSampling, TheMatchingModelRecoversTheEdrOfIndependentlySynthesisedRecords) {
  const double h = 0.02;
  const ButterworthFilter g{2, 12};  // 2nd order at 12 Hz: |G|^2 = 0.5-0.6 at the band's top
  const ModelSpec spec = ModelSpec::make(4, 20);
  std::printf(
      "| condition | EDR | L_w | record | model | wind: bias | scatter | SE | "
      "acceleration: bias | scatter | SE |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Condition& c : kConditions) {
    const FlightPoint p = resolve(boeing_757_200(), c.name);
    const double V = p.true_airspeed_ftps;
    const DiscreteModel m = discretize(p, spec, h);
    const Records r = synthesise(c.edr, c.L_ft, V, h, c.seed, g);
    struct Case {
      const char* record;
      const std::vector<double>* wind;
      Sampling model;
      bool matching;
      double low, high;  // the mismatched model's bias is within [low, high]
    };
    const Sampling point{SamplingKind::point, std::nullopt};
    const Sampling aa{SamplingKind::anti_aliased, std::nullopt};
    const Sampling point_g{SamplingKind::point, g};
    const Sampling aa_g{SamplingKind::anti_aliased, g};
    const std::vector<Case> cases = {
        {"point-sampled", &r.point, point, true, 0, 0},
        // The folded power the anti-aliased model does not expect reads as turbulence: high.
        {"point-sampled", &r.point, aa, false, 0.03, 0.12},
        {"band-limited", &r.band_limited, aa, true, 0, 0},
        // The case: the folded power the point model expects is missing: low.
        {"band-limited", &r.band_limited, point, false, -0.09, -0.03},
        {"filtered, point-sampled", &r.filtered, point_g, true, 0, 0},
        // Nearly nothing of the filtered field lies above the Nyquist frequency (|G|^2 < 0.009
        // there): the anti-aliased model with the filter fits it too.
        {"filtered, point-sampled", &r.filtered, aa_g, true, 0, 0},
        {"filtered, point-sampled", &r.filtered, aa, false, -0.12, -0.03},  // the filter ignored
    };
    for (const Case& k : cases) {
      EdrOptions o;
      o.sampling = k.model;
      const std::vector<double> dn = simulate(m, *k.wind, std::vector<double>{0.0})[0];
      const EdrEstimate ew = edr_from_wind(*k.wind, h, 0, V, o);
      const EdrEstimate ea = edr_from_acceleration(dn, h, 0, V, m, 0.0, o);
      ASSERT_EQ(ew.windows.size(), 131u);
      EXPECT_EQ(ew.sampling, k.model.text());
      const Ratio w = ratio(ew, c.edr), a = ratio(ea, c.edr);
      std::printf(
          "| %s | %g | %g ft | %s | %s | %+.1f %% | %.1f %% | %.1f %% | %+.1f %% | %.1f %% | "
          "%.1f %% |\n",
          c.name, c.edr, c.L_ft, k.record, k.model.text().c_str(), 100 * (w.mean - 1), 100 * w.sd,
          100 * w.se, 100 * (a.mean - 1), 100 * a.sd, 100 * a.se);
      const std::string what = std::string(c.name) + " " + k.record + " as " + k.model.text();
      // One window scatters by ~7 %: the mean of 131 has a standard error of ~0.6 %.
      EXPECT_LT(w.se, 0.008) << what;
      if (k.matching) {
        EXPECT_NEAR(w.mean, 1.0, 0.03) << what;
        EXPECT_NEAR(a.mean, 1.0, 0.03) << what;
      } else {
        EXPECT_GT(w.mean - 1, k.low) << what;
        EXPECT_LT(w.mean - 1, k.high) << what;
        EXPECT_GT(a.mean - 1, k.low) << what;
        EXPECT_LT(a.mean - 1, k.high) << what;
      }
    }
  }
}

TEST(EdrSampling, SynthesisOfTheLibraryMakesBothKinds) {
  // vonkarman:...,sampling=anti-aliased: the spectrum cut at the Nyquist frequency, read as such;
  // its sampled spectrum (sampled_psd) is the continuous one; the default stays point samples.
  const FlightPoint p = resolve(boeing_757_200(), "R240-09");
  const double V = p.true_airspeed_ftps, h = 0.02;
  WindContext wc;
  wc.true_airspeed_ftps = V;
  wc.duration_s = 1200;
  wc.seed = 9;
  const WindSeries bl = make_wind("vonkarman:edr=0.3,L=2500,sampling=anti-aliased", wc);
  const WindSeries pt = make_wind("vonkarman:edr=0.3,L=2500", wc);
  ASSERT_TRUE(bl.sampling && pt.sampling);
  EXPECT_EQ(bl.sampling->kind, SamplingKind::anti_aliased);
  EXPECT_EQ(pt.sampling->kind, SamplingKind::point);
  const TurbulenceSpec t =
      std::get<TurbulenceWind>(
          WindSpec::parse("vonkarman:sigma=6,L=2500,sampling=anti-aliased").kind)
          .turbulence;
  EXPECT_TRUE(t.band_limited);
  EXPECT_NEAR(sampled_psd(t, V, h, 10) / (2 * kPi * temporal_psd(t, 2 * kPi * 10, V)), 1, 1e-12);
  EdrOptions o;
  o.sampling = *bl.sampling;
  EXPECT_NEAR(ratio(edr_from_wind(bl.wg_ftps, h, 0, V, o), 0.3).mean, 1, 0.03);
  o.sampling = *pt.sampling;
  EXPECT_NEAR(ratio(edr_from_wind(pt.wg_ftps, h, 0, V, o), 0.3).mean, 1, 0.03);
  // The band-limited record lacks the power above 1/(2h): its variance is sigma^2 less that
  // (integral of the spectrum from 25 Hz: 2 % here, by the -5/3 law 3 C f^(-2/3) / 2).
  double var_bl = 0, var_pt = 0;
  for (double v : bl.wg_ftps) var_bl += v * v;
  for (double v : pt.wg_ftps) var_pt += v * v;
  EXPECT_LT(var_bl, var_pt);
  EXPECT_THROW(WindSpec::parse("vonkarman:edr=0.3,L=2500,sampling=filtered"), InputError);
  EXPECT_THROW(WindSpec::parse("vonkarman:edr=0.3,L=2500,sampling=point,sampling=point"),
               InputError);
}

TEST(EdrSampling, RefusesAnAntiAliasFilterAboveNyquistAndStopsTheBandAtItsCorner) {
  const std::vector<double> w = generate_turbulence(
      TurbulenceSpec::make(TurbulenceForm::von_karman, 6, 2500), 705, 0.02, 3000, 1);
  EdrOptions o;
  o.sampling = parse_sampling("anti-aliased, butterworth:4,30");  // above 25 Hz
  try {
    edr_from_wind(w, 0.02, 0, 705, o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not below the Nyquist frequency 25 Hz"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'point, butterworth:4,30'"), std::string::npos);
  }
  o.sampling = parse_sampling("point, butterworth:4,30");  // a filtered, point-sampled record
  EXPECT_NO_THROW(edr_from_wind(w, 0.02, 0, 705, o));
  o.sampling = parse_sampling("anti-aliased, butterworth:4,8");
  EXPECT_EQ(edr_from_wind(w, 0.02, 0, 705, o).band_high_hz, 8);
  o.sampling = parse_sampling("anti-aliased, butterworth:4,1");  // below the band (1.07 Hz)
  EXPECT_THROW(edr_from_wind(w, 0.02, 0, 705, o), InputError);
}

}  // namespace
}  // namespace gustload

namespace gustload {
namespace {

// docs/turbulence.md's table of both sampling models on gustload's own records of both kinds
// (vonkarman:...,sampling=point and sampling=anti-aliased): bias (mean ratio - 1) and scatter (sd
// of one window's ratio) per window length, EDR 0.3, pooled over L_w = 1000, 2500, 5000 ft and
// R233-04, R240-09, R191-06 (600 s each: 9 records a kind), from the wind and through model 4.
TEST(EdrAccuracy, BothSamplingModelsOnBothKindsOfRecord) {
  const double h = 0.02, edr = 0.3;
  const std::vector<double> windows = {5, 10, 30, 60};
  const ModelSpec spec = ModelSpec::make(4, 20);
  struct Record {
    bool band_limited;
    double V;
    DiscreteModel model;
    std::vector<double> wind, dn;
  };
  std::vector<Record> records;
  std::uint64_t seed = 700;
  for (bool band_limited : {false, true}) {
    for (const char* cond : {"R233-04", "R240-09", "R191-06"}) {
      const FlightPoint p = resolve(boeing_757_200(), cond);
      for (double L : {1000.0, 2500.0, 5000.0}) {
        TurbulenceSpec t =
            TurbulenceSpec::make(TurbulenceForm::von_karman, sigma_from_edr_ftps(edr, L), L);
        t.band_limited = band_limited;
        Record r{band_limited,
                 p.true_airspeed_ftps,
                 discretize(p, spec, h),
                 generate_turbulence(t, p.true_airspeed_ftps, h, 30000, ++seed),
                 {}};
        r.dn = simulate(r.model, r.wind, std::vector<double>{0.0})[0];
        records.push_back(std::move(r));
      }
    }
  }
  std::printf("| record | sampling model | method |");
  for (double T : windows) std::printf(" T = %g s: bias | scatter |", T);
  std::printf("\n|---|---|---|");
  for (std::size_t i = 0; i < windows.size(); ++i) std::printf("---|---|");
  std::printf("\n");
  for (bool band_limited : {false, true}) {
    for (SamplingKind kind : {SamplingKind::point, SamplingKind::anti_aliased}) {
      const bool matching = band_limited == (kind == SamplingKind::anti_aliased);
      for (const char* method : {"wind", "acceleration"}) {
        std::printf("| %s | %s | %s |", band_limited ? "band-limited" : "point-sampled",
                    kind == SamplingKind::point ? "point" : "anti-aliased", method);
        for (double T : windows) {
          EdrOptions o;
          o.window_s = T;
          o.sampling.kind = kind;
          std::vector<double> ratios;
          for (const Record& r : records) {
            if (r.band_limited != band_limited) continue;
            const EdrEstimate e = std::string(method) == "wind"
                                      ? edr_from_wind(r.wind, h, 0, r.V, o)
                                      : edr_from_acceleration(r.dn, h, 0, r.V, r.model, 0.0, o);
            for (const auto& w : e.windows) ratios.push_back(w.edr_m23_per_s / edr);
          }
          const auto n = static_cast<double>(ratios.size());
          double mean = 0, sd = 0;
          for (double v : ratios) mean += v / n;
          for (double v : ratios) sd += (v - mean) * (v - mean) / (n - 1);
          sd = std::sqrt(sd);
          std::printf(" %+.1f %% | %.1f %% |", 100 * (mean - 1), 100 * sd);
          const std::string what = std::string(method) + " T " + std::to_string(T);
          if (matching) {
            EXPECT_NEAR(mean, 1.0, 0.02 + 4 * sd / std::sqrt(n)) << what;  // as EdrAccuracy's
          } else if (band_limited) {
            EXPECT_LT(mean - 1, -0.03) << what;  // the folded power expected and missing
          } else {
            EXPECT_GT(mean - 1, 0.03) << what;  // the folded power not expected
          }
        }
        std::printf("\n");
      }
    }
  }
}

}  // namespace
}  // namespace gustload
