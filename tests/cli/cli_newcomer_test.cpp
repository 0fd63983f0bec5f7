// What a newcomer tripped over (issue 25): convention traps caught, messages that name the option
// to change, help that says what an option takes, and numbers a person reads printed by one rule
// (docs/cli.md, Numbers a person reads). Each test failed before its fix.
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace gustload {
namespace {

using testing::CliResult;
using testing::quoted;
using testing::run_cli;
using testing::write_temp;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string source_file(const std::string& relative) {
  return testing::read_file(std::string(GUSTLOAD_SOURCE_DIR) + "/" + relative);
}

// A flight record at h = 0.02 s whose column nz reads about +1 g (a total load factor, positive
// up, in level flight), under the given header lines.
std::string level_record(const std::string& name, const std::string& header) {
  std::string text = header + "t [s],nz [g]\n";
  for (int k = 0; k <= 500; ++k) {
    text += std::to_string(k * 0.02) + "," + std::to_string(1.0 + 0.01 * std::sin(0.3 * k)) + "\n";
  }
  return write_temp(name, text);
}

CliResult validate_record(const std::string& path) {
  return run_cli("validate --flight " + quoted(path) +
                 " --channel cg=nz --wind step:1@0 --model 1");
}

// --- Sign and reference traps ---

TEST(CliNewcomer, MisspeltSignDirectiveIsAnErrorNamingTheNearestOne) {
  // Before: a warning, and the wind kept the default sign (down).
  const std::string wind =
      write_temp("typo_wind.csv", "# wg positiv: up\nt [s],wg [ft/s]\n0,0\n0.02,1\n");
  const CliResult r = run_cli("simulate --model 1 --wind " + quoted("file:" + wind));
  testing::expect_refused(r, 1, wind + ", line 1: directive 'wg positiv: up'", "wind typo");
  EXPECT_TRUE(has(r.err, "did you mean 'wg positive'?")) << r.err;
  const std::string flight = level_record("typo_flight.csv", "# acceleration positiv: up\n");
  const CliResult f = validate_record(flight);
  testing::expect_refused(f, 1, flight + ", line 1: directive 'acceleration positiv: up'",
                          "flight typo");
  EXPECT_TRUE(has(f.err, "did you mean 'acceleration positive'?")) << f.err;
}

TEST(CliNewcomer, OtherUnknownDirectivesStayWarnings) {
  const std::string wind =
      write_temp("other_wind.csv", "# recorder: FDR-7\nt [s],wg [ft/s]\n0,0\n0.02,1\n");
  const CliResult r = run_cli("simulate --model 1 --wind " + quoted("file:" + wind));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "warning: " + wind + ", line 1: directive 'recorder: FDR-7'")) << r.err;
}

TEST(CliNewcomer, ARecordReadingOneGWithoutDirectivesIsRefusedWithTheDirectivesToAdd) {
  // Before: validated with a 1 g bias (2 g with 'acceleration: total' alone) and no word.
  const CliResult bare = validate_record(level_record("level_bare.csv", ""));
  testing::expect_refused(bare, 1, "column 'nz' (station cg) reads +1.000 g on average", "bare");
  EXPECT_TRUE(has(bare.err, "'# acceleration: total' and '# acceleration positive: up'"))
      << bare.err;
  const CliResult no_sign =
      validate_record(level_record("level_no_sign.csv", "# acceleration: total\n"));
  testing::expect_refused(no_sign, 1, "Add '# acceleration positive: up'", "total, no sign");
  // The sign alone does not say that it is a total.
  const CliResult sign_only =
      validate_record(level_record("level_sign_only.csv", "# acceleration positive: up\n"));
  testing::expect_refused(sign_only, 1, "Add '# acceleration: total' to the file's header",
                          "sign, no kind");
  // Accepted once the directives say what the record is.
  const CliResult declared = validate_record(
      level_record("level_declared.csv", "# acceleration: total\n# acceleration positive: up\n"));
  EXPECT_EQ(declared.exit_code, 0) << declared.err;
  const CliResult incremental =
      validate_record(level_record("level_incremental.csv", "# acceleration: incremental\n"));
  EXPECT_EQ(incremental.exit_code, 0) << incremental.err;
}

