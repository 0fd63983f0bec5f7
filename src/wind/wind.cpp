// Wind specs (include/gustload/wind/wind.hpp, docs/wind.md).
#include "gustload/wind/wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/wind/turbulence.hpp"
#include "wind/wind_file_reader.hpp"

namespace gustload {
namespace {

// The records library's read_wind_file, or null when the program links the core alone
// (wind/wind_file_reader.hpp). Constant-initialized: set before any dynamic initializer reads it.
detail::WindFileReader wind_file_reader = nullptr;

constexpr double kDefaultDuration_s = 10.0;
constexpr const char* kForms =
    "step:A@T, ramp:A@T0..T1, sine:A,F[@T], 1-cos:U,H[@T], dryden:SIGMA,L, vonkarman:SIGMA,L, "
    "file:PATH, or keywords as in vonkarman:sigma=6,L=2500 or vonkarman:edr=0.3,L=2500; see "
    "docs/wind.md";

[[noreturn]] void bad_spec(std::string_view spec, std::string_view why) {
  throw InputError(fmt::format("wind spec '{}': {} (forms: {})", spec, why, kForms));
}

// One parameter of a kind: its keyword, what it is (for messages), its quantity and default.
struct Parameter {
  std::string_view key;
  std::string_view what;
  Quantity quantity;
  bool has_default = false;
  double default_value = 0;
};

double number(std::string_view spec, std::string_view text, const Parameter& p) {
  const auto v = parse_finite_double(text);
  if (!v) bad_spec(spec, fmt::format("{} '{}' is not a finite number", p.what, trim(text)));
  return check_quantity(p.quantity, *v, fmt::format("wind spec '{}': ", spec));
}

std::vector<std::string_view> split(std::string_view text, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t at = text.find(sep, start);
    if (at == std::string_view::npos) {
      out.push_back(text.substr(start));
      return out;
    }
    out.push_back(text.substr(start, at - start));
    start = at + 1;
  }
}

template <std::size_t N>
using Values = std::array<double, N>;

// "k1=v1,k2=v2": every key known, none twice, every parameter without a default given.
template <std::size_t N>
Values<N> keyword_values(std::string_view spec, std::string_view args,
                         const std::array<Parameter, N>& params) {
  std::array<bool, N> given{};
  Values<N> out{};
  for (std::string_view item : split(args, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      bad_spec(spec, fmt::format("'{}' is not KEY=VALUE: a keyword form gives every parameter as "
                                 "KEY=VALUE",
                                 trim(item)));
    }
    const std::string key = ascii_lower(trim(item.substr(0, eq)));
    std::size_t i = 0;
    while (i < N && ascii_lower(params[i].key) != key) ++i;
    if (i == N) {
      std::string known;
      for (const auto& p : params) known += fmt::format("{}{}", known.empty() ? "" : ", ", p.key);
      bad_spec(spec, fmt::format("unknown parameter '{}' (this kind takes {})", key, known));
    }
    if (given[i]) bad_spec(spec, fmt::format("parameter '{}' given twice", params[i].key));
    given[i] = true;
    out[i] = number(spec, item.substr(eq + 1), params[i]);
  }
  for (std::size_t i = 0; i < N; ++i) {
    if (given[i]) continue;
    if (!params[i].has_default) {
      bad_spec(spec, fmt::format("missing parameter {} ({})", params[i].key, params[i].what));
    }
    out[i] = params[i].default_value;
  }
  return out;
}

// Positional "a,b": exactly `count` numbers into out[first..first+count).
template <std::size_t N>
void positional_values(std::string_view spec, std::string_view text,
                       const std::array<Parameter, N>& params, std::size_t first, std::size_t count,
                       Values<N>& out) {
  const auto items = split(text, ',');
  if (items.size() != count) {
    std::string what;
    for (std::size_t i = first; i < first + count; ++i) {
      what += fmt::format("{}{}", what.empty() ? "" : ", ", params[i].what);
    }
    bad_spec(spec, fmt::format("expected {} comma-separated number(s) ({}), got {}", count, what,
                               items.size()));
  }
  for (std::size_t i = 0; i < count; ++i)
    out[first + i] = number(spec, items[i], params[first + i]);
}

// "A@T" -> (A, T); "A" -> (A, nullopt).
std::pair<std::string_view, std::optional<std::string_view>> split_at(std::string_view args) {
  const std::size_t at = args.find('@');
  if (at == std::string_view::npos) return {args, std::nullopt};
  return {args.substr(0, at), args.substr(at + 1)};
}

bool keyword_form(std::string_view args) { return args.find('=') != std::string_view::npos; }

constexpr Parameter kAmplitude{"A", "amplitude A [ft/s]", Quantity::gust_velocity};
constexpr Parameter kStartOptional{"T", "start time T [s]", Quantity::time_stamp, true, 0.0};
constexpr Parameter kStartRequired{"T", "start time T [s]", Quantity::time_stamp};

WindKind parse_step(std::string_view spec, std::string_view args) {
  constexpr std::array params{kAmplitude, kStartRequired};
  Values<2> v{};
  if (keyword_form(args)) {
    v = keyword_values(spec, args, params);
  } else {
    const auto [a, t] = split_at(args);
    if (!t) bad_spec(spec, "expected step:A@T (amplitude ft/s, start time s)");
    positional_values(spec, a, params, 0, 1, v);
    positional_values(spec, *t, params, 1, 1, v);
  }
  return StepGust{v[0], v[1]};
}

WindKind parse_ramp(std::string_view spec, std::string_view args) {
  constexpr std::array params{kAmplitude,
                              Parameter{"T0", "start time T0 [s]", Quantity::time_stamp},
                              Parameter{"T1", "end time T1 [s]", Quantity::time_stamp}};
  Values<3> v{};
  if (keyword_form(args)) {
    v = keyword_values(spec, args, params);
  } else {
    const auto [a, range] = split_at(args);
    const std::size_t dots = range ? range->find("..") : std::string_view::npos;
    if (dots == std::string_view::npos) {
      bad_spec(spec, "expected ramp:A@T0..T1 (amplitude ft/s, start and end times s)");
    }
    positional_values(spec, a, params, 0, 1, v);
    positional_values(spec, range->substr(0, dots), params, 1, 1, v);
    positional_values(spec, range->substr(dots + 2), params, 2, 1, v);
  }
  if (!(v[2] > v[1])) bad_spec(spec, "the ramp must end after it starts (T1 > T0)");
  return RampGust{v[0], v[1], v[2]};
}

WindKind parse_sine(std::string_view spec, std::string_view args) {
  constexpr std::array params{kAmplitude, Parameter{"F", "frequency F [Hz]", Quantity::frequency},
                              kStartOptional};
  Values<3> v{};
  if (keyword_form(args)) {
    v = keyword_values(spec, args, params);
  } else {
    const auto [af, t] = split_at(args);
    positional_values(spec, af, params, 0, 2, v);
    v[2] = 0;
    if (t) positional_values(spec, *t, params, 2, 1, v);
  }
  return SineGust{v[0], v[1], v[2]};
}

WindKind parse_one_minus_cosine(std::string_view spec, std::string_view args) {
  constexpr std::array params{
      Parameter{"U", "design gust velocity U [ft/s]", Quantity::gust_velocity},
      Parameter{"H", "gradient distance H [ft]", Quantity::gust_gradient}, kStartOptional};
  Values<3> v{};
  if (keyword_form(args)) {
    v = keyword_values(spec, args, params);
  } else {
    const auto [uh, t] = split_at(args);
    positional_values(spec, uh, params, 0, 2, v);
    v[2] = 0;
    if (t) positional_values(spec, *t, params, 2, 1, v);
  }
  return OneMinusCosineGust{v[0], v[1], v[2]};
}

WindKind parse_turbulence(std::string_view spec, std::string_view args, TurbulenceForm form) {
  constexpr std::array params{Parameter{"sigma", "sigma_w [ft/s]", Quantity::turbulence_sigma},
                              Parameter{"L", "scale L_w [ft]", Quantity::turbulence_scale}};
  Values<2> v{};
  bool band_limited = false;
  if (keyword_form(args)) {
    // sampling=point|anti-aliased (the one word-valued keyword) taken out before the numbers.
    std::string numbers;
    bool sampling_given = false;
    for (std::string_view item : split(args, ',')) {
      const std::size_t eq = item.find('=');
      if (eq != std::string_view::npos && ascii_lower(trim(item.substr(0, eq))) == "sampling") {
        if (sampling_given) bad_spec(spec, "parameter 'sampling' given twice");
        sampling_given = true;
        band_limited =
            parse_sampling_kind(item.substr(eq + 1), fmt::format("wind spec '{}': ", spec)) ==
            SamplingKind::anti_aliased;
        continue;
      }
      numbers += fmt::format("{}{}", numbers.empty() ? "" : ",", item);
    }
    args = numbers;
    // sigma=S,L=L or edr=E,L=L (EDR in m^(2/3)/s, converted by sigma_w^2 = K eps^(2/3) L^(2/3),
    // edr.hpp; the same relation for Dryden).
    constexpr double kNotGiven = -1;
    constexpr std::array either{
        Parameter{"sigma", "sigma_w [ft/s]", Quantity::turbulence_sigma, true, kNotGiven},
        Parameter{"edr", "EDR [m^(2/3)/s]", Quantity::eddy_dissipation, true, kNotGiven},
        Parameter{"L", "scale L_w [ft]", Quantity::turbulence_scale}};
    const Values<3> k = keyword_values(spec, args, either);
    const bool sigma = k[0] != kNotGiven, edr = k[1] != kNotGiven;
    if (sigma == edr) {
      bad_spec(spec, sigma ? "give sigma or edr, not both"
                           : "missing parameter sigma (sigma_w [ft/s]) or edr (EDR [m^(2/3)/s])");
    }
    v = {sigma ? k[0] : sigma_from_edr_ftps(k[1], k[2]), k[2]};
    if (edr) {
      check_quantity(Quantity::turbulence_sigma, v[0],
                     fmt::format("wind spec '{}' (sigma_w of edr = {} m^(2/3)/s at L = {} ft): ",
                                 spec, k[1], k[2]));
    }
  } else {
    positional_values(spec, args, params, 0, 2, v);
  }
  TurbulenceSpec t = TurbulenceSpec::make(form, v[0], v[1]);
  t.band_limited = band_limited;
  return TurbulenceWind{t};
}

// Time of sample k, with a tolerance so that t = T "on the grid" counts as reached.
inline bool reached(double t, double T, double h) { return t >= T - 1e-9 * h; }

// Samples of a synthetic wind: its duration (or natural length) at h.
std::size_t synthetic_samples(const WindSpec& spec, const WindContext& c, double natural_s) {
  return wind_sample_count(spec.text, c.duration_s > 0 ? c.duration_s : natural_s, c.dt_s);
}

template <class F>
WindSeries sampled(const WindSpec& spec, const WindContext& c, double natural_s, F&& w) {
  WindSeries out;
  out.dt_s = c.dt_s;
  out.description = spec.text;
  out.sampling = Sampling{SamplingKind::point, std::nullopt};  // the values at the instants
  const std::size_t n = synthetic_samples(spec, c, natural_s);
  out.wg_ftps.resize(n);
  for (std::size_t k = 0; k < n; ++k) out.wg_ftps[k] = w(static_cast<double>(k) * c.dt_s);
  return out;
}

// The true airspeed V [ft/s]: in range where the spec turns distance into time, else 0 (not
// given) or in range.
void check_airspeed(const WindSpec& spec, double V) {
  if (spec.needs_airspeed()) {
    check_quantity(Quantity::true_airspeed, V,
                   fmt::format("wind '{}' (distance is turned into time): ", spec.text));
  } else if (V != 0) {
    check_quantity(Quantity::true_airspeed, V, fmt::format("wind '{}': ", spec.text));
  }
}

void check_context(const WindSpec& spec, const WindContext& c) {
  const std::string where = fmt::format("wind '{}': ", spec.text);
  check_quantity(Quantity::time_step, c.dt_s, where);
  check_quantity(Quantity::duration, c.duration_s, where);
  if (spec.is_file()) check_quantity(Quantity::max_gap, c.max_gap_s, where);
  check_airspeed(spec, c.true_airspeed_ftps);
}

}  // namespace

