// End to end: what a new user and an adversarial tester broke (issue 10), one regression test per
// item, through the gustload binary: every bad input gets a clear message naming the quantity,
// file, line or field and a non-zero exit, never an internal error, a crash or a partial file.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_support.hpp"

namespace gustload {
namespace {

using testing::CliResult;
using testing::expect_refused;
using testing::quoted;
using testing::read_file;
using testing::run_cli;
using testing::TempDir;
namespace fs = std::filesystem;

using testing::files_in;

TEST(CliHardening, ExtremeNumbersOfAnyOptionAreRefusedByTheirRange) {
  const struct {
    const char* args;
    const char* message;
  } cases[] = {
      {"simulate --model 4 --lag 1e80", "--lag: aerodynamic lag L = 1e+80 1/s is out of range"},
      {"simulate --model 4 --lag 2e-4", "aerodynamic lag L = 0.0002 1/s is out of range"},
      {"simulate --model 1 --dt 1e308", "--dt: time step h = 1e+308 s is out of range"},
      {"simulate --model 1 --dt 1e-6", "--dt: time step h = 1e-06 s is out of range"},
      {"batch --synthetic 2 --threads 50000 --model 1", "--threads: thread count = 50000 is out"},
      {"batch --synthetic 1e9 --model 1", "--synthetic"},
      {"simulate --model 1 --max-gap -1", "--max-gap: gap limit = -1 s is out of range"},
      {"wind step:1@0 --airspeed 0", "--airspeed: true airspeed = 0 ft/s is out of range"},
      {"wind step:1@0 --airspeed -700", "--airspeed: true airspeed = -700 ft/s is out of range"},
      {"validate --wind step:1@0 --flight x.csv --channel cg=a --model 1 --time-offset 1e300",
       "--time-offset: time offset = 1e+300 s is out of range"},
      {"fit-lag --wind step:1@0 --flight x.csv --channel cg=a --lag-min 1e-4",
       "--lag-min: aerodynamic lag L = 0.0001 1/s is out of range"},
  };
  for (const auto& c : cases) expect_refused(run_cli(c.args), 2, c.message, c.args);
}

TEST(CliHardening, ExtremeNumbersInsideSpecsAndFilesAreRefusedWithTheirSource) {
  // A turbulence intensity of 1e308 ft/s once gave a file of NaN.
  expect_refused(run_cli("wind vonkarman:1e308,1750"), 1,
                 "wind spec 'vonkarman:1e308,1750': turbulence intensity sigma_w = 1e+308 ft/s is "
                 "out of range",
                 "vonkarman sigma");
  TempDir dir;
  // A wing area of 1e308 ft^2 was reported as an unstable short period.
  std::string toml = read_file(GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml");
  const std::string area = "wing_area = 1951.0";
  toml.replace(toml.find(area), area.size(), "wing_area = 1e308");
  const std::string big = dir.write("big.toml", toml);
  expect_refused(run_cli("--aircraft " + quoted(big) + " conditions"), 1,
                 "key 'wing_area' = 1e+308 ft^2 is out of range", "wing area");
  // A wind sample of 1e6 ft/s (a unit error) is refused on its line.
  const std::string w = dir.write("w.csv", "t [s], wg [ft/s]\n0, 1\n0.02, 1e6\n");
  expect_refused(
      run_cli("simulate --model 1 --wind file:" + quoted(w)), 1,
      "w.csv, line 3, column 2 (wg [ft/s]): gust velocity = 1000000 ft/s is out of range",
      "wind sample");
}

TEST(CliHardening, AnUnstableAircraftFailsWhenItIsLoadedWhateverTheCommand) {
  TempDir dir;
  std::string toml = read_file(GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml");
  const std::string cma = "CMa = -2.361";
  toml.replace(toml.find(cma), cma.size(), "CMa = 2.361");
  const std::string bad = dir.write("unstable.toml", toml);
  for (const std::string& cmd :
       {std::string("conditions"), std::string("wind step:1@0 --airspeed 700")}) {
    const CliResult r = run_cli("--aircraft " + quoted(bad) + " " + cmd);
    expect_refused(r, 1, "'R191-06': aircraft 'B757-200'", cmd);
    EXPECT_NE(r.err.find("statically unstable"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  }
}

TEST(CliHardening, AMalformedAircraftFileFailsEvenForACommandThatDoesNotUseIt) {
  TempDir dir;
  const std::string bad = dir.write("bad.toml", "units = \"imperial\"\n[aircraft\n");
  expect_refused(run_cli("--aircraft " + quoted(bad) + " wind step:1@0 --airspeed 700"), 1,
                 "bad.toml:2", "lazy TOML");
}

TEST(CliHardening, TheOutputMayNotBeAnInputAndAFailedRunLeavesNothing) {
  TempDir dir;
  const std::string w = dir.write("w.csv", "t [s], wg [ft/s]\n0, 1\n0.02, 2\n0.04, 3\n");
  const std::string before = read_file(w);
  expect_refused(run_cli("simulate --model 1 --wind file:" + quoted(w) + " --out " + quoted(w)), 1,
                 "is an input of this run", "--out = wind");
  EXPECT_EQ(read_file(w), before);
  // Through another path to the same file too.
  const std::string other = (dir.root() / "." / "w.csv").string();
  expect_refused(run_cli("wind file:" + quoted(w) + " --out " + quoted(other)), 1,
                 "is an input of this run", "--out = wind via ./");
  EXPECT_EQ(read_file(w), before);
  EXPECT_EQ(files_in(dir.root()), std::vector<std::string>{"w.csv"});
}

TEST(CliHardening, PlotWithAMissingScriptFolderWritesNoFigure) {
  TempDir dir;
  const std::string fig = dir.path("f.svg");
  const CliResult r = run_cli("plot --model 1 --out " + quoted(fig) + " --script-out " +
                              quoted(dir.path("missing/dir/x")));
  expect_refused(r, 1, "does not exist", "plot --script-out");
  EXPECT_FALSE(fs::exists(fig));
  EXPECT_TRUE(files_in(dir.root()).empty());
}

TEST(CliHardening, ATemporaryLeftByAKilledRunIsSweptByTheNextRun) {
  TempDir dir;
  // A temporary of a process that no longer exists (what SIGKILL leaves), and one of a live
  // process (this test's own parent shell would do; use our own pid): only the first goes.
  const pid_t dead = [] {
    const pid_t p = fork();
    if (p == 0) _exit(0);
    waitpid(p, nullptr, 0);
    return p;
  }();
  const std::string stale = dir.write(".f.csv.gustload-tmp." + std::to_string(dead) + ".0", "x");
  const std::string live = dir.write(".f.csv.gustload-tmp." + std::to_string(getpid()) + ".0", "y");
  const CliResult r = run_cli("simulate --model 1 --duration 1 --out " + quoted(dir.path("f.csv")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
}

TEST(CliHardening, TimesAreWrittenInShortestRoundTripFormAndBatchTimesInTheFilesTime) {
  TempDir dir;
  // t = 1e9 s and 1e9 + 0.02 s printed the same with 6 significant digits.
  const std::string w =
      dir.write("w.csv", "t [s], wg [ft/s]\n1000000000, 0\n1000000000.02, 1\n1000000000.04, 2\n");
  const CliResult r = run_cli("simulate --model 1 --wind file:" + quoted(w));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\n1000000000,0,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n1000000000.02,1,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n1000000000.04,2,"), std::string::npos) << r.out;
  const CliResult b = run_cli("batch " + quoted(w) + " --model 1 --station cg --format json");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto j = nlohmann::json::parse(b.out);
  const auto& load = j["records"][0]["loads"][0];
  // The maximum is at the last sample: the file's time, not the time since the record start.
  EXPECT_DOUBLE_EQ(load["t_max_s"].get<double>(), 1000000000.04);
  EXPECT_DOUBLE_EQ(j["records"][0]["t0_s"].get<double>(), 1e9);
}

TEST(CliHardening, RepeatableOptionsStopAtAPositionalAndGlobalOptionsWorkAnywhere) {
  TempDir dir;
  fs::create_directories(dir.root() / "winds");
  std::ofstream(dir.root() / "winds" / "a.csv") << "t [s], wg [ft/s]\n0, 0\n0.02, 1\n0.04, 1\n";
  const std::string winds = (dir.root() / "winds").string();
  const CliResult r = run_cli("batch --model 1 --station aft " + quoted(winds) + " --format json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["stations"][0]["name"], "aft");
  const std::string toml = GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml";
  for (const std::string& args : {"conditions --aircraft " + toml + " --format json",
                                  "--format json conditions --aircraft " + toml,
                                  "--aircraft " + toml + " conditions --format json"}) {
    const CliResult c = run_cli(args);
    ASSERT_EQ(c.exit_code, 0) << args << "\n" << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out)["aircraft"]["source"], toml) << args;
  }
  // Every command lists the global options in its help.
  for (const char* cmd : {"conditions", "model", "simulate", "step-study", "batch", "wind",
                          "validate", "fit-lag", "report", "plot"}) {
    const CliResult h = run_cli(std::string(cmd) + " --help");
    EXPECT_EQ(h.exit_code, 0) << cmd;
    for (const char* option : {"--aircraft", "--format", "--quiet"}) {
      EXPECT_NE(h.out.find(option), std::string::npos) << cmd << " lacks " << option;
    }
  }
}

TEST(CliHardening, AUserAircraftWithoutTheDefaultConditionUsesItsFirstAndSaysSo) {
  TempDir dir;
  std::string toml = read_file(GUSTLOAD_SOURCE_DIR "/examples/aircraft/b757-200.toml");
  for (std::size_t at; (at = toml.find("R191-06")) != std::string::npos;) {
    toml.replace(at, 7, "CRUISE-1");
  }
  const std::string a = dir.write("a.toml", toml);
  const CliResult r = run_cli("--aircraft " + quoted(a) + " simulate --model 1 --duration 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: no --condition given: using 'CRUISE-1'"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("CRUISE-1"), std::string::npos);
}

TEST(CliHardening, EveryCommandThatWritesAFileConfirmsOnStderrAndKeepsStdoutForData) {
  TempDir dir;
  const std::string w = dir.path("w.csv");
  ASSERT_EQ(
      run_cli("wind vonkarman:sigma=6,L=2500 --duration 60 --seed 3 --out " + quoted(w)).exit_code,
      0);
  const std::string flight = GUSTLOAD_SOURCE_DIR "/examples/synthetic/flight.csv";
  const std::string wind = GUSTLOAD_SOURCE_DIR "/examples/synthetic/wind.csv";
  const std::string common = " --condition R240-09 --wind file:" + wind + " --flight " + flight +
                             " --channel cg=nz_cg --window 20:30";
  const std::string cases[] = {
      "wind step:1@0 --out " + quoted(dir.path("w2.csv")),
      "simulate --model 1 --out " + quoted(dir.path("s.csv")),
      "batch " + quoted(w) + " --model 1 --out " + quoted(dir.path("b.csv")),
      "validate" + common + " --model 1 --out " + quoted(dir.path("v.txt")),
      "fit-lag" + common + " --points-per-decade 2 --out " + quoted(dir.path("l.txt")),
  };
  for (const std::string& c : cases) {
    const CliResult r = run_cli(c);
    ASSERT_EQ(r.exit_code, 0) << c << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c << "\n" << r.out;
    EXPECT_NE(r.err.find("gustload: wrote "), std::string::npos) << c << "\n" << r.err;
    const CliResult q = run_cli(c + " --quiet");
    EXPECT_EQ(q.err.find("gustload: wrote "), std::string::npos) << c << "\n" << q.err;
  }
  // batch's output option is --out like every other command's.
  EXPECT_EQ(run_cli("batch " + quoted(w) + " --model 1 -o x.csv").exit_code, 2);
}

TEST(CliHardening, SilentOdditiesNowWarn) {
  TempDir dir;
  const std::string w60 = dir.path("w60.csv");
  ASSERT_EQ(run_cli("wind step:1@0 --duration 60 --out " + quoted(w60)).exit_code, 0);
  CliResult r = run_cli("simulate --model 1 --lag 20 --duration 1");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("warning: --lag is ignored"), std::string::npos) << r.err;
  r = run_cli("simulate --model 1 --wind file:" + quoted(w60) + " --duration 100");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("the duration 100 s is longer than the file's 60 s"), std::string::npos)
      << r.err;
  const std::string typo =
      dir.write("typo.csv", "# wg positiv: up\nt [s], wg [ft/s]\n0, 1\n0.02, 1\n");
  // Issue 25: a typo of the sign directive is an error now, not a warning (the sign stayed down);
  // CliNewcomer.MisspeltSignDirectiveIsAnErrorNamingTheNearestOne checks the message.
  r = run_cli("simulate --model 1 --wind file:" + quoted(typo));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("typo.csv, line 1: directive 'wg positiv: up' is not one gustload reads; "
                       "did you mean 'wg positive'?"),
            std::string::npos)
      << r.err;
  // A wind made at R191-06's airspeed validated at R240-09's: the file header records it.
  const std::string flight = GUSTLOAD_SOURCE_DIR "/examples/synthetic/flight.csv";
  const std::string w = dir.path("w.csv");
  ASSERT_EQ(
      run_cli("wind vonkarman:sigma=6,L=2500 --condition R191-06 --duration 60 --out " + quoted(w))
          .exit_code,
      0);
  r = run_cli("validate --condition R240-09 --wind file:" + quoted(w) + " --flight " + flight +
              " --channel cg=nz_cg --model 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("was made at a true airspeed of 771 ft/s, condition 'R240-09' flies at "
                       "705.26 ft/s"),
            std::string::npos)
      << r.err;
}

TEST(CliHardening, MisshapenFilesAreNamedForWhatTheyAre) {
  TempDir dir;
  const std::string tabs = dir.write("tabs.csv", "t [s]\twg [ft/s]\n0\t1\n");
  expect_refused(run_cli("simulate --model 1 --wind file:" + quoted(tabs)), 1,
                 "tabs.csv, header (line 1): the fields are separated by tabs", "tabs");
  const std::string semi = dir.write("semi.csv", "t [s];wg [ft/s]\n0;1\n");
  expect_refused(run_cli("simulate --model 1 --wind file:" + quoted(semi)), 1,
                 "separated by semicolons", "semicolons");
  expect_refused(run_cli("simulate --model 1 --wind file:" + quoted(dir.root().string())), 1,
                 "is a directory, not a record file", "directory");
}

TEST(CliHardening, MistypedCommandsAndOptionsGetTheNearestName) {
  expect_refused(run_cli("simulat --model 1"), 2,
                 "unknown command 'simulat' (did you mean 'simulate'?)", "command");
  expect_refused(run_cli("simulate --model 1 --statoin fwd"), 2,
                 "unknown option '--statoin' (did you mean '--station'?)", "option");
}

TEST(CliHardening, ThreadCountsAtTheTopOfTheRangeRunWithoutTerminating) {
  // 1024 worker threads for 2 records: the loader starts at most one thread per record, and the
  // engine at most one per group of records, so this runs (and never std::terminate()s).
  const CliResult r = run_cli("batch --synthetic 2 --duration 1 --threads 1024 --model 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace gustload
