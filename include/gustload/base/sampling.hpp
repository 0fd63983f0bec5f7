// How a record was sampled: what its spectrum holds near and above the Nyquist frequency f_N =
// 1/(2h). The EDR estimator (analysis/edr.hpp) fits a model of the record's spectrum and needs it;
// a record says it in its header (`# sampling: ...`, written by `gustload wind` and derive-wind).
//
// clang-format off
//   point          samples of the continuous signal at t_k = k h (no filter before sampling): the
//                  sampled one-sided spectrum is the folded sum S_h(f) = sum_{m in Z} S(|f + m/h|)
//   anti-aliased   the signal band-limited at f_N before sampling (a recorder's anti-alias filter,
//                  a filtered and decimated product): S_h(f) = S(f) for 0 <= f < f_N, nothing folded
//   ..., butterworth:N,FC
//                  a Butterworth filter of order N and corner FC [Hz] before sampling, whose
//                  |G(f)|^2 = 1 / (1 + (f / FC)^(2N)) multiplies S: with `point` the filtered
//                  signal is point-sampled, S_h(f) = sum_m |G(f + m/h)|^2 S(|f + m/h|); with
//                  `anti-aliased` it is band-limited at f_N besides, S_h(f) = |G(f)|^2 S(f)
// clang-format on
//
// Text form (directive, --sampling/--filter, Python): "point", "anti-aliased", "point,
// butterworth:4,10", "anti-aliased, butterworth:4,10" (case-insensitive; spaces free). Whether a
// combination is meaningful at a sample interval h is the estimator's check (an anti-aliased
// record whose filter corner is at or above f_N is not anti-aliased by that filter).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gustload {

enum class SamplingKind { point, anti_aliased };

/// A Butterworth low-pass: |G(f)|^2 = 1 / (1 + (f / corner)^(2 order)).
struct ButterworthFilter {
  int order = 0;         ///< N, checked against Quantity::filter_order
  double corner_hz = 0;  ///< f_c, checked against Quantity::frequency
  double gain2(double f_hz) const;
  std::string text() const;  ///< "butterworth:4,10" (shortest round-trip numbers)
};

struct Sampling {
  SamplingKind kind = SamplingKind::anti_aliased;
  std::optional<ButterworthFilter> filter;
  /// |G(f)|^2 of the filter, 1 without one.
  double filter_gain2(double f_hz) const { return filter ? filter->gain2(f_hz) : 1.0; }
  /// "point", "anti-aliased, butterworth:4,10": the text form above (parse_sampling reads it back).
  std::string text() const;
};

/// "point" or "anti-aliased" (also "antialiased", "anti_aliased"). InputError prefixed by `where`
/// (e.g. "w.csv, line 3, directive 'sampling': ") naming the accepted words.
SamplingKind parse_sampling_kind(std::string_view text, std::string_view where = {});
/// "butterworth:N,FC" (N whole, FC in Hz); "none" gives nullopt. InputError as above.
std::optional<ButterworthFilter> parse_sampling_filter(std::string_view text,
                                                       std::string_view where = {});
/// "KIND" or "KIND, FILTER" (the text form). InputError as above.
Sampling parse_sampling(std::string_view text, std::string_view where = {});

}  // namespace gustload
