"""Validation metrics (Table 4's sigma and the others), validation problems and the lag fit."""

import os
import unittest

import numpy as np

import gustload
from support import H_S, SOURCE_DIR, STATIONS_FT, r191, turbulence


class ErrorMetrics(unittest.TestCase):
    def setUp(self):
        rng = np.random.default_rng(11)
        self.measured = rng.normal(0.0, 0.1, 1000)
        self.predicted = 0.8 * self.measured + rng.normal(0.02, 0.03, 1000)

    def test_metrics_are_the_population_moments_of_the_error(self):
        # docs/validation.md: e = predicted - measured, 1/N moments; computed here by numpy.
        e = self.predicted - self.measured
        m = gustload.error_metrics(self.predicted, self.measured)
        self.assertAlmostEqual(m["rms_g"], np.sqrt(np.mean(e**2)), delta=1e-15)
        self.assertAlmostEqual(m["sigma_g"], np.std(e), delta=1e-15)
        self.assertAlmostEqual(m["peak_g"], np.max(np.abs(e)), delta=0.0)
        self.assertAlmostEqual(m["bias_g"], np.mean(e), delta=1e-15)
        self.assertAlmostEqual(m["corr"], np.corrcoef(self.predicted, self.measured)[0, 1],
                               delta=1e-14)
        self.assertEqual(m["samples"], 1000)
        self.assertAlmostEqual(m["rms_g"]**2, m["sigma_g"]**2 + m["bias_g"]**2, delta=1e-15)
        for name in ("rms", "sigma", "peak", "bias"):
            self.assertEqual(getattr(gustload, name)(self.predicted, self.measured),
                             m[name + "_g"])
        self.assertEqual(gustload.corr(self.predicted, self.measured), m["corr"])

    def test_mean_removal_zeroes_the_bias(self):
        m = gustload.error_metrics(self.predicted, self.measured, remove_mean=True)
        self.assertAlmostEqual(m["bias_g"], 0.0, delta=1e-16)
        self.assertAlmostEqual(m["rms_g"], m["sigma_g"], delta=1e-15)
        e = self.predicted - self.measured
        self.assertAlmostEqual(m["sigma_g"], np.std(e), delta=1e-15)

    def test_bad_arrays_are_input_errors_naming_the_argument(self):
        with self.assertRaisesRegex(gustload.InputError, "predicted_g has 3 samples but measured_g "
                                                         "has 2"):
            gustload.rms([1.0, 2.0, 3.0], [1.0, 2.0])
        with self.assertRaisesRegex(gustload.InputError, r"measured_g\[1\] is not finite"):
            gustload.sigma([1.0, 2.0], [1.0, np.nan])
        with self.assertRaisesRegex(gustload.InputError, "empty"):
            gustload.peak([], [])


class LagFit(unittest.TestCase):
    def test_fit_lag_recovers_the_lag_of_noise_free_model_4_data(self):
        # "Measured" loads made by model 4 with L = 20 1/s itself: the fit must return L = 20 1/s
        # (log tolerance 1e-4 of the golden-section search) with sigma ~ 0.
        point = r191()
        wind = gustload.WindSeries(turbulence(1500), dt_s=H_S)
        truth = gustload.discretize(point, gustload.ModelSpec(4, 20.0), H_S)
        measured = gustload.simulate(truth, wind, STATIONS_FT)
        flight = gustload.FlightRecord.from_arrays(measured, STATIONS_FT, dt_s=H_S,
                                                   names=["cg", "fwd", "aft"])
        problem = gustload.ValidationProblem(point, wind, flight, windows=[(5.0, 25.0)])
        fit = gustload.fit_lag(problem)
        self.assertEqual(fit.metric, "sigma")
        self.assertAlmostEqual(fit.lag_per_s, 20.0, delta=20.0 * 1e-3)
        self.assertLess(fit.value, 1e-6)
        self.assertFalse(fit.at_bound)
        self.assertEqual(fit.curve.shape[1], 2)
        self.assertTrue(np.all(np.diff(fit.curve[:, 0]) > 0))  # sorted by L
        rows = problem.evaluate(gustload.ModelSpec(4, 20.0))
        self.assertEqual([r["station"] for r in rows], ["cg", "fwd", "aft"])
        self.assertLess(max(r["sigma_g"] for r in rows), 1e-12)
        np.testing.assert_allclose(problem.model_loads(gustload.ModelSpec(4, 20.0)),
                                   measured[:, :problem.model_loads(gustload.ModelSpec(1)).shape[1]],
                                   rtol=0, atol=1e-12)

    def test_the_synthetic_example_files_give_l_near_20(self):
        # examples/synthetic/README.md: fit-lag on the two windows returns L = 19.4 1/s, within
        # 10 % of the true 20 1/s (tests/validation_test.cpp checks the same in C++).
        example = os.path.join(SOURCE_DIR, "examples", "synthetic")
        point = gustload.resolve(gustload.boeing_757_200(), "R240-09")
        wind = gustload.read_wind_file(os.path.join(example, "wind.csv"), dt_s=H_S,
                                       true_airspeed_ftps=point.true_airspeed_ftps)
        channels = [gustload.FlightChannel(name, d, "nz_" + name)
                    for name, d in (("fwd", 65.21), ("cg", 0.0), ("aft", -52.89))]
        flight = gustload.read_flight_data(os.path.join(example, "flight.csv"), channels,
                                           dt_s=wind.dt_s, origin_s=wind.t0_s)
        self.assertTrue(flight.total and flight.positive_up)
        problem = gustload.ValidationProblem(point, wind, flight, windows=[(20, 30), (40, 50)])
        fit = gustload.fit_lag(problem)
        self.assertAlmostEqual(fit.lag_per_s, 20.0, delta=2.0)
        specs = [gustload.ModelSpec(1), gustload.ModelSpec(3), gustload.ModelSpec(4, 20.0)]
        rows = gustload.validate(problem, specs)
        self.assertEqual(len(rows), 3 * 3 * 2)  # specs x channels x windows
        best = [r["sigma_g"] for r in rows[12:]]
        for other in (rows[:6], rows[6:12]):
            for b, r in zip(best, other):
                self.assertLess(b, r["sigma_g"])

    def test_windows_outside_the_data_are_input_errors(self):
        point = r191()
        wind = gustload.WindSeries(turbulence(200), dt_s=H_S)
        flight = gustload.FlightRecord.from_arrays(np.zeros((1, 200)), [0.0], dt_s=H_S)
        with self.assertRaisesRegex(gustload.InputError, "window 50:60 s is outside the wind"):
            gustload.ValidationProblem(point, wind, flight, windows=[(50.0, 60.0)])
        with self.assertRaisesRegex(gustload.InputError, "stations_ft has 2 stations but dn_g has 1"):
            gustload.FlightRecord.from_arrays(np.zeros((1, 200)), [0.0, 1.0], dt_s=H_S)
        problem = gustload.ValidationProblem(point, wind, flight)
        with self.assertRaisesRegex(gustload.InputError, "metric"):
            gustload.fit_lag(problem, metric="mae")


if __name__ == "__main__":
    unittest.main()
