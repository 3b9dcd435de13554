"""read() keeps where each facet was read, and tetrahedralize(read(f)) names it in errors."""
import subprocess
import os

import pytest

import tetmesh

CUBE = ["8 3 0 0"] + ["%d %d %d %d" % (i + 1, i & 1, (i >> 1) & 1, i >> 2) for i in range(8)] + [
    "6 0",
    "1", "4 1 2 4 3",
    "1", "4 5 6 8 7",
    "1", "4 1 2 6 5",
    "1", "4 3 4 8 6",   # lines 17-18: facet 4, not planar (6 is not on y = 1)
    "1", "4 1 3 7 5",
    "1", "4 2 4 8 6",
    "0", "0",
]
BAD_LINE = 17  # the record of facet 4 (its "1" line), lines numbered from 1


def write_cube(path):
    path.write_text("\n".join(CUBE) + "\n")
    return path


def test_read_records_the_line_of_each_facet(tmp_path):
    m = tetmesh.read(write_cube(tmp_path / "cube.poly"))
    assert m.facet_sources["file"].endswith("cube.poly")
    assert not m.facet_sources["bytes"]
    assert list(m.facet_sources["places"]) == [11 + 2 * f for f in range(6)]


def test_error_of_tetrahedralize_read_names_file_and_line(tmp_path):
    path = write_cube(tmp_path / "cube.poly")
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(tetmesh.read(path))
    message = str(info.value)
    assert info.value.kind == "input"
    assert "cube.poly:%d:" % BAD_LINE in message and "facet 4" in message, message
    # The same words as the tetmesh program's.
    run = subprocess.run([os.environ["TETMESH"], "-pQ", str(path)], capture_output=True, text=True)
    assert run.returncode == 3 and message in run.stderr, run.stderr


def test_facets_built_in_python_have_no_place(tmp_path):
    m = tetmesh.read(write_cube(tmp_path / "cube.poly"))
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(m.points, m.facets)  # the arrays alone: no sources
    assert "cube.poly" not in str(info.value) and "facet 3" in str(info.value)


def test_a_mesh_passes_on_whole(tmp_path):
    m = tetmesh.read(write_cube(tmp_path / "cube.poly"))
    m.facets[3] = [[2, 3, 7, 6]]  # planar again
    out = tetmesh.tetrahedralize(m, switches="Q")
    assert len(out.tets) > 0 and out.first_number == 1  # the file's numbering, like the CLI
    assert sorted(set(out.face_markers)) == [1]
