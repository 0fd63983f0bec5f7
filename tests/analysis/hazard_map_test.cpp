// Hazard maps of radar turbulence fields (hazard_map.hpp, hazard_map_file.hpp): the factor A-bar
// against an independent integration of |H|^2 Phi, sigma_dn linear in sigma_w, the worst zone and
// the classes, the NetCDF and CSV readers (units, fill values, bad files), the CF NetCDF written
// and read back through netCDF-C, and the radar-display figure.
#include "gustload/analysis/hazard_map.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "gustload/analysis/hazard_map_file.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/frequency_response.hpp"
#include "gustload/model/state_space.hpp"
#include "gustload/output/figure.hpp"
#include "netcdf_support.hpp"

namespace gustload {
namespace hazard_map_test {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ModelSpec model(int number, double lag = 0) { return ModelSpec::make(number, lag); }

// A-bar by a different quadrature than the library's adaptive Gauss-Kronrod: composite Simpson
// in u = ln w on 400,000 intervals from 1e-9 rad/s to the cut-off (the part below adds < 1e-12
// relative), with the von Karman spectrum written here from its formula (sigma = 1,
// a = Gamma(1/3) / (sqrt(pi) Gamma(5/6)) = 1.33898, which CS-25 prints as 1.339).
double a_bar_by_simpson(const FlightPoint& point, const ModelSpec& spec, double d_ft,
                        double scale_ft, double cutoff_hz) {
  const double V = point.true_airspeed_ftps, L = scale_ft;
  const double a = std::tgamma(1.0 / 3) / (std::sqrt(units::kPi) * std::tgamma(5.0 / 6));
  const auto phi = [&](double w) {
    const double x = a * L * w / V;
    return (L / units::kPi) * (1 + 8.0 / 3.0 * x * x) / std::pow(1 + x * x, 11.0 / 6.0) / V;
  };
  const StationTransferFunction tf = model_transfer_function(point, spec);
  const double lo = std::log(1e-9), hi = std::log(2 * units::kPi * cutoff_hz);
  const int n = 400000;
  std::vector<double> w(n + 1);
  for (int k = 0; k <= n; ++k) w[k] = std::exp(lo + (hi - lo) * k / n);
  const std::vector<Complex> h = frequency_response(tf, d_ft, w);
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double f = std::norm(h[k]) * phi(w[k]) * w[k];  // dw = w du
    sum += f * (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2));
  }
  return std::sqrt(sum * (hi - lo) / n / 3);
}

TurbulenceField small_field() {
  // 3 ranges x 4 azimuths, one missing cell.
  return TurbulenceField::polar({1000, 2000, 3000}, {0, 90, 180, 270},
                                {1, 2, 3, 4, 5, kNaN, 7, 8, 9, 10, 11, 12});
}

HazardMapRequest request_of(std::vector<ModelSpec> models, std::vector<std::string> stations) {
  HazardMapRequest q;
  q.models = std::move(models);
  q.stations = std::move(stations);
  return q;
}

// The numbers of a variable of a NetCDF file.
std::vector<double> nc_values(int ncid, const char* name, std::size_t n) {
  int v = -1;
  EXPECT_EQ(nc_inq_varid(ncid, name, &v), NC_NOERR) << name;
  std::vector<double> x(n);
  EXPECT_EQ(nc_get_var_double(ncid, v, x.data()), NC_NOERR) << name;
  return x;
}

std::string nc_text(int ncid, int varid, const char* name) {
  std::size_t len = 0;
  if (nc_inq_attlen(ncid, varid, name, &len) != NC_NOERR) return "<absent>";
  std::string s(len, '\0');
  nc_get_att_text(ncid, varid, name, s.data());
  return s;
}

