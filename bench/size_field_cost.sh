#!/usr/bin/env bash
# The size field's share of the pipeline (the "size field" stage — the features, the walls' thickness, the sources —
# over the run's total, from the reports) on the paper's case and on refined_elephant, with the automatic sources
# off (the default) and on. Prints one Markdown table.
#
#   bench/size_field_cost.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: $0 BUILD_DIR}
here=$(cd "$(dirname "$0")/.." && pwd)
hexdom=$(cd "$build" && pwd)/hexdom
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| case | sources | size field s | total s | share |"
echo "|---|---|---:|---:|---:|"
for spec in "paper/cube_hemisphere_h0.05.stl --size 0.045" "real/refined_elephant.off"; do
  set -- $spec
  file=$1
  shift
  for sources in "" "--curvature-angle 15 --cells-across 3"; do
    # shellcheck disable=SC2086
    "$hexdom" -q mesh "$here/data/$file" -o "$work/x.msh" --report "$work/r.json" "$@" $sources
    /usr/bin/python3 - "$work/r.json" "$file $*" "${sources:-off}" << 'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["timings"]["size field"]
print(f"| {sys.argv[2]} | {sys.argv[3]} | {t:.3f} | {r['total_seconds']:.2f} | {100 * t / r['total_seconds']:.1f} % |")
PY
  done
done
