// gustload step-study: the paper's step-gust study (Fig. 12) with a readable summary, the CSV of
// every trace, and the HTML report. The README's main command.
//
// Fig. 12: R191-06, w_g = +9.84 ft/s (down) from t = 0.06 s, h = 0.02 s; models 1, 2, 3 and model 4
// with L = 200 and 20 1/s; the centre station, here also the forward and aft ones.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "commands.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/output/result_json.hpp"
#include "report_common.hpp"
#include "study_options.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

// Fig. 12's study: the step gust (ft/s, positive down, from t s), h and the length shown, s. The
// paper's, not defaults: they stay when the library's defaults change.
constexpr double kGustFtps = 9.84, kGustStartS = 0.06, kDtS = 0.02, kDurationS = 5.0;

struct StepStudyArgs {
  std::string condition;
  std::string out_dir = "results";
  bool no_report = false;
};

// The values the paper's text gives for Fig. 12 (centre station), by model/lag: (g, t s).
std::optional<std::pair<double, double>> paper_value(const ModelSpec& spec) {
  switch (spec.kind) {
    case ModelKind::gust_point:
    case ModelKind::pitch_penetration:
      return std::pair{0.23, 0.06};
    case ModelKind::full_penetration:
      return std::pair{-0.35, 0.04};
    case ModelKind::lagged_penetration:
      if (spec.lag_per_s == 200.0) return std::pair{-0.10, 0.06};
      if (spec.lag_per_s == 20.0) return std::pair{0.12, 0.06};
      break;
    case ModelKind::unsteady_lift:  // not the paper's
      break;
  }
  return std::nullopt;
}

