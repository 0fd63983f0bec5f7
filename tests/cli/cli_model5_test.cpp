// Model 5 (Wagner and Kussner lift growth) and the plunge-only setting end to end: every command
// takes --model 5, --kussner 2 and --dof plunge, on the built-in aircraft and on a user TOML; the
// model command lists the aerodynamic lag poles with units; tuned-gust prints the Pratt-Walker
// load; the errors a user meets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/gust_loads_internal.hpp"
#include "cli_support.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/state_space.hpp"
#include "report_support.hpp"

namespace gustload::cli_model5_test {
namespace {

using testing::run_cli;

const std::string kExample = GUSTLOAD_SOURCE_DIR "/examples/synthetic/";

double json_max_abs_difference(const nlohmann::json& a, const nlohmann::json& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    d = std::max(d, std::abs(a[k].get<double>() - b[k].get<double>()));
  return d;
}

TEST(CliModel5, ModelCommandPrintsTheAerodynamicLagPolesWithUnits) {
  const testing::CliResult r = run_cli("model --condition R191-06 --model 5 --station fwd");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Kussner's poles are -b_j 2V/cbar exactly: 2 x 771 / 16.64 ft x 0.058 = 5.3742 1/s.
  EXPECT_NE(r.out.find("aerodynamic lag poles: Kussner -5.3742213, -33.727872, -224.23475 1/s"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("poles: -5.3742213, -33.727872, -224.23475, "), std::string::npos);
  EXPECT_NE(r.out.find("short period (of H's poles): wn = "), std::string::npos);
  const testing::CliResult j =
      run_cli("--format json model --condition R191-06 --model 5 --kussner 2");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto m = nlohmann::json::parse(j.out);  // one model: the object itself
  EXPECT_EQ(m["model"], 5);
  EXPECT_EQ(m["kussner_terms"], 2);
  EXPECT_EQ(m["table2_form"], false);
  EXPECT_EQ(m["transfer_function"]["poles_per_s"].size(), 6u);
  EXPECT_EQ(m["aerodynamic_lag"]["kussner_poles_per_s"].size(), 2u);
}

TEST(CliModel5, SimulatePlungeOnlyGivesEveryStationTheCgLoad) {
  const testing::CliResult r = run_cli(
      "--format json simulate --condition R191-06 --model 5 --model 4 --lag 20 --dof plunge "
      "--wind step:10@0.1 --duration 2 --station cg --station fwd --station aft");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["series"].size(), 6u);
  for (std::size_t m = 0; m < 2; ++m) {
    const auto& cg = j["series"][3 * m]["dn_g"];
    EXPECT_EQ(j["series"][3 * m]["dof"], "plunge");
    for (std::size_t s = 1; s < 3; ++s) EXPECT_EQ(j["series"][3 * m + s]["dn_g"], cg);
  }
  // Lift growth: at the step's sample (t = 0.1 s) model 5 has 0.086 g where model 1 plunge only
  // (K s/(s + lambda)) has its whole jump, 0.235 g; model 5 then rises towards model 1's decay.
  const testing::CliResult r1 = run_cli(
      "--format json simulate --condition R191-06 --model 5 --model 1 --dof plunge "
      "--wind step:10@0.1 --duration 0.4 --station cg");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto j1 = nlohmann::json::parse(r1.out);
  const auto& m5 = j1["series"][0]["dn_g"];
  const auto& m1 = j1["series"][1]["dn_g"];
  EXPECT_LT(m5[5].get<double>(), 0.4 * m1[5].get<double>());
  EXPECT_GT(m5[5].get<double>(), 0.0);
  EXPECT_GT(m5[15].get<double>(), 0.8 * m1[15].get<double>());
}

TEST(CliModel5, EveryStudyCommandTakesModelFiveOnAUserToml) {
  const std::string toml = " --aircraft " GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml ";
  const std::string wind = " --wind vonkarman:6,2500 --duration 20 ";
  const std::string figure = testing::write_temp("model5.svg", "");
  for (const std::string& command : std::vector<std::string>{
           "simulate --model 5" + wind, "cabin --model 5 --kussner 2" + wind,
           "hazard --model 5" + wind,
           "plot --model 5 --dof plunge --out " + testing::quoted(figure) + wind,
           "turbulence-loads --model 5 --station cg --station fwd",
           "tuned-gust --model 5 --fg 1 --station aft", "model --model 5 --dof plunge"}) {
    const testing::CliResult r = run_cli(toml + command);
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.err;
    EXPECT_FALSE(r.out.empty() && r.err.empty()) << command;
  }
}

TEST(CliModel5, OnTheImperialExampleTomlEveryCommandGivesTheBuiltInsNumbers) {
  // examples/aircraft/b757-200.toml is the built-in aircraft written out in the file's units (the
  // same doubles: CliAircraft.ImperialExampleGivesExactlyTheBuiltInConditions), so model 5 must
  // give the same JSON, digit for digit, through the file as through the built-in.
  const std::string toml = "--aircraft " GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml ";
  const std::string wind = " --wind file:" + kExample + "wind.csv ";
  const std::string flight = " --flight " + kExample + "flight.csv --channel cg=nz_cg ";
  for (const std::string& command : std::vector<std::string>{
           "simulate --model 5 --kussner 2 --station fwd" + wind,
           "validate --model 5 --dof plunge --channel aft=nz_aft" + wind + flight,
           "edr --model 5" + flight, "batch " + kExample + "wind.csv --model 5 --dt 0.05",
           "cabin --model 5" + wind, "hazard --model 5 --station fwd" + wind,
           "turbulence-loads --model 5 --kussner 2 --station aft",
           "tuned-gust --model 5 --fg 1 --station aft"}) {
    const std::string args = "--format json " + command + " --condition R240-09";
    const testing::CliResult built_in = run_cli(args);
    const testing::CliResult file = run_cli(toml + args);
    ASSERT_EQ(built_in.exit_code, 0) << command << "\n" << built_in.err;
    ASSERT_EQ(file.exit_code, 0) << command << "\n" << file.err;
    EXPECT_EQ(nlohmann::json::parse(file.out), nlohmann::json::parse(built_in.out)) << command;
    if (command.rfind("edr", 0) != 0) {  // edr's JSON does not name the model (its text does)
      EXPECT_TRUE(std::regex_search(built_in.out, std::regex(R"("model": ?5)"))) << command;
    }
  }
}

TEST(CliModel5, TunedGustPrintsThePrattWalkerLoadOfEachRowsGust) {
  const testing::CliResult r = run_cli(
      "--format json tuned-gust --condition R191-06 --fg 1 --model 1 --model 5 --station cg");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const FlightPoint p = resolve(boeing_757_200(), "R191-06");
  for (const auto& row : j["rows"]) {
    EXPECT_NEAR(row["pratt_walker_dn_g"].get<double>(),
                pratt_walker_dn(p, row["u_ds_tas_ftps"].get<double>()), 1e-14);
  }
  // The formula's own gust: H = 12.5 cbar (16.64 ft chord), mu of Eq. 10 = 61.36 (docs).
  EXPECT_NEAR(j["pratt_walker"]["h_ft"].get<double>(), 12.5 * p.mean_aerodynamic_chord_ft, 1e-12);
  EXPECT_NEAR(j["pratt_walker"]["mu"].get<double>(), 61.36, 5e-3);
  EXPECT_NEAR(j["pratt_walker"]["k_g"].get<double>(), 0.88 * 61.3639 / (5.3 + 61.3639), 1e-5);
  // Model 5's critical H at the c.g. is inside the range (335.6 ft), not at a bound.
  EXPECT_GT(j["rows"][1]["critical_h_ft"].get<double>(), 300.0);
  EXPECT_LT(j["rows"][1]["critical_h_ft"].get<double>(), 349.0);
  const testing::CliResult t =
      run_cli("tuned-gust --condition R191-06 --fg 1 --model 5 --kussner 2 --dof plunge");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find("PW dn"), std::string::npos);
  EXPECT_NE(t.out.find("5/K2/pl"), std::string::npos) << t.out;
}

TEST(CliModel5, TunedGustFindsTheForwardCriticalGustWhereThePhysicsPutsIt) {
  // At the forward station model 5's up-load peak still rises at 350 ft (the CS-25 bound is the
  // answer there); searched over 300-500 ft it is an interior maximum, H = 422.8 ft, 0.71020 g
  // (docs/gust-loads.md, from 30-500 ft).
  const std::string args =
      "--format json tuned-gust --condition R191-06 --fg 1 --model 5 --station fwd";
  const auto at_bound = nlohmann::json::parse(run_cli(args).out)["rows"][0];
  EXPECT_EQ(at_bound["critical_h_ft"].get<double>(), 350.0);
  const testing::CliResult wide = run_cli(args + " --h-min 300 --h-max 500");
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  const auto j = nlohmann::json::parse(wide.out);
  const auto row = j["rows"][0];
  EXPECT_NEAR(row["critical_h_ft"].get<double>(), 422.8, 0.5);
  EXPECT_NEAR(row["peak_abs_g"].get<double>(), 0.71020, 5e-6);
  EXPECT_EQ(row["peak_abs_g"], row["dn_max_g"]);  // the up load
  // A genuine maximum: inside the range, and the tuning curve is lower at both ends.
  const auto& h = j["curves"][0]["h_ft"];
  const auto& peak = j["curves"][0]["peak_abs_g"];
  EXPECT_LT(peak[0].get<double>(), row["peak_abs_g"].get<double>());
  EXPECT_LT(peak[peak.size() - 1].get<double>(), row["peak_abs_g"].get<double>());
  EXPECT_GT(row["critical_h_ft"].get<double>(), h[0].get<double>());
  EXPECT_LT(row["critical_h_ft"].get<double>(), h[h.size() - 1].get<double>());
}

TEST(CliModel5, TurbulenceLoadsOfTheTwoTermFormConvergeWithoutACutOff) {
  // The 2-term Kussner form is strictly proper (psi(0) = 0): A-bar and N0 exist without a cut-off;
  // the 3-term form keeps a direct feedthrough, so N0 needs one (null without).
  const testing::CliResult r = run_cli(
      "--format json turbulence-loads --condition R191-06 --model 5 --kussner 2 "
      "--max-frequency-hz none");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["rows"][0]["kussner_terms"], 2);
  EXPECT_GT(j["rows"][0]["n0_hz"].get<double>(), 1.0);
  const testing::CliResult r3 = run_cli(
      "--format json turbulence-loads --condition R191-06 --model 5 --max-frequency-hz none");
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  EXPECT_TRUE(nlohmann::json::parse(r3.out)["rows"][0]["n0_hz"].is_null());
}

