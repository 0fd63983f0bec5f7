#include "cli.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/engine/simulation.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/io/aircraft_toml.hpp"
#include "gustload/io/output_file.hpp"

namespace gustload::cli {

void Context::load_aircraft() {
  if (!aircraft_path.empty() && !loaded_) loaded_ = load_aircraft_toml(aircraft_path);
}

const Aircraft& Context::aircraft() const {
  if (aircraft_path.empty()) return boeing_757_200();
  GUSTLOAD_ASSERT(loaded_.has_value(), "the aircraft is loaded before a command runs");
  return *loaded_;
}

std::string Context::condition(const std::string& given) const {
  const Aircraft& a = aircraft();
  if (!given.empty()) return for_option("--condition", [&] { return a.condition(given).name; });
  if (a.conditions.empty()) throw InputError(fmt::format("aircraft '{}' has no condition", a.name));
  const std::string& first = a.conditions.front().name;
  if (user_aircraft()) {
    note(fmt::format("no --condition given: using '{}', the first condition of {}", first,
                     aircraft_path));
  }
  return first;
}

std::vector<std::string> Context::with_aircraft(std::vector<std::string> inputs) const {
  if (user_aircraft()) inputs.push_back(aircraft_path);
  return inputs;
}

void Context::warn(std::string_view message) const {
  print_stderr(fmt::format("gustload: warning: {}\n", message));
}

void Context::warn(const std::vector<std::string>& messages) const {
  for (const auto& m : messages) warn(m);
}

void Context::note(std::string_view message) const {
  print_stderr(fmt::format("gustload: note: {}\n", message));
}

void Context::confirm(std::string_view message) const {
  if (!quiet) print_stderr(fmt::format("gustload: {}\n", message));
}

void add_global_options(CLI::App& cmd, Context& ctx) {
  cmd.add_option("--aircraft", ctx.aircraft_path,
                 "user aircraft TOML file (default: the built-in Boeing 757-200); a missing or "
                 "unreadable file is bad input (exit 1), as any input file")
      ->check(non_empty_path_check());
  cmd.add_option("--format", ctx.format, "output format: text (tables, CSV) or json")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  cmd.add_flag("--quiet", ctx.quiet, "no 'wrote FILE' confirmations on stderr");
  cmd.add_flag("--force", ctx.force,
               fmt::format("go ahead where the tool would refuse: past the output limit (1 GiB; a "
                           "report page or a plot's data 64 MiB) and the memory limit (2 GiB) "
                           "(docs/cli.md, Resources), and a --gravity model over a record longer "
                           "than {:g} e-folding times of its unstable pole (docs/method.md)",
                           kMaxDivergenceEFoldings));
}

void refuse_repeated_global_options(const CLI::App& app, const std::vector<Command>& commands) {
  for (const char* name : {"--aircraft", "--format"}) {
    std::size_t given = app.count(name);
    for (const Command& c : commands) {
      if (c.app->parsed()) given += c.app->count(name);
    }
    if (given > 1) {
      throw CLI::ArgumentMismatch(fmt::format(
          "{} given {} times (before and after the command): give it once", name, given));
    }
  }
}

std::string_view option_for(Quantity q) {
  // Where one option sets the quantity on every command that has it (docs/cli.md, Every option).
  switch (q) {
    case Quantity::time_step:
      return "--dt";
    case Quantity::duration:
      return "--duration";
    case Quantity::lag:
      return "--lag";
    case Quantity::station:
      return "--station";
    case Quantity::true_airspeed:
      return "--airspeed";
    case Quantity::max_gap:
      return "--max-gap";
    case Quantity::time_offset:
      return "--time-offset";
    case Quantity::threads:
      return "--threads";
    case Quantity::lag_grid_density:
      return "--points-per-decade";
    case Quantity::record_count:
      return "--synthetic";
    case Quantity::vane_offset:
      return "--vane-offset-ft";
    case Quantity::station_step:
      return "--step-ft";
    case Quantity::hazard_window:
      return "--window-s";
    case Quantity::edr_window:
      return "--window-s";
    case Quantity::load_threshold:
      return "--thresholds";
    case Quantity::alleviation_factor:
      return "--fg";
    case Quantity::gust_gradient:
      return "--h-min/--h-max";
    case Quantity::turbulence_scale:
      return "--scale-ft";
    case Quantity::frequency:
      return "--max-frequency-hz";
    default:
      return "";
  }
}

std::string option_hint(const CLI::App& command, Quantity q) {
  const std::string_view option = option_for(q);
  if (option.empty()) return {};
  // "--h-min/--h-max": the command has the first.
  const std::string first(option.substr(0, option.find('/')));
  if (command.get_option_no_throw(first) == nullptr) return {};
  return fmt::format(" (option {})", option);
}

CLI::Validator quantity_check(Quantity q) {
  const QuantityInfo& info = quantity_info(q);
  return CLI::Validator(
      [q](std::string& text) -> std::string {
        const std::optional<double> parsed = parse_finite_double(text);
        if (!parsed) return fmt::format("'{}' is not a finite number", text);
        const double value = *parsed;
        try {
          check_quantity(q, value);
        } catch (const InputError& e) {
          return e.what();
        }
        return {};
      },
      fmt::format("{} in {}", info.name, range_text(q)));
}

CLI::Validator model_number_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string_view t = trim_field(text);
        if (t.size() == 1 && t[0] >= '1' && t[0] <= '5') return {};
        return fmt::format("the model must be 1, 2, 3, 4 or 5 (got '{}')", text);
      },
      "1-5");
}

