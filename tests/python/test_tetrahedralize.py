"""tetmesh.tetrahedralize on point sets and PLCs (-p, -pA with regions, holes)."""
import numpy as np
import pytest

import tetmesh
from helpers import (CUBE_POINTS, CUBE_QUADS, cube_triangles, module_is_from_build,
                     random_points, signed_volumes, two_boxes)


def test_imports_the_built_module():
    assert module_is_from_build()
    assert isinstance(tetmesh.__version__, str) and tetmesh.__version__


def test_point_set_delaunay():
    pts = random_points(200, seed=1)
    mesh = tetmesh.tetrahedralize(pts)
    assert mesh.points.shape == (200, 3) and mesh.points.dtype == np.float64
    np.testing.assert_array_equal(mesh.points, pts)  # input points kept, in order
    assert mesh.tets.ndim == 2 and mesh.tets.shape[1] == 4 and len(mesh.tets) > 200
    assert mesh.tets.min() == 0 and mesh.tets.max() == 199
    vols = signed_volumes(mesh.points, mesh.tets)
    assert (vols > 0).all()
    # The Delaunay tets fill the convex hull; the hull faces close it.
    assert len(mesh.faces) > 0 and mesh.faces.shape[1] == 3
    assert len(mesh.point_markers) == 200
    assert mesh.stats["tets"] == len(mesh.tets) and mesh.stats["points"] == 200
    log = mesh.stats["log"]
    assert log and all(isinstance(line, str) for line in log)
    assert any("tetrahedra" in line.lower() for line in log), log


def test_cube_corners_volume_is_one():
    mesh = tetmesh.tetrahedralize(CUBE_POINTS.tolist(), switches="Q")
    assert signed_volumes(mesh.points, mesh.tets).sum() == pytest.approx(1.0)
    assert mesh.stats["log"] == []  # -Q: the sink is not called


def test_neighbors_faces_edges_switches():
    mesh = tetmesh.tetrahedralize(random_points(60, seed=2), switches="nfeQ")
    t = len(mesh.tets)
    assert mesh.neighbors.shape == (t, 4)
    assert mesh.neighbors.min() == -1 and mesh.neighbors.max() < t
    # Each interior neighbour relation is symmetric.
    for i, row in enumerate(mesh.neighbors):
        for j in row[row >= 0]:
            assert i in mesh.neighbors[j]
    assert len(mesh.edges) > 0 and mesh.edges.shape[1] == 2
    assert len(mesh.edge_markers) == len(mesh.edges)
    # -f: every face, interior ones marked 0; hull faces 1. Euler: 2F = 4T + hull faces.
    hull = (mesh.face_markers == 1).sum()
    assert 2 * len(mesh.faces) == 4 * t + hull


def test_plc_cube_polygons_and_markers():
    markers = [1, 2, 3, 4, 5, 6]
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, markers=markers, switches="Q")
    assert mesh.stats["switches"] == "pQ"  # facets imply -p
    assert signed_volumes(mesh.points, mesh.tets).sum() == pytest.approx(1.0)
    assert sorted(set(mesh.face_markers.tolist())) == markers
    # Each quad facet is covered by two boundary triangles.
    assert len(mesh.faces) == 12


def test_plc_triangle_array():
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, cube_triangles(), switches="pQ")
    assert signed_volumes(mesh.points, mesh.tets).sum() == pytest.approx(1.0)
    assert len(mesh.faces) == 12


def test_plc_regions_with_attributes():
    points, facets = two_boxes()
    regions = [[1, 1, 0.5, 10, -1], [1, 1, 1.5, 20, -1]]
    mesh = tetmesh.tetrahedralize(points, facets, switches="pAQ", regions=regions)
    assert mesh.tet_attributes.shape == (len(mesh.tets), 1)
    vols = signed_volumes(mesh.points, mesh.tets)
    centroid_z = mesh.points[mesh.tets].mean(axis=1)[:, 2]
    attr = mesh.tet_attributes[:, 0]
    assert set(attr.tolist()) == {10.0, 20.0}
    assert (attr[centroid_z < 1] == 10).all() and (attr[centroid_z > 1] == 20).all()
    assert vols[attr == 10].sum() == pytest.approx(4.0)
    assert vols[attr == 20].sum() == pytest.approx(4.0)
    # (r,4) regions: no volume bound column.
    mesh4 = tetmesh.tetrahedralize(points, facets, switches="pAQ", regions=[r[:4] for r in regions])
    np.testing.assert_array_equal(mesh4.tet_attributes, mesh.tet_attributes)


def test_plc_hole_removes_a_region():
    points, facets = two_boxes()
    mesh = tetmesh.tetrahedralize(points, facets, switches="pQ", holes=[[1, 1, 1.5]])
    vols = signed_volumes(mesh.points, mesh.tets)
    assert vols.sum() == pytest.approx(4.0)
    assert (mesh.points[mesh.tets].mean(axis=1)[:, 2] < 1).all()


def test_multi_polygon_facet():
    # The bottom facet carries its diagonal as a second polygon (a segment): it must be an edge.
    facets = [[[0, 1, 2, 3], [0, 2]]] + CUBE_QUADS[1:]
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, facets, switches="eQ")
    assert signed_volumes(mesh.points, mesh.tets).sum() == pytest.approx(1.0)
    # No bottom face crosses the diagonal x = y (it may be split by Steiner points).
    bottom = [f for f in mesh.faces if (mesh.points[f][:, 2] == 0).all()]
    assert len(bottom) >= 2
    for f in bottom:
        side = mesh.points[f][:, 0] - mesh.points[f][:, 1]
        assert (side >= 0).all() or (side <= 0).all(), mesh.points[f]


def test_same_input_same_output():
    pts = random_points(300, seed=3)
    a = tetmesh.tetrahedralize(pts, switches="Q")
    b = tetmesh.tetrahedralize(pts, switches="Q")
    np.testing.assert_array_equal(a.tets, b.tets)
