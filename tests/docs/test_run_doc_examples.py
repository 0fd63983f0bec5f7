"""The documentation-example harness itself: its markers, its output comparison and its quotes
(tests/docs/run_doc_examples.py). The numbers are those of the pages it checks: fit-lag's L on
the synthetic example's README command is 21.39 1/s, where a page once quoted 19.39."""
import os
import tempfile
import textwrap
import unittest

import run_doc_examples as h


def page(text):
    """The blocks and errors of a page holding `text`."""
    folder = tempfile.mkdtemp()
    with open(os.path.join(folder, "p.md"), "w", encoding="utf-8") as f:
        f.write(textwrap.dedent(text))
    return h.parse_page(folder, "p.md")


class Markers(unittest.TestCase):
    def test_a_block_without_a_marker_is_an_error(self):
        _, errors = page("""\
            Text.

            ```sh
            gustload conditions
            ```
            """)
        self.assertEqual(len(errors), 1)
        self.assertIn("p.md:3: a ```sh block without a marker", errors[0])

    def test_shown_needs_a_reason_and_run_known_options(self):
        _, errors = page("""\
            <!-- example: shown -->
            ```python
            pass
            ```
            <!-- example: run, expect: everything -->
            ```sh
            true
            ```
            """)
        self.assertEqual(len(errors), 2)
        self.assertIn("'shown' needs a reason", errors[0])
        self.assertIn("unknown option 'expect: everything'", errors[1])

    def test_output_blocks_and_quotes_attach_to_their_example(self):
        blocks, errors = page("""\
            <!-- example: shown: needs root -->
            ```sh
            scripts/install-deps.sh
            ```
            <!-- example: run, expect: output, timeout: 5 -->
            ```sh
            echo "L = 21.39 1/s"
            ```

            ```
            L = 21.39 1/s
            ```

            which is L = 21.39 1/s.
            <!-- expect: L = 21.39 1/s -->
            """)
        self.assertEqual(errors, [])
        self.assertEqual([b.run for b in blocks], [False, True])
        self.assertEqual(blocks[0].reason, "needs root")
        self.assertEqual(blocks[1].timeout_s, 5)
        self.assertEqual(blocks[1].output, (10, "L = 21.39 1/s\n"))
        self.assertEqual(blocks[1].expects, [(15, "L = 21.39 1/s")])

    def test_an_expect_output_block_must_follow_at_once(self):
        _, errors = page("""\
            <!-- example: run, expect: output -->
            ```sh
            echo 1
            ```

            Prose between.

            ```
            1
            ```
            """)
        self.assertEqual(len(errors), 1)
        self.assertIn("no untagged ``` block follows it", errors[0])

    def test_a_marker_before_another_block_is_an_error(self):
        _, errors = page("""\
            <!-- example: run -->
            ```toml
            units = "si"
            ```
            """)
        self.assertEqual(len(errors), 1)
        self.assertIn("p.md:1: an example marker not followed by", errors[0])


    def test_a_console_block_runs_its_prompt_lines(self):
        blocks, errors = page("""\
            <!-- example: run -->
            ```console
            $ gustload wind step:1@0 \\
                --duration 1
            t [s],wg [ft/s]
            $ echo done
            ```
            """)
        self.assertEqual(errors, [])
        self.assertEqual(h.shell_commands(blocks[0]),
                         "gustload wind step:1@0 \\\n    --duration 1\necho done\n")


