// End to end through the gustload binary: `gustload simulate` writes its CSV as it computes
// (StudyStream, blocks of 2^16 samples) and still writes exactly what the one-shot study holds.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "gustload/base/text.hpp"
#include "gustload/engine/study.hpp"

namespace {

using gustload::testing::read_file;
using gustload::testing::run_cli;
using gustload::testing::TempDir;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CliSimulate, HumanTextRoundsTimesWhileTheCsvWritesTheGridsDecimal) {
  // t_1561 = 1561 * 0.02 s is the double 31.220000000000002: the CSV writes the grid's time, the
  // decimal 31.22 (issue 25: grid_time, base/text.hpp; before, the double's shortest round-trip
  // form); the confirmation, human text, prints as many decimals as h = 0.02 s has
  // (apps/text_table.hpp, time_decimals).
  const TempDir dir;
  const std::string csv = dir.path("loads.csv");
  const auto r = run_cli(
      "simulate --condition R191-06 --model 1 --wind dryden:6,1750 --dt 0.02 "
      "--duration 31.22 --out " +
      csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1562 samples (h = 0.02 s, 0.00 .. 31.22 s)"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("31.220000000000002"), std::string::npos) << r.err;
  const auto lines = lines_of(read_file(csv));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back().substr(0, lines.back().find(',')), "31.22");
}

TEST(CliSimulate, StreamedCsvHoldsTheOneShotStudyAcrossBlockBoundaries) {
  // 150001 samples: three blocks of 65536 and a partial one. Model 4 at h = 1e-3 s runs in the
  // delta form, model 1 as its difference equation. Every row must be the library's one-shot
  // run_study values in shortest round-trip form (the CSV's number format; the times as the grid's
  // decimals, grid_time), which pins both the state carried across blocks and the block joins.
  const TempDir dir;
  const std::string csv = dir.path("loads.csv");
  const std::string options =
      "--condition R191-06 --model 1 --model 4 --lag 20 --station cg --station fwd "
      "--wind dryden:6,1750 --dt 0.001 --duration 150 --seed 3";
  const auto r = run_cli("simulate " + options + " --out " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("150001 samples"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("simulate ["), std::string::npos) << r.err;  // no progress bar: no TTY

  gustload::StudyRequest q;
  q.condition = "R191-06";
  q.models = {gustload::ModelSpec::make(1), gustload::ModelSpec::make(4, 20.0)};
  q.stations = {"cg", "fwd"};
  q.wind = gustload::WindSpec::parse("dryden:6,1750");
  q.dt_s = 0.001;
  q.duration_s = 150;
  q.seed = 3;
  const gustload::StudyResult whole = gustload::run_study(gustload::boeing_757_200(), q);
  ASSERT_EQ(whole.t_s.size(), 150001u);
  ASSERT_EQ(whole.forms[1], gustload::SimulationForm::delta);

  const std::vector<std::string> lines = lines_of(read_file(csv));
  ASSERT_EQ(lines.size(), 2 + whole.t_s.size());  // comment, header, rows
  EXPECT_EQ(lines[1],
            "t [s],wg [ft/s],dn_m1_cg [g],dn_m1_fwd [g],dn_m4_L20_cg [g],dn_m4_L20_fwd [g]");
  for (std::size_t k = 0; k < whole.t_s.size(); ++k) {
    std::string expected = fmt::format(
        "{},{}", gustload::grid_time(whole.t_s[k], gustload::grid_time_decimals(0.001, 0)),
        whole.wg_ftps[k]);
    for (const auto& s : whole.series) expected += fmt::format(",{}", s.dn_g[k]);
    ASSERT_EQ(lines[2 + k], expected) << "sample " << k;
  }
  // The same stream to stdout.
  const auto piped = run_cli("simulate " + options);
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.out, read_file(csv));
}

// Peak resident set of one CLI run in KiB. Measured by a small parent (Python's getrusage of its
// child): a child spawned from this test process directly would inherit the test's own high-water
// mark at exec (Linux folds the old address space's peak into the new image's ru_maxrss).
long peak_rss_kib(const std::string& args) {
  const TempDir dir;
  const std::string report = dir.path("rss");
  const std::string command =
      "/usr/bin/python3 -c 'import resource, subprocess, sys; "
      "r = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL); "
      "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' " +
      gustload::testing::quoted(GUSTLOAD_CLI) + " " + args + " >" +
      gustload::testing::quoted(report);
  if (std::system(command.c_str()) != 0) return -1;
  std::istringstream in(read_file(report));
  int code = -1;
  long kib = -1;
  in >> code >> kib;
  return code == 0 ? kib : -1;
}

TEST(CliSimulate, LongRecordRunsInMemoryBoundedByTheWindNotTheOutput) {
  // 10^6 and 2 x 10^6 samples, four series. The one-shot design held every series and the times
  // (8 bytes a sample each) and the whole CSV text (~100 bytes a row): ~150 bytes a sample, 300
  // MB at 2 x 10^6. Streamed, only the wind record grows with the length (8 bytes a sample; 7.8
  // measured), plus one block (~3 MB) and the process (~15 MB).
#if defined(GUSTLOAD_SANITIZED)
  GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine make peak RSS meaningless";
#endif
  const TempDir dir;
  const std::string options =
      "simulate --model 1 --model 4 --lag 20 --station cg --station fwd --wind step:9.84@0.06 "
      "--dt 0.001 --out " +
      gustload::testing::quoted(dir.path("long.csv"));
  const long short_kib = peak_rss_kib(options + " --duration 1000");
  const long long_kib = peak_rss_kib(options + " --duration 2000");
  ASSERT_GT(short_kib, 0) << "the run failed";
  ASSERT_GT(long_kib, 0) << "the run failed";
  const double bytes_per_sample = static_cast<double>(long_kib - short_kib) * 1024.0 / 1e6;
  std::printf(
      "simulate, 4 series: peak RSS %ld KiB at 1e6 samples, %ld KiB at 2e6 (%.1f bytes "
      "per sample), CSV %ju bytes\n",
      short_kib, long_kib, bytes_per_sample,
      static_cast<std::uintmax_t>(std::filesystem::file_size(dir.path("long.csv"))));
  EXPECT_LT(bytes_per_sample, 16.0);  // the wind and at most one more copy, never the output
  EXPECT_LT(long_kib, 80 * 1024);
  EXPECT_GT(std::filesystem::file_size(dir.path("long.csv")), std::uintmax_t{100} << 20);
}

}  // namespace
