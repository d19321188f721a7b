#!/usr/bin/env bash
# Installs what is missing, builds hexdom and meshes the bundled default geometry (the paper's cube + half-sphere) at
# the paper's size (h = 0.045, about 16 k vertices), writing cube_hemisphere.vtu and a cut view cube_hemisphere.png,
# and printing the summary. Open the .vtu in ParaView. Extra arguments go to `hexdom mesh`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHEXDOM_BUILD_TESTS=OFF
cmake --build build -j"$(nproc)" --target hexdom
./build/hexdom mesh data/paper/cube_hemisphere_h0.05.stl --size 0.045 -o cube_hemisphere.vtu \
  --picture cube_hemisphere.png "$@"
