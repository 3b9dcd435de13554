"""tetmesh: tetrahedral meshing (TetGen 1.4 switches) from Python.

    import numpy as np, tetmesh
    mesh = tetmesh.tetrahedralize(np.random.rand(100, 3))
    mesh.tets            # (t, 4) point indices, 0-based
    tetmesh.check(mesh)  # exact verification report (CGAL)

See docs/python.md for the whole API.
"""
from ._tetmesh import Error, __version__
from ._mesh import Mesh
from ._api import tetrahedralize, check, read, write
from ._meshio import from_meshio

__all__ = ["Error", "Mesh", "tetrahedralize", "check", "read", "write", "from_meshio",
           "__version__"]