class OutputBlocks(unittest.TestCase):
    def test_a_number_is_what_the_printed_one_rounds_to(self):
        self.assertIsNone(h.compare_output("best L = 21.39 1/s\n", "best L = 21.39 1/s\n"))
        self.assertIsNone(h.compare_output("0.23 g\n", "0.2310 g\n"))  # fewer digits: coarser
        self.assertIsNone(h.compare_output("233 kB\n", "233.4 kB\n"))
        self.assertIsNone(h.compare_output("3.6e-9\n", "3.64e-9\n"))
        self.assertIsNotNone(h.compare_output("+0.2310 g\n", "+0.2311 g\n"))
        self.assertIsNotNone(h.compare_output("best L = 19.39 1/s\n", "best L = 21.39 1/s\n"))
        self.assertIsNotNone(h.compare_output("3.6e-9\n", "5.0e-6\n"))
        self.assertIsNotNone(h.compare_output("model 3\n", "model 2\n"))  # integers exactly

    def test_text_must_match_and_spaces_are_free(self):
        self.assertIsNone(h.compare_output("a   b  1.5 g\n", "a b 1.5 g   \n"))
        diff = h.compare_output("wrote report.html\n", "wrote r240.html\n")
        self.assertIn("line 1 of the output block", diff)
        self.assertIsNotNone(h.compare_output("1\n2\n", "1\n2\n3\n"))  # no extra lines

    def test_ellipses_stand_for_text_and_for_lines(self):
        printed = "header\nmodel 1  +0.2310 g  more columns\nmodel 2  +0.2326 g\ntrailer\n"
        self.assertIsNone(h.compare_output("...\nmodel 1 +0.2310 g ...\n...\n", printed))
        self.assertIsNone(h.compare_output('{"out":".../r.html"}\n', '{"out":"/tmp/x/r.html"}\n'))
        self.assertIsNotNone(h.compare_output("...\nmodel 3 ...\n...\n", printed))


class Quotes(unittest.TestCase):
    printed = ('{"evaluations":90,"lag_per_s":21.386123,"curve":[[0.01,0.057118],[1000.0,0.1038]]}'
               "\nbest L = 21.39 1/s, sigma = 0.02052 g\n")

    def test_a_quote_is_found_anywhere_with_its_numbers(self):
        for quote in ('"lag_per_s": 21.39', '"evaluations": 90', "[1000, 0.1038]]",
                      "L = 21.39 1/s", "sigma = 0.0205 g", '"curve": [[0.01, 0.05712]'):
            self.assertTrue(h.find_phrase(quote, self.printed), quote)

    def test_an_ellipsis_skips_to_the_number_that_agrees(self):
        row = "       5       -       fwd   422.75     61.9970    0.71020    0.71020   -0.54076\n"
        self.assertTrue(h.find_phrase("5 - fwd 422.8 ... 0.71020", row))
        self.assertTrue(h.find_phrase("fwd 422.75 ... -0.54076", row))
        self.assertFalse(h.find_phrase("5 - fwd 422.8 ... 0.71030", row))
        self.assertFalse(h.find_phrase("-0.54076 ... 0.71020", row))  # in order

    def test_a_drifted_or_partial_number_is_not_found(self):
        for quote in ('"lag_per_s": 19.39', "L = 19.39 1/s", "sigma = 0.02577 g",
                      '"evaluations": 9', "L = 1.39 1/s"):
            self.assertFalse(h.find_phrase(quote, self.printed), quote)


class Running(unittest.TestCase):
    def test_failures_name_the_page_line_and_stderr(self):
        source = tempfile.mkdtemp()
        os.makedirs(os.path.join(source, "examples"))
        with open(os.path.join(source, "p.md"), "w", encoding="utf-8") as f:
            f.write("<!-- example: run -->\n```sh\necho oops >&2\nfalse\n```\n"
                    "<!-- example: run, timeout: 1 -->\n```sh\nsleep 30 &\nsleep 30\n```\n"
                    "<!-- example: run -->\n```python\nprint(2)\n```\n<!-- expect: 3 -->\n")
        blocks, errors = h.parse_page(source, "p.md")
        self.assertEqual(errors, [])
        failures, timings = h.run_page("p.md", blocks, source, "/bin/true", source)
        self.assertEqual([(b.line, m.split("\n")[0]) for b, m in failures],
                         [(2, "exit status 1"), (7, "did not finish in 1 s"),
                          (12, 'the page quotes "3" (line 15); nothing printed reads so:')])
        self.assertIn("oops", failures[0][1])
        self.assertEqual(len(timings), 3)


if __name__ == "__main__":
    unittest.main()
