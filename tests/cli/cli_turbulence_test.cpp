// gustload cabin, hazard and edr end to end: JSON shapes, values against other commands' outputs
// (simulate) or known inputs (an EDR-specified wind), and clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"

namespace gustload {
namespace {

using testing::read_file;
using testing::run_cli;
using testing::temp_path;
using testing::write_temp;
using Json = nlohmann::json;

const std::string kTurbulence =
    " --condition R240-09 --wind vonkarman:edr=0.3,L=2500 --duration 60 --seed 4 ";

TEST(CliCabin, EnvelopeEndsAreTheSimulatedExtremesAtThoseStations) {
  const auto cabin =
      run_cli("cabin --model 1 --model 4 --lag 20 --step-ft 10 --format json" + kTurbulence);
  ASSERT_EQ(cabin.exit_code, 0) << cabin.err;
  const Json c = Json::parse(cabin.out);
  ASSERT_EQ(c["rows"].size(), 2u);
  const auto sim = run_cli(
      "simulate --model 1 --model 4 --lag 20 --station aft --station fwd "
      "--format json" +
      kTurbulence);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const Json s = Json::parse(sim.out);
  for (std::size_t m = 0; m < 2; ++m) {
    const Json& stations = c["rows"][m]["stations"];
    // Default grid: the most aft (-52.89) to the most forward (+65.21) named station.
    EXPECT_EQ(stations.front()["station_ft"], -52.89);
    EXPECT_EQ(stations.back()["station_ft"], 65.21);
    for (std::size_t i = 1; i < stations.size(); ++i) {
      EXPECT_LT(stations[i - 1]["station_ft"].get<double>(),
                stations[i]["station_ft"].get<double>());
    }
    for (std::size_t end = 0; end < 2; ++end) {
      const auto dn = s["series"][2 * m + end]["dn_g"].get<std::vector<double>>();
      const Json& st = end == 0 ? stations.front() : stations.back();
      const double mx = *std::max_element(dn.begin(), dn.end());
      const double mn = *std::min_element(dn.begin(), dn.end());
      EXPECT_NEAR(st["dn_max_g"].get<double>(), mx, 1e-14);
      EXPECT_NEAR(st["dn_min_g"].get<double>(), mn, 1e-14);
      double sum = 0;
      for (double v : dn) sum += v * v;
      EXPECT_NEAR(st["rms_g"].get<double>(), std::sqrt(sum / dn.size()), 1e-12);
    }
    EXPECT_EQ(c["rows"][m]["rms_quadratic_g2"].size(), 3u);
  }
  EXPECT_EQ(c["rows"][0]["lag_per_s"], nullptr);
  EXPECT_EQ(c["rows"][1]["lag_per_s"], 20);
  // Text: every number with its unit in the header.
  const auto text = run_cli("cabin --model 1 --step-ft 20" + kTurbulence);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("station [ft]"), std::string::npos);
  EXPECT_NE(text.out.find("rms(d)^2 = "), std::string::npos);
}

TEST(CliCabin, BadGridsAreRefused) {
  auto r = run_cli("cabin --model 1 --from 10 --to -10" + kTurbulence);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("must lie forward of the first, 10 ft"), std::string::npos) << r.err;
  r = run_cli("cabin --model 1 --step-ft 0" + kTurbulence);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("station step"), std::string::npos) << r.err;
}

TEST(CliHazard, RowsAndRollingRmsAgreeAndThresholdsClassify) {
  const auto r = run_cli(
      "hazard --model 4 --lag 20 --station fwd --station aft --window-s 5 "
      "--thresholds light=0.05,moderate=0.1,severe=0.2 --format json" +
      kTurbulence);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["window_s"], 5.0);
  ASSERT_EQ(j["rows"].size(), 2u);
  ASSERT_EQ(j["rolling_rms_g"].size(), 2u);
  const std::size_t n = j["t_s"].size();
  for (std::size_t i = 0; i < 2; ++i) {
    const Json& series = j["rolling_rms_g"][i];
    ASSERT_EQ(series.size(), n);
    EXPECT_TRUE(series[248].is_null());  // 250 samples make the first full window
    EXPECT_FALSE(series[249].is_null());
    double best = 0;
    for (const auto& v : series) {
      if (!v.is_null()) best = std::max(best, v.get<double>());
    }
    const Json& row = j["rows"][i];
    EXPECT_EQ(row["rms_max_g"].get<double>(), best);
    const double rms = best;
    const std::string expected = rms >= 0.2    ? "severe"
                                 : rms >= 0.1  ? "moderate"
                                 : rms >= 0.05 ? "light"
                                               : "none";
    EXPECT_EQ(row["severity"], expected);
  }
  // Without --thresholds there is no severity at all.
  const auto plain = run_cli("hazard --model 1 --format json" + kTurbulence);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_FALSE(Json::parse(plain.out)["rows"][0].contains("severity"));
  const auto bad = run_cli("hazard --model 1 --thresholds light=0.2,moderate=0.1" + kTurbulence);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("increasing order"), std::string::npos) << bad.err;
}

