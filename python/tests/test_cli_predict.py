"""gustload.Predictor: the same numbers as `gustload predict --format json` on the same scans
(to_dict() of each Forecast is the command's JSON line, every number equal: JSON carries doubles
in round-trip form), the perfect-radar identity against simulate(), and refused scans."""

import json
import math
import subprocess
import unittest

import numpy as np

import gustload
from support import CLI, TempDir, requires_cli

V_FTPS = 705.26  # R240-09


def scans(n=10, bins=200):
    """A smooth gust field scanned every 0.5 s, bins 15 ft apart, one NaN bin in each scan."""
    out = []
    r = 15.0 * np.arange(bins)
    for k in range(n):
        x = V_FTPS * 0.5 * k + r
        w = 12 * np.sin(x / 300) * np.exp(-((x - 2500) / 1200) ** 2)
        w[7] = np.nan
        out.append((0.5 * k, r, w))
    return out


def as_json(value):
    if isinstance(value, dict):
        return {k: as_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [as_json(v) for v in value]
    if isinstance(value, np.ndarray):
        return [as_json(v) for v in value.tolist()]
    if isinstance(value, float) and math.isnan(value):
        return None
    return value


class PredictorIsTheCommand(unittest.TestCase):
    @requires_cli
    def test_every_forecast_is_the_commands_json_line(self):
        tmp = TempDir()
        lines = []
        for t, r, w in scans():
            lines.append(json.dumps({"t_s": t, "range_ft": r.tolist(),
                                     "wg_ftps": [None if math.isnan(v) else v for v in w]}))
        path = tmp.write("scans.jsonl", "\n".join(lines) + "\n")
        done = subprocess.run(
            [CLI, "--format", "json", "predict", "--scans", path, "--condition", "R240-09",
             "--model", "2", "--model", "4", "--lag", "20", "--model", "5", "--station", "fwd",
             "--station", "aft", "--window-s", "1.5", "--thresholds", "light=0.02,moderate=0.06",
             "--noise-ftps", "0.8"], capture_output=True, text=True, check=True)
        printed = [json.loads(line) for line in done.stdout.splitlines()]
        p = gustload.Predictor(gustload.boeing_757_200(), condition="R240-09",
                               models=[gustload.ModelSpec(2), gustload.ModelSpec(4, 20.0),
                                       gustload.ModelSpec(5)],
                               stations=["fwd", "aft"], window_s=1.5,
                               thresholds="light=0.02,moderate=0.06", noise_ftps=0.8)
        self.assertEqual(len(printed), len(scans()))
        for (t, r, w), line in zip(scans(), printed):
            f = p.update(t, r, w)
            self.assertIsInstance(f, gustload.Forecast)
            self.assertIsInstance(f.rows[0], gustload.ForecastRow)
            self.assertEqual(as_json(f.to_dict()), line)
        self.assertTrue(any(line["alerts"] for line in printed))
        tmp.cleanup()


class PredictorOnItsOwn(unittest.TestCase):
    def test_perfect_radar_equals_simulate(self):
        w = gustload.make_wind("vonkarman:8,2500", dt_s=0.02, duration_s=30,
                               true_airspeed_ftps=V_FTPS, seed=4).wg_ftps
        spec = gustload.ModelSpec(3)
        p = gustload.Predictor(gustload.boeing_757_200(), condition="R240-09", models=[spec],
                               stations=[65.21], keep_series=True)
        model = gustload.discretize(gustload.resolve(gustload.boeing_757_200(), "R240-09"), spec,
                                    0.02)
        for k in range(0, 800, 50):
            bins = 300
            f = p.update(0.02 * k, V_FTPS * 0.02 * np.arange(bins), w[k:k + bins])
            ref = gustload.simulate(model, w[:k + bins], [65.21])[0]
            np.testing.assert_allclose(f.rows[0].dn_g, ref[k:k + bins], rtol=0, atol=1e-9)
        self.assertEqual(p.scans, 16)

    def test_a_late_scan_is_an_input_error_and_changes_nothing(self):
        p = gustload.Predictor(gustload.boeing_757_200(), models=[gustload.ModelSpec(1)])
        p.update(1.0, [0, 100, 200], [1, 2, 3])
        with self.assertRaisesRegex(gustload.InputError, "late"):
            p.update(0.5, [0, 100, 200], [1, 2, 3])
        self.assertEqual(p.scans, 1)

    def test_stations_with_cabin_are_refused_not_ignored(self):
        # As the CLI refuses --station with --cabin; a station list was silently dropped before.
        a = gustload.boeing_757_200()
        with self.assertRaisesRegex(gustload.InputError, "stations and cabin=True"):
            gustload.Predictor(a, models=[gustload.ModelSpec(1)], stations=["fwd"], cabin=True)
        self.assertEqual(gustload.Predictor(a, models=[gustload.ModelSpec(1)]).stations_ft, [0.0])
        cabin = gustload.Predictor(a, models=[gustload.ModelSpec(1)], cabin=True).stations_ft
        self.assertEqual((cabin[0], cabin[-1]), (-52.89, 65.21))  # the aft and fwd stations


if __name__ == "__main__":
    unittest.main()
