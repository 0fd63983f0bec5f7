// Forecasts of the cabin loads from radar scans (include/gustload/analysis/forecast.hpp).
#include "gustload/analysis/forecast.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/numerics/compensated_sum.hpp"

namespace gustload {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A scan time within this fraction of h of a sample is on it (times in a file are decimal).
constexpr double kOnSampleFraction = 1e-9;

// One forecast input: u = (1 - f) b[j] + f b[j + 1] over the finite bins (f = 0 at the ends).
struct Tap {
  std::size_t j = 0;  // index among the finite bins
  double f = 0;
};

// What a row needs from its load series, for every column c of a [row][column] matrix X of
// `rows` rows (a column is one row of the forecast): over the forecast rows k >= first, the first
// largest |X|, the extremes, the largest trailing mean square (NaN while the window is not full)
// and, per threshold class, the first row whose trailing rms reaches it (or none).
struct ColumnStats {
  std::vector<std::size_t> peak;
  std::vector<double> peak_abs, max, min, ms_max;
  std::vector<std::size_t> first_reach;  // [class][column]; kNone: not reached
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
};

// compensated_add (numerics/compensated_sum.hpp) with its branch as a select: the same
// operations on the same values, so the same result to the bit, but no branch for the CPU to
// mispredict (the larger magnitude of two load squares is a coin toss) and a loop over columns
// the compiler can vectorize.
inline void neumaier_add(double& sum, double& compensation, double x) noexcept {
  const double t = sum + x;
  const bool sum_larger = std::fabs(sum) >= std::fabs(x);
  const double big = sum_larger ? sum : x, small = sum_larger ? x : sum;
  compensation += (big - t) + small;
  sum = t;
}

// One pass over X for every column at once (the inner loops run along a row, contiguous, without
// a call: one row of a forecast is a handful of columns). The trailing window is TrailingWindow's
// (hazard.cpp) operation for operation, a column per lane: Neumaier sums of the squares, the
// oldest square subtracted, and the sum restarted from the fresh one every n samples, so the
// numbers are its numbers to the bit.
ColumnStats column_stats(const double* X, std::size_t rows, std::size_t L, std::size_t first,
                         std::size_t n, std::span<const double> thresholds_g) {
  ColumnStats st;
  st.peak.resize(L);
  st.peak_abs.resize(L);
  st.max.resize(L);
  st.min.resize(L);
  st.ms_max.resize(L);
  st.first_reach.assign(thresholds_g.size() * L, ColumnStats::kNone);
  for (std::size_t c = 0; c < L; ++c) {
    st.peak_abs[c] = std::abs(X[first * L + c]);
    st.max[c] = st.min[c] = X[first * L + c];
  }
  std::vector<double> run_s(L, 0.0), run_c(L, 0.0), fresh_s(L, 0.0), fresh_c(L, 0.0);
  double* __restrict rs = run_s.data();
  double* __restrict rc = run_c.data();
  double* __restrict fs = fresh_s.data();
  double* __restrict fc = fresh_c.data();
  std::vector<double> sum_max_v(L, -1.0);  // -1: no full window yet
  double* __restrict sum_max = sum_max_v.data();
  double* __restrict pa = st.peak_abs.data();
  double* __restrict mx = st.max.data();
  double* __restrict mn = st.min.data();
  std::size_t fresh_count = 0;
  std::size_t unreached = thresholds_g.size() * L;
  for (std::size_t k = 0; k < rows; ++k) {
    const double* x = X + k * L;
    if (k >= n) {
      const double* old = X + (k - n) * L;
      for (std::size_t c = 0; c < L; ++c) neumaier_add(rs[c], rc[c], -old[c] * old[c]);
    }
    for (std::size_t c = 0; c < L; ++c) {
      const double x2 = x[c] * x[c];
      neumaier_add(rs[c], rc[c], x2);
      neumaier_add(fs[c], fc[c], x2);
    }
    if (++fresh_count == n) {  // the fresh sums hold exactly the last n squares
      std::copy(fs, fs + L, rs);
      std::copy(fc, fc + L, rc);
      std::fill(fs, fs + L, 0.0);
      std::fill(fc, fc + L, 0.0);
      fresh_count = 0;
    }
    if (k < first) continue;
    for (std::size_t c = 0; c < L; ++c) {  // selects, not branches (the peak's row: below)
      const double a = std::abs(x[c]);
      pa[c] = a > pa[c] ? a : pa[c];
      mx[c] = x[c] > mx[c] ? x[c] : mx[c];
      mn[c] = x[c] < mn[c] ? x[c] : mn[c];
    }
    if (k + 1 < n) continue;  // the window is not full
    // The largest mean square: the largest sum of squares over n, divided once at the end (a
    // correctly rounded division by n > 0 is monotone, so the same number), and its root once.
    for (std::size_t c = 0; c < L; ++c) {
      const double sum = std::max(0.0, rs[c] + rc[c]);
      sum_max[c] = sum > sum_max[c] ? sum : sum_max[c];
    }
    if (unreached == 0) continue;
    const auto n_samples = static_cast<double>(n);
    for (std::size_t t = 0; t < thresholds_g.size(); ++t) {
      for (std::size_t c = 0; c < L; ++c) {
        std::size_t& reach = st.first_reach[t * L + c];
        if (reach != ColumnStats::kNone) continue;
        const double ms = std::max(0.0, rs[c] + rc[c]) / n_samples;
        if (std::sqrt(ms) >= thresholds_g[t]) reach = k, --unreached;
      }
    }
  }
  for (std::size_t c = 0; c < L; ++c) {
    st.ms_max[c] = sum_max[c] < 0 ? kNaN : sum_max[c] / static_cast<double>(n);
  }
  // The peak: the first forecast row whose |X| is the largest (the first that exceeds all before).
  for (std::size_t c = 0; c < L; ++c) {
    std::size_t k = first;
    while (std::abs(X[k * L + c]) != pa[c]) ++k;
    st.peak[c] = k;
  }
  return st;
}

}  // namespace

