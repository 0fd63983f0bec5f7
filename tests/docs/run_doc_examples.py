#!/usr/bin/env python3
"""Runs every shell and Python example of README.md and docs/*.md and checks what they print.

The convention (docs/architecture.md, "Documentation examples"): the line right before every
fenced ```sh, ```bash, ```console or ```python block is one marker,

    <!-- example: run -->                  run it; it must exit 0
    <!-- example: run, expect: output -->  ... and print what the untagged ``` block after it shows
    <!-- example: shown: <reason> -->      not run, for the reason given

A block without a marker fails, so every new example has to choose. A ```console block runs its
`$ ` lines. Further options of `run`, comma-separated: `timeout: S` (seconds, default 60),
`continues` (a Python block run as one script after the page's Python block before it, and what
that one continued: for examples that build on the previous one). Numbers a page quotes in its
prose are tied to the example above them by a line

    <!-- expect: L = 21.39 1/s -->

anywhere after the example (and before the next runnable one): a line of the example's output
must hold a stretch that reads like the text (spaces optional, so `"evaluations": 90` matches
compact JSON; `...` any text), each number in it what the printed one rounds to at the digits
quoted (half a unit in the last digit; an integer exactly), whatever the digits printed.

An output block is compared with what the example printed (stdout, then stderr) line by line:
whitespace runs equal, numbers as for quotes (0.23 matches 0.2310; 0.2310 does not match 0.2311,
nor 19.39 21.39), other text exact; `...` matches any text within a line, and a line holding only
`...` any number of lines.

Each page runs in its own scratch folder that looks like the repository root: a copy of examples/
(so examples can write there without touching the source tree), build/bin and build/python linked
to the build, and `gustload` and `python3` on PATH (the built CLI, the interpreter the module was
built for, with the module importable). Shell blocks run under bash -euo pipefail. Pages run in
parallel, the blocks of a page in order (a block may use the files an earlier one wrote).
"""
import argparse
import concurrent.futures
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

EXAMPLE_LANGUAGES = {"sh", "bash", "console", "python"}
MARKER = re.compile(r"^<!--\s*example:\s*(.*?)\s*-->\s*$")
EXPECT = re.compile(r"^<!--\s*expect:\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^\s*```\s*([A-Za-z0-9_+-]*)\s*$")
UNSIGNED = r"(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?"
NUMBER = r"[-+]?" + UNSIGNED
DEFAULT_TIMEOUT_S = 60


class Block:
    def __init__(self, page, line, language, code, marker):
        self.page, self.line, self.language, self.code = page, line, language, code
        self.run = False
        self.reason = None
        self.timeout_s = DEFAULT_TIMEOUT_S
        self.continues = False
        self.expect_output = False
        self.output = None  # the untagged block after it, with its line number
        self.expects = []   # (line, text) of <!-- expect: --> lines tied to it
        self.errors = []
        self._parse_marker(marker)

    def where(self):
        return f"{self.page}:{self.line}"

    def _parse_marker(self, marker):
        if marker is None:
            self.errors.append(f"{self.where()}: a ```{self.language} block without a marker line "
                               "before it (<!-- example: run --> or <!-- example: shown: why -->)")
            return
        if marker.startswith("shown"):
            reason = marker[len("shown"):].lstrip(" :")
            if not reason:
                self.errors.append(f"{self.where()}: 'shown' needs a reason")
            self.reason = reason
            return
        options = [o.strip() for o in marker.split(",")]
        if options[0] != "run":
            self.errors.append(f"{self.where()}: unknown marker '{marker}'")
            return
        self.run = True
        for option in options[1:]:
            key, _, value = (s.strip() for s in option.partition(":"))
            if key == "timeout" and value.replace(".", "", 1).isdigit():
                self.timeout_s = float(value)
            elif key == "expect" and value == "output":
                self.expect_output = True
            elif key == "continues" and not value:
                self.continues = True
            else:
                self.errors.append(f"{self.where()}: unknown option '{option}'")
        if self.continues and self.language != "python":
            self.errors.append(f"{self.where()}: 'continues' is for Python blocks")


def parse_page(root, page):
    """The example blocks of one page, with their markers, output blocks and prose expectations."""
    lines = open(os.path.join(root, page), encoding="utf-8").read().split("\n")
    blocks, errors = [], []
    last_run = None
    i = 0
    def opens_example(k):
        fence = FENCE.match(lines[k]) if k < len(lines) else None
        return fence is not None and fence.group(1) in EXAMPLE_LANGUAGES

    while i < len(lines):
        fence = FENCE.match(lines[i])
        expect = EXPECT.match(lines[i])
        if expect:
            if last_run is None:
                errors.append(f"{page}:{i + 1}: <!-- expect: --> with no runnable example above it")
            else:
                last_run.expects.append((i + 1, expect.group(1)))
        elif MARKER.match(lines[i]) and not opens_example(i + 1):
            errors.append(f"{page}:{i + 1}: an example marker not followed by a "
                          "```sh/```bash/```console/```python block")
        if not fence:
            i += 1
            continue
        language = fence.group(1)
        end = i + 1
        while end < len(lines) and not re.match(r"^\s*```\s*$", lines[end]):
            end += 1
        body = "\n".join(lines[i + 1:end]) + "\n"
        if language in EXAMPLE_LANGUAGES:
            marker = MARKER.match(lines[i - 1]) if i > 0 else None
            block = Block(page, i + 1, language, body, marker.group(1) if marker else None)
            blocks.append(block)
            if block.run:
                last_run = block
        elif language == "" and blocks and blocks[-1].expect_output and blocks[-1].output is None:
            between = lines[blocks[-1].line + blocks[-1].code.count("\n") + 1:i]
            if all(not s.strip() for s in between):
                blocks[-1].output = (i + 1, body)
        i = end + 1
    for block in blocks:
        errors.extend(block.errors)
        if block.expect_output and block.output is None:
            errors.append(f"{block.where()}: 'expect: output' but no untagged ``` block follows it")
    return blocks, errors


