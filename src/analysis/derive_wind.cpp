// The vertical wind from recorder channels (include/gustload/analysis/derive_wind.hpp).
#include "gustload/analysis/derive_wind.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>

#include "analysis/derive_wind_internal.hpp"
#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/suggest.hpp"
#include "gustload/base/text.hpp"
#include "gustload/io/record.hpp"
#include "gustload/io/record_units.hpp"

namespace gustload {
namespace {

// The channels in the order they are read: what each key means, its unit kind and its range.
enum Channel { kTas, kAlpha, kTheta, kHdot, kQ, kBeta, kPhi, kR, kChannels };

struct ChannelInfo {
  std::string_view key;
  UnitKind kind;
  Quantity quantity;
  std::string_view example;  // a column label for messages
};

// clang-format off
constexpr std::array<ChannelInfo, kChannels> kInfo = {{
  {"tas", UnitKind::speed, Quantity::true_airspeed, "TAS [kt]"},
  {"alpha", UnitKind::angle, Quantity::flow_angle, "AOA [deg]"},
  {"theta", UnitKind::angle, Quantity::pitch_attitude, "PITCH [deg]"},
  {"hdot", UnitKind::speed, Quantity::vertical_speed, "VS [ft/min]"},
  {"q", UnitKind::angular_rate, Quantity::body_rate, "Q [deg/s]"},
  {"beta", UnitKind::angle, Quantity::flow_angle, "SLIP [deg]"},
  {"phi", UnitKind::angle, Quantity::roll_attitude, "ROLL [deg]"},
  {"r", UnitKind::angular_rate, Quantity::body_rate, "R [deg/s]"},
}};
// clang-format on

const std::string& column_of(const DeriveWindChannels& c, int channel) {
  switch (channel) {
    case kTas:
      return c.tas;
    case kAlpha:
      return c.alpha;
    case kTheta:
      return c.theta;
    case kHdot:
      return c.hdot;
    case kQ:
      return c.q;
    case kBeta:
      return c.beta;
    case kPhi:
      return c.phi;
    default:
      return c.r;
  }
}

std::string& column_of(DeriveWindChannels& c, int channel) {
  return const_cast<std::string&>(column_of(static_cast<const DeriveWindChannels&>(c), channel));
}

// The samples one channel has: times and values in gustload's units.
struct Samples {
  int channel = 0;
  std::size_t column = 0;
  std::vector<double> t_s, value;
};

std::string shortest(double v) { return fmt::format("{}", v); }

}  // namespace

double vertical_wind_up_ftps(const AirDataSample& s, double vane_offset_ft) {
  const double ta = std::tan(s.alpha_rad), tb = std::tan(s.beta_rad);
  const double ct = std::cos(s.theta_rad), st = std::sin(s.theta_rad);
  const double theta_rate = s.q_radps * std::cos(s.phi_rad) - s.r_radps * std::sin(s.phi_rad);
  double relative_up = 0;
  if (s.beta_rad == 0 && s.phi_rad == 0) {
    // The simple form, written as the difference of angles (no cancellation for theta ~ alpha).
    relative_up = s.true_airspeed_ftps * std::sin(s.theta_rad - s.alpha_rad);
  } else {
    const double D = std::sqrt(1 + ta * ta + tb * tb);
    relative_up = s.true_airspeed_ftps / D *
                  (st - tb * ct * std::sin(s.phi_rad) - ta * ct * std::cos(s.phi_rad));
  }
  return s.hdot_ftps + vane_offset_ft * theta_rate * ct - relative_up;
}

DeriveWindChannels parse_derive_wind_channels(const std::vector<std::string>& texts) {
  DeriveWindChannels out;
  std::vector<std::string_view> keys{"t"};
  for (const auto& info : kInfo) keys.push_back(info.key);
  std::vector<bool> given(kChannels + 1, false);
  for (const std::string& text : texts) {
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      throw InputError(fmt::format(
          "channel '{}': expected NAME=COLUMN, a channel (tas, alpha, theta, hdot, q, beta, phi, "
          "r, t) and the record's column holding it, e.g. tas=TAS",
          text));
    }
    const std::string key = text.substr(0, eq), column = text.substr(eq + 1);
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      throw InputError(fmt::format(
          "channel '{}': unknown channel '{}'{} (tas, alpha, theta, hdot, q, beta, phi, r, t)",
          text, key, did_you_mean(key, keys)));
    }
    const auto index = static_cast<std::size_t>(it - keys.begin());
    if (given[index]) throw InputError(fmt::format("channel '{}' given twice", key));
    given[index] = true;
    if (index == 0) {
      out.t = column;
    } else {
      column_of(out, static_cast<int>(index - 1)) = column;
    }
  }
  for (int c : {kTas, kAlpha, kTheta, kHdot}) {
    if (column_of(out, c).empty()) {
      throw InputError(fmt::format(
          "the vertical wind needs the channel {} (--channel {}=COLUMN): tas, alpha, theta and "
          "hdot are required",
          kInfo[static_cast<std::size_t>(c)].key, kInfo[static_cast<std::size_t>(c)].key));
    }
  }
  if (!out.r.empty() && out.phi.empty()) {
    throw InputError(
        "the yaw rate r enters only with the roll angle (theta' = q cos(phi) - r sin(phi)): give "
        "phi too, or leave r out");
  }
  return out;
}

