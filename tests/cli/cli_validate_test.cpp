// End to end through the gustload binary: wind, validate and fit-lag, on the SYNTHETIC example and
// on hand-written files, including every bad-input case with its message and exit code.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace {

const std::string kExample = std::string(GUSTLOAD_SOURCE_DIR) + "/examples/synthetic/";

struct CliRun {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) { return gustload::testing::read_file(path); }

// One directory per test process: ctest runs the tests of this file in parallel.
std::string process_temp() {
  static const gustload::testing::TempDir dir;
  return dir.root().string() + "/";
}

CliRun run(const std::string& args) {
  const gustload::testing::CliResult r = gustload::testing::run_cli(args);
  return {r.exit_code, r.out, r.err};
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = process_temp() + "gustload_cli_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

const std::string kExampleArgs =
    "--condition R240-09 --wind file:" + kExample + "wind.csv --flight " + kExample +
    "flight.csv --channel fwd=nz_fwd --channel cg=nz_cg --channel aft=nz_aft "
    "--window 20:30 --window 40:50";

TEST(CliWind, WritesSyntheticWindsAsCsv) {
  const std::string path = process_temp() + "gustload_cli_step.csv";
  const CliRun r = run("wind step:9.84@0.06 --dt 0.02 --duration 1 --out " + path);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(path);
  EXPECT_NE(text.find("t [s],wg [ft/s]\n0,0\n0.02,0\n0.04,0\n0.06,9.84\n"), std::string::npos)
      << text;
  EXPECT_NE(text.find("# wg positive: down"), std::string::npos);
}

TEST(CliWind, JsonTurbulenceHasTheRequestedSamples) {
  const CliRun r = run(
      "wind vonkarman:5,1750 --condition R240-09 --dt 0.05 --duration 10 --seed 3 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["wg_ftps"].size(), 201u);
  EXPECT_EQ(j["dt_s"], 0.05);
  EXPECT_EQ(j["true_airspeed_ftps"], 705.26);  // Table 1, R240-09
  EXPECT_EQ(j["wg_positive"], "down");
}

TEST(CliWind, BadSpecIsExitCode1) {
  const CliRun r = run("wind tornado:5");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("unknown kind 'tornado'"), std::string::npos) << r.err;
  EXPECT_EQ(run("wind").code, 2);  // missing SPEC: usage
}

TEST(CliValidate, TextTableIsLaidOutLikeTable4) {
  const CliRun r =
      run("validate " + kExampleArgs + " --model 1 --model 2 --model 3 --model 4 --lag 20");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Standard deviation of error difference, sigma(dn_model - dn_flight), g"),
            std::string::npos);
  EXPECT_NE(r.out.find("Fuselage station"), std::string::npos);
  EXPECT_NE(r.out.find("Model 4 L=20"), std::string::npos);
  // The window's times with h = 0.02 s's decimals (issue 25: docs/cli.md, Numbers a person reads).
  EXPECT_NE(r.out.find("R240-09 20.00-30.00 s (501 samples)"), std::string::npos) << r.out;
  for (const char* s : {"Forward (+65.21 ft)", "Center (+0.00 ft)", "Aft (-52.89 ft)"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  }
  EXPECT_NE(r.out.find("h = 0.02 s"), std::string::npos);  // --dt defaults to the record's interval
  EXPECT_NE(r.out.find("NOTE: SYNTHETIC data (wind and flight record)"), std::string::npos)
      << r.out;
}

TEST(CliValidate, JsonRowsHaveTheIssueKeysAndTheExpectedOrdering) {
  const CliRun r = run("validate " + kExampleArgs +
                       " --model 1 --model 2 --model 3 --model 4 --lag 20 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 4u * 3u * 2u);
  EXPECT_EQ(j["dt_s"], 0.02);
  EXPECT_EQ(j["synthetic_data"], true);
  for (const auto& row : j["rows"]) {
    for (const char* k : {"model", "lag_per_s", "station_ft", "window_s", "rms_g", "sigma_g",
                          "peak_g", "corr", "bias_g"}) {
      EXPECT_TRUE(row.contains(k)) << k;
    }
  }
  // Model 4 (L = 20, the generating lag of the SYNTHETIC data) has the smallest sigma in every
  // (station, window).
  for (const auto& row : j["rows"]) {
    if (row["model"] == 4) continue;
    for (const auto& best : j["rows"]) {
      if (best["model"] == 4 && best["station_ft"] == row["station_ft"] &&
          best["window_s"] == row["window_s"]) {
        EXPECT_LT(best["sigma_g"].get<double>(), row["sigma_g"].get<double>()) << row.dump();
        EXPECT_EQ(best["lag_per_s"], 20);
      }
    }
  }
  EXPECT_TRUE(j["rows"][0]["lag_per_s"].is_null());  // model 1 has no lag
  EXPECT_EQ(j["rows"][0]["window_s"], nlohmann::json::array({20, 30}));
}

TEST(CliFitLag, RecoversTheExampleLag) {
  const CliRun r = run("fit-lag " + kExampleArgs + " --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["metric"], "sigma");
  EXPECT_NEAR(j["lag_per_s"].get<double>(), 20.0, 2.0);  // true L = 20 1/s; 10 % stated tolerance
  EXPECT_GT(j["value_g"].get<double>(), 0.0);
  ASSERT_GE(j["curve"].size(), 51u);
  EXPECT_EQ(j["curve"][0].size(), 2u);
  const CliRun text = run("fit-lag " + kExampleArgs + " --metric rms");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("best L = 19."), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("L [1/s]"), std::string::npos);
}

TEST(CliValidate, HandWrittenFilesWithSiUnitsAndAnOffsetWork) {
  // Wind in x [m], wg [m/s] positive up; flight in m/s^2 with the recorder clock 10 s behind.
  std::string wind = "# wg positive: up\nx [m], wg [m/s]\n";
  std::string flight = "t [s], a_cg [m/s^2]\n";
  for (int k = 0; k <= 400; ++k) {
    const double t = k * 0.02;
    wind +=
        std::to_string(t * 705.26 * 0.3048) + ", " + std::to_string(-0.5 * std::sin(3 * t)) + "\n";
    flight += std::to_string(t - 10) + ", " + std::to_string(0.1 * std::sin(3 * t)) + "\n";
  }
  const auto w = write_temp("si_wind.csv", wind);
  const auto f = write_temp("si_flight.csv", flight);
  const CliRun r =
      run("validate --condition R240-09 --wind file:" + w + " --flight " + f +
          " --channel cg=a_cg --time-offset 10 --window -8:-3 --model 1 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["samples"], 251u);
  EXPECT_GT(j["rows"][0]["corr"].get<double>(), 0.5);  // a slow sine: model 1 follows it in phase
}

struct BadCase {
  const char* name;
  std::string args;
  int code;
  std::string message;
};

TEST(CliValidate, EveryBadInputHasAMessageAndExitCode) {
  const std::string good_wind = "--wind file:" + kExample + "wind.csv";
  const std::string good_flight = "--flight " + kExample + "flight.csv";
  const auto bad_wind = [&](const char* n, const std::string& body) {
    return "--condition R240-09 --wind file:" + write_temp(n, body) + " " + good_flight +
           " --channel cg=nz_cg --model 1";
  };
  const auto bad_flight = [&](const char* n, const std::string& body) {
    return "--condition R240-09 " + good_wind + " --flight " + write_temp(n, body) +
           " --channel cg=nz_cg --model 1";
  };
  const std::string base = "--condition R240-09 " + good_wind + " " + good_flight;
  const BadCase cases[] = {
      {"wind non-monotonic", bad_wind("w1.csv", "t [s], wg [ft/s]\n0, 1\n0.02, 1\n0.01, 1\n"), 1,
       "w1.csv, line 4, column 1 (t [s]): index 0.01 does not increase"},
      {"wind gap", bad_wind("w2.csv", "t [s], wg [ft/s]\n0, 1\n0.02, 1\n2.5, 1\n"), 1,
       "w2.csv, line 4, column 1 (t [s]): gap of 2.48 s since the previous row exceeds the gap "
       "limit of 1 s"},
      {"wind NaN", bad_wind("w3.csv", "t [s], wg [ft/s]\n0, 1\n0.02, nan\n"), 1,
       "w3.csv, line 3, column 2 (wg [ft/s]): 'nan' is not a finite number"},
      {"wind text", bad_wind("w4.csv", "t [s], wg [ft/s]\n0, 1\n0.02, gusty\n"), 1,
       "w4.csv, line 3, column 2 (wg [ft/s]): 'gusty' is not a number"},
      {"wind unit", bad_wind("w5.csv", "t [s], wg [ft]\n0, 1\n0.02, 1\n"), 1,
       "unit 'ft' not accepted for wg"},
      {"flight non-monotonic", bad_flight("f1.csv", "t [s], nz_cg [g]\n0, 0\n0.04, 0\n0.02, 0\n"),
       1, "f1.csv, line 4, column 1 (t [s]): time 0.02 s does not increase"},
      {"flight gap", bad_flight("f2.csv", "t [s], nz_cg [g]\n0, 0\n0.02, 0\n0.04, 0\n9, 0\n"), 1,
       "f2.csv, line 5, column 1 (t [s]): gap of 8.96 s"},
      {"flight NaN", bad_flight("f3.csv", "t [s], nz_cg [g]\n0, 0\n0.02, NaN\n0.04, 0\n"), 1,
       "f3.csv, line 3, column 2 (nz_cg [g]): 'NaN' is not a finite number"},
      {"flight text", bad_flight("f4.csv", "t [s], nz_cg [g]\n0, 0\n0.02, 0\n0.04, 1g\n"), 1,
       "f4.csv, line 4, column 2 (nz_cg [g]): '1g' is not a number"},
      {"flight missing column", bad_flight("f5.csv", "t [s], nz [g]\n0, 0\n0.02, 0\n"), 1,
       "no column named 'nz_cg'"},
      {"flight missing file",
       "--condition R240-09 " + good_wind +
           " --flight /nonexistent/a.csv --channel cg=nz_cg --model 1",
       1, "/nonexistent/a.csv: cannot open"},
      {"channel syntax", base + " --channel nz_cg --model 1", 1,
       "channel 'nz_cg': expected STATION=COLUMN"},
      {"unknown station", base + " --channel tail=nz_cg --model 1", 1, "tail"},
      {"window outside", base + " --channel cg=nz_cg --window 50:70 --model 1", 1,
       "window 50:70 s is outside the wind"},
      {"window syntax", base + " --channel cg=nz_cg --window 50 --model 1", 1,
       "expected START:END"},
      {"window reversed", base + " --channel cg=nz_cg --window 30:20 --model 1", 1,
       "END must be after START"},
      {"unknown condition",
       "--condition R999 " + good_wind + " " + good_flight + " --channel cg=nz_cg --model 1", 1,
       "R999"},
      {"model 4 without lag", base + " --channel cg=nz_cg --model 4", 1,
       "model 4 needs an aerodynamic lag"},
      // A command-line value outside its quantity's range is a usage error (exit 2).
      {"bad dt", base + " --channel cg=nz_cg --model 1 --dt -0.02", 2,
       "--dt: time step h = -0.02 s is out of range"},
      {"missing channel", base + " --model 1", 2, "--channel is required"},
      {"unwritable output", base + " --channel cg=nz_cg --model 1 --out /nonexistent/dir/t.txt", 1,
       "does not exist"},
  };
  for (const auto& c : cases) {
    const CliRun r = run("validate " + c.args);
    EXPECT_EQ(r.code, c.code) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name << ": " << r.out;
  }
  // fit-lag shares the inputs; its own options:
  const CliRun metric = run("fit-lag " + base + " --channel cg=nz_cg --metric mae");
  EXPECT_EQ(metric.code, 2);
  EXPECT_NE(metric.err.find("mae"), std::string::npos) << metric.err;
  const CliRun range = run("fit-lag " + base + " --channel cg=nz_cg --lag-max 5e5");
  EXPECT_EQ(range.code, 2);
  EXPECT_NE(range.err.find("--lag-max: aerodynamic lag L = 500000 1/s is out of range"),
            std::string::npos)
      << range.err;
  const CliRun gap = run("fit-lag --condition R240-09 --wind file:" +
                         write_temp("w6.csv", "t [s], wg [ft/s]\n0, 1\n3, 1\n") + " " +
                         good_flight + " --channel cg=nz_cg");
  EXPECT_EQ(gap.code, 1);
  EXPECT_NE(gap.err.find("w6.csv, line 3, column 1 (t [s]): gap of 3 s"), std::string::npos)
      << gap.err;
}

}  // namespace
