#!/usr/bin/env bash
# Installs the dependencies, builds (Release) and runs the whole test suite with ctest, offscreen.
# Environment: CATENARIA_WERROR=1 adds -Werror; BUILD_DIR (default build); JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps
build=${BUILD_DIR:-build}
werror=OFF
[ "${CATENARIA_WERROR:-0}" = "1" ] && werror=ON
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCATENARIA_WERROR=$werror >/dev/null
cmake --build "$build" -j "${JOBS:-$(nproc)}"
export QT_QPA_PLATFORM=offscreen
ctest --test-dir "$build" --output-on-failure -j "${JOBS:-$(nproc)}"
