"""Inputs shared by the Python module's tests (imported, so a missing numpy fails them)."""
import os
from pathlib import Path

import numpy as np

SOURCE_DIR = Path(__file__).resolve().parents[2]
DATA = SOURCE_DIR / "tests" / "data"

CUBE_POINTS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0],
                        [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]], dtype=float)
# Quadrilateral faces of the unit cube, outward or not (PLC facets need no orientation).
CUBE_QUADS = [[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]


def cube_triangles():
    """The cube's surface as 12 triangles (an (m,3) integer array)."""
    return np.array([t for q in CUBE_QUADS for t in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])])


def two_boxes():
    """A 2x2x2 box split at z=1 by an internal facet into two regions: (points, facets)."""
    pts = [[x, y, z] for z in (0, 1, 2) for y in (0, 2) for x in (0, 2)]
    p = np.array(pts, dtype=float)  # index = 4*layer + 2*y + x
    def quad(a, b, c, d):
        return [a, b, d, c]
    facets = [quad(0, 1, 2, 3), quad(8, 9, 10, 11), quad(4, 5, 6, 7)]  # bottom, top, middle
    for lo, hi in ((0, 4), (4, 8)):
        facets += [[lo + 0, lo + 1, hi + 1, hi + 0], [lo + 2, lo + 3, hi + 3, hi + 2],
                   [lo + 0, lo + 2, hi + 2, hi + 0], [lo + 1, lo + 3, hi + 3, hi + 1]]
    return p, facets


def random_points(n, seed):
    return np.random.default_rng(seed).random((n, 3))


def signed_volumes(points, tets):
    a, b, c, d = (points[tets[:, i]] for i in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0


def module_is_from_build():
    """The tetmesh imported is the one ctest built (PYTHONPATH), not some other install."""
    import tetmesh
    built = os.environ.get("TETMESH_PYTHON_DIR")
    assert built, "TETMESH_PYTHON_DIR is not set (run the tests through ctest)"
    return Path(tetmesh.__file__).resolve().is_relative_to(Path(built).resolve())


def tet_rows(tets, attributes=None):
    """Tets (with their attributes) as sorted rows: gmsh files group tets by region."""
    rows = np.asarray(tets, dtype=float)
    if attributes is not None:
        rows = np.hstack([rows, np.asarray(attributes, dtype=float).reshape(len(rows), -1)])
    return rows[np.lexsort(rows.T[::-1])]
