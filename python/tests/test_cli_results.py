"""The typed results' to_dict() is the CLI's JSON (ctest labels python and cli).

tuned_gust, turbulence_loads, cabin_envelope, hazard, edr_from_wind and validate returned the
JSON their command prints, parsed (issue 9); they now return typed results built from the C++
structs (gustload.results), and to_dict() must give that JSON back: the same keys and layout at
every level, every number equal (JSON carries doubles in round-trip form), null where the value
is not defined. The expected side is the command's output, so a key renamed, dropped or added on
either side fails here."""

import math
import os
import unittest

import numpy as np

import gustload
from support import SOURCE_DIR, cli_json, requires_cli

EXAMPLE = os.path.join(SOURCE_DIR, "examples", "synthetic")


def as_json(value):
    """A to_dict() value in JSON's terms: arrays as lists, NaN as None, tuples as lists."""
    if isinstance(value, dict):
        return {k: as_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [as_json(v) for v in value]
    if isinstance(value, np.ndarray):
        return [as_json(v) for v in value.tolist()]
    if isinstance(value, float) and math.isnan(value):
        return None
    return value


@requires_cli
class ToDictIsTheCommandsJson(unittest.TestCase):
    def setUp(self):
        self.aircraft = gustload.boeing_757_200()

    def assert_json(self, printed, result, drop=()):
        self.assertIsInstance(result, gustload.results.Result)
        expected = {k: v for k, v in printed.items() if k not in drop}
        self.assertEqual(as_json(result.to_dict()), expected)
        for key in expected:  # r[key] reads the same dict
            self.assertEqual(as_json(result[key]), expected[key], key)

    def test_tuned_gust(self):
        printed = cli_json("tuned-gust", "--condition", "R191-06", "--model", "1", "--model", "4",
                           "--lag", "20", "--station", "cg", "--station", "fwd", "--fg", "0.5")
        r = gustload.tuned_gust(self.aircraft, condition="R191-06",
                                models=[gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)],
                                stations=["cg", "fwd"], fg=0.5)
        self.assert_json(printed, r)
        self.assertIsInstance(r.rows[0], gustload.TunedGustRow)
        self.assertEqual(r.rows[1].spec, gustload.ModelSpec(1))  # spec-major, then station
        self.assertIsInstance(r.curves[0].h_ft, np.ndarray)

    def test_tuned_gust_of_model_5_names_its_kussner_form_and_dof_as_the_json_does(self):
        printed = cli_json("tuned-gust", "--condition", "R191-06", "--model", "5", "--kussner",
                           "2", "--dof", "plunge", "--station", "cg", "--fg", "0.5")
        spec = gustload.ModelSpec(5, kussner=2, dof="plunge")
        r = gustload.tuned_gust(self.aircraft, condition="R191-06", models=[spec],
                                stations=["cg"], fg=0.5)
        self.assert_json(printed, r)
        self.assertEqual(printed["rows"][0]["kussner_terms"], 2)
        self.assertEqual(printed["rows"][0]["dof"], "plunge")
        self.assertEqual((r.rows[0].kussner_terms, r.rows[0].dof), (2, "plunge"))
        self.assertIsInstance(r.pratt_walker, gustload.PrattWalkerLoad)
        self.assertEqual(r.pratt_walker.dn_g, printed["pratt_walker"]["dn_g"])

    def test_turbulence_loads(self):
        printed = cli_json("turbulence-loads", "--condition", "R191-06", "--model", "1",
                           "--model", "3", "--station", "aft", "--fg", "0.5")
        r = gustload.turbulence_loads(self.aircraft, condition="R191-06",
                                      models=[gustload.ModelSpec(1), gustload.ModelSpec(3)],
                                      stations=["aft"], fg=0.5)
        self.assert_json(printed, r)
        self.assertIsNone(r.rows[0].lag_per_s)  # models 1-3 have no lag: None, not NaN

    def test_cabin_envelope(self):
        printed = cli_json("cabin", "--condition", "R191-06", "--model", "3", "--model", "4",
                           "--lag", "20", "--wind", "vonkarman:6,2500", "--duration", "20",
                           "--from", "-50", "--to", "60", "--step-ft", "10")
        r = gustload.cabin_envelope(self.aircraft, condition="R191-06",
                                    models=[gustload.ModelSpec(3), gustload.ModelSpec(4, 20.0)],
                                    wind="vonkarman:6,2500", duration_s=20.0, from_ft=-50.0,
                                    to_ft=60.0, step_ft=10.0)
        self.assert_json(printed, r)
        envelope = r.rows[0]
        self.assertEqual(envelope.station_ft.dtype, np.float64)
        self.assertEqual(envelope.breakpoint.dtype, np.bool_)
        self.assertEqual(len(envelope.station_ft), len(printed["rows"][0]["stations"]))

    def test_hazard_at_stations_and_along_the_cabin(self):
        args = ["--condition", "R240-09", "--model", "1", "--model", "4", "--lag", "20",
                "--wind", "vonkarman:8,2500", "--duration", "30", "--window-s", "2"]
        specs = [gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)]
        printed = cli_json("hazard", *args, "--station", "cg", "--station", "fwd",
                           "--thresholds", "light=0.05,moderate=0.1")
        r = gustload.hazard(self.aircraft, condition="R240-09", models=specs,
                            stations=["cg", "fwd"], wind="vonkarman:8,2500", duration_s=30.0,
                            window_s=2.0, thresholds="light=0.05,moderate=0.1")
        self.assert_json(printed, r)
        self.assertEqual(r.rolling_rms_g.shape, (4, len(r.t_s)))  # [row, sample]
        self.assertTrue(np.isnan(r.rolling_rms_g[0, 0]))  # NaN until the window is full
        printed = cli_json("hazard", *args, "--cabin", "--from", "-50", "--to", "60",
                           "--step-ft", "10")
        r = gustload.hazard(self.aircraft, condition="R240-09", models=specs,
                            wind="vonkarman:8,2500", duration_s=30.0, window_s=2.0,
                            from_ft=-50.0, to_ft=60.0, step_ft=10.0)
        self.assert_json(printed, r)
        self.assertEqual(len(r.worst), 2)

    def test_edr_from_wind(self):
        printed = cli_json("edr", "--condition", "R191-06", "--wind", "vonkarman:edr=0.3,L=2500",
                           "--duration", "60", "--seed", "3")
        point = gustload.resolve(self.aircraft, "R191-06")
        wind = gustload.make_wind("vonkarman:edr=0.3,L=2500", dt_s=0.02, duration_s=60.0,
                                  true_airspeed_ftps=point.true_airspeed_ftps, seed=3)
        self.assertEqual(wind.sampling, "point")  # the command fits the wind's own sampling
        r = gustload.edr_from_wind(wind.wg_ftps, wind.dt_s, point.true_airspeed_ftps,
                                   t0_s=wind.t0_s, sampling=wind.sampling)
        # The command adds the condition it resolved; the function is given its airspeed.
        self.assert_json(printed, r, drop=("condition", "true_airspeed_ftps"))
        self.assertEqual(len(r.edr_m23_per_s), len(printed["windows"]))

    def test_validation_rows(self):
        wind = os.path.join(EXAMPLE, "wind.csv")
        flight = os.path.join(EXAMPLE, "flight.csv")
        printed = cli_json("validate", "--condition", "R240-09", "--wind", "file:" + wind,
                           "--flight", flight, "--channel", "fwd=nz_fwd", "--channel", "cg=nz_cg",
                           "--window", "20:30", "--model", "1", "--model", "4", "--lag", "20")
        problem = gustload.ValidationStudy(flight_path=flight, wind="file:" + wind,
                                           condition="R240-09",
                                           channels=["fwd=nz_fwd", "cg=nz_cg"],
                                           windows=["20:30"]).build(self.aircraft)
        rows = gustload.validate(problem, [gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)])
        self.assertEqual([as_json(r.to_dict()) for r in rows], printed["rows"])


if __name__ == "__main__":
    unittest.main()