TEST(CliModel5, ValidateAndEdrRecoverModelFivesOwnResponse) {
  // A "flight record" that is model 5's (2-term Kussner) response to the example wind, written by
  // simulate (17 significant digits): validate with the same model must find it to rounding, the
  // 3-term form must not (it differs by 5.3 mg sigma at the c.g.), and the EDR read from it through
  // model 5 must be the wind's own EDR (the deconvolution by the model's |H|^2 is exact then).
  const std::string wind = " --condition R240-09 --wind file:" + kExample + "wind.csv ";
  const std::string record = testing::temp_path("model5_record.csv");
  ASSERT_EQ(run_cli("simulate" + wind + "--model 5 --kussner 2 --station cg --station fwd --out " +
                    testing::quoted(record))
                .exit_code,
            0);
  const std::string flight = " --flight " + testing::quoted(record) +
                             " --channel cg=dn_m5_k2_cg --channel fwd=dn_m5_k2_fwd --window 10:50 ";
  const testing::CliResult own = run_cli("--format json validate" + wind + flight +
                                         "--model 5 --kussner 2 --model 4 --lag 20");
  ASSERT_EQ(own.exit_code, 0) << own.err;
  const auto rows = nlohmann::json::parse(own.out)["rows"];
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t s = 0; s < 2; ++s) {
    EXPECT_EQ(rows[s]["model"], 5);
    EXPECT_EQ(rows[s]["kussner_terms"], 2);
    EXPECT_LT(rows[s]["sigma_g"].get<double>(), 1e-12) << rows[s].dump();
    EXPECT_GT(rows[s]["corr"].get<double>(), 1 - 1e-12);
    EXPECT_GT(rows[2 + s]["sigma_g"].get<double>(), 0.01) << rows[2 + s].dump();  // model 4
  }
  const testing::CliResult three = run_cli("--format json validate" + wind + flight + "--model 5");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  EXPECT_GT(nlohmann::json::parse(three.out)["rows"][0]["sigma_g"].get<double>(), 1e-3);

  // The loads are the response to the wind's point samples (its '# sampling: point'), which
  // simulate's output does not state: the same sampling model is given for them.
  const testing::CliResult w = run_cli("--format json edr" + wind);
  const testing::CliResult a =
      run_cli("--format json edr --condition R240-09 --flight " + testing::quoted(record) +
              " --channel cg=dn_m5_k2_cg --model 5 --kussner 2 --sampling point");
  const testing::CliResult a3 =
      run_cli("--format json edr --condition R240-09 --flight " + testing::quoted(record) +
              " --channel cg=dn_m5_k2_cg --model 5 --sampling point");
  ASSERT_EQ(w.exit_code, 0) << w.err;
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(a3.exit_code, 0) << a3.err;
  const auto jw = nlohmann::json::parse(w.out), ja = nlohmann::json::parse(a.out);
  EXPECT_EQ(ja["method"], "acceleration");
  ASSERT_EQ(ja["windows"].size(), jw["windows"].size());
  // Measured: every 10-s window within 0.074 %, the mean within 0.011 %; the 3-term model,
  // deconvolving with the wrong |H|, is 1.0 % off.
  for (std::size_t k = 0; k < jw["windows"].size(); ++k) {
    const double e = jw["windows"][k]["edr_m23_per_s"].get<double>();
    EXPECT_NEAR(ja["windows"][k]["edr_m23_per_s"].get<double>(), e, 2e-3 * e) << k;
  }
  const double mean = jw["mean_edr_m23_per_s"].get<double>();
  EXPECT_NEAR(ja["mean_edr_m23_per_s"].get<double>(), mean, 5e-4 * mean);
  EXPECT_GT(std::abs(nlohmann::json::parse(a3.out)["mean_edr_m23_per_s"].get<double>() - mean),
            5e-3 * mean);
  // The table's header names the model and station the record was read through.
  const testing::CliResult text =
      run_cli("edr --condition R240-09 --flight " + testing::quoted(record) +
              " --channel cg=dn_m5_k2_cg --model 5 --kussner 2");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("# gustload edr (acceleration through model 5 (2-term Kussner) at cg "
                          "(d = 0 ft, column dn_m5_k2_cg)): B757-200 R240-09"),
            std::string::npos)
      << text.out;
}

