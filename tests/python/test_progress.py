"""progress= callbacks, cancelling (kind "cancelled"), and exceptions raised inside them."""
import numpy as np
import pytest

import tetmesh
from helpers import CUBE_POINTS, CUBE_QUADS, random_points


def test_progress_reports_phases_in_order():
    calls = []
    tetmesh.tetrahedralize(np.vstack([CUBE_POINTS, 0.1 + 0.8 * random_points(500, seed=16)]),
                           CUBE_QUADS, switches="Q",
                           progress=lambda phase, fraction: calls.append((phase, fraction)))
    phases = [p for i, (p, _) in enumerate(calls) if i == 0 or calls[i - 1][0] != p]
    # Facets make it a PLC run: its checks come first, then the recovery phases.
    assert phases == ["plc", "delaunay", "segments", "facets", "regions", "output"]
    assert all(0.0 <= f <= 1.0 for _, f in calls)
    assert len(phases) == len(set(phases))  # each phase once, in one block


def test_returning_false_cancels():
    with pytest.raises(tetmesh.Error) as info:
        tetmesh.tetrahedralize(random_points(2000, seed=17), progress=lambda phase, f: False)
    assert info.value.kind == "cancelled"


def test_exception_in_progress_propagates():
    class Stop(Exception):
        pass

    def progress(phase, fraction):
        if fraction > 0:
            raise Stop(phase)

    with pytest.raises(Stop):
        tetmesh.tetrahedralize(random_points(2000, seed=18), progress=progress)


def test_progress_must_return_a_bool():
    with pytest.raises(TypeError, match="progress"):
        tetmesh.tetrahedralize(random_points(100, seed=19), progress=lambda phase, f: "yes")


def test_run_after_cancel_is_unaffected():
    pts = random_points(300, seed=20)
    with pytest.raises(tetmesh.Error):
        tetmesh.tetrahedralize(pts, progress=lambda phase, f: False)
    plain = tetmesh.tetrahedralize(pts, switches="Q")
    watched = tetmesh.tetrahedralize(pts, switches="Q", progress=lambda *a: True)
    np.testing.assert_array_equal(plain.tets, watched.tets)


def test_ctrl_c_stops_a_run():
    import _thread

    seen = []

    def progress(phase, fraction):
        seen.append((phase, fraction))
        if len(seen) == 3:
            _thread.interrupt_main()  # as if Ctrl-C were pressed during the run

    with pytest.raises(KeyboardInterrupt):
        tetmesh.tetrahedralize(random_points(100000, seed=21), switches="Q", progress=progress)
    # The library's next progress report delivered it and the run stopped there.
    assert len(seen) == 3, seen


def test_ctrl_c_without_progress_callback():
    import _thread
    import threading
    import time

    pts = random_points(300000, seed=25)
    start = time.monotonic()
    tetmesh.tetrahedralize(pts, switches="Q")
    full = time.monotonic() - start
    timer = threading.Timer(0.1 * full, _thread.interrupt_main)
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        tetmesh.tetrahedralize(pts, switches="Q")
    stopped = time.monotonic() - start
    timer.join()
    # Stopped at a progress report soon after the signal, not at the end of the run (Python
    # alone would only see the signal once the extension call returns).
    assert stopped < 0.6 * full, (stopped, full)