WindSpec WindSpec::parse(std::string_view text) {
  const std::string_view spec = trim(text);
  const std::size_t colon = spec.find(':');
  if (colon == std::string_view::npos) bad_spec(spec, "missing ':' after the kind");
  const std::string kind = ascii_lower(trim(spec.substr(0, colon)));
  const std::string_view args = spec.substr(colon + 1);
  WindSpec out;
  out.text = std::string(spec);
  if (kind == "file") {
    if (args.empty()) bad_spec(spec, "empty path");
    out.kind = FileWind{std::string(args)};
  } else if (trim(args).empty()) {
    bad_spec(spec, fmt::format("no parameters after '{}:'", kind));
  } else if (kind == "step") {
    out.kind = parse_step(spec, args);
  } else if (kind == "ramp") {
    out.kind = parse_ramp(spec, args);
  } else if (kind == "sine") {
    out.kind = parse_sine(spec, args);
  } else if (kind == "1-cos" || kind == "1-cosine" || kind == "one-minus-cosine") {
    out.kind = parse_one_minus_cosine(spec, args);
  } else if (kind == "dryden") {
    out.kind = parse_turbulence(spec, args, TurbulenceForm::dryden);
  } else if (kind == "vonkarman" || kind == "von-karman" || kind == "karman") {
    out.kind = parse_turbulence(spec, args, TurbulenceForm::von_karman);
  } else {
    bad_spec(spec, fmt::format("unknown kind '{}'", kind));
  }
  return out;
}

