"""Mesh.to_meshio and tetmesh.from_meshio, in memory and through meshio's own files."""
import meshio
import numpy as np
import pytest

import tetmesh
from helpers import random_points, tet_rows, two_boxes


def assert_same(a, b, names):
    for name in names:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


@pytest.fixture(scope="module")
def region_mesh():
    points, facets = two_boxes()
    return tetmesh.tetrahedralize(points, facets, markers=range(1, len(facets) + 1),
                                  switches="pAeQ",
                                  regions=[[1, 1, 0.5, 1, -1], [1, 1, 1.5, 2, -1]])


NAMES = ("points", "tets", "tet_attributes", "faces", "face_markers", "edges", "edge_markers",
         "point_markers")


def test_round_trip_in_memory(region_mesh):
    m = region_mesh.to_meshio()
    assert isinstance(m, meshio.Mesh)
    assert [c.type for c in m.cells] == ["tetra", "triangle", "line"]
    back = tetmesh.from_meshio(m)
    assert_same(back, region_mesh, NAMES)


@pytest.mark.parametrize("ext", [".vtu", ".xdmf"])
def test_round_trip_through_meshio_files(region_mesh, tmp_path, ext):
    path = tmp_path / ("m" + ext)
    meshio.write(path, region_mesh.to_meshio())
    back = tetmesh.from_meshio(meshio.read(path))
    assert_same(back, region_mesh, NAMES)


def test_medit_refs_from_meshio(tmp_path, region_mesh):
    # A .mesh written by tetmesh, read by meshio: medit:ref carries attributes and markers.
    path = tmp_path / "m.mesh"
    tetmesh.write(path, region_mesh)
    back = tetmesh.from_meshio(meshio.read(path))
    assert_same(back, region_mesh, ("points", "tets", "tet_attributes", "faces"))


def test_from_meshio_then_mesh_again():
    mesh = tetmesh.tetrahedralize(random_points(30, seed=12), switches="Q")
    back = tetmesh.from_meshio(mesh.to_meshio())
    assert tetmesh.check(back)["passed"]
    again = tetmesh.tetrahedralize(back.points, switches="Q")
    np.testing.assert_array_equal(again.tets, mesh.tets)


@pytest.mark.parametrize("ext", [".vtu", ".vtk", ".msh"])
def test_tetmesh_files_read_by_meshio(region_mesh, tmp_path, ext):
    path = tmp_path / ("m" + ext)
    tetmesh.write(path, region_mesh)
    m = meshio.read(path)
    np.testing.assert_array_equal(m.points, region_mesh.points)
    np.testing.assert_array_equal(tet_rows(m.get_cells_type("tetra")), tet_rows(region_mesh.tets))


def test_second_order_tets_follow_meshio_node_order():
    mesh = tetmesh.tetrahedralize(random_points(30, seed=22), switches="o2Q")
    assert mesh.tets.shape[1] == 10
    m = mesh.to_meshio()
    cells = m.get_cells_type("tetra10")
    # meshio's (VTK's) tetra10: corners, then the midpoints of (0,1) (1,2) (2,0) (0,3) (1,3) (2,3).
    p = m.points
    for k, (a, b) in enumerate([(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]):
        np.testing.assert_allclose(p[cells[:, 4 + k]], (p[cells[:, a]] + p[cells[:, b]]) / 2)
    back = tetmesh.from_meshio(m)
    np.testing.assert_array_equal(back.tets, mesh.tets)
