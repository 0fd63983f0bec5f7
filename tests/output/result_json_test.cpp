// The result serialisation (result_json.hpp): the rules every command's --format json and every
// Python result dict follow.
#include "gustload/output/result_json.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "gustload/analysis/batch_files.hpp"
#include "gustload/base/units.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/io/flight_data.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/numerics/load_statistics.hpp"
#include "gustload/output/report.hpp"
#include "gustload/wind/wind.hpp"

namespace gustload {
namespace {

using nlohmann::json;

HazardRow row_of(const ModelSpec& spec) {
  HazardRow r;
  r.spec = spec;
  r.station_ft = -52.89;
  r.station_name = "aft";
  r.rms_max_g = std::numeric_limits<double>::quiet_NaN();  // record shorter than the window
  r.t_rms_max_s = std::numeric_limits<double>::quiet_NaN();
  r.window_max_g = std::numeric_limits<double>::quiet_NaN();
  r.window_min_g = std::numeric_limits<double>::quiet_NaN();
  r.peak_abs_g = 0.1 + 0.2;  // 0.30000000000000004: needs 17 digits
  r.t_peak_s = 31.220000000000002;
  return r;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(ResultJson, ModelIsItsNumberAndTheLagOfModelFourElseNull) {
  const json four =
      json::parse(to_json(row_of(ModelSpec::make(ModelKind::lagged_penetration, 20))));
  EXPECT_EQ(four["model"], 4);
  EXPECT_EQ(four["lag_per_s"], 20.0);
  for (int n : {1, 2, 3}) {
    const json j = json::parse(to_json(row_of(ModelSpec::make(n))));
    EXPECT_EQ(j["model"], n);
    EXPECT_TRUE(j["lag_per_s"].is_null()) << n;  // not 0 or inf (JSON has no inf)
  }
}

TEST(ResultJson, UndefinedValuesAreNullAndDoublesReadBackBitForBit) {
  const HazardRow r = row_of(ModelSpec::make(1));
  const json j = json::parse(to_json(r));
  EXPECT_TRUE(j["rms_max_g"].is_null());
  EXPECT_TRUE(j["window_max_g"].is_null());
  EXPECT_EQ(bits(j["peak_abs_g"].get<double>()), bits(r.peak_abs_g));
  EXPECT_EQ(bits(j["t_peak_s"].get<double>()), bits(r.t_peak_s));
  EXPECT_EQ(bits(j["station_ft"].get<double>()), bits(-52.89));
  EXPECT_EQ(j["station"], "aft");
  EXPECT_FALSE(j.contains("severity"));  // only with thresholds
}

TEST(ResultJson, IndentIsOneLineOrThatManySpaces) {
  const HazardRow r = row_of(ModelSpec::make(1));
  EXPECT_EQ(to_json(r).find('\n'), std::string::npos);
  const std::string two = to_json(r, 2);
  EXPECT_EQ(two.substr(0, 4), "{\n  ");
  EXPECT_NE(two.back(), '\n');  // the caller adds the newline
  EXPECT_EQ(json::parse(two), json::parse(to_json(r)));
}

TEST(ResultJson, CabinEnvelopeRowListsItsStations) {
  CabinEnvelope e;
  e.spec = ModelSpec::make(ModelKind::full_penetration, 0.0, true);
  e.samples = 7;
  e.rms_quadratic_g2 = {1e-2, 2e-4, 3e-6};
  e.stations = {EnvelopeStation{-10, 0.5, 1.0, 50, -0.4, 2.0, 100, 0.1, false},
                EnvelopeStation{3.25, 0.6, 1.5, 75, -0.3, 2.5, 125, 0.2, true}};
  const json j = json::parse(to_json(e));
  EXPECT_EQ(j["model"], 3);
  EXPECT_TRUE(j["gravity"].get<bool>());
  EXPECT_EQ(j["samples"], 7);
  EXPECT_EQ(j["rms_quadratic_g2"], json({1e-2, 2e-4, 3e-6}));
  ASSERT_EQ(j["stations"].size(), 2u);
  EXPECT_EQ(j["stations"][1]["station_ft"], 3.25);
  EXPECT_EQ(j["stations"][1]["t_min_s"], 2.5);
  EXPECT_TRUE(j["stations"][1]["breakpoint"].get<bool>());
  EXPECT_FALSE(j["stations"][0].contains("max_sample"));  // sample indices stay in C++
}

// The streamed writers must write the text of the document built whole with nlohmann (what the
// CLI wrote before it streamed): each reference below is that document, built here from the
// one-shot results, its keys in nlohmann's sorted order (ordered for batch, as it was built).
std::string collect(const std::function<void(const TextSink&)>& write) {
  std::string text;
  write([&](std::string_view part) { text += part; });
  return text;
}

TEST(ResultJson, StreamedStudyIsTheDocumentBuiltWholeOverSeveralBlocks) {
  WindContext wc;
  wc.duration_s = (2 * 65536 + 4) * 0.02;  // 131077 samples: three blocks of 2^16
  const WindSeries wind = make_wind("sine:3,0.7", wc);
  const std::vector<ModelSpec> specs{ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  const std::vector<double> stations{65.21, 12.5};
  const StudyResult r = run_study(boeing_757_200(), "R191-06", specs, stations, wind);
  json whole;
  whole["aircraft"] = r.point.aircraft_name;
  whole["condition"] = r.point.condition_name;
  whole["dt_s"] = r.dt_s;
  whole["t_s"] = r.t_s;
  whole["wg_ftps"] = r.wg_ftps;
  whole["series"] = json::array();
  for (const StudySeries& s : r.series) {
    whole["series"].push_back({{"model", model_number(s.spec.kind)},
                               {"lag_per_s", s.spec.has_lag() ? json(s.spec.lag_per_s) : json()},
                               {"gravity", s.spec.include_gravity},
                               {"station_ft", s.station_ft},
                               {"station", s.station_name},
                               {"dn_g", s.dn_g}});
  }
  StudyStream stream(boeing_757_200(), "R191-06", specs, stations, wind);
  const std::string text = collect([&](const TextSink& sink) { write_study_json(stream, sink); });
  EXPECT_EQ(text, whole.dump() + "\n");
  EXPECT_EQ(stream.done(), stream.samples());
}

TEST(ResultJson, StreamedWindIsTheDocumentBuiltWhole) {
  WindSeries w;
  w.dt_s = 0.02;
  w.t0_s = 3.5;
  w.description = "file:x.csv";
  for (std::size_t k = 0; k < 65536 + 3; ++k) w.wg_ftps.push_back(std::sin(0.001 * k) / 3);
  w.wg_ftps[70000 - 5000] = std::numeric_limits<double>::quiet_NaN();  // written null both ways
  json whole;
  whole["description"] = w.description;
  whole["dt_s"] = w.dt_s;
  whole["t0_s"] = w.t0_s;
  whole["true_airspeed_ftps"] = 705.26;
  whole["wg_positive"] = "down";
  whole["wg_ftps"] = w.wg_ftps;
  EXPECT_EQ(collect([&](const TextSink& sink) { write_wind_json(w, 705.26, sink); }),
            whole.dump() + "\n");
}

TEST(ResultJson, BatchInPartsIsTheIndentedDocumentBuiltWhole) {
  BatchFilesRequest q;
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  q.synthetic = 70;  // two chunks of max(64, 16 x threads) at one thread
  q.synthetic_wind = WindSpec::parse("ramp:5@0.2..0.9");
  q.duration_s = 1;
  q.threads = 1;
  const BatchFilesResult r = batch_files(boeing_757_200(), q);
  nlohmann::ordered_json whole;
  whole["aircraft"] = r.point.aircraft_name;
  whole["condition"] = r.point.condition_name;
  whole["dt_s"] = r.dt_s;
  for (const ModelSpec& spec : r.models) {
    whole["models"].push_back({{"model", model_number(spec.kind)},
                               {"label", spec.label()},
                               {"lag_per_s", spec.has_lag() ? json(spec.lag_per_s) : json()}});
  }
  for (std::size_t s = 0; s < r.stations_ft.size(); ++s) {
    whole["stations"].push_back({{"name", r.station_names[s]}, {"d_ft", r.stations_ft[s]}});
  }
  whole["records"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.records.size(); ++i) {
    const BatchRecordInfo& rec = r.records[i];
    nlohmann::ordered_json o;
    o["record"] = i + 1;
    o["source"] = rec.source;
    o["seed"] = *rec.seed;
    o["samples"] = rec.samples;
    o["t0_s"] = rec.t0_s;
    o["duration_s"] = static_cast<double>(rec.samples - 1) * r.dt_s;
    o["loads"] = nlohmann::ordered_json::array();
    for (std::size_t m = 0; m < r.models.size(); ++m) {
      for (std::size_t s = 0; s < r.stations_ft.size(); ++s) {
        const LoadStatistics& st = r.at(i, m, s);
        o["loads"].push_back({{"model", model_number(r.models[m].kind)},
                              {"label", r.models[m].label()},
                              {"station", r.station_names[s]},
                              {"d_ft", r.stations_ft[s]},
                              {"max_g", st.max_g},
                              {"t_max_s", r.time_s(i, st.max_sample)},
                              {"min_g", st.min_g},
                              {"t_min_s", r.time_s(i, st.min_sample)},
                              {"peak_abs_g", st.peak_abs_g()},
                              {"rms_g", st.rms_g}});
      }
    }
    whole["records"].push_back(std::move(o));
  }
  BatchFilesStream stream(boeing_757_200(), q);
  std::string text = batch_json_begin(stream.setup());
  BatchChunk chunk;
  std::size_t chunks = 0;
  while (stream.next(chunk)) {
    text += batch_json_records(stream.setup(), chunk);
    ++chunks;
  }
  text += batch_json_end();
  EXPECT_EQ(chunks, 2u);
  EXPECT_EQ(text, whole.dump(2) + "\n");
}

// ---- The writers of the commands that printed their own JSON before (issue 23) ----

// A problem of two channels and two windows on a 4 s wind at h = 0.1 s, built from arrays.
ValidationProblem small_problem() {
  WindSeries wind;
  wind.dt_s = 0.1;
  wind.wg_ftps.assign(41, 1.0);
  wind.description = "array";
  std::vector<std::vector<double>> dn(2, std::vector<double>(41, 0.0));
  FlightRecord flight = flight_record_from_samples({{"fwd", 65.21, "nz_fwd"}, {"cg", 0.0, "nz_cg"}},
                                                   std::move(dn), wind.dt_s);
  return ValidationProblem(resolve(boeing_757_200(), "R240-09"), std::move(wind), std::move(flight),
                           {{0.5, 1.5}, {2.0, 3.5}}, 0.0, false);
}

TEST(ResultJson, FitLagListsTheBestLagItsSearchAndTheCurve) {
  const ValidationProblem p = small_problem();
  LagFitOptions o;
  o.min_lag_per_s = 0.5;
  o.max_lag_per_s = 400;
  LagFitResult r;  // the fields as fit_lag fills them; values chosen here
  r.lag_per_s = 19.75;
  r.metric = Metric::sigma;
  r.value = 0.0125;
  r.at_bound = false;
  r.local_minima_per_s = {19.75, 3.5};
  r.evaluations = 42;
  r.curve = {{{0.5, 0.03}}, {{19.75, 0.0125}}, {{400, std::numeric_limits<double>::quiet_NaN()}}};
  const std::string text = to_json(p, o, r);
  EXPECT_EQ(text.find('\n'), std::string::npos);  // one line by default
  const json j = json::parse(text);
  EXPECT_EQ(j["condition"], "R240-09");
  EXPECT_EQ(j["synthetic_data"], false);
  EXPECT_EQ(j["lag_per_s"], 19.75);
  EXPECT_EQ(j["metric"], "sigma");
  EXPECT_EQ(j["value_g"], 0.0125);  // a metric in g
  EXPECT_FALSE(j.contains("value"));
  EXPECT_EQ(j["at_bound"], false);
  EXPECT_EQ(j["local_minima_per_s"], json({19.75, 3.5}));
  EXPECT_EQ(j["evaluations"], 42);
  EXPECT_EQ(j["lag_range_per_s"], json({0.5, 400.0}));  // of the options
  EXPECT_EQ(j["stations"], json::parse(R"([{"station":"fwd","station_ft":65.21},
                                           {"station":"cg","station_ft":0.0}])"));
  EXPECT_EQ(j["windows_s"], json::parse("[[0.5,1.5],[2.0,3.5]]"));
  ASSERT_EQ(j["curve"].size(), 3u);
  EXPECT_EQ(j["curve"][1], json({19.75, 0.0125}));
  EXPECT_TRUE(j["curve"][2][1].is_null());  // an undefined metric
  r.metric = Metric::corr;                  // a correlation has no unit: "value"
  const json corr = json::parse(to_json(p, o, r));
  EXPECT_EQ(corr["value"], 0.0125);
  EXPECT_FALSE(corr.contains("value_g"));
}

TEST(ResultJson, DerivedWindKeepsItsKeysAndDirectivesInOrder) {
  DerivedWind w;
  w.source = "rec.csv";
  w.t_s = {0.0, 0.04, 0.08};
  w.wg_ftps = {1.5, -0.25, 0.1 + 0.2};
  w.directives = {{"source", "rec.csv"}, {"mean true airspeed", "705.3 ft/s"}};
  w.interpolated = {"tas", "theta"};
  w.mean_airspeed_ftps = 705.26;
  EXPECT_EQ(to_json(w),
            R"({"source":"rec.csv","directives":{"source":"rec.csv","mean true airspeed":)"
            R"("705.3 ft/s"},"interpolated":["tas","theta"],"mean_true_airspeed_ftps":705.26,)"
            R"("wg_positive":"down","t_s":[0.0,0.04,0.08],"wg_ftps":[1.5,-0.25,)"
            R"(0.30000000000000004]})");
  w.directives.clear();  // no directives, no key
  EXPECT_FALSE(json::parse(to_json(w)).contains("directives"));
}

TEST(ResultJson, ModelSummaryHasTheCoefficientsTransferFunctionAndDifferenceEquation) {
  const FlightPoint point = resolve(boeing_757_200(), "R191-06");
  const ModelSummary s = describe_model(point, ModelSpec::make(4, 20.0), 65.21, 0.02);
  const json j = json::parse(to_json(s));
  EXPECT_EQ(j["model"], 4);
  EXPECT_EQ(j["lag_per_s"], 20.0);
  EXPECT_EQ(j["gravity"], false);
  EXPECT_EQ(j["condition"], s.condition);
  EXPECT_EQ(j["station_ft"], 65.21);
  EXPECT_EQ(j["dt_s"], 0.02);
  const json& c = j["continuous"];
  EXPECT_EQ(c["K_g_s_per_ft"], s.coefficients.K_g_s_per_ft);
  EXPECT_EQ(c["eta2_prime"], s.coefficients.eta2_prime(65.21));
  EXPECT_EQ(c["eta_units"], json({s.eta_units[0], s.eta_units[1], s.eta_units[2]}));
  EXPECT_EQ(c["short_period_damping_ratio"], s.short_period.damping_ratio);
  const json& h = j["transfer_function"];
  EXPECT_EQ(h["denominator_ascending"], json(s.transfer_function.denominator().coefficients()));
  ASSERT_EQ(h["poles_per_s"].size(), s.transfer_function.poles.size());
  EXPECT_EQ(h["poles_per_s"][0],
            json({s.transfer_function.poles[0].real(), s.transfer_function.poles[0].imag()}));
  const json& d = j["discrete"];
  EXPECT_EQ(d["gamma"], json(s.gamma));
  EXPECT_EQ(d["beta_g_per_ftps"], json(s.beta_g_per_ftps));
  EXPECT_EQ(d["anticipation_samples"], s.anticipation_samples);
  EXPECT_EQ(d["poles"].size(), s.discrete_poles.size());
  // Several summaries: an array of the same objects.
  const json all = json::parse(to_json(std::vector<ModelSummary>{s, s}));
  ASSERT_TRUE(all.is_array());
  EXPECT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1], j);
  EXPECT_EQ(to_json(s).substr(0, 4), "{\n  ");  // indented by 2 by default
}

TEST(ResultJson, ConditionsListTheAircraftItsStationsAndEveryConditionInDegrees) {
  const Aircraft& a = boeing_757_200();
  const std::vector<ConditionSummary> rows = condition_summary(a);
  const json j = json::parse(to_json(a, rows));
  EXPECT_EQ(j["aircraft"]["name"], a.name);
  EXPECT_EQ(j["aircraft"]["wing_area_ft2"], a.wing_area_ft2);
  ASSERT_TRUE(a.pitch_inertia_slugft2.has_value());
  EXPECT_EQ(j["aircraft"]["pitch_inertia_slugft2"], *a.pitch_inertia_slugft2);
  ASSERT_EQ(j["stations"].size(), a.stations.size());
  EXPECT_EQ(j["stations"][0]["d_ft"], a.stations[0].d_ft);
  ASSERT_EQ(j["conditions"].size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& c = j["conditions"][i];
    const ConditionSummary& r = rows[i];
    EXPECT_EQ(c["name"], r.condition.name);
    EXPECT_EQ(c["weight_lbf"], r.condition.weight_lbf);
    // rad -> deg, the one conversion
    EXPECT_DOUBLE_EQ(c["pitch_angle_deg"].get<double>(),
                     r.condition.pitch_angle_rad / units::kRadiansPerDegree);
    EXPECT_EQ(c["derivatives_per_rad"]["CMq"], r.condition.derivatives.CM_q);
    EXPECT_EQ(c["K_g_s_per_ft"], r.K_g_s_per_ft);
    EXPECT_EQ(c["mu"], r.mu);
    EXPECT_EQ(c["density_slugft3"], r.point.density_slugft3);
    EXPECT_EQ(c["short_period_stable"], r.short_period.stable);
  }
  // An aircraft without the optional values: null, not 0.
  Aircraft bare = a;
  bare.pitch_inertia_slugft2.reset();
  bare.radius_of_gyration_ft = 7.5;  // TOML gives one or the other
  const json b = json::parse(to_json(bare, rows));
  EXPECT_TRUE(b["aircraft"]["pitch_inertia_slugft2"].is_null());
  EXPECT_EQ(b["aircraft"]["radius_of_gyration_ft"], 7.5);
}

TEST(ResultJson, StepStudyRowsAreOnePerModelWithTheLoadsAtEachStation) {
  StudyRequest q;  // Fig. 12's study (step-study): the default wind and h
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20.0)};
  q.stations = {"cg", "fwd"};
  q.duration_s = 1;
  const StudyResult r = run_study(boeing_757_200(), q);
  const StepStudyOutput out{{std::pair{0.23, 0.06}, std::nullopt}, "res/step-study.csv", ""};
  const json j = json::parse(to_json(r, out));
  EXPECT_EQ(j["condition"], "R191-06");
  EXPECT_EQ(j["dt_s"], 0.02);
  EXPECT_EQ(j["K_g_s_per_ft"], r.coefficients.front().K_g_s_per_ft);
  EXPECT_EQ(j["csv"], "res/step-study.csv");
  EXPECT_TRUE(j["report"].is_null());  // none written
  ASSERT_EQ(j["rows"].size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    const json& row = j["rows"][m];
    EXPECT_EQ(row["model"], model_number(q.models[m].kind));
    const std::vector<double>& cg = r.series[m * 2].dn_g;  // spec-major, then station
    EXPECT_EQ(row["dn_at_0_04_s_g"], cg[2]);               // t = k h, h = 0.02 s
    EXPECT_EQ(row["dn_at_0_06_s_g"], cg[3]);
    const LoadStatistics fwd = load_statistics(r.series[m * 2 + 1].dn_g);
    EXPECT_EQ(row["fwd_max_g"], fwd.max_g);
    EXPECT_EQ(row["fwd_min_g"], fwd.min_g);
    EXPECT_TRUE(row.contains("cg_max_g"));
  }
  EXPECT_TRUE(j["rows"][0]["lag_per_s"].is_null());
  EXPECT_EQ(j["rows"][0]["paper_g"], 0.23);
  EXPECT_EQ(j["rows"][0]["paper_t_s"], 0.06);
  EXPECT_EQ(j["rows"][1]["lag_per_s"], 20.0);
  EXPECT_TRUE(j["rows"][1]["paper_g"].is_null());
  const json with_report =
      json::parse(to_json(r, StepStudyOutput{out.paper, out.csv_path, "res/step-study.html"}));
  EXPECT_EQ(with_report["report"], "res/step-study.html");
}

