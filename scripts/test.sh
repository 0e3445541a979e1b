#!/usr/bin/env bash
# Builds and runs the whole test suite twice: a Release build with warnings as errors, and an
# ASan+UBSan build. Every test runs with VK_LAYER_KHRONOS_validation (see tests/CMakeLists.txt).
# Then builds the libFuzzer targets (clang 14) and runs each for a bounded time on top of its
# seeds, the hostile corpus and the regression files (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

# Test-only dependency: the HTML report test (tests/html_report_browser_test.cpp) opens the report
# in headless chromium and fails without it. Installed here, not in setup.sh, because only the
# tests need it.
if ! command -v chromium >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "test: chromium is missing; run as root (or apt-get install chromium) so the browser test can run" >&2
    exit 1
  fi
  echo "test: installing chromium"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q chromium  # with its recommended fonts, as the test was checked
fi

# Test-only dependency: the fuzz targets need clang's libFuzzer.
if ! command -v clang++-14 >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "test: clang-14 is missing; run as root (or apt-get install clang-14) so the fuzz targets can build" >&2
    exit 1
  fi
  echo "test: installing clang-14"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends clang-14
fi

# Test-only dependencies of tests/ci_recipes_check.py (the docs/ci/ recipes): a YAML parser and
# shellcheck.
ci_missing=()
for p in python3-yaml shellcheck; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || ci_missing+=("$p")
done
if [ ${#ci_missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "test: ${ci_missing[*]} missing; run as root (or apt-get install ${ci_missing[*]})" >&2
    exit 1
  fi
  echo "test: installing ${ci_missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${ci_missing[@]}"
fi

scripts/setup.sh build-ci -DGLINT_WERROR=ON
ctest --test-dir build-ci --output-on-failure -j "$jobs"

scripts/setup.sh build-asan -DGLINT_WERROR=ON -DGLINT_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
# Leak checking covers glint's own allocations; the driver's one-time allocations that live until
# exit are listed in tests/lsan.supp.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs"

# Fuzzing: every target for FUZZ_SECONDS (default 15) on top of the committed corpora. A finding
# fails the run and leaves the input in build-fuzz/fuzz-artifacts/.
CC=clang-14 CXX=clang++-14 scripts/setup.sh build-fuzz -DGLINT_FUZZ=ON -DGLINT_BUILD_TESTS=OFF \
  -DGLINT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
scripts/fuzz.sh build-fuzz "-max_total_time=${FUZZ_SECONDS:-15}"
