"""Readers and checks of the files one `tetmesh -p...` run wrote, for tools/switch_sweep.

Each check returns a list of problems (strings); an empty list means the files are what the
switches ask for. Only the standard library is used: the sweep must not trust tetmesh's own
readers to judge tetmesh's own output (tetcheck is the exact, independent check).
"""
import os
import re


def expected_outputs(switches, stem):
    """The file names a successful -p run with these switches must write, and nothing else."""
    flags = switch_flags(switches)
    if "d" in flags:
        return set()  # a clean PLC under -d: "No faces are intersecting", no files
    base = stem if "I" in flags else stem + ".1"
    names = set()
    if "N" not in flags and "I" not in flags:
        names.add(".node")
    if "E" not in flags:
        names.add(".ele")
    if "F" not in flags:
        names.add(".face")
    for flag, ext in (("e", ".edge"), ("n", ".neigh"), ("g", ".mesh"), ("O", ".off")):
        if flag in flags:
            names.add(ext)
    if flags.get("G", 0) == 1:
        names |= {".msh", ".face.msh"}
    elif flags.get("G", 0) >= 2:
        names.add(".msh")
    if flags.get("k", 0) == 1:
        names.add(".vtk")
    elif flags.get("k", 0) >= 2:
        names.add(".vtu")
    return {base + ext for ext in names}


def switch_flags(switches):
    """Letter -> how many times it occurs, numbers glued to a letter skipped (-T1e-6, -S5, -o2)."""
    flags = {}
    for letter in re.sub(r"(?<=[TSqa])[0-9.eE+-]+|(?<=o)2", "", switches.lstrip("-")):
        flags[letter] = flags.get(letter, 0) + 1
    if "o2" in switches:
        flags["o2"] = 1
    cap = re.search(r"S(\d+)", switches)
    if cap:
        flags["S_value"] = int(cap.group(1))
    return flags


def data_lines(path):
    """The lines of a TetGen-format file without comments and blank lines, split."""
    rows = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            if line:
                rows.append(line)
    return rows


def read_table(path, columns_of_header):
    """(header, rows) of a .node/.ele/.face/.edge/.neigh file; raises ValueError when the
    header's count does not match the rows or a row is short."""
    rows = data_lines(path)
    if not rows:
        raise ValueError("%s: empty" % os.path.basename(path))
    header = [int(v) for v in rows[0]]
    count = header[0]
    body = rows[1:]
    if len(body) != count:
        raise ValueError("%s: header says %d items, file has %d" % (os.path.basename(path),
                                                                   count, len(body)))
    width = columns_of_header(header)
    for number, row in enumerate(body):
        if len(row) != width:
            raise ValueError("%s: item %d has %d numbers, expected %d" % (
                os.path.basename(path), number, len(row), width))
    return header, body


def read_mesh_files(base, flags, written):
    """Reads base.node/.ele/.face/.edge/.neigh among the `written` file names; returns a dict
    and problems. -d's .face keeps its markers whatever -B says, its .node has none."""
    mesh, problems = {}, []
    markers_expected = "B" not in flags and "d" not in flags  # -d's .node has no markers
    face_markers_expected = "B" not in flags or "d" in flags
    names = {os.path.basename(n) for n in written}

    def exists(path):
        return os.path.basename(path) in names and os.path.exists(path)

    try:
        if exists(base + ".node"):
            h, rows = read_table(base + ".node", lambda h: 4 + h[2] + h[3])
            if markers_expected != (h[3] == 1):
                problems.append(".node: %d marker columns with%s -B" % (
                    h[3], "" if not markers_expected else "out"))
            mesh["first"] = int(rows[0][0]) if rows else None
            mesh["ids"] = [int(r[0]) for r in rows]
            mesh["points"] = [tuple(float(v) for v in r[1:4]) for r in rows]
        if exists(base + ".ele"):
            h, rows = read_table(base + ".ele", lambda h: 1 + h[1] + h[2])
            corners = 10 if "o2" in flags else 4
            if h[1] != corners:
                problems.append(".ele: %d nodes per tet, expected %d" % (h[1], corners))
            attributes = 1 if "A" in flags else 0
            if h[2] != attributes:
                problems.append(".ele: %d attribute columns, expected %d" % (h[2], attributes))
            mesh["tets"] = [[int(v) for v in r[1:1 + h[1]]] for r in rows]
            mesh["tet_ids"] = [int(r[0]) for r in rows]
            if attributes and h[2]:
                mesh["attributes"] = [float(r[1 + h[1]]) for r in rows]
        if exists(base + ".face"):
            h, rows = read_table(base + ".face", lambda h: 4 + h[1])
            if face_markers_expected != (h[1] == 1):
                problems.append(".face: %d marker columns with%s -B" % (
                    h[1], "" if not face_markers_expected else "out"))
            mesh["faces"] = [[int(v) for v in r[1:4]] for r in rows]
            mesh["face_markers"] = [int(r[4]) for r in rows] if h[1] else []
        if exists(base + ".edge"):
            h, rows = read_table(base + ".edge", lambda h: 3 + h[1])
            mesh["edges"] = [[int(v) for v in r[1:3]] for r in rows]
        if exists(base + ".neigh"):
            h, rows = read_table(base + ".neigh", lambda h: 1 + h[1])
            mesh["neigh"] = [[int(v) for v in r[1:5]] for r in rows]
    except (ValueError, IndexError) as e:
        problems.append(str(e))
    return mesh, problems


