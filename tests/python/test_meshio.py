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


def test_off_keeps_the_vertex_list_and_faces(tmp_path):
    surface = meshio.read_surface(os.path.join(DATA, "tetra.off"))
    assert surface.GetNumberOfPoints() == 4
    assert cells(surface) == [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
    # Written back and read again: the same points and faces.
    again_path = str(tmp_path / "again.off")
    meshio.write_surface(again_path, surface)
    again = meshio.read_surface(again_path)
    assert cells(again) == cells(surface)
    assert [again.GetPoint(i) for i in range(4)] == [surface.GetPoint(i) for i in range(4)]


def test_off_variants_colours_and_counts_on_the_header_line(tmp_path):
    path = tmp_path / "coloured.OFF"
    path.write_text("COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                    "3 0 1 2 0.5 0.5 0.5\n")
    surface = meshio.read_surface(str(path))
    assert surface.GetNumberOfPoints() == 3 and cells(surface) == [(0, 1, 2)]
    assert surface.GetPoint(1) == (1.0, 0.0, 0.0)


def test_bad_off_names_the_line(tmp_path):
    bad = tmp_path / "bad.off"
    bad.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n")
    with pytest.raises(meshio.MeshIOError, match="bad.off:6: face 0 refers to a vertex that does not exist"):
        meshio.read_surface(str(bad))
    bad.write_text("PLY\n")
    with pytest.raises(meshio.MeshIOError, match="bad.off:1: not an OFF file"):
        meshio.read_surface(str(bad))


def test_obj_template_keeps_everything_but_the_v_coordinates(tmp_path):
    source = tmp_path / "source.obj"
    source.write_text("# made by hand\r\nmtllib m.mtl\r\nv 0 0 0 1 0 0\r\nv 1 0 0\r\n"
                      "  v 0 1 0\r\nvt 0 0\r\nvt 1 1\r\nvn 0 0 1\r\nusemtl a\r\n"
                      "f 1/1/1 2/2/1 3/1/1\r\n")
    surface = meshio.read_surface(str(source))
    surface.GetPoints().SetPoint(0, 5, 6, 7)
    out = str(tmp_path / "out.obj")
    meshio.write_surface(out, surface, template=str(source))
    assert open(out, newline="").read() == (
        "# made by hand\r\nmtllib m.mtl\r\nv 5 6 7 1 0 0\r\nv 1 0 0\r\n  v 0 1 0\r\n"
        "vt 0 0\r\nvt 1 1\r\nvn 0 0 1\r\nusemtl a\r\nf 1/1/1 2/2/1 3/1/1\r\n")
    other = tmp_path / "other.obj"
    other.write_text("v 0 0 0\nv 1 0 0\nf 1 2 1\n")
    with pytest.raises(meshio.MeshIOError, match="has 2 v lines, the surface has 3 points"):
        meshio.write_surface(out, surface, template=str(other))


def test_folders_and_unknown_formats_say_what_they_are(tmp_path):
    with pytest.raises(meshio.MeshIOError, match="is a folder, not a surface file"):
        meshio.read_surface(str(tmp_path))
    stl = tmp_path / "x.STL"
    stl.write_text("solid x\nendsolid x\n")
    with pytest.raises(meshio.MeshIOError, match="STL files cannot carry a vertex correspondence"):
        meshio.read_surface(str(stl))
    other = tmp_path / "x.dae"
    other.write_text("<COLLADA/>")
    with pytest.raises(meshio.MeshIOError, match=r"not a surface format SpringBlend reads \('.dae'"):
        meshio.read_surface(str(other))


def test_a_library_call_leaves_vtks_output_window_as_it_was():
    from vtkmodules.vtkCommonCore import vtkOutputWindow
    before = vtkOutputWindow.GetInstance()
    with pytest.raises(meshio.MeshIOError):
        meshio.read_surface(os.path.join(DATA, "..", "conftest.py.obj"))
    meshio.read_surface(os.path.join(DATA, "tetra.obj"))
    assert vtkOutputWindow.GetInstance() is before
