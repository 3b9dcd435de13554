#!/usr/bin/env python3
"""Quick differential tier: tetdiff over every corpora/manifest.tsv entry that has runs.

usage: manifest_tier.py TETDIFF SOURCE_DIR

Each run SWITCHES:EXPECT of an entry is one tetdiff call on corpora/PATH. EXPECT ok needs
agreement and verification (exit 0); differ:<reason> may disagree (exit 1; the reason and
tetdiff's row are printed) but not be unreadable; error:<kind> needs tetmesh to fail with that
error kind. Exits 1 when any run misses its expectation, and when no run was found at all.
"""
import json
import subprocess
import sys

# tetmesh's exit codes per error kind (include/tetmesh/error.h; kind names as to_string gives
# them, "not implemented" also written with - or _ since manifest columns split on spaces).
EXIT_OF_KIND = {"usage": 1, "io": 2, "input": 3, "infeasible": 4, "not implemented": 5,
                "not-implemented": 5, "not_implemented": 5, "internal": 70}


def manifest_runs(path):
    header_seen = False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            cols = (line.split("\t") + [""] * 6)[:6]
            if not header_seen:
                header_seen = True
                continue
            if cols[3] != "ok":
                continue
            for run in cols[4].split():
                # Switches never hold a colon; EXPECT may (error:<kind>, differ:<reason>).
                switches, _, expect = run.partition(":")
                yield number, cols[0], "" if switches == "-" else switches, expect


def main():
    tetdiff, src = sys.argv[1], sys.argv[2]
    failures, count = [], 0
    for number, path, switches, expect in manifest_runs(src + "/corpora/manifest.tsv"):
        count += 1
        label = "manifest.tsv:%d %s %s" % (number, path, switches or "-")
        cmd = [tetdiff, "--switches", switches, "--json", src + "/corpora/" + path]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        try:
            row = json.loads(proc.stdout)["rows"][0]
        except (ValueError, KeyError, IndexError):
            failures.append("%s: tetdiff exit %d, no report: %s" % (label, proc.returncode,
                                                                   proc.stderr.strip()[:300]))
            continue
        status = row["status"]
        print("%-16s %s (expect %s)" % (status, label, expect))
        if expect == "ok":
            ok = proc.returncode == 0 and status == "agree"
        elif expect.startswith("differ:"):
            print("    expected to differ: " + expect[len("differ:"):])
            ok = proc.returncode in (0, 1) and status != "UNREADABLE"
        elif expect.startswith("error:"):
            kind = expect[len("error:"):]
            ok = (status in ("TETMESH-FAILED", "NOT-IMPLEMENTED")
                  and row["tetmesh"]["exit"] == EXIT_OF_KIND.get(kind, -1))
        else:
            ok = False
            print("    unknown expectation " + expect)
        if not ok or status != "agree":
            for side in ("tetmesh", "tetgen"):
                for p in row[side]["problems"]:
                    print("    %s: %s" % (side, p.strip().splitlines()[0]))
            for d in row["differences"]:
                print("    differ on %s: %s" % (d["what"], "; ".join(d["first"][:2])))
        if not ok:
            failures.append("%s: %s, expected %s" % (label, status, expect))
    print("%d runs, %d failed" % (count, len(failures)))
    for f in failures:
        print("FAIL: " + f, file=sys.stderr)
    if count == 0:
        print("FAIL: no manifest entry has runs", file=sys.stderr)
    return 1 if failures or count == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