bool WindSpec::needs_airspeed() const {
  return std::holds_alternative<OneMinusCosineGust>(kind) ||
         std::holds_alternative<TurbulenceWind>(kind);
}

std::optional<double> WindSpec::natural_duration_s(double V) const {
  check_airspeed(*this, V);
  struct Visitor {
    double V;
    std::optional<double> operator()(const StepGust& g) const {
      return g.start_s + kDefaultDuration_s;
    }
    std::optional<double> operator()(const RampGust& g) const {
      return g.end_s + kDefaultDuration_s;
    }
    std::optional<double> operator()(const SineGust& g) const {
      return g.start_s + kDefaultDuration_s;
    }
    std::optional<double> operator()(const OneMinusCosineGust& g) const {
      return std::max(kDefaultDuration_s, g.start_s + 2 * g.gradient_ft / V + 2.0);
    }
    std::optional<double> operator()(const TurbulenceWind&) const { return kDefaultDuration_s; }
    std::optional<double> operator()(const FileWind&) const { return std::nullopt; }
  };
  const auto d = std::visit(Visitor{V}, kind);
  // A start time far before 0 gives a negative "natural" length: the default then.
  if (d && !(*d > 0)) return kDefaultDuration_s;
  return d;
}

std::optional<double> WindSeries::recorded_airspeed_ftps() const {
  // `gustload wind` writes "true airspeed", derive-wind "mean true airspeed" (the airspeed its
  // distances were computed with): either is the airspeed the wind's times belong to.
  for (const auto& [key, value] : directives) {
    const std::string k = ascii_lower(key);
    if (k != "true airspeed" && k != "mean true airspeed") continue;
    // "771 ft/s" or "235 m/s"
    const std::size_t space = value.find(' ');
    const auto v = parse_finite_double(value.substr(0, space));
    if (!v) return std::nullopt;
    const std::string unit =
        space == std::string::npos ? "ft/s" : ascii_lower(trim(value.substr(space)));
    if (unit.rfind("ft/s", 0) == 0) return *v;
    if (unit.rfind("m/s", 0) == 0) return *v * units::kFeetPerMeter;
    return std::nullopt;
  }
  return std::nullopt;
}

