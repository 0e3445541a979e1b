#!/usr/bin/env bash
# The benchmarks, in one command (docs/benchmarks.md): glint against the OpenGL fixed-function
# peer (medians and ratios, interleaved in one run), the scaling charts, and the per-mode frame
# times. Extra arguments go to compare_peer.py (e.g. --reps 3).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
echo "== frame time per mode (Google Benchmark, medians of 5)"
build/bench/glint_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
echo "== scaling with lights, triangles and pixels -> docs/charts/scaling/"
build/bench/glint_scaling --out docs/charts/scaling
echo "== glint vs the OSMesa fixed-function peer -> docs/benchmarks-results.md"
python3 bench/compare_peer.py --build build --markdown docs/benchmarks-results.md "$@"
