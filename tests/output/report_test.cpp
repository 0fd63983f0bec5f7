// The HTML report through the library (report.hpp): one self-contained file whose embedded
// numbers are run_study's own, Fig. 12's transients, |H(jw)| against the closed form, Table 4
// recomputed from the embedded arrays, the legends, and atomic writing. The command line end to
// end is cli_report_test.cpp; the browser side (charts drawn, traces, console) is
// tests/output/report_browser_test.mjs.
#include "gustload/output/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <variant>
#include <vector>

#include "cli_support.hpp"
#include "gustload/analysis/exceedance.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/analysis/psd.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/output/report_study.hpp"
#include "gustload/wind/wind.hpp"
#include "report_support.hpp"

namespace {

using gustload::ModelSpec;
using gustload::ReportStudy;
using gustload::testing::embedded_report_data;
using nlohmann::json;

using gustload::testing::temp_path;

std::vector<ModelSpec> fig12_models() {
  return {ModelSpec::make(1), ModelSpec::make(2), ModelSpec::make(3), ModelSpec::make(4, 200),
          ModelSpec::make(4, 20)};
}

// The paper's Fig. 12 study: R191-06, centre station, step of +9.84 ft/s at 0.06 s, h = 0.02 s.
const ReportStudy& fig12_report_study() {
  static const ReportStudy study = [] {
    gustload::StudyRequest q;
    q.condition = "R191-06";
    q.models = fig12_models();
    q.stations = {"cg"};
    q.wind = gustload::WindSpec::parse("step:9.84@0.06");
    q.dt_s = 0.02;
    q.duration_s = 5;
    return gustload::compute_report_study(gustload::boeing_757_200(), q, std::nullopt, true);
  }();
  return study;
}

const std::string& fig12_html() {
  static const std::string html =
      gustload::report_html(fig12_report_study(), "gustload report (test)");
  return html;
}

std::vector<double> numbers(const json& array) {
  std::vector<double> v;
  for (const auto& x : array) v.push_back(x.is_null() ? NAN : x.get<double>());
  return v;
}

const json& table_titled(const json& data, const std::string& start) {
  for (const auto& t : data["tables"]) {
    if (t["title"].get<std::string>().rfind(start, 0) == 0) return t;
  }
  ADD_FAILURE() << "no table titled '" << start << "...'";
  static const json none;
  return none;
}

TEST(Report, CertificationTablesAreTheGustLoadsLibrarys) {
  // The report's CS-25.341 tables are turbulence_loads and tuned_gust of the study's condition,
  // models and stations (the built-in aircraft has no certification data: F_g = 1, said so).
  const json data = embedded_report_data(fig12_html());
  const json& turbulence = table_titled(data, "Continuous turbulence, CS-25.341(b)");
  const json& tuned = table_titled(data, "Tuned 1-cos gust, CS-25.341(a), F_g = 1");
  ASSERT_EQ(turbulence["rows"].size(), 5u);
  ASSERT_EQ(tuned["rows"].size(), 5u);
  gustload::TurbulenceLoadsRequest t;
  t.condition = "R191-06";
  t.models = fig12_models();
  const auto r = gustload::turbulence_loads(gustload::boeing_757_200(), t);
  EXPECT_NEAR(std::stod(turbulence["rows"][0][2].get<std::string>()), r.rows[0].a_bar_g_per_ftps,
              1e-5 * r.rows[0].a_bar_g_per_ftps);
  EXPECT_NE(turbulence["note"].get<std::string>().find("cut-off 25 Hz"), std::string::npos);
  gustload::TunedGustRequest g;
  g.condition = "R191-06";
  g.models = {ModelSpec::make(3)};
  g.fg = 1;
  const auto tg = gustload::tuned_gust(gustload::boeing_757_200(), g);
  EXPECT_NEAR(std::stod(tuned["rows"][2][4].get<std::string>()), tg.rows[0].response.peak_abs_g(),
              1e-4 * tg.rows[0].response.peak_abs_g());
  EXPECT_NE(tuned["note"].get<std::string>().find("F_g = 1"), std::string::npos);
}

TEST(Report, IsOneSelfContainedFile) {
  const std::string& html = fig12_html();
  ASSERT_GT(html.size(), 50'000u);  // uPlot alone is ~51 kB minified
  // Nothing loaded from elsewhere: no src/href to a URL, no external script, style or import.
  const std::regex external(R"((src|href)\s*=\s*["']?\s*(https?:)?//)", std::regex::icase);
  EXPECT_FALSE(std::regex_search(html, external));
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
  EXPECT_EQ(html.find("url(http"), std::string::npos);
  // The charting library is embedded (uPlot's banner), the template's markers are all replaced.
  EXPECT_NE(html.find("var uPlot="), std::string::npos);
  EXPECT_EQ(html.find("/*GUSTLOAD:"), std::string::npos);
  EXPECT_NE(html.find("The MIT License"), std::string::npos);  // uPlot's licence travels with it
  // wind, load at cg, |H| at cg, the cabin envelope (B757: aft to fwd)
  EXPECT_EQ(gustload::report_chart_count(fig12_report_study()), 4u);
}

TEST(Report, EmbedsExactlyTheNumbersOfRunStudy) {
  const json data = embedded_report_data(fig12_html());
  // The same study through run_study on a wind made here.
  const gustload::Aircraft& aircraft = gustload::boeing_757_200();
  gustload::WindContext wc;
  wc.true_airspeed_ftps = gustload::resolve(aircraft, "R191-06").true_airspeed_ftps;
  wc.dt_s = 0.02;
  wc.duration_s = 5;
  const gustload::StudyResult study = gustload::run_study(
      aircraft, "R191-06", fig12_models(), {0.0}, gustload::make_wind("step:9.84@0.06", wc));

  EXPECT_EQ(numbers(data["time"]["t_s"]), study.t_s);  // bit for bit: shortest round-trip JSON
  EXPECT_EQ(numbers(data["time"]["wg_ftps"]), study.wg_ftps);
  ASSERT_EQ(data["series"].size(), study.series.size());
  ASSERT_EQ(data["series"].size(), 5u);
  for (std::size_t k = 0; k < study.series.size(); ++k) {
    EXPECT_EQ(numbers(data["series"][k]["dn_g"]), study.series[k].dn_g) << "series " << k;
    EXPECT_EQ(data["series"][k]["model"].get<std::size_t>(), k);
    EXPECT_EQ(data["series"][k]["station"].get<std::size_t>(), 0u);
  }
  ASSERT_EQ(data["stations"].size(), 1u);
  EXPECT_EQ(data["stations"][0]["name"], "cg");
  EXPECT_EQ(data["schema"], "gustload-report-1");
  EXPECT_EQ(data["command"], "gustload report (test)");
  // The paper's legend (Fig. 12).
  EXPECT_EQ(data["models"][0]["legend"], "Model 1");
  EXPECT_EQ(data["models"][3]["legend"], "Model 4, L = 200 s\u207b\u00b9");
  EXPECT_EQ(data["models"][4]["legend"], "Model 4, L = 20 s\u207b\u00b9");
}

TEST(Report, ShowsTheFig12Transients) {
  // The paper on Fig. 12: at the step (t = 0.06 s) models 1 and 2 reach about +0.23 g, model 4
  // with L = 200 1/s -0.10 g (out of phase), with L = 20 1/s +0.12 g (in phase); model 3
  // anticipates by one sample. Read off a figure: 0.01 g.
  const json data = embedded_report_data(fig12_html());
  const auto dn = [&](std::size_t model, std::size_t k) {
    return data["series"][model]["dn_g"][k].get<double>();
  };
  const std::size_t k_step = 3;  // t = 0.06 s at h = 0.02 s
  EXPECT_NEAR(data["time"]["t_s"][k_step].get<double>(), 0.06, 1e-12);
  EXPECT_NEAR(dn(3, k_step), -0.10, 0.01);
  EXPECT_NEAR(dn(4, k_step), +0.12, 0.01);
  EXPECT_LT(dn(2, k_step - 1), -0.1);  // model 3, one sample early, upward
  EXPECT_EQ(dn(0, k_step - 1), 0.0);   // model 1 does not anticipate
  EXPECT_EQ(data["models"][2]["anticipation_samples"], 1);
  // The peak table: model 1's largest load is the step's +0.23 g at t = 0.06 s (the paper), model
  // 3's smallest the anticipating -0.35 g at 0.04 s.
  const json& peaks = table_titled(data, "Peak loads");
  ASSERT_EQ(peaks["rows"].size(), 5u);
  EXPECT_NEAR(std::stod(peaks["rows"][0][2].get<std::string>()), 0.23, 0.01);
  EXPECT_EQ(peaks["rows"][0][3], "0.06");
  EXPECT_NEAR(std::stod(peaks["rows"][2][4].get<std::string>()), -0.35, 0.01);
  EXPECT_EQ(peaks["rows"][2][5], "0.04");
}

TEST(Report, FrequencyResponseIsTheClosedFormOfTable2) {
  // |H(jw)| of model 1 at the c.g. from the closed form K (eta3 s^2 + eta2 s + eta1) /
  // (s^2 + lambda1 s + lambda0) (coefficients.hpp), evaluated here from the coefficients.
  const json data = embedded_report_data(fig12_html());
  const gustload::ModelCoefficients c = gustload::model_coefficients(
      gustload::resolve(gustload::boeing_757_200(), "R191-06"), ModelSpec::make(1));
  const std::vector<double> w = numbers(data["frequency"]["omega_rad_per_s"]);
  // 50 points per decade from 0.01 rad/s to 10^4 rad/s: the decade above the one holding the
  // fastest of the poles and pi/h = 157 rad/s (10^ceil(log10(157) + 1)).
  ASSERT_EQ(w.size(), 301u);
  EXPECT_EQ(w.front(), 1e-2);
  EXPECT_EQ(w.back(), 1e4);
  EXPECT_NEAR(w[50], 0.1, 1e-15);
  const json& response = data["frequency"]["responses"][0];
  ASSERT_EQ(response["model"], 0);
  ASSERT_EQ(response["station"], 0);
  const std::vector<double> magnitude = numbers(response["continuous"]);
  const std::vector<double> discrete = numbers(response["discrete"]);
  ASSERT_EQ(magnitude.size(), w.size());
  ASSERT_EQ(discrete.size(), w.size());
  const double nyquist = data["frequency"]["nyquist_rad_per_s"].get<double>();
  EXPECT_NEAR(nyquist, M_PI / 0.02, 1e-9);
  for (std::size_t i = 0; i < w.size(); i += 25) {
    const std::complex<double> s(0.0, w[i]);
    const std::complex<double> H = c.K_g_s_per_ft * (c.eta3 * s * s + c.eta2 * s + c.eta1) /
                                   (s * s + c.lambda1_per_s * s + c.lambda0_per_s2);
    EXPECT_NEAR(magnitude[i], std::abs(H), 1e-9 * std::abs(H)) << "w = " << w[i];
    // The triangle hold is exact for ramps: far below Nyquist it matches H (here within 0.1%
    // up to 1 rad/s); above Nyquist there is no discrete value.
    if (w[i] <= 1.0) {
      EXPECT_NEAR(discrete[i], std::abs(H), 1e-3 * std::abs(H)) << "w = " << w[i];
    }
    if (w[i] > nyquist) {
      EXPECT_TRUE(std::isnan(discrete[i])) << "w = " << w[i];
    } else {
      EXPECT_FALSE(std::isnan(discrete[i])) << "w = " << w[i];
    }
  }
}

TEST(Report, OneChartPerStationWithEveryModel) {
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
  q.stations = {"fwd", "cg", "aft"};
  q.wind = gustload::WindSpec::parse("1-cos:20,350");
  const ReportStudy rs =
      gustload::compute_report_study(gustload::boeing_757_200(), q, std::nullopt, true);
  EXPECT_EQ(gustload::report_chart_count(rs), 8u);  // wind + (load + |H|) x 3 stations + cabin
  const json data = embedded_report_data(gustload::report_html(rs, "x"));
  ASSERT_EQ(data["stations"].size(), 3u);
  EXPECT_EQ(data["stations"][0]["d_ft"].get<double>(), 65.21);  // Table 1 station positions
  EXPECT_EQ(data["stations"][2]["d_ft"].get<double>(), -52.89);
  EXPECT_EQ(data["stations"][0]["legend"], "fwd (d = +65.21 ft)");
  EXPECT_EQ(data["series"].size(), 6u);
  EXPECT_EQ(data["frequency"]["responses"].size(), 6u);
  // Poles are shared by all stations (Eq. 16); zeros move with d. Model 1's poles are the short
  // period's, the roots of s^2 + lambda1 s + lambda0 (computed here by the quadratic formula).
  const json& pz = table_titled(data, "Poles and zeros");
  ASSERT_EQ(pz["rows"].size(), 6u);
  EXPECT_EQ(pz["rows"][0][2], pz["rows"][1][2]);
  EXPECT_NE(pz["rows"][0][3], pz["rows"][1][3]);
  const gustload::ModelCoefficients c = gustload::model_coefficients(
      gustload::resolve(gustload::boeing_757_200(), "R240-09"), ModelSpec::make(1));
  const double re = -c.lambda1_per_s / 2;
  const double im = std::sqrt(c.lambda0_per_s2 - re * re);
  EXPECT_EQ(pz["rows"][0][2], fmt::format("{:.6g} \u00b1 {:.6g}j", re, im));
  EXPECT_EQ(pz["rows"][0][4], "0");  // model 1: numerator and denominator of degree 2
  EXPECT_TRUE(data["flight"].is_null());
}

TEST(Report, EmbedsTheExactCabinEnvelopeWithTheNamedStations) {
  // The chart's axis merges every model's listed stations; at each, the embedded max and min are
  // the loads of run_study at that station maximised over time (an independent brute force: one
  // simulated series per station), to the rounding of the affine combination (1e-12 g).
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(3), ModelSpec::make(4, 20)};
  q.stations = {"cg"};
  q.wind = gustload::WindSpec::parse("vonkarman:6,2500");
  q.duration_s = 20;
  const gustload::Aircraft& a = gustload::boeing_757_200();
  const ReportStudy rs = gustload::compute_report_study(a, q, std::nullopt, true);
  ASSERT_TRUE(rs.cabin_grid.has_value());
  EXPECT_EQ(rs.cabin_grid->from_ft, -52.89);  // Table 1: the aft and forward accelerometers
  EXPECT_EQ(rs.cabin_grid->to_ft, 65.21);
  const json data = embedded_report_data(gustload::report_html(rs, "x"));
  const json& cabin = data["cabin"];
  ASSERT_FALSE(cabin.is_null());
  const std::vector<double> d = numbers(cabin["stations_ft"]);
  ASSERT_GE(d.size(), 119u);  // the 1 ft grid alone: -52.89 .. 65.21
  EXPECT_TRUE(std::is_sorted(d.begin(), d.end()));
  std::vector<std::string> station_texts;
  for (double x : d) station_texts.push_back(fmt::format("{}", x));
  const gustload::StudyResult brute = gustload::run_study(a, q.condition, q.models, d, rs.wind);
  ASSERT_EQ(cabin["envelopes"].size(), 3u);
  for (std::size_t m = 0; m < 3; ++m) {
    const std::vector<double> hi = numbers(cabin["envelopes"][m]["dn_max_g"]);
    const std::vector<double> lo = numbers(cabin["envelopes"][m]["dn_min_g"]);
    const std::vector<double> rms = numbers(cabin["envelopes"][m]["rms_g"]);
    ASSERT_EQ(hi.size(), d.size());
    for (std::size_t j = 0; j < d.size(); ++j) {
      const std::vector<double>& dn = brute.series[m * d.size() + j].dn_g;
      EXPECT_NEAR(hi[j], *std::max_element(dn.begin(), dn.end()), 1e-12) << m << " d " << d[j];
      EXPECT_NEAR(lo[j], *std::min_element(dn.begin(), dn.end()), 1e-12) << m << " d " << d[j];
      double sum = 0;
      for (double x : dn) sum += x * x;
      EXPECT_NEAR(rms[j], std::sqrt(sum / static_cast<double>(dn.size())), 1e-12);
    }
    // Every breakpoint of the model's own envelope is on the axis.
    for (const gustload::EnvelopeStation& s : rs.cabin[m].stations) {
      EXPECT_TRUE(std::binary_search(d.begin(), d.end(), s.station_ft)) << s.station_ft;
    }
  }
  // The named stations of Table 1 inside the cabin, for the chart's markers.
  ASSERT_EQ(cabin["named"].size(), a.stations.size());
  const json& worst = table_titled(data, "Worst stations along the cabin");
  ASSERT_EQ(worst["rows"].size(), 3u);
  EXPECT_EQ(worst["section"], "cabin");
}

TEST(Report, AnAircraftWithOnlyTheCgHasNoCabinEnvelope) {
  gustload::Aircraft a = gustload::boeing_757_200();
  a.stations = {};
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1)};
  q.stations = {"cg"};
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.duration_s = 2;
  const ReportStudy rs = gustload::compute_report_study(a, q, std::nullopt, true);
  EXPECT_FALSE(rs.cabin_grid.has_value());
  EXPECT_EQ(gustload::report_chart_count(rs), 3u);
  EXPECT_TRUE(embedded_report_data(gustload::report_html(rs, "x"))["cabin"].is_null());
  // A grid given explicitly still works (the span need not hold named stations).
  const ReportStudy given =
      gustload::compute_report_study(a, q, std::nullopt, true, gustload::CabinGrid{-10, 10, 5});
  ASSERT_EQ(given.cabin.size(), 1u);
  EXPECT_EQ(given.cabin[0].stations.front().station_ft, -10);
}

