// Radar scans, one at a time (include/gustload/io/scan_reader.hpp).
#include "gustload/io/scan_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "gustload/base/errors.hpp"
#include "gustload/base/text.hpp"
#include "gustload/base/units.hpp"
#include "gustload/io/csv.hpp"
#include "gustload/io/netcdf_record.hpp"
#include "gustload/io/record_units.hpp"
#include "io/netcdf_scans.hpp"

namespace gustload {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class JsonLinesScanReader final : public ScanReader {
 public:
  JsonLinesScanReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  bool next(RadarScan& scan) override {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_;
      if (!trim(text).empty()) {
        parse(text, scan);
        return true;
      }
    }
    if (in_.bad()) throw InputError(fmt::format("{}: read error after line {}", name_, line_));
    return false;
  }
  bool recoverable() const override { return true; }
  const std::string& name() const override { return name_; }

 private:
  [[noreturn]] void fail(std::string_view message) const {
    throw InputError(fmt::format("{}, line {}: {}", name_, line_, message));
  }

  // An array of numbers (null: NaN where allowed), each times `factor`.
  std::vector<double> numbers(const nlohmann::json& j, const char* key, double factor,
                              bool nulls) const {
    if (!j.is_array()) fail(fmt::format("'{}' is not an array", key));
    if (j.empty()) fail(fmt::format("'{}' is empty", key));
    std::vector<double> out;
    out.reserve(j.size());
    for (std::size_t i = 0; i < j.size(); ++i) {
      const nlohmann::json& x = j[i];
      if (x.is_null() && nulls) {
        out.push_back(kNaN);
      } else if (x.is_number()) {
        out.push_back(x.get<double>() * factor);
      } else {
        fail(fmt::format("'{}'[{}] is {}, not a number{}", key, i, x.dump(),
                         nulls ? " or null" : ""));
      }
    }
    return out;
  }

  void parse(const std::string& text, RadarScan& scan) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      fail(fmt::format("not a JSON object: {}", e.what()));
    }
    if (!j.is_object()) fail("not a JSON object {\"t_s\": ..., \"range_ft\": [...], ...}");
    static const char* const known[] = {"t_s",     "range_ft", "range_m",
                                        "wg_ftps", "wg_mps",   "wg_positive"};
    for (const auto& item : j.items()) {
      if (std::find_if(std::begin(known), std::end(known),
                       [&](const char* k) { return item.key() == k; }) == std::end(known)) {
        fail(
            fmt::format("unknown key '{}' (a scan has t_s, range_ft or range_m, wg_ftps or wg_mps, "
                        "wg_positive)",
                        item.key()));
      }
    }
    RadarScan s;
    s.line = line_;
    if (!j.contains("t_s") || !j["t_s"].is_number()) fail("'t_s' (a number, s) is missing");
    s.t_s = j["t_s"].get<double>();
    const bool ft = j.contains("range_ft"), m = j.contains("range_m");
    if (ft && m) fail("both 'range_ft' and 'range_m': give one");
    if (ft || m) {
      range_ft_ = ft ? numbers(j["range_ft"], "range_ft", 1.0, false)
                     : numbers(j["range_m"], "range_m", units::kFeetPerMeter, false);
    } else if (range_ft_.empty()) {
      fail("no 'range_ft' or 'range_m', and no earlier scan gave one");
    }
    s.range_ft = range_ft_;
    const bool wft = j.contains("wg_ftps"), wm = j.contains("wg_mps");
    if (wft == wm) fail(wft ? "both 'wg_ftps' and 'wg_mps': give one" : "no 'wg_ftps' or 'wg_mps'");
    double sign = 1;
    if (j.contains("wg_positive")) {
      const nlohmann::json& p = j["wg_positive"];
      if (p == "up") {
        sign = -1;
      } else if (p != "down") {
        fail(fmt::format("'wg_positive' is {}: expected \"up\" or \"down\"", p.dump()));
      }
    }
    s.wg_ftps = wft ? numbers(j["wg_ftps"], "wg_ftps", sign, true)
                    : numbers(j["wg_mps"], "wg_mps", sign * units::kFeetPerMeter, true);
    if (s.wg_ftps.size() != s.range_ft.size()) {
      fail(fmt::format("{} w_g values for {} ranges{}", s.wg_ftps.size(), s.range_ft.size(),
                       ft || m ? "" : " (the range grid of an earlier scan)"));
    }
    scan = std::move(s);
  }

  std::istream& in_;
  std::string name_;
  std::size_t line_ = 0;
  std::vector<double> range_ft_;  // the last grid given
};