TEST(ResultJson, PlotAndReportNameTheFilesWrittenAndWhatTheyHold) {
  StudyRequest q;
  q.models = {ModelSpec::make(1)};
  q.stations = {"cg", "aft"};
  q.duration_s = 1;
  const ReportStudy rs = compute_report_study(boeing_757_200(), q, std::nullopt, true);
  const std::vector<WrittenFigure> figures{{1, "/tmp/f-aft.svg", "aft", 1},
                                           {0, "/tmp/f-cg.svg", "cg", 1}};
  const json plot = json::parse(to_json(rs, figures));
  ASSERT_EQ(plot["figures"].size(), 2u);
  EXPECT_EQ(plot["figures"][0], json({{"station", "aft"},
                                      {"station_ft", -52.89},
                                      {"out", "/tmp/f-aft.svg"},
                                      {"traces", 1}}));  // the station of WrittenFigure::station
  EXPECT_EQ(plot["figures"][1]["station"], "cg");
  const CabinGrid grid{-52.89, 65.21, 1.0};
  const json cabin = json::parse(to_json(grid, WrittenFigure{0, "/tmp/cabin.svg", "", 2}));
  EXPECT_EQ(cabin, json::parse(R"({"figures":[{"station":"cabin","from_ft":-52.89,)"
                               R"("to_ft":65.21,"out":"/tmp/cabin.svg","traces":2}]})"));
  const json page = json::parse(to_json(rs, std::string("-")));
  EXPECT_EQ(page["out"], "-");
  EXPECT_EQ(page["plots"], report_chart_count(rs));
  EXPECT_EQ(page["series"], 2u);    // one model at two stations
  EXPECT_EQ(page["samples"], 51u);  // 1 s at h = 0.02 s
}

}  // namespace
}  // namespace gustload