testing::NcFile polar_file(const std::string& sigma_units, const std::string& range_units,
                           double factor) {
  testing::NcFile f;
  f.dimensions = {{"azimuth", 3}, {"range", 2}};  // azimuth first: any order by name
  f.variables.push_back(
      {"azimuth", {"azimuth"}, {0, 10, 20}, NC_DOUBLE, {{"units", "degree"}}, {}});
  f.variables.push_back(
      {"range", {"range"}, {300, 600}, NC_DOUBLE, {{"units", range_units}}, {}});  // 300 m, 600 m
  // sigma_w [azimuth, range] in ft/s times factor; -999 is the fill value.
  f.variables.push_back({"sigma_w",
                         {"azimuth", "range"},
                         {1 * factor, 2 * factor, -999, 4 * factor, 5 * factor, 6 * factor},
                         NC_DOUBLE,
                         {{"units", sigma_units}},
                         {{"_FillValue", -999}}});
  return f;
}

TEST(HazardMap, FactorIsAnIndependentIntegralOfHSquaredPhi) {
  const Aircraft& a = boeing_757_200();
  const FlightPoint point = resolve(a, "");
  for (const ModelSpec& spec : {model(1), model(4, 20)}) {
    HazardMapRequest q = request_of({spec}, {"fwd", "cg", "aft"});
    const HazardMapResult r = hazard_map(a, small_field(), q);
    ASSERT_EQ(r.factors.rows.size(), 3u);
    for (const TurbulenceLoadsRow& row : r.factors.rows) {
      const double expected = a_bar_by_simpson(point, spec, row.station_ft, 2500, 25);
      EXPECT_NEAR(row.a_bar_g_per_ftps / expected, 1, 1e-7)  // the library claims 1e-6
          << spec.label() << " at " << row.station_ft << " ft";
    }
  }
}

TEST(HazardMap, LoadIsTheFactorTimesSigmaWAndLinear) {
  const Aircraft& a = boeing_757_200();
  const HazardMapRequest q = request_of({model(1), model(2)}, {"cg", "aft"});
  const TurbulenceField f = small_field();
  const HazardMapResult r = hazard_map(a, f, q);
  TurbulenceField doubled = f;
  for (double& s : doubled.sigma_w_ftps) s *= 2;
  const HazardMapResult r2 = hazard_map(a, doubled, q);
  ASSERT_EQ(r.zones.size(), 4u);
  for (std::size_t z = 0; z < r.zones.size(); ++z) {
    const double a_bar = r.factors.rows[r.zones[z]].a_bar_g_per_ftps;
    for (std::size_t c = 0; c < f.cells(); ++c) {
      const double dn = r.sigma_dn_g[z * r.cells + c];
      if (std::isnan(f.sigma_w_ftps[c])) {
        EXPECT_TRUE(std::isnan(dn)) << "a missing cell stays missing";
        continue;
      }
      EXPECT_EQ(dn, a_bar * f.sigma_w_ftps[c]);
      EXPECT_EQ(r2.sigma_dn_g[z * r.cells + c], 2 * dn);  // times 2 is exact in binary
    }
  }
  // The worst zone has the largest A-bar, and each cell's worst load is that zone's.
  for (const TurbulenceLoadsRow& row : r.factors.rows) {
    EXPECT_LE(row.a_bar_g_per_ftps, r.worst_a_bar_g_per_ftps());
  }
  EXPECT_EQ(r.missing_cells, 1u);
  ASSERT_TRUE(r.worst_cell.has_value());
  EXPECT_EQ(*r.worst_cell, 11u);  // sigma_w = 12
  EXPECT_EQ(r.worst_sigma_dn_g[11], r.worst_a_bar_g_per_ftps() * 12);
  EXPECT_EQ(cell_coordinates(f, 11), (std::vector<double>{3000, 270}));
}

