// `gustload exceedance` end to end: the JSON keys of issue 24 with the library's counts, a
// measured channel read as validate reads it, the text and CSV tables, the figure, and refusals.
#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/model/aircraft.hpp"
#include "test_support.hpp"

namespace gustload {
namespace {

using testing::CliResult;
using testing::run_cli;

const std::string kExample = std::string(GUSTLOAD_SOURCE_DIR) + "/examples/synthetic/";

TEST(CliExceedance, JsonHasTheIssuesKeysAndTheLibrarysCounts) {
  const CliResult r = run_cli(
      "--format json exceedance --condition R191-06 --model 1 --model 4 --lag 20 --station cg "
      "--synthetic 3 --duration 60 --levels-g 0,0.05,0.1 --no-progress");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 2u);
  ExceedanceRequest q;
  q.batch.condition = "R191-06";
  q.batch.models = {ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  q.batch.stations = {"cg"};
  q.batch.synthetic = 3;
  q.batch.duration_s = 60;
  q.levels_g = {0, 0.05, 0.1};
  const ExceedanceResult lib = exceedance(boeing_757_200(), q);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& row = j["rows"][k];
    for (const char* key : {"model", "lag_per_s", "station_ft", "duration_s", "levels_g",
                            "up_crossings", "down_crossings", "up_per_hour", "down_per_hour",
                            "sigma_g", "n0_hz", "rice_up_per_hour"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
    const LevelCrossings& c = lib.rows[k].counts;
    EXPECT_EQ(row["up_crossings"].get<std::vector<std::uint64_t>>(), c.up);
    EXPECT_EQ(row["down_crossings"].get<std::vector<std::uint64_t>>(), c.down);
    EXPECT_EQ(row["duration_s"].get<double>(), 3 * 60.0);  // 3 x 3000 intervals of 0.02 s
    EXPECT_EQ(row["sigma_g"].get<double>(), *lib.rows[k].sigma_g);
    EXPECT_EQ(row["rice_up_per_hour"].size(), 3u);
    EXPECT_TRUE(row["positive_peaks"].is_null());  // --count crossings
  }
  EXPECT_EQ(j["rows"][1]["lag_per_s"].get<double>(), 20.0);
}

TEST(CliExceedance, MeasuredChannelsAreCountedAsValidateReadsThem) {
  // The example record is total load factor, positive up: the counts are of dn = -(n - 1)
  // (incremental, positive down), as read_flight_data gives it.
  const CliResult r = run_cli("--format json exceedance --condition R240-09 --flight " + kExample +
                              "flight.csv --channel fwd=nz_fwd --levels-g 0,0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  const auto& row = j["rows"][0];
  EXPECT_TRUE(row["model"].is_null());
  EXPECT_EQ(row["channel"], "nz_fwd");
  EXPECT_TRUE(row["rice_up_per_hour"].is_null());
  const Aircraft a = boeing_757_200();
  const std::string path = kExample + "flight.csv";
  FlightDataOptions o;
  o.dt_s = flight_sample_interval(path);
  const FlightRecord f = read_flight_data(path, parse_channels(a, {"fwd=nz_fwd"}), o);
  const LevelCrossings c = count_level_crossings(f.dn_g[0], f.dt_s, {0, 0.1});
  EXPECT_EQ(row["up_crossings"].get<std::vector<std::uint64_t>>(), c.up);
  EXPECT_EQ(row["down_crossings"].get<std::vector<std::uint64_t>>(), c.down);
  EXPECT_GT(c.up[1], 0u);
}

TEST(CliExceedance, TextAndCsvCarryUnitsAndPeaks) {
  const std::string args =
      "exceedance --model 1 --station cg --wind vonkarman:6,2500 --duration 30 --levels-g "
      "0,0.1 --count peaks --dead-band-g 0.01";
  const CliResult text = run_cli(args);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("[1/h]"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("peaks+"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("1 record(s)"), std::string::npos) << text.out;
  const CliResult csv = run_cli(args + " --csv");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_NE(csv.out.find("level [g],up,down,up [1/h]"), std::string::npos) << csv.out;
}

TEST(CliExceedance, PlotDrawsCountsAndRiceCurves) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string svg = testing::temp_path("exceedance.svg");
  const CliResult r = run_cli(
      "exceedance --model 1 --station cg --synthetic 1 --duration 600 --step-g 0.02 --plot " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("(2 curves)"), std::string::npos) << r.err;
  EXPECT_NE(testing::read_file(svg).find("<svg"), std::string::npos);
}

TEST(CliExceedance, BadRequestsAreRefusedByOption) {
  testing::expect_refused(run_cli("exceedance --model 1 --synthetic 1 --levels-g 0.1,0.05"), 1,
                          "--levels-g", "descending levels");
  testing::expect_refused(run_cli("exceedance --model 1 --synthetic 1 --levels-g 0.1,x"), 1,
                          "--levels-g: level 'x' is not a number", "a word");
  testing::expect_refused(run_cli("exceedance --synthetic 1"), 1, "--model", "no model");
  testing::expect_refused(run_cli("exceedance --model 1"), 1, "--model: no wind record",
                          "no record");
  testing::expect_refused(run_cli("exceedance --channel fwd=nz_fwd"), 1,
                          "--channel: needs --flight", "channel without flight");
  testing::expect_refused(run_cli("exceedance --model 1 --synthetic 1 --step-g -1"), 2, "--step-g",
                          "negative step");
}

}  // namespace
}  // namespace gustload
