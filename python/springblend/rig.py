# SPDX-License-Identifier: BSD-3-Clause
"""The rig options of blend, analyze and animate: painted weight maps (--weight-map NAME, a
point array on the target files) and in-between shapes (--inbetween TARGET:POSITION:FILE)."""
import argparse

from . import meshio
from .messages import SpringBlendError


def inbetween_spec(text):
    """TARGET:POSITION:FILE -> (target, position, file); TARGET counts the targets from 1."""
    parts = text.split(":", 2)
    if len(parts) != 3 or not parts[2]:
        raise argparse.ArgumentTypeError(f"'{text}' is not TARGET:POSITION:FILE")
    try:
        target, position = int(parts[0]), float(parts[1])
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"'{text}': TARGET must be a whole number and POSITION a number") from None
    if target < 1:
        raise argparse.ArgumentTypeError(f"'{text}': TARGET counts the targets from 1")
    if not 0.0 < position < 1.0:
        raise argparse.ArgumentTypeError(f"'{text}': POSITION must lie strictly between 0 and 1")
    return target, position, parts[2]


def add_rig_options(parser):
    parser.add_argument("--weight-map", metavar="NAME",
                        help="scale each target's weight point by point with its point array "
                             "NAME (PLY vertex property, VTP/VTK point data; 0..1); a target "
                             "without it applies everywhere")
    parser.add_argument("--inbetween", action="append", type=inbetween_spec, default=[],
                        metavar="TARGET:POSITION:FILE",
                        help="an in-between shape of target TARGET (counted from 1) at POSITION "
                             "(0 < POSITION < 1) of its weight (repeatable)")


def read_targets(target_paths, options):
    """The targets, with the weight-map array kept where the files carry it."""
    name = getattr(options, "weight_map", None)
    arrays = (name,) if name else ()
    targets = [meshio.read_surface(p, point_arrays=arrays) for p in target_paths]
    if name and not any(t.GetPointData().GetArray(name) for t in targets):
        raise SpringBlendError(f"--weight-map {name}: no target has a point array '{name}' ("
                               + ", ".join(target_paths) + ")")
    return targets


def apply_rig(blend, options, target_count):
    """Set the weight-map name and add the in-betweens of `options` to the filter `blend`."""
    name = getattr(options, "weight_map", None)
    if name:
        blend.SetWeightMapArrayName(name)
    for target, position, path in getattr(options, "inbetween", None) or []:
        if target > target_count:
            raise SpringBlendError(f"--inbetween {target}:{position:g}:{path}: there are "
                                   f"{target_count} targets on the command line")
        meshio.check_readable(path)
        blend.AddInBetweenData(target, position, meshio.read_surface(path))
