# SPDX-License-Identifier: BSD-3-Clause
"""Reading and writing surfaces without breaking the vertex correspondence."""
import os

import pytest

from springblend import meshio

DATA = os.path.join(os.path.dirname(__file__), "data")


def cells(surface):
    polys = surface.GetPolys()
    from vtkmodules.vtkCommonCore import vtkIdList
    ids, out = vtkIdList(), []
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        out.append(tuple(ids.GetId(i) for i in range(ids.GetNumberOfIds())))
    return out


def test_obj_with_uvs_normals_and_negative_indices_keeps_the_v_list():
    surface = meshio.read_surface(os.path.join(DATA, "tetra.obj"))
    assert surface.GetNumberOfPoints() == 4  # not one point per v/vt/vn corner
    assert cells(surface) == [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def test_obj_round_trip_keeps_order_and_polygons(tmp_path):
    cube = meshio.read_surface(os.path.join(DATA, "quads.obj"))
    path = str(tmp_path / "cube.obj")
    meshio.write_surface(path, cube)
    again = meshio.read_surface(path)
    assert again.GetNumberOfPoints() == 8
    assert cells(again) == cells(cube)
    assert all(len(c) == 4 for c in cells(again))
    assert [again.GetPoint(i) for i in range(8)] == [cube.GetPoint(i) for i in range(8)]


def test_ply_keeps_the_vertex_list(finger_paths):
    surface = meshio.read_surface(finger_paths[0])
    assert surface.GetNumberOfPoints() == 2046
    assert surface.GetNumberOfPolys() == 4088


def test_bad_obj_faces_name_the_line(tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nf 1 2 7\n")
    with pytest.raises(meshio.MeshIOError, match="bad.obj:3: face refers to vertex 7"):
        meshio.read_surface(str(bad))
