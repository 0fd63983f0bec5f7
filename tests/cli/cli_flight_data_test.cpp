// Real flight data end to end (docs/flight-data.md): a recorder file (CSV or NetCDF) made from the
// models' own response to a known gust (recorder_support.hpp), `derive-wind`, then `validate` and
// `fit-lag` on its accelerometer in the documented two commands; NetCDF inputs in every command.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "netcdf_support.hpp"
#include "recorder_support.hpp"

namespace gustload {
namespace {

using testing::CliResult;
using testing::NcFile;
using testing::quoted;
using testing::run_cli;
using testing::TempDir;

// 6 s of the response at 50 Hz: tas, alpha, theta, hdot, q in recorder units, the c.g.
// accelerometer NZ (dn, g, positive down) of the same model.
struct Recorder {
  std::vector<double> t, tas_kt, aoa_deg, pitch_deg, vs_ftmin, q_degs, nz_g;
};

Recorder recorder() {
  static const Recorder r = [] {
    const testing::Response resp = testing::model_response(20, 6);
    Recorder out;
    for (std::size_t m = 0; m < 6000; m += 20) {
      const testing::Channels c = testing::channels_at(resp, m);
      out.t.push_back(resp.t(m));
      out.tas_kt.push_back(c.tas_ftps / testing::kKt);
      out.aoa_deg.push_back(c.alpha_rad / testing::kDeg);
      out.pitch_deg.push_back(c.theta_rad / testing::kDeg);
      out.vs_ftmin.push_back(c.hdot_ftps * 60);
      out.q_degs.push_back(c.q_radps / testing::kDeg);
      out.nz_g.push_back(resp.dn_cg_g[m]);
    }
    return out;
  }();
  return r;
}

std::string recorder_csv(const TempDir& dir) {
  const Recorder& r = recorder();
  std::string csv =
      "# a flight recorder export\nt [s],TAS [kt],AOA [deg],PITCH [deg],VS [ft/min],"
      "Q [deg/s],NZ [g]\n";
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    csv += fmt::format("{},{},{},{},{},{},{}\n", r.t[k], r.tas_kt[k], r.aoa_deg[k], r.pitch_deg[k],
                       r.vs_ftmin[k], r.q_degs[k], r.nz_g[k]);
  }
  return dir.write("rec.csv", csv);
}

// The same channels as a research-aircraft NetCDF file: Time(Time) at 1 s, each channel
// V(Time, sps50), in UDUNITS spellings.
std::string recorder_nc(const TempDir& dir) {
  const Recorder& r = recorder();
  NcFile f;
  f.dimensions = {{"Time", 6}, {"sps50", 50}};
  f.variables.push_back({"Time",
                         {"Time"},
                         {0, 1, 2, 3, 4, 5},
                         NC_INT,
                         {{"units", "seconds since 2024-06-01 12:00:00 +0000"}},
                         {}});
  auto add = [&](const char* name, const std::vector<double>& v, const char* units) {
    f.variables.push_back({name, {"Time", "sps50"}, v, NC_DOUBLE, {{"units", units}}, {}});
  };
  add("TASX", r.tas_kt, "knot");
  add("ATTACK", r.aoa_deg, "degree");
  add("PITCH", r.pitch_deg, "degree");
  add("VSPD", r.vs_ftmin, "ft min-1");
  add("QRATE", r.q_degs, "degree s-1");
  add("NZ", r.nz_g, "g");
  const std::string path = dir.path("rec.nc");
  testing::write_netcdf(path, f);
  return path;
}

const char* kCsvChannels =
    " --channel tas=TAS --channel alpha=AOA --channel theta=PITCH --channel hdot=VS --channel q=Q";
const char* kNcChannels =
    " --channel tas=TASX --channel alpha=ATTACK --channel theta=PITCH --channel hdot=VSPD "
    "--channel q=QRATE";

double sigma_of(const std::string& validate_json, int model) {
  const auto parsed = nlohmann::json::parse(validate_json);
  for (const auto& row : parsed["rows"]) {
    if (row["model"].get<int>() == model) return row["sigma_g"].get<double>();
  }
  ADD_FAILURE() << "no row of model " << model << " in " << validate_json;
  return std::nan("");
}

TEST(FlightDataCommands, TheDocumentedTwoCommandsOnARecorderCsv) {
  // docs/flight-data.md: derive-wind, then validate on the accelerometer. The accelerometer is
  // model 4 (L = 20, gravity term) itself, so that model must match it to the derived wind's
  // accuracy (0.06 ft/s of interpolation-free channels: below 1e-3 of the 0.7 g peak) and model 1
  // (no gust penetration) must not.
  const TempDir dir;
  const std::string rec = recorder_csv(dir), wind = dir.path("wind.csv");
  const CliResult derive = run_cli("derive-wind --flight " + quoted(rec) + kCsvChannels +
                                   " --vane-offset-ft 20 --out " + quoted(wind));
  ASSERT_EQ(derive.exit_code, 0) << derive.err;
  EXPECT_NE(derive.err.find("gustload: wrote " + wind + " (300 samples"), std::string::npos)
      << derive.err;
  const std::string header = testing::read_file(wind);
  EXPECT_NE(header.find("# source: " + rec), std::string::npos);
  EXPECT_NE(header.find("# interpolated: none"), std::string::npos);
  const CliResult v = run_cli("validate --condition R191-06 --wind file:" + quoted(wind) +
                              " --flight " + quoted(rec) +
                              " --channel cg=NZ --window 0.5:5.5 --model 1 --model 4 --lag 20 "
                              "--gravity --format json");
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const double m4 = sigma_of(v.out, 4), m1 = sigma_of(v.out, 1);
  EXPECT_LT(m4, 1e-3) << v.out;
  EXPECT_GT(m1, 10 * m4) << v.out;
  std::printf("two commands on the recorder CSV: sigma model 4 = %.3g g, model 1 = %.3g g\n", m4,
              m1);
}

TEST(FlightDataCommands, ANetcdfRecorderGivesTheCsvsNumbersInDeriveWindValidateAndFitLag) {
  const TempDir dir;
  const std::string csv = recorder_csv(dir), nc = recorder_nc(dir);
  const std::string wind_csv = dir.path("w_csv.csv"), wind_nc = dir.path("w_nc.csv");
  ASSERT_EQ(run_cli("derive-wind --flight " + quoted(csv) + kCsvChannels +
                    " --vane-offset-ft 20 --out " + quoted(wind_csv))
                .exit_code,
            0);
  const CliResult d = run_cli("derive-wind --flight " + quoted(nc) + kNcChannels +
                              " --vane-offset-ft 20 --out " + quoted(wind_nc));
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const auto json_of = [](const std::string& path, const std::string& channels) {
    return nlohmann::json::parse(run_cli("derive-wind --format json --flight " + quoted(path) +
                                         channels + " --vane-offset-ft 20")
                                     .out);
  };
  const auto a = json_of(csv, kCsvChannels), b = json_of(nc, kNcChannels);
  ASSERT_EQ(a["wg_ftps"].size(), b["wg_ftps"].size());
  for (std::size_t k = 0; k < a["wg_ftps"].size(); ++k) {
    // NetCDF times are Time[i] + k/50, CSV's printed m ms: equal to round-off.
    EXPECT_NEAR(a["t_s"][k].get<double>(), b["t_s"][k].get<double>(), 1e-12) << k;
    EXPECT_NEAR(a["wg_ftps"][k].get<double>(), b["wg_ftps"][k].get<double>(), 1e-9) << k;
  }
  EXPECT_EQ(b["wg_positive"], "down");

  const std::string common = " --condition R191-06 --channel cg=NZ --window 0.5:5.5 --gravity";
  const CliResult vc = run_cli("validate --wind file:" + quoted(wind_csv) + " --flight " +
                               quoted(csv) + common + " --model 4 --lag 20 --format json");
  const CliResult vn = run_cli("validate --wind file:" + quoted(wind_nc) + " --flight " +
                               quoted(nc) + common + " --model 4 --lag 20 --format json");
  ASSERT_EQ(vn.exit_code, 0) << vn.err;
  EXPECT_NEAR(sigma_of(vn.out, 4), sigma_of(vc.out, 4), 1e-9);

  // fit-lag on the NetCDF record: the accelerometer is model 4 with L = 20 1/s.
  const CliResult fit = run_cli("fit-lag --wind file:" + quoted(wind_nc) + " --flight " +
                                quoted(nc) + common + " --format json");
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  const double L = nlohmann::json::parse(fit.out)["lag_per_s"].get<double>();
  EXPECT_NEAR(L, 20, 0.02 * 20) << fit.out;
  std::printf("fit-lag on the NetCDF recorder: L = %.4g 1/s\n", L);

  // report reads the NetCDF record too.
  const std::string html = dir.path("r.html");
  const CliResult rep =
      run_cli("report --condition R191-06 --model 4 --lag 20 --wind file:" + quoted(wind_nc) +
              " --flight " + quoted(nc) + " --channel cg=NZ --out " + quoted(html));
  EXPECT_EQ(rep.exit_code, 0) << rep.err;
  EXPECT_TRUE(std::filesystem::exists(html));
}

TEST(FlightDataCommands, BatchReadsAFolderOfNetcdfWindsAsTheSameCsvs) {
  const TempDir csv_dir, nc_dir;
  for (int w = 0; w < 2; ++w) {
    std::vector<double> t, wg;
    std::string csv = "t [s], wg [ft/s]\n";
    for (int k = 0; k < 400; ++k) {
      t.push_back(0.02 * k);
      wg.push_back(8 * std::sin(0.03 * k * (w + 1)));
      csv += fmt::format("{}, {}\n", t.back(), wg.back());
    }
    csv_dir.write(fmt::format("w{}.csv", w), csv);
    NcFile f;
    f.dimensions = {{"time", t.size()}};
    f.variables.push_back({"time", {"time"}, t, NC_DOUBLE, {{"units", "seconds since 2024"}}, {}});
    f.variables.push_back({"wg", {"time"}, wg, NC_DOUBLE, {{"units", "ft/s"}}, {}});
    testing::write_netcdf(nc_dir.path(fmt::format("w{}.nc", w)), f);
  }
  const std::string args = " --model 1 --model 4 --lag 20 --station cg --station aft --format json";
  const CliResult c = run_cli("batch " + quoted(csv_dir.root().string()) + args);
  const CliResult n = run_cli("batch " + quoted(nc_dir.root().string()) + args);
  ASSERT_EQ(n.exit_code, 0) << n.err;
  const auto jc = nlohmann::json::parse(c.out), jn = nlohmann::json::parse(n.out);
  ASSERT_EQ(jn["records"].size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(jn["records"][r]["loads"], jc["records"][r]["loads"]) << r;  // bit for bit
  }
}

TEST(FlightDataCommands, EdrHazardAndCabinReadNetcdfAsTheSameCsv) {
  // A 60 s von Karman wind (EDR 0.3) and the model-1 c.g. load it gives, written once as CSV and
  // once as NetCDF in SI units (m/s, CF time): every command reads both to the same numbers
  // (the unit conversion is exact to a few ulps, so the JSON numbers agree to 1e-9 relative).
  const TempDir dir;
  const std::string wind_csv = dir.path("w.csv");
  ASSERT_EQ(run_cli("wind vonkarman:edr=0.3,L=2500 --condition R240-09 --duration 60 --seed 4 "
                    "--out " +
                    quoted(wind_csv))
                .exit_code,
            0);
  std::vector<double> t, wg_ms;
  {
    std::ifstream in(wind_csv);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line[0] == 't') continue;
      const auto comma = line.find(',');
      t.push_back(std::stod(line.substr(0, comma)));
      wg_ms.push_back(std::stod(line.substr(comma + 1)) * 0.3048);
    }
  }
  ASSERT_EQ(t.size(), 3001u);
  NcFile f;
  f.dimensions = {{"time", t.size()}};
  f.variables.push_back({"time", {"time"}, t, NC_DOUBLE, {{"units", "seconds since 2024"}}, {}});
  f.variables.push_back({"wg", {"time"}, wg_ms, NC_DOUBLE, {{"units", "m s-1"}}, {}});
  f.global_text = {{"gustload_sampling", "point"}};  // the CSV's directive, as NetCDF writes one
  const std::string wind_nc = dir.path("w.nc");
  testing::write_netcdf(wind_nc, f);
  const auto numbers_agree = [](const nlohmann::json& a, const nlohmann::json& b, auto& self,
                                const std::string& where) -> void {
    if (a.is_number() && b.is_number()) {
      const double x = a.get<double>(), y = b.get<double>();
      EXPECT_NEAR(x, y, 1e-9 * std::max(1.0, std::abs(x))) << where;
    } else if (a.is_structured()) {
      ASSERT_EQ(a.size(), b.size()) << where;
      for (auto it = a.begin(); it != a.end(); ++it) {
        const std::string key = a.is_object() ? it.key() : std::string();
        if (key == "wind" || key == "source") continue;  // the file names differ
        self(*it, a.is_object() ? b.at(key) : b[std::distance(a.begin(), it)], self,
             where + "/" + key);
      }
    } else if (a != b) {
      ADD_FAILURE() << where << ": " << a << " vs " << b;
    }
  };
  for (const std::string command :
       {"edr --condition R240-09",
        "hazard --condition R240-09 --model 1 --model 4 --lag 20 --station aft",
        "cabin --condition R240-09 --model 1 --model 4 --lag 20 --step-ft 20"}) {
    const CliResult c = run_cli(command + " --wind file:" + quoted(wind_csv) + " --format json");
    const CliResult n = run_cli(command + " --wind file:" + quoted(wind_nc) + " --format json");
    ASSERT_EQ(c.exit_code, 0) << command << c.err;
    ASSERT_EQ(n.exit_code, 0) << command << n.err;
    numbers_agree(nlohmann::json::parse(c.out), nlohmann::json::parse(n.out), numbers_agree,
                  command);
  }
}

