// gustload conditions: the aircraft's flight conditions (Tables 1 and 3) and derived values
// (condition_summary in coefficients.hpp).
#include <fmt/format.h>

#include "commands.hpp"
#include "gustload/base/units.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/output/result_json.hpp"
#include "text_table.hpp"

namespace gustload::cli {
namespace {

constexpr double kDegPerRad = 1.0 / units::kRadiansPerDegree;

std::string conditions_text(const Aircraft& a, const std::vector<ConditionSummary>& rows) {
  std::string t = fmt::format("Aircraft {} ({})\n", a.name, a.source);
  t += fmt::format("  wing area S = {:g} ft^2, mean aerodynamic chord cbar = {:.4f} ft",
                   a.wing_area_ft2, a.mean_aerodynamic_chord_ft);
  if (a.pitch_inertia_slugft2)
    t += fmt::format(", pitch inertia Iyy = {:g} slug ft^2", *a.pitch_inertia_slugft2);
  if (a.radius_of_gyration_ft)
    t += fmt::format(", radius of gyration ky = {:g} ft", *a.radius_of_gyration_ft);
  t += "\n  stations (d positive forward of the c.g.):";
  for (const auto& s : a.stations) t += fmt::format(" {} = {:+g} ft", s.name, s.d_ft);
  t += "\n\n";
  // One column per condition; the units are in the row labels ("Altitude, ft").
  TextTable table;
  table.column({"Parameter", "", "", 34, TextTable::Align::left});
  for (const auto& r : rows)
    table.column({r.condition.name, "", "", 14, TextTable::Align::right, 0});
  auto row = [&](const std::string& label, auto value_of) {
    std::vector<TextTable::Cell> cells{label};
    for (const auto& r : rows) cells.emplace_back(value_of(r));
    table.add_row(cells);
  };
  auto opt = [](const std::optional<double>& v, const char* f, double factor = 1.0) {
    return v ? fmt::format(fmt::runtime(f), *v * factor) : std::string("-");
  };
  using Row = ConditionSummary;
  row("Altitude, ft", [&](const Row& r) { return opt(r.condition.altitude_ft, "{:.0f}"); });
  row("Gross weight, lbf",
      [](const Row& r) { return fmt::format("{:.0f}", r.condition.weight_lbf); });
  row("Gravity center, %mac",
      [&](const Row& r) { return opt(r.condition.cg_percent_mac, "{:.2f}"); });
  row("Indicated airspeed, kt",
      [&](const Row& r) { return opt(r.condition.indicated_airspeed_kt, "{:.1f}"); });
  row("True airspeed, ft/s",
      [](const Row& r) { return fmt::format("{:.2f}", r.condition.true_airspeed_ftps); });
  row("Angle of attack, deg",
      [&](const Row& r) { return opt(r.condition.angle_of_attack_rad, "{:.4f}", kDegPerRad); });
  row("Pitch angle, deg",
      [](const Row& r) { return fmt::format("{:.4f}", r.condition.pitch_angle_rad * kDegPerRad); });
  auto derivative = [&](const char* label, double StabilityDerivatives::*field) {
    row(label, [&](const Row& r) { return fmt::format("{:.6g}", r.condition.derivatives.*field); });
  };
  derivative("CLa, 1/rad", &StabilityDerivatives::CL_alpha);
  derivative("CLad, 1/rad", &StabilityDerivatives::CL_alphadot);
  derivative("CLq, 1/rad", &StabilityDerivatives::CL_q);
  derivative("CMa, 1/rad", &StabilityDerivatives::CM_alpha);
  derivative("CMad, 1/rad", &StabilityDerivatives::CM_alphadot);
  derivative("CMq, 1/rad", &StabilityDerivatives::CM_q);
  table.add_line("derived:");
  row("Density, slug/ft^3",
      [](const Row& r) { return fmt::format("{:.4e}", r.point.density_slugft3); });
  row("Pitch inertia, slug ft^2",
      [](const Row& r) { return fmt::format("{:.4g}", r.point.pitch_inertia_slugft2); });
  row("Radius of gyration ky, ft",
      [](const Row& r) { return fmt::format("{:.3f}", r.point.radius_of_gyration_ft); });
  row("K, g s/ft", [](const Row& r) { return fmt::format("{:.5f}", r.K_g_s_per_ft); });
  row("mu (mass parameter), -", [](const Row& r) { return fmt::format("{:.6g}", r.mu); });
  // Frequencies in Hz, as everywhere the CLI prints one; rad/s beside it (the paper's unit).
  row("Short period fn, Hz", [](const Row& r) {
    return fmt::format("{:.4f}", r.short_period.natural_frequency_rad_per_s / (2 * units::kPi));
  });
  row("Short period wn, rad/s", [](const Row& r) {
    return fmt::format("{:.4f}", r.short_period.natural_frequency_rad_per_s);
  });
  row("Short period damping ratio, -",
      [](const Row& r) { return fmt::format("{:.4f}", r.short_period.damping_ratio); });
  return t + table.str();
}

}  // namespace

Command register_conditions_command(CLI::App& app, Context& ctx) {
  auto* cmd = app.add_subcommand("conditions",
                                 "list the flight conditions with Table 1/3 values and derived "
                                 "density, K, mu and short period");
  return {cmd, [&ctx] {
            const Aircraft& a = ctx.aircraft();
            const auto rows = condition_summary(a);
            write_result(ctx, "-", ctx.json() ? to_json(a, rows) + "\n" : conditions_text(a, rows),
                         "");
          }};
}

}  // namespace gustload::cli
