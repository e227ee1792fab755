#!/usr/bin/env bash
# Installs the dependencies, builds (Release) and runs the main job on the bundled catalogue:
# the GUI when a display is available; without one, the bundled EN 50318:2002 reference case
# headless, with its outputs under ./out/.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/app/catenaria "$@"
fi
echo "run.sh: no display; running the bundled EN 50318:2002 reference case headless into ./out/" >&2
mkdir -p out
./build/app/catenaria-cli statics --case en50318-2002-250 --json > out/statics-en50318-2002-250.json
./build/app/catenaria-cli run --case en50318-2002-250 --out out/en50318-2002-250
./build/app/catenaria-cli validate en50318-2002 | tee out/validation-en50318-2002.txt
echo "run.sh: outputs in ./out/ (statics, summary.json, CSV time series, validation)" >&2
