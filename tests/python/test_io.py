"""tetmesh.read / tetmesh.write: every format by extension, round trips exact."""
import numpy as np
import pytest

import tetmesh
from helpers import CUBE_POINTS, CUBE_QUADS, DATA, random_points, tet_rows, two_boxes

# Every format the library reads, with what the file holds.
READ_CASES = [
    ("cube.node", 8, 0),      # (points, facets)
    ("cube.poly", 8, 6),
    ("cube.smesh", 8, 6),     # its points come from cube.node beside it
    ("bar2.poly", 12, 7),
    ("cubes.off", 14, 24),
    ("tet.mesh", 4, 4),
    ("tet_ascii.ply", 4, 4),
    ("tet_le.ply", 4, 4),
    ("tet_be.ply", 4, 4),
    ("tet_ascii.stl", 4, 4),
    ("tet_binary.stl", 4, 4),
]
GMSH = DATA.parent.parent / "corpora" / "gmsh"


@pytest.mark.parametrize("name,points,facets", READ_CASES)
def test_read_every_input_format(name, points, facets):
    m = tetmesh.read(DATA / name)
    assert m.points.shape == (points, 3)
    assert len(m.facets) == facets
    for facet in m.facets:
        for polygon in facet:
            assert all(0 <= i < points for i in polygon)


@pytest.mark.parametrize("name", ["box_v22.msh", "box_v22_bin.msh", "box_v41.msh",
                                  "box_v41_bin.msh"])
def test_read_gmsh(name):
    m = tetmesh.read(GMSH / name)
    assert len(m.points) > 8 and len(m.tets) > 0 and len(m.facets) > 0
    # Same mesh in every version; ascii files round the binary files' coordinates.
    reference = tetmesh.read(GMSH / ("box_v41_bin.msh" if "bin" in name else "box_v41.msh"))
    np.testing.assert_array_equal(m.points, reference.points)
    np.testing.assert_array_equal(m.tets, reference.tets)
    assert tetmesh.check(m)["passed"]


def test_read_then_mesh_a_poly():
    plc = tetmesh.read(DATA / "bar2.poly")
    assert plc.first_number == 1 and plc.facets[2][1] == [8, 9]  # 1-based file, 0-based here
    mesh = tetmesh.tetrahedralize(plc.points, plc.facets, markers=plc.facet_markers, switches="Q")
    assert tetmesh.check(mesh, input=plc)["passed"]


def fields_equal(a, b, names):
    for name in names:
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name), err_msg=name)


def test_tetgen_mesh_round_trip(tmp_path):
    pts = random_points(50, seed=9) * 1e3 + 0.1  # doubles that are not short decimals
    mesh = tetmesh.tetrahedralize(pts, switches="nefQ")
    for ext in (".node", ".ele", ".face", ".edge", ".neigh"):
        tetmesh.write(tmp_path / ("m" + ext), mesh, first_number=1)
    assert (tmp_path / "m.ele").read_text().splitlines()[1].split()[0] == "1"
    names = ("points", "point_markers", "tets", "faces", "face_markers", "edges", "edge_markers",
             "neighbors")
    for ext in (".node", ".ele", ".neigh"):  # any part reads the whole mesh
        back = tetmesh.read(tmp_path / ("m" + ext))
        assert back.first_number == 1
        fields_equal(back, mesh, names)


def test_zero_based_files_by_default(tmp_path):
    mesh = tetmesh.tetrahedralize(random_points(10, seed=10), switches="Q")
    tetmesh.write(tmp_path / "z.ele", mesh)
    tetmesh.write(tmp_path / "z.node", mesh)
    assert (tmp_path / "z.ele").read_text().splitlines()[1].split()[0] == "0"
    back = tetmesh.read(tmp_path / "z.node")
    assert back.first_number == 0
    fields_equal(back, mesh, ("points", "tets"))


def test_markers_false_drops_columns(tmp_path):
    mesh = tetmesh.tetrahedralize(random_points(10, seed=11), switches="Q")
    tetmesh.write(tmp_path / "b.node", mesh, markers=False)
    assert tetmesh.read(tmp_path / "b.node").point_markers.size == 0


