# SPDX-License-Identifier: BSD-3-Clause
"""springblend bake: the spring blend baked into a blend-shape rig that every DCC plays.

    springblend bake SOURCE TARGET... [--inbetweens 0.25,0.5,0.75] -o rig.usd

writes a UsdSkel rig (springblend.usd.write_rig): one blend shape per target whose offsets are
the target's and whose in-betweens are the spring blends of that target alone at the given
weights. A linear blend-shape deformer (Maya's, Blender's shape keys, Unity's, UsdSkel's) then
plays the spring blend exactly at those weights and piecewise linearly between them, in real
time. The command measures what that costs, with UsdSkel's own playback of the written file:
the largest distance (a fraction of the source's diagonal) between the playback and the spring
blend at the baked weights, over a sweep of each target, and over a grid of two-target mixes
(where in-betweens cannot help: the spring blend of a mix is not the sum of its parts).
The figures are printed and kept in the file's custom layer data (`springblend`).
"""
import argparse
import itertools
import os

import numpy

from . import meshio, runs, usd
from .messages import SpringBlendError, install


def _positions(text):
    try:
        values = sorted(float(w) for w in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected numbers separated by commas, got '{text}'")
    if not values or any(not 0.0 < w < 1.0 for w in values):
        raise argparse.ArgumentTypeError(
            f"expected weights strictly between 0 and 1, got '{text}'")
    if len(set(values)) != len(values):
        raise argparse.ArgumentTypeError(f"a weight is given twice in '{text}'")
    return values


def add_parser(commands, shape_help, add_solver_options):
    bake = commands.add_parser(
        "bake", help="bake the spring blend into a USD blend-shape rig with in-between shapes",
        allow_abbrev=False)
    runs.add_shape_arguments(bake, shape_help)
    bake.add_argument("--inbetweens", type=_positions, default=[0.25, 0.5, 0.75],
                      metavar="W1,W2,...", help="the weights of each target's in-between shapes, "
                      "strictly between 0 and 1 (default 0.25,0.5,0.75)")
    bake.add_argument("--sweep", type=runs.integer_in(1, 10000), default=20, metavar="N",
                      help="measure the playback at N evenly spaced weights of each target "
                      "(default 20)")
    bake.add_argument("--mix-grid", type=runs.integer_in(0, 100), default=4, metavar="G",
                      help="and at the G x G weights k/G (k = 1..G) of every pair of targets, "
                      "those summing to at most 1 (the source's weight not negative) apart from "
                      "the rest (default 4; 0: none)")
    bake.add_argument("-o", "--output", required=True, metavar="RIG.usd",
                      help="the rig to write (.usd, .usda, .usdc)")
    usd.add_stage_options(bake)
    add_solver_options(bake)


def _target_names(args, count):
    if args.targets:
        return [os.path.splitext(os.path.basename(p))[0] for p in args.targets]
    return [f"target_{k + 1}" for k in range(count)]


def measure(playback, solve, names, inbetweens, sweep, grid, diagonal):
    """The playback's largest distance from the spring blend, as a fraction of `diagonal`:
    [(what, distance, where)] at the baked weights, per target's sweep, per pair's mixes.
    `solve(weights)` is the spring blend's surface points at one weight per target."""
    count = len(names)

    def unit(k, w):
        weights = [0.0] * count
        weights[k] = w
        return weights

    def worst(cases):
        distance, where = 0.0, None
        for weights in cases:
            d = float(numpy.linalg.norm(playback.points(weights) - solve(weights), axis=1).max())
            if d / diagonal >= distance:
                distance, where = d / diagonal, weights
        return distance, where

    rows = [("at the baked weights", *worst(unit(k, w) for k in range(count) for w in inbetweens))]
    for k, name in enumerate(names):
        rows.append((f"{name}: {sweep} weights in (0, 1]",
                     *worst(unit(k, i / sweep) for i in range(1, sweep + 1))))
    for j, k in itertools.combinations(range(count), 2):
        if not grid:
            break
        inside, beyond = [], []  # the source's weight 1 - a - b at least 0, or negative
        for a, b in itertools.product(range(1, grid + 1), repeat=2):
            weights = [0.0] * count
            weights[j], weights[k] = a / grid, b / grid
            (inside if a + b <= grid else beyond).append(weights)
        pair = f"{names[j]} + {names[k]}"
        for cases, where in ((inside, "sum <= 1"), (beyond, "sum > 1")):
            if cases:
                mixes = "mix" if len(cases) == 1 else "mixes"
                rows.append((f"{pair}: {len(cases)} {mixes}, {where}", *worst(cases)))
    return rows


def run_bake(args, progress=None):
    if not usd.is_usd_path(args.output):
        raise SpringBlendError(f"{args.output}: a rig is written as USD (.usd, .usda, .usdc)")
    _, stage_options = usd.prepare_output(args.output, args)
    messages = install()
    progress = progress or runs.Progress()
    messages.on_warning = lambda line: progress.say(f"springblend: warning: {line}")
    source, targets, _ = runs.read_inputs(args.source, args.targets, [], messages, args)
    blend = runs.make_filter(source, targets, args)
    count = runs.shape_count(source, targets) - 1
    names = _target_names(args, count)
    label = {"text": ""}
    restart_clock = runs.watch(blend, progress, lambda: label["text"])
    solved = {}

    def solve(weights):
        key = tuple(round(w, 12) for w in weights)
        if key not in solved:
            restart_clock()
            blend.SetWeights([1.0 - sum(weights)] + list(weights))
            blend.Update()
            messages.check()
            solved[key] = meshio.points_of(blend.GetSurfaceOutput())
        return solved[key]

    total = count * len(args.inbetweens)
    inbetweens = []
    for k, name in enumerate(names):
        shape = []
        for i, w in enumerate(args.inbetweens):
            label["text"] = f"[{k * len(args.inbetweens) + i + 1:3d}/{total}] {name} at {w:g}"
            weights = [0.0] * count
            weights[k] = w
            shape.append((w, solve(weights)))
            progress.show(label["text"] + "  baked", result=True)
        inbetweens.append(shape)
    # The targets' own offsets: the target files (a network: the blend at weight 1, which is
    # its embedded target).
    full = [meshio.points_of(t) for t in targets] if targets else [
        solve([1.0 if j == k else 0.0 for j in range(count)]) for k in range(count)]
    topology = usd.topology_of(blend.GetSurfaceOutput(), source, args.source)
    shape_names = usd.write_rig(args.output, topology, list(zip(names, full)), inbetweens,
                                name=args.source, **stage_options)
    progress.finish()
    label["text"] = "measuring the playback"
    playback = usd.Playback(args.output)
    diagonal = float(numpy.linalg.norm(topology.source.max(axis=0) - topology.source.min(axis=0)))
    rows = measure(playback, solve, names, args.inbetweens, args.sweep, args.mix_grid, diagonal)
    progress.finish(erase=True)
    usd.keep_figures(args.output, {
        "inbetweens": list(args.inbetweens), "blendShapes": shape_names,
        "playbackDistance": {what: distance for what, distance, _ in rows}})
    print(f"baked {count} target{'s' if count > 1 else ''} x {len(args.inbetweens)} in-betweens "
          f"({', '.join(f'{w:g}' for w in args.inbetweens)}) into {args.output}")
    print("playback (UsdSkel) against the spring blend, largest distance / diagonal:")
    width = max(len(what) for what, _, _ in rows)
    for what, distance, where in rows:
        at = ", ".join(f"{w:g}" for w in where) if where else ""
        print(f"  {what.ljust(width)}  {distance:.2e}  (weights {at})")
    return 0
