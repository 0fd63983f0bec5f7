"""Model specs, Table 2 coefficients, transfer functions, the triangle hold and Eqs. 20-29."""

import unittest

import numpy as np
import scipy.signal

import gustload
from support import H_S, STATIONS_FT, r191


class ModelSpecs(unittest.TestCase):
    def test_the_family_has_models_1_to_4_and_model_4_needs_a_finite_positive_lag(self):
        self.assertEqual(gustload.ModelSpec(1).effective_lag_per_s, 0.0)
        self.assertEqual(gustload.ModelSpec(3).effective_lag_per_s, float("inf"))
        self.assertEqual(gustload.ModelSpec(4, 20.0).label, "model 4 (L = 20 1/s)")
        self.assertEqual(gustload.ModelSpec(4, lag_per_s=20.0), gustload.ModelSpec(4, 20.0))
        with self.assertRaisesRegex(gustload.InputError, "unknown model 5"):
            gustload.ModelSpec(5)
        for bad in (0.0, -1.0, float("inf"), float("nan")):
            with self.assertRaisesRegex(gustload.InputError, "lag L > 0"):
                gustload.ModelSpec(4, bad)


class TransferFunctions(unittest.TestCase):
    def test_model_1_is_the_table_2_closed_form_at_every_station(self):
        # H = K (eta3' s^2 + eta2' s + eta1) / (s^2 + lambda1 s + lambda0), Eqs. 8 and 14-16,
        # evaluated here from the exposed coefficients.
        c = gustload.model_coefficients(r191(), gustload.ModelSpec(1))
        tf = gustload.closed_form_transfer_function(c)
        s = 1j * np.array([0.1, 1.0, 2.0, 10.0, 50.0])
        for d in STATIONS_FT:
            expected = c.K_g_s_per_ft * (c.eta3_prime(d) * s**2 + c.eta2_prime(d) * s + c.eta1) / (
                s**2 + c.lambda1_per_s * s + c.lambda0_per_s2)
            np.testing.assert_allclose(tf(s, d), expected, rtol=1e-12)
            np.testing.assert_allclose(tf.numerator(d), tf.numerator_cg + d * tf.numerator_per_ft,
                                       rtol=1e-15, atol=1e-18)
        np.testing.assert_allclose(tf.denominator, [c.lambda0_per_s2, c.lambda1_per_s, 1.0],
                                   rtol=1e-12)

    def test_the_tool_uses_the_closed_form_without_gravity(self):
        p = r191()
        spec = gustload.ModelSpec(4, 20.0)
        a = gustload.model_transfer_function(p, spec)
        b = gustload.closed_form_transfer_function(gustload.model_coefficients(p, spec))
        s = 1j * np.linspace(0.1, 30, 7)
        np.testing.assert_allclose(a(s, 65.21), b(s, 65.21), rtol=1e-12)


class TriangleHold(unittest.TestCase):
    def test_discrete_models_share_a_and_are_linear_in_the_station(self):
        p = r191()
        for spec in (gustload.ModelSpec(1), gustload.ModelSpec(3), gustload.ModelSpec(4, 20.0)):
            dm = gustload.discretize(p, spec, H_S)
            self.assertEqual(dm.a[0], 1.0)
            self.assertEqual(len(dm.b_cg), len(dm.a) + 1)
            for d in STATIONS_FT:
                f = dm.at(d)
                np.testing.assert_array_equal(f.a, dm.a)
                np.testing.assert_allclose(f.b, dm.b_cg + d * dm.b_per_ft, rtol=1e-14, atol=1e-17)

    def test_only_improper_models_anticipate(self):
        # Fig. 12: model 3 (improper everywhere) anticipates by one sample, models 1 and 4 do not;
        # model 2 is improper off the c.g. only.
        p = r191()
        anticipation = {s.label: gustload.discretize(p, s, H_S).anticipation_samples
                        for s in (gustload.ModelSpec(1), gustload.ModelSpec(3),
                                  gustload.ModelSpec(4, 200.0))}
        self.assertEqual(anticipation, {"model 1": 0, "model 3": 1, "model 4 (L = 200 1/s)": 0})
        m2 = gustload.discretize(p, gustload.ModelSpec(2), H_S)
        self.assertEqual(m2.at(0.0).anticipation_samples, 0)
        self.assertEqual(m2.at(65.21).anticipation_samples, 1)

    def test_proper_models_equal_scipys_first_order_hold(self):
        # Independent: scipy.signal.cont2discrete(method='foh') is the triangle hold of Franklin,
        # Powell & Workman computed from a state-space realisation by a matrix exponential.
        p = r191()
        z = np.exp(1j * np.array([0.01, 0.1, 0.5, 1.0, 2.0, 3.0]))
        for spec in (gustload.ModelSpec(1), gustload.ModelSpec(4, 20.0), gustload.ModelSpec(4, 200.0)):
            tf = gustload.model_transfer_function(p, spec)
            dm = gustload.discretize(tf, spec, H_S)
            for d in STATIONS_FT:
                num, den, _ = scipy.signal.cont2discrete(
                    (tf.numerator(d)[::-1], tf.denominator[::-1]), H_S, method="foh")
                expected = np.polyval(np.ravel(num), z) / np.polyval(den, z)
                np.testing.assert_allclose(dm.at(d)(z), expected, rtol=1e-9,
                                           err_msg=f"{spec.label} at d = {d} ft")

    def test_triangle_hold_of_a_given_h_of_s_matches_discretize(self):
        p = r191()
        spec = gustload.ModelSpec(3)
        tf = gustload.model_transfer_function(p, spec)
        f = gustload.triangle_hold(tf.numerator(65.21), list(tf.poles), H_S)
        g = gustload.discretize(tf, spec, H_S).at(65.21)
        np.testing.assert_allclose(f.b, g.b, rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(f.a, g.a, rtol=1e-12, atol=1e-15)
        with self.assertRaisesRegex(gustload.InputError, "h"):
            gustload.triangle_hold([1.0], [-1.0], 0.0)


class PaperClosedForm(unittest.TestCase):
    def test_eqs_20_to_29_are_the_triangle_hold_of_model_4(self):
        # gamma_{n-i} = -a[i], beta_{n+1-j} = b[j] (n = 3), as tests/triangle_hold_test.cpp checks.
        p = r191()
        for lag in (20.0, 200.0):
            spec = gustload.ModelSpec(4, lag)
            c = gustload.model_coefficients(p, spec)
            dm = gustload.discretize(gustload.closed_form_transfer_function(c), spec, H_S)
            for d in STATIONS_FT:
                pc = gustload.paper_closed_form(c, d, H_S)
                f = dm.at(d)
                np.testing.assert_allclose(pc.gamma[::-1], -f.a[1:], rtol=0, atol=1e-14)
                self.assertEqual(f.b[0], 0.0)
                scale = np.max(np.abs(pc.beta))
                np.testing.assert_allclose(pc.beta[::-1] / scale, f.b[1:] / scale, atol=1e-12)

    def test_other_models_are_an_input_error(self):
        c = gustload.model_coefficients(r191(), gustload.ModelSpec(1))
        with self.assertRaisesRegex(gustload.InputError, "model 4"):
            gustload.paper_closed_form(c, 0.0, H_S)


if __name__ == "__main__":
    unittest.main()
