"""The -k (.vtk), -kk (.vtu) and -GG (gmsh 4.1 .msh) outputs of the tetmesh program, read back by
other programs: VTK's own readers, meshio, and the gmsh program. Every point must come back
bit for bit as in the .node file tetmesh writes beside it, every tet as in the .ele, markers
and region attributes as there, and the quality arrays as numpy computes them here.

Run by ctest as: /usr/bin/python3 -m pytest THIS_FILE, with TETMESH (the program) and
TETMESH_SOURCE_DIR in the environment.
"""
import os
import re
import shutil
import subprocess

import meshio
import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

TETMESH = os.environ.get("TETMESH", "")
SOURCE = os.environ.get("TETMESH_SOURCE_DIR", "")

# VTK_QUADRATIC_TETRA mid-edge nodes: edges (0,1) (1,2) (2,0) (0,3) (1,3) (2,3); gmsh's
# 10-node tet: (0,1) (1,2) (2,0) (3,0) (3,2) (3,1). tetmesh -o2 (tetgen 1.5's order):
# (2,3) (0,3) (0,1) (1,2) (1,3) (0,2). Written out independently of the C++ tables.
OURS_O2 = [(2, 3), (0, 3), (0, 1), (1, 2), (1, 3), (0, 2)]
VTK_O2 = [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]
GMSH_O2 = [(0, 1), (1, 2), (2, 0), (3, 0), (3, 2), (3, 1)]


def order_from(edges):
    """Column of our 10-node tet for each node of a tet whose mid-edge nodes follow `edges`."""
    ours = [frozenset(e) for e in OURS_O2]
    return [0, 1, 2, 3] + [4 + ours.index(frozenset(e)) for e in edges]


# --- reading tetmesh's own output ------------------------------------------------------------

def data_lines(path):
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                yield line


def read_node(path):
    lines = data_lines(path)
    n, dim, nattr, nmark = map(int, next(lines))
    assert dim == 3
    rows = [next(lines) for _ in range(n)]
    first = int(rows[0][0]) if rows else 0
    points = np.array([[float(v) for v in r[1:4]] for r in rows], dtype=np.float64)
    markers = np.array([int(r[4 + nattr]) for r in rows], dtype=np.int64) if nmark else None
    attrs = np.array([[float(v) for v in r[4:4 + nattr]] for r in rows], dtype=np.float64)
    return points, markers, first, attrs.reshape(n, nattr)


def read_ele(path, first):
    lines = data_lines(path)
    n, k, nattr = map(int, next(lines))
    rows = [next(lines) for _ in range(n)]
    tets = np.array([[int(v) - first for v in r[1:1 + k]] for r in rows], dtype=np.int64)
    attrs = np.array([[float(v) for v in r[1 + k:1 + k + nattr]] for r in rows], dtype=np.float64)
    return tets, attrs


def read_face(path, first):
    lines = data_lines(path)
    n, nmark = map(int, next(lines))
    rows = [next(lines) for _ in range(n)]
    faces = np.array([[int(v) - first for v in r[1:4]] for r in rows], dtype=np.int64)
    markers = np.array([int(r[4]) for r in rows], dtype=np.int64) if nmark else None
    return faces, markers


# --- quality, computed independently ----------------------------------------------------------

def quality(points, tets):
    """(radius-edge ratio, min dihedral angle in degrees) per tet, from the first 4 corners.
    The circumcentre solves 2 (p_i - p_0) . c = |p_i|^2 - |p_0|^2; the dihedral angle at an
    edge is the angle between the other two corners projected onto the plane normal to it."""
    p = points[tets[:, :4]]  # (n, 4, 3)
    a = p[:, 1:] - p[:, :1]
    rhs = 0.5 * np.einsum("nij,nij->ni", a, a)
    centre = np.linalg.solve(a, rhs[..., None])[..., 0]  # relative to p0
    radius = np.linalg.norm(centre, axis=1)
    edges = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    shortest = np.min([np.linalg.norm(p[:, j] - p[:, i], axis=1) for i, j in edges], axis=0)
    angles = []
    for i, j in edges:
        k, l = [c for c in range(4) if c not in (i, j)]
        e = p[:, j] - p[:, i]
        e = e / np.linalg.norm(e, axis=1)[:, None]
        u = p[:, k] - p[:, i]
        v = p[:, l] - p[:, i]
        u = u - np.einsum("ni,ni->n", u, e)[:, None] * e
        v = v - np.einsum("ni,ni->n", v, e)[:, None] * e
        cross = np.linalg.norm(np.cross(u, v), axis=1)
        angles.append(np.degrees(np.arctan2(cross, np.einsum("ni,ni->n", u, v))))
    return radius / shortest, np.min(angles, axis=0)


