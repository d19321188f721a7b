#!/usr/bin/env bash
# Installs what is missing, builds hexdom and meshes the bundled default geometry (the paper's cube + half-sphere),
# writing cube_hemisphere.vtu and printing the summary. Open the .vtu in ParaView.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEXDOM_BUILD_TESTS=OFF
cmake --build build -j"$(nproc)" --target hexdom
./build/hexdom mesh data/paper/cube_hemisphere_h0.05.stl -o cube_hemisphere.vtu "$@"
