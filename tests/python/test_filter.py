# SPDX-License-Identifier: BSD-3-Clause
"""vtkSpringBlendFilter from Python: the blend, weights as a sequence, errors as messages."""
import math

import pytest
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData

import springblend


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


class Messages:
    def __init__(self, algorithm):
        self.errors, self.warnings = [], []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, message):
            self.errors.append(message)

        @calldata_type(VTK_STRING)
        def on_warning(obj, event, message):
            self.warnings.append(message)

        algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
        algorithm.AddObserver(vtkCommand.WarningEvent, on_warning)


def make_filter(source, target):
    f = springblend.vtkSpringBlendFilter()
    f.SetSourceData(source)
    f.SetTargetData(target)
    return f, Messages(f)


def test_the_package_exposes_the_filter():
    f = springblend.vtkSpringBlendFilter()
    assert f.GetClassName() == "vtkSpringBlendFilter"
    assert f.GetAlpha() == 0.5
    assert f.GetNetworkMode() == f.NETWORK_AUTO


def test_finger_blend_keeps_volume_where_linear_blend_loses_it(fingers):
    f, messages = make_filter(*fingers)
    f.SetWeights([0.5, 0.5])
    assert f.GetWeights() == (0.5, 0.5)
    f.Update()
    assert not messages.errors
    mesh, surface = f.GetMeshOutput(), f.GetSurfaceOutput()
    assert field(mesh, "Converged") == 1
    assert abs(field(mesh, "VolumeError")) < 0.005
    assert field(mesh, "LinearVolumeError") < -0.05
    assert surface.GetNumberOfPoints() == fingers[0].GetNumberOfPoints()
    assert surface.GetNumberOfPolys() == fingers[0].GetNumberOfPolys()
    assert mesh.GetNumberOfPoints() > fingers[0].GetNumberOfPoints()
    assert mesh.GetCellData().GetArray("VolumeError") is not None
    assert f.GetSpringsOutput().GetCellData().GetArray("SpringType") is not None


def test_mismatched_target_is_an_error_with_empty_outputs(fingers):
    source, target = fingers
    smaller = vtkPolyData()
    smaller.DeepCopy(target)
    points = smaller.GetPoints()
    points.SetNumberOfPoints(points.GetNumberOfPoints() - 1)
    f, messages = make_filter(source, smaller)
    f.Update()
    assert any("target 1 has 2045 points, the source has 2046" in m for m in messages.errors)
    assert f.GetMeshOutput().GetNumberOfPoints() == 0
    assert f.GetSurfaceOutput().GetNumberOfPoints() == 0


def test_weights_that_do_not_sum_to_one_are_an_error(fingers):
    f, messages = make_filter(*fingers)
    f.SetWeights([0.3, 0.3])
    f.Update()
    assert any("the weights sum to 0.6, not 1" in m for m in messages.errors)


def test_extrapolation_is_allowed(fingers):
    f, messages = make_filter(*fingers)
    f.SetAlpha(1.2)
    f.Update()
    assert not messages.errors
    assert field(f.GetMeshOutput(), "Converged") == 1
    assert math.isclose(field(f.GetMeshOutput(), "Alpha"), 1.2)


def test_the_input_is_not_modified(fingers):
    source, target = fingers
    before = [source.GetPoint(i) for i in range(0, source.GetNumberOfPoints(), 50)]
    f, _ = make_filter(source, target)
    f.Update()
    after = [source.GetPoint(i) for i in range(0, source.GetNumberOfPoints(), 50)]
    assert before == after


@pytest.mark.parametrize("alpha", [0.0, 1.0])
def test_end_alphas_reproduce_the_shapes(fingers, alpha):
    f, _ = make_filter(*fingers)
    f.SetAlpha(alpha)
    f.Update()
    expected = fingers[0 if alpha == 0.0 else 1]
    surface = f.GetSurfaceOutput()
    # Alpha 0 needs no solve: the source itself is the equilibrium (no rigid motion either).
    worst = max(math.dist(surface.GetPoint(i), expected.GetPoint(i))
                for i in range(surface.GetNumberOfPoints()))
    assert worst < 1e-4 * math.sqrt(expected.GetLength2())