# --- running tetmesh --------------------------------------------------------------------------

def with_attributes(source, target):
    """`source` .node with two point attributes per point added: x + 2y and 1/3 - z."""
    points, markers, first, _ = read_node(source)
    with open(target, "w") as f:
        f.write(f"{len(points)} 3 2 0\n")
        for i, (x, y, z) in enumerate(points):
            f.write(f"{i + first} {x!r} {y!r} {z!r} {x + 2 * y!r} {1 / 3 - z!r}\n")


def run_tetmesh(workdir, switches, source_rel):
    assert TETMESH and os.path.isfile(TETMESH), "set TETMESH to the tetmesh program"
    name = os.path.basename(source_rel)
    if source_rel.startswith("attributes:"):
        name = "attributes.node"
        with_attributes(os.path.join(SOURCE, source_rel.split(":", 1)[1]), workdir / name)
    else:
        shutil.copy(os.path.join(SOURCE, source_rel), workdir / name)
    r = subprocess.run([TETMESH, "-Q" + switches, name], cwd=workdir, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    return workdir / (os.path.splitext(name)[0] + ".1")


class Case:
    """A tetmesh run and its .node/.ele/.face, the reference for the other formats."""

    def __init__(self, base, o2):
        self.base = base
        self.points, self.markers, first, self.point_attrs = read_node(f"{base}.node")
        self.tets, self.attrs = read_ele(f"{base}.ele", first)
        self.faces, self.face_markers = read_face(f"{base}.face", first)
        self.o2 = o2
        self.ratio, self.min_dihedral = quality(self.points, self.tets)


CASES = {
    # name: (switches, input)
    "points": ("k", "corpora/points/uniform_1000.node"),
    "points_o2": ("o2k", "corpora/points/uniform_1000.node"),
    "point_attributes_o2": ("o2k", "attributes:corpora/points/tiny_7.node"),
    "plc": ("pAk", "corpora/manual/bar2.poly"),
    "plc_o2": ("pAo2k", "corpora/manual/bar2.poly"),
}


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request, tmp_path_factory):
    switches, source = CASES[request.param]
    work = tmp_path_factory.mktemp(request.param)
    base = run_tetmesh(work, switches, source)       # .vtk (-k)
    run_tetmesh(work, switches + "kGG", source)       # the same mesh: .vtu (-kk), .msh (-GG)
    return Case(base, "o2" in switches)


def test_cases_cover_markers_and_regions(case):
    assert len(case.tets) > 0 and len(case.faces) > 0
    if "attributes" in str(case.base):
        assert case.point_attrs.shape == (len(case.points), 2)
    if "bar2" in str(case.base):
        assert case.attrs.shape[1] == 1 and set(case.attrs[:, 0]) == {-10.0, -20.0}
        assert set(case.face_markers) >= {-1, -2}


# --- VTK ---------------------------------------------------------------------------------------

def vtk_read(path):
    reader = (vtk.vtkXMLUnstructuredGridReader() if str(path).endswith(".vtu")
              else vtk.vtkUnstructuredGridReader())
    reader.SetFileName(str(path))
    reader.Update()
    if isinstance(reader, vtk.vtkUnstructuredGridReader):
        assert reader.IsFileUnstructuredGrid()
    else:
        assert reader.GetErrorCode() == 0
    return reader.GetOutput()