// A hand-made record: a sine wind and an accelerometer trace 0.1 sin(3 t) g, both at 0.02 s for
// 10 s.
std::pair<std::string, std::string> write_flight_files(const std::string& tag) {
  const std::string wind = temp_path(tag + "_wind.csv"), flight = temp_path(tag + "_flight.csv");
  std::ofstream w(wind), f(flight);
  w << "t [s],wg [ft/s]\n";
  f << "t [s],nz_cg [g]\n";
  for (int k = 0; k <= 500; ++k) {
    const double t = k * 0.02;
    w << t << "," << 5 * std::sin(2 * t) << "\n";
    f << t << "," << 0.1 * std::sin(3 * t) << "\n";
  }
  return {wind, flight};
}

TEST(Report, OverlaysFlightDataAndComputesTable4) {
  const auto [wind, flight] = write_flight_files("report");
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
  q.wind = gustload::WindSpec::parse("file:" + wind);
  gustload::ValidationStudy v;
  v.flight_path = flight;
  v.channels = {"cg=nz_cg"};
  v.windows = {gustload::parse_window("2:8")};
  const ReportStudy rs = gustload::compute_report_study(gustload::boeing_757_200(), q, v, false);
  EXPECT_EQ(gustload::report_chart_count(rs), 4u);  // wind, load and |H| at cg, the cabin
  const json data = embedded_report_data(gustload::report_html(rs, "x"));
  ASSERT_FALSE(data["flight"].is_null());
  EXPECT_EQ(data["flight"]["source"], flight);
  const std::vector<double> t = numbers(data["time"]["t_s"]);
  const std::vector<double> recorded = numbers(data["flight"]["channels"][0]["dn_g"]);
  ASSERT_EQ(recorded.size(), t.size());
  for (std::size_t k = 0; k < t.size(); k += 50)
    EXPECT_NEAR(recorded[k], 0.1 * std::sin(3 * t[k]), 1e-6);
  // Table 4's sigma, recomputed here from the embedded arrays: population standard deviation of
  // model - flight over 2 <= t <= 8 s.
  const json& table4 = table_titled(data, "Standard deviation of error difference");
  for (std::size_t m = 0; m < 2; ++m) {
    const std::vector<double> model = numbers(data["series"][m]["dn_g"]);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] < 2 - 1e-9 || t[k] > 8 + 1e-9) continue;
      const double e = model[k] - recorded[k];
      sum += e;
      sum2 += e * e;
      ++n;
    }
    EXPECT_EQ(n, 301);
    const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    EXPECT_NEAR(std::stod(table4["rows"][0][3 + m].get<std::string>()), sigma, 5e-4 * sigma + 1e-6);
  }
}