def check_mesh_files(mesh, flags, input_points):
    """Numbering, index ranges, -f/-e/-n/-o2/-Y/-YY/-S contents of the TetGen-format files."""
    problems = []
    first = mesh.get("first")
    if first is None and mesh.get("tet_ids"):
        first = mesh["tet_ids"][0]
    if "z" in flags and first not in (None, 0):
        problems.append("-z but numbering starts at %s" % first)
    points = mesh.get("points")
    tets = mesh.get("tets", [])
    if points is not None:
        if mesh["ids"] != list(range(first, first + len(points))):
            problems.append(".node: ids not consecutive from %s" % first)
        top = first + len(points)
        for name in ("tets", "faces", "edges"):
            for item in mesh.get(name, []):
                if any(v < first or v >= top for v in item):
                    problems.append("%s: index out of range: %s" % (name, item))
                    break
    if tets and "neigh" in mesh:
        problems += check_neighbours(tets, mesh["neigh"], first)
    if tets and "o2" in flags and points is not None:
        problems += check_midpoints(tets, points, first)
    faces_of_tets = {}
    for t in tets:
        a, b, c, d = t[:4]
        for face in ((b, c, d), (a, c, d), (a, b, d), (a, b, c)):
            key = tuple(sorted(face))
            faces_of_tets[key] = faces_of_tets.get(key, 0) + 1
    listed = [tuple(sorted(f)) for f in mesh.get("faces", [])]
    if tets and listed:
        missing = [f for f in listed if f not in faces_of_tets]
        if missing:
            problems.append(".face: %d faces are no face of any tet, e.g. %s" % (
                len(missing), missing[0]))
        if "f" in flags and len(set(listed)) != len(faces_of_tets):
            problems.append("-f: .face lists %d faces, the tets have %d" % (
                len(set(listed)), len(faces_of_tets)))
        if "f" not in flags:
            hull = [f for f, n in faces_of_tets.items() if n == 1]
            if not set(hull) <= set(listed):
                problems.append(".face: %d boundary faces are not listed" % len(
                    set(hull) - set(listed)))
    if tets and "e" in flags and "edges" in mesh:
        edges = {tuple(sorted(e)) for e in mesh["edges"]}
        of_tets = {tuple(sorted((t[i], t[j]))) for t in tets for i in range(4)
                   for j in range(i + 1, 4)}
        if not edges <= of_tets:
            problems.append(".edge: %d edges are no edge of any tet" % len(edges - of_tets))
    if points is not None and input_points is not None:
        problems += check_steiner(mesh, flags, points, first, input_points, faces_of_tets)
    return problems


def check_neighbours(tets, neigh, first):
    problems = []
    if len(neigh) != len(tets):
        return [".neigh: %d rows for %d tets" % (len(neigh), len(tets))]
    for i, row in enumerate(neigh):
        for k, j in enumerate(row):
            if j == -1:  # TetGen's "no neighbour", whatever the numbering
                continue
            j -= first
            if not 0 <= j < len(tets) or (i + first) not in neigh[j]:
                return [".neigh: tet %d's neighbour %d is not mutual" % (i + first, j + first)]
            shared = set(tets[i][:4]) - {tets[i][k]}
            if not shared <= set(tets[j][:4]):
                return [".neigh: tet %d and %d share no face opposite corner %d" % (
                    i + first, j + first, k)]
    return problems


def check_midpoints(tets, points, first):
    pairs = ((0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3))
    for t in tets:
        mids = t[4:]
        for m in mids:
            p = points[m - first]
            if not any(close(p, midpoint(points[t[a] - first], points[t[b] - first]))
                       for a, b in pairs):
                return ["-o2: node %d of tet %s is the midpoint of none of its edges" % (m, t)]
    return []


