#!/usr/bin/env bash
# Installs what is missing, builds hexdom and runs the whole test suite. This is what .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900 "$@"
# Installed into a temporary prefix (the binary, its man page, the headers), and the installed binary run.
prefix=$(mktemp -d)
cmake --install build --prefix "$prefix" >/dev/null
"$prefix/bin/hexdom" --version
"$prefix/bin/hexdom" -q check data/paper/cube_h0.1.stl
test -s "$prefix/share/man/man1/hexdom.1" && test -s "$prefix/include/hexdom/pipeline.hpp"
# The Python package, imported from where it was installed, meshes.
package=$(dirname "$(dirname "$(find "$prefix" -path '*/hexdom/__init__.py' | head -1)")")
PYTHONPATH="$package" /usr/bin/python3 -c "import hexdom; print('python: hexdom', hexdom.__version__, 'from', \
hexdom.__file__); m = hexdom.mesh('data/paper/cube_h0.1.stl', size=0.25); assert m.stats['validity']['valid']"
rm -rf "$prefix"
echo "install: ok"
# The readers, every bad file and a small mesh again under AddressSanitizer and UndefinedBehaviorSanitizer.
scripts/sanitize.sh