Predictor::Predictor(const Aircraft& aircraft, const ForecastRequest& q)
    : aircraft_(aircraft),
      point_(resolve(aircraft, q.condition)),
      specs_(q.models),
      cabin_(q.cabin),
      dt_s_(check_quantity(Quantity::time_step, q.dt_s, "forecast: ")),
      thresholds_(q.thresholds),
      noise_ftps_(q.noise_ftps),
      keep_series_(q.keep_series) {
  if (specs_.empty()) throw InputError("forecast: give at least one model (1-5)");
  check_stability(point_);
  window_ = hazard_window_samples(q.window_s, dt_s_);
  if (!(std::isfinite(noise_ftps_) && noise_ftps_ >= 0)) {
    throw InputError(fmt::format("forecast: radar noise S = {} ft/s must be >= 0", noise_ftps_));
  }
  if (noise_ftps_ > 0) check_quantity(Quantity::gust_velocity, noise_ftps_, "forecast: noise: ");
  if (cabin_) {
    const std::vector<double> grid = cabin_->stations();  // checks the grid
    engine_stations_ = {grid.front(), grid.back()};
  } else {
    stations_ft_ = resolve_stations(aircraft, q.stations);
    if (stations_ft_.empty()) throw InputError("forecast: give at least one station (e.g. cg)");
    for (double d : stations_ft_) {
      check_quantity(Quantity::station, d, "forecast: ");
      station_names_.push_back(aircraft_.station_name(d));
    }
    engine_stations_ = stations_ft_;
  }
  carried_.emplace(StreamingEngine::for_condition(point_, specs_, engine_stations_, dt_s_));
  rest_ = carried_;
  work_ = carried_;
  loads_ = specs_.size() * engine_stations_.size();
  past_rows_ = window_;  // window - 1 past loads at most, and one spare
  past_.assign(past_rows_ * loads_, 0.0);
}

const double* Predictor::past_row(std::int64_t sample) const {
  return past_.data() + static_cast<std::size_t>(sample) % past_rows_ * loads_;
}

void Predictor::remember(std::int64_t sample) {
  if (sample < 0) return;  // an anticipating model's response before the record
  const std::span<const double> loads = carried_->loads_g();
  std::copy(loads.begin(), loads.end(),
            past_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(sample) %
                                                        past_rows_ * loads_));
  past_last_ = sample;
}

