#!/usr/bin/env bash
# Builds Release and runs the benchmarks; writes bench/results-<date>.json. Ratios (real-time
# factor, × faster than the paper's Table 2) are what to compare between machines.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
out=bench/results-$(date +%Y%m%d).json
./build/app/catenaria-cli bench --json > "$out"
echo "wrote $out"
