"""Errors: tetmesh.Error with kind, MemoryError, and no crash on malformed arrays."""
import numpy as np
import pytest

import tetmesh
from tetmesh import _tetmesh
from helpers import CUBE_POINTS, CUBE_QUADS, random_points


def test_error_is_a_runtime_error_with_kind():
    assert issubclass(tetmesh.Error, RuntimeError)
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(random_points(10, seed=1), switches="pq#")
    assert info.value.kind == "usage"
    assert info.value.message == str(info.value) and "#" in str(info.value)


@pytest.mark.parametrize("kind", ["usage", "io", "input", "infeasible", "not implemented",
                                  "cancelled", "internal"])
def test_every_kind_translates(kind):
    # The library raises each kind in its own situations; this hook throws one directly so
    # that the translation of every kind, cancelled included, is checked.
    with pytest.raises(tetmesh.Error) as info:
        _tetmesh._throw_for_test(kind)
    assert info.value.kind == kind and "test message" in str(info.value)


def test_bad_alloc_is_memory_error():
    with pytest.raises(MemoryError):
        _tetmesh._throw_for_test("bad_alloc")


def test_not_implemented_switch():
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(random_points(10, seed=1), switches="r")
    assert info.value.kind in ("not implemented", "input", "usage")


def test_too_few_points_is_input_error():
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize([[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    assert info.value.kind in ("input", "infeasible")


def test_nan_coordinate_point_set():
    pts = random_points(10, seed=4)
    pts[3, 1] = np.nan
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(pts)
    assert info.value.kind == "input" and "finite" in str(info.value)


def test_nan_coordinate_plc():
    pts = CUBE_POINTS.copy()
    pts[6, 2] = np.inf
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(pts, CUBE_QUADS)
    assert info.value.kind == "input"


@pytest.mark.parametrize("bad", [[[0, 1, 2, 99]], [[0, 1, -1]], [[0, 1, 2**31 - 1]]])
def test_facet_index_out_of_range(bad):
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS[:5] + bad)
    assert info.value.kind == "input"


def test_index_beyond_32_bits():
    with pytest.raises(ValueError, match="32-bit"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS[:5] + [[0, 1, 2**40]])


def test_intersecting_plc_is_infeasible():
    # Two unit cubes overlapping by half: their surfaces cross.
    pts = np.vstack([CUBE_POINTS, CUBE_POINTS + 0.5])
    facets = CUBE_QUADS + [[i + 8 for i in q] for q in CUBE_QUADS]
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(pts, facets, switches="Q")
    assert info.value.kind == "infeasible" and "intersect" in str(info.value)


@pytest.mark.parametrize("points", [np.zeros((5, 2)), np.zeros(12), np.zeros((2, 3, 3))])
def test_bad_point_shapes(points):
    with pytest.raises(ValueError, match="points"):
        tetmesh.tetrahedralize(points)


def test_bad_types():
    with pytest.raises(TypeError):
        tetmesh.tetrahedralize("not points")
    with pytest.raises(TypeError, match="integers"):
        tetmesh.tetrahedralize(CUBE_POINTS, np.zeros((12, 3)))  # float facets
    with pytest.raises(TypeError):
        tetmesh.tetrahedralize(CUBE_POINTS, [["a", "b", "c"]])
    with pytest.raises(TypeError):
        tetmesh.tetrahedralize(CUBE_POINTS, [object()])


def test_bad_plc_arrays():
    with pytest.raises(ValueError, match="markers"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, markers=[1, 2])
    with pytest.raises(ValueError, match="regions"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, regions=[[0.5, 0.5, 0.5]])
    with pytest.raises(ValueError, match="holes"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS, holes=[[0.5, 0.5]])
    with pytest.raises(ValueError, match="no polygons"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS + [[]])
    with pytest.raises(ValueError, match="no corners"):
        tetmesh.tetrahedralize(CUBE_POINTS, CUBE_QUADS + [[[0, 1, 2], []]])


def test_empty_input():
    with pytest.raises(tetmesh.Error):
        tetmesh.tetrahedralize(np.zeros((0, 3)))


def test_read_missing_file_and_unknown_extension(tmp_path):
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.read(tmp_path / "missing.node")
    assert info.value.kind == "io"
    (tmp_path / "x.xyz").write_text("1 2 3\n")
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.read(tmp_path / "x.xyz")
    assert info.value.kind == "usage" and ".node" in str(info.value)


def test_read_malformed_file(tmp_path):
    path = tmp_path / "bad.node"
    path.write_text("4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 nan\n")
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.read(path)
    assert info.value.kind == "input" and "bad.node:" in str(info.value)
