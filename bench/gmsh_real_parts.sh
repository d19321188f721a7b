#!/usr/bin/env bash
# The quality reference for the real parts: Gmsh's plain tetrahedral mesh of each surface (bench/gmsh_tets.py: Merge,
# Surface Loop, Volume, -3 with Gmsh's defaults) next to `hexdom mesh` at its defaults, both judged by `hexdom stats`:
# cells, the share below a scaled Jacobian of 0.1, the worst cell, the hex ratio by volume, the wall time. Prints one
# Markdown table on stdout. Skips cleanly (exit 0, a note) when Debian's python3-gmsh or the parts are absent.
#
#   bench/gmsh_real_parts.sh BUILD_DIR [PARTS_DIR]      PARTS_DIR defaults to ../shared/data/real
set -uo pipefail
build=${1:?usage: $0 BUILD_DIR [PARTS_DIR]}
here=$(cd "$(dirname "$0")/.." && pwd)
parts=${2:-$here/../shared/data/real}
hexdom=$(cd "$build" && pwd)/hexdom
py=/usr/bin/python3
if ! $py -c "import gmsh, meshio" 2> /dev/null; then
  echo "python3-gmsh or python3-meshio is not installed: nothing to compare" >&2
  exit 0
fi
if [ ! -d "$parts" ]; then
  echo "$parts: no parts to mesh" >&2
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Cells, % below 0.1, worst, hex % by volume of a mesh, from `hexdom stats --json`.
figures() {
  "$hexdom" stats --json "$1" | $py -c '
import json, sys
d = json.load(sys.stdin)
worst = min(t["min_quality"] for t in d["cells_by_type"].values() if t["count"] > 0)
print("%d | %.2f | %.3f | %.1f" % (d["cells"], 100.0 * d["cells_below_0_1"] / d["cells"], worst,
                                   100.0 * d["hex_ratio"]["volume"]))'
}

echo "| part | Gmsh tets: cells | below 0.1 % | worst | s | hexdom: cells | below 0.1 % | worst | hex % vol | s |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for f in "$parts"/*.off "$parts"/*.stl "$parts"/*_gmsh.msh; do
  [ -e "$f" ] || continue
  name=$(basename "$f")
  t0=$(date +%s.%N)
  if timeout 900 $py "$here/bench/gmsh_tets.py" "$f" "$work/gmsh.msh" > "$work/log" 2>&1; then
    g="$(figures "$work/gmsh.msh" | cut -d'|' -f1-3) | $(echo "$(date +%s.%N) - $t0" | bc | xargs printf '%.1f')"
  else
    g="failed: $(tail -1 "$work/log" | cut -c1-60) | | |"
  fi
  t0=$(date +%s.%N)
  if timeout 900 "$hexdom" -q mesh "$f" -o "$work/hexdom.vtu" > "$work/log" 2>&1; then
    x="$(figures "$work/hexdom.vtu") | $(echo "$(date +%s.%N) - $t0" | bc | xargs printf '%.1f')"
  else
    x="failed: $(tail -1 "$work/log" | cut -c1-60) | | | |"
  fi
  echo "| $name | $g | $x |"
  rm -f "$work/gmsh.msh" "$work/hexdom.vtu"
done
