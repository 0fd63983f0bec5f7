"""cabin_envelope, hazard, StreamingHazard and EDR from Python, against independent NumPy
computations (brute-force extremes, direct window sums) and a known-EDR wind."""

import math
import unittest

import numpy as np

import gustload

B757 = gustload.boeing_757_200()
ENCOUNTER = dict(condition="R240-09", wind="vonkarman:edr=0.3,L=2500", duration_s=60.0, seed=4)


def column(envelope, key):
    """One column of an envelope's stations (the rows of `gustload cabin --format json`)."""
    return np.array([s[key] for s in envelope["stations"]])


class CabinEnvelope(unittest.TestCase):
    def test_envelope_is_the_brute_force_extreme_between_listed_stations(self):
        models = [gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0)]
        result = gustload.cabin_envelope(B757, models=models, from_ft=-60.0, to_ft=70.0,
                                         step_ft=10.0, **ENCOUNTER)
        envelopes = result["rows"]
        self.assertEqual(len(envelopes), 2)
        self.assertEqual([(e["model"], e["lag_per_s"]) for e in envelopes], [(1, None), (4, 20.0)])
        # Independent: the loads at many stations from run_study, their max and min over time.
        d = np.linspace(-60.0, 70.0, 261)
        study = gustload.run_study(B757, models=models, stations=[float(x) for x in d],
                                   **ENCOUNTER)
        for m, e in enumerate(envelopes):
            loads = study["loads_g"][m]
            np.testing.assert_allclose(np.interp(d, column(e, "station_ft"), column(e, "dn_max_g")),
                                       loads.max(axis=1), rtol=0, atol=1e-13)
            np.testing.assert_allclose(np.interp(d, column(e, "station_ft"), column(e, "dn_min_g")),
                                       loads.min(axis=1), rtol=0, atol=1e-13)
            c0, c1, c2 = e["rms_quadratic_g2"]
            np.testing.assert_allclose(np.sqrt(c0 + c1 * d + c2 * d * d),
                                       np.sqrt((loads ** 2).mean(axis=1)), rtol=1e-12)

    def test_the_default_cabin_is_the_aircrafts_named_span(self):
        # Table 1: the aft and forward accelerometers at -52.89 and +65.21 ft.
        e = gustload.cabin_envelope(B757, models=[gustload.ModelSpec(1)], step_ft=20.0,
                                    **ENCOUNTER)["rows"][0]
        self.assertEqual(e["stations"][0]["station_ft"], -52.89)
        self.assertEqual(e["stations"][-1]["station_ft"], 65.21)

    def test_bad_grid_is_an_input_error(self):
        with self.assertRaises(gustload.InputError):
            gustload.cabin_envelope(B757, models=[gustload.ModelSpec(1)], from_ft=10.0,
                                    to_ft=-10.0, **ENCOUNTER)


class Hazard(unittest.TestCase):
    def test_rolling_rms_is_the_direct_window_rms(self):
        r = gustload.hazard(B757, models=[gustload.ModelSpec(4, 20.0)], stations=["aft"],
                            window_s=5.0, thresholds="light=0.05,moderate=0.1", **ENCOUNTER)
        study = gustload.run_study(B757, models=[gustload.ModelSpec(4, 20.0)], stations=["aft"],
                                   **ENCOUNTER)
        x = study["loads_g"][0, 0]
        n = r["window_samples"]
        self.assertEqual(n, 250)
        direct = np.sqrt(np.convolve(x * x, np.ones(n), "valid") / n)
        row, rolling = r["rows"][0], r["rolling_rms_g"][0]
        self.assertEqual((row["model"], row["lag_per_s"], row["station"]), (4, 20.0, "aft"))
        np.testing.assert_allclose(rolling[n - 1:], direct, rtol=1e-10)
        self.assertTrue(np.all(np.isnan(rolling[:n - 1])))
        # The one-series form gives the same row, with its rolling rms.
        one = gustload.hazard(r["t_s"], x, window_s=5.0, thresholds="light=0.05,moderate=0.1")
        np.testing.assert_array_equal(one["rolling_rms_g"], rolling)
        self.assertEqual(one["rms_max_g"], row["rms_max_g"])
        # A window longer than the record: nothing defined but the peak (None, not 0 or NaN).
        short = gustload.hazard(r["t_s"][:100], x[:100], window_s=5.0)
        self.assertEqual([short[k] for k in ("rms_max_g", "t_rms_max_s", "window_max_g")],
                         [None, None, None])
        self.assertEqual(short["peak_abs_g"], np.abs(x[:100]).max())
        self.assertAlmostEqual(row["rms_max_g"], direct.max(), delta=1e-12)
        self.assertEqual(row["peak_abs_g"], np.abs(x).max())
        self.assertIn(row["severity"], ("none", "light", "moderate"))

    def test_cabin_mode_worst_zone_is_an_end(self):
        r = gustload.hazard(B757, models=[gustload.ModelSpec(1)], from_ft=-52.89, to_ft=65.21,
                            step_ft=5.0, **ENCOUNTER)
        self.assertIn(r["worst"][0]["station_ft"], (-52.89, 65.21))

    def test_cabin_grid_holds_the_cg_and_every_named_station_with_its_name(self):
        # Issue 25: steps counted from the c.g. (-40, -20, 0, ...), the named stations merged in;
        # before, -52.89, -32.89, ..., 47.11, 65.21 with no row at the c.g. and no names.
        r = gustload.hazard(B757, models=[gustload.ModelSpec(1)], from_ft=-52.89, to_ft=65.21,
                            step_ft=20.0, **ENCOUNTER)
        rows = [(row["station_ft"], row["station"]) for row in r["rows"]]
        self.assertEqual(rows, [(-52.89, "aft"), (-40.0, ""), (-20.0, ""), (0.0, "cg"),
                                (20.0, ""), (40.0, ""), (60.0, ""), (65.21, "fwd")])

    def test_streaming_look_ahead_predicts_the_next_window(self):
        point = gustload.resolve(B757, "R240-09")
        engine = gustload.StreamingEngine.for_condition(point, [gustload.ModelSpec(4, 20.0)],
                                                        [-52.89], 0.02)
        hz = gustload.StreamingHazard(engine, 2.0)
        n = hz.window_samples
        study = gustload.run_study(B757, models=[gustload.ModelSpec(4, 20.0)],
                                   stations=["aft"], **ENCOUNTER)
        wind, x = study["wg_ftps"], study["loads_g"][0, 0]
        for u in wind[:n]:           # the radar's first look: n samples ahead
            engine.push(float(u))
            hz.update(engine)
        for j in range(0, 500):      # the aircraft at sample j: window j+1 .. j+n predicted
            engine.push(float(wind[j + n]))
            hz.update(engine)
            if j % 97 == 0:
                expect = math.sqrt(np.mean(x[j + 1:j + n + 1] ** 2))
                self.assertAlmostEqual(hz.rms_g(0, 0), expect, delta=1e-12)


