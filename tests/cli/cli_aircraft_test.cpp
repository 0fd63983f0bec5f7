// End to end: `gustload --aircraft FILE.toml conditions` with bad files (exit 1, the message names
// file, line and key, nothing on stdout) and with the example files (the same output as the
// built-in aircraft).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

using gustload::testing::CliResult;
using gustload::testing::quoted;
using gustload::testing::read_file;
using gustload::testing::run_cli;
using gustload::testing::TempDir;

std::string example(const std::string& name) {
  return std::string(GUSTLOAD_SOURCE_DIR) + "/examples/aircraft/" + name;
}

// A small valid aircraft; the comments give the line numbers the cases refer to.
std::string valid_file_with(int line, const std::string& replacement) {
  std::string lines[] = {
      R"(units = "imperial")",         // 1
      "[aircraft]",                    // 2
      R"(name = "Small")",             // 3
      "wing_area = 200.0",             // 4
      "mean_aerodynamic_chord = 6.0",  // 5
      "radius_of_gyration = 8.0",      // 6
      "[[station]]",                   // 7
      R"(name = "pilot")",             // 8
      "d = 12.0",                      // 9
      "[[condition]]",                 // 10
      R"(name = "cruise")",            // 11
      "altitude = 10000",              // 12
      "weight = 12000",                // 13
      "true_airspeed = 400.0",         // 14
      "pitch_angle_deg = 1.5",         // 15
      "[condition.derivatives]",       // 16
      "CLa = 5.5",                     // 17
      "CLad = -2.0",                   // 18
      "CLq = 6.0",                     // 19
      "CMa = -1.2",                    // 20
      "CMad = -6.0",                   // 21
      "CMq = -15.0",                   // 22
  };
  std::string text;
  for (int i = 0; i < static_cast<int>(std::size(lines)); ++i) {
    text += (i + 1 == line ? replacement : lines[i]) + "\n";
  }
  return text;
}

void expect_bad_file_rejected(const std::string& text, int line,
                              std::initializer_list<std::string> fragments) {
  TempDir dir;
  const std::string path = dir.write("bad.toml", text);
  const CliResult r = run_cli("--aircraft " + quoted(path) + " conditions");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.out, "") << "nothing is printed when the aircraft file is bad";
  const std::string where = path + ":" + std::to_string(line) + ":";
  EXPECT_NE(r.err.find("error: " + where), std::string::npos)
      << "expected '" << where << "' in: " << r.err;
  for (const auto& f : fragments) {
    EXPECT_NE(r.err.find(f), std::string::npos) << "missing '" << f << "' in: " << r.err;
  }
}

