# SPDX-License-Identifier: BSD-3-Clause
"""The house rules that hold the code together (issue 32): the Python package has no import
circle, the command line has no defaults of its own, no function is over 120 lines and no
comment in the solver or the filters carries a timing."""
import ast
import os
import subprocess
import sys

import pytest

import springblend
from springblend import cli
from conftest import SOURCE_DIR

PACKAGE = os.path.join(SOURCE_DIR, "python", "springblend")


def package_imports():
    """Module -> the package's modules it imports (at any depth of its code)."""
    graph = {}
    for name in os.listdir(PACKAGE):
        if not name.endswith(".py"):
            continue
        module = name[:-3]
        tree = ast.parse(open(os.path.join(PACKAGE, name), encoding="utf-8").read())
        found = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                if node.module:
                    found.add(node.module.split(".")[0])
                else:
                    found.update(alias.name for alias in node.names)
        graph[module] = found & {n[:-3] for n in os.listdir(PACKAGE) if n.endswith(".py")}
    return graph


def test_the_package_has_no_import_circle():
    graph = package_imports()
    assert "runs" in graph["animate"] and "cli" not in graph["animate"]
    state = {}

    def visit(module, path):
        if state.get(module) == "open":
            pytest.fail("import circle: " + " -> ".join(path + [module]))
        if state.get(module) == "done":
            return
        state[module] = "open"
        for other in sorted(graph.get(module, ())):
            visit(other, path + [module])
        state[module] = "done"

    for module in sorted(graph):
        visit(module, [])


def test_the_command_line_takes_its_defaults_and_ranges_from_the_filter():
    parser = cli.make_parser()
    fresh = springblend.vtkSpringBlendFilter()
    blend = parser.parse_args(["blend", "a.obj", "b.obj", "-o", "out"])
    for option, setter in springblend.runs.FILTER_OPTIONS.items():
        # Not given, an option sets nothing: the filter's default stands.
        assert getattr(blend, option) is None, option
        assert hasattr(fresh, setter) and hasattr(fresh, "Get" + setter[3:]), setter
    help_text = " ".join(parser._subparsers._group_actions[0].choices["blend"].format_help().split())
    assert f"(default {fresh.GetTolerance():g})" in help_text
    assert f"(default {fresh.GetMaxIterations()})" in help_text
    assert f"(default {fresh.GetShellThickness():g})" in help_text
    # The filter's own range: its largest tolerance passes, beyond it is refused.
    top = fresh.GetToleranceMaxValue()
    assert parser.parse_args(["blend", "a", "b", "-o", "o", "--tolerance", f"{top!r}"]).tolerance == top
    with pytest.raises(SystemExit):
        parser.parse_args(["blend", "a", "b", "-o", "o", "--tolerance", f"{2 * top!r}"])


def run_checker(script, *folders):
    return subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tests", "house", script),
                           *[os.path.join(SOURCE_DIR, f) for f in folders]],
                          capture_output=True, text=True)


def test_no_function_is_over_120_lines():
    result = run_checker("function_lengths.py", "solver", "filters", "io", "plugin", "viewer", "testing",
                         "bench")
    assert result.returncode == 0, result.stdout
    # The checker finds long functions (a limit of 60 lines is broken somewhere).
    strict = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tests", "house",
                                                          "function_lengths.py"), "--limit", "60",
                             os.path.join(SOURCE_DIR, "solver")], capture_output=True, text=True)
    assert strict.returncode == 1 and "lines" in strict.stdout


def test_no_comment_in_the_solver_or_the_filters_carries_a_timing():
    result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tests", "house",
                                                          "comment_timings.py"), SOURCE_DIR],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout


def test_the_solver_wings_include_only_the_wings_below_them(tmp_path):
    result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tests", "house",
                                                          "solver_wings.py"), SOURCE_DIR],
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stdout
    # A geometry file that reaches up into the blend wing is refused.
    for wing in ["geometry", "energy", "linalg", "equilibrium", "network", "blend"]:
        (tmp_path / "solver" / "src" / wing).mkdir(parents=True)
    (tmp_path / "solver" / "include" / "springblend").mkdir(parents=True)
    (tmp_path / "solver" / "src" / "blend" / "WarmStarts.h").write_text("")
    (tmp_path / "solver" / "src" / "geometry" / "Geometry.cpp").write_text(
        '#include "blend/WarmStarts.h"\n')
    result = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tests", "house",
                                                          "solver_wings.py"), str(tmp_path)],
                            capture_output=True, text=True)
    assert result.returncode == 1 and "geometry -> blend" in result.stdout


def test_the_readme_reads_in_ten_minutes():
    lines = open(os.path.join(SOURCE_DIR, "README.md"), encoding="utf-8").read().count("\n")
    assert lines <= 320, f"README.md has {lines} lines: usage goes there, the rest to docs/"


def test_every_tuned_constant_of_the_solver_says_why(tmp_path):
    result = run_checker("tuning_constants.py", ".")
    assert result.returncode == 0 and result.stdout == "", result.stdout
    # The checker finds a constant without its line of why, and lists the others.
    (tmp_path / "solver" / "src" / "linalg").mkdir(parents=True)
    (tmp_path / "solver" / "src" / "linalg" / "Tuned.cpp").write_text(
        "/// Why this one.\nconstexpr int Known = 3;\n\nconstexpr double Unknown = 0.5;\n")
    found = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "tests", "house",
                                                         "tuning_constants.py"), "--list",
                            str(tmp_path)], capture_output=True, text=True)
    assert found.returncode == 1
    assert "Tuned.cpp:4: Unknown has no line of why" in found.stdout
    assert "Known = 3: Why this one." in found.stdout
