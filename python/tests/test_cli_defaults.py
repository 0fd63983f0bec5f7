"""The Python keywords' defaults are the library's (issue 23; ctest labels python and cli).

Each binding reads its defaults from the library's request structs (StudyRequest, WindContext,
BatchFilesRequest, ...), as the CLI does; tests/cli/cli_defaults_test.cpp checks that every default
`gustload COMMAND --help` shows is its struct's. Here every keyword default a function's signature
shows (pybind11 writes it in the docstring) is compared with the CLI's for the same option, so a
literal written again in python/src/ that drifts from the library fails; and the study keywords
with StudyRequest()'s fields, for what --help does not show (stations, duration)."""

import ast
import math
import re
import subprocess
import unittest

import gustload
from support import CLI, requires_cli


def _split_top_level(text):
    """The comma-separated parts of an argument list, commas inside brackets or quotes kept."""
    parts, depth, quote, start = [], 0, None, 0
    for i, c in enumerate(text):
        if quote:
            quote = None if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i].strip())
            start = i + 1
    parts.append(text[start:].strip())
    return parts


def signature_defaults(function, name=None):
    """{keyword: default} of each signature of `function` (one per overload) in its docstring."""
    name = name or function.__name__
    found = []
    for line in function.__doc__.splitlines():
        m = re.match(r"^(?:\d+\. )?" + re.escape(name) + r"\((.*)\) -> ", line)
        if not m:
            continue
        defaults = {}
        for part in _split_top_level(m.group(1)):
            if " = " not in part:
                continue
            key, value = part.split(" = ", 1)
            key = key.split(":")[0].strip()
            try:
                defaults[key] = ast.literal_eval(value)
            except (ValueError, SyntaxError):
                defaults[key] = value  # an object's repr: compared as text, if at all
        found.append(defaults)
    if not found:
        raise AssertionError(f"no signature of {name} in its docstring:\n{function.__doc__}")
    return found


def keyword_default(function, keyword, name=None):
    """The default of `keyword` in the signatures of `function` that have it (one value)."""
    values = [d[keyword] for d in signature_defaults(function, name) if keyword in d]
    if not values:
        raise AssertionError(f"{name or function.__name__} has no default for {keyword}")
    for v in values[1:]:
        if v != values[0]:
            raise AssertionError(f"{function.__name__}'s overloads differ on {keyword}: {values}")
    return values[0]


_HELP = {}


def help_default(command, option):
    """The default `gustload COMMAND --help` shows for an option: CLI11 writes it after '=' in the
    option's type ("  --dt FLOAT:time step h in [1e-05, 10] s=0.02"); None when it shows none."""
    if command not in _HELP:
        done = subprocess.run([CLI, command, "--help"], capture_output=True, text=True,
                              check=True)
        _HELP[command] = done.stdout
    text = _HELP[command]
    at = text.find("\n  " + option + " ")
    if at < 0:
        raise AssertionError(f"gustload {command} --help lists no {option}:\n{text}")
    start = at + len(option) + 4
    end = min(i for i in (text.find("  ", start), text.find("\n", start)) if i >= 0)
    kind = text[start:end]
    return kind.split("=", 1)[1] if "=" in kind else None


