// The shared layer of the gustload command line: the context every command runs in, one
// registration helper per shared option (the same name, default and range everywhere), the
// validators that apply the library's quantity ranges, and one rule for output and messages.
//
// Rule for output: a command's data go to --out (written atomically, OutputFile in
// output_file.hpp) or, without --out (or with --out -), to stdout; everything else goes to stderr:
// "gustload: wrote PATH (...)" confirmations (suppressed by --quiet), "gustload: warning: ..." and
// "gustload: note: ...". So stdout is always the data. A command writing several files commits
// them together (OutputSet). Every write to stdout is checked, and its final flush: a full disk, a
// closed stdout or a closed pipe (when SIGPIPE is ignored; otherwise SIGPIPE ends the process as it
// ends `cat`) is an error, exit 1.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/io/output_file.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/model/coefficients.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload::cli {

/// Options every command shares, filled by CLI11; the aircraft is loaded once, before any command
/// runs (so a bad TOML fails whatever the command).
struct Context {
  std::string aircraft_path;    ///< --aircraft FILE.toml; empty: the built-in B757-200
  std::string format = "text";  ///< --format text|json
  bool quiet = false;           ///< --quiet: no confirmations
  bool force = false;           ///< --force: past the output and memory limits (resources.hpp)
                                ///< and the gravity divergence refusal (check_divergence)

  void load_aircraft();
  const Aircraft& aircraft() const;
  bool json() const { return format == "json"; }
  bool user_aircraft() const { return !aircraft_path.empty(); }
  /// The files a run reads, with the aircraft file: no output may replace one of them.
  std::vector<std::string> with_aircraft(std::vector<std::string> inputs) const;

  /// The condition to use: the given one, or the aircraft's first (with a note for a user
  /// aircraft, whose first condition is not documented).
  std::string condition(const std::string& given) const;

  void warn(std::string_view message) const;
  void warn(const std::vector<std::string>& messages) const;
  void note(std::string_view message) const;
  void confirm(std::string_view message) const;

 private:
  std::optional<Aircraft> loaded_;
};

/// A command: its CLI11 subcommand and what runs when it is chosen (after parsing and loading the
/// aircraft). Registered in apps/commands.hpp.
struct Command {
  CLI::App* app = nullptr;
  std::function<void()> run;
};

/// --aircraft, --format, --quiet, --force: on the top level and on every subcommand (so they are
/// accepted before or after the command and listed in every --help).
void add_global_options(CLI::App& command, Context& ctx);
/// After parsing: a usage error (CLI::ArgumentMismatch) for --aircraft or --format given more than
/// once, before and after the command (each place has its own CLI11 option, so the last would win
/// silently).
void refuse_repeated_global_options(const CLI::App& app, const std::vector<Command>& commands);

/// The one mapping from a library quantity to the CLI option that sets it ("--fg" for the
/// alleviation factor F_g), or "" when no option sets it. Messages about a quantity the user must
/// give or change (QuantityError) end with the option (option_hint), where the command has it.
std::string_view option_for(Quantity q);
/// " (option --fg)" when the quantity's option is one of `command`'s, else "".
std::string option_hint(const CLI::App& command, Quantity q);

/// A CLI11 check applying the quantity's range (the library's message, prefixed by the option).
CLI::Validator quantity_check(Quantity q);

/// Runs `convert`, which turns an option's value into the library's terms (a station, a window, a
/// wind spec, ...); an InputError it throws is rethrown prefixed by the option ("--station: station
/// '2000': station d = 2000 ft is out of range ..."). The one rule by which every error about a
/// value checked after parsing names its option (quantity_check does so for plain numbers while
/// parsing).
template <class Convert>
decltype(auto) for_option(std::string_view option, Convert&& convert) {
  try {
    return convert();
  } catch (const InputError& e) {
    throw InputError(std::string(option) + ": " + e.what());
  }
}

/// The --station values resolved on the aircraft (names or distances): InputError naming the
/// option for an unknown name or a distance out of range, before a request is made of them.
void check_stations(const Context& ctx, const std::vector<std::string>& stations);

/// --model N: exactly 1, 2, 3, 4 or 5, in the project's words (CLI::Range said "Value 4.0 not in
/// range 1 to 4" for 4.0).
CLI::Validator model_number_check();

/// A CLI11 check refusing a text with a control character (a title or label that reaches a
/// generated file: require_no_control_characters in text.hpp).
CLI::Validator no_control_characters_check();