def midpoint(a, b):
    return tuple((x + y) / 2 for x, y in zip(a, b))


def close(p, q):
    scale = max(1.0, max(abs(v) for v in p + q))
    return all(abs(x - y) <= 1e-12 * scale for x, y in zip(p, q))


def check_steiner(mesh, flags, points, first, input_points, faces_of_tets):
    """-S caps the Steiner points; -Y keeps them off the domain's boundary faces, -YY off
    every facet face (.face, without -f)."""
    problems = []
    known = set(input_points)
    steiner = {i + first for i, p in enumerate(points) if p not in known}
    if "o2" in flags:
        steiner -= {m for t in mesh.get("tets", []) for m in t[4:]}
    cap = flags.get("S_value")
    if cap is not None and len(steiner) > cap:
        problems.append("-S%d but %d Steiner points" % (cap, len(steiner)))
    if "Y" in flags:
        boundary = [f for f, n in faces_of_tets.items() if n == 1]
        on = [f for f in boundary if steiner & set(f)]
        if on:
            problems.append("-Y: %d domain boundary faces have a Steiner point" % len(on))
        if flags["Y"] >= 2 and "f" not in flags:
            on = [f for f in mesh.get("faces", []) if steiner & set(f)]
            if on:
                problems.append("-YY: %d facet faces have a Steiner point" % len(on))
    return problems


def check_other_formats(base, flags, mesh):
    """-g -G -GG -O -k -kk files: parse their counts and compare with the .ele/.face."""
    problems = []
    tets = len(mesh["tets"]) if "tets" in mesh else None
    try:
        if "g" in flags:
            text = open(base + ".mesh").read().split()
            n = section_count(text, "Tetrahedra")
            if tets is not None and n != tets:
                problems.append(".mesh: %d tets, .ele %d" % (n, tets))
        if flags.get("G") == 1:
            problems += check_gid(base + ".msh", "Tetrahedra", 4, tets)
            problems += check_gid(base + ".face.msh", "Triangle", 3, None)
        if "O" in flags:
            rows = data_lines(base + ".off")
            if rows[0][0] != "OFF":
                problems.append(".off: no OFF header")
            nv, nf = int(rows[1][0]), int(rows[1][1])
            if len(rows) != 2 + nv + nf:
                problems.append(".off: %d vertices + %d faces, %d lines" % (nv, nf, len(rows) - 2))
            for r in rows[2 + nv:]:
                if any(not 0 <= int(v) < nv for v in r[1:1 + int(r[0])]):
                    problems.append(".off: face index out of range: %s" % r)
                    break
        if flags.get("k") == 1:
            text = open(base + ".vtk").read()
            m = re.search(r"CELLS (\d+)", text)
            if not m or (tets is not None and int(m.group(1)) != tets):
                problems.append(".vtk: CELLS %s, .ele %s" % (m and m.group(1), tets))
        if flags.get("k", 0) >= 2:
            head = open(base + ".vtu", "rb").read(2000).decode("latin-1")
            m = re.search(r'NumberOfCells="(\d+)"', head)
            if not m or (tets is not None and int(m.group(1)) != tets):
                problems.append(".vtu: NumberOfCells %s, .ele %s" % (m and m.group(1), tets))
    except (OSError, ValueError, IndexError) as e:
        problems.append("%s: %s" % (os.path.basename(base), e))
    return problems


def section_count(words, keyword):
    return int(words[words.index(keyword) + 1])


def check_gid(path, elem_type, corners, expected):
    """A Gid .msh: header with ElemType, Coordinates ... End coordinates, Elements ..."""
    lines = [l.split() for l in open(path) if l.strip()]
    if elem_type not in lines[0]:
        return ["%s: header %s" % (os.path.basename(path), " ".join(lines[0]))]
    words = [l[0] for l in lines]
    c0, c1 = words.index("Coordinates") + 1, words.index("End")
    e0 = words.index("Elements") + 1
    e1 = len(words) - 1 - words[::-1].index("End")
    nodes = c1 - c0
    elems = lines[e0:e1]
    if any(len(e) < 1 + corners or not all(1 <= int(v) <= nodes for v in e[1:1 + corners])
           for e in elems):
        return ["%s: an element with a bad node" % os.path.basename(path)]
    if expected is not None and len(elems) != expected:
        return ["%s: %d elements, .ele %d" % (os.path.basename(path), len(elems), expected)]
    return []
