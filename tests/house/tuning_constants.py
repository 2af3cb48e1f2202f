#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Every tuned constant of the solver is named and says why (issue 32).

    tuning_constants.py [--list] [ROOT]

A tuned constant is a `constexpr` number outside a function body (at namespace scope, or
`static constexpr` in a class) in solver/src or solver/include: each must have a `///` comment
right above it, or follow such a constant directly (a group under one comment, as
`StallWindow` and `StallDecrease`). Prints `file:line: NAME has no line of why` for each that
has none and exits 1 where there is one. With --list, prints every tuned constant with its
value and the first line of its comment: the solver's tuning in one table."""
import os
import re
import sys

# A constant outside a function: at the start of the line, or two spaces in (a class member).
CONSTANT = re.compile(
    r"^(?:  )?(?:static\s+)?constexpr\s+[\w:]+\s+(\w+)\s*=\s*([-+0-9.eE]+[\w\s<.*+-]*?);")


def constants(path):
    """(line, name, value, why) for each tuned constant of `path`; why is None where missing."""
    lines = open(path, encoding="utf-8").read().split("\n")
    found, why = [], None
    for number, text in enumerate(lines, 1):
        match = CONSTANT.match(text)
        if match:
            above = lines[number - 2].strip() if number > 1 else ""
            if above.startswith("///"):
                # The first line of the comment block above.
                start = number - 2
                while start > 0 and lines[start - 1].strip().startswith("///"):
                    start -= 1
                why = lines[start].strip()[3:].strip()
            elif not CONSTANT.match(lines[number - 2] if number > 1 else ""):
                why = None
            found.append((number, match.group(1), match.group(2).strip(), why))
        elif text.strip() and not text.strip().startswith("///"):
            why = None
    return found


def main(argv):
    listing = "--list" in argv
    args = [a for a in argv[1:] if a != "--list"]
    root = args[0] if args else os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    faults = []
    for top in ("solver/src", "solver/include"):
        for folder, _, names in sorted(os.walk(os.path.join(root, top))):
            for name in sorted(names):
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.join(folder, name)
                for line, constant, value, why in constants(path):
                    where = os.path.relpath(path, root)
                    if why is None:
                        faults.append(f"{where}:{line}: {constant} has no line of why")
                    elif listing:
                        print(f"{where}:{line}: {constant} = {value}: {why}")
    for fault in faults:
        print(fault)
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