TEST(CliNewcomer, DeriveWindAirspeedIsCheckedAgainstTheCondition) {
  // derive-wind writes "mean true airspeed"; only `gustload wind`'s "true airspeed" was checked.
  const std::string wind =
      write_temp("derived.csv",
                 "# gustload derive-wind: vertical wind from air data and inertial data\n"
                 "# mean true airspeed: 689 ft/s\n# wg positive: down\nt [s],wg "
                 "[ft/s]\n0,0\n0.02,1\n0.04,0\n");
  const CliResult r =
      run_cli("simulate --model 1 --condition R191-06 --wind " + quoted("file:" + wind));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err,
                  "was made at a true airspeed of 689 ft/s, condition 'R191-06' flies at "
                  "771 ft/s"))
      << r.err;
}

// --- Errors name the option to change ---

TEST(CliNewcomer, MissingAircraftFileIsBadInputLikeAnyInputFile) {
  // Before: exit 2 (a usage error) from CLI11's ExistingFile check; a missing wind or flight file
  // is exit 1 (docs/cli.md, exit codes).
  const CliResult r = run_cli("--aircraft /nonexistent/gustload.toml conditions");
  testing::expect_refused(r, 1, "/nonexistent/gustload.toml: cannot open the aircraft file",
                          "missing aircraft");
}

TEST(CliNewcomer, ParserErrorsAreStyledAsTheProjectsMessages) {
  // Before: "--model: Value 7 not in range 1 to 5" as CLI11 prints it, without "gustload: error:".
  const CliResult model = run_cli("fit-lag --model 7");
  EXPECT_EQ(model.exit_code, 2);
  EXPECT_EQ(model.err.rfind("gustload: error: --model: the model must be 1, 2, 3, 4 or 5", 0), 0u)
      << model.err;
  const CliResult missing = run_cli("validate");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err.rfind("gustload: error: ", 0), 0u) << missing.err;
  EXPECT_TRUE(has(missing.err, "Run with --help for more information.")) << missing.err;
}

TEST(CliNewcomer, QuantityErrorsNameTheOptionThatSetsIt) {
  const CliResult fg = run_cli("tuned-gust --model 1");
  testing::expect_refused(fg, 1, "F_g is unknown: give F_g within [0.01, 1]", "no F_g");
  EXPECT_TRUE(has(fg.err, "(option --fg)")) << fg.err;
  // The built-in aircraft by its name, not as a file called 'built-in (...)'.
  EXPECT_TRUE(has(fg.err, "the built-in B757-200 (Buck & Newman 2006, Tables 1 and 3)")) << fg.err;
  EXPECT_FALSE(has(fg.err, "aircraft file 'built-in")) << fg.err;
  const CliResult cutoff =
      run_cli("turbulence-loads --model 3 --station fwd --max-frequency-hz none");
  testing::expect_refused(cutoff, 1, "give a cut-off frequency (option --max-frequency-hz)",
                          "no cut-off");
  const std::string gappy = write_temp("gappy.csv", "t [s],wg [ft/s]\n0,0\n0.02,1\n5,0\n");
  const CliResult gap = run_cli("simulate --model 1 --wind " + quoted("file:" + gappy));
  testing::expect_refused(gap, 1, "exceeds the gap limit of 1 s (option --max-gap)", "gap");
}

// --- Help ---