CLI::Validator non_empty_path_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        return text.empty() ? "an empty path: give a file or directory name" : "";
      },
      "PATH");
}

namespace {

// --seed N: CLI11 reads integers with strtoull, which wraps -1 to 2^64 - 1 and clamps 2^64.
CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string_view t = trim_field(text);
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (!t.empty() && ec == std::errc() && end == t.data() + t.size()) return {};
        return fmt::format("'{}' is not a seed: give a whole number 0 .. {}", text,
                           std::numeric_limits<std::uint64_t>::max());
      },
      "UINT64");
}

}  // namespace

void check_stations(const Context& ctx, const std::vector<std::string>& stations) {
  for_option("--station", [&] { resolve_stations(ctx.aircraft(), stations); });
}

CLI::Validator no_control_characters_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          require_no_control_characters(text, fmt::format("'{}'", one_line(text)));
        } catch (const InputError& e) {
          return e.what();
        }
        return {};
      },
      "TEXT");
}

CLI::Option* add_condition_option(CLI::App& cmd, std::string& condition) {
  return cmd.add_option(
      "--condition", condition,
      "flight condition (see `gustload conditions`; default: the aircraft's first, R191-06 for "
      "the built-in)");
}

CLI::Option* add_out_option(CLI::App& cmd, std::string& out, std::string_view what) {
  return cmd
      .add_option("--out", out,
                  fmt::format("output file: {} (written atomically; default: stdout)", what))
      ->check(non_empty_path_check());
}

CLI::Option* add_dt_option(CLI::App& cmd, double& dt_s) {
  return cmd.add_option("--dt", dt_s, "time step h, s")
      ->check(quantity_check(Quantity::time_step))
      ->capture_default_str();
}

CLI::Option* add_record_dt_option(CLI::App& cmd, std::optional<double>& dt_s) {
  return cmd.add_option("--dt", dt_s, "time step h, s (default: the flight record's interval)")
      ->check(quantity_check(Quantity::time_step));
}

CLI::Option* add_max_gap_option(CLI::App& cmd, double& max_gap_s) {
  return cmd.add_option("--max-gap", max_gap_s, "largest gap between rows of a record file, s")
      ->check(quantity_check(Quantity::max_gap))
      ->capture_default_str();
}

