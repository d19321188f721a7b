#!/usr/bin/env bash
# The readers and a small end-to-end mesh under AddressSanitizer and UndefinedBehaviorSanitizer: builds, in the
# release build's folder, the sanitized front (the CAD and file readers and writers, the pictures, the command line:
# hexdom_asan) on the release build's core, and the reader and bad-input tests (tests/test_io.cpp,
# tests/test_reliability.cpp); runs them, every bad file of data/bad through `check` and `stats`, and meshes a cube
# and a STEP part. Any sanitizer report fails the run. The pipeline's stages (hexdom_core) run uninstrumented here:
# configure with -DHEXDOM_SANITIZE=ON to instrument everything (twice the build). scripts/test.sh calls it.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target hexdom_asan hexdom_sanitize_tests
exe="$build/hexdom_asan"
# Leaks are not errors here (library singletons live to the end); memory errors and undefined behaviour are.
export ASAN_OPTIONS=detect_leaks=0:handle_segv=0:exitcode=99  # handle_segv=0: TetGen runs in a child that may crash (contained)
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=99
# The tests that mesh finer cubes to reach the write paths are left to the release build: the cube mesh below
# covers the pipeline here.
"$build/tests/hexdom_sanitize_tests" --gtest_brief=1 \
  --gtest_filter='-Reliability.FailedWritesLeaveNothing:Reliability.FullDiskKeepsTheOldFile:Reliability.APartFar*'
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for f in data/bad/*.* data/bad/fuzz/*; do
  for command in check stats; do
    code=0
    # ASan's allocator is not bounded by the reader child's RLIMIT_AS: its own bound instead, and a child's report of
    # hitting it (an answer: the file is refused) kept in a log; the parent's reports still end it with 99.
    ASAN_OPTIONS="$ASAN_OPTIONS:max_allocation_size_mb=1024:log_path=$tmp/asan" "$exe" -q "$command" "$f" \
      >/dev/null 2>"$tmp/err" || code=$?
    if [ "$code" -eq 99 ] || [ "$code" -gt 128 ] || grep -q "Sanitizer" "$tmp/err"; then
      echo "sanitizer: $command $f failed ($code):"; cat "$tmp/err"; exit 1
    fi
  done
done
"$exe" -q mesh data/paper/cube_h0.1.stl --size 0.1 -o "$tmp/cube.vtu"
"$exe" -q stats "$tmp/cube.vtu" >/dev/null
"$exe" -q mesh data/real/t20_data.step -o "$tmp/t20.msh"  # the CAD path: OpenCASCADE, remeshing, projection
echo "sanitizers: the reader tests, $(ls data/bad/*.* data/bad/fuzz/* | wc -l) bad files, a cube and a STEP part ran clean"