void Predictor::carry_to(std::int64_t k_n, double t_s, Forecast& out) {
  const auto pushed = static_cast<std::int64_t>(carried_->samples_pushed());
  const auto reach = static_cast<std::int64_t>(prev_u_.size());
  if (k_n - prev_k_ > reach) {
    out.notes.push_back(fmt::format(
        "a gap of {} s since the previous scan (at {} s), which reached {} s ahead: the flown "
        "wind of {} .. {} s holds its last value, {} ft/s",
        t_s - last_t_s_, last_t_s_, static_cast<double>(reach - 1) * dt_s_,
        t0_s_ + static_cast<double>(prev_k_ + reach) * dt_s_,
        t0_s_ + static_cast<double>(k_n - 1) * dt_s_, prev_u_.back()));
  }
  const int latency = carried_->latency_samples();
  for (std::int64_t k = pushed; k < k_n; ++k) {
    const std::int64_t i = std::min(k - prev_k_, reach - 1);
    const bool ok = carried_->push(prev_u_[static_cast<std::size_t>(i)]);
    GUSTLOAD_ASSERT(ok, "a checked wind sample was refused");
    remember(k - latency);
  }
}

void Predictor::impulse_responses(std::size_t samples) {
  if (samples <= impulse_len_) return;
  // The engine's response from rest to u = 1, 0, 0, ...: g[m] for m = -1 .. samples - 2.
  StreamingEngine e = *rest_;
  const int latency = e.latency_samples();
  impulse_.assign(loads_ * samples, 0.0);
  for (std::size_t p = 0; p < samples + 1; ++p) {
    const bool ok = e.push(p == 0 ? 1.0 : 0.0);
    GUSTLOAD_ASSERT(ok, "an impulse sample was refused");
    const std::int64_t m = static_cast<std::int64_t>(p) - latency;  // the loads' sample
    if (m + 1 < 0 || m + 1 >= static_cast<std::int64_t>(samples)) continue;
    const std::span<const double> loads = e.loads_g();
    for (std::size_t c = 0; c < loads_; ++c) {
      impulse_[c * samples + static_cast<std::size_t>(m + 1)] = loads[c];
    }
  }
  impulse_len_ = samples;
}

