#!/usr/bin/env bash
# Fuzzes every reader with libFuzzer (clang, AddressSanitizer and UndefinedBehaviorSanitizer), each for SECONDS
# (default 60), from a seed corpus of the project's own files. Crashes land in build-fuzz/crashes/<reader>/; the
# line per reader says how many inputs ran and whether any broke it. Usage: scripts/fuzz.sh [SECONDS] [READER...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
readers=${*:-stl obj off ply msh vtu}
build=build-fuzz
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHEXDOM_FUZZ=ON \
    -DHEXDOM_BUILD_TESTS=OFF -DHEXDOM_BUILD_BENCH=OFF >/dev/null
fi
targets=()
for r in $readers; do targets+=("fuzz_$r"); done
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1
status=0
for r in $readers; do
  corpus=$build/corpus/$r crashes=$build/crashes/$r
  mkdir -p "$corpus" "$crashes"
  # Seeds: the project's files of that format, the small ones (libFuzzer's inputs stay under 64 KB).
  find data tests -iname "*.$r" -size -64k -exec cp -n {} "$corpus/" \; 2>/dev/null || true
  log=$build/fuzz_$r.log
  if "$build/fuzz_$r" "$corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$crashes/" -print_final_stats=1 >"$log" 2>&1; then
    echo "$r: $(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | tail -1 | grep -oE '[0-9]+$') inputs in ${seconds} s, no failure"
  else
    status=1
    echo "$r: FAILED, see $log and $crashes/"
  fi
done
exit $status
