// Radar scan readers (io/scan_reader.hpp): JSON lines (SI, the sign, null bins, a range grid left
// out after the first scan, a broken line that the stream reads past), CSV and NetCDF (CF time
// units, metres, m/s, positive up, fill values) giving the same scans.
#include "gustload/io/scan_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_support.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/units.hpp"
#include "netcdf_support.hpp"

namespace gustload {
namespace {

using testing::error_of;

TEST(ScanReader, JsonLinesConvertSiFlipAnUpwardSignAndRepeatTheGrid) {
  std::istringstream in(
      "{\"t_s\": 1.5, \"range_m\": [0, 30.48], \"wg_mps\": [0.3048, null], \"wg_positive\": "
      "\"up\"}\n"
      "\n"
      "{\"t_s\": 2.5, \"wg_ftps\": [4, 5]}\n");
  auto r = json_lines_scan_reader(in, "feed");
  RadarScan s;
  ASSERT_TRUE(r->next(s));
  EXPECT_EQ(s.t_s, 1.5);
  EXPECT_EQ(s.line, 1u);
  ASSERT_EQ(s.range_ft.size(), 2u);
  EXPECT_DOUBLE_EQ(s.range_ft[1], 100.0);  // 30.48 m
  EXPECT_DOUBLE_EQ(s.wg_ftps[0], -1.0);    // 1 ft/s up is -1 ft/s down
  EXPECT_TRUE(std::isnan(s.wg_ftps[1]));
  ASSERT_TRUE(r->next(s));
  EXPECT_EQ(s.line, 3u);
  EXPECT_DOUBLE_EQ(s.range_ft[1], 100.0);  // the grid of the first scan
  EXPECT_EQ(s.wg_ftps, (std::vector<double>{4, 5}));
  EXPECT_FALSE(r->next(s));
}

TEST(ScanReader, ABrokenJsonLineIsAnErrorNamingItAndTheStreamGoesOn) {
  std::istringstream in(
      "{\"t_s\": 1, \"wg_ftps\": [1]}\n"                           // no grid yet
      "{\"t_s\": 1, \"range_ft\": [0, 10], \"wg_ftps\": [1, 2]\n"  // cut off
      "{\"t_s\": 2, \"range_ft\": [0, 10], \"wg_ftps\": [1, \"x\"]}\n"
      "{\"t_s\": 3, \"range_ft\": [0, 10], \"wg_ftps\": [1, 2], \"rnage_km\": 1}\n"
      "{\"t_s\": 4, \"range_ft\": [0, 10], \"wg_ftps\": [1, 2, 3]}\n"
      "{\"t_s\": 5, \"range_ft\": [0, 10], \"wg_ftps\": [1, 2]}\n");
  auto r = json_lines_scan_reader(in, "standard input");
  EXPECT_TRUE(r->recoverable());
  RadarScan s;
  EXPECT_NE(error_of([&] { r->next(s); }).find("standard input, line 1: no 'range_ft'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r->next(s); }).find("line 2: not a JSON object"), std::string::npos);
  EXPECT_NE(error_of([&] { r->next(s); }).find("line 3: 'wg_ftps'[1] is \"x\""), std::string::npos);
  EXPECT_NE(error_of([&] { r->next(s); }).find("line 4: unknown key 'rnage_km'"),
            std::string::npos);
  EXPECT_NE(error_of([&] { r->next(s); }).find("line 5: 3 w_g values for 2 ranges"),
            std::string::npos);
  ASSERT_TRUE(r->next(s));
  EXPECT_EQ(s.t_s, 5);
  EXPECT_EQ(s.line, 6u);
}

TEST(ScanReader, CsvAndNetcdfFilesGiveTheSameScansAsJsonLines) {
  const std::string json =
      testing::write_temp("scans.jsonl",
                          "{\"t_s\": 60, \"range_ft\": [0, 100, 200], \"wg_ftps\": [1, null, -3]}\n"
                          "{\"t_s\": 120, \"range_ft\": [0, 100, 200], \"wg_ftps\": [4, 5, 6]}\n");
  const std::string csv = testing::write_temp(
      "scans.csv",
      "# wg positive: up\nt [s],range [ft],wg [ft/s]\n60,0,-1\n60,100,\n60,200,3\n"
      "120,0,-4\n120,100,-5\n120,200,-6\n");
  testing::NcFile nc;
  nc.dimensions = {{"time", 2}, {"range", 3}};
  const double m = units::kMetersPerFoot;
  nc.variables = {
      {"time", {"time"}, {1, 2}, NC_DOUBLE, {{"units", "minutes since 2026-01-01 00:00:00"}}, {}},
      {"range", {"range"}, {0, 100 * m, 200 * m}, NC_DOUBLE, {{"units", "m"}}, {}},
      {"wg",
       {"time", "range"},
       {-1 * m, -999, 3 * m, -4 * m, -5 * m, -6 * m},
       NC_DOUBLE,
       {{"units", "m s-1"}, {"positive", "up"}},
       {{"_FillValue", -999}}},
  };
  const std::string ncpath = testing::temp_path("scans.nc");
  testing::write_netcdf(ncpath, nc);
  std::vector<std::vector<RadarScan>> all;
  for (const std::string& path : {json, csv, ncpath}) {
    auto r = open_scan_file(path);
    all.emplace_back();
    RadarScan s;
    while (r->next(s)) all.back().push_back(s);
  }
  for (const auto& scans : all) {
    ASSERT_EQ(scans.size(), 2u);
    EXPECT_EQ(scans[1].t_s, 120);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(scans[i].t_s, 60.0 * (i + 1));
      for (int j = 0; j < 3; ++j) {
        EXPECT_NEAR(scans[i].range_ft[j], all[0][i].range_ft[j], 1e-12);
        if (std::isnan(all[0][i].wg_ftps[j])) {
          EXPECT_TRUE(std::isnan(scans[i].wg_ftps[j]));
        } else {
          EXPECT_NEAR(scans[i].wg_ftps[j], all[0][i].wg_ftps[j], 1e-12);
        }
      }
    }
  }
}

TEST(ScanReader, FilesThatDoNotReadAreInputErrors) {
  EXPECT_NE(error_of([] {
              open_scan_file(testing::temp_path("none.jsonl"));
            }).find("cannot open the scan file"),
            std::string::npos);
  const std::string csv = testing::write_temp("bad.csv", "t [s],range [km/h],wg [ft/s]\n0,0,1\n");
  EXPECT_NE(error_of([&] { open_scan_file(csv); }).find("not accepted for range"),
            std::string::npos);
  testing::NcFile nc;
  nc.dimensions = {{"time", 1}, {"range", 2}};
  nc.variables = {{"time", {"time"}, {0}, NC_DOUBLE, {{"units", "s"}}, {}},
                  {"range", {"range"}, {0, 1}, NC_DOUBLE, {{"units", "m"}}, {}}};
  const std::string path = testing::temp_path("nowg.nc");
  testing::write_netcdf(path, nc);
  EXPECT_NE(error_of([&] { open_scan_file(path); }).find("no variable 'wg'"), std::string::npos);
}

}  // namespace
}  // namespace gustload
