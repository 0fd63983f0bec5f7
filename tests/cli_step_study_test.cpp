// End to end through the gustload binary: `gustload step-study` (the README's main command) runs
// the Fig. 12 study once and writes what `gustload simulate` and `gustload report` write for the
// same options, byte for byte.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_support.hpp"

namespace {

using gustload::testing::read_file;
using gustload::testing::run_cli;
using gustload::testing::TempDir;

// The study step-study runs (apps/cmd_step_study.cpp): Fig. 12 at cg, fwd and aft.
const std::string kStepStudyOptions =
    "--condition R191-06 --model 1 --model 2 --model 3 --model 4 --lag 200 --lag 20 --station cg "
    "--station fwd --station aft --wind step:9.84@0.06 --dt 0.02 --duration 5";

TEST(CliStepStudy, WritesTheCsvOfSimulateAndTheReportOfReportForTheSameOptions) {
  const TempDir dir;
  const std::string html = dir.path("step-study.html");
  const std::string csv = dir.path("step-study.csv");
  // The report first, to the path step-study will use: the report embeds its own command line.
  ASSERT_EQ(run_cli("report " + kStepStudyOptions + " --out " + html).exit_code, 0);
  const std::string report_html = read_file(html);
  ASSERT_EQ(run_cli("simulate " + kStepStudyOptions + " --out " + csv).exit_code, 0);
  const std::string simulate_csv = read_file(csv);

  const auto r = run_cli("step-study --out-dir " + dir.root().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(csv), simulate_csv);
  EXPECT_EQ(read_file(html), report_html);
  // 5 s / 0.02 s + 1 = 251 samples; 5 model specs x 3 stations = 15 series.
  EXPECT_NE(r.out.find("251 samples x 15 series"), std::string::npos) << r.out;
}

TEST(CliStepStudy, NoReportWritesOnlyTheCsv) {
  const TempDir dir;
  const auto r = run_cli("step-study --no-report --out-dir " + dir.root().string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(read_file(dir.path("step-study.csv")).empty());
  EXPECT_FALSE(std::filesystem::exists(dir.path("step-study.html")));
  EXPECT_EQ(r.out.find("step-study.html"), std::string::npos) << r.out;
}

}  // namespace
