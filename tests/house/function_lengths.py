# SPDX-License-Identifier: BSD-3-Clause
"""The C++ functions of the product longer than a limit, by their body's lines.

    function_lengths.py [--limit N] DIR...

A function is a brace block whose head (the text since the last `;`, `{` or `}` at its depth)
has a parameter list and is not a class, struct, union, enum, namespace or an initializer;
lambdas and blocks inside a function count towards it, and its length runs from the first line
of its head to its closing brace. Prints `file:line: name N lines` for each
function over the limit (default 120) and exits 1 where there is one."""
import argparse
import os
import re
import sys

NOT_FUNCTIONS = re.compile(r"^\s*(template\s*<[^>]*>\s*)?(class|struct|union|enum|namespace|extern)\b")


def strip(text):
    """The source without comments, strings and character literals (newlines kept)."""
    def blank(match):
        return re.sub(r"[^\n]", " ", match.group(0))
    pattern = r'//[^\n]*|/\*.*?\*/|"(\\.|[^"\\\n])*"|\'(\\.|[^\'\\\n])*\''
    return re.sub(pattern, blank, text, flags=re.S)


def functions(path):
    """(name, first line, body lines) of every outermost function in the file."""
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    found, stack, head_start = [], [], 0
    for index, char in enumerate(text):
        if char == "{":
            head = text[head_start:index]
            inside_function = any(kind == "function" for kind, _, _ in stack)
            is_function = (not inside_function and "(" in head and not NOT_FUNCTIONS.search(head)
                           and not re.search(r"=\s*$", head) and not head.rstrip().endswith(","))
            kind = "function" if is_function else ("inner" if inside_function else "scope")
            stack.append((kind, index, head))
            head_start = index + 1
        elif char == "}":
            if stack:
                kind, start, head = stack.pop()
                if kind == "function":
                    name = re.findall(r"([~\w:]+)\s*\(", head)
                    offset = len(head) - len(head.lstrip())
                    first = text.count("\n", 0, start - len(head) + offset) + 1
                    last = text.count("\n", 0, index) + 1
                    found.append((name[0] if name else "?", first, last - first + 1))
            head_start = index + 1
        elif char == ";":
            head_start = index + 1
    return found


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=int, default=120)
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args(argv)
    over = 0
    for folder in args.dirs:
        for root, _, files in os.walk(folder):
            for name in sorted(files):
                if not name.endswith((".h", ".cpp", ".cxx")):
                    continue
                path = os.path.join(root, name)
                for function, line, length in functions(path):
                    if length > args.limit:
                        print(f"{path}:{line}: {function} {length} lines")
                        over += 1
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