@pytest.mark.parametrize("ext", ["vtk", "vtu"])
def test_vtk_readers(case, ext):
    grid = vtk_read(f"{case.base}.{ext}")
    points = vtk_to_numpy(grid.GetPoints().GetData())
    assert points.dtype == np.float64
    assert np.array_equal(points, case.points)  # bit for bit
    n = len(case.tets)
    assert grid.GetNumberOfCells() == n
    types = np.array([grid.GetCellType(i) for i in range(n)])
    assert np.all(types == (vtk.VTK_QUADRATIC_TETRA if case.o2 else vtk.VTK_TETRA))
    cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(n, -1)
    expected = case.tets[:, order_from(VTK_O2)] if case.o2 else case.tets
    assert np.array_equal(cells, expected)
    if case.o2:  # VTK's node 4 + i is the midpoint of its edge i
        for i, (a, b) in enumerate(VTK_O2):
            mid = 0.5 * (points[cells[:, a]] + points[cells[:, b]])
            assert np.array_equal(points[cells[:, 4 + i]], mid)
    # VTK's orientation: corners 0, 1, 2 counter-clockwise seen from corner 3.
    p = points[cells[:, :4]]
    signed = np.einsum("ni,ni->n", np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), p[:, 3] - p[:, 0])
    assert np.all(signed > 0)
    if not case.o2:  # and VTK agrees (its quality filter does linear tets only)
        q = vtk.vtkMeshQuality()
        q.SetInputData(grid)
        q.SetTetQualityMeasureToVolume()
        q.Update()
        assert np.all(vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality")) > 0)
    pd, cd = grid.GetPointData(), grid.GetCellData()
    if case.markers is not None:
        marker = pd.GetArray("point_marker")
        assert marker is not None and marker.GetDataType() == vtk.VTK_INT
        assert np.array_equal(vtk_to_numpy(marker), case.markers)
    else:
        assert pd.GetArray("point_marker") is None
    if case.attrs.shape[1]:
        assert np.array_equal(vtk_to_numpy(cd.GetArray("region_attribute")), case.attrs[:, 0])
    else:
        assert cd.GetArray("region_attribute") is None
    for a in range(case.point_attrs.shape[1]):  # with -o2, interpolated at the midpoints
        name = "point_attribute" + (f"_{a + 1}" if a else "")
        assert np.array_equal(vtk_to_numpy(pd.GetArray(name)), case.point_attrs[:, a]), name
    assert pd.GetArray("point_attribute") is None or case.point_attrs.shape[1] > 0
    for name, ref in (("radius_edge_ratio", case.ratio), ("min_dihedral_angle", case.min_dihedral)):
        arr = cd.GetArray(name)
        assert arr is not None and arr.GetDataType() == vtk.VTK_DOUBLE, name
        np.testing.assert_allclose(vtk_to_numpy(arr), ref, rtol=1e-9, err_msg=name)


@pytest.mark.parametrize("ext", ["vtk", "vtu"])
def test_meshio_reads_vtk(case, ext):
    mesh = meshio.read(f"{case.base}.{ext}")
    assert np.array_equal(mesh.points, case.points)
    kind = "tetra10" if case.o2 else "tetra"
    assert [c.type for c in mesh.cells] == [kind]
    expected = case.tets[:, order_from(VTK_O2)] if case.o2 else case.tets
    assert np.array_equal(mesh.cells[0].data, expected)
    # meshio keeps legacy SCALARS as (n, 1) columns: compare the values.
    if case.markers is not None:
        assert np.array_equal(np.ravel(mesh.point_data["point_marker"]), case.markers)
    else:
        assert "point_marker" not in mesh.point_data
    if case.attrs.shape[1]:
        assert np.array_equal(np.ravel(mesh.cell_data["region_attribute"][0]), case.attrs[:, 0])
    for a in range(case.point_attrs.shape[1]):
        name = "point_attribute" + (f"_{a + 1}" if a else "")
        assert np.array_equal(np.ravel(mesh.point_data[name]), case.point_attrs[:, a]), name
    np.testing.assert_allclose(np.ravel(mesh.cell_data["radius_edge_ratio"][0]), case.ratio, rtol=1e-9)
    np.testing.assert_allclose(np.ravel(mesh.cell_data["min_dihedral_angle"][0]), case.min_dihedral,
                               rtol=1e-9)


# --- gmsh --------------------------------------------------------------------------------------

def expected_groups(values, label):
    """{physical tag: name} as docs/formats-vtk-gmsh.md specifies, and the tag of each value."""
    values = sorted(set(values))
    own = [v for v in values if v >= 1 and v == int(v)]
    nxt = int(max(own)) if own else 0
    tags = {}
    for v in values:
        if v >= 1 and v == int(v):
            tags[v] = int(v)
        else:
            nxt += 1
            tags[v] = nxt
    fmt = lambda v: repr(float(v)).removesuffix(".0") if float(v) == int(v) else repr(float(v))
    return {t: f"{label} {fmt(v)}" for v, t in tags.items()}, tags


def msh_sections(path):
    with open(path) as f:
        text = f.read()
    return dict(re.findall(r"^\$(\w+)\n(.*?)^\$End\1\n", text, re.S | re.M))


def physical_names(sections):
    out = {}
    for line in sections["PhysicalNames"].splitlines()[1:]:
        dim, tag, name = line.split(" ", 2)
        out[(int(dim), int(tag))] = name.strip('"')
    return out


def test_gmsh_loads_the_msh(case, tmp_path):
    """The gmsh program reads the file and writes it again (as its own MSH 4.1): it must report
    no error and keep every node, every element and every physical group."""
    src = f"{case.base}.msh"
    out = tmp_path / "again.msh"
    r = subprocess.run(["gmsh", "-0", "-nopopup", src, "-o", str(out), "-format", "msh41"],
                       capture_output=True, text=True, timeout=120)
    log = r.stdout + r.stderr
    assert r.returncode == 0, log
    assert "Error" not in log, log
    nodes = len(case.points)
    elements = len(case.tets) + len(case.faces)
    assert re.search(rf"Info +: {nodes} nodes\n", log), log
    assert re.search(rf"Info +: {elements} elements\n", log), log
    ours, theirs = msh_sections(src), msh_sections(out)
    assert physical_names(theirs) == physical_names(ours)
    assert int(theirs["Nodes"].split()[1]) == nodes
    assert int(theirs["Elements"].split()[1]) == elements


def test_gmsh_physical_groups(case):
    names = physical_names(msh_sections(f"{case.base}.msh"))
    if case.attrs.shape[1]:
        want3, _ = expected_groups(case.attrs[:, 0], "region")
    else:
        want3 = {1: "volume"}
    want2, _ = expected_groups(case.face_markers, "marker")
    assert names == {**{(2, t): n for t, n in want2.items()}, **{(3, t): n for t, n in want3.items()}}


def test_meshio_reads_msh(case):
    mesh = meshio.read(f"{case.base}.msh")
    assert np.array_equal(mesh.points, case.points)
    kind = "tetra10" if case.o2 else "tetra"
    # meshio hands back its own (VTK's) 10-node order.
    tets = np.concatenate([c.data for c in mesh.cells if c.type == kind])
    faces = np.concatenate([c.data for c in mesh.cells if c.type == "triangle"])
    phys3 = np.concatenate([d for c, d in zip(mesh.cells, mesh.cell_data["gmsh:physical"])
                            if c.type == kind])
    phys2 = np.concatenate([d for c, d in zip(mesh.cells, mesh.cell_data["gmsh:physical"])
                            if c.type == "triangle"])
    expected = case.tets[:, order_from(VTK_O2)] if case.o2 else case.tets
    # Elements come grouped by entity; the gmsh element tag of tet t is t + 1.
    key = lambda a: [tuple(r) for r in a]
    assert sorted(key(tets)) == sorted(key(expected))
    assert sorted(key(faces)) == sorted(key(case.faces))
    _, face_tag = expected_groups(case.face_markers, "marker")
    want = {tuple(f): face_tag[m] for f, m in zip(case.faces, case.face_markers)}
    assert all(want[tuple(f)] == p for f, p in zip(faces, phys2))
    if case.attrs.shape[1]:
        _, region_tag = expected_groups(case.attrs[:, 0], "region")
        want = {tuple(t): region_tag[a] for t, a in zip(expected, case.attrs[:, 0])}
        assert all(want[tuple(t)] == p for t, p in zip(tets, phys3))
    else:
        assert np.all(phys3 == 1)


def test_gmsh_element_types_and_node_order(case):
    """The raw file lists tets of type 4, or 11 in gmsh's own node order (meshio above undoes
    it): node 4 + i of each 10-node tet is the midpoint of gmsh's edge i. Triangles: type 2."""
    body = msh_sections(f"{case.base}.msh")["Elements"].splitlines()
    tets, types = [], {}
    i = 1
    while i < len(body):
        dim, _, etype, count = map(int, body[i].split())
        types.setdefault(dim, set()).add(etype)
        rows = body[i + 1:i + 1 + count]
        if dim == 3:
            tets += [[int(v) - 1 for v in r.split()[1:]] for r in rows]
        i += 1 + count
    assert types == {2: {2}, 3: {11 if case.o2 else 4}}
    tets = np.array(tets)
    assert tets.shape == case.tets.shape
    if case.o2:
        for j, (a, b) in enumerate(GMSH_O2):
            mid = 0.5 * (case.points[tets[:, a]] + case.points[tets[:, b]])
            assert np.array_equal(case.points[tets[:, 4 + j]], mid)
