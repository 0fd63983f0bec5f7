// gustload: aircraft normal-acceleration prediction due to vertical gusts (Buck & Newman 2006).
// Exit codes: 0 success, 1 bad input (message on stderr), 2 usage error, 3 internal error.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "commands.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/suggest.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/version.hpp"

namespace {

using gustload::cli::Command;

// The names of a command's options ("--dt", "-h", ...), for suggestions.
std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const auto& n : o->get_lnames()) names.push_back("--" + n);
  }
  return names;
}

// A usage error made friendlier: an unknown command or option gets the closest known name.
std::string suggestion(const CLI::App& app, const std::vector<Command>& commands, int argc,
                       char** argv) {
  std::vector<std::string> command_names;
  for (const auto& c : commands) command_names.push_back(c.app->get_name());
  const CLI::App* active = &app;
  for (const auto& c : commands) {
    if (c.app->parsed()) active = c.app;
  }
  const std::vector<std::string> options = option_names(*active);
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.rfind("--", 0) == 0) {
      const std::string name = word.substr(0, word.find('='));
      bool known = false;
      for (const auto& o : options) known = known || o == name;
      if (!known) {
        const std::string hint = gustload::did_you_mean(name, options);
        if (!hint.empty()) return fmt::format("unknown option '{}'{}", name, hint);
      }
    } else if (active == &app && word.front() != '-') {
      // The first bare word at the top level is the command.
      bool known = false;
      for (const auto& n : command_names) known = known || n == word;
      if (known) return "";
      const std::string hint = gustload::did_you_mean(word, command_names);
      return fmt::format("unknown command '{}'{}; commands: {}", word, hint,
                         fmt::join(command_names, ", "));
    }
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  gustload::cli::guard_standard_streams();  // before anything opens a file
  gustload::install_output_signal_handlers();
  CLI::App app{
      "gustload: normal acceleration along the cabin due to vertical gusts and turbulence\n"
      "(Buck & Newman, J. Aircraft 2006). Units: ft, ft/s, slug, lbf, s, rad; loads in g."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("gustload ") + gustload::kVersion);
  gustload::cli::Context ctx;
  gustload::cli::add_global_options(app, ctx);
  std::vector<Command> commands = {
      gustload::cli::register_conditions_command(app, ctx),
      gustload::cli::register_model_command(app, ctx),
      gustload::cli::register_simulate_command(app, ctx),
      gustload::cli::register_step_study_command(app, ctx),
      gustload::cli::register_batch_command(app, ctx),
      gustload::cli::register_wind_command(app, ctx),
      gustload::cli::register_validate_command(app, ctx),
      gustload::cli::register_fit_lag_command(app, ctx),
      gustload::cli::register_report_command(app, ctx),
      gustload::cli::register_plot_command(app, ctx),
      gustload::cli::register_derive_wind_command(app, ctx),
      gustload::cli::register_cabin_command(app, ctx),
      gustload::cli::register_hazard_command(app, ctx),
      gustload::cli::register_hazard_map_command(app, ctx),
      gustload::cli::register_edr_command(app, ctx),
      gustload::cli::register_tuned_gust_command(app, ctx),
      gustload::cli::register_turbulence_loads_command(app, ctx),
      gustload::cli::register_predict_command(app, ctx),
      gustload::cli::register_exceedance_command(app, ctx),
      gustload::cli::register_psd_command(app, ctx),
  };
  for (auto& c : commands) gustload::cli::add_global_options(*c.app, ctx);
  try {
    app.parse(argc, argv);
    gustload::cli::refuse_repeated_global_options(app, commands);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help, --version
      app.exit(e);
      try {
        gustload::cli::finish_stdout();
      } catch (const gustload::InputError& error) {
        gustload::cli::print_stderr(fmt::format("gustload: error: {}\n", error.what()));
        return 1;
      }
      return 0;
    }
    // Styled as every other message ("gustload: error: ..."), not as CLI11 prints it; an unknown
    // command or option gets the nearest name.
    const std::string hint = suggestion(app, commands, argc, argv);
    gustload::cli::print_stderr(
        fmt::format("gustload: error: {}\nRun with --help for more "
                    "information.\n",
                    hint.empty() ? std::string(e.what()) : hint));
    return 2;
  }
  try {
    ctx.load_aircraft();
    for (const auto& c : commands) {
      if (c.app->parsed()) c.run();
    }
    gustload::cli::finish_stdout();
  } catch (const gustload::QuantityError& e) {
    // The library names the quantity; the option that sets it is the CLI's to name.
    const CLI::App* active = &app;
    for (const auto& c : commands) {
      if (c.app->parsed()) active = c.app;
    }
    gustload::cli::print_stderr(fmt::format("gustload: error: {}{}\n", e.what(),
                                            gustload::cli::option_hint(*active, e.quantity())));
    return 1;
  } catch (const gustload::InputError& e) {
    gustload::cli::print_stderr(fmt::format("gustload: error: {}\n", e.what()));
    return 1;
  } catch (const gustload::InternalError& e) {
    gustload::cli::print_stderr(fmt::format("gustload: {}\n", e.what()));
    return 3;
  } catch (const std::exception& e) {
    gustload::cli::print_stderr(fmt::format("gustload: error: {}\n", e.what()));
    return 1;
  }
  return 0;
}
