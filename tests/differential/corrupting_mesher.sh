#!/usr/bin/env bash
# A broken mesher for tetdiff's own tests: runs a real mesher, then damages the .ele it wrote.
#   CORRUPT_REAL  the real program (default: tetgen on PATH)
#   CORRUPT_MODE  swap: exchange the first two corners of tet CORRUPT_TET (inverts it)
#                 drop: delete tet CORRUPT_TET, renumber the rest, lower the header count
#                 attr: give tet CORRUPT_TET the region attribute (last column) of the first tet
#                       whose attribute differs from its own (moves it to another region)
#   CORRUPT_TET   1-based position of the tet among the data lines (default 3)
#   CORRUPT_LOG   file that receives the original line of the damaged tet (optional)
# Arguments are passed to the real program unchanged (tetdiff gives: -SWITCHES input).
set -euo pipefail
real=${CORRUPT_REAL:-tetgen}
mode=${CORRUPT_MODE:-swap}
tet=${CORRUPT_TET:-3}
"$real" "$@"
# The .ele just written is the newest one in the folder.
ele=$(ls -t -- *.ele 2>/dev/null | head -n 1)
[ -n "$ele" ] || { echo "corrupting_mesher: $real wrote no .ele" >&2; exit 90; }
# Data lines are the non-comment, non-blank lines after the header.
# Two passes over the file: the first only finds the attribute to give (attr mode).
awk -v mode="$mode" -v tet="$tet" -v logfile="${CORRUPT_LOG:-/dev/null}" '
  FNR == NR { if ($0 !~ /^[ \t]*(#|$)/ && seen++ > 0) attrs[seen - 1] = $NF; next }
  FNR == 1 { for (k = 1; k in attrs; ++k) if (attrs[k] != attrs[tet]) { other = attrs[k]; break } }
  /^[ \t]*(#|$)/ { print; next }
  !header { header = 1; $1 = $1 - (mode == "drop"); print; next }
  { ++n }
  n == tet { print > logfile
             if (mode == "drop") { dropped = 1; next }
             if (mode == "attr") { if (other == "") exit 91; $NF = other; print; next }
             t = $2; $2 = $3; $3 = t }
  dropped { $1 = $1 - 1 }  # keep the numbering consecutive, as the format requires
  { print }' "$ele" "$ele" >"$ele.tmp"
mv "$ele.tmp" "$ele"
