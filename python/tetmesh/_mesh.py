"""The Mesh class: the library's MeshData as numpy arrays (0-based indices)."""
import numpy as np

# name -> (dtype, columns; None = 1-D, 0 = any). Empty fields are arrays with 0 rows.
_ARRAYS = {
    "points": (np.float64, 3),
    "point_attributes": (np.float64, 0),
    "point_markers": (np.int32, None),
    "tets": (np.int32, 0),
    "tet_attributes": (np.float64, 0),
    "tet_volumes": (np.float64, None),
    "neighbors": (np.int32, 4),
    "faces": (np.int32, 3),
    "face_markers": (np.int32, None),
    "edges": (np.int32, 2),
    "edge_markers": (np.int32, None),
    "holes": (np.float64, 3),
    "regions": (np.float64, 5),
    "facet_markers": (np.int32, None),
}


def _empty(dtype, cols):
    return np.zeros((0,) if cols is None else (0, cols or 0), dtype=dtype)


class Mesh:
    """A tetrahedral mesh (or a PLC read from a file), as numpy arrays.

    points (n,3) float64; point_attributes (n,a); point_markers (n,) or empty;
    tets (t,4) or (t,10) point indices, positively oriented; tet_attributes (t,k) (region
    attributes with switch A); tet_volumes (t,); neighbors (t,4): neighbour i is opposite corner
    i, -1 on the boundary (switch n); faces (f,3) boundary faces, all faces with f;
    face_markers (f,); edges (e,2) and edge_markers (e,) (switch e).
    PLC fields (from read() of .poly/.smesh/.off/...): facets (list of facets, each a list of
    polygons, each a list of point indices), facet_markers, facet_holes (None, or per facet an
    (h,3) array), holes (h,3), regions (r,5); facet_sources: where read() found each facet
    ({"file": "bar.poly", "places": (m,) line numbers (byte offsets when "bytes" is True)}, or
    None), which tetrahedralize(mesh) passes on so that its errors name file:line.
    stats: a dict of counts and the run's log lines ("log"); first_number: the numbering of the
    files the mesh came from (0 or 1), used by write().
    """

    def __init__(self, points=None, tets=None, **fields):
        fields["points"] = points
        fields["tets"] = tets
        self.stats = fields.pop("stats", None) or {}
        self.first_number = int(fields.pop("first_number", 0) or 0)
        self.facets = list(fields.pop("facets", None) or [])
        self.facet_holes = fields.pop("facet_holes", None)
        self.facet_sources = fields.pop("facet_sources", None)
        for name, (dtype, cols) in _ARRAYS.items():
            value = fields.pop(name, None)
            setattr(self, name, _empty(dtype, cols) if value is None else np.asarray(value))
        if fields:
            raise TypeError("Mesh: unknown field(s) " + ", ".join(sorted(fields)))

    @classmethod
    def _from_fields(cls, fields, stats=None):
        return cls(stats=stats, **fields)

    def _fields(self):
        d = {name: getattr(self, name) for name in _ARRAYS}
        d["facets"] = self.facets
        d["facet_holes"] = self.facet_holes
        d["facet_sources"] = self.facet_sources
        d["first_number"] = self.first_number
        return d

    def to_meshio(self):
        """This mesh as a meshio.Mesh (tetra, triangle and line cells; markers as cell data)."""
        from ._meshio import to_meshio
        return to_meshio(self)

    def __repr__(self):
        return "<tetmesh.Mesh: %d points, %d tets, %d faces, %d edges>" % (
            len(self.points), len(self.tets), len(self.faces), len(self.edges))