TEST(FlightDataCommands, BadRecorderInputExitsOneNamingFileAndField) {
  const TempDir dir;
  const std::string header = "t [s],TAS [kt],AOA [deg],PITCH [deg],VS [ft/min]\n";
  const std::string channels =
      " --channel tas=TAS --channel alpha=AOA --channel theta=PITCH --channel hdot=VS";
  struct Case {
    const char* name;
    std::string body;
    std::string extra;
    const char* expected;
  };
  const Case cases[] = {
      {"unit.csv", "t [s],TAS [kt],AOA [g],PITCH [deg],VS [ft/min]\n0,400,2,2,0\n", "",
       "unit 'g' not accepted for alpha"},
      {"nan.csv", header + "0,400,2,2,0\n0.02,400,NaN,2,0\n", "",
       "line 3, column 3 (AOA [deg]): 'NaN' is not a finite number"},
      {"back.csv", header + "0,400,2,2,0\n0.04,400,2,2,0\n0.02,400,2,2,0\n", "",
       "line 4, column 1 (t [s]): time 0.02 s does not increase"},
      {"ok.csv", header + "0,400,2,2,0\n0.02,400,2,2,0\n", " --channel tass=X",
       "unknown channel 'tass' (did you mean 'tas'?)"},
  };
  for (const auto& c : cases) {
    const std::string path = dir.write(c.name, c.body);
    const CliResult r = run_cli("derive-wind --flight " + quoted(path) + channels + c.extra);
    EXPECT_EQ(r.exit_code, 1) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name;
  }
  // A NetCDF file without a time variable.
  NcFile f;
  f.dimensions = {{"n", 2}};
  f.variables.push_back({"TAS", {"n"}, {400, 400}, NC_DOUBLE, {{"units", "kt"}}, {}});
  const std::string nc = dir.path("notime.nc");
  testing::write_netcdf(nc, f);
  const CliResult r = run_cli("derive-wind --flight " + quoted(nc) + channels);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(nc + ": no time variable"), std::string::npos) << r.err;
  // --vane-offset-ft outside its range is a usage error naming the option.
  const CliResult off = run_cli("derive-wind --flight x.csv" + channels + " --vane-offset-ft 1e4");
  EXPECT_EQ(off.exit_code, 2);
  EXPECT_NE(off.err.find("--vane-offset-ft"), std::string::npos) << off.err;
}

}  // namespace
}  // namespace gustload