std::size_t wind_sample_count(std::string_view what, double duration_s, double dt_s) {
  const double n = std::floor(duration_s / dt_s + 1e-9) + 1;
  if (!(n <= static_cast<double>(kMaxWindSamples))) {
    throw InputError(fmt::format(
        "wind '{}': {} s at h = {} s is {:.3g} samples, more than the {} allowed (2 GiB)", what,
        duration_s, dt_s, n, kMaxWindSamples));
  }
  return static_cast<std::size_t>(n);
}

void detail::set_wind_file_reader(WindFileReader reader) noexcept { wind_file_reader = reader; }

WindSeries make_wind(const WindSpec& spec, const WindContext& c) {
  check_context(spec, c);
  const double h = c.dt_s;
  const double V = c.true_airspeed_ftps;
  const double natural = spec.natural_duration_s(V).value_or(0);
  struct Visitor {
    const WindSpec& spec;
    const WindContext& c;
    double h, V, natural;
    WindSeries operator()(const FileWind& f) const {
      if (!wind_file_reader) {
        throw InputError(fmt::format(
            "wind '{}': reading wind files needs the record readers (gustload::records); this "
            "program links gustload::core alone",
            spec.text));
      }
      WindSeries w = wind_file_reader(f.path, c);
      w.description = spec.text;
      return w;
    }
    WindSeries operator()(const StepGust& g) const {
      return sampled(spec, c, natural,
                     [&](double t) { return reached(t, g.start_s, h) ? g.amplitude_ftps : 0.0; });
    }
    WindSeries operator()(const RampGust& g) const {
      return sampled(spec, c, natural, [&](double t) {
        if (t <= g.start_s) return 0.0;
        if (reached(t, g.end_s, h)) return g.amplitude_ftps;
        return g.amplitude_ftps * (t - g.start_s) / (g.end_s - g.start_s);
      });
    }
    WindSeries operator()(const SineGust& g) const {
      // At F = 1/(2h) every sample falls on a zero crossing (w = 1e-16 ft/s); above it the samples
      // are those of a slower sine (an alias): meaningless either way, so refused.
      if (g.frequency_hz >= 0.5 / h) {
        bad_spec(
            spec.text,
            fmt::format("F = {} Hz is not below the Nyquist frequency 1/(2h) = {} Hz at h = {} "
                        "s: the sampled sine would be zero (F = 1/(2h)) or an alias of a "
                        "slower one; use F < {} Hz or a smaller time step",
                        g.frequency_hz, 0.5 / h, h, 0.5 / h));
      }
      return sampled(spec, c, natural, [&](double t) {
        return reached(t, g.start_s, h)
                   ? g.amplitude_ftps * std::sin(2 * units::kPi * g.frequency_hz * (t - g.start_s))
                   : 0.0;
      });
    }
    WindSeries operator()(const OneMinusCosineGust& g) const {
      return sampled(spec, c, natural, [&](double t) {
        const double x = V * (t - g.start_s);  // distance flown into the gust, ft
        if (x <= 0 || x >= 2 * g.gradient_ft) return 0.0;
        return 0.5 * g.amplitude_ftps * (1 - std::cos(units::kPi * x / g.gradient_ft));
      });
    }
    WindSeries operator()(const TurbulenceWind& w) const {
      WindSeries out;
      out.dt_s = h;
      out.description = fmt::format("{} (seed {})", spec.text, c.seed);
      out.sampling =
          Sampling{w.turbulence.band_limited ? SamplingKind::anti_aliased : SamplingKind::point,
                   std::nullopt};
      out.wg_ftps =
          generate_turbulence(w.turbulence, V, h, synthetic_samples(spec, c, natural), c.seed);
      return out;
    }
  };
  return std::visit(Visitor{spec, c, h, V, natural}, spec.kind);
}