std::string help(const std::string& command) {
  const CliResult r = run_cli(command + " --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

TEST(CliNewcomer, HelpSaysWhatEachOptionTakes) {
  const std::string edr = help("edr");
  EXPECT_TRUE(has(edr, "model number 1-5 (one;")) << edr;
  EXPECT_TRUE(has(edr, "aerodynamic lag L, 1/s (one)")) << edr;
  EXPECT_FALSE(has(edr, "repeatable")) << edr;
  for (const char* command : {"tuned-gust", "turbulence-loads"}) {
    EXPECT_FALSE(has(help(command), "\n  --gravity ")) << command << " refuses --gravity";
  }
  EXPECT_TRUE(has(help("simulate"), "\n  --gravity ")) << "simulate lists it";
  const std::string turbulence = help("turbulence-loads");
  EXPECT_TRUE(has(turbulence, "--max-frequency-hz F|none")) << turbulence;
  EXPECT_FALSE(has(turbulence, "TEXT:({none})")) << turbulence;
  EXPECT_TRUE(has(help("wind"), "vonkarman:edr=")) << "wind's spec help";
  EXPECT_TRUE(has(help("simulate"), "vonkarman:edr=")) << "simulate's --wind help";
  EXPECT_TRUE(has(help("batch"), "a .npy carries no time, so it needs --dt"));
}

// Text with its line breaks and runs of spaces made single spaces (a page wraps its lines).
std::string one_spaced(const std::string& text) {
  return std::regex_replace(text, std::regex("\\s+"), " ");
}

TEST(CliNewcomer, EdrHelpQuotesTheAccuracyFiguresOfTheDocs) {
  // Before: "~5 % scatter" and "-4 % bias", neither what docs/turbulence.md measures.
  const std::string edr = one_spaced(help("edr"));
  const std::string docs = one_spaced(source_file("docs/turbulence.md"));
  for (const std::string figures :
       {"10 % at 5 s, 7 % at 10 s, 4 % at 30 s, 3 % at 60 s", "-5 % at 10 s, -2 % at 60 s"}) {
    EXPECT_TRUE(has(edr, figures)) << figures << "\n" << edr;
    EXPECT_TRUE(has(docs, figures)) << figures << " is not what docs/turbulence.md says";
  }
}

TEST(CliNewcomer, TurbulenceLoadsPrintsUSigmaRefWithoutFg) {
  // U_sigma_ref depends on the altitude and speed alone (CS-25.341(b)(3)): 79 ft/s TAS at the
  // built-in R191-06's 33,000 ft (constant from 24,000 ft), printed "none" before.
  const CliResult r = run_cli("turbulence-loads --model 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "U_sigma_ref = 79 ft/s TAS")) << r.out;
}

TEST(CliNewcomer, RepeatedModelIsRunOnceWithAWarning) {
  // Before: two identical columns.
  const CliResult r = run_cli("simulate --model 1 --model 1 --duration 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.err, "warning: --model 1 is given 2 times: it is run once")) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line) && line.rfind("t [s]", 0) != 0) {
  }
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 2) << "t, wg and one load: " << line;
}

TEST(CliNewcomer, FitLagPrintsAShortCurveAndNoBoundAsALocalMinimum) {
  const std::string dir = std::string(GUSTLOAD_SOURCE_DIR) + "/examples/synthetic/";
  const CliResult r =
      run_cli("fit-lag --condition R240-09 --wind " + quoted("file:" + dir + "wind.csv") +
              " --flight " + quoted(dir + "flight.csv") + " --channel cg=nz_cg --lag-max 30");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Before: all 90 (here 56) evaluations, one a row.
  std::size_t rows = 0;
  std::istringstream lines(r.out);
  std::string line;
  bool in_table = false;
  while (std::getline(lines, line)) {
    if (in_table && !line.empty()) ++rows;
    if (line.find("L [1/s]") != std::string::npos) in_table = true;
  }
  EXPECT_GE(rows, 3u) << r.out;
  EXPECT_LE(rows, 12u) << r.out;
  EXPECT_TRUE(has(r.out, "best")) << r.out;
  // 30 1/s, the search bound, is where the metric still falls: no local minimum.
  const std::size_t minima = r.out.find("local minima");
  if (minima != std::string::npos) {
    const std::string listed = r.out.substr(minima, r.out.find('\n', minima) - minima);
    EXPECT_FALSE(has(listed, " 30")) << listed;
  }
}

// --- Numbers a person reads ---

TEST(CliNewcomer, CsvTimesAreTheGridsDecimals) {
  // 7 x 0.1 is 0.7000000000000001 in doubles; the grid's time is 0.7.
  const CliResult wind = run_cli("wind step:1@0 --dt 0.1 --duration 1");
  ASSERT_EQ(wind.exit_code, 0) << wind.err;
  EXPECT_TRUE(has(wind.out, "\n0.7,1\n")) << wind.out;
  EXPECT_FALSE(has(wind.out, "0000000")) << wind.out;
  const CliResult simulate = run_cli("simulate --model 1 --dt 0.1 --duration 1");
  ASSERT_EQ(simulate.exit_code, 0) << simulate.err;
  EXPECT_TRUE(has(simulate.out, "\n0.7,")) << simulate.out;
  EXPECT_FALSE(has(simulate.out, "0.7000000000000001")) << simulate.out;
}

TEST(CliNewcomer, RangeBoundsInMessagesCarryEightSignificantDigits) {
  // The top of the standard atmosphere, 71 km = 232939.63254593176 ft, printed in full before.
  std::string text = source_file("examples/aircraft/b757-200.toml");
  const std::size_t at = text.find("altitude = 33000");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("altitude = 33000").size(), "altitude = 300000");
  const std::string toml = write_temp("high.toml", text);
  const CliResult r = run_cli("--aircraft " + quoted(toml) + " conditions");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_TRUE(has(r.err, "within [-1000, 232939.63] ft")) << r.err;
  EXPECT_FALSE(has(r.err, "232939.6325")) << r.err;
}

// The cells of a text table's column `index` (space-separated words) on the lines that start
// with `prefix` after trimming.
std::vector<std::string> column_words(const std::string& text, std::size_t index,
                                      const std::regex& row) {
  std::vector<std::string> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (!std::regex_search(line, row)) continue;
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string x; words >> x;) w.push_back(x);
    if (index < w.size()) out.push_back(w[index]);
  }
  return out;
}

