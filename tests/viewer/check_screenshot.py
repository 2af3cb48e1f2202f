# SPDX-License-Identifier: BSD-3-Clause
"""Checks a viewer screenshot: a PNG of at least 320x240 where the shape covers a visible part
of the frame (neither blank nor uniform). With --in-frame, also that the shape lies inside the
frame (no shape pixel on its border) and clear of the colour bar (no coloured pixel in the
right 13 % of the frame but the bar's own).

    check_screenshot.py IMAGE.png [--in-frame]
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


# The colour bar's coloured strip, as fractions of the width and of the height from the bottom
# (VTK's image rows; ViewerScene: position (0.9, 0.3), height 0.6, its title above).
BAR_COLUMNS, BAR_ROWS = (0.895, 0.94), (0.29, 0.91)


def check_in_frame(shape):
    """`shape`: the per-pixel mask of coloured shape pixels, rows from the bottom."""
    height, width = shape.shape
    border = np.zeros_like(shape)
    border[:3, :] = border[-3:, :] = border[:, :3] = border[:, -3:] = True
    if (shape & border).any():
        print(f"FAIL: the shape touches the frame's border ({int((shape & border).sum())} pixels)")
        return False
    right = np.zeros_like(shape)
    right[:, int(0.87 * width):] = True
    bar = np.zeros_like(shape)
    bar[int(BAR_ROWS[0] * height):int(BAR_ROWS[1] * height),
        int(BAR_COLUMNS[0] * width):int(BAR_COLUMNS[1] * width)] = True
    near_bar = shape & right & ~bar
    if near_bar.any():
        print(f"FAIL: {int(near_bar.sum())} shape pixels in the colour bar's part of the frame")
        return False
    print("the shape is inside the frame and clear of the colour bar")
    return True


def main(path, in_frame=False):
    reader = vtkPNGReader()
    if not reader.CanReadFile(path):
        print(f"FAIL: {path} is not a PNG")
        return 1
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, -1)[:, :, :3]
    if width < 320 or height < 240:
        print(f"FAIL: {width}x{height} is smaller than 320x240")
        return 1
    # The background is a vertical gradient: per row, the pixels far from the row's median
    # colour are the shape (and the text, which is white and small).
    median = np.median(pixels, axis=1, keepdims=True)
    differs = np.abs(pixels.astype(int) - median.astype(int)).sum(axis=2) > 40
    coloured = (pixels.max(axis=2).astype(int) - pixels.min(axis=2).astype(int)) > 60
    covered = (differs & coloured).mean()
    print(f"{width}x{height}, {100 * covered:.1f} % of the frame is the coloured shape")
    if covered < 0.01:
        print("FAIL: the shape covers less than 1 % of the frame")
        return 1
    if in_frame and not check_in_frame(differs & coloured):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], "--in-frame" in sys.argv[2:]))
