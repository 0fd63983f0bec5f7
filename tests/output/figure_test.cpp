// Paper-style figures through the library (figure.hpp): the data gnuplot draws are the study's
// own numbers, the script carries the paper's legends, gnuplot's svg has one trace per model (and
// the flight record), png has the asked size, and write_figures writes all or nothing.
#include "gustload/output/figure.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "gustload/analysis/cabin_envelope.hpp"
#include "gustload/engine/study.hpp"
#include "gustload/model/aircraft.hpp"
#include "gustload/output/report_study.hpp"
#include "output/gnuplot_process.hpp"

namespace {

using gustload::FigureFormat;
using gustload::FigureOptions;
using gustload::ModelSpec;
using gustload::ReportStudy;
using gustload::testing::error_of;
using gustload::testing::read_file;

namespace fs = std::filesystem;

using gustload::testing::temp_path;

// The paper's Fig. 12 study (R191-06, step of +9.84 ft/s at 0.06 s, h = 0.02 s, 5 s) at the given
// stations.
ReportStudy fig12_study(const std::vector<std::string>& stations = {"cg"}) {
  gustload::StudyRequest q;
  q.condition = "R191-06";
  q.models = {ModelSpec::make(1), ModelSpec::make(2), ModelSpec::make(3), ModelSpec::make(4, 200),
              ModelSpec::make(4, 20)};
  q.stations = stations;
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.dt_s = 0.02;
  q.duration_s = 5;
  return gustload::compute_report_study(gustload::boeing_757_200(), q, std::nullopt, true);
}

// The study with a flight record at the cg that covers only 1 <= t <= 3 s (samples outside are
// missing) and a window 1.51:2.49 s.
ReportStudy flight_study() {
  const std::string flight = temp_path("flight.csv");
  {
    std::ofstream f(flight);
    // An increment that averages 1 g (0.5 .. 1.5 g) must say so: read_flight_data refuses an
    // undeclared record reading +-1 g on average as a likely total load factor (issue 25).
    f << "# acceleration: incremental\nt [s],nz_cg [g]\n";
    for (int k = 50; k <= 150; ++k) f << k * 0.02 << "," << 0.01 * k << "\n";
  }
  gustload::StudyRequest q;
  q.condition = "R191-06";
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.duration_s = 5;
  gustload::ValidationStudy v;
  v.flight_path = flight;
  v.channels = {"cg=nz_cg"};
  v.windows = {gustload::parse_window("1.51:2.49")};
  return gustload::compute_report_study(gustload::boeing_757_200(), q, v, false);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Distinct <title>s of the plot groups gnuplot's svg terminal writes (one per trace, repeated in
// the key).
std::set<std::string> svg_trace_titles(const std::string& svg) {
  std::set<std::string> titles;
  const std::regex title("<g id=\"gnuplot_plot_[0-9]+\"[^>]*>\\s*<title>([^<]*)</title>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), title); it != std::sregex_iterator();
       ++it) {
    titles.insert((*it)[1].str());
  }
  return titles;
}

// Sets an environment variable for one scope (each test runs in its own process under ctest).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_, old_->c_str(), 1);
    } else {
      ::unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(Figure, DataAreTheStudysSeriesAndTheKeyThePapers) {
  const ReportStudy rs = fig12_study();
  const gustload::FigureSource fig = gustload::figure_source(rs, 0, FigureFormat::svg, {});
  EXPECT_EQ(fig.traces, 5u);
  EXPECT_EQ(fig.station_label, "cg (d = 0 ft)");
  // Every sample (no time range), the numbers in shortest round-trip form: they read back bit
  // for bit as run_study produced them.
  const auto rows = csv_rows(fig.data_csv);
  ASSERT_EQ(rows.size(), rs.study.t_s.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), 6u);
    EXPECT_EQ(std::stod(rows[k][0]), rs.study.t_s[k]);
    for (std::size_t m = 0; m < 5; ++m)
      EXPECT_EQ(std::stod(rows[k][1 + m]), rs.study.series[m].dn_g[k]);
  }
  // The paper's legends (gnuplot enhanced text), the axes' labels with units.
  const std::string script = fig.script("data.csv", "fig.svg");
  for (const char* legend :
       {"'Model 1'", "'Model 3'", "'Model 4, L = 200 s^{-1}'", "'Model 4, L = 20 s^{-1}'"}) {
    EXPECT_NE(script.find(legend), std::string::npos) << legend;
  }
  EXPECT_NE(script.find("set xlabel 'Time, s'"), std::string::npos);
  EXPECT_NE(script.find("'Normal load at cg (d = 0 ft), g'"), std::string::npos);
  EXPECT_NE(script.find("set terminal svg size 800,500"), std::string::npos);
  EXPECT_EQ(script.find("@DATA@"), std::string::npos);
  EXPECT_EQ(script.find("set xrange"), std::string::npos);  // the whole study
  // A quote in a path is doubled inside gnuplot's single quotes.
  EXPECT_NE(fig.script("it's.csv", "x.svg").find("'it''s.csv'"), std::string::npos);
}

