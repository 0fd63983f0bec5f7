// gustload hazard-map end to end: the example scan on the built-in aircraft and on a user TOML,
// the JSON against the library, the NetCDF and figure files, CSV input, the report's scan
// section, and the errors a user meets.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/hazard_map_file.hpp"
#include "gustload/io/aircraft_toml.hpp"
#include "gustload/model/aircraft.hpp"

namespace gustload {
namespace cli_hazard_map_test {

const std::string kScan = GUSTLOAD_SOURCE_DIR "/examples/radar/storm_scan.nc";

TEST(CliHazardMap, JsonIsTheLibrarysMapOfTheExampleScan) {
  const testing::CliResult r =
      testing::run_cli("--format json hazard-map --field " + testing::quoted(kScan) +
                       " --model 1 --model 4 --lag 20 --station fwd --station cg --station aft"
                       " --thresholds light=0.05,moderate=0.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  HazardMapRequest q;
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
  q.stations = {"fwd", "cg", "aft"};
  q.thresholds = SeverityThresholds::parse("light=0.05,moderate=0.1");
  const TurbulenceField f = read_turbulence_field(kScan);
  const HazardMapResult m = hazard_map(boeing_757_200(), f, q);
  ASSERT_EQ(j["zones"].size(), 6u);
  for (std::size_t z = 0; z < 6; ++z) {
    EXPECT_EQ(j["zones"][z]["a_bar_g_per_ftps"].get<double>(),
              m.factors.rows[z].a_bar_g_per_ftps);  // shortest round-trip: exact
  }
  ASSERT_EQ(j["worst_sigma_dn_g"].size(), m.cells);
  std::size_t nulls = 0;
  for (std::size_t c = 0; c < m.cells; ++c) {
    if (std::isnan(m.worst_sigma_dn_g[c])) {
      EXPECT_TRUE(j["worst_sigma_dn_g"][c].is_null());
      EXPECT_TRUE(j["class_index"][c].is_null());
      ++nulls;
    } else {
      EXPECT_EQ(j["worst_sigma_dn_g"][c].get<double>(), m.worst_sigma_dn_g[c]);
    }
  }
  // The example's script blocks 35 cells (examples/radar/make_storm_scan.py prints it).
  EXPECT_EQ(nulls, 35u);
  EXPECT_EQ(j["missing_cells"], 35);
  EXPECT_EQ(j["cells"], 30 * 33);
  std::size_t counted = 0;
  for (const auto& c : j["classes"]) counted += c["cells"].get<std::size_t>();
  EXPECT_EQ(counted + 35, m.cells);
  EXPECT_EQ(j["worst_cell"]["cell"], *m.worst_cell);
}

TEST(CliHazardMap, TextSummaryHasTheFactorsTheClassesAndTheWorstCellWithUnits) {
  const testing::CliResult r =
      testing::run_cli("hazard-map --field " + testing::quoted(kScan) +
                       " --model 1 --station cg --station aft --thresholds light=0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* text :
       {"A-bar [g/(ft/s)]", "station [ft]", "worst zone", "from [g]", "missing",
        "worst cell: range", " ft/s, sigma_dn = ", "35 missing", "cut-off 25 Hz", "L = 2500 ft"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
}

TEST(CliHazardMap, WritesCfNetcdfAndARadarFigureOnAUserAircraft) {
  testing::TempDir dir;
  const std::string nc = dir.path("map.nc"), svg = dir.path("map.svg"), png = dir.path("map.png");
  const std::string toml = GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml";
  const testing::CliResult r =
      testing::run_cli("--aircraft " + testing::quoted(toml) + " hazard-map --field " +
                       testing::quoted(kScan) + " --model 4 --lag 20 --cabin --netcdf " +
                       testing::quoted(nc) + " --plot " + testing::quoted(svg));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + nc), std::string::npos) << r.err;
  int ncid = -1;
  ASSERT_EQ(nc_open(nc.c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  int zone = -1;
  std::size_t zones = 0;
  ASSERT_EQ(nc_inq_dimid(ncid, "zone", &zone), NC_NOERR);
  nc_inq_dimlen(ncid, zone, &zones);
  EXPECT_EQ(zones, 1u) << "--cabin keeps each model's worst station";
  nc_close(ncid);
  const std::string image = testing::read_file(svg);
  EXPECT_EQ(image.rfind("<?xml", 0), 0u);
  EXPECT_NE(image.find("<svg"), std::string::npos);
  const testing::CliResult p = testing::run_cli("hazard-map --field " + testing::quoted(kScan) +
                                                " --model 1 --plot " + testing::quoted(png));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(testing::read_file(png).substr(0, 4), "\x89PNG");
}

TEST(CliHazardMap, CsvCellsInFeetPerSecondGiveTheMapOfMetresPerSecond) {
  testing::TempDir dir;
  const std::string ft = dir.write("ft.csv",
                                   "range [ft], azimuth [deg], sigma_w [ft/s]\n"
                                   "1000, 0, 10\n1000, 10, 20\n2000, 0, 30\n2000, 10, \n");
  // The same cells in m and m/s (x 0.3048, exact in decimal).
  const std::string si = dir.write("si.csv",
                                   "range [m], azimuth [deg], sigma_w [m/s]\n"
                                   "304.8, 0, 3.048\n304.8, 10, 6.096\n609.6, 0, 9.144\n"
                                   "609.6, 10, \n");
  const auto run = [](const std::string& path) {
    const testing::CliResult r = testing::run_cli(
        "--format json hazard-map --model 1 --station aft --field " + testing::quoted(path));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out);
  };
  const auto a = run(ft), b = run(si);
  ASSERT_EQ(a["worst_sigma_dn_g"].size(), 4u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_NEAR(a["worst_sigma_dn_g"][c].get<double>(), b["worst_sigma_dn_g"][c].get<double>(),
                1e-12);
  }
  EXPECT_TRUE(a["worst_sigma_dn_g"][3].is_null());
  EXPECT_EQ(a["missing_cells"], 1);
}

TEST(CliHazardMap, BadInputsAreRefusedNamingTheOptionAndTheFile) {
  testing::TempDir dir;
  const std::string csv = dir.write("bad.csv", "range [m], azimuth [deg], sigma_w\n1, 0, 1\n");
  testing::expect_refused(testing::run_cli("hazard-map --model 1 --field " + testing::quoted(csv)),
                          1, "--field: " + csv + ", header (line 1), column 3 ('sigma_w'): no unit",
                          "no unit");
  testing::expect_refused(testing::run_cli("hazard-map --model 1 --field " +
                                           testing::quoted(kScan) + " --variable edr"),
                          1, "storm_scan.nc: no variable 'edr' (variables: ", "a missing variable");
  testing::expect_refused(
      testing::run_cli("hazard-map --model 1 --field " + testing::quoted(kScan) + " --plot " +
                       testing::quoted(dir.path("map.gif"))),
      1, "--plot: figure file", "an unknown figure format");
  EXPECT_FALSE(testing::fs::exists(dir.path("map.gif")));
  testing::expect_refused(
      testing::run_cli("hazard-map --model 1 --field " + testing::quoted(kScan) + " --netcdf " +
                       testing::quoted(kScan)),
      1, "it is an input of this run", "the output onto the input");
  testing::expect_refused(testing::run_cli("hazard-map --model 1 --field " +
                                           testing::quoted(kScan) + " --station cg --cabin"),
                          1, "--station", "--station with --cabin");
}

TEST(CliHazardMap, ReportGainsTheScanSection) {
  testing::TempDir dir;
  const std::string page = dir.path("report.html");
  const testing::CliResult r = testing::run_cli(
      "report --model 1 --model 4 --lag 20 --station cg --station aft --scan " +
      testing::quoted(kScan) + " --scan-thresholds light=0.05 --out " + testing::quoted(page));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = testing::read_file(page);
  for (const char* text : {"\"scan\":{", "\"svg\":\"\\u003c?xml", "A-bar per model and station",
                           "Cells of the scan", "class light", "--scan "}) {
    EXPECT_NE(html.find(text), std::string::npos) << text;
  }
  const testing::CliResult plain =
      testing::run_cli("report --model 1 --out " + testing::quoted(dir.path("plain.html")));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_NE(testing::read_file(dir.path("plain.html")).find("\"scan\":null"), std::string::npos);
  testing::expect_refused(testing::run_cli("report --model 1 --scan-thresholds light=0.1 --out " +
                                           testing::quoted(dir.path("x.html"))),
                          1, "need --scan FILE", "--scan-thresholds alone");
}

}  // namespace cli_hazard_map_test
}  // namespace gustload
