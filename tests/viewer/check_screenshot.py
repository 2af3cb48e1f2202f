# SPDX-License-Identifier: BSD-3-Clause
"""Checks a viewer screenshot: a PNG of at least 320x240 where the shape covers a visible part
of the frame (neither blank nor uniform).

    check_screenshot.py IMAGE.png
"""
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader


def main(path):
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
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
