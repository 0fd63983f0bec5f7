// Record sampling models (include/gustload/base/sampling.hpp).
#include "gustload/base/sampling.hpp"

#include <fmt/format.h>

#include <cmath>

#include "gustload/base/errors.hpp"
#include "gustload/base/quantity.hpp"
#include "gustload/base/text.hpp"

namespace gustload {
namespace {

constexpr const char* kForms =
    "expected 'point' or 'anti-aliased', optionally followed by ', butterworth:ORDER,CORNER_HZ' "
    "(e.g. 'anti-aliased, butterworth:4,10')";

}  // namespace

double ButterworthFilter::gain2(double f_hz) const {
  return 1 / (1 + std::pow(std::abs(f_hz) / corner_hz, 2 * order));
}

std::string ButterworthFilter::text() const {
  return fmt::format("butterworth:{},{}", order, corner_hz);
}

std::string Sampling::text() const {
  const char* k = kind == SamplingKind::point ? "point" : "anti-aliased";
  return filter ? fmt::format("{}, {}", k, filter->text()) : std::string(k);
}

SamplingKind parse_sampling_kind(std::string_view text, std::string_view where) {
  const std::string k = ascii_lower(trim(text));
  if (k == "point") return SamplingKind::point;
  if (k == "anti-aliased" || k == "antialiased" || k == "anti_aliased") {
    return SamplingKind::anti_aliased;
  }
  throw InputError(fmt::format("{}sampling '{}': {}", where, trim(text), kForms));
}

std::optional<ButterworthFilter> parse_sampling_filter(std::string_view text,
                                                       std::string_view where) {
  const std::string f = ascii_lower(trim(text));
  if (f == "none") return std::nullopt;
  constexpr std::string_view kPrefix = "butterworth:";
  const std::size_t comma = f.find(',');
  if (f.rfind(kPrefix, 0) != 0 || comma == std::string::npos) {
    throw InputError(fmt::format(
        "{}filter '{}': expected 'butterworth:ORDER,CORNER_HZ' (e.g. 'butterworth:4,10') or "
        "'none'",
        where, trim(text)));
  }
  const std::string_view body = std::string_view(f).substr(kPrefix.size());
  const std::size_t c = body.find(',');
  const auto order = parse_finite_double(body.substr(0, c));
  const auto corner = parse_finite_double(body.substr(c + 1));
  if (!order || !corner) {
    throw InputError(
        fmt::format("{}filter '{}': ORDER and CORNER_HZ must be numbers", where, trim(text)));
  }
  const std::string prefix = fmt::format("{}filter '{}': ", where, trim(text));
  ButterworthFilter out;
  out.order = static_cast<int>(check_quantity(Quantity::filter_order, *order, prefix));
  out.corner_hz = check_quantity(Quantity::frequency, *corner, prefix + "corner ");
  return out;
}

Sampling parse_sampling(std::string_view text, std::string_view where) {
  const std::size_t comma = text.find(',');
  Sampling out;
  out.kind = parse_sampling_kind(text.substr(0, comma), where);
  if (comma != std::string_view::npos)
    out.filter = parse_sampling_filter(text.substr(comma + 1), where);
  return out;
}

}  // namespace gustload