TEST(Figure, TimeRangeKeepsItsRowsAndOneSampleBeyondEachEnd) {
  FigureOptions o;
  o.time_range = gustload::TimeWindow{1.01, 1.99};
  const gustload::FigureSource fig =
      gustload::figure_source(fig12_study(), 0, FigureFormat::png, o);
  const auto rows = csv_rows(fig.data_csv);
  // 1.00 .. 2.00 s at h = 0.02 s (one sample beyond 1.01 .. 1.99 s): 51 rows.
  ASSERT_EQ(rows.size(), 51u);
  EXPECT_NEAR(std::stod(rows.front()[0]), 1.0, 1e-12);
  EXPECT_NEAR(std::stod(rows.back()[0]), 2.0, 1e-12);
  const std::string script = fig.script("d", "o");
  EXPECT_NE(script.find("set xrange [1.01:1.99]"), std::string::npos);
  EXPECT_NE(script.find("set terminal pngcairo size 800,500"), std::string::npos);

  o.time_range = gustload::TimeWindow{10, 20};  // the study lasts 5 s
  const std::string message =
      error_of([&] { gustload::figure_source(fig12_study(), 0, FigureFormat::svg, o); });
  EXPECT_NE(message.find("figure time range 10:20 s lies outside the study (0 .. 5 s)"),
            std::string::npos)
      << message;
}

TEST(Figure, FlightRecordIsOverlaidOnTheWindows) {
  const ReportStudy rs = flight_study();
  FigureOptions o;
  o.span_windows = true;
  const gustload::FigureSource fig = gustload::figure_source(rs, 0, FigureFormat::svg, o);
  EXPECT_EQ(fig.traces, 3u);  // two models and the flight record
  const std::string script = fig.script("d", "o");
  EXPECT_NE(script.find("lc rgb '#000000' title 'Flight data'"), std::string::npos);
  EXPECT_NE(script.find("set xrange [1.51:2.49]"), std::string::npos);
  // Rows 1.50 .. 2.50 s; the flight column is the record (0.01 k g at t = 0.02 k s).
  const auto rows = csv_rows(fig.data_csv);
  ASSERT_EQ(rows.size(), 51u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 4u);
    EXPECT_NEAR(std::stod(row[3]), 0.5 * std::stod(row[0]), 1e-9);
  }
  // Without span_windows the whole study, with '?' where the record has no sample (t < 1 s).
  const auto all = csv_rows(gustload::figure_source(rs, 0, FigureFormat::svg, {}).data_csv);
  ASSERT_EQ(all.size(), rs.study.t_s.size());
  EXPECT_EQ(all.front()[3], "?");
  EXPECT_EQ(all.back()[3], "?");
}