void run_step_study(const Context& ctx, const StepStudyArgs& args) {
  StudyOptions o;
  o.condition = ctx.condition(args.condition);
  o.models.models = {1, 2, 3, 4};
  o.models.lags_per_s = {200.0, 20.0};
  o.stations = {"cg", "fwd", "aft"};
  o.dt_s = kDtS;
  o.wind = fmt::format("step:{}@{}", kGustFtps, kGustStartS);
  o.duration_s = kDurationS;
  // One run serves the summary, the CSV and the report.
  const ReportStudy computed = report_study(ctx, o, FlightOptions{}, true, true);
  const StudyResult& r = computed.study;

  // The output folder is created (it is a folder of results, not a file path that may be a typo).
  namespace fs = std::filesystem;
  std::error_code ec;
  // A dangling symbolic link "exists" to create_directories, which then said "File exists".
  if (fs::is_symlink(fs::symlink_status(args.out_dir, ec)) && !fs::exists(args.out_dir, ec)) {
    throw InputError(fmt::format(
        "--out-dir '{}': a symbolic link to '{}', which does not exist: create the directory it "
        "points to, or give another",
        args.out_dir, fs::read_symlink(args.out_dir, ec).string()));
  }
  if (fs::exists(args.out_dir, ec) && !fs::is_directory(args.out_dir, ec)) {
    throw InputError(fmt::format("--out-dir '{}': exists and is not a directory", args.out_dir));
  }
  fs::create_directories(args.out_dir, ec);
  if (ec) {
    throw InputError(fmt::format("--out-dir: cannot create output directory '{}': {}", args.out_dir,
                                 ec.message()));
  }
  const std::string csv_path = (fs::path(args.out_dir) / "step-study.csv").string();
  const std::string html_path =
      args.no_report ? std::string() : (fs::path(args.out_dir) / "step-study.html").string();
  // Both files or neither (a full disk while writing the report leaves no CSV either).
  OutputSet outputs(ctx.with_aircraft({}));
  OutputFile& csv = outputs.add(csv_path);
  OutputFile* html = html_path.empty() ? nullptr : &outputs.add(html_path);
  csv.write(study_csv(r));
  if (html != nullptr) html->write(study_report_html(ctx, o, computed, html_path));
  outputs.commit();

  // The paper's values belong to Fig. 12's condition, R191-06 of the paper's (built-in) aircraft.
  const bool papers_condition = !ctx.user_aircraft() && r.point.condition_name == "R191-06";
  const ModelCoefficients& c = r.coefficients.front();
  const ShortPeriod sp = short_period(c);
  // Sample k of the study is t = k h: 0.04 s is k = 2, 0.06 s is k = 3.
  StepStudyOutput output{{}, csv_path, html_path};
  std::string t = fmt::format(
      "gustload step study (Buck & Newman 2006, Fig. 12): {} {}, step gust w_g = {:+} ft/s "
      "(down) from t = {} s, h = {} s\n",
      r.point.aircraft_name, r.point.condition_name, kGustFtps, kGustStartS, r.dt_s);
  t += fmt::format(
      "  density {:.4e} slug/ft^3, u0 = {} ft/s, K = {:.5f} g s/ft (model-1 peak K w_g = {:+.4f} "
      "g), short period fn = {:.4f} Hz (wn = {:.3f} rad/s), zeta = {:.3f}\n\n",
      r.point.density_slugft3, r.point.true_airspeed_ftps, c.K_g_s_per_ft,
      c.K_g_s_per_ft * kGustFtps, sp.natural_frequency_rad_per_s / (2 * units::kPi),
      sp.natural_frequency_rad_per_s, sp.damping_ratio);
  using Align = TextTable::Align;
  TextTable table(TextTable::Units::row, "  ");
  table.column({"model", "", "", 22, Align::left})
      .column({"dn(0.04s)", "g", "{:+.4f}", 10})
      .column({"dn(0.06s)", "g", "{:+.4f}", 10})
      .column({"paper (centre)", "", "", 19, Align::left, 3})
      .column({"centre max/min", "g", "", 19})
      .column({"forward max/min", "g", "", 19})
      .column({"aft max/min", "g", "", 19});
  for (std::size_t m = 0; m < r.discrete.size(); ++m) {
    const ModelSpec& spec = r.discrete[m].spec;
    const auto& cg = r.series[m * 3].dn_g;
    const auto paper = papers_condition ? paper_value(spec) : std::nullopt;
    output.paper.push_back(paper);
    std::vector<TextTable::Cell> cells{
        spec.label(), cg[2], cg[3],
        paper ? fmt::format("{:+.2f} g at {} s", paper->first, paper->second) : "-"};
    for (std::size_t s = 0; s < 3; ++s) {
      const LoadStatistics st = load_statistics(r.series[m * 3 + s].dn_g);
      cells.emplace_back(fmt::format("{:>+9.3f}/{:<+9.3f}", st.max_g, st.min_g));
    }
    table.add_row(cells);
  }
  t += table.str();
  t += "\n  loads in g, positive down; stations fwd d = +65.21 ft, aft d = -52.89 ft from the "
       "c.g.\n";
  if (!papers_condition) {
    t += fmt::format(
        "  paper: no values: the paper's (Fig. 12) are for condition R191-06 of the built-in "
        "B757-200, not {} of {}\n",
        r.point.condition_name, ctx.user_aircraft() ? ctx.aircraft_path : "the built-in aircraft");
  }
  ctx.confirm(fmt::format("wrote {} ({} samples x {} series, CSV with units in the header)",
                          csv_path, r.t_s.size(), r.series.size()));
  if (!html_path.empty()) {
    ctx.confirm(fmt::format("wrote {} : open it in a browser (works offline) to see Fig. 12",
                            fs::absolute(html_path).lexically_normal().string()));
  }
  write_result(ctx, "-", ctx.json() ? to_json(r, output) + "\n" : t, "");
}

}  // namespace

Command register_step_study_command(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<StepStudyArgs>();
  auto* cmd = app.add_subcommand("step-study",
                                 "the paper's step-gust study (Fig. 12): summary, CSV and HTML "
                                 "report of models 1-4 at cg/fwd/aft");
  add_condition_option(*cmd, args->condition);
  cmd->add_option("--out-dir", args->out_dir,
                  "directory for step-study.csv and step-study.html (created if missing)")
      ->check(non_empty_path_check())
      ->capture_default_str();
  cmd->add_flag("--no-report", args->no_report, "skip the HTML report");
  return {cmd, [&ctx, args] { run_step_study(ctx, *args); }};
}

}  // namespace gustload::cli