TEST(CliModel5, FitLagSaysModelFiveHasNoLagToFit) {
  const std::string args = "fit-lag --condition R240-09 --wind file:" + kExample +
                           "wind.csv --flight " + kExample + "flight.csv --channel cg=nz_cg";
  const testing::CliResult r = run_cli(args + " --model 5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--model 5: fit-lag fits model 4's aerodynamic lag L; model 5 has no L to "
                       "fit (its lift growth is Wagner's and Kussner's functions"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("`gustload validate --model 5`"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  const testing::CliResult m1 = run_cli(args + " --model 1");
  EXPECT_EQ(m1.exit_code, 1);
  EXPECT_NE(m1.err.find("model 1 has no L to fit"), std::string::npos) << m1.err;
  const testing::CliResult m4 = run_cli("--format json " + args + " --model 4");
  ASSERT_EQ(m4.exit_code, 0) << m4.err;
  EXPECT_NEAR(nlohmann::json::parse(m4.out)["lag_per_s"].get<double>(), 20.0, 2.0);  // README
}

TEST(CliModel5, ReportAndPlotCarryModelFiveWithItsLabelsAndLoads) {
  // The report's and the figure's data are simulate's loads; the labels name the Kussner form,
  // and the report's canonical command line keeps --kussner and --dof (it reruns the report).
  const std::string study =
      " --condition R191-06 --model 5 --kussner 2 --dof plunge --model 1 --wind 1-cos:30,350@1 ";
  const testing::CliResult sim = run_cli("--format json simulate" + study + "--station cg");
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto series = nlohmann::json::parse(sim.out)["series"];
  const std::string html = testing::temp_path("model5.html");
  const testing::CliResult r =
      run_cli("report" + study + "--station cg --out " + testing::quoted(html));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto data = testing::embedded_report_data(testing::read_file(html));
  EXPECT_NE(data["command"].get<std::string>().find(
                "--model 5 --model 1 --dof plunge --kussner 2 --station cg"),
            std::string::npos)
      << data["command"];
  EXPECT_EQ(data["models"][0]["label"], "model 5 (2-term Kussner) plunge only");
  EXPECT_EQ(data["models"][0]["number"], 5);
  EXPECT_EQ(data["series"][0]["model"], 0);
  EXPECT_LT(json_max_abs_difference(data["series"][0]["dn_g"], series[0]["dn_g"]), 1e-12);
  EXPECT_LT(json_max_abs_difference(data["series"][1]["dn_g"], series[1]["dn_g"]), 1e-12);

  const std::string prefix = testing::temp_path("model5_plot");
  const testing::CliResult p =
      run_cli("plot" + study + "--out " + testing::quoted(prefix + ".svg") + " --script-out " +
              testing::quoted(prefix));
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_NE(testing::read_file(prefix + ".gp").find("title 'Model 5, 2-term Küssner, plunge"),
            std::string::npos)
      << testing::read_file(prefix + ".gp");
  std::stringstream csv(testing::read_file(prefix + ".csv"));
  std::size_t k = 0;
  double worst = 0;
  for (std::string line; std::getline(csv, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1);
    ASSERT_LT(k, series[0]["dn_g"].size());
    worst = std::max(worst, std::abs(std::stod(line.substr(c1 + 1, c2 - c1 - 1)) -
                                     series[0]["dn_g"][k++].get<double>()));
  }
  EXPECT_EQ(k, series[0]["dn_g"].size());
  EXPECT_LT(worst, 1e-9);  // the figure's data are written to 10 significant digits or more
}

TEST(CliModel5, BatchEqualsSimulateWhereTheEngineTakesModelFive) {
  // Pitch-plunge model 5 at h = 0.05 s and plunge only at 0.02 s (steps every engine takes,
  // docs/method.md "In the engines"): batch's peak and rms are simulate's to 1e-12 g.
  const std::string file = kExample + "wind.csv";
  for (const std::string& setting : {std::string("--dt 0.05"), std::string("--dt 0.05 --kussner 2"),
                                     std::string("--dt 0.02 --dof plunge")}) {
    const std::string models = " --model 5 --station cg --station aft " + setting;
    const testing::CliResult b =
        run_cli("--format json batch --condition R191-06 " + file + models + " --no-progress");
    const testing::CliResult s =
        run_cli("--format json simulate --condition R191-06 --wind file:" + file + models);
    ASSERT_EQ(b.exit_code, 0) << setting << "\n" << b.err;
    ASSERT_EQ(s.exit_code, 0) << setting << "\n" << s.err;
    const auto loads = nlohmann::json::parse(b.out)["records"][0]["loads"];
    const auto series = nlohmann::json::parse(s.out)["series"];
    ASSERT_EQ(loads.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      double peak = 0, sum2 = 0;
      for (const auto& v : series[i]["dn_g"]) {
        peak = std::max(peak, std::abs(v.get<double>()));
        sum2 += v.get<double>() * v.get<double>();
      }
      EXPECT_NEAR(loads[i]["peak_abs_g"].get<double>(), peak, 1e-12) << setting;
      EXPECT_NEAR(loads[i]["rms_g"].get<double>(), std::sqrt(sum2 / series[i]["dn_g"].size()),
                  1e-12)
          << setting;
    }
  }
}

TEST(CliModel5, BadSettingsAreNamedErrors) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"simulate --model 6 --wind step:1@0", "the model must be 1, 2, 3, 4 or 5"},
      {"simulate --model 1 --dof roll --wind step:1@0", "--dof 'roll'"},
      {"simulate --model 5 --kussner 4 --wind step:1@0", "--kussner"},
      {"simulate --model 1 --dof plunge --gravity --wind step:1@0", "pitch frozen"},
  };
  for (const auto& c : cases) {
    const testing::CliResult r = run_cli(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  }
  const testing::CliResult w = run_cli("simulate --model 1 --kussner 2 --wind step:1@0");
  EXPECT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.err.find("--kussner is ignored"), std::string::npos) << w.err;
}

}  // namespace
}  // namespace gustload::cli_model5_test
