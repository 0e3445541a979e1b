#!/usr/bin/env bash
# Builds and runs the whole test suite twice: a Release build with warnings as errors (GCC), and
# an ASan+UBSan build (clang 14). Every test runs with VK_LAYER_KHRONOS_validation (see
# tests/CMakeLists.txt). Between the two, tests/embed (an external project) embeds glint both ways
# the README shows: find_package after `cmake --install` of the Release build, and
# add_subdirectory. The ASan build also holds the libFuzzer targets, which then run each for a
# bounded time on top of their seeds, the hostile corpus and the regression files
# (docs/fuzzing.md). Build cost is kept down by building each program only where it is tested: no
# benchmarks in the ASan build, only the library in the add_subdirectory embed build
# (unoptimised: it checks the build and the API, not speed).
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase's wall time on stderr, so CI logs show where the time goes.
phase_start=$SECONDS
phase() { echo "test: [$((SECONDS - phase_start)) s] $*" >&2; }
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
# check the docs/ci/ recipes (tests/ci_recipes_check.py); assimp-testmodels holds real glTF files
# some model tests read from /usr/share/assimp.
install_missing recommends "the HTML report tests" chromium
install_missing "the fuzz targets" clang-14
install_missing "the CI recipe checks" python3-yaml shellcheck
install_missing "the format check" clang-format-14
install_missing "the tests on real glTF samples (2CylinderEngine, Cameras, ClearCoat)" assimp-testmodels

phase "format"
# The tree stays as .clang-format formats it (C++ only; shaders/ is GLSL).
{ git ls-files '*.cpp' '*.h' 2>/dev/null || find engine tests bench fuzz \( -name '*.cpp' -o -name '*.h' \); } |
  grep -v '^shaders/' | xargs clang-format-14 --dry-run -Werror

phase "Release build"
scripts/setup.sh build-ci -DGLINT_WERROR=ON
phase "Release tests"
ctest --test-dir build-ci --output-on-failure -j "$jobs"
# The `cpu` label's promise (tests/CMakeLists.txt): those tests pass with no Vulkan driver at all.
VK_DRIVER_FILES=/nonexistent/none.json VK_ICD_FILENAMES=/nonexistent/none.json \
  ctest --test-dir build-ci --output-on-failure -j "$jobs" -L cpu

phase "embedding"
# Embedding, both ways; each renders a scene to a PNG and checks it (tests/embed/main.cpp).
embed_scene=$PWD/scenes/bench_sphere.json
rm -rf build-ci/embed-prefix build-ci/embed-package build-ci/embed-subdirectory
cmake --install build-ci --prefix build-ci/embed-prefix >/dev/null
cmake -S tests/embed -B build-ci/embed-package -G Ninja -DCMAKE_BUILD_TYPE=Release -DGLINT_EMBED=package \
  -DCMAKE_PREFIX_PATH="$PWD/build-ci/embed-prefix"
cmake --build build-ci/embed-package
build-ci/embed-package/embed_render "$embed_scene" build-ci/embed-package/out.png
cmake -S tests/embed -B build-ci/embed-subdirectory -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS=-g0 \
  -DGLINT_EMBED=subdirectory -DGLINT_SOURCE="$PWD"
cmake --build build-ci/embed-subdirectory
build-ci/embed-subdirectory/embed_render "$embed_scene" build-ci/embed-subdirectory/out.png

phase "ASan + fuzz build"
# One clang build serves both the sanitizer run of the test suite and the libFuzzer targets: ASan
# and UBSan everywhere, libFuzzer's coverage instrumentation too (fuzzer-no-link; only the fuzz
# executables link libFuzzer). -O1 -g1, as the sanitizers' documentation recommends. No -Werror:
# clang does not know some of GCC's warning options, and the Release build above is the -Werror
# gate.
CC=clang-14 CXX=clang++-14 scripts/setup.sh build-asan -DGLINT_FUZZ=ON -DGLINT_BUILD_BENCH=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
phase "ASan tests"
# Leak checking covers glint's own allocations; the driver's one-time allocations that live until
# exit are listed in tests/lsan.supp. Left out under the sanitizers (they ran in the Release build
# above): the tests that only orchestrate many CLI processes over code the other tests already
# run under ASan (the determinism grid, the shard and CI-recipe runs, the browser reports), which
# would take a third of CI's time at ASan's speed; and the shadow accuracy targets, whose long
# integrated-area-light truths run code that ShadowTruth's small cases run under ASan.
asan_skip='DeterminismEnv|CiRecipes|CheckReportBrowser|HtmlReportBrowser|CheckCli.ShardsPartition|CheckCli.FourConcurrentShards|ShadowAccuracy'
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j "$jobs" -E "$asan_skip"

# Fuzzing: every target for FUZZ_SECONDS (default 10) on top of the committed corpora. A finding
# fails the run and leaves the input in build-asan/fuzz-artifacts/.
phase "fuzzing"
scripts/fuzz.sh build-asan "-max_total_time=${FUZZ_SECONDS:-10}"
phase "done"