std::optional<WindFootprint> wind_footprint(const WindSpec& spec, const WindContext& c) {
  check_context(spec, c);
  if (spec.is_file()) return std::nullopt;
  const double V = c.true_airspeed_ftps;
  WindFootprint out;
  out.samples = synthetic_samples(spec, c, spec.natural_duration_s(V).value_or(0));
  const auto* turbulence = std::get_if<TurbulenceWind>(&spec.kind);
  out.peak_bytes = turbulence
                       ? turbulence_memory_bytes(turbulence->turbulence, V, c.dt_s, out.samples)
                       : std::uint64_t{sizeof(double)} * out.samples;
  return out;
}

WindSeries wind_from_samples(std::vector<double> wg_ftps, double dt_s, double t0_s,
                             std::string description) {
  const std::string where = fmt::format("wind '{}': ", description);
  check_quantity(Quantity::time_step, dt_s, where);
  check_quantity(Quantity::time_stamp, t0_s, where);
  if (wg_ftps.empty()) throw InputError(where + "no sample");
  if (wg_ftps.size() > kMaxWindSamples) {
    throw InputError(fmt::format("{}{} samples, more than the {} allowed (2 GiB)", where,
                                 wg_ftps.size(), kMaxWindSamples));
  }
  check_samples(Quantity::gust_velocity, wg_ftps, where);
  WindSeries w;
  w.dt_s = dt_s;
  w.t0_s = t0_s;
  w.wg_ftps = std::move(wg_ftps);
  w.description = std::move(description);
  return w;
}

