#!/usr/bin/env bash
# Builds and runs the whole test suite twice: a Release build with warnings as errors, and an
# ASan+UBSan build. Every test runs with VK_LAYER_KHRONOS_validation (see tests/CMakeLists.txt).
# Then builds the libFuzzer targets (clang 14) and runs each for a bounded time on top of its
# seeds, the hostile corpus and the regression files (docs/fuzzing.md).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

# Installs the Debian packages given that are missing (as root), saying which test needs them;
# `recommends` as the first argument also installs their recommended packages.
install_missing() {
  local apt_flags=(--no-install-recommends)
  if [ "$1" = recommends ]; then
    apt_flags=()
    shift
  fi
  local why=$1
  shift
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "test: ${missing[*]} missing ($why); run as root (or apt-get install ${missing[*]})" >&2
    exit 1
  fi
  echo "test: installing ${missing[*]} ($why)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q "${apt_flags[@]}" "${missing[@]}"
}

# Test-only dependencies, installed here, not in setup.sh, because only the tests need them:
# chromium opens the HTML reports (tests/html_report_browser_test.cpp; with its recommended fonts,
# as the test was checked), clang 14 builds the libFuzzer targets, and python3-yaml and shellcheck
# check the docs/ci/ recipes (tests/ci_recipes_check.py).
install_missing recommends "the HTML report tests" chromium
install_missing "the fuzz targets" clang-14
install_missing "the CI recipe checks" python3-yaml shellcheck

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