CLI::Option* add_station_option(CLI::App& cmd, std::vector<std::string>& stations,
                                std::string_view help) {
  return cmd.add_option("--station", stations, std::string(help))
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* add_seed_option(CLI::App& cmd, std::uint64_t& seed, std::string_view help) {
  return cmd.add_option("--seed", seed, std::string(help))
      ->check(seed_check())
      ->capture_default_str();
}

CLI::Option* add_duration_option(CLI::App& cmd, double& duration_s, std::string_view help) {
  return cmd.add_option("--duration", duration_s, std::string(help))
      ->check(quantity_check(Quantity::duration))
      ->capture_default_str();
}

CLI::Option* add_wind_option(CLI::App& cmd, std::string& wind, std::string_view help) {
  return cmd.add_option("--wind", wind, std::string(help));
}

void add_model_options(CLI::App& cmd, ModelOptions& o, ModelOptionsForm form) {
  auto* m = cmd.add_option("--model", o.models,
                           form.one ? "model number 1-5 (one; 5: Wagner and Kussner lift growth)"
                                    : "model number 1-5 (repeatable; 5: Wagner and Kussner lift "
                                      "growth)")
                ->expected(1)
                ->allow_extra_args(false)
                ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
                ->check(model_number_check());
  if (form.required) m->required();
  cmd.add_option("--lag", o.lags_per_s,
                 form.one ? "model 4 aerodynamic lag L, 1/s (one)"
                          : "model 4 aerodynamic lag L, 1/s (repeatable: one model-4 series per "
                            "value)")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(quantity_check(Quantity::lag));
  auto* gravity =
      cmd.add_flag("--gravity", o.gravity,
                   "keep the -(g sin theta0) theta term of Eq. 6 (the paper sets theta0 = 0)");
  if (!form.gravity) gravity->group("");  // hidden from --help
  cmd.add_option("--dof", o.dof,
                 "degrees of freedom: pitch-plunge (the paper's) or plunge (pitch frozen, theta = "
                 "q = 0: every station sees the c.g. load)")
      ->capture_default_str();
  cmd.add_option("--kussner", o.kussner_terms,
                 "model 5: terms of Kussner's approximation, 3 (default) or 2 (Jones)")
      ->check(CLI::IsMember({3, 2}))
      ->capture_default_str();
}

std::vector<ModelSpec> ModelOptions::specs(const Context& ctx) const {
  std::vector<ModelSpec> out;
  bool model4 = false, model5 = false;
  const DegreesOfFreedom degrees = parse_dof(dof);
  auto add = [&](const ModelSpec& spec) {
    out.push_back(spec.with_dof(degrees).with_kussner_terms(kussner_terms));
  };
  // A repeated --model or --lag would give identical columns: run it once, and say so.
  std::vector<int> numbers;
  for (int number : models) {
    if (std::find(numbers.begin(), numbers.end(), number) != numbers.end()) continue;
    numbers.push_back(number);
    const auto given = std::count(models.begin(), models.end(), number);
    if (given > 1)
      ctx.warn(fmt::format("--model {} is given {} times: it is run once", number, given));
  }
  std::vector<double> lags;
  for (double lag : lags_per_s) {
    if (std::find(lags.begin(), lags.end(), lag) != lags.end()) continue;
    lags.push_back(lag);
    const auto given = std::count(lags_per_s.begin(), lags_per_s.end(), lag);
    if (given > 1)
      ctx.warn(fmt::format("--lag {:g} is given {} times: it is run once", lag, given));
  }
  for (int number : numbers) {
    const ModelKind kind = model_kind_from_number(number);
    model5 = model5 || kind == ModelKind::unsteady_lift;
    if (kind == ModelKind::lagged_penetration) {
      model4 = true;
      if (lags_per_s.empty()) {
        throw InputError("model 4 needs an aerodynamic lag: add --lag L (1/s), e.g. --lag 20");
      }
      for (double lag : lags) add(ModelSpec::make(kind, lag, gravity));
    } else {
      add(ModelSpec::make(kind, 0.0, gravity));
    }
  }
  if (!model4 && !lags_per_s.empty()) {
    ctx.warn("--lag is ignored: it sets the lag of model 4, and no --model 4 is given");
  }
  if (!model5 && kussner_terms != 3) {
    ctx.warn(
        "--kussner is ignored: it sets model 5's Kussner approximation, and no --model 5 is "
        "given");
  }
  return out;
}

void write_result(const Context& ctx, const std::string& out, std::string_view data,
                  std::string_view summary, const std::vector<std::string>& inputs) {
  if (is_stdout(out)) {
    write_stdout(data);
    return;
  }
  write_file_atomically(out, data, ctx.with_aircraft(inputs));
  ctx.confirm(summary.empty() ? fmt::format("wrote {}", out)
                              : fmt::format("wrote {} ({})", out, summary));
}

namespace {

[[noreturn]] void stdout_failed(int err) {
  throw InputError(fmt::format("cannot write to standard output: {}",
                               err != 0 ? std::strerror(err) : "write error"));
}

}  // namespace

void print_stderr(std::string_view text) noexcept {
  std::fwrite(text.data(), 1, text.size(), stderr);
}

void write_stdout(std::string_view bytes) {
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size()) stdout_failed(errno);
}