def _pattern(text, spaces):
    """A regex for a stretch of expected text without `...`, and the numbers in it (value, unit of
    the last digit). Whitespace runs match `spaces`; a number is matched whole (not inside a
    longer one), whatever its digits."""
    parts, numbers, pos = [], [], 0
    for m in re.finditer(NUMBER + r"|\s+", text):
        parts.append(re.escape(text[pos:m.start()]))
        token = m.group(0)
        if token.isspace():
            parts.append(spaces)
        else:
            mantissa, _, exponent = token.lower().partition("e")
            decimals = len(mantissa.partition(".")[2])
            numbers.append((float(token), 10.0 ** (int(exponent or 0) - decimals)))
            # A signed number may follow a digit (R191-06); an unsigned one may not.
            before = "" if token[0] in "+-" else r"(?<![\d.])"
            parts.append(before + "(" + (r"[-+]" + UNSIGNED if before == "" else NUMBER)
                         + r")(?![\d])")
        pos = m.end()
    parts.append(re.escape(text[pos:]))
    return "".join(parts), numbers


def _numbers_agree(match, numbers):
    return all(abs(float(match.group(k + 1)) - value) <= 0.5 * unit * (1 + 1e-9)
               for k, (value, unit) in enumerate(numbers))


def _reads_as(text, line, whole_line, spaces):
    """True when `line` reads as `text` (numbers rounding to the ones shown), `...` being any
    text: its pieces are found in order, each at the first place where its numbers agree."""
    pieces = [p.strip() if whole_line else p for p in text.split("...")]
    pos = 0
    for k, piece in enumerate(pieces):
        regex, numbers = _pattern(piece.strip(), spaces)
        if whole_line and k == 0:
            regex = r"\A" + regex
        if whole_line and k == len(pieces) - 1:
            regex += r"\Z"
        compiled = re.compile(regex)
        m = compiled.search(line, pos)
        while m and not _numbers_agree(m, numbers):
            m = compiled.search(line, m.start() + 1)
        if not m:
            return False
        pos = m.end()
    return True


def find_phrase(text, output):
    """True when a line of `output` holds a stretch that reads as `text` (spaces optional)."""
    return any(_reads_as(text.strip(), line, False, r"\s*") for line in output.split("\n"))


def compare_output(expected, actual):
    """None when `actual` prints as the output block `expected` shows, else what differs."""
    want = [line.rstrip() for line in expected.rstrip("\n").split("\n")]
    have = [line.rstrip() for line in actual.rstrip("\n").split("\n")]

    def line_matches(w, h):
        return _reads_as(w.strip(), h.strip(), True, r"\s+")

    def match(i, j):
        if i == len(want):
            return j == len(have)
        if want[i].strip() == "...":
            return any(match(i + 1, k) for k in range(j, len(have) + 1))
        return j < len(have) and line_matches(want[i], have[j]) and match(i + 1, j + 1)

    if match(0, 0):
        return None
    for i, w in enumerate(want):  # the first line that is not where the block has it
        if w.strip() == "...":
            break
        if i >= len(have) or not line_matches(w, have[i]):
            return (f"line {i + 1} of the output block: expected\n    {w}\n  printed\n    "
                    f"{have[i] if i < len(have) else '(nothing)'}")
    return "the output differs from the block (after a '...' line)"


def prepare_scratch(scratch, source_dir, gustload, python_path):
    """A folder that looks like the repository root to the examples, without writing into it."""
    shutil.copytree(os.path.join(source_dir, "examples"), os.path.join(scratch, "examples"),
                    symlinks=True)
    os.makedirs(os.path.join(scratch, "build", "bin"))
    os.symlink(gustload, os.path.join(scratch, "build", "bin", "gustload"))
    os.symlink(python_path, os.path.join(scratch, "build", "python"))
    shims = os.path.join(scratch, ".bin")
    os.makedirs(shims)
    os.symlink(gustload, os.path.join(shims, "gustload"))
    os.symlink(sys.executable, os.path.join(shims, "python3"))
    return shims


