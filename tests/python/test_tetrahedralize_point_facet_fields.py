"""tetrahedralize(..., facet_holes=, point_markers=, point_attributes=): the .poly fields that
Mesh/read/write carry, given as numpy arrays, reach the run, and malformed ones are refused."""
import numpy as np
import pytest

import tetmesh
from helpers import CUBE_POINTS, CUBE_QUADS, random_points, signed_volumes

# A unit box with a 0.5 x 0.5 x 0.5 chimney on its top: the box's top facet is the outer square
# with the chimney's foot as a second polygon. With a facet hole in the foot, box and chimney
# are one region with no face between them; without it, the foot is a facet of its own.
CHIMNEY_POINTS = np.vstack([
    CUBE_POINTS,
    [[0.25, 0.25, 1], [0.75, 0.25, 1], [0.75, 0.75, 1], [0.25, 0.75, 1]],
    [[0.25, 0.25, 1.5], [0.75, 0.25, 1.5], [0.75, 0.75, 1.5], [0.25, 0.75, 1.5]],
])
CHIMNEY_FACETS = [
    [[0, 1, 2, 3]], [[0, 1, 5, 4]], [[1, 2, 6, 5]], [[2, 3, 7, 6]], [[3, 0, 4, 7]],
    [[4, 5, 6, 7], [8, 9, 10, 11]],  # the box's top, around the chimney's foot
    [[8, 9, 13, 12]], [[9, 10, 14, 13]], [[10, 11, 15, 14]], [[11, 8, 12, 15]],
    [[12, 13, 14, 15]],
]
TOP = 5


def foot_faces(mesh):
    """Faces lying inside the chimney's foot (z = 1, 0.25 < x, y < 0.75)."""
    p = mesh.points[mesh.faces]  # (f, 3, 3)
    flat = (p[:, :, 2] == 1).all(axis=1)
    c = p.mean(axis=1)
    inside = (c[:, 0] > 0.25) & (c[:, 0] < 0.75) & (c[:, 1] > 0.25) & (c[:, 1] < 0.75)
    return mesh.faces[flat & inside]


def chimney_holes():
    holes = [None] * len(CHIMNEY_FACETS)
    holes[TOP] = np.array([[0.5, 0.5, 1.0]])
    return holes


def test_facet_hole_cuts_the_facet():
    with_hole = tetmesh.tetrahedralize(CHIMNEY_POINTS, CHIMNEY_FACETS, switches="pAAQ",
                                       facet_holes=chimney_holes())
    without = tetmesh.tetrahedralize(CHIMNEY_POINTS, CHIMNEY_FACETS, switches="pAAQ")
    for mesh in (with_hole, without):
        assert signed_volumes(mesh.points, mesh.tets).sum() == pytest.approx(1.125)
    assert len(foot_faces(with_hole)) == 0
    assert len(foot_faces(without)) > 0
    # -AA numbers regions: the foot facet splits box and chimney in two, the hole joins them.
    assert len(np.unique(without.tet_attributes)) == 2
    assert len(np.unique(with_hole.tet_attributes)) == 1


def test_facet_holes_with_a_triangle_array_and_lists():
    # Entries may be lists; an (m,k) facets array counts m facets.
    holes = [None] * len(CHIMNEY_FACETS)
    holes[TOP] = [[0.5, 0.5, 1.0]]
    mesh = tetmesh.tetrahedralize(CHIMNEY_POINTS.tolist(), CHIMNEY_FACETS, facet_holes=holes,
                                  switches="Q")
    assert len(foot_faces(mesh)) == 0
    quads = np.array(CUBE_QUADS)
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, quads, facet_holes=[None] * 6, switches="Q")
    assert signed_volumes(mesh.points, mesh.tets).sum() == pytest.approx(1.0)


def test_point_markers_reach_the_output():
    points = np.vstack([CUBE_POINTS, [[0.5, 0.5, 0.5]]])
    given = np.array([10, 11, 12, 13, 14, 15, 16, 17, 99])
    plc = tetmesh.tetrahedralize(points, CUBE_QUADS, point_markers=given, switches="Q")
    np.testing.assert_array_equal(plc.point_markers[:9], given)
    delaunay = tetmesh.tetrahedralize(points, point_markers=given.tolist(), switches="Q")
    np.testing.assert_array_equal(delaunay.point_markers, given)
    # A zero marker is the run's: 1 on the boundary, 0 inside.
    zeros = tetmesh.tetrahedralize(points, point_markers=np.zeros(9, dtype=np.int64), switches="Q")
    np.testing.assert_array_equal(zeros.point_markers, [1] * 8 + [0])