TEST(HazardMap, ClassesCountPresentCellsAndLeaveMissingOnesOut) {
  const Aircraft& a = boeing_757_200();
  HazardMapRequest q = request_of({model(1)}, {"cg"});
  const HazardMapResult plain = hazard_map(a, small_field(), q);
  const double a_bar = plain.worst_a_bar_g_per_ftps();
  // Thresholds between the loads of sigma_w = 4.5 and 9.5 ft/s: cells 1-4 none, 5 and 7-9
  // light (6 is missing), 10-12 severe.
  q.thresholds =
      SeverityThresholds::parse(fmt::format("light={},severe={}", 4.5 * a_bar, 9.5 * a_bar));
  const HazardMapResult r = hazard_map(a, small_field(), q);
  EXPECT_EQ(r.class_names, (std::vector<std::string>{"none", "light", "severe"}));
  EXPECT_EQ(r.class_counts, (std::vector<std::size_t>{4, 4, 3}));
  EXPECT_EQ(r.class_index[5], kMissingClass);
  EXPECT_EQ(r.class_index[0], 0);
  EXPECT_EQ(r.class_index[11], 2);
}

TEST(HazardMap, CabinKeepsEachModelsWorstStationAnEndOfTheCabin) {
  const Aircraft& a = boeing_757_200();
  HazardMapRequest q = request_of({model(1), model(4, 20)}, {});
  q.cabin = CabinGrid{-60, 60, 10};
  const HazardMapResult r = hazard_map(a, small_field(), q);
  ASSERT_EQ(r.factors.rows.size(), 26u);  // 13 stations per model
  ASSERT_EQ(r.zones.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    const double d = r.factors.rows[r.zones[m]].station_ft;
    EXPECT_TRUE(d == -60 || d == 60) << "A-bar(d)^2 is a convex quadratic: worst at an end, " << d;
  }
}

TEST(HazardMapFile, NetcdfInMetresPerSecondGivesTheMapOfFeetPerSecond) {
  testing::TempDir dir;
  const double mps = units::kMetersPerFoot;  // 1 ft/s in m/s
  const std::string si = dir.path("si.nc"), ft = dir.path("ft.nc");
  testing::write_netcdf(si, polar_file("m s-1", "m", mps));
  testing::NcFile imperial = polar_file("ft/s", "ft", 1);
  imperial.variables[1].values = {300 / mps, 600 / mps};
  testing::write_netcdf(ft, imperial);
  const TurbulenceField a = read_turbulence_field(si), b = read_turbulence_field(ft);
  ASSERT_EQ(a.axes.size(), 2u);
  EXPECT_EQ(a.axes[0].role, ScanAxisRole::azimuth);  // the file's order
  EXPECT_EQ(a.axes[1].role, ScanAxisRole::range);
  ASSERT_EQ(a.sigma_w_ftps.size(), 6u);
  EXPECT_TRUE(std::isnan(a.sigma_w_ftps[2])) << "the _FillValue is a missing cell";
  for (std::size_t c = 0; c < 6; ++c) {
    if (c == 2) continue;
    EXPECT_NEAR(a.sigma_w_ftps[c], b.sigma_w_ftps[c], 1e-12 * b.sigma_w_ftps[c]) << c;
    EXPECT_NEAR(cell_coordinates(a, c)[1], cell_coordinates(b, c)[1], 1e-9) << c;
  }
  const HazardMapRequest q = request_of({model(1)}, {"aft"});
  const HazardMapResult ra = hazard_map(boeing_757_200(), a, q);
  const HazardMapResult rb = hazard_map(boeing_757_200(), b, q);
  for (std::size_t c = 0; c < 6; ++c) {
    if (c == 2) continue;
    EXPECT_NEAR(ra.worst_sigma_dn_g[c], rb.worst_sigma_dn_g[c], 1e-12);
  }
}