class Edr(unittest.TestCase):
    def test_constant_and_inverse(self):
        self.assertAlmostEqual(gustload.von_karman_edr_constant(), 1.254336, delta=1e-6)
        s = gustload.sigma_from_edr_ftps(0.3, 2500.0)
        self.assertAlmostEqual(gustload.edr_from_sigma(s, 2500.0), 0.3, delta=1e-14)
        self.assertEqual(gustload.icao_category(0.45), "severe")

    def test_known_edr_from_wind_and_acceleration(self):
        # 600 s, 60 windows of 10 s, one window's scatter ~7 %: the mean within ~1 %; 5 % here.
        point = gustload.resolve(B757, "R240-09")
        spec = gustload.ModelSpec(4, 20.0)
        study = gustload.run_study(B757, condition="R240-09", models=[spec], stations=["cg"],
                                   wind="vonkarman:edr=0.3,L=2500", duration_s=600.0, seed=8)
        V = point.true_airspeed_ftps
        # The generator's records are point samples: fitted with the point model (the default,
        # anti-aliased, is what recorders deliver; test_sampling_models_reach_the_estimator).
        w = gustload.edr_from_wind(study["wg_ftps"], 0.02, V, sampling="point")
        self.assertEqual(w["method"], "wind")
        self.assertEqual(len(w["windows"]), 60)
        # Consecutive windows of 500 samples (10 s at 0.02 s): first and last sample times.
        self.assertAlmostEqual(w["windows"][1]["t_start_s"], w["windows"][0]["t_end_s"] + 0.02,
                               delta=1e-9)
        self.assertAlmostEqual(w["mean_edr_m23_per_s"], 0.3, delta=0.015)
        a = gustload.edr_from_acceleration(study["loads_g"][0, 0], 0.02, V,
                                           study["discrete"][0], 0.0, sampling="point")
        self.assertEqual(a["method"], "acceleration")
        self.assertAlmostEqual(a["mean_edr_m23_per_s"], 0.3, delta=0.015)
        with self.assertRaises(gustload.InputError):
            gustload.edr_from_wind(np.zeros(10), 0.02, V)

    def test_sampling_models_reach_the_estimator(self):
        # A band-limited record says so (WindSeries.sampling) and is read right with its own
        # model; the point model reads it ~6 % low (docs/turbulence.md): below 0.97 of the other.
        V = gustload.resolve(B757, "R240-09").true_airspeed_ftps
        wind = gustload.make_wind("vonkarman:edr=0.3,L=2500,sampling=anti-aliased", dt_s=0.02,
                                  duration_s=600.0, true_airspeed_ftps=V, seed=8)
        self.assertEqual(wind.sampling, "anti-aliased")
        own = gustload.edr_from_wind(wind.wg_ftps, 0.02, V, sampling=wind.sampling)
        self.assertEqual(own.sampling, "anti-aliased")
        self.assertAlmostEqual(own.mean_edr_m23_per_s, 0.3, delta=0.015)
        self.assertEqual(gustload.edr_from_wind(wind.wg_ftps, 0.02, V).sampling, "anti-aliased")
        point = gustload.edr_from_wind(wind.wg_ftps, 0.02, V, sampling="point")
        self.assertLess(point.mean_edr_m23_per_s, 0.97 * own.mean_edr_m23_per_s)
        filtered = gustload.edr_from_wind(wind.wg_ftps, 0.02, V, sampling="point",
                                          filter="butterworth:4,20")
        self.assertEqual(filtered.sampling, "point, butterworth:4,20")
        with self.assertRaises(gustload.InputError):  # its corner is not below 25 Hz
            gustload.edr_from_wind(wind.wg_ftps, 0.02, V, filter="butterworth:4,30")
        with self.assertRaises(gustload.InputError):
            gustload.edr_from_wind(wind.wg_ftps, 0.02, V, sampling="pointy")


if __name__ == "__main__":
    unittest.main()