@requires_cli
class KeywordDefaultsAreTheCliDefaults(unittest.TestCase):
    def expect(self, command, option, functions, keyword):
        """Each function's default for `keyword` is what `gustload COMMAND --help` shows for
        `option`: a number within CLI11's 6 significant digits, else the same text."""
        shown = help_default(command, option)
        self.assertIsNotNone(shown, f"{command} {option} shows no default")
        for function, name in functions:
            value = keyword_default(function, keyword, name)
            where = f"{name or function.__name__}({keyword}=) and {command} {option}={shown}"
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                self.assertEqual(str(value), shown, where)
            else:
                self.assertTrue(math.isclose(value, float(shown), rel_tol=1e-6), where)

    def test_study_keywords_are_simulates_options(self):
        studies = [(gustload.run_study, None), (gustload.cabin_envelope, None),
                   (gustload.hazard, None), (gustload.StudyRequest.__init__, "__init__"),
                   (gustload.StudyStream.__init__, "__init__")]
        self.expect("simulate", "--dt", studies, "dt_s")
        self.expect("simulate", "--wind", studies, "wind")
        self.expect("simulate", "--seed", studies, "seed")
        self.expect("simulate", "--max-gap", studies, "max_gap_s")
        self.expect("model", "--dt", [(gustload.describe_model, None)], "dt_s")

    def test_study_keywords_are_study_requests_fields(self):
        # What --help shows no default for: StudyRequest() is the request of the defaults.
        q = gustload.StudyRequest()
        with_stations = [(gustload.run_study, None), (gustload.hazard, None),
                         (gustload.StudyStream.__init__, "__init__")]
        for function, name in with_stations:
            self.assertEqual(keyword_default(function, "stations", name), q.stations)
        for function, name in with_stations + [(gustload.cabin_envelope, None)]:
            self.assertEqual(keyword_default(function, "duration_s", name), q.duration_s)

    def test_cabin_and_hazard_keywords_are_their_commands_options(self):
        self.expect("cabin", "--step-ft", [(gustload.cabin_envelope, None),
                                           (gustload.hazard, None)], "step_ft")
        self.expect("hazard", "--window-s", [(gustload.hazard, None),
                                             (gustload.StreamingHazard.__init__, "__init__")],
                    "window_s")

    def test_wind_and_edr_keywords_are_their_commands_options(self):
        self.expect("wind", "--dt", [(gustload.make_wind, None), (gustload.read_wind_file, None)],
                    "dt_s")
        self.expect("wind", "--max-gap",
                    [(gustload.make_wind, None), (gustload.read_wind_file, None)], "max_gap_s")
        self.expect("wind", "--seed", [(gustload.make_wind, None)], "seed")
        self.expect("edr", "--window-s", [(gustload.edr_from_wind, None),
                                          (gustload.edr_from_acceleration, None)], "window_s")

    def test_psd_keywords_are_psds_options(self):
        psd = [(gustload.psd, None)]
        self.expect("psd", "--window", psd, "window")
        self.expect("psd", "--overlap", psd, "overlap_percent")
        self.expect("psd", "--detrend", psd, "detrend")
        self.expect("psd", "--frequency-unit", psd, "frequency_unit")

    def test_batch_keywords_are_batchs_options(self):
        batch = [(gustload.batch_files, None)]
        self.expect("batch", "--dt", batch, "dt_s")
        self.expect("batch", "--wind", batch, "synthetic_wind")
        self.expect("batch", "--seed", batch, "seed")
        self.expect("batch", "--max-gap", batch, "max_gap_s")
        self.expect("batch", "--threads", batch + [(gustload.BatchEngine.__init__, "__init__")],
                    "threads")

    def test_validation_keywords_are_validates_and_fit_lags_options(self):
        self.expect("validate", "--max-gap", [(gustload.ValidationStudy.__init__, "__init__")],
                    "max_gap_s")
        self.expect("validate", "--seed", [(gustload.ValidationStudy.__init__, "__init__")],
                    "seed")
        self.expect("fit-lag", "--metric", [(gustload.fit_lag, None),
                                            (gustload.ValidationProblem.objective, "objective")],
                    "metric")
        self.expect("fit-lag", "--lag-min", [(gustload.fit_lag, None)], "min_lag_per_s")
        self.expect("fit-lag", "--lag-max", [(gustload.fit_lag, None)], "max_lag_per_s")
        self.expect("fit-lag", "--points-per-decade", [(gustload.fit_lag, None)],
                    "points_per_decade")
        self.expect("derive-wind", "--vane-offset-ft", [(gustload.derive_wind, None)],
                    "vane_offset_ft")
        self.expect("derive-wind", "--max-gap", [(gustload.derive_wind, None)], "max_gap_s")

    def test_certification_keywords_are_their_commands_options(self):
        self.expect("tuned-gust", "--speed", [(gustload.tuned_gust, None)], "speed")
        self.expect("tuned-gust", "--h-min", [(gustload.tuned_gust, None)], "h_min_ft")
        self.expect("tuned-gust", "--h-max", [(gustload.tuned_gust, None)], "h_max_ft")
        turbulence = [(gustload.turbulence_loads, None)]
        self.expect("turbulence-loads", "--speed", turbulence, "speed")
        self.expect("turbulence-loads", "--scale-ft", turbulence, "scale_ft")
        self.expect("turbulence-loads", "--max-frequency-hz", turbulence, "max_frequency_hz")

    def test_hazard_map_keywords_are_its_options(self):
        hazard_map = [(gustload.hazard_map, None)]
        self.expect("hazard-map", "--scale-ft", hazard_map, "scale_ft")
        self.expect("hazard-map", "--max-frequency-hz", hazard_map, "max_frequency_hz")
        self.expect("hazard-map", "--step-ft", hazard_map, "step_ft")
        self.expect("hazard-map", "--variable", hazard_map, "variable")


if __name__ == "__main__":
    unittest.main()