Forecast Predictor::update(double t_s, std::span<const double> range_ft,
                           std::span<const double> wg_ftps) {
  // ---- checks: a refused scan leaves the state unchanged ----
  check_quantity(Quantity::time_stamp, t_s, "scan: t_s: ");
  if (range_ft.empty()) throw InputError(fmt::format("scan at t = {} s: no range bin", t_s));
  if (range_ft.size() != wg_ftps.size()) {
    throw InputError(fmt::format("scan at t = {} s: {} ranges but {} w_g values", t_s,
                                 range_ft.size(), wg_ftps.size()));
  }
  for (std::size_t j = 0; j < range_ft.size(); ++j) {
    // The messages are formatted only for a bad value (two checks a bin, thousands a scan).
    if (!in_range(Quantity::distance_stamp, range_ft[j])) {
      check_quantity(Quantity::distance_stamp, range_ft[j],
                     fmt::format("scan at t = {} s: range bin {}: ", t_s, j));
    }
    if (range_ft[j] < 0) {
      throw InputError(fmt::format(
          "scan at t = {} s: range bin {} is {} ft, behind the c.g.: ranges are ahead (>= 0)", t_s,
          j, range_ft[j]));
    }
    if (j > 0 && !(range_ft[j] > range_ft[j - 1])) {
      throw InputError(fmt::format(
          "scan at t = {} s: range bin {} ({} ft) is not beyond bin {} ({} ft): ranges must "
          "increase",
          t_s, j, range_ft[j], j - 1, range_ft[j - 1]));
    }
    if (!std::isnan(wg_ftps[j]) && !in_range(Quantity::gust_velocity, wg_ftps[j])) {
      check_quantity(Quantity::gust_velocity, wg_ftps[j],
                     fmt::format("scan at t = {} s: bin {} (range {} ft): ", t_s, j, range_ft[j]));
    }
  }
  if (scans_ > 0 && t_s == last_t_s_) {
    throw InputError(
        fmt::format("scan at t = {} s: the same time as the previous scan (a duplicate)", t_s));
  }
  if (scans_ > 0 && t_s < last_t_s_) {
    throw InputError(fmt::format(
        "scan at t = {} s: late (the latest scan was at {} s; the state has moved past it)", t_s,
        last_t_s_));
  }
  std::vector<double> r, b;  // the finite bins
  std::vector<std::size_t> bin_of;
  for (std::size_t j = 0; j < range_ft.size(); ++j) {
    if (std::isnan(wg_ftps[j])) continue;
    r.push_back(range_ft[j]);
    b.push_back(wg_ftps[j]);
    bin_of.push_back(j);
  }
  if (r.empty()) throw InputError(fmt::format("scan at t = {} s: every bin is NaN", t_s));
  const double t0 = scans_ == 0 ? t_s : t0_s_;
  const std::int64_t k_n =
      scans_ == 0 ? 0
                  : static_cast<std::int64_t>(std::ceil((t_s - t0) / dt_s_ - kOnSampleFraction));
  if (scans_ > 0 && static_cast<double>(k_n - prev_k_) > static_cast<double>(kMaxWindSamples)) {
    throw InputError(fmt::format(
        "scan at t = {} s: {} s after the previous scan is more than {} samples of h = {} s", t_s,
        t_s - last_t_s_, kMaxWindSamples, dt_s_));
  }
  const double V = point_.true_airspeed_ftps;
  // Resampling along the path: u[i] = w_g(V (t_{k_n + i} - t_n)), up to the last finite bin.
  std::vector<double> u;
  std::vector<Tap> taps;
  const double last_ft = r.back() * (1 + 1e-12);
  std::size_t j = 0;
  for (std::size_t i = 0;; ++i) {
    const double tau = t0 + static_cast<double>(k_n + static_cast<std::int64_t>(i)) * dt_s_ - t_s;
    const double x = std::max(0.0, V * tau);
    if (x > last_ft || u.size() >= kMaxWindSamples) break;
    while (j + 1 < r.size() && r[j + 1] <= x) ++j;
    Tap tap{j, 0.0};
    if (j + 1 < r.size() && x > r[j]) tap.f = (x - r[j]) / (r[j + 1] - r[j]);
    taps.push_back(tap);
    u.push_back(tap.f == 0 ? b[j] : (1 - tap.f) * b[j] + tap.f * b[j + 1]);
  }
  if (u.empty()) {
    throw InputError(fmt::format(
        "scan at t = {} s: it reaches {} ft, short of the next sample ({} ft ahead at {} ft/s)",
        t_s, r.back(), V * (t0 + static_cast<double>(k_n) * dt_s_ - t_s), V));
  }

  // ---- accepted: carry the state, then forecast ----
  Forecast out;
  out.t_s = t_s;
  out.first_sample = k_n;
  out.samples = u.size();
  out.t_first_s = t0 + static_cast<double>(k_n) * dt_s_;
  out.horizon_s = static_cast<double>(u.size() - 1) * dt_s_;
  if (scans_ > 0) carry_to(k_n, t_s, out);
  if (bin_of.size() < range_ft.size()) {
    out.notes.push_back(fmt::format(
        "{} NaN bin(s) of {}: the wind between the finite bins is interpolated{}",
        range_ft.size() - bin_of.size(), range_ft.size(),
        std::isnan(wg_ftps.back()) ? ", and the reach ends at the last finite bin" : ""));
  }
  if (r.front() > 0) {
    out.notes.push_back(fmt::format(
        "the first finite bin is {} ft ahead: the wind nearer than that holds its value",
        r.front()));
  }
  if (scans_ > 0 &&
      !std::equal(range_ft.begin(), range_ft.end(), prev_range_ft_.begin(), prev_range_ft_.end())) {
    out.notes.push_back(fmt::format("the range grid changed ({} bins, {} .. {} ft)",
                                    range_ft.size(), range_ft.front(), range_ft.back()));
  }
  if (static_cast<double>(u.size()) < static_cast<double>(window_)) {
    out.notes.push_back(fmt::format(
        "the reach ({} s) is shorter than the window ({} s): the trailing rms takes past loads",
        out.horizon_s, window_s()));
  }

  const int latency = carried_->latency_samples();
  const std::size_t K = u.size();
  const std::int64_t begin =
      std::max<std::int64_t>(0, k_n - static_cast<std::int64_t>(window_) + 1);
  const std::size_t rows = static_cast<std::size_t>(k_n - begin) + K;
  series_.resize(rows * loads_);
  for (std::int64_t s = begin; s < k_n && s <= past_last_; ++s) {
    const double* row = past_row(s);
    std::copy(row, row + loads_,
              series_.begin() +
                  static_cast<std::ptrdiff_t>(static_cast<std::size_t>(s - begin) * loads_));
  }
  *work_ = *carried_;
  const auto store = [&] {
    const std::int64_t s = work_->sample_index(0);
    if (s < begin) return;
    const std::span<const double> loads = work_->loads_g();
    std::copy(loads.begin(), loads.end(),
              series_.begin() +
                  static_cast<std::ptrdiff_t>(static_cast<std::size_t>(s - begin) * loads_));
  };
  {
    // One block through the engine's kernel (the same numbers as single pushes, to the bit): the
    // loads after input i refer to sample s0 + i (model 0's, as store() takes them).
    const std::int64_t s0 = work_->sample_index(0) + 1;
    block_.resize(K * loads_);
    const std::size_t taken = work_->push(u, block_);
    GUSTLOAD_ASSERT(taken == K, "a checked wind sample was refused");
    const std::size_t skip = static_cast<std::size_t>(std::clamp<std::int64_t>(
        begin - s0, 0, static_cast<std::int64_t>(K)));  // rows before the series' first
    std::copy(
        block_.begin() + static_cast<std::ptrdiff_t>(skip * loads_), block_.end(),
        series_.begin() +
            static_cast<std::ptrdiff_t>(
                static_cast<std::size_t>(s0 + static_cast<std::int64_t>(skip) - begin) * loads_));
  }
  if (latency > 0) {
    work_->finish();
    store();
  }
  if (noise_ftps_ > 0) impulse_responses(K + 1);

  // ---- rows ----
  const std::size_t S = engine_stations_.size();
  const std::size_t first = static_cast<std::size_t>(k_n - begin);  // series row of sample k_n
  std::vector<double> thresholds_g;
  if (thresholds_) {
    for (const auto& cls : thresholds_->classes) thresholds_g.push_back(cls.second);
  }
  std::vector<double> g, w;
  const auto time_of = [&](std::size_t row) {
    return t0 + static_cast<double>(begin + static_cast<std::int64_t>(row)) * dt_s_;
  };
  // Row i's loads: column i of the L-column matrix X (rows x L); g its impulse response (noise).
  const auto make_row = [&](const ModelSpec& spec, double d, std::string name, const double* X,
                            std::size_t L, std::size_t i, const ColumnStats& st) {
    ForecastRow row;
    row.spec = spec;
    row.station_ft = d;
    row.station_name = std::move(name);
    const std::size_t peak = st.peak[i];
    row.rms_max_g = std::sqrt(st.ms_max[i]);
    row.dn_max_g = st.max[i];
    row.dn_min_g = st.min[i];
    row.peak_abs_g = st.peak_abs[i];
    row.t_peak_s = time_of(peak);
    row.lead_time_s = row.t_peak_s - t_s;
    if (thresholds_ && !std::isnan(row.rms_max_g)) {
      row.severity = thresholds_->classify(row.rms_max_g);
      for (std::size_t c = thresholds_g.size(); c-- > 0;) {
        const std::size_t reach = st.first_reach[c * L + i];
        if (reach == ColumnStats::kNone) continue;
        const double t_reach = time_of(reach);
        out.alerts.push_back({spec, d, row.station_name, thresholds_->classes[c].first,
                              thresholds_->classes[c].second, t_reach, t_reach - t_s});
        break;  // the highest level reached
      }
    }
    if (noise_ftps_ > 0) {
      // w_j = sum_i g[p - i] W_ij over the inputs i = 0 .. p + 1 (past K - 1: the held last one).
      const std::size_t p = peak - first;
      w.assign(b.size(), 0.0);
      for (std::size_t q = 0; q <= p + 1; ++q) {
        const double gq = g[p + 1 - q];  // g[m] at index m + 1
        const Tap& tap = taps[std::min(q, K - 1)];
        w[tap.j] += (1 - tap.f) * gq;
        if (tap.f != 0) w[tap.j + 1] += tap.f * gq;
      }
      double sum = 0;
      for (double x : w) sum += x * x;
      row.sigma_noise_g = noise_ftps_ * std::sqrt(sum);
    }
    if (keep_series_) {
      row.dn_g.resize(K);
      for (std::size_t k = 0; k < K; ++k) row.dn_g[k] = X[(first + k) * L + i];
    }
    return row;
  };
  const auto load_of = [&](std::size_t k, std::size_t c) { return series_[k * loads_ + c]; };
  const auto impulse = [&](std::size_t c, std::size_t m) { return impulse_[c * impulse_len_ + m]; };
  if (!cabin_) {
    const ColumnStats st = column_stats(series_.data(), rows, loads_, first, window_, thresholds_g);
    for (std::size_t m = 0; m < specs_.size(); ++m) {
      for (std::size_t s = 0; s < S; ++s) {
        const std::size_t c = m * S + s;
        if (noise_ftps_ > 0) {
          g.resize(K + 1);
          for (std::size_t i = 0; i < K + 1; ++i) g[i] = impulse(c, i);
        }
        out.rows.push_back(
            make_row(specs_[m], stations_ft_[s], station_names_[s], series_.data(), loads_, c, st));
      }
    }
  } else {
    // Along the cabin: the basis from the loads at the grid's ends D1, D2 (affine in d); per
    // model the worst zone d of its exact envelope, and its loads dn(d) as column m of X.
    const std::size_t M = specs_.size();
    const double d1 = engine_stations_[0], d2 = engine_stations_[1];
    std::vector<double> cg(K), per_ft(K), t(K), zone_ft(M), alpha(M);
    for (std::size_t m = 0; m < M; ++m) {
      const std::size_t c1 = m * S, c2 = m * S + 1;
      for (std::size_t i = 0; i < K; ++i) {
        const double l1 = load_of(first + i, c1), l2 = load_of(first + i, c2);
        per_ft[i] = (l2 - l1) / (d2 - d1);
        cg[i] = l1 - d1 * per_ft[i];
        t[i] = time_of(first + i);
      }
      const CabinEnvelope env = cabin_envelope(specs_[m], cg, per_ft, t, *cabin_);
      const EnvelopeStation& hi = env.worst_max();
      const EnvelopeStation& lo = env.worst_min();
      zone_ft[m] = hi.dn_max_g >= -lo.dn_min_g ? hi.station_ft : lo.station_ft;
      alpha[m] = (zone_ft[m] - d1) / (d2 - d1);  // dn(d) = (1 - a) dn(D1) + a dn(D2)
    }
    const auto at = [](double a, double x1, double x2) {
      return a == 0 ? x1 : a == 1 ? x2 : x1 + a * (x2 - x1);
    };
    std::vector<double> X(rows * M);
    for (std::size_t k = 0; k < rows; ++k) {
      for (std::size_t m = 0; m < M; ++m) {
        X[k * M + m] = at(alpha[m], load_of(k, m * S), load_of(k, m * S + 1));
      }
    }
    const ColumnStats st = column_stats(X.data(), rows, M, first, window_, thresholds_g);
    for (std::size_t m = 0; m < M; ++m) {
      if (noise_ftps_ > 0) {
        g.resize(K + 1);
        for (std::size_t i = 0; i < K + 1; ++i) {
          g[i] = at(alpha[m], impulse(m * S, i), impulse(m * S + 1, i));
        }
      }
      out.rows.push_back(
          make_row(specs_[m], zone_ft[m], aircraft_.station_name(zone_ft[m]), X.data(), M, m, st));
    }
  }

  // ---- the new state ----
  if (scans_ == 0) t0_s_ = t_s;
  prev_u_ = std::move(u);
  prev_k_ = k_n;
  last_t_s_ = t_s;
  prev_range_ft_.assign(range_ft.begin(), range_ft.end());
  ++scans_;
  return out;
}

}  // namespace gustload