TEST(Figure, BadOptionsSayWhatIsWrong) {
  EXPECT_EQ(gustload::figure_format("a/b.SVG"), FigureFormat::svg);
  EXPECT_EQ(gustload::figure_format("fig.pdf"), FigureFormat::pdf);
  std::string message = error_of([] { gustload::figure_format("fig.jpg"); });
  EXPECT_NE(message.find("'fig.jpg'"), std::string::npos) << message;
  EXPECT_NE(message.find(".svg, .png or .pdf"), std::string::npos) << message;
  FigureOptions o;
  o.width_px = 99;
  message = error_of([&] { gustload::check_figure_options(o); });
  EXPECT_NE(message.find("figure size 99x500 px"), std::string::npos) << message;
  message = error_of([&] { gustload::figure_source(fig12_study(), 1, FigureFormat::svg, {}); });
  EXPECT_NE(message.find("1 station"), std::string::npos) << message;
  // Several stations need {station} in the path.
  message = error_of([] {
    gustload::write_figures(fig12_study({"fwd", "cg"}), temp_path("f.svg"), {});
  });
  EXPECT_NE(message.find("must contain {station}"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(temp_path("f.svg")));
}

TEST(Figure, DrawsFig12AsSvgAndPng) {
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const ReportStudy rs = fig12_study();
  const gustload::Figure svg = gustload::draw_figure(rs, 0, FigureFormat::svg, {});
  ASSERT_GT(svg.image.size(), 1000u);
  EXPECT_NE(svg.image.find("<svg"), std::string::npos);
  EXPECT_NE(svg.image.find("Time, s"), std::string::npos);
  // One trace per model, with the paper's legend (the exponent is enhanced text: "s" + "-1").
  EXPECT_EQ(svg_trace_titles(svg.image),
            (std::set<std::string>{"Model 1", "Model 2", "Model 3", "Model 4, L = 200 s-1",
                                   "Model 4, L = 20 s-1"}));

  FigureOptions o;
  o.width_px = 640;
  o.height_px = 400;
  const std::string png = gustload::draw_figure(rs, 0, FigureFormat::png, o).image;
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width and height, big-endian, at bytes 16-23.
  const auto be32 = [&](std::size_t at) {
    return (unsigned(static_cast<unsigned char>(png[at])) << 24) |
           (unsigned(static_cast<unsigned char>(png[at + 1])) << 16) |
           (unsigned(static_cast<unsigned char>(png[at + 2])) << 8) |
           unsigned(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 640u);
  EXPECT_EQ(be32(20), 400u);
}

TEST(Figure, WriteFiguresWritesOnePerStationWithItsScript) {
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const ReportStudy rs = fig12_study({"fwd", "cg", "12.5"});
  const std::vector<gustload::WrittenFigure> written = gustload::write_figures(
      rs, temp_path("w-{station}.svg"), {}, temp_path("w-{station}-script"));
  ASSERT_EQ(written.size(), 3u);
  EXPECT_EQ(written[0].path, temp_path("w-fwd.svg"));
  EXPECT_EQ(written[2].path, temp_path("w-d+12.5ft.svg"));
  EXPECT_EQ(written[2].station_label, "d = +12.5 ft");
  for (const auto& w : written) {
    EXPECT_EQ(w.traces, 5u);
    EXPECT_EQ(svg_trace_titles(read_file(w.path)).size(), 5u) << w.path;
  }
  // The written script redraws the same figure from the written data: `gnuplot PREFIX.gp`.
  const std::string prefix = temp_path("w-cg-script");
  EXPECT_EQ(read_file(prefix + ".csv"),
            gustload::figure_source(rs, 1, FigureFormat::svg, {}).data_csv);
  const std::string first = read_file(temp_path("w-cg.svg"));
  fs::remove(temp_path("w-cg.svg"));
  ASSERT_EQ(std::system(("gnuplot " + gustload::testing::quoted(prefix + ".gp")).c_str()), 0);
  EXPECT_EQ(read_file(temp_path("w-cg.svg")), first);
}

TEST(Figure, AFailureLeavesNoFileBehind) {
  const ReportStudy rs = fig12_study({"fwd", "cg"});
  const auto none_written = [&](const std::string& tag) {
    for (const char* station : {"fwd", "cg"}) {
      EXPECT_FALSE(fs::exists(temp_path(tag + "-" + station + ".svg"))) << tag << " " << station;
      EXPECT_FALSE(fs::exists(temp_path(tag + "-" + station + ".gp"))) << tag << " " << station;
    }
  };
  {
    // gnuplot fails (here: exits 1 without drawing).
    const ScopedEnv env("GUSTLOAD_GNUPLOT", "/bin/false");
    const std::string message = error_of([&] {
      gustload::write_figures(rs, temp_path("fail-{station}.svg"), {}, temp_path("fail-{station}"));
    });
    EXPECT_NE(message.find("gnuplot failed"), std::string::npos) << message;
    none_written("fail");
  }
  {
    // No gnuplot at all: the message says how to install it.
    const ScopedEnv env("GUSTLOAD_GNUPLOT", nullptr);
    const ScopedEnv path("PATH", "/nonexistent");
    const std::string message =
        error_of([&] { gustload::write_figures(rs, temp_path("none-{station}.svg"), {}); });
    EXPECT_NE(message.find("gnuplot not found"), std::string::npos) << message;
    EXPECT_NE(message.find("gnuplot-nox"), std::string::npos) << message;
    none_written("none");
  }
  {
    // The scripts' folder does not exist: checked before anything is drawn.
    const std::string message = error_of([&] {
      gustload::write_figures(rs, temp_path("dir-{station}.svg"), {},
                              temp_path("missing-{station}/s"));
    });
    EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
    none_written("dir");
  }
}

TEST(Figure, XyChartHasOneDataBlockPerSeriesAndRefusesLogOfZero) {
  gustload::XYChart chart{
      "Gust gradient distance H, ft",
      "Peak |dn| over time, g",
      false,
      false,
      {{"Model 1, cg", {30, 40, 50}, {0.5, 0.6, 0.55}}, {"Model 3, fwd", {30, 50}, {0.9, 0.7}}}};
  const gustload::FigureSource f = gustload::xy_figure_source(chart, FigureFormat::svg, {});
  EXPECT_EQ(f.traces, 2u);
  EXPECT_NE(f.data_csv.find("30,0.5\n40,0.6\n50,0.55\n\n\n# Model 3, fwd\n30,0.9\n50,0.7\n"),
            std::string::npos)
      << f.data_csv;
  EXPECT_NE(f.script_template.find("index 1 using 1:2"), std::string::npos);
  chart.log_y = true;
  chart.series[1].y[1] = 0;
  EXPECT_NE(
      error_of([&] { gustload::xy_figure_source(chart, FigureFormat::svg, {}); }).find("log axis"),
      std::string::npos);
  chart.series[1].y.pop_back();
  EXPECT_NE(error_of([&] {
              gustload::xy_figure_source(chart, FigureFormat::svg, {});
            }).find("2 x and 1 y"),
            std::string::npos);
}

TEST(Figure, DrawsAnXyChartAsSvg) {
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const gustload::XYChart chart{
      "w, rad/s", "|H|^2 Phi", true, true, {{"Model 1, cg", {0.1, 1, 10}, {1e-6, 1e-4, 1e-7}}}};
  const std::string path = temp_path("xy.svg");
  gustload::write_xy_figure(chart, path, {});
  const std::string svg = gustload::testing::read_file(path);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_EQ(svg_trace_titles(svg), (std::set<std::string>{"Model 1, cg"}));
}

// An aircraft whose first station's name holds a newline and a gnuplot command: a TOML file
// cannot say so any more (aircraft_toml refuses it), but an Aircraft built in code can.
gustload::Aircraft aircraft_with_station_named(const std::string& name) {
  gustload::Aircraft a = gustload::boeing_757_200();
  a.stations.at(0).name = name;
  return a;
}

TEST(FigureScripts, NoTextWithAControlCharacterReachesAGnuplotScript) {
  // A newline ends gnuplot's quoted string and the command: what follows ran as a command
  // (`system "touch F"` created F, issue 26). Every text of a script is refused with what it is.
  using gustload::detail::gnuplot_string;
  EXPECT_EQ(gnuplot_string("it's `x` @m; #", "t"), "'it''s `x` @m; #'");
  const std::string attack = "x\nsystem \"touch F\"\n";
  EXPECT_NE(error_of([&] {
              gnuplot_string(attack, "the label");
            }).find("the label contains a control character (0x0a at byte 2)"),
            std::string::npos);
  FigureOptions o;
  o.title = attack;
  EXPECT_NE(error_of([&] { gustload::check_figure_options(o); }).find("the figure title contains"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              gustload::figure_source(fig12_study(), 0, FigureFormat::svg, o);
            }).find("the figure title contains"),
            std::string::npos);
  gustload::XYChart chart{"H, ft", "dn, g", false, false, {{attack, {30, 40}, {0.5, 0.6}}}};
  EXPECT_NE(error_of([&] {
              gustload::xy_figure_source(chart, FigureFormat::svg, {});
            }).find("a series label contains a control character"),
            std::string::npos);
  // A station name, in the load figure's y label and the cabin figure's station marks.
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1)};
  q.stations = {attack};
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.duration_s = 2;
  const gustload::Aircraft aircraft = aircraft_with_station_named(attack);  // rs points to it
  const ReportStudy rs = gustload::compute_report_study(aircraft, q, std::nullopt, true,
                                                        gustload::CabinGrid{-52.89, 65.21, 10});
  EXPECT_NE(error_of([&] {
              gustload::figure_source(rs, 0, FigureFormat::svg, {});
            }).find("a station name contains a control character"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              gustload::cabin_figure_source(rs, FigureFormat::svg, {});
            }).find("a station name contains a control character"),
            std::string::npos);
  // The paths a script names (the data file and the figure, for --script-out).
  const gustload::FigureSource f = gustload::figure_source(fig12_study(), 0, FigureFormat::svg, {});
  EXPECT_NE(error_of([&] {
              (void)f.script("d\nsystem 'x'.csv", "f.svg");
            }).find("the path 'd\\nsystem 'x'.csv' contains a control character"),
            std::string::npos);
  EXPECT_NE(f.script("it's.csv", "f.svg").find("'it''s.csv'"), std::string::npos);
}

