"""tetrahedralize, check, read, write: thin wrappers over the C++ extension."""
import numpy as np

from . import _tetmesh
from ._mesh import Mesh


def _facet_fields(facets, markers):
    """facets as the extension takes them: an (m,k) integer array goes as 'triangles'."""
    fields = {}
    if facets is not None:
        try:
            array = np.asarray(facets)
        except ValueError:  # ragged: polygons of different lengths
            array = None
        if array is not None and array.ndim == 2 and array.dtype.kind in "iu":
            fields["triangles"] = array
        else:
            fields["facets"] = facets
    if markers is not None:
        fields["facet_markers"] = markers
    return fields


def tetrahedralize(points, facets=None, *, switches="", holes=None, regions=None, markers=None,
                   facet_holes=None, point_markers=None, point_attributes=None, progress=None):
    """Tetrahedralizes points (Delaunay) or a PLC, as `tetmesh -<switches>` would.

    points   (n,3) coordinates, or a Mesh (e.g. read("x.poly")): its points, facets,
             markers, facet holes, holes, regions, point markers and attributes are the input
             (arguments given here replace them), with its numbering and facet_sources, so
             that errors name facets as the file does ("x.poly:23: facet 5 ...") and the
             result's first_number is the file's, as with the tetmesh program.
    facets   None for a point set; else an (m,3) (or (m,k)) integer array of polygons, or a list
             whose items are polygons (lists of point indices) or lists of polygons
             (multi-polygon facets). Indices are 0-based. Giving facets implies switch p.
    switches TetGen switch string, e.g. "pq1.414a0.1", "pA", "nfe" (leading '-' optional).
    holes    (h,3) hole points; regions (r,5) x,y,z,attribute,max_volume or (r,4).
    markers  one boundary marker per facet (they become face_markers).
    facet_holes  one entry per facet: None, or an (h,3) array of points in the facet's plane
             whose enclosed polygon region is cut out of it (.poly facet holes).
    point_markers  (n,) one integer per point, kept in the output's point_markers (0: let
             the run mark it, 1 on the boundary).
    point_attributes  (n,a) (or (n,) for one) values per point, kept in the output (Steiner
             points get interpolated ones).
    progress None, or progress(phase, fraction) called during the run (phases "plc" for
             PLCs, "delaunay", then for PLCs "segments", "facets", "regions", then "output";
             fraction in [0, 1]); returning False
             cancels it with tetmesh.Error(kind "cancelled"), an exception it raises stops the
             run and propagates. Ctrl-C (KeyboardInterrupt) stops a run too.
    Returns a Mesh; its stats hold counts and the log lines. Raises tetmesh.Error (kind
    'usage', 'input', 'infeasible', ...), ValueError/TypeError for malformed arrays.
    The GIL is released while meshing, so threads can mesh in parallel.
    """
    extra = {}
    if isinstance(points, Mesh):
        given, points = points, points.points

        def own(value, name):  # the argument, else the Mesh's field when it has one
            field = getattr(given, name)
            return field if value is None and field is not None and len(field) > 0 else value

        if facets is None and len(given.facets) > 0:
            facets, facet_holes = given.facets, own(facet_holes, "facet_holes")
            markers = own(markers, "facet_markers")
            extra["facet_sources"] = given.facet_sources
        holes, regions = own(holes, "holes"), own(regions, "regions")
        point_markers = own(point_markers, "point_markers")
        point_attributes = own(point_attributes, "point_attributes")
        extra["first_number"] = given.first_number
    if facet_holes is not None and facets is None:
        raise ValueError("facet_holes: give facets too (one entry per facet)")
    if point_attributes is not None:
        point_attributes = np.asarray(point_attributes)
        if point_attributes.ndim == 1:  # one attribute per point
            point_attributes = point_attributes.reshape(-1, 1)
    fields = {"points": points, "holes": holes, "regions": regions, "facet_holes": facet_holes,
              "point_markers": point_markers, "point_attributes": point_attributes}
    fields.update(_facet_fields(facets, markers))
    fields.update(extra)
    switches = str(switches)
    if facets is not None and "p" not in switches:
        switches = "p" + switches.lstrip("-")
    out, log = _tetmesh._tetrahedralize(fields, switches, progress)
    mesh = Mesh._from_fields(out)
    mesh.stats = {
        "points": len(mesh.points), "tets": len(mesh.tets), "faces": len(mesh.faces),
        "edges": len(mesh.edges), "switches": switches, "log": log,
    }
    return mesh


