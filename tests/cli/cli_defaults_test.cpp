// The CLI's defaults are the library's (issue 23): each default an option shows in --help is read
// from the one library struct that owns it (StudyRequest, WindContext, BatchFilesRequest, ...), so
// changing it there changes the CLI. Compared here with the structs themselves: a literal written
// again in apps/ that drifts from its struct fails, both where --help shows the default and where
// only the output does (a command run without its options against the same command given the
// struct's values explicitly).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "gustload/analysis/batch_files.hpp"
#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/analysis/derive_wind.hpp"
#include "gustload/analysis/edr.hpp"
#include "gustload/analysis/forecast.hpp"
#include "gustload/analysis/gust_loads.hpp"
#include "gustload/analysis/hazard.hpp"
#include "gustload/analysis/hazard_map.hpp"
#include "gustload/analysis/psd.hpp"
#include "gustload/analysis/validation.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {
namespace {

using testing::run_cli;

// The default `gustload COMMAND --help` shows for an option: CLI11 writes it after '=' in the
// option's type ("  --dt FLOAT:time step h in [1e-05, 10] s=0.02"); nullopt when it shows none.
std::optional<std::string> help_default(const std::string& command, const std::string& option) {
  const testing::CliResult r = run_cli(command + " --help");
  EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  const std::string start = "\n  " + option + " ";
  const std::size_t at = r.out.find(start);
  if (at == std::string::npos) {
    ADD_FAILURE() << command << " --help lists no " << option << ":\n" << r.out;
    return std::nullopt;
  }
  const std::size_t from = at + start.size();
  // The type ends where the help text begins (two spaces) or with the line.
  const std::size_t end = std::min(r.out.find("  ", from), r.out.find('\n', from));
  const std::string type = r.out.substr(from, end - from);
  const std::size_t eq = type.find('=');
  if (eq == std::string::npos) return std::nullopt;
  return type.substr(eq + 1);
}

// A number as --help shows it: CLI11 prints 6 significant digits.
void expect_number(const std::string& command, const std::string& option, double expected) {
  const std::optional<std::string> shown = help_default(command, option);
  ASSERT_TRUE(shown.has_value()) << command << " " << option << " shows no default";
  EXPECT_NEAR(std::stod(*shown), expected, 1e-6 * std::abs(expected))
      << command << " " << option << " shows " << *shown;
}

void expect_text(const std::string& command, const std::string& option,
                 const std::string& expected) {
  EXPECT_EQ(help_default(command, option), std::optional<std::string>(expected))
      << command << " " << option;
}

TEST(CliDefaults, StudyOptionsAreStudyRequestsInEveryStudyCommand) {
  const StudyRequest q;
  for (const std::string command : {"simulate", "cabin", "hazard", "report", "plot", "psd"}) {
    expect_number(command, "--dt", q.dt_s);
    expect_text(command, "--wind", q.wind.text);
    expect_text(command, "--seed", std::to_string(q.seed));
    expect_number(command, "--max-gap", q.max_gap_s);
  }
  expect_number("model", "--dt", q.dt_s);  // the h a study runs the model at
}

TEST(CliDefaults, CabinGridAndHazardWindowAreTheLibrarys) {
  for (const std::string command : {"hazard", "report", "plot"}) {
    expect_number(command, "--step-ft", CabinGrid{}.step_ft);
  }
  expect_number("hazard", "--window-s", HazardOptions{}.window_s);
}

TEST(CliDefaults, PredictOptionsAreForecastRequests) {
  const ForecastRequest q;
  expect_number("predict", "--dt", q.dt_s);
  expect_number("predict", "--window-s", q.window_s);
  expect_number("predict", "--noise-ftps", q.noise_ftps);
  expect_number("predict", "--step-ft", CabinGrid{}.step_ft);
}

TEST(CliDefaults, WindAndEdrOptionsAreWindContextsAndEdrOptions) {
  const WindContext wc;
  expect_number("wind", "--dt", wc.dt_s);
  expect_text("wind", "--seed", std::to_string(wc.seed));
  expect_number("wind", "--max-gap", wc.max_gap_s);
  expect_text("edr", "--seed", std::to_string(wc.seed));
  expect_number("edr", "--max-gap", wc.max_gap_s);
  expect_number("edr", "--window-s", EdrOptions{}.window_s);
  EXPECT_EQ(help_default("edr", "--dt"), std::nullopt);  // the record's own interval
}

TEST(CliDefaults, PsdOptionsAndTheBatchSummaryPercentilesAreTheLibrarys) {
  const PsdOptions o;
  expect_text("psd", "--window", welch_window_name(o.window));
  expect_number("psd", "--overlap", o.overlap_percent);
  expect_text("psd", "--detrend", detrend_name(o.detrend));
  expect_text("psd", "--frequency-unit", frequency_unit_name(o.frequency_unit));
  EXPECT_EQ(help_default("psd", "--segment-s"), std::nullopt);  // automatic
  std::string percentiles;
  for (double p : kDefaultSummaryPercentiles) {
    // Two appends: g++ 12's -Wrestrict misfires on "literal" + std::string&& here.
    if (!percentiles.empty()) percentiles += ',';
    percentiles += std::to_string(static_cast<int>(p));
  }
  EXPECT_EQ(help_default("batch", "--percentiles"), percentiles + " ...");  // CLI11's list mark
}

TEST(CliDefaults, BatchOptionsAreBatchFilesRequests) {
  const BatchFilesRequest q;
  expect_number("batch", "--dt", q.dt_s);
  expect_text("batch", "--wind", q.synthetic_wind.text);
  expect_text("batch", "--seed", std::to_string(q.seed));
  expect_text("batch", "--threads", std::to_string(q.threads));
  expect_number("batch", "--max-gap", q.max_gap_s);
}

TEST(CliDefaults, ValidationAndLagFitOptionsAreTheLibrarys) {
  const ValidationStudy v;
  for (const std::string command : {"validate", "fit-lag"}) {
    expect_text(command, "--seed", std::to_string(v.seed));
    expect_number(command, "--max-gap", v.max_gap_s);
  }
  const LagFitOptions o;
  expect_text("fit-lag", "--metric", metric_name(o.metric));
  expect_number("fit-lag", "--lag-min", o.min_lag_per_s);
  expect_number("fit-lag", "--lag-max", o.max_lag_per_s);
  expect_number("fit-lag", "--points-per-decade", o.points_per_decade);
  const DeriveWindRequest d;
  expect_number("derive-wind", "--vane-offset-ft", d.vane_offset_ft);
  expect_number("derive-wind", "--max-gap", d.max_gap_s);
}

TEST(CliDefaults, CertificationOptionsAreTheRequestsOfTunedGustAndTurbulenceLoads) {
  const TunedGustRequest t;
  expect_text("tuned-gust", "--speed", design_speed_name(t.speed));
  expect_number("tuned-gust", "--h-min", t.h_min_ft);
  expect_number("tuned-gust", "--h-max", t.h_max_ft);
  const TurbulenceLoadsRequest b;
  expect_text("turbulence-loads", "--speed", design_speed_name(b.speed));
  expect_number("turbulence-loads", "--scale-ft", b.scale_ft);
  ASSERT_TRUE(b.max_frequency_hz.has_value());
  expect_number("turbulence-loads", "--max-frequency-hz", *b.max_frequency_hz);
}

TEST(CliDefaults, HazardMapOptionsAreHazardMapRequests) {
  const HazardMapRequest h;
  expect_number("hazard-map", "--scale-ft", h.scale_ft);
  ASSERT_TRUE(h.max_frequency_hz.has_value());
  expect_number("hazard-map", "--max-frequency-hz", *h.max_frequency_hz);
  expect_number("hazard-map", "--step-ft", CabinGrid{}.step_ft);
}

// The output of `gustload ARGS` (it must succeed).
std::string output_of(const std::string& args) {
  const testing::CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  EXPECT_FALSE(r.out.empty()) << args;
  return r.out;
}

TEST(CliDefaults, SimulateWithoutOptionsRunsStudyRequestsDefaults) {
  const StudyRequest q;
  ASSERT_EQ(q.stations.size(), 1u);
  // Each number in shortest round-trip form, so the explicit run is the same request.
  EXPECT_EQ(output_of("simulate --model 1"),
            output_of(fmt::format("simulate --model 1 --station {} --dt {} --wind {} --duration {} "
                                  "--seed {} --max-gap {}",
                                  q.stations[0], q.dt_s, q.wind.text, q.duration_s, q.seed,
                                  q.max_gap_s)));
  // The seed shows only in a turbulence wind's samples.
  EXPECT_EQ(output_of("simulate --model 1 --wind vonkarman:6,2500 --duration 2"),
            output_of(fmt::format("simulate --model 1 --wind vonkarman:6,2500 --duration 2 "
                                  "--seed {}",
                                  q.seed)));
}

TEST(CliDefaults, WindWithoutOptionsMakesWindContextsWind) {
  const WindContext wc;
  const std::string spec = "vonkarman:6,2500";
  EXPECT_EQ(output_of("wind " + spec + " --duration 2"),
            output_of(fmt::format("wind {} --duration 2 --dt {} --seed {} --max-gap {}", spec,
                                  wc.dt_s, wc.seed, wc.max_gap_s)));
}

TEST(CliDefaults, BatchWithoutOptionsRunsBatchFilesRequestsDefaults) {
  const BatchFilesRequest q;
  const std::string common = "batch --model 1 --synthetic 2 --duration 2 --no-progress";
  EXPECT_EQ(
      output_of(common),
      output_of(fmt::format("{} --dt {} --wind {} --seed {} --threads {} --max-gap {}", common,
                            q.dt_s, q.synthetic_wind.text, q.seed, q.threads, q.max_gap_s)));
}

}  // namespace
}  // namespace gustload