void finish_stdout() {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) stdout_failed(errno);
}

void guard_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    const int opened = ::open("/dev/null", O_RDONLY);  // the lowest free descriptor: fd
    if (opened >= 0 && opened != fd) ::close(opened);
  }
}

StreamedOutput::StreamedOutput(const Context& ctx, const std::string& out,
                               const std::vector<std::string>& inputs) {
  if (!is_stdout(out)) file_.emplace(out, ctx.with_aircraft(inputs));
}

void StreamedOutput::write(std::string_view text) {
  if (file_) {
    file_->write(text);
  } else {
    write_stdout(text);
  }
}

void StreamedOutput::finish(const Context& ctx, std::string_view summary) {
  if (!file_) {
    finish_stdout();
    return;
  }
  file_->commit();
  ctx.confirm(fmt::format("wrote {} ({})", file_->path(), summary));
}

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled && ::isatty(STDERR_FILENO) == 1) {}

std::string progress_text(std::string_view label, std::size_t done, std::size_t total,
                          double elapsed_s) {
  constexpr std::size_t width = 40;
  const std::size_t shown = std::min(done, total);
  const std::size_t filled = width * shown / std::max<std::size_t>(total, 1);
  const std::size_t percent = 100 * shown / std::max<std::size_t>(total, 1);
  std::string left;
  if (shown > 0 && shown < total) {
    const double seconds =
        elapsed_s * static_cast<double>(total - shown) / static_cast<double>(shown);
    left = seconds < 60 ? fmt::format(", {:.0f} s left", std::ceil(seconds))
                        : fmt::format(", {:.0f} min left", std::ceil(seconds / 60));
  }
  return fmt::format("{} [{}{}] {:3d} % {}/{}{}", label, std::string(filled, '#'),
                     std::string(width - filled, '.'), percent, done, total, left);
}

void ProgressBar::update(std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // Padded, so that a shorter line (the time left shrinking) leaves nothing of the last behind.
  print_stderr(
      fmt::format("\r{:<{}}", progress_text(label_, done, total, elapsed_s), label_.size() + 80));
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) print_stderr("\n");
}

std::vector<std::string> input_files(const std::vector<WindSpec>& winds,
                                     const std::vector<std::string>& files) {
  std::vector<std::string> out = files;
  for (const WindSpec& w : winds) {
    if (const auto* f = std::get_if<FileWind>(&w.kind)) out.push_back(f->path);
  }
  return out;
}

}  // namespace gustload::cli
