"""tools/bench --plc: tetmesh -pQ against Debian tetgen -pMQ on PLC files, measured side by side.

Each program runs as its own process on a copy of the input in a scratch folder, under
/usr/bin/time (its %M is the peak RSS of the program alone; a Python fork would carry the
interpreter's own size across exec). Wall time is taken around that; each figure is the best
of R runs. Steiner points (used output vertices at no input point's coordinates) and input
point counts come from one `tetdiff --json` run, which also verifies both outputs.
An input is skipped, and listed, when either program fails on it.
"""
import json
import os
import shutil
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLC_EXTENSIONS = (".poly", ".smesh", ".off", ".ply", ".stl", ".mesh")


def manifest_plcs():
    """PLC entries of corpora/manifest.tsv that read ok (the extension says PLC)."""
    out = []
    with open(os.path.join(ROOT, "corpora", "manifest.tsv"), encoding="utf-8") as f:
        rows = [l.rstrip("\n").split("\t") for l in f if l.strip() and not l.startswith("#")]
    for cols in rows[1:]:
        if len(cols) > 3 and cols[3] == "ok" and cols[0].lower().endswith(PLC_EXTENSIONS):
            out.append(os.path.join(ROOT, "corpora", cols[0]))
    return out


def timed(cmd, src):
    """(seconds, peak KiB) of one run of cmd on a copy of src, or None when it fails."""
    scratch = tempfile.mkdtemp(prefix="tetmesh-bench-plc-")
    try:
        shutil.copy(src, scratch)
        stats = os.path.join(scratch, "time.txt")
        start = time.perf_counter()
        rc = subprocess.call(["/usr/bin/time", "-f", "%M", "-o", stats] + cmd +
                             [os.path.basename(src)], cwd=scratch,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wall = time.perf_counter() - start
        if rc != 0:
            return None
        return wall, int(open(stats).read().split()[-1])
    finally:
        shutil.rmtree(scratch)


def best_of(cmd, src, repeat):
    runs = []
    for _ in range(repeat):
        r = timed(cmd, src)
        if r is None:
            return None
        runs.append(r)
    return min(runs)


def tetdiff_row(bin_dir, src):
    proc = subprocess.run([os.path.join(bin_dir, "tetdiff"), "--switches", "-p", "--json", src],
                          capture_output=True, text=True)
    try:
        return json.loads(proc.stdout)["rows"][0]
    except (ValueError, KeyError, IndexError):
        return None


def short(path):
    path = os.path.abspath(path)
    return os.path.relpath(path, os.path.join(ROOT, "corpora")) if path.startswith(ROOT) else path


HEADER = ("| input | points | tetmesh s | tetgen s | ratio | Steiner tetmesh / tetgen | "
          "MiB tetmesh / tetgen | tetdiff |\n|---|---|---|---|---|---|---|---|")


def run(bin_dir, inputs, repeat, markdown):
    inputs = inputs or manifest_plcs()
    tetmesh = [os.path.join(bin_dir, "tetmesh"), "-pQ"]
    tetgen = [shutil.which("tetgen") or "tetgen", "-pMQ"]
    lines, rows, skipped = [HEADER], [], []
    print(HEADER, flush=True)
    for src in inputs:
        ours, ref = best_of(tetmesh, src, repeat), best_of(tetgen, src, repeat)
        if ours is None or ref is None:
            skipped.append("%s (%s failed)" % (short(src), "tetmesh" if ours is None else "tetgen"))
            continue
        d = tetdiff_row(bin_dir, src) or {}
        steiner = [d.get(s, {}).get("steiner_points", -1) for s in ("tetmesh", "tetgen")]
        row = {"input": short(src), "points": d.get("input_points", -1), "ours": ours,
               "ref": ref, "steiner": steiner, "status": d.get("status", "?")}
        rows.append(row)
        line = "| %s | %d | %.3f | %.3f | %.2f | %d / %d | %.1f / %.1f | %s |" % (
            row["input"], row["points"], ours[0], ref[0], ours[0] / ref[0], steiner[0],
            steiner[1], ours[1] / 1024, ref[1] / 1024, row["status"])
        print(line, flush=True)
        lines.append(line)
    if rows:
        t_ours, t_ref = sum(r["ours"][0] for r in rows), sum(r["ref"][0] for r in rows)
        s_ours = sum(max(r["steiner"][0], 0) for r in rows)
        s_ref = sum(max(r["steiner"][1], 0) for r in rows)
        lines.append("| **total (%d inputs)** | %d | %.3f | %.3f | %.2f | %d / %d | - | - |" % (
            len(rows), sum(max(r["points"], 0) for r in rows), t_ours, t_ref, t_ours / t_ref,
            s_ours, s_ref))
        big = max(rows, key=lambda r: r["points"])
        lines.append("| **largest: %s** | %d | %.3f | %.3f | %.2f | %d / %d | %.1f / %.1f | %s |"
                     % (
            big["input"], big["points"], big["ours"][0], big["ref"][0],
            big["ours"][0] / big["ref"][0], big["steiner"][0], big["steiner"][1],
            big["ours"][1] / 1024, big["ref"][1] / 1024, big["status"]))
        print("\n".join(lines[-2:]))
    if skipped:
        lines.append("\nNot timed (a program failed): " + ", ".join(skipped))
        print(lines[-1])
    if markdown:
        with open(markdown, "a") as f:
            f.write("\n".join(lines) + "\n")
    return 0
