// `gustload psd` and `gustload batch --summary` end to end: the JSON's settings and arrays, the
// rad/s conversion (the Hz run's numbers, each frequency times 2 pi and each density over 2 pi),
// the CSV and the figure, measured channels, and errors naming the option.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"
#include "gustload/numerics/load_statistics.hpp"

namespace gustload {
namespace {

using testing::run_cli;
using Json = nlohmann::json;

const std::string kPsd =
    "psd --condition R191-06 --model 1 --model 4 --lag 20 --station cg --station fwd "
    "--wind vonkarman:6,2500 --duration 300 --seed 3 ";

TEST(CliPsd, JsonStatesTheSettingsAndRadPerSecondIsTheHzRunConverted) {
  const auto hz = run_cli("--format json " + kPsd + "--segment-s 20 --overlap 25 --window hamming");
  ASSERT_EQ(hz.exit_code, 0) << hz.err;
  const Json h = Json::parse(hz.out);
  EXPECT_EQ(h["frequency_unit"], "Hz");
  EXPECT_EQ(h["window"], "hamming");
  EXPECT_EQ(h["detrend"], "mean");
  EXPECT_EQ(h["overlap_percent"], 25);
  EXPECT_EQ(h["turbulence"]["form"], "von_karman");
  ASSERT_EQ(h["series"].size(), 5u);  // the wind, 2 models x 2 stations
  const Json& w = h["series"][0];
  EXPECT_EQ(w["kind"], "wind");
  EXPECT_EQ(w["segment_samples"], 1000);  // 20 s at h = 0.02 s
  EXPECT_EQ(w["overlap_samples"], 250);
  // K = floor((15001 - 1000) / 750) + 1 segments.
  EXPECT_EQ(w["segments"], 19);
  EXPECT_EQ(w["frequency_hz"].size(), 499u);
  EXPECT_DOUBLE_EQ(w["frequency_hz"][0].get<double>(), 1 / 20.0);
  EXPECT_EQ(h["series"][3]["lag_per_s"], 20);
  EXPECT_EQ(h["series"][3]["station"], "cg");
  EXPECT_EQ(h["series"][3]["psd_unit"], "(g)^2/Hz");
  EXPECT_EQ(h["series"][3]["model_sampled"].size(), 499u);
  const auto rad = run_cli("--format json " + kPsd +
                           "--segment-s 20 --overlap 25 --window hamming --frequency-unit rad/s");
  ASSERT_EQ(rad.exit_code, 0) << rad.err;
  const Json r = Json::parse(rad.out);
  EXPECT_EQ(r["frequency_unit"], "rad/s");
  for (std::size_t i = 0; i < 5; ++i) {
    const Json& a = h["series"][i];
    const Json& b = r["series"][i];
    EXPECT_EQ(b["psd_unit"],
              a["unit"].get<std::string>() == "g" ? "(g)^2/rad/s" : "(ft/s)^2/rad/s");
    double var_hz = 0, var_rad = 0;
    for (std::size_t j = 0; j < a["psd"].size(); ++j) {
      const double f = a["frequency_hz"][j], omega = b["frequency_rad_per_s"][j];
      EXPECT_NEAR(omega, 2 * M_PI * f, 1e-15 * omega);
      EXPECT_NEAR(b["psd"][j].get<double>(), a["psd"][j].get<double>() / (2 * M_PI),
                  1e-15 * a["psd"][j].get<double>());
      EXPECT_NEAR(b["model_sampled"][j].get<double>(),
                  a["model_sampled"][j].get<double>() / (2 * M_PI),
                  1e-15 * a["model_sampled"][j].get<double>());
      var_hz += a["psd"][j].get<double>() / 20.0;                // df = 1 / (N h)
      var_rad += b["psd"][j].get<double>() * (2 * M_PI / 20.0);  // d omega = 2 pi df
    }
    EXPECT_NEAR(var_rad, var_hz, 1e-13 * var_hz);  // the same variance either way
    EXPECT_NEAR(var_hz, a["band_variance"].get<double>(), 1e-12 * var_hz);
  }
}

TEST(CliPsd, TextCsvAndPlotOfAWindAndMeasuredChannels) {
  testing::TempDir dir;
  const std::string example = std::string(GUSTLOAD_SOURCE_DIR) + "/examples/synthetic/";
  const auto run = run_cli(
      "psd --condition R240-09 --model 1 --wind file:" + example + "wind.csv --flight " + example +
      "flight.csv --channel cg=nz_cg --segment-s 10 --csv " + dir.path("p.csv") + " --plot " +
      dir.path("p.svg") + " --plot-wind " + dir.path("w.svg") + " --out " + dir.path("p.txt"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::ifstream txt(dir.path("p.txt"));
  const std::string text((std::istreambuf_iterator<char>(txt)), {});
  EXPECT_NE(text.find("window hann, overlap 50 %, detrend mean"), std::string::npos) << text;
  EXPECT_NE(text.find("f [Hz]"), std::string::npos);
  EXPECT_NE(text.find("nz_cg cg"), std::string::npos);  // the measured channel's table
  EXPECT_EQ(text.find("/model"), std::string::npos);    // a file wind: no model spectrum
  std::ifstream csv(dir.path("p.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("# gustload psd:", 0), 0u);
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("series,kind,model,lag [1/s],station,d [ft],column,frequency [Hz]", 0), 0u);
  std::size_t measured = 0;
  while (std::getline(csv, line)) measured += line.find(",measured,") != std::string::npos;
  EXPECT_GT(measured, 100u);
  std::ifstream svg(dir.path("p.svg"));
  const std::string image((std::istreambuf_iterator<char>(svg)), {});
  EXPECT_NE(image.find("<svg"), std::string::npos);
  std::ifstream wind_svg(dir.path("w.svg"));
  const std::string wind_image((std::istreambuf_iterator<char>(wind_svg)), {});
  EXPECT_NE(wind_image.find("(ft/s)^2/Hz"), std::string::npos);
}

TEST(CliPsd, BadOptionsNameTheOption) {
  const auto expect_error = [](const std::string& args, const std::string& needle) {
    const auto r = run_cli(kPsd + args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
  };
  expect_error("--segment-s 400", "--segment-s: a segment of 20000 samples");
  expect_error("--segment-samples 4", "--segment-samples: a segment of 4 sample(s)");
  expect_error("--overlap 100", "--overlap");
  expect_error("--window kaiser", "--window: window 'kaiser' is not known");
  expect_error("--detrend cubic", "--detrend: detrend 'cubic' is not known");
  expect_error("--frequency-unit kHz", "--frequency-unit: frequency unit 'kHz'");
  expect_error("--segment-s 10 --segment-samples 100", "give one");
  expect_error("--channel cg=nz_cg", "--channel goes with --flight");
}

TEST(CliBatchSummary, PercentilesFollowTheRowsInCsvAndJson) {
  const std::string batch =
      "batch --condition R191-06 --model 1 --station cg --station aft --synthetic 9 --duration 20 "
      "--no-progress --summary --percentiles 50,95 ";
  const auto j = run_cli("--format json " + batch);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const Json d = Json::parse(j.out);
  ASSERT_EQ(d["records"].size(), 9u);
  const Json& s = d["summary"];
  EXPECT_EQ(s["columns"], Json({"p50", "p95", "max"}));
  ASSERT_EQ(s["rows"].size(), 2u);
  for (std::size_t l = 0; l < 2; ++l) {
    std::vector<double> peak, min;
    for (const Json& rec : d["records"]) {
      peak.push_back(rec["loads"][l]["peak_abs_g"]);
      min.push_back(rec["loads"][l]["min_g"]);
    }
    const Json& row = s["rows"][l];
    EXPECT_EQ(row["records"], 9);
    EXPECT_EQ(row["station"], l == 0 ? "cg" : "aft");
    // Values through the JSON's round trip: exactly the library's percentile of the rows.
    EXPECT_EQ(row["peak_abs_g"]["p95"].get<double>(), percentile(peak, 95));
    EXPECT_EQ(row["min_g"]["p95"].get<double>(), percentile(min, 5));
    EXPECT_EQ(row["peak_abs_g"]["max"].get<double>(), percentile(peak, 100));
    EXPECT_EQ(row["min_g"]["max"].get<double>(), percentile(min, 0));
  }
  const auto c = run_cli(batch);
  ASSERT_EQ(c.exit_code, 0) << c.err;
  std::stringstream lines(c.out);
  std::size_t rows = 0, summary = 0;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("p95,summary of 9 records,,1,,cg,0,", 0) == 0) ++summary;
    if (line.find(",summary of 9 records,") != std::string::npos) ++rows;
  }
  EXPECT_EQ(summary, 1u);
  EXPECT_EQ(rows, 6u);  // 2 stations x (p50, p95, max)
  const auto bad = run_cli("batch --condition R191-06 --model 1 --synthetic 2 --percentiles 50");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--percentiles: it goes with --summary"), std::string::npos) << bad.err;
  const auto out_of_range = run_cli(batch + "--percentiles 101");
  EXPECT_NE(out_of_range.exit_code, 0);
  EXPECT_NE(out_of_range.err.find("--percentiles"), std::string::npos) << out_of_range.err;
}

}  // namespace
}  // namespace gustload