def check(mesh, tets=None, *, input=None, facets=None, markers=None, holes=None, regions=None,
          delaunay=False, cdt=False, check_regions=False, **options):
    """Verifies a mesh exactly (tetverify::verify_mesh on CGAL's kernels); returns the report.

    mesh     a Mesh, or an (n,3) points array with `tets` (t,4).
    input    what the mesh was made from: None (the mesh's own points are the input point
             set), a Mesh (e.g. read("x.poly")), or an (n,3) input points array to which
             facets/markers/holes/regions (as for tetrahedralize) add a PLC.
    delaunay Delaunay checks (point-set input); cdt: constrained Delaunay (PLC input);
    check_regions: region attributes and holes (PLC input, tets from switch A).
    options  more VerifyRequest fields: validity, plc_conformity, region_attribute_mode,
             size_bounds, steiner_ulps, tolerance, merge_coplanar, checks (list of names),
             max_radius_edge, max_volume, max_offenders, boundary_steiner (1: made with -Y,
             no Steiner point on a facet bounding the domain; 2: -YY, on no facet).
    Returns {"passed": bool, "checks": [{"name", "passed", "applicable", "note", "counts",
    "failures", "offenders": [{"kind", "id", "vertices", "coordinates", "what"}], "seconds"}]}
    with 0-based ids.
    """
    if isinstance(mesh, Mesh):
        if tets is not None:
            raise TypeError("check: give tets only with a points array, not with a Mesh")
        fields = mesh._fields()
        for plc_field in ("facets", "facet_holes", "facet_markers", "holes", "regions"):
            fields.pop(plc_field)
    else:
        if tets is None:
            raise TypeError("check: tets are required with a points array")
        fields = {"points": mesh, "tets": tets}
    input_fields = None
    if isinstance(input, Mesh):
        input_fields = input._fields()
    elif input is not None:
        input_fields = {"points": input, "holes": holes, "regions": regions}
        input_fields.update(_facet_fields(facets, markers))
    elif facets is not None or holes is not None or regions is not None:
        raise TypeError("check: facets, holes and regions describe the input: give input= too")
    request = dict(options, delaunay=bool(delaunay), cdt=bool(cdt), regions=bool(check_regions))
    return _tetmesh._check(fields, input_fields, request)


def read(path):
    """Reads a mesh or an input by its extension (case-insensitive).

    .node .ele .face .edge .neigh .vol: the TetGen mesh of that name (xxx.node and each of
    xxx.ele/.face/.edge/.neigh/.vol that exists); .poly .smesh: a PLC; .off .ply .stl: a
    surface (one facet per polygon); .mesh: Medit; .msh: gmsh 2.2/4.1. Indices come back
    0-based; first_number records the file's numbering. Raises tetmesh.Error (kind 'io' or 'input').
    """
    return Mesh._from_fields(_tetmesh._read(str(path)))


def write(path, mesh, *, first_number=None, markers=True, command_line="python"):
    """Writes a Mesh in the format of the file extension: .node .ele .face .edge .neigh .vol
    .poly .smesh .off .mesh (Medit) .msh (gmsh 4.1) .vtk .vtu (VTK, with tet quality arrays).
    TetGen files number items from first_number (default: the mesh's, 0 for meshes made in
    Python); markers=False drops the marker columns (switch B)."""
    if first_number is None:
        first_number = mesh.first_number
    _tetmesh._write(str(path), mesh._fields(), int(first_number), bool(markers), str(command_line))