TEST(CliHazard, AWindowLongerThanTheRecordDefinesOnlyThePeak) {
  // 60 s of wind, a 100 s window: no full window, so no rms, no time of it and no window extremes
  // (null in JSON, "-" in the table: never NaN and never a 0 s time); the peak over the record is
  // still defined.
  const std::string options = "hazard --model 1 --window-s 100" + kTurbulence;
  const auto j = run_cli(options + " --format json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const Json row = Json::parse(j.out)["rows"][0];
  for (const char* key : {"rms_max_g", "t_rms_max_s", "window_max_g", "window_min_g"})
    EXPECT_TRUE(row[key].is_null()) << key;
  EXPECT_GT(row["peak_abs_g"].get<double>(), 0.0);
  const auto text = run_cli(options);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_EQ(text.out.find("nan"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("cg 0            -            -            -            -"),
            std::string::npos)
      << text.out;
}

TEST(CliHazard, CabinModeNamesTheWorstZoneAtAnEnd) {
  const auto r = run_cli("hazard --model 1 --model 4 --lag 20 --cabin --step-ft 5 --format json" +
                         kTurbulence);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["worst"].size(), 2u);
  for (const Json& w : j["worst"]) {
    const double d = w["station_ft"].get<double>();
    EXPECT_TRUE(d == -52.89 || d == 65.21) << d;
    double best = 0;
    for (const Json& row : j["rows"]) {
      if (row["model"] == w["model"]) best = std::max(best, row["rms_max_g"].get<double>());
    }
    EXPECT_EQ(w["rms_max_g"].get<double>(), best);
  }
  EXPECT_FALSE(j.contains("rolling_rms_g"));
  auto both = run_cli("hazard --model 1 --cabin --station fwd" + kTurbulence);
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("exclude each other"), std::string::npos) << both.err;
  both = run_cli("hazard --model 1 --from -10 --to 10" + kTurbulence);
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.err.find("add --cabin"), std::string::npos) << both.err;
}

TEST(CliEdr, RecoversTheEdrOfASpecifiedWind) {
  // 600 s of EDR 0.3: 60 windows of 10 s, one window's scatter ~7 % (docs/turbulence.md), so the
  // median is within ~1.2 % (one standard error); 5 % is four of them plus the < 1 % bias.
  const auto r = run_cli(
      "edr --condition R240-09 --wind vonkarman:edr=0.3,L=2500 --duration 600 --seed 4 "
      "--format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Json j = Json::parse(r.out);
  EXPECT_EQ(j["method"], "wind");
  EXPECT_EQ(j["windows"].size(), 60u);
  EXPECT_NEAR(j["median_edr_m23_per_s"].get<double>(), 0.3, 0.015);
  EXPECT_NEAR(j["mean_edr_m23_per_s"].get<double>(), 0.3, 0.015);
  EXPECT_GE(j["peak_edr_m23_per_s"].get<double>(), j["median_edr_m23_per_s"].get<double>());
  EXPECT_EQ(j["icao_category"], "moderate");  // a peak of ~0.35-0.4 is moderate (0.20-0.45)
  EXPECT_EQ(j["windows"][0]["t_start_s"], 0.0);
  EXPECT_NEAR(j["windows"][0]["t_end_s"].get<double>(), 9.98, 1e-9);
}

TEST(CliEdr, FromTheExampleRecordsBothWays) {
  // examples/synthetic: von Karman sigma_w = 8 ft/s, L_w = 1750 ft, i.e. EDR = 0.2685 (edr.hpp);
  // 60 s, so 6 windows (one window's scatter ~7 %: the mean within ~3 %). The accelerometer
  // record adds an unmodelled 12 rad/s mode and 0.01 g of noise (its README), both of which raise
  // the estimate through the model: only a plausibility band is asserted there.
  const std::string ex = GUSTLOAD_SOURCE_DIR "/examples/synthetic/";
  const auto w = run_cli("edr --condition R240-09 --wind file:" + ex + "wind.csv --format json");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const Json jw = Json::parse(w.out);
  EXPECT_EQ(jw["windows"].size(), 6u);
  EXPECT_NEAR(jw["mean_edr_m23_per_s"].get<double>(), 0.2685, 0.03);
  const auto a = run_cli("edr --condition R240-09 --flight " + ex +
                         "flight.csv --channel cg=nz_cg --model 4 --lag 20 --format json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Json ja = Json::parse(a.out);
  EXPECT_EQ(ja["method"], "acceleration");
  EXPECT_EQ(ja["windows"].size(), 6u);
  EXPECT_GT(ja["mean_edr_m23_per_s"].get<double>(), 0.2);
  EXPECT_LT(ja["mean_edr_m23_per_s"].get<double>(), 0.6);
  const auto text = run_cli("edr --condition R240-09 --wind file:" + ex + "wind.csv");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("EDR [m^(2/3)/s]"), std::string::npos);
  EXPECT_NE(text.out.find("ICAO Annex 3 category of the peak"), std::string::npos);
}

TEST(CliEdr, RefusesAmbiguousOrIncompleteInputs) {
  auto r = run_cli("edr --condition R240-09");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("either --wind"), std::string::npos) << r.err;
  const std::string ex = GUSTLOAD_SOURCE_DIR "/examples/synthetic/";
  r = run_cli("edr --wind file:" + ex + "wind.csv --flight " + ex +
              "flight.csv --channel cg=nz_cg");
  EXPECT_EQ(r.exit_code, 1);
  r = run_cli("edr --flight " + ex + "flight.csv --channel cg=nz_cg");
  EXPECT_EQ(r.exit_code, 1);  // no model
  EXPECT_NE(r.err.find("one model"), std::string::npos) << r.err;
  r = run_cli("edr --wind vonkarman:edr=0.3,L=2500 --window-s 0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("EDR window"), std::string::npos) << r.err;
  r = run_cli("edr --wind vonkarman:edr=0.3,L=2500 --duration 5");  // shorter than a window
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("shorter than one window"), std::string::npos) << r.err;
  r = run_cli("wind vonkarman:edr=0.3,sigma=2,L=2500");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
}