class JsonLinesFile final : public ScanReader {
 public:
  explicit JsonLinesFile(const std::string& path) : file_(path), reader_(file_, path) {}
  bool next(RadarScan& scan) override { return reader_.next(scan); }
  bool recoverable() const override { return true; }
  const std::string& name() const override { return reader_.name(); }

 private:
  std::ifstream file_;
  JsonLinesScanReader reader_;
};

// CSV: rows t, range, wg; consecutive rows of one time are a scan.
class CsvScanReader final : public ScanReader {
 public:
  explicit CsvScanReader(const std::string& path) : csv_(path), name_(path) {
    const auto column = [&](const char* name, UnitKind kind, const char* hint) {
      const std::size_t c = csv_.require_column(name);
      const auto f = unit_factor(kind, csv_.columns()[c].unit);
      if (!f) {
        csv_.fail_header(c, fmt::format("unit '{}' not accepted for {}: write {}",
                                        csv_.columns()[c].unit, name, hint));
      }
      return std::pair(c, *f);
    };
    const auto [t, t_factor] = column("t", UnitKind::time, "'t [s]'");
    const auto [r, r_factor] = column("range", UnitKind::length, "'range [ft]' or 'range [m]'");
    const auto [w, w_factor] = column("wg", UnitKind::speed, "'wg [ft/s]' or 'wg [m/s]'");
    factor_ = {t_factor, r_factor, w_factor};
    if (auto sign = csv_.directive("wg positive")) {
      const std::string v = ascii_lower(*sign);
      if (v == "up") {
        factor_[2] = -factor_[2];
      } else if (v != "down") {
        throw InputError(
            fmt::format("{}: comment '# wg positive: {}': expected 'up' or 'down'", path, *sign));
      }
    }
    csv_.select({t, r, w}, true);
    have_row_ = read_row();
  }

  bool next(RadarScan& scan) override {
    if (!have_row_) return false;
    RadarScan s;
    s.t_s = row_[0];
    s.line = csv_.line_number();
    while (have_row_ && row_[0] == s.t_s) {
      if (std::isnan(row_[1])) csv_.fail(1, "the range is empty");
      s.range_ft.push_back(row_[1]);
      s.wg_ftps.push_back(row_[2]);
      have_row_ = read_row();
    }
    scan = std::move(s);
    return true;
  }
  bool recoverable() const override { return false; }
  const std::string& name() const override { return name_; }

 private:
  bool read_row() {
    if (!csv_.next(row_)) return false;
    if (std::isnan(row_[0])) csv_.fail(0, "the time is empty");
    for (std::size_t i = 0; i < 3; ++i) row_[i] *= factor_[i];
    return true;
  }

  CsvReader csv_;
  std::string name_;
  std::array<double, 3> factor_{};
  std::array<double, 3> row_{};
  bool have_row_ = false;
};

}  // namespace

std::unique_ptr<ScanReader> json_lines_scan_reader(std::istream& in, std::string name) {
  return std::make_unique<JsonLinesScanReader>(in, std::move(name));
}

std::unique_ptr<ScanReader> open_scan_file(const std::string& path) {
  std::ifstream probe(path, std::ios::binary);
  if (!probe) throw InputError(fmt::format("{}: cannot open the scan file", path));
  if (is_netcdf_file(path)) return netcdf_scan_reader(path);
  char c = 0;
  while (probe.get(c) && (c == ' ' || c == '\t' || c == '\r' || c == '\n')) {
  }
  if (probe && c == '{') return std::make_unique<JsonLinesFile>(path);
  return std::make_unique<CsvScanReader>(path);
}

}  // namespace gustload
