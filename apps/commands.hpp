// Every subcommand registers itself here: one line per command file apps/cmd_<name>.cpp. A
// command parses its options into the library's request types, calls the library, and prints.
#pragma once

#include <CLI/CLI.hpp>

#include "cli.hpp"

namespace gustload::cli {

Command register_conditions_command(CLI::App& app, Context& ctx);
Command register_model_command(CLI::App& app, Context& ctx);
Command register_simulate_command(CLI::App& app, Context& ctx);
Command register_step_study_command(CLI::App& app, Context& ctx);
Command register_batch_command(CLI::App& app, Context& ctx);
Command register_wind_command(CLI::App& app, Context& ctx);
Command register_validate_command(CLI::App& app, Context& ctx);
Command register_fit_lag_command(CLI::App& app, Context& ctx);
Command register_report_command(CLI::App& app, Context& ctx);
Command register_plot_command(CLI::App& app, Context& ctx);
Command register_derive_wind_command(CLI::App& app, Context& ctx);
Command register_cabin_command(CLI::App& app, Context& ctx);
Command register_hazard_command(CLI::App& app, Context& ctx);
Command register_hazard_map_command(CLI::App& app, Context& ctx);
Command register_edr_command(CLI::App& app, Context& ctx);
Command register_tuned_gust_command(CLI::App& app, Context& ctx);
Command register_turbulence_loads_command(CLI::App& app, Context& ctx);
Command register_predict_command(CLI::App& app, Context& ctx);
Command register_exceedance_command(CLI::App& app, Context& ctx);
Command register_psd_command(CLI::App& app, Context& ctx);

}  // namespace gustload::cli
