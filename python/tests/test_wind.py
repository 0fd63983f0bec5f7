"""Winds: spec strings (docs/wind.md), wind CSV files and their errors."""

import math
import re
import unittest
import warnings

import hypothesis.strategies as st
import numpy as np
from hypothesis import assume, given

import gustload
from support import TempDir


def quantity_floats(quantity, **bounds):
    """Finite floats within a quantity's range (quantity.hpp), optionally narrowed."""
    q = gustload.quantity_info(quantity)
    lo, hi = max(q.min, bounds.get("min_value", q.min)), min(q.max, bounds.get("max_value", q.max))
    return st.floats(min_value=lo, max_value=hi, allow_nan=False, allow_infinity=False)


Q = gustload.Quantity
AMPLITUDE = quantity_floats(Q.gust_velocity)
TIME = quantity_floats(Q.time_stamp)


@st.composite
def spec_texts(draw):
    """(positional text, keyword text, kind class, expected fields) of a random valid spec.

    Numbers are written with repr(), the shortest text that reads back as the same double, so
    parsing must return them exactly; keywords are in random case (they are case-insensitive)."""
    def key(name):
        return "".join(c.upper() if draw(st.booleans()) else c.lower() for c in name)

    kind = draw(st.sampled_from(["step", "ramp", "sine", "1-cos", "dryden", "vonkarman"]))
    if kind == "step":
        a, t = draw(AMPLITUDE), draw(TIME)
        return (f"step:{a!r}@{t!r}", f"step:{key('A')}={a!r},{key('T')}={t!r}", gustload.StepGust,
                {"amplitude_ftps": a, "start_s": t})
    if kind == "ramp":
        a, t0, t1 = draw(AMPLITUDE), draw(TIME), draw(TIME)
        assume(t1 > t0)
        return (f"ramp:{a!r}@{t0!r}..{t1!r}",
                f"ramp:{key('T1')}={t1!r},{key('A')}={a!r},{key('T0')}={t0!r}", gustload.RampGust,
                {"amplitude_ftps": a, "start_s": t0, "end_s": t1})
    if kind == "sine":
        a, f, t = draw(AMPLITUDE), draw(quantity_floats(Q.frequency)), draw(TIME)
        return (f"sine:{a!r},{f!r}@{t!r}", f"sine:{key('F')}={f!r},{key('A')}={a!r},{key('T')}={t!r}",
                gustload.SineGust, {"amplitude_ftps": a, "frequency_hz": f, "start_s": t})
    if kind == "1-cos":
        u, h = draw(AMPLITUDE), draw(quantity_floats(Q.gust_gradient))
        # T defaults to 0 in both forms.
        return (f"1-cos:{u!r},{h!r}", f"1-cos:{key('U')}={u!r},{key('H')}={h!r}",
                gustload.OneMinusCosineGust, {"amplitude_ftps": u, "gradient_ft": h, "start_s": 0.0})
    sigma, scale = draw(quantity_floats(Q.turbulence_sigma)), draw(quantity_floats(Q.turbulence_scale))
    return (f"{kind}:{sigma!r},{scale!r}", f"{kind}:{key('sigma')}={sigma!r},{key('L')}={scale!r}",
            gustload.TurbulenceWind, {"sigma_ftps": sigma, "scale_ft": scale,
                                      "form": gustload.TurbulenceForm.dryden if kind == "dryden"
                                      else gustload.TurbulenceForm.von_karman})


def fields(kind, names):
    target = kind.turbulence if isinstance(kind, gustload.TurbulenceWind) else kind
    return {name: getattr(target, name) for name in names}