TEST(HazardMapFile, FourDimensionalNetcdfAndMissingValueAndPacking) {
  testing::TempDir dir;
  testing::NcFile f;
  f.netcdf4 = true;
  f.dimensions = {{"time", 2}, {"elevation", 1}, {"range", 2}, {"azimuth", 2}};
  f.variables.push_back(
      {"time", {"time"}, {0, 30}, NC_DOUBLE, {{"units", "seconds since 2024-06-01 12:00:00"}}, {}});
  f.variables.push_back({"elevation", {"elevation"}, {0.5}, NC_DOUBLE, {{"units", "degrees"}}, {}});
  f.variables.push_back({"range", {"range"}, {1, 2}, NC_DOUBLE, {{"units", "km"}}, {}});
  f.variables.push_back({"azimuth", {"azimuth"}, {-10, 10}, NC_DOUBLE, {{"units", "degree"}}, {}});
  // Packed shorts: value = 0.01 * raw; raw -1 is the missing_value, 32767 the _FillValue (the
  // double scale_factor is added below: numeric attributes here take the variable's type).
  f.variables.push_back({"sigma_w",
                         {"time", "elevation", "range", "azimuth"},
                         {100, 200, -1, 400, 500, 32767, 700, 800},
                         NC_SHORT,
                         {{"units", "m/s"}},
                         {{"missing_value", -1}, {"_FillValue", 32767}}});
  const std::string path = dir.path("scan.nc");
  testing::write_netcdf(path, f);
  {
    int ncid = -1, v = -1;
    ASSERT_EQ(nc_open(path.c_str(), NC_WRITE, &ncid), NC_NOERR);
    nc_inq_varid(ncid, "sigma_w", &v);
    nc_redef(ncid);
    const double scale = 0.01;
    ASSERT_EQ(nc_put_att_double(ncid, v, "scale_factor", NC_DOUBLE, 1, &scale), NC_NOERR);
    nc_close(ncid);
  }
  const TurbulenceField field = read_turbulence_field(path);
  ASSERT_EQ(field.axes.size(), 4u);
  EXPECT_EQ(field.cells(), 8u);
  const double to_ftps = 1 / units::kMetersPerFoot;
  EXPECT_NEAR(field.sigma_w_ftps[0], 1.0 * to_ftps, 1e-12);
  EXPECT_TRUE(std::isnan(field.sigma_w_ftps[2])) << "missing_value";
  EXPECT_TRUE(std::isnan(field.sigma_w_ftps[5])) << "_FillValue";
  EXPECT_NEAR(cell_coordinates(field, 7)[2], 2000 / units::kMetersPerFoot, 1e-9);
  EXPECT_EQ(cell_coordinates(field, 7)[0], 30);
  const HazardMapResult r = hazard_map(boeing_757_200(), field, request_of({model(1)}, {"cg"}));
  EXPECT_EQ(r.missing_cells, 2u);
  // Written on the same grid: sigma_dn(zone, time, elevation, range, azimuth), time a CF time.
  const std::string out = dir.path("map.nc");
  write_hazard_map_netcdf(out, field, r, "a test");
  int ncid = -1, v = -1, ndims = 0, dims[5] = {};
  ASSERT_EQ(nc_open(out.c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(ncid, "sigma_dn", &v), NC_NOERR);
  nc_inq_varndims(ncid, v, &ndims);
  ASSERT_EQ(ndims, 5);
  nc_inq_vardimid(ncid, v, dims);
  std::string order;
  for (int d : dims) {
    char name[NC_MAX_NAME + 1] = {};
    nc_inq_dimname(ncid, d, name);
    order += std::string(order.empty() ? "" : ",") + name;
  }
  EXPECT_EQ(order, "zone,time,elevation,range,azimuth");
  int t = -1;
  nc_inq_varid(ncid, "time", &t);
  EXPECT_EQ(nc_text(ncid, t, "units"), "seconds since 2024-06-01 12:00:00");
  EXPECT_EQ(nc_text(ncid, t, "standard_name"), "time");
  nc_close(ncid);
}

TEST(HazardMapFile, CsvOfCellsFillsTheGridAndCountsAbsentCells) {
  testing::TempDir dir;
  const std::string path =
      dir.write("cells.csv",
                "# a radar scan\nrange [km], azimuth [deg], sigma_w [m/s]\n1, 0, 1.0\n1, 90, 2.0\n"
                "2, 0, \n2, 90, 4.0\n3, 0, 5.0\n");
  const TurbulenceField f = read_turbulence_field(path);
  ASSERT_EQ(f.axes.size(), 2u);
  EXPECT_EQ(f.axes[0].role, ScanAxisRole::range);
  EXPECT_EQ(f.axes[0].values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(f.axes[1].values, (std::vector<double>{0, 90}));
  const double to_ftps = 1 / units::kMetersPerFoot;
  EXPECT_NEAR(f.sigma_w_ftps[3], 4 * to_ftps, 1e-12);
  EXPECT_TRUE(std::isnan(f.sigma_w_ftps[2])) << "an empty field";
  EXPECT_TRUE(std::isnan(f.sigma_w_ftps[5])) << "(3 km, 90 deg) has no row";
  const HazardMapResult r = hazard_map(boeing_757_200(), f, request_of({model(1)}, {"cg"}));
  EXPECT_EQ(r.missing_cells, 2u);
}

TEST(HazardMapFile, BadFilesAreRefusedNamingFileVariableAndField) {
  testing::TempDir dir;
  const auto error = [](const std::string& path, const std::string& variable = "sigma_w") {
    return testing::error_of([&] { read_turbulence_field(path, variable); });
  };
  const std::string good = dir.path("good.nc");
  testing::write_netcdf(good, polar_file("m/s", "m", 1));
  EXPECT_NE(error(good, "sw")
                .find("good.nc: no variable 'sw' (variables: azimuth, range, "
                      "sigma_w)"),
            std::string::npos)
      << error(good, "sw");

  testing::NcFile no_units = polar_file("m/s", "m", 1);
  no_units.variables[2].text.clear();
  testing::write_netcdf(dir.path("no_units.nc"), no_units);
  EXPECT_NE(
      error(dir.path("no_units.nc")).find("no_units.nc, variable 'sigma_w': no units attribute"),
      std::string::npos);

  testing::NcFile bad_units = polar_file("dBZ", "m", 1);
  testing::write_netcdf(dir.path("dbz.nc"), bad_units);
  EXPECT_NE(error(dir.path("dbz.nc")).find("units 'dBZ' are not a speed"), std::string::npos);

  testing::NcFile no_range_units = polar_file("m/s", "m", 1);
  no_range_units.variables[1].text.clear();
  testing::write_netcdf(dir.path("no_range_units.nc"), no_range_units);
  EXPECT_NE(error(dir.path("no_range_units.nc"))
                .find("no_range_units.nc, variable 'range': no units attribute"),
            std::string::npos);

  testing::NcFile wrong_dim = polar_file("m/s", "m", 1);
  wrong_dim.dimensions[1].first = "gate";
  wrong_dim.variables[1] = {"gate", {"gate"}, {300, 600}, NC_DOUBLE, {{"units", "m"}}, {}};
  wrong_dim.variables[2].dimensions = {"azimuth", "gate"};
  testing::write_netcdf(dir.path("gate.nc"), wrong_dim);
  EXPECT_NE(error(dir.path("gate.nc"))
                .find("variable 'sigma_w': dimension 'gate' is not range, azimuth (az), "
                      "elevation (el) or time"),
            std::string::npos)
      << error(dir.path("gate.nc"));

  testing::NcFile one_dim = polar_file("m/s", "m", 1);
  one_dim.variables[2].dimensions = {"range"};
  one_dim.variables[2].values = {1, 2};
  testing::write_netcdf(dir.path("one_dim.nc"), one_dim);
  EXPECT_NE(error(dir.path("one_dim.nc")).find("1 dimension(s); sigma_w has 2 to 4"),
            std::string::npos);

  testing::NcFile decreasing = polar_file("m/s", "m", 1);
  decreasing.variables[0].values = {20, 10, 0};
  testing::write_netcdf(dir.path("decreasing.nc"), decreasing);
  EXPECT_NE(error(dir.path("decreasing.nc")).find("coordinate 'azimuth' [degree], index 1"),
            std::string::npos);

  testing::NcFile too_fast = polar_file("m/s", "m", 100);  // 100 m/s = 328 ft/s: out of range
  testing::write_netcdf(dir.path("fast.nc"), too_fast);
  EXPECT_NE(error(dir.path("fast.nc"))
                .find("cell 0 (azimuth 0 degree, range 300 m): turbulence intensity sigma_w"),
            std::string::npos)
      << error(dir.path("fast.nc"));

  const std::string csv_no_unit =
      dir.write("no_unit.csv", "range [m], azimuth [deg], sigma_w\n100, 0, 1\n");
  EXPECT_NE(error(csv_no_unit).find("no_unit.csv, header (line 1), column 3 ('sigma_w'): no unit"),
            std::string::npos)
      << error(csv_no_unit);
  const std::string csv_twice =
      dir.write("twice.csv", "range [m], azimuth [deg], sigma_w [m/s]\n100, 0, 1\n100, 0, 2\n");
  EXPECT_NE(error(csv_twice).find("twice.csv, line 3: the cell of line 2 again"), std::string::npos)
      << error(csv_twice);
  const std::string csv_no_azimuth = dir.write("no_az.csv", "range [m], sigma_w [m/s]\n1, 1\n");
  EXPECT_NE(error(csv_no_azimuth).find("no_az.csv"), std::string::npos);
  EXPECT_NE(error(csv_no_azimuth).find("azimuth"), std::string::npos) << error(csv_no_azimuth);
  const std::string csv_bad_range =
      dir.write("bad_range.csv", "range [m/s], azimuth [deg], sigma_w [m/s]\n1, 0, 1\n");
  EXPECT_NE(error(csv_bad_range).find("column 1 ('range [m/s]'): 'm/s' is not a range unit"),
            std::string::npos)
      << error(csv_bad_range);
}

TEST(HazardMapFile, WrittenNetcdfReadsBackWithTheMapTheFillValuesAndTheAttributes) {
  testing::TempDir dir;
  const std::string in = dir.path("in.nc");
  testing::write_netcdf(in, polar_file("m/s", "m", 1));
  const TurbulenceField f = read_turbulence_field(in);
  HazardMapRequest q = request_of({model(1), model(4, 20)}, {"cg", "aft"});
  q.thresholds = SeverityThresholds::parse("light=0.01,moderate=0.1");
  const HazardMapResult r = hazard_map(boeing_757_200(), f, q);
  const std::string out = dir.path("map.nc");
  write_hazard_map_netcdf(out, f, r, "a test");
  int ncid = -1;
  ASSERT_EQ(nc_open(out.c_str(), NC_NOWRITE, &ncid), NC_NOERR);
  int format = 0;
  nc_inq_format(ncid, &format);
  EXPECT_EQ(format, NC_FORMAT_64BIT_OFFSET);
  // Dimensions and coordinates as the input.
  std::size_t n_az = 0, n_range = 0, n_zone = 0;
  int dim = -1;
  ASSERT_EQ(nc_inq_dimid(ncid, "azimuth", &dim), NC_NOERR);
  nc_inq_dimlen(ncid, dim, &n_az);
  ASSERT_EQ(nc_inq_dimid(ncid, "range", &dim), NC_NOERR);
  nc_inq_dimlen(ncid, dim, &n_range);
  ASSERT_EQ(nc_inq_dimid(ncid, "zone", &dim), NC_NOERR);
  nc_inq_dimlen(ncid, dim, &n_zone);
  EXPECT_EQ(n_az, 3u);
  EXPECT_EQ(n_range, 2u);
  EXPECT_EQ(n_zone, 4u);
  EXPECT_EQ(nc_values(ncid, "range", 2), (std::vector<double>{300, 600}));
  int range_var = -1, dn_var = -1;
  nc_inq_varid(ncid, "range", &range_var);
  EXPECT_EQ(nc_text(ncid, range_var, "units"), "m");
  const std::vector<double> dn = nc_values(ncid, "sigma_dn", 4 * 6);
  for (std::size_t z = 0; z < 4; ++z) {
    for (std::size_t c = 0; c < 6; ++c) {
      if (c == 2) {
        EXPECT_EQ(dn[z * 6 + c], NC_FILL_DOUBLE) << "a missing cell is written as the fill";
      } else {
        EXPECT_EQ(dn[z * 6 + c], r.sigma_dn_g[z * 6 + c]);  // exact: doubles written
      }
    }
  }
  nc_inq_varid(ncid, "sigma_dn", &dn_var);
  EXPECT_EQ(nc_text(ncid, dn_var, "units"), "9.80665 m s-2");
  double fill = 0;
  EXPECT_EQ(nc_get_att_double(ncid, dn_var, "_FillValue", &fill), NC_NOERR);
  EXPECT_EQ(fill, NC_FILL_DOUBLE);
  const std::vector<double> a_bar = nc_values(ncid, "zone_a_bar", 4);
  for (std::size_t z = 0; z < 4; ++z) EXPECT_EQ(a_bar[z], r.factors.rows[z].a_bar_g_per_ftps);
  const std::vector<double> klass = nc_values(ncid, "hazard_class", 6);
  for (std::size_t c = 0; c < 6; ++c) EXPECT_EQ(klass[c], r.class_index[c]) << c;
  int klass_var = -1;
  nc_inq_varid(ncid, "hazard_class", &klass_var);
  EXPECT_EQ(nc_text(ncid, klass_var, "flag_meanings"), "none light moderate");
  EXPECT_EQ(nc_text(ncid, NC_GLOBAL, "Conventions"), "CF-1.8");
  EXPECT_NE(nc_text(ncid, NC_GLOBAL, "history").find("a test"), std::string::npos);
  EXPECT_NE(nc_text(ncid, NC_GLOBAL, "gustload_a_bar").find("g/(ft/s)"), std::string::npos);
  EXPECT_NE(nc_text(ncid, NC_GLOBAL, "gustload_worst_zone").find(" ft"), std::string::npos);
  nc_close(ncid);
  // And the written map reads back as a field (its sigma_w [ft s-1] and fill values).
  const TurbulenceField back = read_turbulence_field(out);
  for (std::size_t c = 0; c < 6; ++c) {
    if (c == 2) {
      EXPECT_TRUE(std::isnan(back.sigma_w_ftps[c]));
    } else {
      EXPECT_NEAR(back.sigma_w_ftps[c], f.sigma_w_ftps[c], 1e-12 * f.sigma_w_ftps[c]);
    }
  }
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

TEST(HazardMapFigure, RadarDisplayHasOneBlockPerRunOfPresentCellsAndRangeRings) {
  const HazardMapResult r =
      hazard_map(boeing_757_200(), small_field(), request_of({model(1)}, {"cg"}));
  const FigureSource s =
      hazard_map_figure_source(small_field(), r, FigureFormat::svg, FigureOptions{});
  // Range 1000..3000 ft: edges 500..3500 ft, rings every 1000 ft (3500/4 rounds up to 1000).
  EXPECT_NE(s.script_template.find("'1000 ft'"), std::string::npos) << s.script_template;
  EXPECT_NE(s.script_template.find("'3000 ft'"), std::string::npos);
  EXPECT_NE(s.script_template.find("index 0:4 using 1:2:3 with pm3d"), std::string::npos)
      << "one run of present cells per azimuth, two at 90 deg (the missing cell splits it)";
  // Azimuth 90 deg is to the right (x > 0, y ~ 0): the cell (1000 ft, 90 deg) starts at
  // r = 500 ft, a = 45 deg.
  EXPECT_NE(s.data_csv.find("353.553 353.553 "), std::string::npos);
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::string svg = draw_hazard_map_figure(small_field(), r, FigureFormat::svg, {});
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  const std::string png = draw_hazard_map_figure(small_field(), r, FigureFormat::png, {});
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
}

}  // namespace hazard_map_test
}  // namespace gustload