TEST(Report, NoTextInTheDataCanEndItsScriptBlock) {
  // The command (any text) goes into the JSON block: a "</script>" in it must not end the block.
  const std::string command = "gustload report --title '</script><script>alert(1)</script>'";
  const std::string html = gustload::report_html(fig12_report_study(), command);
  EXPECT_EQ(embedded_report_data(html)["command"], command);
  EXPECT_EQ(html.find("</script><script>alert(1)"), std::string::npos);
}

TEST(Report, WriteReportWritesTheHtmlAtomicallyOrNothing) {
  const std::string path = temp_path("written.html");
  gustload::write_report(path, fig12_report_study(), "gustload report (test)");
  EXPECT_EQ(gustload::testing::read_file(path), fig12_html());
  // A missing directory: InputError before anything is written.
  const std::string missing = temp_path("no-such-dir/report.html");
  const std::string message = gustload::testing::error_of(
      [&] { gustload::write_report(missing, fig12_report_study(), "x"); });
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(missing));
  // The target must not be one of the run's inputs.
  const std::string input = temp_path("input.csv");
  std::ofstream(input) << "t [s],wg [ft/s]\n0,0\n";
  EXPECT_NE(gustload::testing::error_of(
                [&] { gustload::write_report(input, fig12_report_study(), "x", {input}); }),
            "");
  EXPECT_EQ(gustload::testing::read_file(input), "t [s],wg [ft/s]\n0,0\n");
}

