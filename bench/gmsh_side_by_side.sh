#!/usr/bin/env bash
# Side by side with Gmsh on the same geometries (issue 7): Gmsh's own hex-dominant pipeline, Gmsh's tets recombined
# by hexdom, and hexdom's whole pipeline, each measured by `hexdom stats` (hex ratio, validity, conformity) with the
# wall time and peak memory of the run (GNU time). Prints one Markdown table on stdout; every command it runs and
# what happened go to stderr. Skips cleanly (exit 0, a note) when gmsh is not installed.
#
#   bench/gmsh_side_by_side.sh BUILD_DIR [SIZE ...]       e.g. bench/gmsh_side_by_side.sh build 0.1 0.045
set -uo pipefail
build=${1:?usage: $0 BUILD_DIR [SIZE ...]}
shift
sizes=("${@:-0.1}")
here=$(cd "$(dirname "$0")/.." && pwd)
hexdom=$(cd "$build" && pwd)/hexdom
if ! command -v gmsh > /dev/null; then
  echo "gmsh is not installed (apt-get install gmsh): nothing to compare" >&2
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"  # Gmsh writes debug views (cross0.pos, ...) into the current directory

# Runs a command under GNU time; sets rc, secs, mem_mb.
timed() {
  echo "+ $*" >&2
  /usr/bin/time -f '%e %M' -o "$work/time" "$@" > "$work/log" 2>&1
  rc=$?
  read -r secs kb < <(tail -1 "$work/time" | grep -E '^[0-9.]+ [0-9]+$' || echo "? 0")
  mem_mb=$((kb / 1024))
  [ "$rc" -ne 0 ] && echo "  exit $rc: $(grep -v '^Info' "$work/log" | tail -1)" >&2
  return 0
}

# One table row from `hexdom stats --json` of a mesh file.
row() {  # label geometry size mesh_file
  local label=$1 geo=$2 size=$3 file=$4
  if [ "$rc" -ne 0 ] || [ ! -s "$file" ]; then
    local why="exit $rc"
    [ "$rc" -eq 139 ] && why="crashed (SIGSEGV)"
    echo "| $geo | $size | $label | – | – | – | – | $why | $secs | $mem_mb |"
    return
  fi
  "$hexdom" -q stats --json "$file" 2> /dev/null | /usr/bin/python3 -c '
import json, sys
s = json.load(sys.stdin)
c = s["cells_by_type"]
cells = " / ".join(str(c[t]["count"]) for t in ("hexahedron", "prism", "pyramid", "tetrahedron"))
v, k = s["validity"], s["conformity"]
valid = "valid" if v["valid"] else "INVALID (%d inverted, %d flat)" % (v["inverted_cells"], v["zero_volume_cells"])
conf = "conforming" if k["conforming"] else "%d hanging quads" % k["hanging_quads"]
print("| %s | %s | %s | %d | %s | %.1f | %.1f | %s, %s |" % (sys.argv[1], sys.argv[2], sys.argv[3], s["vertices"],
      cells, 100 * s["hex_ratio"]["number"], 100 * s["hex_ratio"]["volume"], valid, conf), end="")
' "$geo" "$size" "$label"
  echo " $secs | $mem_mb |"
}

echo "| geometry | h | run | vertices | hex / prism / pyramid / tet | hex % (#) | hex % (vol) | verdict | s | MB |"
echo "|---|---:|---|---:|---|---:|---:|---|---:|---:|"
for geo in cube_hemisphere cube; do
  for h in "${sizes[@]}"; do
    g="$here/data/paper/$geo.geo"
    # Gmsh's hex-dominant pipeline: point insertion needs the R-tree 3D algorithm (9); recombination, then pyramids
    # (level 2), conforming (2).
    for smooth in 0 1; do
      timed gmsh "$g" -3 -clmax "$h" -setnumber Mesh.Algorithm3D 9 -setnumber Mesh.Recombine3DAll 1 \
        -setnumber Mesh.Recombine3DLevel 2 -setnumber Mesh.Recombine3DConformity 2 \
        -setnumber Mesh.SmoothCrossField "$smooth" -o "$work/gmsh_hexdom.msh"
      row "Gmsh hex-dominant (R-tree, SmoothCrossField=$smooth)" "$geo" "$h" "$work/gmsh_hexdom.msh"
      rm -f "$work/gmsh_hexdom.msh"
    done
    # The same recombination switches on Gmsh's Delaunay: the tets come out, recombination is skipped.
    timed gmsh "$g" -3 -clmax "$h" -setnumber Mesh.Algorithm3D 1 -setnumber Mesh.Recombine3DAll 1 \
      -setnumber Mesh.Recombine3DLevel 2 -o "$work/gmsh_delaunay.msh"
    row "Gmsh Delaunay + Recombine3DAll" "$geo" "$h" "$work/gmsh_delaunay.msh"
    # Gmsh's tets, recombined by hexdom.
    if [ -s "$work/gmsh_delaunay.msh" ]; then
      timed "$hexdom" -q recombine "$work/gmsh_delaunay.msh" -o "$work/recombined.msh"
      row "Gmsh Delaunay tets, hexdom recombine" "$geo" "$h" "$work/recombined.msh"
    fi
    # hexdom's whole pipeline on the STL of the same shape.
    stl="$here/data/paper/${geo}_h0.05.stl"
    [ -f "$stl" ] || stl="$here/data/paper/${geo}_h0.1.stl"
    for mode in frontal smooth; do
      timed "$hexdom" -q mesh "$stl" --size "$h" --insertion "$mode" -o "$work/hexdom.msh"
      row "hexdom mesh ($mode)" "$geo" "$h" "$work/hexdom.msh"
    done
  done
done
