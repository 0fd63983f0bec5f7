// gustload step-study: the paper's step-gust study (Fig. 12) with a readable summary, the CSV of
// every trace, and the HTML report. The README's main command.
//
// Fig. 12: R191-06, w_g = +9.84 ft/s (down) from t = 0.06 s, h = 0.02 s; models 1, 2, 3 and model 4
// with L = 200 and 20 1/s; the centre station, here also the forward and aft ones.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "commands.hpp"
#include "gustload/errors.hpp"
#include "report_common.hpp"
#include "study_options.hpp"

namespace gustload::cli {
namespace {

struct StepStudyArgs {
  std::string condition = "R191-06";
  std::string out_dir = "results";
  bool no_report = false;
};

// The values the paper's text gives for Fig. 12 (centre station), by model/lag.
std::string paper_value(const ModelSpec& spec) {
  switch (spec.number) {
    case 1:
    case 2:
      return "+0.23 g at 0.06 s";
    case 3:
      return "-0.35 g at 0.04 s";
    default:
      if (spec.lag_per_s == 200.0) return "-0.10 g at 0.06 s";
      if (spec.lag_per_s == 20.0) return "+0.12 g at 0.06 s";
      return "-";
  }
}

void run_step_study(Context& ctx, const StepStudyArgs& args) {
  StudyOptions o;
  o.condition = args.condition;
  o.models.models = {1, 2, 3, 4};
  o.models.lags_per_s = {200.0, 20.0};
  o.stations = {"cg", "fwd", "aft"};
  o.dt_s = 0.02;
  o.wind = "step:9.84@0.06";
  o.duration_s = 5.0;
  // One run serves the summary, the CSV and the report.
  const ReportStudy computed = compute_report_study(ctx, o, FlightOptions{}, true, true);
  const StudyResult& r = computed.study;

  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(args.out_dir, ec);
  if (ec)
    throw InputError(
        fmt::format("cannot create output directory '{}': {}", args.out_dir, ec.message()));
  const std::string csv_path = (fs::path(args.out_dir) / "step-study.csv").string();
  write_output(csv_path, study_csv(r));
  std::string html_path;
  if (!args.no_report) {
    html_path = (fs::path(args.out_dir) / "step-study.html").string();
    write_study_report(ctx, o, computed, html_path);
  }

  const auto& coefficients = r.coefficients.front();
  const ShortPeriod sp = short_period(coefficients);
  std::string t = fmt::format(
      "gustload step study (Buck & Newman 2006, Fig. 12): {} {}, step gust w_g = +9.84 ft/s (down) "
      "from t = "
      "0.06 s, h = {:g} s\n",
      r.point.aircraft_name, r.point.condition_name, r.dt_s);
  t += fmt::format(
      "  density {:.4e} slug/ft^3, u0 = {:g} ft/s, K = {:.5f} g s/ft (model-1 peak K w_g = {:+.4f} "
      "g), "
      "short period wn = {:.3f} rad/s, zeta = {:.3f}\n\n",
      r.point.density_slugft3, r.point.true_airspeed_ftps, coefficients.K_g_s_per_ft,
      coefficients.K_g_s_per_ft * 9.84, sp.natural_frequency_rad_per_s, sp.damping_ratio);
  t += fmt::format("  {:<22} {:>10} {:>10}   {:<19} {:>19} {:>19} {:>19}\n", "model", "dn(0.04s)",
                   "dn(0.06s)", "paper (centre)", "centre max/min", "forward max/min",
                   "aft max/min");
  t += fmt::format("  {:<22} {:>10} {:>10}   {:<19} {:>19} {:>19} {:>19}\n", "", "[g]", "[g]", "",
                   "[g]", "[g]", "[g]");
  for (std::size_t m = 0; m < r.discrete.size(); ++m) {
    const ModelSpec& spec = r.discrete[m].spec;
    std::string row = fmt::format("  {:<22}", spec.label());
    const auto& cg = r.series[m * 3].dn_g;
    row += fmt::format(" {:>+10.4f} {:>+10.4f}   {:<19}", cg[2], cg[3], paper_value(spec));
    for (std::size_t s = 0; s < 3; ++s) {
      const auto& y = r.series[m * 3 + s].dn_g;
      const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
      row += fmt::format(" {:>+9.3f}/{:<+9.3f}", *hi, *lo);
    }
    t += row + "\n";
  }
  t += fmt::format(
      "\n  loads in g, positive down; stations fwd d = +65.21 ft, aft d = -52.89 ft from the "
      "c.g.\n");
  t += fmt::format("  wrote {} ({} samples x {} series, CSV with units in the header)\n", csv_path,
                   r.t_s.size(), r.series.size());
  if (!html_path.empty()) {
    t +=
        fmt::format("  wrote {} : open it in a browser (works offline) to see Fig. 12 reproduced\n",
                    fs::absolute(html_path).lexically_normal().string());
  }
  write_output("-", t);
}

}  // namespace

void register_step_study_command(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<StepStudyArgs>();
  auto* cmd = app.add_subcommand("step-study",
                                 "the paper's step-gust study (Fig. 12): summary, CSV and HTML "
                                 "report of models 1-4 at cg/fwd/aft");
  cmd->add_option("--condition", args->condition, "flight condition name")->capture_default_str();
  cmd->add_option("--out-dir", args->out_dir, "directory for step-study.csv and step-study.html")
      ->capture_default_str();
  cmd->add_flag("--no-report", args->no_report, "skip the HTML report");
  cmd->callback([&ctx, args] { run_step_study(ctx, *args); });
}

}  // namespace gustload::cli