def run_page(page, blocks, source_dir, gustload, python_path):
    """Runs a page's runnable blocks in order in one scratch folder: (block, failure) pairs."""
    failures, timings = [], []
    scratch = tempfile.mkdtemp(prefix="doc-examples-")
    try:
        shims = prepare_scratch(scratch, source_dir, gustload, python_path)
        env = dict(os.environ)
        env["PATH"] = shims + os.pathsep + env.get("PATH", "/usr/bin:/bin")
        env["PYTHONPATH"] = python_path
        env["PYTHONDONTWRITEBYTECODE"] = "1"
        env["HOME"] = scratch  # examples writing under ~ write into the scratch folder
        python_so_far = ""
        for block in blocks:
            if not block.run:
                continue
            name = f"example-{block.line}"
            if block.language == "python":
                code = (python_so_far if block.continues else "") + block.code
                python_so_far = code
                path = os.path.join(scratch, name + ".py")
                command = [sys.executable, path]
            else:
                code = shell_commands(block)
                path = os.path.join(scratch, name + ".sh")
                command = ["bash", "-euo", "pipefail", path]
            with open(path, "w", encoding="utf-8") as f:
                f.write(code)
            start = time.monotonic()
            # A session of its own, so that a timeout ends every process the block started.
            child = subprocess.Popen(command, cwd=scratch, env=env, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True,
                                     start_new_session=True)
            try:
                stdout, stderr = child.communicate(timeout=block.timeout_s)
            except subprocess.TimeoutExpired:
                os.killpg(child.pid, signal.SIGKILL)
                stdout, stderr = child.communicate()
                failures.append((block, f"did not finish in {block.timeout_s:g} s\n"
                                 + tail(stderr)))
                continue
            finally:
                timings.append((time.monotonic() - start, block))
                try:  # whatever it left running in the background
                    os.killpg(child.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            if child.returncode != 0:
                failures.append((block, f"exit status {child.returncode}\n" + tail(stderr)))
                continue
            printed = stdout + stderr
            if block.output is not None:
                diff = compare_output(block.output[1], printed)
                if diff:
                    failures.append((block, f"prints other than the output block at line "
                                     f"{block.output[0]}: {diff}"))
            for line, text in block.expects:
                if not find_phrase(text, printed):
                    failures.append((block, f"the page quotes \"{text}\" (line {line}); "
                                     "nothing printed reads so:\n" + tail(printed, 30)))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return failures, timings


def shell_commands(block):
    """The script of a shell block: a ```console block's commands are its `$ ` lines (and their
    continuation lines), the rest being output shown to the reader."""
    if block.language != "console":
        return block.code
    commands, continued = [], False
    for line in block.code.split("\n"):
        if continued or line.startswith("$ "):
            commands.append(line if continued else line[2:])
            continued = line.endswith("\\")
    return "\n".join(commands) + "\n"


def tail(text, lines=15):
    text = (text or "").rstrip("\n")
    kept = text.split("\n")[-lines:]
    return "  " + "\n  ".join(kept) if text else "  (no output)"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--source-dir", required=True)
    parser.add_argument("--gustload", required=True, help="the built CLI")
    parser.add_argument("--python-path", required=True, help="the folder holding the module")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--list", action="store_true", help="list the blocks, run nothing")
    parser.add_argument("pages", nargs="*", help="pages relative to the source dir (default all)")
    args = parser.parse_args()
    source_dir = os.path.abspath(args.source_dir)
    pages = args.pages or (["README.md"] + sorted(
        os.path.join("docs", p) for p in os.listdir(os.path.join(source_dir, "docs"))
        if p.endswith(".md")))
    parsed, errors = {}, []
    for page in pages:
        parsed[page], page_errors = parse_page(source_dir, page)
        errors.extend(page_errors)
    every = [b for page in pages for b in parsed[page]]
    shown = [b for b in every if not b.run and b.reason]
    print(f"{len(every)} example blocks in {len(pages)} pages: "
          f"{sum(b.run for b in every)} run, {len(shown)} shown")
    if args.list:
        for b in every:
            print(f"  {b.where()}: {'run' if b.run else 'shown: ' + (b.reason or '?')}"
                  + (", output checked" if b.output else "")
                  + (f", {len(b.expects)} quotes checked" if b.expects else ""))
    for e in errors:
        print("error: " + e)
    if errors or args.list:
        return 1 if errors else 0
    start = time.monotonic()
    failures, timings = [], []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        runs = [pool.submit(run_page, page, parsed[page], source_dir,
                            os.path.abspath(args.gustload), os.path.abspath(args.python_path))
                for page in pages]
        for r in runs:
            f, t = r.result()
            failures.extend(f)
            timings.extend(t)
    for block, message in failures:
        print(f"FAIL {block.where()} (```{block.language}): {message}")
    slowest = sorted(timings, key=lambda t: -t[0])[:3]
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(f"{len(timings)} blocks run in {time.monotonic() - start:.1f} s wall, "
          f"{cpu.ru_utime + cpu.ru_stime:.1f} s CPU; slowest: "
          + ", ".join(f"{b.where()} {s:.1f} s" for s, b in slowest))
    checks = sum(bool(b.output) + len(b.expects) for b in every)
    print(f"{len(failures)} failed; {checks} output blocks and quotes checked")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
