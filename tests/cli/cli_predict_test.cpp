// gustload predict end to end: JSON lines with the library's numbers (Predictor on the same scans),
// from a file and through a pipe on standard input (flushed per scan), a CSV file, the
// cabin, a user TOML aircraft, a broken line that the stream reads past (warned, exit 1 at the
// end), and refused options.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/io/scan_reader.hpp"
#include "gustload/model/aircraft.hpp"

namespace gustload {
namespace {

using testing::CliResult;
using testing::quoted;
using testing::run_cli;

// Scans of a smooth gust field every 0.5 s, 150 bins 20 ft apart; the first two give the grid,
// the rest leave it out.
std::string scan_lines(int scans, bool broken_line = false) {
  std::string out;
  for (int n = 0; n < scans; ++n) {
    nlohmann::json j;
    j["t_s"] = 0.5 * n;
    std::vector<double> r, w;
    for (int b = 0; b < 150; ++b) {
      r.push_back(20.0 * b);
      const double x = 705.26 * 0.5 * n + 20.0 * b;  // distance flown at R240-09's V
      w.push_back(10 * std::sin(x / 400) * std::exp(-std::pow((x - 3000) / 1500, 2)));
    }
    if (n < 2) j["range_ft"] = r;
    j["wg_ftps"] = w;
    out += j.dump() + "\n";
    if (broken_line && n == 3) out += "{\"t_s\": 9, \"wg_ftps\": [1, 2\n";
  }
  return out;
}

const char* const kArgs =
    " --condition R240-09 --model 1 --model 3 --model 4 --lag 20 --station fwd --station cg "
    "--station aft --window-s 2 --thresholds light=0.02,moderate=0.05 --noise-ftps 0.5";

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

// The library's forecasts of the same scans and request.
std::vector<Forecast> library_forecasts(const std::string& path) {
  ForecastRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(3), ModelSpec::make(4, 20)};
  q.stations = {"fwd", "cg", "aft"};
  q.window_s = 2;
  q.thresholds = SeverityThresholds::parse("light=0.02,moderate=0.05");
  q.noise_ftps = 0.5;
  Predictor p(boeing_757_200(), q);
  auto reader = open_scan_file(path);
  std::vector<Forecast> out;
  RadarScan s;
  while (reader->next(s)) out.push_back(p.update(s.t_s, s.range_ft, s.wg_ftps));
  return out;
}

void expect_same(const std::vector<nlohmann::json>& lines, const std::vector<Forecast>& lib) {
  ASSERT_EQ(lines.size(), lib.size());
  for (std::size_t n = 0; n < lib.size(); ++n) {
    const nlohmann::json& j = lines[n];
    EXPECT_EQ(j["t_s"].get<double>(), lib[n].t_s);
    EXPECT_EQ(j["horizon_s"].get<double>(), lib[n].horizon_s);
    ASSERT_EQ(j["rows"].size(), lib[n].rows.size());
    for (std::size_t r = 0; r < lib[n].rows.size(); ++r) {
      const ForecastRow& row = lib[n].rows[r];
      const nlohmann::json& jr = j["rows"][r];
      EXPECT_EQ(jr["model"], model_number(row.spec.kind));
      EXPECT_EQ(jr["station_ft"].get<double>(), row.station_ft);
      EXPECT_EQ(jr["peak_abs_g"].get<double>(), row.peak_abs_g);  // round-trip: bit for bit
      EXPECT_EQ(jr["lead_time_s"].get<double>(), row.lead_time_s);
      EXPECT_EQ(jr["sigma_noise_g"].get<double>(), row.sigma_noise_g);
      if (std::isnan(row.rms_max_g)) {
        EXPECT_TRUE(jr["rms_max_g"].is_null());
      } else {
        EXPECT_EQ(jr["rms_max_g"].get<double>(), row.rms_max_g);
      }
    }
    EXPECT_EQ(j["alerts"].size(), lib[n].alerts.size());
  }
}

TEST(CliPredict, JsonLinesFromAFileAreTheLibrarysForecasts) {
  const std::string scans = testing::write_temp("predict.jsonl", scan_lines(12));
  const CliResult r = run_cli("predict --scans " + quoted(scans) + kArgs + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = json_lines(r.out);
  expect_same(lines, library_forecasts(scans));
  EXPECT_GT(lines.back()["rows"][0]["sigma_noise_g"].get<double>(), 0);
  bool alerted = false;
  for (const auto& j : lines) alerted = alerted || !j["alerts"].empty();
  EXPECT_TRUE(alerted) << "the gust field should reach the light level";
}

TEST(CliPredict, StandardInputThroughAPipeGivesTheSameLines) {
  const std::string scans = testing::write_temp("pipe.jsonl", scan_lines(12));
  const testing::TempDir dir;
  const std::string out = dir.path("out"), err = dir.path("err");
  const std::string command = "cat " + quoted(scans) + " | " + quoted(GUSTLOAD_CLI) +
                              " predict --scans -" + kArgs + " --format json >" + quoted(out) +
                              " 2>" + quoted(err);
  ASSERT_EQ(std::system(command.c_str()), 0) << testing::read_file(err);
  expect_same(json_lines(testing::read_file(out)), library_forecasts(scans));
}

TEST(CliPredict, ABrokenLineIsWarnedTheStreamGoesOnAndTheRunFailsAtTheEnd) {
  const std::string scans = testing::write_temp("broken.jsonl", scan_lines(8, true));
  const CliResult r = run_cli("predict --scans " + quoted(scans) + kArgs + " --format json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(json_lines(r.out).size(), 8u) << "every good scan is forecast, after the bad line too";
  EXPECT_NE(r.err.find("line 5: not a JSON object"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line skipped, the stream goes on"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("8 forecast(s), 1 scan(s) skipped"), std::string::npos) << r.err;
}

TEST(CliPredict, ALateScanIsSkippedWithAWarning) {
  std::string text = scan_lines(4);
  text += "{\"t_s\": 0.75, \"wg_ftps\": " + nlohmann::json(std::vector<double>(150, 1.0)).dump() +
          "}\n";
  const std::string scans = testing::write_temp("late.jsonl", text);
  const CliResult r = run_cli("predict --scans " + quoted(scans) + kArgs);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("line 5: scan at t = 0.75 s: late"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("scan skipped"), std::string::npos) << r.err;
}

TEST(CliPredict, TextHasAHeaderAndOneLinePerScan) {
  const std::string scans = testing::write_temp("text.jsonl", scan_lines(6));
  const CliResult r = run_cli("predict --scans " + quoted(scans) + kArgs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 2u + 6u) << r.out;
  EXPECT_EQ(lines[0].rfind("# gustload predict: B757-200 R240-09", 0), 0u);
  EXPECT_NE(lines[1].find("peak|dn| [g]"), std::string::npos);
  EXPECT_NE(lines[1].find("sigma [g]"), std::string::npos);
  EXPECT_EQ(lines[2].find("0.00"), 6u) << lines[2];  // t of the first scan, 2 decimals of h
}

TEST(CliPredict, CsvScansTheCabinAndAUserAircraftRun) {
  // The same scans as CSV: the same forecasts as their JSON lines.
  std::string csv = "t [s],range [m],wg [m/s]\n";
  for (int n = 0; n < 3; ++n) {
    for (int b = 0; b < 50; ++b) {
      csv += fmt::format("{},{},{}\n", n * 0.5, 6.096 * b, 0.3048 * std::sin(b / 5.0 + n));
    }
  }
  const std::string path = testing::write_temp("scans.csv", csv);
  const CliResult a = run_cli("predict --scans " + quoted(path) + kArgs + " --format json");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  expect_same(json_lines(a.out), library_forecasts(path));
  const CliResult c = run_cli("predict --scans " + quoted(path) +
                              " --condition R240-09 --model 3 --cabin --format json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto cabin = json_lines(c.out);
  ASSERT_EQ(cabin.size(), 3u);
  ASSERT_EQ(cabin[0]["rows"].size(), 1u);
  const double worst = cabin[0]["rows"][0]["station_ft"];
  EXPECT_TRUE(worst >= -52.89 && worst <= 65.21) << worst;
  const std::string toml = std::string(GUSTLOAD_SOURCE_DIR) + "/examples/aircraft/b757-200.toml";
  const CliResult u = run_cli("--aircraft " + quoted(toml) + " predict --scans " + quoted(path) +
                              " --model 1 --format json");
  ASSERT_EQ(u.exit_code, 0) << u.err;
  EXPECT_EQ(json_lines(u.out).size(), 3u);
}

TEST(CliPredict, BadOptionsAreRefused) {
  const std::string scans = testing::write_temp("opts.jsonl", scan_lines(2));
  testing::expect_refused(run_cli("predict --scans " + quoted(scans) +
                                  " --model 1 --cabin "
                                  "--station fwd"),
                          1, "--station", "station with cabin");
  testing::expect_refused(
      run_cli("predict --scans " + quoted(scans) + " --model 1 --thresholds light"), 1,
      "--thresholds", "a bad threshold");
  testing::expect_refused(
      run_cli("predict --scans " + quoted(testing::temp_path("none.jsonl")) + " --model 1"), 1,
      "cannot open the scan file", "no file");
}

}  // namespace
}  // namespace gustload
