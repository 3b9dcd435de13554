"""One input through the Python module, for tools/switch_sweep --python (run as a separate
process, so that a crash in the library is seen as a signal, not as a dead sweep).

usage: sweep_python.py BUILD_DIR INPUT SWITCHES[,SWITCHES...]

Reads INPUT with tetmesh.read, meshes it with tetmesh.tetrahedralize(points, facets, ...)
for each switch set and verifies the result with tetmesh.check against the PLC. Prints one
JSON object per set: {"switches", "class": ok | refused | FAILURE, "detail"}. A refusal must
be a tetmesh.Error with a kind and a one-line message; any other exception is a failure.
"""
import json
import os
import sys

EXIT_KINDS = {"input", "infeasible", "not_implemented", "not implemented"}


def main():
    build, path, sets = sys.argv[1], sys.argv[2], sys.argv[3].split(",")
    sys.path.insert(0, os.path.join(build, "python"))
    import tetmesh
    try:
        plc = tetmesh.read(path)
    except tetmesh.Error as e:
        for s in sets:
            print(json.dumps(refusal(s, e, "read")))
        return
    for switches in sets:
        print(json.dumps(one(tetmesh, plc, switches)), flush=True)


def refusal(switches, error, where):
    text = str(error)
    kind = getattr(error, "kind", None)
    if "\n" in text.strip() or not kind:
        return {"switches": switches, "class": "FAILURE",
                "detail": "%s: tetmesh.Error kind %r, message %r" % (where, kind, text[:300])}
    return {"switches": switches, "class": "refused", "detail": "%s: %s: %s" % (
        where, kind, text[:200])}


def one(tetmesh, plc, switches):
    try:
        mesh = tetmesh.tetrahedralize(
            plc.points, plc.facets, markers=plc.facet_markers, facet_holes=plc.facet_holes,
            holes=plc.holes, regions=plc.regions, point_markers=plc.point_markers,
            point_attributes=plc.point_attributes, switches=switches)
    except tetmesh.Error as e:
        return refusal(switches, e, "tetrahedralize")
    except Exception as e:  # noqa: BLE001 - anything but tetmesh.Error is a failure
        return {"switches": switches, "class": "FAILURE",
                "detail": "tetrahedralize raised %s: %s" % (type(e).__name__, str(e)[:300])}
    problems = []
    if "d" in switches:  # intersecting triangles (or none) as faces, no tets
        if len(mesh.tets) or (len(mesh.faces) and mesh.faces.max() >= len(mesh.points)):
            problems.append("-d: %d tets, faces up to %d of %d points" % (
                len(mesh.tets), mesh.faces.max(initial=-1), len(mesh.points)))
        return {"switches": switches, "class": "FAILURE" if problems else "ok",
                "detail": "; ".join(problems)}
    if len(mesh.tets) == 0:
        problems.append("no tets")
    corners = 10 if "o2" in switches else 4
    if mesh.tets.shape[1:] != (corners,):
        problems.append("tets of shape %s" % (mesh.tets.shape,))
    if ("A" in switches) != (mesh.tet_attributes.size > 0):
        problems.append("tet_attributes %s with%s A" % (
            mesh.tet_attributes.shape, "" if "A" in switches else "out"))
    for flag, field in (("n", "neighbors"), ("e", "edges")):
        if flag in switches and len(getattr(mesh, field)) == 0:
            problems.append("%s asked for, none returned" % field)
    if "Q" in switches and mesh.stats.get("log"):
        problems.append("Q but log lines: %r" % mesh.stats["log"][:1])
    options = {"merge_coplanar": "M" not in switches}
    if "AA" in switches:
        options["region_attribute_mode"] = 2
    try:
        check = tetmesh.check(mesh, input=plc,
                              cdt="Y" not in switches, check_regions="A" in switches, **options)
        if not check["passed"] and any(c["counts"].get("facets_not_planar") for c in check["checks"]):
            # A facet planar only within -T (1e-8 here): checked within it, as the CLI sweep.
            check = tetmesh.check(mesh, input=plc, cdt="Y" not in switches,
                                  check_regions="A" in switches, tolerance=1e-8, **options)
        if not check["passed"]:
            failed = [c["name"] for c in check["checks"] if c["applicable"] and not c["passed"]]
            problems.append("tetmesh.check failed: %s" % ", ".join(failed))
    except Exception as e:  # noqa: BLE001
        problems.append("tetmesh.check raised %s: %s" % (type(e).__name__, str(e)[:200]))
    return {"switches": switches, "class": "FAILURE" if problems else "ok",
            "detail": "; ".join(problems)}


if __name__ == "__main__":
    main()