TEST(Report, LegendsAreThePapers) {
  using gustload::LegendText;
  // Fig. 12's key: "Model 1", "Model 4, L = 20 s^-1".
  EXPECT_EQ(gustload::paper_model_legend(ModelSpec::make(1), LegendText::unicode), "Model 1");
  EXPECT_EQ(gustload::paper_model_legend(ModelSpec::make(4, 20), LegendText::unicode),
            "Model 4, L = 20 s\u207b\u00b9");
  EXPECT_EQ(gustload::paper_model_legend(ModelSpec::make(4, 0.5), LegendText::gnuplot),
            "Model 4, L = 0.5 s^{-1}");
  EXPECT_EQ(gustload::paper_model_legend(ModelSpec::make(4, 20, true), LegendText::unicode),
            "Model 4, L = 20 s\u207b\u00b9, with g sin \u03b8\u2080");
  EXPECT_EQ(gustload::station_legend("fwd", 65.21), "fwd (d = +65.21 ft)");
  EXPECT_EQ(gustload::station_legend("aft", -52.89), "aft (d = -52.89 ft)");
  EXPECT_EQ(gustload::station_legend("cg", 0), "cg (d = 0 ft)");
  EXPECT_EQ(gustload::station_legend("", 12), "d = +12 ft");
  EXPECT_EQ(gustload::station_slug("fwd", 65.21), "fwd");
  EXPECT_EQ(gustload::station_slug("", 12.5), "d+12.5ft");
  EXPECT_EQ(gustload::station_slug("", -3), "d-3ft");
  // Shortest round-trip decimals.
  EXPECT_EQ(gustload::shortest_decimal(0.06), "0.06");
  EXPECT_EQ(gustload::shortest_decimal(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(gustload::shortest_decimal(1e8), "1e+08");
}

}  // namespace

// The spectra section (report --spectra): a minute of von Karman turbulence at R240-09, models 1
// and 4 (L = 20 1/s) at fwd and cg.
struct SpectraStudy {
  gustload::StudyRequest request;
  ReportStudy rs;
  std::optional<gustload::TurbulenceSpec> turbulence;
};

const SpectraStudy& spectra_study() {
  static const SpectraStudy s = [] {
    SpectraStudy out;
    gustload::StudyRequest& q = out.request;
    q.condition = "R240-09";
    q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
    q.stations = {"fwd", "cg"};
    q.wind = gustload::WindSpec::parse("vonkarman:6,2500");
    q.duration_s = 60;
    q.seed = 7;
    out.turbulence = std::get<gustload::TurbulenceWind>(q.wind.kind).turbulence;
    out.rs = gustload::compute_report_study(gustload::boeing_757_200(), q, std::nullopt, true);
    out.rs.spectra = gustload::report_spectra(out.rs, out.turbulence);
    return out;
  }();
  return s;
}

TEST(Report, SpectraSectionIsAbsentWithoutTheOption) {
  EXPECT_FALSE(fig12_report_study().spectra);
  EXPECT_TRUE(embedded_report_data(fig12_html())["spectra"].is_null());
  EXPECT_EQ(gustload::report_chart_count(fig12_report_study()), 4u);  // no spectra charts
}

TEST(Report, SpectraExceedanceIsTheExceedanceCommandsCountOfTheSameRecord) {
  // `gustload exceedance --wind SPEC` counts one synthetic record of the spec, seed and duration
  // (the first record's seed is the request's: batch_files.hpp), which is the report study's
  // wind; on the section's levels its rates and Rice's curve are the section's, exactly.
  const SpectraStudy& s = spectra_study();
  EXPECT_EQ(gustload::report_chart_count(s.rs), 10u);  // wind, (load, |H|, exceedance, PSD) x 2,
                                                       // cabin
  const json data = embedded_report_data(gustload::report_html(s.rs, "x"));
  const json& sp = data["spectra"];
  ASSERT_TRUE(sp.is_object());
  const std::vector<double> levels = numbers(sp["levels_g"]);
  // The level step: the largest 1-2-5 step giving at least 40 levels to the largest |dn|.
  double peak = 0;
  for (const auto& series : s.rs.study.series) {
    for (double x : series.dn_g) peak = std::max(peak, std::fabs(x));
  }
  ASSERT_GE(levels.size(), 41u);
  const double step = levels[1];
  EXPECT_LE(step, peak / gustload::kReportSpectraLevels);
  EXPECT_GT(step * 2.5, peak / gustload::kReportSpectraLevels);  // the next 1-2-5 step is too big
  EXPECT_EQ(levels.back(), step * static_cast<double>(levels.size() - 1));

  gustload::ExceedanceRequest q;
  q.batch.condition = s.request.condition;
  q.batch.models = s.request.models;
  q.batch.stations = s.request.stations;
  q.batch.dt_s = s.request.dt_s;
  q.batch.synthetic = 1;
  q.batch.synthetic_wind = s.request.wind;
  q.batch.duration_s = s.request.duration_s;
  q.batch.seed = s.request.seed;
  q.batch.threads = 1;
  q.levels_g = levels;
  const gustload::ExceedanceResult r = gustload::exceedance(gustload::boeing_757_200(), q);
  ASSERT_EQ(r.rows.size(), 4u);
  ASSERT_EQ(sp["exceedance"].size(), 4u);
  EXPECT_EQ(sp["duration_s"].get<double>(), r.rows[0].counts.duration_s());
  EXPECT_EQ(sp["turbulence"], r.turbulence->label());
  for (std::size_t k = 0; k < 4; ++k) {
    const json& row = sp["exceedance"][k];
    const gustload::LevelCrossings& c = r.rows[k].counts;
    EXPECT_EQ(row["model"].get<std::size_t>(), k / 2);
    EXPECT_EQ(row["station"].get<std::size_t>(), k % 2);
    EXPECT_EQ(numbers(row["up_per_hour"]), c.per_hour(c.up)) << "row " << k;
    EXPECT_EQ(numbers(row["down_per_hour"]), c.per_hour(c.down)) << "row " << k;
    EXPECT_GT(c.up[0], 10u) << "a minute of turbulence crosses 0 often";
    ASSERT_TRUE(r.rows[k].sigma_g);
    EXPECT_EQ(row["sigma_g"].get<double>(), *r.rows[k].sigma_g);
    EXPECT_EQ(row["n0_hz"].get<double>(), *r.rows[k].n0_hz);
    EXPECT_EQ(numbers(row["rice_up_per_hour"]), r.rows[k].rice_up_per_hour);
  }
}

TEST(Report, SpectraPsdIsThePsdCommandsEstimateDecimated) {
  // Each load's Welch PSD (psd.hpp's psd with the default settings, as `gustload psd` runs it) and
  // its sampled model spectrum (study_psd) at the frequencies log_spaced_indices keeps, 8 a
  // decade as the psd text table shows them.
  const SpectraStudy& s = spectra_study();
  const json data = embedded_report_data(gustload::report_html(s.rs, "x"));
  const json& psd = data["spectra"]["psd"];
  const gustload::PsdResult full =
      gustload::study_psd(s.rs.study, s.turbulence, gustload::PsdOptions{});
  const std::vector<double>& f = full.series[0].welch.frequency_hz;
  const std::vector<std::size_t> kept = gustload::log_spaced_indices(f, 8);
  const std::vector<double> shown = numbers(psd["frequency_hz"]);
  ASSERT_EQ(shown.size(), kept.size());
  EXPECT_EQ(psd["frequencies"].get<std::size_t>(), f.size());
  // About 8 a decade over the band (and the last frequency), far fewer than the estimate has.
  const double decades = std::log10(f.back() / f.front());
  EXPECT_LE(static_cast<double>(shown.size()), 8 * decades + 2);
  EXPECT_LT(shown.size(), f.size());
  ASSERT_EQ(psd["series"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const gustload::PsdEstimate own =
        gustload::psd(s.rs.study.series[k].dn_g, s.rs.study.dt_s, gustload::PsdOptions{});
    const std::vector<double> p = numbers(psd["series"][k]["psd"]);
    const std::vector<double> model = numbers(psd["series"][k]["sampled"]);
    ASSERT_EQ(p.size(), kept.size());
    ASSERT_EQ(model.size(), kept.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      EXPECT_EQ(shown[i], f[kept[i]]);
      EXPECT_EQ(p[i], own.psd[kept[i]]) << "series " << k << ", f = " << shown[i];
      EXPECT_EQ(model[i], full.series[k + 1].sampled[kept[i]]);
    }
  }
}

TEST(Report, SpectraOfAWindOfNoSpectrumHaveNoRiceCurveNorModel) {
  // Fig. 12's step: the counts are there, Rice's curve and the model PSD are null.
  gustload::StudyRequest q;
  q.condition = "R191-06";
  q.models = fig12_models();
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.duration_s = 5;
  ReportStudy rs =
      gustload::compute_report_study(gustload::boeing_757_200(), q, std::nullopt, true);
  rs.spectra = gustload::report_spectra(rs, std::nullopt);
  EXPECT_EQ(gustload::report_chart_count(rs), 6u);  // wind, load, |H|, exceedance, PSD at cg
  const json sp = embedded_report_data(gustload::report_html(rs, "x"))["spectra"];
  ASSERT_EQ(sp["exceedance"].size(), 5u);
  EXPECT_TRUE(sp["turbulence"].is_null());
  for (const json& row : sp["exceedance"]) {
    EXPECT_TRUE(row["rice_up_per_hour"].is_null());
    EXPECT_TRUE(row["sigma_g"].is_null());
  }
  for (const json& row : sp["psd"]["series"]) EXPECT_TRUE(row["sampled"].is_null());
}
