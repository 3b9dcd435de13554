"""Conversion to and from meshio (https://github.com/nschloe/meshio), imported only when used."""
import numpy as np

from ._mesh import Mesh

# Cell and point data names this module writes and reads back first.
_TET_ATTRIBUTE = "tetmesh:tet_attribute"
_FACE_MARKER = "tetmesh:face_marker"
_EDGE_MARKER = "tetmesh:edge_marker"
_POINT_MARKER = "tetmesh:point_marker"
_POINT_ATTRIBUTE = "tetmesh:point_attribute"
# 10-node tets: tetmesh (-o2, Debian tetgen 1.5's order) lists the midpoints of the edges
# (2,3) (0,3) (0,1) (1,2) (1,3) (0,2) after the corners; meshio's tetra10 (VTK's
# QUADRATIC_TETRA) those of (0,1) (1,2) (2,0) (0,3) (1,3) (2,3). TO_MESHIO[i] is the position in
# our tet of meshio's node i; FROM_MESHIO its inverse.
_OURS_O2 = [(2, 3), (0, 3), (0, 1), (1, 2), (1, 3), (0, 2)]
_MESHIO_O2 = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]
TO_MESHIO = [0, 1, 2, 3] + [4 + [set(e) for e in _OURS_O2].index(set(e)) for e in _MESHIO_O2]
FROM_MESHIO = [TO_MESHIO.index(i) for i in range(10)]
# Markers other tools write (Medit references, Gmsh physical groups), read when ours are absent.
_FOREIGN_MARKERS = ("medit:ref", "gmsh:physical", "cell_tags")


def to_meshio(mesh):
    import meshio

    blocks = []  # (cell type, cells, {data name: per-cell values})
    if len(mesh.tets):
        data = {}
        if mesh.tet_attributes.size:
            data[_TET_ATTRIBUTE] = mesh.tet_attributes
        if mesh.tets.shape[1] == 10:
            blocks.append(("tetra10", mesh.tets[:, TO_MESHIO], data))
        else:
            blocks.append(("tetra", mesh.tets, data))
    if len(mesh.faces):
        data = {_FACE_MARKER: mesh.face_markers} if len(mesh.face_markers) else {}
        blocks.append(("triangle", mesh.faces, data))
    if len(mesh.edges):
        data = {_EDGE_MARKER: mesh.edge_markers} if len(mesh.edge_markers) else {}
        blocks.append(("line", mesh.edges, data))
    # meshio wants every cell data name on every block: blocks without it get zeros.
    names = sorted({name for _, _, data in blocks for name in data})
    cell_data = {}
    for name in names:
        width = next(data[name].shape[1:] for _, _, data in blocks if name in data)
        cell_data[name] = [data.get(name, np.zeros((len(cells),) + width, dtype=np.float64
                                                   if name == _TET_ATTRIBUTE else np.int32))
                           for _, cells, data in blocks]
    point_data = {}
    if len(mesh.point_markers):
        point_data[_POINT_MARKER] = mesh.point_markers
    if mesh.point_attributes.size:
        point_data[_POINT_ATTRIBUTE] = mesh.point_attributes
    return meshio.Mesh(mesh.points, [(kind, cells) for kind, cells, _ in blocks],
                       point_data=point_data, cell_data=cell_data)


def _block_data(m, index, names):
    for name in names:
        if name in m.cell_data:
            return np.asarray(m.cell_data[name][index])
    return None


def from_meshio(m):
    """A Mesh from a meshio.Mesh: tetra (or tetra10) cells become tets, triangle cells faces,
    line cells edges; markers and attributes from to_meshio's data names (else medit:ref /
    gmsh:physical). Several blocks of one type are concatenated in order."""
    parts = {"tetra": [], "tetra10": [], "triangle": [], "line": []}
    data = {"tetra": [], "tetra10": [], "triangle": [], "line": []}
    wanted = {"tetra": (_TET_ATTRIBUTE,) + _FOREIGN_MARKERS,
              "tetra10": (_TET_ATTRIBUTE,) + _FOREIGN_MARKERS,
              "triangle": (_FACE_MARKER,) + _FOREIGN_MARKERS,
              "line": (_EDGE_MARKER,) + _FOREIGN_MARKERS}
    for index, block in enumerate(m.cells):
        if block.type in parts:
            parts[block.type].append(np.asarray(block.data, dtype=np.int64))
            data[block.type].append(_block_data(m, index, wanted[block.type]))

    def joined(kind, cols):
        return (np.concatenate(parts[kind]).astype(np.int32) if parts[kind]
                else np.zeros((0, cols), dtype=np.int32))

    def joined_data(kind, dtype):
        values = data[kind]
        if not values or any(v is None for v in values):
            return None
        return np.concatenate(values).astype(dtype)

    if parts["tetra"] and parts["tetra10"]:
        raise ValueError("from_meshio: a mesh with both tetra and tetra10 cells")
    tet_kind = "tetra10" if parts["tetra10"] else "tetra"
    tets = joined("tetra", 4) if tet_kind == "tetra" else joined("tetra10", 10)[:, FROM_MESHIO]
    tet_attributes = joined_data(tet_kind, np.float64)
    if tet_attributes is not None and tet_attributes.ndim == 1:
        tet_attributes = tet_attributes.reshape(-1, 1)
    point_markers = m.point_data.get(_POINT_MARKER, m.point_data.get("medit:ref"))
    point_attributes = m.point_data.get(_POINT_ATTRIBUTE)
    if point_attributes is not None and np.ndim(point_attributes) == 1:
        point_attributes = np.reshape(point_attributes, (-1, 1))
    return Mesh(
        points=np.asarray(m.points, dtype=np.float64)[:, :3],
        tets=tets, tet_attributes=tet_attributes,
        faces=joined("triangle", 3), face_markers=joined_data("triangle", np.int32),
        edges=joined("line", 2), edge_markers=joined_data("line", np.int32),
        point_markers=None if point_markers is None else np.asarray(point_markers, np.int32),
        point_attributes=point_attributes)