class WindSpecParsing(unittest.TestCase):
    @given(spec_texts())
    def test_both_forms_parse_to_the_written_numbers_and_round_trip_through_text(self, spec):
        positional, keyword, cls, expected = spec
        for text in (positional, keyword):
            parsed = gustload.WindSpec.parse(text)
            self.assertIsInstance(parsed.kind, cls, text)
            self.assertEqual(fields(parsed.kind, expected), expected, text)
            self.assertEqual(parsed.text, text)
            again = gustload.WindSpec.parse(parsed.text)
            self.assertEqual(fields(again.kind, expected), expected, text)

    @given(st.sampled_from(["step:{}@0", "ramp:{}@0..1", "sine:{},1", "1-cos:{},100"]),
           st.one_of(st.floats(min_value=1000, exclude_min=True, allow_infinity=False),
                     st.floats(max_value=-1000, exclude_max=True, allow_infinity=False)))
    def test_an_amplitude_outside_the_gust_velocity_range_names_the_spec_and_quantity(self, form,
                                                                                       a):
        text = form.format(repr(a))
        with self.assertRaises(gustload.InputError) as e:
            gustload.WindSpec.parse(text)
        message = str(e.exception)
        self.assertIn(f"wind spec '{text}'", message)
        self.assertIn("gust velocity", message)

    def test_a_non_finite_number_names_the_parameter(self):
        for text, named in (("step:inf@0", "amplitude A [ft/s] 'inf'"),
                            ("sine:1,nan", "frequency F [Hz] 'nan'"),
                            ("dryden:sigma=5,L=-inf", "scale L_w [ft] '-inf'")):
            with self.assertRaisesRegex(gustload.InputError, re.escape(named)):
                gustload.WindSpec.parse(text)

    def test_kinds_and_their_properties(self):
        step = gustload.WindSpec.parse("step:9.84@0.06")
        self.assertIsInstance(step.kind, gustload.StepGust)
        self.assertFalse(step.needs_airspeed or step.is_random or step.is_file)
        self.assertAlmostEqual(step.natural_duration_s(771.0), 10.06, delta=1e-12)  # T + 10 s
        turbulence = gustload.WindSpec.parse("vonkarman:sigma=6,L=2500")
        self.assertTrue(turbulence.is_random and turbulence.needs_airspeed)
        self.assertEqual(turbulence.kind.turbulence.label,
                         "von Karman (sigma_w = 6 ft/s, L_w = 2500 ft)")
        file = gustload.WindSpec.parse("file:some/wind.csv")
        self.assertEqual(file.kind.path, "some/wind.csv")
        self.assertIsNone(file.natural_duration_s(771.0))
        with self.assertRaisesRegex(gustload.InputError, "missing parameter T"):
            gustload.WindSpec.parse("step:A=1")
        # Every function that takes a spec takes the parsed one or the text alike.
        np.testing.assert_array_equal(gustload.make_wind(step, dt_s=0.02).wg_ftps,
                                      gustload.make_wind("step:9.84@0.06", dt_s=0.02).wg_ftps)


class SpecStrings(unittest.TestCase):
    def test_step_ramp_and_sine_are_sampled_at_t_k_equal_k_h(self):
        step = gustload.make_wind("step:9.84@0.06", dt_s=0.02, duration_s=5.0)
        self.assertEqual(len(step), 251)  # 0 to 5 s at 0.02 s
        np.testing.assert_array_equal(step.wg_ftps[:4], [0, 0, 0, 9.84])  # the sample at T is A
        np.testing.assert_allclose(step.t_s, np.arange(251) * 0.02, rtol=0, atol=1e-12)
        ramp = gustload.make_wind("ramp:10@1..2", dt_s=0.25, duration_s=3.0).wg_ftps
        np.testing.assert_allclose(ramp, [0, 0, 0, 0, 0, 2.5, 5, 7.5, 10, 10, 10, 10, 10],
                                   rtol=0, atol=1e-12)
        sine = gustload.make_wind("sine:3,0.5", dt_s=0.1, duration_s=4.0).wg_ftps
        t = np.arange(41) * 0.1
        np.testing.assert_allclose(sine, 3 * np.sin(2 * math.pi * 0.5 * t), rtol=0, atol=1e-12)

    def test_one_minus_cosine_peaks_at_u_after_h_over_v(self):
        # CS-25.341(a): U(x) = (U/2)(1 - cos(pi x / H)), x = V t: the peak U at x = H, i.e.
        # t = H / V = 350 / 700 = 0.5 s, zero again at 2H / V = 1 s.
        w = gustload.make_wind("1-cos:30,350", dt_s=0.01, true_airspeed_ftps=700.0)
        self.assertAlmostEqual(w.wg_ftps[50], 30.0, delta=1e-12)
        self.assertAlmostEqual(w.wg_ftps.max(), 30.0, delta=1e-12)
        self.assertAlmostEqual(w.wg_ftps[100], 0.0, delta=1e-12)
        self.assertAlmostEqual(w.wg_ftps[25], 15.0, delta=1e-12)  # x = H/2

    def test_turbulence_is_reproducible_by_seed_with_the_requested_sigma(self):
        # Circulant embedding gives the exact variance sigma^2 in expectation; 200 s of a field
        # with L/V = 2.3 s has ~45 independent stretches: the sample sigma is within 25 %.
        a = gustload.make_wind("dryden:5,1750", dt_s=0.02, duration_s=200.0,
                               true_airspeed_ftps=771.0, seed=3)
        b = gustload.make_wind("dryden:5,1750", dt_s=0.02, duration_s=200.0,
                               true_airspeed_ftps=771.0, seed=3)
        c = gustload.make_wind("dryden:5,1750", dt_s=0.02, duration_s=200.0,
                               true_airspeed_ftps=771.0, seed=4)
        np.testing.assert_array_equal(a.wg_ftps, b.wg_ftps)
        self.assertFalse(np.array_equal(a.wg_ftps, c.wg_ftps))
        self.assertAlmostEqual(np.std(a.wg_ftps), 5.0, delta=1.25)

    def test_bad_specs_are_input_errors_naming_the_spec_or_field(self):
        for spec, named in (("step:abc@1", "step:abc@1"), ("gale:5", "gale"),
                            ("dryden:-1,1750", "sigma_w")):
            with self.assertRaises(gustload.InputError) as e:
                gustload.make_wind(spec, dt_s=0.02, true_airspeed_ftps=771.0)
            self.assertIn(named, str(e.exception), spec)
        with self.assertRaisesRegex(gustload.InputError, r"time step h = 0 s is out of range"):
            gustload.make_wind("step:1@0", dt_s=0.0)