def test_point_attributes_reach_the_output():
    pts = random_points(50, seed=4)
    attrs = np.column_stack([pts.sum(axis=1), np.arange(50)])
    mesh = tetmesh.tetrahedralize(pts, point_attributes=attrs, switches="Q")
    assert mesh.point_attributes.shape == (50, 2)
    np.testing.assert_array_equal(mesh.point_attributes, attrs)
    # A PLC: the input points keep theirs; a Steiner point would get interpolated values.
    one = np.arange(8, dtype=float).reshape(8, 1)
    plc = tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, point_attributes=one, switches="Q")
    np.testing.assert_array_equal(plc.point_attributes[:8], one)
    # A 1-D array is one attribute per point.
    flat = tetmesh.tetrahedralize(pts, point_attributes=np.arange(50.0), switches="Q")
    assert flat.point_attributes.shape == (50, 1)


def test_malformed_fields_are_value_errors():
    pts = random_points(20, seed=5)
    with pytest.raises(ValueError, match=r"point_markers: expected one per point \(20\), got 3"):
        tetmesh.tetrahedralize(pts, point_markers=[1, 2, 3])
    with pytest.raises(ValueError, match=r"point_markers: expected shape \(n,\)"):
        tetmesh.tetrahedralize(pts, point_markers=np.zeros((20, 2), dtype=int))
    with pytest.raises(TypeError, match="point_markers: expected integers"):
        tetmesh.tetrahedralize(pts, point_markers=np.zeros(20))
    with pytest.raises(ValueError,
                       match=r"point_attributes: expected one row per point \(20\), got 19"):
        tetmesh.tetrahedralize(pts, point_attributes=np.zeros((19, 2)))
    with pytest.raises(ValueError, match="point_attributes: expected shape"):
        tetmesh.tetrahedralize(pts, point_attributes=np.zeros((20, 2, 1)))
    with pytest.raises(ValueError, match="facet_holes: give facets too"):
        tetmesh.tetrahedralize(pts, facet_holes=[None])
    with pytest.raises(ValueError, match=r"facet_holes: expected one entry .* per facet \(6\), "
                                         r"got 2"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, facet_holes=[None, None])
    bad = [None] * 6
    bad[2] = [0.5, 0.5]
    with pytest.raises(ValueError, match=r"facet_holes\[2\]: expected shape \(n,3\)"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, facet_holes=bad)
    with pytest.raises(TypeError, match="facet_holes: expected a list"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, facet_holes=5)


def test_a_poly_read_back_passes_on_whole(tmp_path):
    # write/read carry these fields; tetrahedralize takes them from the Mesh read.
    n = len(CHIMNEY_POINTS)
    plc = tetmesh.Mesh(CHIMNEY_POINTS, facets=CHIMNEY_FACETS, facet_holes=chimney_holes(),
                       point_markers=np.arange(1, n + 1), point_attributes=np.ones((n, 1)))
    tetmesh.write(tmp_path / "chimney.poly", plc)
    tetmesh.write(tmp_path / "chimney.node", plc)
    m = tetmesh.read(tmp_path / "chimney.poly")
    mesh = tetmesh.tetrahedralize(m.points, m.facets, markers=m.facet_markers,
                                  facet_holes=m.facet_holes, holes=m.holes, regions=m.regions,
                                  point_markers=m.point_markers,
                                  point_attributes=m.point_attributes, switches="Q")
    direct = tetmesh.tetrahedralize(CHIMNEY_POINTS, CHIMNEY_FACETS, facet_holes=chimney_holes(),
                                    point_markers=np.arange(1, n + 1),
                                    point_attributes=np.ones((n, 1)), switches="Q")
    assert len(foot_faces(mesh)) == 0
    np.testing.assert_array_equal(mesh.points, direct.points)
    np.testing.assert_array_equal(mesh.tets, direct.tets)
    np.testing.assert_array_equal(mesh.point_markers, direct.point_markers)
    np.testing.assert_array_equal(mesh.point_attributes, direct.point_attributes)
