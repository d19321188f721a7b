#!/usr/bin/env bash
# Writes the outputs of a fixed list of runs (mesh, surface, field, recombine on the paper's case, a cube, five real
# parts and Gmsh's tets) with one hexdom binary into OUT_DIR. Run it with two binaries and compare the folders with
# `cmp` to show that a change that should not change any mesh did not:
#
#   bench/same_outputs.sh build-before/hexdom before && bench/same_outputs.sh build/hexdom after
#   bench/same_outputs.sh --compare before after      # one line per file, exit 1 on any difference
#
# Every command it runs goes to OUT_DIR/commands.txt. Reports (--report) carry timings, so they are not compared.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)

if [ "${1:-}" = "--compare" ]; then
  a=${2:?usage: $0 --compare DIR_A DIR_B}
  b=${3:?usage: $0 --compare DIR_A DIR_B}
  status=0
  for f in "$a"/*; do
    name=$(basename "$f")
    [ "$name" = commands.txt ] && continue
    if cmp -s "$f" "$b/$name"; then echo "same     $name"; else echo "DIFFERENT $name"; status=1; fi
  done
  exit $status
fi

bin=$(realpath "${1:?usage: $0 HEXDOM_BINARY OUT_DIR}")
out=${2:?usage: $0 HEXDOM_BINARY OUT_DIR}
mkdir -p "$out"
out=$(realpath "$out")
data=$here/data
: > "$out/commands.txt"

run() {
  echo "hexdom $*" >> "$out/commands.txt"
  "$bin" -q "$@" 2> /dev/null || echo "exit $? for: $*" >> "$out/commands.txt"
}

run mesh "$data/paper/cube_hemisphere_h0.05.stl" --size 0.045 -o "$out/cube_hemisphere.msh"
run mesh "$data/paper/cube_hemisphere_h0.05.stl" --size 0.08 -o "$out/cube_hemisphere_0.08.vtu"
run mesh "$data/paper/cube_hemisphere_h0.05.stl" --size 0.08 --insertion frontal -o "$out/cube_hemisphere_frontal.msh"
run mesh "$data/paper/cube_hemisphere_h0.05.stl" --size 0.08 --seed 7 -o "$out/cube_hemisphere_seed7.msh"
run mesh "$data/paper/cube_h0.1.stl" -o "$out/cube.msh"
run mesh "$data/paper/cube_h0.1.stl" --surface keep --size 0.12 -o "$out/cube_keep.msh"
for part in fandisk.off joint.off M3x10_screw.stl hinge.stl knot1.off; do
  run mesh "$data/real/$part" -o "$out/${part%.*}.msh"
done
run surface "$data/paper/cube_hemisphere_h0.05.stl" --size 0.045 -o "$out/surface_cube_hemisphere.vtu"
run surface "$data/real/fandisk.off" -o "$out/surface_fandisk.vtu"
run surface "$data/real/M3x10_screw.stl" --size 0.3 -o "$out/surface_M3x10.msh"
run field "$data/paper/cube_hemisphere_h0.05.stl" --size 0.08 -o "$out/field_cube_hemisphere.vtu"
run field "$data/real/joint.off" -o "$out/field_joint.vtu"
run recombine "$data/gmsh/cube_hemisphere_tets.msh" -o "$out/recombine_gmsh.msh"
run recombine "$data/gmsh/cube_hemisphere_tets.msh" --conformity none --optimize 0 -o "$out/recombine_gmsh_none.vtu"