std::size_t decimals(const std::string& number) {
  const std::size_t dot = number.find('.');
  return dot == std::string::npos ? 0 : number.size() - dot - 1;
}

TEST(CliNewcomer, CabinTextPrintsEachColumnWithOneNumberOfDecimals) {
  const CliResult r = run_cli("cabin --model 1 --duration 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The rms quadratic with 6 significant digits (17 before).
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("rms\\(d\\)\\^2 = (\\S+) g\\^2 (\\S+) g")))
      << r.out;
  for (std::size_t i = 1; i <= 2; ++i) {
    // The significant digits: the mantissa's, leading zeros left out.
    std::string digits = std::regex_replace(m[i].str(), std::regex("e.*|[^0-9]"), "");
    digits.erase(0, digits.find_first_not_of('0'));
    EXPECT_LE(digits.size(), 6u) << m[i].str();
  }
  // t_max (column 2) and t_min (4) at h = 0.02 s: two decimals on every row (20.1 and 20.12
  // mixed before).
  const std::regex row("^ +-?[0-9]+\\.[0-9]+\\*? ");
  for (std::size_t column : {2u, 4u}) {
    const std::vector<std::string> cells = column_words(r.out, column, row);
    ASSERT_GT(cells.size(), 100u);
    for (const std::string& c : cells) EXPECT_EQ(decimals(c), 2u) << c;
  }
}

