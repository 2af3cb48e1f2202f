#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Check that no comment in solver/, filters/ or io/ carries a measurement (issue 32).

Benchmark figures in code comments (timings, speed-ups, before -> after numbers) go stale;
they belong in bench/README.md, and the comment keeps only the reason. This script scans the
comments (//, ///, /* */) of the *.h, *.cpp and *.cxx files under solver/, filters/, io/ and
prints file:line for every comment line that looks like a measurement:

- a number with a unit of time: 0.3 s, 45-50 ms, 17 minutes, 2 min, 1.5 hours;
- a speed-up: 3x faster, 2 to 4 times slower, 1.5x speed-up;
- an arrow between two numbers: 16.3 -> 5.6, 9.1-9.7 -> 5.0-5.4 s;
- an iteration count per step, frame or update: 6.8 Newton iterations per frame.

Usage: comment_timings.py [ROOT]  (ROOT: the repository, default this script's folder's
parent's parent). Exits 1 when it finds any, 0 otherwise. Stdlib only.
"""

import os
import re
import sys

DIRECTORIES = ("solver", "filters", "io")
EXTENSIONS = (".h", ".hpp", ".hxx", ".cpp", ".cxx")

# A number: 12, 0.25, 1,044, 1e-3 (not part of a word or an identifier such as x0 or cactus15).
NUMBER = r"(?<![\w.])\d+(?:[.,]\d+)*(?:e[-+]?\d+)?"
# A number or a range of numbers: 45-50, 2 to 4, 0.30-0.41.
RANGE = NUMBER + r"(?:\s*(?:-|–|to)\s*\d+(?:[.,]\d+)*)?"
TIME_UNIT = r"(?:ms|us|µs|ns|s|secs?|seconds?|mins?|minutes?|hours?)"

PATTERNS = [
    # 0.3 s, 45-50 ms, 17 minutes; not a formula's factor such as kappa d^3 / (6 s).
    ("timing", re.compile(
        r"(?<![/*^]\s\()(?<![/*^]\()" + RANGE + r"\s*" + TIME_UNIT + r"(?![\w'])")),
    # 3x faster, 2 to 4 times slower, 1.5x speed-up
    ("speed-up", re.compile(
        RANGE + r"\s*(?:x|×|times)\s+(?:as\s+)?(?:faster|slower|quicker|fast|slow|speed-?ups?)\b",
        re.IGNORECASE)),
    ("speed-up", re.compile(r"speed-?ups?\s+(?:of\s+)?(?:about\s+)?" + NUMBER, re.IGNORECASE)),
    # 16.3 -> 5.6, 9.1-9.7 -> 5.0-5.4 s, 3 -> 1 factorizations (at most one word between)
    ("before -> after", re.compile(
        NUMBER + r"(?:\s*-\s*\d+(?:[.,]\d+)*)?\s*(?:%|[A-Za-z]+)?\s*(?:->|→|=>)\s*[-+]?\d")),
    # 6.8 Newton iterations per frame, 5.1 iterations a step
    ("iterations per step", re.compile(
        NUMBER + r"\s+(?:[A-Za-z-]+\s+){0,2}iterations?\s+(?:per|a|an|each)\s+"
        r"(?:step|frame|update|solve|blend)\b", re.IGNORECASE)),
]


def comment_lines(text):
    """(line number, comment text) for every line of C++ `text` that carries a comment."""
    out = {}
    i, n, line = 0, len(text), 1
    state = "code"  # code, line, block, string, char, raw
    raw_end = ""
    while i < n:
        c = text[i]
        if c == "\n":
            line += 1
            if state == "line":
                state = "code"
            if state == "block":
                out.setdefault(line, "")
            i += 1
            continue
        if state == "code":
            if text.startswith("//", i):
                state = "line"
                i += 2
                continue
            if text.startswith("/*", i):
                state = "block"
                out.setdefault(line, "")
                i += 2
                continue
            m = re.match(r'(?:u8|[uUL])?R"([^()\\\s]{0,16})\(', text[i:i + 24])
            if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
                state, raw_end = "raw", ")" + m.group(1) + '"'
                i += m.end()
                continue
            if c == '"':
                state = "string"
            elif c == "'" and not (i > 0 and text[i - 1].isalnum()):  # not 1'000'000
                state = "char"
            i += 1
            continue
        if state in ("line", "block"):
            closing = state == "block" and text.startswith("*/", i)
            if not closing:
                out[line] = out.get(line, "") + c
            state = "code" if closing else state
            i += 2 if closing else 1
            continue
        if state in ("string", "char"):
            if c == "\\":
                i += 2
                continue
            if (state == "string" and c == '"') or (state == "char" and c == "'"):
                state = "code"
            i += 1
            continue
        if state == "raw":
            if text.startswith(raw_end, i):
                state = "code"
                i += len(raw_end)
                continue
            i += 1
            continue
    return sorted((k, v) for k, v in out.items() if v.strip())


def hits(comment):
    """The kinds of measurement that `comment` (one line's comment text) carries."""
    return [kind for kind, pattern in PATTERNS if pattern.search(comment)]


def scan(root):
    found = []
    for directory in DIRECTORIES:
        for base, dirs, files in os.walk(os.path.join(root, directory)):
            dirs.sort()
            for name in sorted(files):
                if not name.endswith(EXTENSIONS):
                    continue
                path = os.path.join(base, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    text = f.read()
                for number, comment in comment_lines(text):
                    kinds = hits(comment)
                    if kinds:
                        shown = comment.strip().lstrip("/!<").strip()
                        found.append((os.path.relpath(path, root), number, kinds, shown))
    return found


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    root = argv[1] if len(argv) > 1 else os.path.dirname(os.path.dirname(here))
    found = scan(root)
    for path, number, kinds, comment in found:
        print("%s:%d: %s: %s" % (path, number, ", ".join(sorted(set(kinds))), comment))
    if found:
        print("%d comment line(s) carry a measurement: move the figures to bench/README.md and "
              "keep the reason in the comment (issue 32)" % len(found), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