TEST(FigureScripts, QuotesBackquotesAndMacrosInATitleAreDrawnAsText) {
  // The rest of gnuplot's syntax has no effect inside a single-quoted string: a title that tries
  // a doubled quote, a backquote (command substitution), a macro and a ';' is drawn as it is.
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const std::string marker = temp_path("title-ran");
  FigureOptions o;
  o.title = "a'; system \"touch " + marker + "\"; b `touch " + marker + "` @c";
  const gustload::Figure svg = gustload::draw_figure(fig12_study(), 0, FigureFormat::svg, o);
  EXPECT_FALSE(fs::exists(marker));
  // gnuplot's svg writes the title's text with ' and " as XML entities or as they are.
  std::string text = svg.image;
  for (const auto& [entity, c] : {std::pair{"&apos;", "'"}, {"&quot;", "\""}, {"&#39;", "'"}}) {
    for (std::size_t at; (at = text.find(entity)) != std::string::npos;)
      text.replace(at, std::string(entity).size(), c);
  }
  EXPECT_NE(text.find(o.title), std::string::npos);
}

TEST(FigureScripts, AStationNameWithASlashCannotNameAFigureFile) {
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1)};
  q.stations = {"../up"};
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.duration_s = 2;
  const gustload::Aircraft aircraft = aircraft_with_station_named("../up");
  const ReportStudy rs = gustload::compute_report_study(aircraft, q, std::nullopt, true);
  const std::string message =
      error_of([&] { gustload::write_figures(rs, temp_path("s-{station}.svg"), {}); });
  EXPECT_NE(message.find("station '../up': a name with '/' cannot stand for {station}"),
            std::string::npos)
      << message;
}

}  // namespace