def test_plc_round_trip_poly_and_smesh(tmp_path):
    points, facets = two_boxes()
    plc = tetmesh.Mesh(points=points, facets=[[f] for f in facets],
                       facet_markers=list(range(1, len(facets) + 1)),
                       holes=[[1, 1, 1.5]], regions=[[1, 1, 0.5, 3, 0.25]])
    for ext in (".poly", ".smesh"):
        path = tmp_path / ("plc" + ext)
        tetmesh.write(path, plc)
        back = tetmesh.read(path)
        assert back.facets == plc.facets
        fields_equal(back, plc, ("points", "facet_markers", "holes", "regions"))


def test_medit_off_gmsh_vol(tmp_path):
    points, facets = two_boxes()
    mesh = tetmesh.tetrahedralize(points, facets, switches="pAQ",
                                  regions=[[1, 1, 0.5, 1, -1], [1, 1, 1.5, 2, -1]])
    tetmesh.write(tmp_path / "m.mesh", mesh)
    back = tetmesh.read(tmp_path / "m.mesh")
    fields_equal(back, mesh, ("points", "tets", "tet_attributes"))
    assert [f[0] for f in back.facets] == mesh.faces.tolist()

    tetmesh.write(tmp_path / "m.off", mesh)
    off = tetmesh.read(tmp_path / "m.off")
    np.testing.assert_array_equal(off.points, mesh.points)
    assert [f[0] for f in off.facets] == mesh.faces.tolist()

    tetmesh.write(tmp_path / "m.msh", mesh)  # gmsh 4.1, read back by the gmsh reader
    msh = tetmesh.read(tmp_path / "m.msh")
    np.testing.assert_array_equal(msh.points, mesh.points)
    np.testing.assert_array_equal(tet_rows(msh.tets, msh.tet_attributes),
                                  tet_rows(mesh.tets, mesh.tet_attributes))

    mesh.tet_volumes = np.full(len(mesh.tets), 0.5)
    tetmesh.write(tmp_path / "v.node", mesh)
    tetmesh.write(tmp_path / "v.ele", mesh)
    tetmesh.write(tmp_path / "v.vol", mesh)
    np.testing.assert_array_equal(tetmesh.read(tmp_path / "v.vol").tet_volumes, mesh.tet_volumes)


def test_write_refuses_unknown_and_read_only_formats(tmp_path):
    mesh = tetmesh.tetrahedralize(CUBE_POINTS, switches="Q")
    for name in ("m.xyz", "m.stl", "m.ply", "m"):
        with pytest.raises(tetmesh.Error) as info:
            tetmesh.write(tmp_path / name, mesh)
        assert info.value.kind == "usage"


def test_extensions_are_case_insensitive(tmp_path):
    (tmp_path / "T.STL").write_bytes((DATA / "tet_ascii.stl").read_bytes())
    assert tetmesh.read(tmp_path / "T.STL").points.shape == (4, 3)


def test_vtk_and_vtu_read_by_vtk(tmp_path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    points, facets = two_boxes()
    mesh = tetmesh.tetrahedralize(points, facets, switches="pAQ",
                                  regions=[[1, 1, 0.5, 1, -1], [1, 1, 1.5, 2, -1]])
    for ext, reader in ((".vtk", vtk.vtkUnstructuredGridReader),
                        (".vtu", vtk.vtkXMLUnstructuredGridReader)):
        path = tmp_path / ("m" + ext)
        tetmesh.write(path, mesh)
        r = reader()
        r.SetFileName(str(path))
        r.Update()
        grid = r.GetOutput()
        np.testing.assert_array_equal(vtk_to_numpy(grid.GetPoints().GetData()), mesh.points)
        cells = vtk_to_numpy(grid.GetCells().GetConnectivityArray()).reshape(-1, 4)
        np.testing.assert_array_equal(cells, mesh.tets)
        attr = vtk_to_numpy(grid.GetCellData().GetArray("region_attribute"))
        np.testing.assert_array_equal(attr, mesh.tet_attributes[:, 0])
        with pytest.raises(tetmesh.Error) as info:
            tetmesh.read(path)
        assert info.value.kind == "usage"