TEST(CliAircraft, TheSmallValidFileIsAccepted) {
  TempDir dir;
  const std::string path = dir.write("ok.toml", valid_file_with(0, ""));
  const CliResult r = run_cli("--aircraft " + quoted(path) + " conditions --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["aircraft"]["name"], "Small");
  EXPECT_EQ(j["conditions"].at(0)["name"], "cruise");
  EXPECT_EQ(j["conditions"].at(0)["weight_lbf"], 12000.0);
}

TEST(CliAircraft, BadFilesExitOneNamingFileLineAndKey) {
  expect_bad_file_rejected(valid_file_with(4, "wing_area = "), 4, {"TOML syntax error"});
  expect_bad_file_rejected(valid_file_with(4, ""), 2, {"missing key 'wing_area'"});
  expect_bad_file_rejected(valid_file_with(13, R"(weight = "12000")"), 13,
                           {"key 'weight' must be a number"});
  expect_bad_file_rejected(valid_file_with(14, "true_airspede = 400.0"), 14,
                           {"unknown key 'true_airspede'", "did you mean 'true_airspeed'?"});
  expect_bad_file_rejected(valid_file_with(13, "weight = -12000"), 13,
                           {"key 'weight' = -12000 lbf is out of range"});
  expect_bad_file_rejected(valid_file_with(14, "true_airspeed = nan"), 14,
                           {"key 'true_airspeed' must be a finite"});
  expect_bad_file_rejected(valid_file_with(1, R"(units = "furlongs")"), 1,
                           {"unknown unit system 'furlongs'"});
  expect_bad_file_rejected(valid_file_with(12, "altitude = 1e7"), 12,
                           {"key 'altitude'", "geopotential altitude must be within"});
  expect_bad_file_rejected(valid_file_with(20, "CMa = inf"), 20, {"key 'CMa'"});
}

// Removes what legitimately differs between the built-in aircraft and a file: its source.
nlohmann::json without_source(nlohmann::json j) {
  j["aircraft"].erase("source");
  return j;
}

// Every number in `got` is within rel_tol of the one in `want`; everything else is equal.
void expect_json_close(const nlohmann::json& got, const nlohmann::json& want, double rel_tol,
                       const std::string& at = "") {
  if (want.is_number() && got.is_number()) {
    const double g = got.get<double>();
    const double w = want.get<double>();
    const double scale = std::max(std::abs(g), std::abs(w));
    EXPECT_LE(scale == 0.0 ? 0.0 : std::abs(g - w) / scale, rel_tol)
        << at << ": " << g << " vs " << w;
  } else if (want.is_object() && got.is_object()) {
    EXPECT_EQ(got.size(), want.size()) << at;
    for (auto it = want.begin(); it != want.end(); ++it) {
      ASSERT_TRUE(got.contains(it.key())) << at << "." << it.key();
      expect_json_close(got[it.key()], it.value(), rel_tol, at + "." + it.key());
    }
  } else if (want.is_array() && got.is_array()) {
    ASSERT_EQ(got.size(), want.size()) << at;
    for (std::size_t i = 0; i < want.size(); ++i) {
      expect_json_close(got[i], want[i], rel_tol, at + "[" + std::to_string(i) + "]");
    }
  } else {
    EXPECT_EQ(got, want) << at;
  }
}

TEST(CliAircraft, ImperialExampleGivesExactlyTheBuiltInConditions) {
  const CliResult built_in = run_cli("conditions --format json");
  const CliResult file =
      run_cli("--aircraft " + quoted(example("b757-200.toml")) + " conditions --format json");
  ASSERT_EQ(built_in.exit_code, 0) << built_in.err;
  ASSERT_EQ(file.exit_code, 0) << file.err;
  const auto want = nlohmann::json::parse(built_in.out);
  const auto got = nlohmann::json::parse(file.out);
  EXPECT_EQ(got["aircraft"]["source"], example("b757-200.toml"));
  EXPECT_EQ(without_source(got), without_source(want));  // exact: same doubles, same digits
  ASSERT_EQ(want["conditions"].size(), 6u);              // Table 1 has six conditions
}

TEST(CliAircraft, ImperialExampleTextOutputMatchesTheBuiltInAfterTheSourceLine) {
  const CliResult built_in = run_cli("conditions");
  const CliResult file = run_cli("--aircraft " + quoted(example("b757-200.toml")) + " conditions");
  ASSERT_EQ(built_in.exit_code, 0) << built_in.err;
  ASSERT_EQ(file.exit_code, 0) << file.err;
  const auto after_first_line = [](const std::string& s) { return s.substr(s.find('\n')); };
  EXPECT_EQ(after_first_line(file.out), after_first_line(built_in.out));
}

TEST(CliAircraft, SiExampleGivesTheBuiltInConditionsWithinRounding) {
  const CliResult built_in = run_cli("conditions --format json");
  const CliResult file =
      run_cli("--aircraft " + quoted(example("b757-200-si.toml")) + " conditions --format json");
  ASSERT_EQ(built_in.exit_code, 0) << built_in.err;
  ASSERT_EQ(file.exit_code, 0) << file.err;
  // Exact decimal conversions in the file: only double rounding remains (see
  // aircraft_toml_test); the derived K, mu and short period inherit it.
  expect_json_close(without_source(nlohmann::json::parse(file.out)),
                    without_source(nlohmann::json::parse(built_in.out)), 1e-12);
}

// A missing --aircraft file: CliNewcomer.MissingAircraftFileIsBadInputLikeAnyInputFile (exit 1,
// as for any input file; it was a usage error, exit 2, before issue 25).

}  // namespace
