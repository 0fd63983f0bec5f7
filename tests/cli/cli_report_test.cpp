// End to end through the gustload binary: `gustload report` and `gustload plot` parse, call the
// library (report.hpp, figure.hpp; tested in report_test.cpp and figure_test.cpp) and print:
// the summaries, the canonical command line in the report's header, and the error messages.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.hpp"
#include "report_support.hpp"

namespace {

using gustload::testing::embedded_report_data;
using gustload::testing::read_file;
using gustload::testing::run_cli;
using nlohmann::json;

// The README's Fig. 12 study: R191-06, centre station, step of +9.84 ft/s at 0.06 s, h = 0.02 s.
const std::string kFig12Args =
    "--condition R191-06 --model 1 --model 2 --model 3 --model 4 --lag 200 --lag 20 --station cg "
    "--wind step:9.84@0.06 --duration 5";

using gustload::testing::temp_path;

TEST(CliReport, WritesTheReportAndSummarisesIt) {
  const std::string path = temp_path("three.html");
  const auto r = run_cli(
      "report --condition R240-09 --model 1 --model 4 --lag 20 --station fwd --station cg "
      "--station aft --wind 1-cos:20,350 --out " +
      path + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(r.out);
  EXPECT_EQ(summary["out"], std::filesystem::absolute(path).lexically_normal().string());
  EXPECT_EQ(summary["plots"], 8);  // wind + (load + |H|) x 3 stations + the cabin envelope
  EXPECT_EQ(summary["series"], 6);
  // The header shows the options as one canonical command line (defaults written out).
  const json data = embedded_report_data(read_file(path));
  EXPECT_EQ(data["command"],
            "gustload report --condition R240-09 --model 1 --model 4 --lag 20 --station fwd "
            "--station cg --station aft --wind 1-cos:20,350 --dt 0.02 --out " +
                path);
  EXPECT_EQ(data["stations"].size(), 3u);
}

TEST(CliReport, WritesToStdoutWithOutDash) {
  const auto r = run_cli("report " + kFig12Args + " --out -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(embedded_report_data(r.out)["series"].size(), 5u);
}

// With --out - stdout is the page alone, --format json or not: a JSON summary after it (as once
// printed) made stdout neither HTML nor JSON (issue 25).
TEST(CliReport, WritesOnlyThePageToStdoutWithOutDashAndJsonFormat) {
  const auto r = run_cli("report " + kFig12Args + " --out - --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string end = "</html>\n";
  ASSERT_GE(r.out.size(), end.size());
  const std::string tail = r.out.substr(r.out.size() - std::min<std::size_t>(r.out.size(), 80));
  EXPECT_EQ(tail.substr(tail.size() - end.size()), end) << tail;
  EXPECT_TRUE(r.out == run_cli("report " + kFig12Args + " --out -").out) << tail;
}

TEST(CliReport, SpectraAddTheLoadSpectraSection) {
  // --spectra adds an exceedance and a PSD chart per station (the library's numbers:
  // report_test.cpp compares them with exceedance() and psd()); without it the section is null (the
  // test above).
  const std::string path = temp_path("spectra.html");
  const std::string args =
      "report --condition R240-09 --model 1 --model 4 --lag 20 --station fwd --station cg "
      "--wind vonkarman:6,2500 --duration 60 --spectra --out " +
      path;
  auto r = run_cli(args + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["plots"], 10);  // wind + (load, |H|, exceedance, PSD) x 2 + cabin
  const json data = embedded_report_data(read_file(path));
  EXPECT_NE(data["command"].get<std::string>().find(" --spectra"), std::string::npos);
  ASSERT_TRUE(data["spectra"].is_object());
  EXPECT_EQ(data["spectra"]["exceedance"].size(), 4u);
  EXPECT_FALSE(data["spectra"]["exceedance"][0]["rice_up_per_hour"].is_null());
  // A record too short for a Welch segment of 8 samples is refused under the option's name.
  r = run_cli(
      "report --condition R240-09 --model 1 --wind vonkarman:6,2500 --duration 0.1 --spectra "
      "--out " +
      temp_path("short.html"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--spectra"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(temp_path("short.html")));
}

TEST(CliReport, BadInputsSayWhatIsWrong) {
  auto r = run_cli("report " + kFig12Args + " --channel cg=nz --out " + temp_path("x.html"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--channel and --window need --flight"), std::string::npos) << r.err;
  r = run_cli("report --condition R191-06 --model 4 --wind step:1@0 --out " + temp_path("x.html"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--lag"), std::string::npos) << r.err;
  r = run_cli("report " + kFig12Args + " --out /nonexistent-dir/report.html");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir/report.html"));
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

TEST(CliPlot, WritesOneFigurePerStationAndSummarisesThem) {
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const std::string pattern = temp_path("fig-{station}.svg");
  const auto r = run_cli("plot " + kFig12Args + " --station fwd --out " + pattern +
                         " --script-out " + temp_path("fig-{station}") + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(r.out);
  ASSERT_EQ(summary["figures"].size(), 2u);
  EXPECT_EQ(summary["figures"][0]["station"], "cg");
  EXPECT_EQ(summary["figures"][1]["station"], "fwd");
  EXPECT_EQ(summary["figures"][1]["station_ft"].get<double>(), 65.21);
  EXPECT_EQ(summary["figures"][1]["traces"], 5);
  for (const std::string station : {"cg", "fwd"}) {
    const std::string svg = read_file(temp_path("fig-" + station + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << station;
    EXPECT_NE(read_file(temp_path("fig-" + station + ".gp")).find("set terminal svg"),
              std::string::npos);
    EXPECT_NE(r.err.find("wrote " + temp_path("fig-" + station + ".svg")), std::string::npos)
        << r.err;
  }
}

TEST(CliPlot, CabinDrawsTheEnvelopeOnTheGivenGrid) {
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const std::string out = temp_path("cabin.svg");
  const auto r = run_cli(
      "plot --condition R240-09 --model 1 --model 4 --lag 20 --wind vonkarman:6,2500 --duration 20 "
      "--cabin --from -40 --to 60 --step-ft 5 --out " +
      out + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json summary = json::parse(r.out);
  ASSERT_EQ(summary["figures"].size(), 1u);
  EXPECT_EQ(summary["figures"][0]["station"], "cabin");
  EXPECT_EQ(summary["figures"][0]["from_ft"].get<double>(), -40);
  EXPECT_EQ(summary["figures"][0]["to_ft"].get<double>(), 60);
  EXPECT_EQ(summary["figures"][0]["traces"], 4);  // max and min of two models
  EXPECT_NE(read_file(out).find("Station d, ft"), std::string::npos);
  // A bad grid fails before anything is written.
  const auto bad = run_cli("plot --condition R240-09 --model 1 --cabin --from 10 --to -10 --out " +
                           temp_path("bad-cabin.svg"));
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.err.find("must lie forward of the first"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(temp_path("bad-cabin.svg")));
}

TEST(CliPlot, BadInputsAndAMissingGnuplotSayWhatIsWrong) {
  const std::string out = temp_path("bad.svg");
  std::filesystem::remove(out);
  auto r = run_cli("plot " + kFig12Args + " --station fwd --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("{station}"), std::string::npos) << r.err;
  r = run_cli("plot " + kFig12Args + " --out " + temp_path("bad.jpg"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(".svg, .png or .pdf"), std::string::npos) << r.err;
  r = run_cli("plot " + kFig12Args + " --size 800 --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--size '800': expected WIDTHxHEIGHT"), std::string::npos) << r.err;
  r = run_cli("plot " + kFig12Args + " --size 800x50 --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("figure size 800x50 px"), std::string::npos) << r.err;
  r = run_cli("plot " + kFig12Args + " --time-range 2:1 --out " + out);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("END must be after START"), std::string::npos) << r.err;
  r = run_cli("plot " + kFig12Args + " --out " + out, "PATH=/nonexistent");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("gnuplot not found"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gnuplot-nox"), std::string::npos) << r.err;
  r = run_cli("plot " + kFig12Args + " --out " + out, "GUSTLOAD_GNUPLOT=/bin/false");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("gnuplot failed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing half-written
}

}  // namespace
