#!/usr/bin/env bash
# Installs what is missing, builds hexdom and runs the whole test suite. This is what .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900 "$@"
# The readers, every bad file and a small mesh again under AddressSanitizer and UndefinedBehaviorSanitizer.
scripts/sanitize.sh
