// gustload model: one model's continuous coefficients (Table 2), H(s, d), its triangle-hold
// difference equation (Eqs. 17-19), poles and zeros (describe_model in model_summary.hpp).
#include <fmt/format.h>

#include <cmath>

#include "commands.hpp"
#include "gustload/base/units.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/model/model_summary.hpp"
#include "gustload/output/result_json.hpp"

namespace gustload::cli {
namespace {

struct ModelArgs {
  std::string condition;
  ModelOptions models;
  std::string station = "cg";
  double dt_s = StudyRequest{}.dt_s;  // the h a study runs the model at
};

std::string polynomial_text(const Polynomial& p) {
  std::string out;
  for (int i = static_cast<int>(p.coefficients().size()) - 1; i >= 0; --i) {
    const double c = p[static_cast<std::size_t>(i)];
    if (c == 0.0) continue;
    const std::string power = i == 0 ? "" : (i == 1 ? " s" : fmt::format(" s^{}", i));
    out += fmt::format("{}{:.10g}{}", out.empty() ? (c < 0 ? "-" : "") : (c < 0 ? " - " : " + "),
                       std::abs(c), power);
  }
  return out.empty() ? "0" : out;
}

std::string complex_text(const std::vector<Complex>& v, const char* unit) {
  std::string out;
  for (const Complex& c : v) {
    out += out.empty() ? "" : ", ";
    out += c.imag() == 0.0 ? fmt::format("{:.8g}", c.real())
                           : fmt::format("{:.8g} {} {:.8g}j", c.real(), c.imag() < 0 ? "-" : "+",
                                         std::abs(c.imag()));
  }
  return (out.empty() ? std::string("none") : out) +
         (v.empty() || !*unit ? "" : fmt::format(" {}", unit));
}

std::string model_text(const ModelSummary& s, const Aircraft& aircraft, const FlightPoint& p) {
  const ModelCoefficients& c = s.coefficients;
  const auto& u = s.eta_units;
  const double d = s.station_ft;
  const std::string name = aircraft.station_name(d);
  std::string t = fmt::format("{} at {} ({}), station d = {:+g} ft{}, h = {} s\n", s.spec.label(),
                              p.condition_name, p.aircraft_name, d,
                              name.empty() ? "" : " (" + name + ")", s.dt_s);
  if (s.spec.include_gravity) {
    t += fmt::format(
        "  gravity term kept: theta0 = {:.4f} rad; Table 2 values below are the theta0 = 0 ones,\n"
        "  H(s) and the discrete model come from the state-space construction\n",
        p.pitch_angle_rad);
  }
  if (s.spec.has_lift_growth()) {
    t += "  unsteady lift: model 1's equations with the alpha lift and moment through Wagner's\n"
         "  function (the aircraft's w) and Kussner's (the gust); Table 2 values below are its\n"
         "  quasi-steady limit, model 1's\n";
  }
  if (s.spec.plunge_only()) {
    t += "  plunge only: pitch frozen (theta = q = 0); every station sees the c.g. load; Table 2\n"
         "  values below are the pitch-plunge model's\n";
  }
  t += fmt::format(
      "  K = {:.8g} g s/ft, mu = {:.6g}, ky = {:.6g} ft, lambda0 = {:.8g} 1/s^2, lambda1 = {:.8g} "
      "1/s\n",
      c.K_g_s_per_ft, c.mu, c.ky_ft, c.lambda0_per_s2, c.lambda1_per_s);
  t += fmt::format("  eta1 = {:.8g} {}, eta2 = {:.8g} {}, eta3 = {:.8g} {}\n", c.eta1, u[0], c.eta2,
                   u[1], c.eta3, u[2]);
  t += fmt::format(
      "  eta2'' = {:.8g} {}, eta3'' = {:.8g} {}; at d: eta2' = {:.8g} {}, eta3' = {:.8g} {}\n",
      c.eta2pp, u[1], c.eta3pp, u[2], c.eta2_prime(d), u[1], c.eta3_prime(d), u[2]);
  if (std::isnan(s.short_period.natural_frequency_rad_per_s)) {
    t += "  short period: none (no complex pole pair)\n";
  } else {
    t += fmt::format(
        "  short period{}: wn = {:.6g} rad/s (fn = {:.6g} Hz), damping ratio = {:.6g}{}\n",
        s.table2_form ? "" : " (of H's poles)", s.short_period.natural_frequency_rad_per_s,
        s.short_period.natural_frequency_rad_per_s / (2 * units::kPi), s.short_period.damping_ratio,
        s.short_period.stable ? "" : " (UNSTABLE)");
  }
  if (s.spec.has_lift_growth()) {
    std::vector<Complex> wagner;
    for (double r : s.wagner_rates_per_s) wagner.emplace_back(-r);
    t += fmt::format(
        "  aerodynamic lag poles: Kussner {} (poles of H); Wagner -b_i 2V/cbar = {} (coupled with "
        "the plunge: H's poles near them)\n",
        complex_text(s.kussner_poles_per_s, "1/s"), complex_text(wagner, "1/s"));
  }
  t += fmt::format("  H(s) [g/(ft/s)] = ({}) / ({})\n",
                   polynomial_text(s.transfer_function.numerator),
                   polynomial_text(s.transfer_function.denominator()));
  t += fmt::format("  poles: {}\n  zeros: {}\n", complex_text(s.transfer_function.poles, "1/s"),
                   complex_text(s.zeros_per_s, "1/s"));
  t += "  difference equation (Eq. 19): dn[k+n] = sum gamma_i dn[k+i] + sum beta_j wg[k+j]  (g, "
       "ft/s)\n";
  for (std::size_t i = s.gamma.size(); i-- > 0;) {
    t += fmt::format("    gamma{} = {:.15g}\n", i, s.gamma[i]);
  }
  for (std::size_t j = s.beta_g_per_ftps.size(); j-- > 0;) {
    t += fmt::format("    beta{} = {:.15g} g/(ft/s)\n", j, s.beta_g_per_ftps[j]);
  }
  t += fmt::format("  anticipation: {} sample{}{}\n", s.anticipation_samples,
                   s.anticipation_samples == 1 ? "" : "s",
                   s.anticipation_samples ? " (improper model: dn[k] uses wg[k+1])" : "");
  t += fmt::format("  discrete poles: {}\n\n", complex_text(s.discrete_poles, ""));
  return t;
}

void run_model(const Context& ctx, const ModelArgs& args) {
  const Aircraft& aircraft = ctx.aircraft();
  const std::vector<ModelSpec> specs = args.models.specs(ctx);
  const double d = for_option("--station", [&] { return aircraft.station_ft(args.station); });
  const FlightPoint point = resolve(aircraft, ctx.condition(args.condition));
  std::vector<ModelSummary> summaries;
  std::string text;
  for (const ModelSpec& spec : specs) {
    summaries.push_back(describe_model(point, spec, d, args.dt_s));
    if (!ctx.json()) text += model_text(summaries.back(), aircraft, point);
  }
  // One model: its object; several: an array of them.
  if (ctx.json())
    text = (summaries.size() == 1 ? to_json(summaries[0]) : to_json(summaries)) + "\n";
  write_result(ctx, "-", text, "");
}

}  // namespace

Command register_model_command(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<ModelArgs>();
  auto* cmd = app.add_subcommand(
      "model",
      "continuous coefficients, H(s, d), triangle-hold difference equation, poles and zeros");
  add_condition_option(*cmd, args->condition);
  add_model_options(*cmd, args->models);
  cmd->add_option("--station", args->station,
                  "station: cg, fwd, aft, a TOML name, or d in ft (positive forward)")
      ->capture_default_str();
  add_dt_option(*cmd, args->dt_s);
  return {cmd, [&ctx, args] { run_model(ctx, *args); }};
}

}  // namespace gustload::cli