TEST(CliEdr, FitsTheRecordsOwnSamplingAndPrintsIt) {
  // A band-limited spec says so: fitted anti-aliased (its own), 600 s, the mean within 5 % (as
  // RecoversTheEdrOfASpecifiedWind); forced to the point model it reads low by the folded power
  // it expects (-6 % measured at R240-09, docs/turbulence.md): below the truth by 3 % at least.
  const std::string spec =
      " --condition R240-09 --wind vonkarman:edr=0.3,L=2500,sampling=anti-aliased --duration 600 "
      "--seed 4 ";
  const auto own = run_cli("edr --format json" + spec);
  ASSERT_EQ(own.exit_code, 0) << own.err;
  const Json j = Json::parse(own.out);
  EXPECT_EQ(j["sampling"], "anti-aliased");
  EXPECT_NEAR(j["mean_edr_m23_per_s"].get<double>(), 0.3, 0.015);
  const auto point = run_cli("edr --format json --sampling point" + spec);
  ASSERT_EQ(point.exit_code, 0) << point.err;
  const Json p = Json::parse(point.out);
  EXPECT_EQ(p["sampling"], "point");
  EXPECT_LT(p["mean_edr_m23_per_s"].get<double>(), 0.97 * j["mean_edr_m23_per_s"].get<double>());
  const auto text = run_cli("edr --sampling point --filter butterworth:4,30" + spec);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("# sampling model: point, butterworth:4,30 (set by the options; the "
                          "record says 'anti-aliased'"),
            std::string::npos)
      << text.out;
}

TEST(CliEdr, ReadsTheSamplingDirectiveOfAFileAndRefusesATypo) {
  // gustload wind writes the directive; edr reads it back (the default would be anti-aliased).
  const std::string w = temp_path("sampled_wind.csv");
  const auto made = run_cli(
      "wind vonkarman:edr=0.3,L=2500 --condition R240-09 --duration 60 "
      "--out " +
      w);
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_NE(read_file(w).find("\n# sampling: point\n"), std::string::npos);
  const auto r = run_cli("edr --condition R240-09 --wind file:" + w);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("# sampling model: point (the record's;"), std::string::npos) << r.out;
  const auto d = run_cli("edr --condition R240-09 --format json --wind file:" +
                         write_temp(
                             "no_directive.csv", "t [s],wg [ft/s]\n" + [] {
                               std::string rows;
                               for (int k = 0; k < 1000; ++k)
                                 rows +=
                                     std::to_string(k * 0.02) + "," + std::to_string(k % 7) + "\n";
                               return rows;
                             }()));
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_EQ(Json::parse(d.out)["sampling"], "anti-aliased");  // the default
  const std::string typo =
      write_temp("typo_sampling.csv", "# sampling: anti-alaised\nt [s],wg [ft/s]\n0,1\n0.02,2\n");
  auto bad = run_cli("edr --condition R240-09 --wind file:" + typo);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(typo + ", line 1, directive 'sampling: anti-alaised': sampling "
                                "'anti-alaised': expected 'point' or 'anti-aliased'"),
            std::string::npos)
      << bad.err;
  const std::string key =
      write_temp("typo_key.csv", "# samplng: point\nt [s],wg [ft/s]\n0,1\n0.02,2\n");
  bad = run_cli("edr --condition R240-09 --wind file:" + key);
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find(key + ", line 1: directive 'samplng: point': did you mean 'sampling'?"),
            std::string::npos)
      << bad.err;
  bad = run_cli("edr --condition R240-09 --wind file:" + w + " --sampling pointy");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("--sampling"), std::string::npos) << bad.err;
  bad = run_cli("edr --condition R240-09 --wind file:" + w +
                " --sampling anti-aliased --filter butterworth:4,30");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("not below the Nyquist frequency 25 Hz"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace gustload
