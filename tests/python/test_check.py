"""tetmesh.check: tetverify::verify_mesh's report as a dict."""
import numpy as np
import pytest

import tetmesh
from helpers import CUBE_POINTS, CUBE_QUADS, DATA, random_points, two_boxes


def by_name(report):
    return {c["name"]: c for c in report["checks"]}


def test_good_delaunay_mesh_passes():
    mesh = tetmesh.tetrahedralize(random_points(80, seed=5), switches="nQ")
    report = tetmesh.check(mesh, delaunay=True)
    assert report["passed"] is True
    checks = by_name(report)
    for name in ("orientation", "face_sharing", "volume", "delaunay", "convex_hull"):
        assert name in checks and checks[name]["passed"] and checks[name]["applicable"], name
    assert checks["orientation"]["counts"]["tets"] == len(mesh.tets)
    assert set(checks["delaunay"]) >= {"name", "passed", "applicable", "note", "counts",
                                       "failures", "offenders"}


def test_flipped_tet_fails_and_is_named():
    mesh = tetmesh.tetrahedralize(random_points(40, seed=6), switches="Q")
    tets = mesh.tets.copy()
    tets[7, [0, 1]] = tets[7, [1, 0]]  # swap two corners: negative orientation
    report = tetmesh.check(mesh.points, tets)
    assert report["passed"] is False
    orientation = by_name(report)["orientation"]
    assert orientation["passed"] is False and orientation["failures"] == 1
    (offender,) = orientation["offenders"]
    assert offender["kind"] == "tet" and offender["id"] == 7
    assert offender["vertices"] == tets[7].tolist()
    assert len(offender["coordinates"]) == 12


def test_bad_indices_fail_a_check_without_crashing():
    mesh = tetmesh.tetrahedralize(random_points(20, seed=7), switches="Q")
    tets = mesh.tets.copy()
    tets[0, 2] = 1000
    report = tetmesh.check(mesh.points, tets)
    assert report["passed"] is False
    assert by_name(report)["indices"]["passed"] is False


def test_plc_mesh_against_its_input():
    points, facets = two_boxes()
    regions = [[1, 1, 0.5, 1, -1], [1, 1, 1.5, 2, -1]]
    mesh = tetmesh.tetrahedralize(points, facets, switches="pAQ", regions=regions)
    report = tetmesh.check(mesh, input=points, facets=facets, regions=regions, cdt=True,
                           check_regions=True)
    assert report["passed"] is True, report
    checks = by_name(report)
    for name in ("conformity", "constrained_delaunay", "regions"):
        assert checks[name]["applicable"] and checks[name]["passed"], name
    # The same through a Mesh as input.
    plc = tetmesh.Mesh(points=points, facets=[[f] for f in facets], regions=regions)
    assert tetmesh.check(mesh, input=plc, check_regions=True)["passed"] is True


def test_mesh_missing_a_region_fails_conformity():
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, switches="Q")
    report = tetmesh.check(mesh.points, mesh.tets[1:], input=CUBE_POINTS, facets=CUBE_QUADS)
    assert report["passed"] is False


def test_check_options_and_errors():
    mesh = tetmesh.tetrahedralize(random_points(30, seed=8), switches="Q")
    report = tetmesh.check(mesh, checks=["volume"], max_offenders=1)
    assert [c["name"] for c in report["checks"]] == ["volume"]
    with pytest.raises(TypeError, match="unknown option"):
        tetmesh.check(mesh, no_such_option=True)
    with pytest.raises(TypeError):
        tetmesh.check(mesh.points)  # tets missing
    with pytest.raises(ValueError):
        tetmesh.check(mesh.points, mesh.tets[:, :3])


def test_malformed_check_arrays_raise():
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, switches="Q")
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.check(mesh, input=CUBE_POINTS, facets=CUBE_QUADS[:5] + [[0, 1, 99]])
    assert info.value.kind == "input" and "point 99" in str(info.value)
    points = mesh.points.copy()
    points[2, 0] = np.nan
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.check(points, mesh.tets)
    assert info.value.kind == "input" and "finite" in str(info.value)
    with pytest.raises(tetmesh.Error):
        tetmesh.check(mesh, input=np.full((8, 3), np.inf), facets=CUBE_QUADS)


def test_boundary_steiner_option():
    # hole.off needs Steiner points on its boundary under plain -p, none under -pY.
    plc = tetmesh.read(DATA.parent.parent / "corpora" / "public" / "TetGenTests" / "cgal" / "hole.off")
    plain = tetmesh.tetrahedralize(plc, switches="Q")
    kept = tetmesh.tetrahedralize(plc, switches="QY")
    for mesh, passed in ((plain, False), (kept, True)):
        r = tetmesh.check(mesh, input=plc, boundary_steiner=1)
        (c,) = [c for c in r["checks"] if c["name"] == "boundary_steiner"]
        assert c["passed"] == passed and r["passed"] == passed
        assert (c["counts"]["steiner_points"] > 0) == (not passed)
    assert "boundary_steiner" not in [c["name"] for c in tetmesh.check(plain, input=plc)["checks"]]