class WindFiles(unittest.TestCase):
    def setUp(self):
        self.tmp = TempDir()

    def tearDown(self):
        self.tmp.cleanup()

    def test_a_file_on_the_grid_passes_through_and_round_trips_through_wind_csv(self):
        path = self.tmp.write("w.csv", "# test wind\nt [s], wg [ft/s]\n0.00, 1.0\n0.02, 2.0\n"
                                       "0.04, -1.5\n0.06, 0.25\n")
        w = gustload.read_wind_file(path, dt_s=0.02)
        np.testing.assert_array_equal(w.wg_ftps, [1.0, 2.0, -1.5, 0.25])
        again = gustload.read_wind_file(self.tmp.write("again.csv", gustload.wind_csv(w)),
                                        dt_s=0.02)
        np.testing.assert_array_equal(again.wg_ftps, w.wg_ftps)
        via_spec = gustload.make_wind("file:" + path, dt_s=0.02)
        np.testing.assert_array_equal(via_spec.wg_ftps, w.wg_ftps)

    def test_resampling_is_linear_and_units_and_sign_directives_are_applied(self):
        # 1 m/s = 1/0.3048 ft/s exactly; "# wg positive: up" flips the sign; x [ft] / V gives t.
        path = self.tmp.write("x.csv", "# wg positive: up\nx [ft], wg [m/s]\n0, 0\n100, 0.3048\n")
        w = gustload.read_wind_file(path, dt_s=0.025, true_airspeed_ftps=1000.0)  # t = 0 .. 0.1 s
        np.testing.assert_allclose(w.wg_ftps, [0, -0.25, -0.5, -0.75, -1.0], rtol=0, atol=1e-12)

    def test_a_bad_cell_names_the_file_line_and_column(self):
        path = self.tmp.write("bad.csv", "t [s], wg [ft/s]\n0.00, 1.0\n0.02, oops\n")
        with self.assertRaises(gustload.InputError) as e:
            gustload.read_wind_file(path, dt_s=0.02)
        message = str(e.exception)
        self.assertIn("bad.csv", message)
        self.assertIn("line 3", message)
        self.assertIn("wg [ft/s]", message)

    def test_a_mistyped_sign_directive_is_an_input_error(self):
        # "# wg positiv: up" would silently lose the sign: an error naming the key meant (issue
        # 25; it was a warning, and the sign stayed down).
        path = self.tmp.write("typo.csv", "# wg positiv: up\nt [s], wg [ft/s]\n0, 1\n0.02, 2\n")
        with self.assertRaisesRegex(gustload.InputError, r"did you mean 'wg positive'\?"):
            gustload.read_wind_file(path, dt_s=0.02)
        self.assertTrue(issubclass(gustload.GustloadWarning, UserWarning))

    def test_another_unknown_directive_is_warned_about_and_listed(self):
        path = self.tmp.write("other.csv", "# recorder: FDR-7\nt [s], wg [ft/s]\n0, 1\n0.02, 2\n")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            w = gustload.read_wind_file(path, dt_s=0.02)
        messages = [str(c.message) for c in caught if issubclass(c.category, gustload.GustloadWarning)]
        self.assertEqual(len(messages), 1, messages)
        self.assertIn("recorder: FDR-7", messages[0])
        self.assertEqual(w.warnings, messages)

    def test_an_array_wind_checks_its_interval(self):
        w = gustload.WindSeries([0.0, 1.0, 2.0], dt_s=0.5, t0_s=10.0)
        np.testing.assert_array_equal(w.t_s, [10.0, 10.5, 11.0])
        # The library's time-step range [1e-05, 10] s (quantity.hpp), as for every other h.
        with self.assertRaisesRegex(gustload.InputError, r"time step h = -1 s is out of range"):
            gustload.WindSeries([0.0, 1.0], dt_s=-1.0)
        with self.assertRaisesRegex(gustload.InputError, r"sample 1: gust velocity = 5000 ft/s"):
            gustload.WindSeries([0.0, 5000.0], dt_s=0.02)


if __name__ == "__main__":
    unittest.main()