namespace {

// A von Karman encounter at R240-09 whose envelope has corners inside the cabin.
ReportStudy cabin_study() {
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1), ModelSpec::make(4, 20)};
  q.stations = {"cg"};
  q.wind = gustload::WindSpec::parse("vonkarman:6,2500");
  q.duration_s = 20;
  return gustload::compute_report_study(gustload::boeing_757_200(), q, std::nullopt, true,
                                        gustload::CabinGrid{-52.89, 65.21, 10});
}

}  // namespace

TEST(Figure, CabinFigureDataAreTheEnvelopeAtEveryListedStation) {
  const ReportStudy rs = cabin_study();
  const gustload::FigureSource f = gustload::cabin_figure_source(rs, FigureFormat::svg, {});
  const std::vector<double> d = gustload::merged_stations(rs.cabin);
  // Rows: d, then max, min, rms per model; the envelope's own numbers at every merged station
  // (every grid station and every corner of both models: exact by linearity between them).
  std::istringstream in(f.data_csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("# gustload plot, cabin envelope", 0), 0u) << line;
  std::size_t row = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 7u) << line;
    ASSERT_LT(row, d.size());
    EXPECT_EQ(v[0], d[row]);
    for (std::size_t m = 0; m < 2; ++m) {
      EXPECT_EQ(v[1 + 3 * m], rs.cabin[m].max_at(d[row]));
      EXPECT_EQ(v[2 + 3 * m], rs.cabin[m].min_at(d[row]));
      EXPECT_EQ(v[3 + 3 * m], rs.cabin[m].rms_at(d[row]));
    }
    ++row;
  }
  EXPECT_EQ(row, d.size());
  EXPECT_GT(d.size(), 13u);  // 13 grid stations (-52.89 .. 65.21 every 10 ft) and the corners
  // The named stations of Table 1 are marked, the range is the grid's, two traces per model.
  for (const char* name : {"'fwd'", "'cg'", "'aft'"}) {
    EXPECT_NE(f.script_template.find(std::string("set label ") + name), std::string::npos) << name;
  }
  EXPECT_NE(f.script_template.find("set xrange [-52.89:65.21]"), std::string::npos);
  EXPECT_EQ(f.traces, 4u);
}