/// --condition NAME (default: the aircraft's first condition).
CLI::Option* add_condition_option(CLI::App& command, std::string& condition);
/// --out FILE: where the data go (atomically); without it, stdout. An empty FILE is a usage error
/// (non_empty_path_check), not stdout.
CLI::Option* add_out_option(CLI::App& command, std::string& out, std::string_view what);
/// A CLI11 check refusing an empty path ('' given for a file or directory option).
CLI::Validator non_empty_path_check();
/// --dt H (s), its default the value `dt_s` holds (shown in --help).
CLI::Option* add_dt_option(CLI::App& command, double& dt_s);
/// --dt H (s) with no default: the flight record's own sample interval when absent.
CLI::Option* add_record_dt_option(CLI::App& command, std::optional<double>& dt_s);
/// --max-gap S (s), the largest gap between rows of a record file; its default the value
/// `max_gap_s` holds (shown in --help).
CLI::Option* add_max_gap_option(CLI::App& command, double& max_gap_s);
/// --station S (repeatable: one value per occurrence).
CLI::Option* add_station_option(CLI::App& command, std::vector<std::string>& stations,
                                std::string_view help);
/// --seed N: a decimal whole number 0 .. 2^64 - 1 (anything else, e.g. -1, 2^64 or 1e23, is a
/// usage error, not wrapped or clamped).
CLI::Option* add_seed_option(CLI::App& command, std::uint64_t& seed,
                             std::string_view help = "random seed of a turbulence wind");
/// --duration T (s), its default the value `duration_s` holds (shown in --help).
CLI::Option* add_duration_option(CLI::App& command, double& duration_s, std::string_view help);
/// --wind SPEC (docs/wind.md), checked by WindSpec::parse when parsed.
CLI::Option* add_wind_option(CLI::App& command, std::string& wind, std::string_view help);

/// --model N (repeatable, 1-5), --lag L (repeatable, 1/s), --gravity.
struct ModelOptions {
  std::vector<int> models;
  std::vector<double> lags_per_s;
  bool gravity = false;
  std::string dof = dof_name(ModelSpec{}.dof);    ///< --dof: pitch-plunge or plunge
  int kussner_terms = ModelSpec{}.kussner_terms;  ///< --kussner: model 5's Kussner form, 3 or 2
  /// One spec per model (model 4: one per lag). InputError for model 4 without a lag, an unknown
  /// --dof, or --dof plunge with --gravity; a warning when lags are given but no model 4 (or a
  /// 2-term Kussner but no model 5).
  std::vector<ModelSpec> specs(const Context& ctx) const;
};
/// How a command takes the model options: `required` --model; `one` model and one --lag (edr:
/// their help says so); `gravity`: whether --gravity is listed (tuned-gust and turbulence-loads
/// refuse it, so their help leaves it out; given anyway, the library says why it is refused).
struct ModelOptionsForm {
  bool required = true;
  bool one = false;
  bool gravity = true;
};
void add_model_options(CLI::App& command, ModelOptions& options, ModelOptionsForm form = {});

/// Whether --out names stdout: "" (no --out) or "-".
inline bool is_stdout(const std::string& out) { return out.empty() || out == "-"; }

/// The data of a command: to `out` (atomically; never onto one of `inputs`) or to stdout; then the
/// confirmation "wrote OUT (summary)" on stderr.
void write_result(const Context& ctx, const std::string& out, std::string_view data,
                  std::string_view summary, const std::vector<std::string>& inputs = {});

/// Writes a message to stderr. Never fails the run: a closed or full stderr loses the message
/// (there is nowhere to report that), where fmt::print would throw.
void print_stderr(std::string_view text) noexcept;
/// Writes bytes to stdout. InputError "cannot write to standard output: REASON" when it fails.
void write_stdout(std::string_view bytes);
/// Flushes stdout, InputError when it fails or an earlier write did: called once a command is done.
void finish_stdout();
/// Opens /dev/null read-only on whichever of file descriptors 0, 1 and 2 is closed, before any
/// file is opened: so that no file a command opens becomes its stdout or stderr (a warning written
/// into an output file), and a write to a closed stdout fails (EBADF) instead of vanishing.
void guard_standard_streams();
/// The data of a command written as they are produced (for data too large to build whole): to
/// `out` through an OutputFile (atomically: nothing under its name until finish; the inputs and
/// the --aircraft file may not be it) or, for "" and "-", to stdout (every write checked).
class StreamedOutput {
 public:
  StreamedOutput(const Context& ctx, const std::string& out,
                 const std::vector<std::string>& inputs);
  bool to_stdout() const { return !file_; }
  void write(std::string_view text);
  /// Commits the file and confirms "wrote OUT (summary)" (or flushes stdout).
  void finish(const Context& ctx, std::string_view summary);

 private:
  std::optional<OutputFile> file_;
};

/// A text progress bar on stderr, redrawn in place; only when stderr is a terminal.
class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  void update(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};
/// One line of the bar: "LABEL [####....] 45 % 450/1000, 12 s left" (the time left from the rate
/// so far: elapsed (total - done) / done; none before the first item is done).
std::string progress_text(std::string_view label, std::size_t done, std::size_t total,
                          double elapsed_s);

/// The files a run reads (the given ones and those of file winds), for write_result's inputs.
std::vector<std::string> input_files(const std::vector<WindSpec>& winds,
                                     const std::vector<std::string>& files = {});

}  // namespace gustload::cli
