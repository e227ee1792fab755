#!/usr/bin/env bash
# Installs the dependencies, builds (Release) and runs the main job on the bundled catalogue:
# the GUI when a display is available; without one, the bundled reference case headless, with
# its outputs under ./out/.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/app/catenaria "$@"
fi
mkdir -p out
echo "run.sh: no display; running the bundled EN 50318:2002 reference case headless into ./out/" >&2
./build/app/catenaria-cli statics --case en50318-2002-250 --json > out/statics-en50318-2002-250.json
./build/app/catenaria-cli statics --case en50318-2002-250
echo "run.sh: wrote out/statics-en50318-2002-250.json (the dynamic solver is not built yet)" >&2