TEST(Figure, CabinFigureIsDrawnAndNeedsACabin) {
  gustload::Aircraft only_cg = gustload::boeing_757_200();
  only_cg.stations = {};
  gustload::StudyRequest q;
  q.condition = "R240-09";
  q.models = {ModelSpec::make(1)};
  q.stations = {"cg"};
  q.wind = gustload::WindSpec::parse("step:9.84@0.06");
  q.duration_s = 2;
  const ReportStudy none = gustload::compute_report_study(only_cg, q, std::nullopt, true);
  EXPECT_NE(error_of([&] {
              gustload::cabin_figure_source(none, FigureFormat::svg, {});
            }).find("no cabin envelope"),
            std::string::npos);
  if (!have_gnuplot())
    GTEST_SKIP() << "gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)";
  const std::string path = temp_path("cabin.svg");
  const gustload::WrittenFigure w = gustload::write_cabin_figure(cabin_study(), path, {});
  EXPECT_EQ(w.traces, 4u);
  const std::string svg = read_file(path);
  EXPECT_NE(svg.find("Station d, ft"), std::string::npos);
  // Four traces: each model's max with its legend, its min (dashed) untitled (gnuplot's own id).
  EXPECT_EQ(svg_trace_titles(svg), (std::set<std::string>{"Model 1", "Model 4, L = 20 s-1",
                                                          "gnuplot_plot_2", "gnuplot_plot_4"}));
}
