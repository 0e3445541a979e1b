#!/usr/bin/env bash
# Builds and runs the whole test suite twice: a Release build with warnings as errors, and an
# ASan+UBSan build. Every test runs with VK_LAYER_KHRONOS_validation (see tests/CMakeLists.txt).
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