WindSeries make_wind(std::string_view spec, const WindContext& context) {
  return make_wind(WindSpec::parse(spec), context);
}

std::string wind_csv_header(const WindSeries& wind, std::optional<double> true_airspeed_ftps) {
  std::string out = fmt::format("# gustload wind: {}\n", one_line(wind.description));
  out += "# wg positive: down\n";
  if (wind.sampling) out += fmt::format("# sampling: {}\n", wind.sampling->text());
  if (true_airspeed_ftps) out += fmt::format("# true airspeed: {} ft/s\n", *true_airspeed_ftps);
  out += fmt::format("# sample interval: {} s\n", wind.dt_s);
  out += "t [s],wg [ft/s]\n";
  return out;
}

void append_wind_csv_rows(const WindSeries& wind, std::size_t first, std::size_t count,
                          std::string& out) {
  auto it = std::back_inserter(out);
  const std::size_t end = std::min(first + count, wind.wg_ftps.size());
  // Times as grid_time writes them (base/text.hpp): "0.7", not "0.7000000000000001".
  const int decimals = grid_time_decimals(wind.dt_s, wind.t0_s);
  for (std::size_t k = first; k < end; ++k) {
    fmt::format_to(it, "{},{}\n", grid_time(wind.time_s(k), decimals), wind.wg_ftps[k]);
  }
}

std::string wind_csv(const WindSeries& wind, std::optional<double> true_airspeed_ftps) {
  std::string out;
  out.reserve(wind.wg_ftps.size() * 28 + 300);
  out += wind_csv_header(wind, true_airspeed_ftps);
  append_wind_csv_rows(wind, 0, wind.wg_ftps.size(), out);
  return out;
}

}  // namespace gustload
