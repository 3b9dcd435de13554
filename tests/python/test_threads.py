"""Two Python threads meshing at once (the GIL is released) give the sequential results."""
import threading

import numpy as np

import tetmesh
from helpers import CUBE_POINTS, CUBE_QUADS, random_points


def run_a():
    return tetmesh.tetrahedralize(random_points(20000, seed=13), switches="nQ")


def run_b():
    # A PLC: the unit cube with loose points inside, which -p inserts into the volume.
    points = np.vstack([CUBE_POINTS, 0.05 + 0.9 * random_points(10000, seed=14)])
    return tetmesh.tetrahedralize(points, CUBE_QUADS, switches="fQ")


def arrays(mesh):
    return [mesh.points, mesh.tets, mesh.faces, mesh.face_markers, mesh.neighbors]


def test_parallel_equals_sequential():
    sequential = [run_a(), run_b()]
    results = [None, None]
    def work(i, fn):
        results[i] = fn()
    threads = [threading.Thread(target=work, args=(0, run_a)),
               threading.Thread(target=work, args=(1, run_b))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for seq, par in zip(sequential, results):
        assert par is not None
        for x, y in zip(arrays(seq), arrays(par)):
            np.testing.assert_array_equal(x, y)


def test_gil_is_released_while_meshing():
    # While a long mesh runs in another thread, this thread keeps running Python code.
    done = threading.Event()
    ticks = 0
    def mesh():
        tetmesh.tetrahedralize(random_points(60000, seed=15), switches="Q")
        done.set()
    t = threading.Thread(target=mesh)
    t.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    t.join()
    assert ticks > 10


def test_parallel_checks_equal_sequential():
    meshes = [tetmesh.tetrahedralize(random_points(3000, seed=s), switches="nQ") for s in (23, 24)]
    bad = meshes[1].tets.copy()
    bad[5, [0, 1]] = bad[5, [1, 0]]
    jobs = [lambda: tetmesh.check(meshes[0], delaunay=True),
            lambda: tetmesh.check(meshes[1].points, bad, delaunay=True)]
    def strip(report):  # timings differ from run to run
        return [{k: v for k, v in c.items() if k != "seconds"} for c in report["checks"]]
    sequential = [strip(job()) for job in jobs]
    results = [None, None]
    threads = [threading.Thread(target=lambda i=i: results.__setitem__(i, strip(jobs[i]())))
               for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == sequential
    assert not all(c["passed"] for c in results[1])