DerivedWind derive_wind(const DeriveWindRequest& q) {
  const std::string where = fmt::format("{}: ", q.path);
  check_quantity(Quantity::vane_offset, q.vane_offset_ft, where);
  check_quantity(Quantity::max_gap, q.max_gap_s, where);
  if (q.window) {
    check_quantity(Quantity::time_stamp, q.window->start_s, where);
    check_quantity(Quantity::time_stamp, q.window->end_s, where);
  }
  DeriveWindChannels names = q.channels;
  for (int c : {kTas, kAlpha, kTheta, kHdot}) {
    if (column_of(names, c).empty()) {
      throw InputError(fmt::format("{}the channel {} is required", where,
                                   kInfo[static_cast<std::size_t>(c)].key));
    }
  }
  if (!names.r.empty() && names.phi.empty()) {
    throw InputError(where + "the yaw rate r enters only with the roll angle phi");
  }
  if (q.vane_offset_ft != 0 && names.q.empty()) {
    throw InputError(fmt::format(
        "{}a vane offset of {} ft needs the pitch rate: give the channel q (the vane's velocity "
        "l q cos(theta))",
        where, q.vane_offset_ft));
  }
  DerivedWind out;
  out.source = q.path;
  if (!names.q.empty() && q.vane_offset_ft == 0) {
    out.warnings.push_back(fmt::format(
        "{}the pitch rate q is read but has no effect: the vane offset is 0 ft", where));
  }

  const std::unique_ptr<RecordReader> record = open_record(q.path);
  RecordReader& rec = *record;
  // The wind is a sum of the recorder's channels and so has their sampling: the file's directive,
  // or what recorders deliver (filtered before sampling: the EDR estimator's default).
  const Sampling sampling = record_sampling(rec).value_or(Sampling{});
  const std::size_t t_col = rec.require_column(names.t);
  const auto t_factor = unit_factor(UnitKind::time, rec.columns()[t_col].unit);
  if (!t_factor) {
    rec.fail_header(t_col, fmt::format("unit '{}' not accepted for the time: write '{} [s]'",
                                       rec.columns()[t_col].unit, names.t));
  }
  std::vector<Samples> channels;
  std::vector<double> factors;
  std::vector<std::size_t> columns{t_col};
  for (int c = 0; c < kChannels; ++c) {
    const std::string& name = column_of(names, c);
    if (name.empty()) continue;
    const ChannelInfo& info = kInfo[static_cast<std::size_t>(c)];
    const std::size_t col = rec.require_column(name);
    if (col == t_col) rec.fail_header(col, "the time column cannot be a channel");
    for (const Samples& other : channels) {
      if (other.column == col) {
        rec.fail_header(col,
                        fmt::format("one column for two channels ({} and {})",
                                    kInfo[static_cast<std::size_t>(other.channel)].key, info.key));
      }
    }
    const std::string& unit = rec.columns()[col].unit;
    const auto factor = unit_factor(info.kind, unit);
    if (!factor) {
      rec.fail_header(col, fmt::format("{} for {}: write e.g. '{}' ({})",
                                       unit.empty() ? std::string("no unit")
                                                    : fmt::format("unit '{}' not accepted", unit),
                                       info.key, info.example, accepted_units(info.kind)));
    }
    channels.push_back({c, col, {}, {}});
    factors.push_back(*factor);
    columns.push_back(col);
  }
  rec.select(columns, true);

  IndexLimits limits;
  limits.column = t_col;
  limits.noun = "time";
  limits.unit = "s";
  limits.record = "a recorder file";
  IndexCheck check(rec, limits);
  std::vector<double> row(columns.size());
  const double start = q.window ? q.window->start_s : -std::numeric_limits<double>::infinity();
  const double end = q.window ? q.window->end_s : std::numeric_limits<double>::infinity();
  while (rec.next(row)) {
    if (std::isnan(row[0])) rec.fail(t_col, "no time in this row (an empty or missing value)");
    const double t = row[0] * *t_factor;
    if (!in_range(Quantity::time_stamp, t)) {
      rec.fail(t_col, fmt::format("time {} s is outside the accepted range {}", t,
                                  range_text(Quantity::time_stamp)));
    }
    check.add(row[0], t);
    if (t < start) continue;
    if (t > end) break;
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const double raw = row[c + 1];
      if (std::isnan(raw)) continue;  // not sampled in this row
      Samples& s = channels[c];
      const ChannelInfo& info = kInfo[static_cast<std::size_t>(s.channel)];
      const double v = raw * factors[c];
      if (!in_range(info.quantity, v)) {
        const QuantityInfo& qi = quantity_info(info.quantity);
        rec.fail(s.column, fmt::format("{}: {} = {} {} is out of range {} (a unit error?)",
                                       info.key, qi.name, v, qi.unit, range_text(qi.quantity)));
      }
      if (!s.t_s.empty() && t - s.t_s.back() > q.max_gap_s) {
        rec.fail(
            s.column,
            fmt::format("{} has no sample for {} s (since t = {} s): longer than the gap "
                        "limit of {} s",
                        info.key, shortest(t - s.t_s.back()), shortest(s.t_s.back()), q.max_gap_s));
      }
      s.t_s.push_back(t);
      s.value.push_back(v);
    }
  }
  check.finish();
  for (const Samples& s : channels) {
    if (s.t_s.size() < 2) {
      throw InputError(fmt::format(
          "{}, {}: {} sample(s) of {} ({}){}; it needs at least 2", q.path, rec.header_location(),
          s.t_s.size(), kInfo[static_cast<std::size_t>(s.channel)].key,
          rec.columns()[s.column].label(),
          q.window ? fmt::format(" in the window {}:{} s", q.window->start_s, q.window->end_s)
                   : ""));
    }
  }
  out.labelled_synthetic = rec.metadata_mentions("SYNTHETIC");

  // The fastest channel (most samples; the first on ties) gives the times; the span every channel
  // covers bounds them.
  std::size_t fastest = 0;
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].t_s.size() > channels[fastest].t_s.size()) fastest = c;
    lo = std::max(lo, channels[c].t_s.front());
    hi = std::min(hi, channels[c].t_s.back());
  }
  const Samples& base = channels[fastest];
  out.fastest = std::string(kInfo[static_cast<std::size_t>(base.channel)].key);
  const auto first = std::lower_bound(base.t_s.begin(), base.t_s.end(), lo);
  const auto last = std::upper_bound(base.t_s.begin(), base.t_s.end(), hi);
  if (last - first < 2) {
    std::string spans;
    for (const Samples& s : channels) {
      spans +=
          fmt::format("{}{} {}..{} s", spans.empty() ? "" : ", ",
                      kInfo[static_cast<std::size_t>(s.channel)].key, s.t_s.front(), s.t_s.back());
    }
    throw InputError(
        fmt::format("{}: the channels share fewer than 2 samples of {} ({}): nothing to derive",
                    q.path, out.fastest, spans));
  }
  const auto dropped =
      static_cast<std::size_t>((first - base.t_s.begin()) + (base.t_s.end() - last));
  if (dropped > 0) {
    out.warnings.push_back(fmt::format(
        "{}: {} sample(s) of {} outside {}..{} s, the span every channel covers, are left out",
        q.path, dropped, out.fastest, lo, hi));
  }
  const std::vector<double> times(first, last);

  // Every channel at the output times: linear between its own samples.
  std::array<std::vector<double>, kChannels> at;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const Samples& s = channels[c];
    std::vector<double>& v = at[static_cast<std::size_t>(s.channel)];
    v.resize(times.size());
    bool interpolated = false;
    std::size_t j = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double T = times[k];
      while (j + 1 < s.t_s.size() && s.t_s[j + 1] <= T) ++j;
      if (s.t_s[j] == T) {
        v[k] = s.value[j];
      } else {
        GUSTLOAD_ASSERT(j + 1 < s.t_s.size() && s.t_s[j] < T && T < s.t_s[j + 1],
                        "output times lie within every channel's span");
        const double w = (T - s.t_s[j]) / (s.t_s[j + 1] - s.t_s[j]);
        v[k] = s.value[j] + w * (s.value[j + 1] - s.value[j]);
        interpolated = true;
      }
    }
    if (interpolated) {
      out.interpolated.emplace_back(kInfo[static_cast<std::size_t>(s.channel)].key);
    }
  }

  const bool has_q = !names.q.empty(), has_beta = !names.beta.empty();
  const bool has_phi = !names.phi.empty(), has_r = !names.r.empty();
  out.full_form = has_beta || has_phi;
  out.t_s.resize(times.size());
  out.wg_ftps.resize(times.size());
  double airspeed_sum = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    AirDataSample s;
    s.true_airspeed_ftps = at[kTas][k];
    s.alpha_rad = at[kAlpha][k];
    s.theta_rad = at[kTheta][k];
    s.hdot_ftps = at[kHdot][k];
    if (has_q) s.q_radps = at[kQ][k];
    if (has_beta) s.beta_rad = at[kBeta][k];
    if (has_phi) s.phi_rad = at[kPhi][k];
    if (has_r) s.r_radps = at[kR][k];
    const double wg = -vertical_wind_up_ftps(s, q.vane_offset_ft);
    if (!in_range(Quantity::gust_velocity, wg)) {
      throw InputError(fmt::format(
          "{}: at t = {} s the derived w_g = {} ft/s is out of range {} (check the channels' "
          "units and signs: hdot positive up, angles nose up)",
          q.path, times[k], wg, range_text(Quantity::gust_velocity)));
    }
    const double t_cg = times[k] + q.vane_offset_ft / s.true_airspeed_ftps;
    if (k > 0 && !(t_cg > out.t_s[k - 1])) {
      throw InputError(fmt::format(
          "{}: at t = {} s the time at the c.g. t + l/V = {} s is not after the previous sample's "
          "{} s (the airspeed changes faster than the sampling allows)",
          q.path, times[k], t_cg, out.t_s[k - 1]));
    }
    out.t_s[k] = t_cg;
    out.wg_ftps[k] = wg;
    airspeed_sum += s.true_airspeed_ftps;
  }
  out.mean_airspeed_ftps = airspeed_sum / static_cast<double>(times.size());

  // The header.
  std::string formula =
      out.full_form ? std::string(
                          "w_up = hdot + l theta' cos(theta) - V D^-1 [sin(theta) - tan(beta) "
                          "cos(theta) sin(phi) - tan(alpha) cos(theta) cos(phi)], D = sqrt(1 + "
                          "tan^2(alpha) + tan^2(beta))")
                    : std::string(
                          "w_up = hdot + l q cos(theta) - V sin(theta - alpha) (sideslip and roll "
                          "neglected)");
  if (out.full_form) {
    formula += has_r ? ", theta' = q cos(phi) - r sin(phi)" : ", theta' = q";
    if (!has_beta) formula += ", beta = 0";
    if (!has_phi) formula += ", phi = 0";
  }
  formula += "; w_g = -w_up; NCAR-RAF Bulletin 23 (Lenschow and Spyers-Duran 1989)";
  std::string channel_list = fmt::format("t={}", rec.columns()[t_col].label());
  for (const Samples& s : channels) {
    channel_list +=
        fmt::format(", {}={} ({} samples)", kInfo[static_cast<std::size_t>(s.channel)].key,
                    rec.columns()[s.column].label(), s.t_s.size());
  }
  std::string interpolated = "none";
  if (!out.interpolated.empty()) {
    interpolated.clear();
    for (const auto& k : out.interpolated) interpolated += (interpolated.empty() ? "" : ", ") + k;
    interpolated += fmt::format(" (linearly, onto the times of {})", out.fastest);
  }
  out.directives = {
      {"gustload derive-wind", "vertical wind from air data and inertial data"},
      {"source", q.path},
      {"formula", formula},
      {"channels", channel_list},
      {"interpolated", interpolated},
      {"vane offset",
       fmt::format("{} ft ahead of the c.g.; times are at the c.g. (t + l/V)", q.vane_offset_ft)},
      {"mean true airspeed", fmt::format("{} ft/s", out.mean_airspeed_ftps)},
      {"sampling", sampling.text()},
      {"wg positive", "down"},
  };
  return out;
}

std::string derived_wind_csv(const DerivedWind& w) {
  std::string out;
  out.reserve(w.t_s.size() * 40 + 1000);
  for (const auto& [key, value] : w.directives) {
    out += fmt::format("# {}: {}\n", key, one_line(value));
  }
  if (w.labelled_synthetic) out += "# SYNTHETIC recorder data, not flight measurements\n";
  out += "t [s],wg [ft/s]\n";
  auto it = std::back_inserter(out);
  for (std::size_t k = 0; k < w.t_s.size(); ++k)
    fmt::format_to(it, "{},{}\n", w.t_s[k], w.wg_ftps[k]);
  return out;
}

}  // namespace gustload