TEST(CliNewcomer, ValidateWindowLabelIsRoundedToTheTimeStep) {
  // A time offset that is no short decimal moved the window to 0.025974739206308477-59.98...
  const std::string dir = std::string(GUSTLOAD_SOURCE_DIR) + "/examples/synthetic/";
  const CliResult r =
      run_cli("validate --condition R240-09 --wind " + quoted("file:" + dir + "wind.csv") +
              " --flight " + quoted(dir + "flight.csv") +
              " --channel cg=nz_cg --model 1 --time-offset 0.025974739206308477");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("R240-09 (\\S+)-(\\S+) s \\("))) << r.out;
  EXPECT_EQ(decimals(m[1].str()), 2u) << m[0];
  EXPECT_EQ(decimals(m[2].str()), 2u) << m[0];
}

TEST(CliNewcomer, ProgressBarShowsAPercentageAndTheTimeLeft) {
  // The bar is drawn only on a terminal: the run's stderr is a pseudo-terminal here. Before:
  // "[####....] 200/400" alone.
  const std::string out = testing::temp_path("progress.csv");
  int terminal = -1;
  const pid_t pid = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(GUSTLOAD_CLI, "gustload", "batch", "--synthetic", "400", "--duration", "20", "--model",
          "1", "--threads", "1", "--quiet", "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(terminal, buffer, sizeof buffer)) > 0;) {
    text.append(buffer, static_cast<std::size_t>(n));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  close(terminal);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("\\] 100 % 400/400"))) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("\\] +[0-9]+ % [0-9]+/400, [0-9]+ (s|min) left")))
      << text;
}

// --- Grids along the cabin ---

TEST(CliNewcomer, CabinGridsHoldTheCgAndEveryNamedStationWithItsName) {
  // Before: -52.89, -51.89, ..., 0.11 (steps from the aft end): no row at the c.g.
  const CliResult cabin = run_cli("cabin --model 1 --duration 3 --step-ft 10");
  ASSERT_EQ(cabin.exit_code, 0) << cabin.err;
  EXPECT_TRUE(std::regex_search(cabin.out, std::regex("\n +0\\.00 .* cg\n"))) << cabin.out;
  EXPECT_TRUE(std::regex_search(cabin.out, std::regex("\n +-50\\.00 "))) << cabin.out;
  EXPECT_TRUE(std::regex_search(cabin.out, std::regex("\n +65\\.21 .* fwd\n"))) << cabin.out;
  EXPECT_TRUE(std::regex_search(cabin.out, std::regex("\n +-52\\.89 .* aft\n"))) << cabin.out;
  const CliResult hazard = run_cli("hazard --cabin --model 1 --duration 6 --step-ft 10");
  ASSERT_EQ(hazard.exit_code, 0) << hazard.err;
  const std::string along = hazard.out.substr(hazard.out.find("along the cabin"));
  for (const char* station : {" aft -52.89 ", " cg 0.00 ", " fwd 65.21 ", " -50.00 ", " 60.00 "}) {
    EXPECT_TRUE(has(along, station)) << station << "\n" << along;
  }
}

TEST(CliNewcomer, TurbulenceLoadsPlotsFrequencyInHzUnlessAskedForRadPerS) {
  // Before: the only axis was w in rad/s. gnuplot is a dependency (scripts/install-deps.sh).
  testing::TempDir dir;
  const std::string hz = dir.path("hz.svg"), rad = dir.path("rad.svg");
  const CliResult a = run_cli("turbulence-loads --model 1 --plot " + quoted(hz));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliResult b = run_cli("turbulence-loads --model 1 --rad-per-s --plot " + quoted(rad));
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string per_hz = testing::read_file(hz), per_rad = testing::read_file(rad);
  EXPECT_TRUE(has(per_hz, "Frequency f, Hz")) << per_hz.substr(0, 2000);
  EXPECT_TRUE(has(per_hz, "per Hz"));
  EXPECT_FALSE(has(per_hz, "rad/s"));
  EXPECT_TRUE(has(per_rad, "Circular frequency w, rad/s")) << per_rad.substr(0, 2000);
  EXPECT_TRUE(has(per_rad, "per rad/s"));
  EXPECT_EQ(a.out, b.out);  // the table (A-bar, N0 in Hz) does not depend on the plot's axis
}

}  // namespace
}  // namespace gustload
