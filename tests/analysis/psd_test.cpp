// The Welch PSD (wind/turbulence.hpp's welch_psd) and the PSDs of a study (analysis/psd.hpp):
// its degrees of freedom against Percival & Walden's closed forms, a synthetic von Karman wind
// against its sampled spectrum and its loads against |H|^2 times it, in variance and per octave
// band within the chi-square tolerance of the estimate; option errors. (The same estimate against
// scipy.signal.welch: python/tests/test_psd.py.)
#include "gustload/analysis/psd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gustload/analysis/batch_files.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/wind/turbulence.hpp"

namespace gustload {
namespace {

std::vector<double> white_noise(std::size_t n, std::uint64_t seed) {
  NormalGenerator normal(seed);
  std::vector<double> x(n);
  for (double& v : x) v = normal();
  return x;
}

TEST(WelchEstimate, DegreesOfFreedomAreThoseOfPercivalAndWalden) {
  const std::vector<double> x = white_noise(4096, 1);
  // Rectangular, disjoint segments: independent chi^2_2 periodograms, nu = 2 K exactly.
  WelchOptions o;
  o.segment = 256;
  o.overlap = 0;
  o.window = WelchWindow::rectangular;
  const PsdEstimate r = welch_psd(x, 0.1, o);
  EXPECT_EQ(r.segments, 16u);
  EXPECT_DOUBLE_EQ(r.degrees_of_freedom, 32);
  EXPECT_DOUBLE_EQ(r.bin_correlation, 1);
  EXPECT_DOUBLE_EQ(r.enbw_hz, 1 / (256 * 0.1));  // one bin
  // Hann at 50 %: nu = 36 K^2 / (19 K - 1) (Percival & Walden 1993, Eq. 292c: rho(N/2) = 1/6);
  // c = 35/18 and the ENBW 1.5 bins from the window's sums (3N/8, N/2, 35N/128).
  o.window = WelchWindow::hann;
  o.overlap = 0.5;
  const PsdEstimate h = welch_psd(x, 0.1, o);
  const double K = static_cast<double>(h.segments);
  EXPECT_EQ(h.segments, 31u);
  EXPECT_NEAR(h.degrees_of_freedom, 36 * K * K / (19 * K - 1), 1e-12 * K);
  EXPECT_NEAR(h.bin_correlation, 35.0 / 18, 1e-12);
  EXPECT_NEAR(h.enbw_hz, 1.5 / (256 * 0.1), 1e-12);
  EXPECT_EQ(h.overlap_samples, 128u);
  // The three-argument form is this one (the EDR's): bit for bit.
  const PsdEstimate d = welch_psd(x, 0.1, 256);
  EXPECT_EQ(d.psd, h.psd);
}

TEST(WelchEstimate, WhiteNoiseIntegratesToItsVarianceWithEveryWindowAndDetrending) {
  // Unit white noise at h: S = 2 h per Hz one-sided, the band (bins 1 .. N/2 - 1) holding
  // (N/2 - 1) / (N/2) of the variance. Tolerance: 4 standard errors of the band integral, from nu
  // and c (the header's chi-square law).
  const double h = 0.01;
  const std::vector<double> x = white_noise(1 << 16, 7);
  for (auto w :
       {WelchWindow::hann, WelchWindow::hamming, WelchWindow::blackman, WelchWindow::rectangular}) {
    for (auto d : {Detrend::none, Detrend::mean, Detrend::linear}) {
      WelchOptions o;
      o.segment = 512;
      o.window = w;
      o.detrend = d;
      const PsdEstimate e = welch_psd(x, h, o);
      double band = 0;
      for (double p : e.psd) band += p / (512 * h);
      const double bins = static_cast<double>(e.psd.size());
      const double expected = bins / 256;
      const double se = expected * std::sqrt(2 * e.bin_correlation / (e.degrees_of_freedom * bins));
      EXPECT_NEAR(band, expected, 4 * se) << welch_window_name(w) << " " << detrend_name(d);
    }
  }
}

// Per octave band [f, 2 f) from bin j0: the mean over its B bins of estimate / model, and its
// standard error sqrt(2 c / (nu B)) (chi^2_nu / nu per bin, the B bins' correlations summed at
// most c each: an upper bound).
struct OctaveRatio {
  double f_lo_hz, ratio, standard_error;
};
std::vector<OctaveRatio> octave_ratios(const PsdEstimate& e, const std::vector<double>& model,
                                       std::size_t j0) {
  std::vector<OctaveRatio> out;
  for (std::size_t lo = j0; lo < e.psd.size(); lo *= 2) {
    const std::size_t hi = std::min(2 * lo, e.psd.size());
    double sum = 0;
    for (std::size_t j = lo; j < hi; ++j) sum += e.psd[j] / model[j];
    const double B = static_cast<double>(hi - lo);
    out.push_back({e.frequency_hz[lo], sum / B,
                   std::sqrt(2 * e.bin_correlation / (e.degrees_of_freedom * B))});
  }
  return out;
}

// Bins 0 .. 2 (f_1 .. f_3) are left out: there the per-segment mean removal and the window's
// leakage of the record's lowest frequencies bias the estimate.
constexpr std::size_t kFirstBin = 3;

TEST(StudyPsd, VonKarmanWindAndLoadsMatchTheSampledSpectraInVarianceAndPerOctave) {
  const auto vk = TurbulenceSpec::make(TurbulenceForm::von_karman, 6.0, 2500.0);
  StudyRequest q;
  q.condition = "R191-06";
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  q.stations = {"cg", "fwd"};
  q.wind = WindSpec::parse("vonkarman:6,2500");
  q.dt_s = 0.02;
  q.duration_s = 0.02 * ((1 << 19) - 1);
  q.seed = 11;
  const StudyResult study = run_study(boeing_757_200(), q);
  PsdOptions o;
  o.segment_samples = 4096;
  const PsdResult r = study_psd(study, vk, o);
  ASSERT_EQ(r.series.size(), 5u);
  for (const PsdSeries& s : r.series) {
    const PsdEstimate& e = s.welch;
    ASSERT_EQ(e.psd.size(), 2047u);
    ASSERT_EQ(s.sampled.size(), e.psd.size());
    // Variance within the band from f_4: the estimate's integral against the sampled model's,
    // 4 standard errors of the integral (bins correlated at most c: sqrt(2 c / nu sum S^2)).
    const double df = 1 / (4096 * 0.02);
    double est = 0, model = 0, model2 = 0;
    for (std::size_t j = kFirstBin; j < e.psd.size(); ++j) {
      est += e.psd[j] * df;
      model += s.sampled[j] * df;
      model2 += s.sampled[j] * s.sampled[j] * df * df;
    }
    const double se = std::sqrt(2 * e.bin_correlation / e.degrees_of_freedom * model2);
    EXPECT_NEAR(est, model, 4 * se) << psd_series_kind_name(s.kind);
    std::printf("[measured] %s %s: band variance %.6g vs model %.6g (4 se %.3g); series %.6g\n",
                psd_series_kind_name(s.kind).c_str(), s.spec ? s.spec->label().c_str() : "w_g", est,
                model, 4 * se, s.variance);
    // Shape: every octave band's mean ratio within 4.5 of its standard errors (about 10 bands:
    // the worst expected near 2).
    for (const OctaveRatio& b : octave_ratios(e, s.sampled, kFirstBin)) {
      EXPECT_NEAR(b.ratio, 1, 4.5 * b.standard_error) << "octave from " << b.f_lo_hz << " Hz";
    }
    // The continuous spectrum (|H(jw)|^2 Phi) is not what the estimate converges to near Nyquist:
    // the sampled wind holds the aliased power (measured: the top octave, 12.5-25 Hz, +140 %;
    // 2.4-4.7 Hz already +4 to +6 %). Asserted: the top octave off by more than 10 standard errors.
    const auto cont = octave_ratios(e, s.continuous, kFirstBin);
    const auto samp = octave_ratios(e, s.sampled, kFirstBin);
    EXPECT_GT(std::abs(cont.back().ratio - 1), 10 * cont.back().standard_error);
    std::printf("[measured]   octave from Hz: estimate/sampled, estimate/continuous:");
    for (std::size_t b = 0; b < cont.size(); ++b) {
      std::printf(" %.3g: %.3f %.3f;", cont[b].f_lo_hz, samp[b].ratio, cont[b].ratio);
    }
    std::printf("\n");
  }
  // The loads' estimate over the wind's, per bin, is |H_d|^2 to the statistics of the loads'
  // own estimate: checked above through the sampled model; here the model itself: at f << 1/h the
  // continuous and sampled lines agree (the triangle hold's error O((w h)^2), the alias of a
  // f^(-5/3) tail small).
  for (std::size_t i = 1; i < r.series.size(); ++i) {
    const PsdSeries& s = r.series[i];
    EXPECT_NEAR(s.sampled[kFirstBin] / s.continuous[kFirstBin], 1, 1e-3);
  }
}

TEST(StudyPsd, OptionsOutsideTheirRangesNameTheOption) {
  const std::vector<double> x = white_noise(1000, 3);
  const auto message = [&](const PsdOptions& o) {
    try {
      psd(x, 0.02, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  PsdOptions o;
  o.segment_s = 30;  // 1500 samples of a record of 1000
  EXPECT_NE(message(o).find("segment_s: a segment of 1500 samples"), std::string::npos)
      << message(o);
  EXPECT_NE(message(o).find("longer than the record (1000 samples"), std::string::npos);
  o = {};
  o.segment_samples = 4;
  EXPECT_NE(message(o).find("segment_samples: a segment of 4 sample(s)"), std::string::npos)
      << message(o);
  o = {};
  o.overlap_percent = 100;
  EXPECT_NE(message(o).find("overlap_percent: Welch overlap = 100 % is out of range"),
            std::string::npos)
      << message(o);
  o = {};
  o.segment_s = -1;
  EXPECT_NE(message(o).find("segment_s: Welch segment = -1 s is out of range"), std::string::npos)
      << message(o);
  // Automatic: the largest power of two within an eighth of the record (1000 / 8 = 125 -> 64).
  EXPECT_EQ(welch_options(PsdOptions{}, 1000, 0.02).segment, 64u);
  std::vector<double> nan = x;
  nan[5] = std::nan("");
  EXPECT_THROW(psd(nan, 0.02, PsdOptions{}), InputError);
  EXPECT_THROW(parse_welch_window("kaiser"), InputError);
  EXPECT_EQ(parse_welch_window("boxcar"), WelchWindow::rectangular);
  EXPECT_EQ(parse_detrend("constant"), Detrend::mean);
  EXPECT_EQ(parse_frequency_unit("rad/s"), FrequencyUnit::rad_per_s);
}

TEST(StudyPsd, RadPerSecondKeepsTheVariance) {
  // omega = 2 pi f, density per rad/s = per Hz / (2 pi): sum P dw = sum P df.
  const double f = 3.5, p = 0.25;
  EXPECT_DOUBLE_EQ(frequency_in(FrequencyUnit::rad_per_s, f), 2 * M_PI * f);
  EXPECT_DOUBLE_EQ(
      density_in(FrequencyUnit::rad_per_s, p) * frequency_in(FrequencyUnit::rad_per_s, 1.0),
      p * 1.0);
  EXPECT_EQ(frequency_in(FrequencyUnit::hz, f), f);
  EXPECT_EQ(density_in(FrequencyUnit::hz, p), p);
}

TEST(Percentile, LinearInterpolationBetweenOrderStatistics) {
  // Hyndman & Fan type 7 by hand: v = (n - 1) p / 100 on the sorted values.
  const std::vector<double> x{4, 1, 3, 2};  // sorted 1 2 3 4
  EXPECT_EQ(percentile(x, 0), 1);
  EXPECT_EQ(percentile(x, 100), 4);
  EXPECT_EQ(percentile(x, 50), 2.5);           // v = 1.5
  EXPECT_NEAR(percentile(x, 90), 3.7, 1e-15);  // v = 2.7
  EXPECT_NEAR(percentile(x, 10), 1.3, 1e-15);  // v = 0.3
  EXPECT_EQ(percentile(std::vector<double>{5}, 37), 5);
  EXPECT_THROW(percentile(std::vector<double>{}, 50), InputError);
  EXPECT_THROW(percentile(x, 101), InputError);
  EXPECT_THROW(percentile(std::vector<double>{1, std::nan("")}, 50), InputError);
}

TEST(BatchSummary, PercentilesOfEachLoadAcrossRecordsWithTheMinimaReadDownward) {
  BatchFilesRequest q;
  q.condition = "R191-06";
  q.models = {ModelSpec::make(1)};
  q.stations = {"cg", "aft"};
  q.synthetic = 7;
  q.synthetic_wind = WindSpec::parse("vonkarman:6,2500");
  q.duration_s = 20;
  q.threads = 1;
  const BatchFilesResult r = batch_files(boeing_757_200(), q);
  BatchSummaryBuilder builder(r, {50, 90});
  builder.add(r);
  const BatchSummary s = builder.summary();
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(summary_column_label(s, 0), "p50");
  EXPECT_EQ(summary_column_label(s, 2), "max");
  for (const BatchSummaryRow& row : s.rows) {
    std::vector<double> peak, min, rms;
    for (std::size_t k = 0; k < r.records.size(); ++k) {
      peak.push_back(r.at(k, row.model, row.station).peak_abs_g());
      min.push_back(r.at(k, row.model, row.station).min_g);
      rms.push_back(r.at(k, row.model, row.station).rms_g);
    }
    EXPECT_EQ(row.records, 7u);
    EXPECT_EQ(row.peak_abs_g[1], percentile(peak, 90));
    EXPECT_EQ(row.min_g[1], percentile(min, 10));
    EXPECT_EQ(row.rms_g[0], percentile(rms, 50));
    EXPECT_EQ(row.peak_abs_g[2], *std::max_element(peak.begin(), peak.end()));
    EXPECT_EQ(row.min_g[2], *std::min_element(min.begin(), min.end()));
  }
  EXPECT_THROW(BatchSummaryBuilder(r, {50, 120}), InputError);
}

}  // namespace
}  // namespace gustload
