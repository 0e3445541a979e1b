#!/usr/bin/env bash
# Runs the libFuzzer targets of a GLINT_FUZZ build (docs/fuzzing.md), one after another.
#   scripts/fuzz.sh BUILD_DIR (-max_total_time=S | -runs=N) [target...]
# Each target starts from its seeds (fuzz/corpus/<t>), its regressions (fuzz/regressions/<t>) and
# the hostile corpus of its input kind, and keeps what it learns in BUILD_DIR/fuzz-corpus/<t>.
# A crash, leak, UB report, an input slower than 2 s or an allocation over 2 GB stops the target
# and leaves the input in BUILD_DIR/fuzz-artifacts/; the script then exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
build="$1"
budget="$2"
shift 2
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scene_json gltf glb obj png pfm exr gallery args suite)

# The targets write each input to a scratch file (fuzz/scratch.h): on tmpfs that is ~30x faster
# than on disk.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi

status=0
for t in "${targets[@]}"; do
  case "$t" in
    scene_json) dict=json; max_len=65536; extra=(tests/data/hostile/scene) ;;
    gallery)    dict=json; max_len=16384; extra=(tests/data/hostile/gallery) ;;
    gltf)       dict=gltf; max_len=65536; extra=(tests/data/hostile/gltf) ;;
    glb)        dict=gltf; max_len=65536; extra=() ;;
    obj)        dict=obj;  max_len=65536; extra=(tests/data/hostile/obj) ;;
    png)        dict=image; max_len=65536; extra=(tests/data/hostile/png) ;;
    pfm)        dict=image; max_len=16384; extra=(tests/data/hostile/pfm) ;;
    exr)        dict=image; max_len=65536; extra=(tests/data/hostile/exr) ;;
    args)       dict=args; max_len=4096; extra=() ;;
    suite)      dict=json; max_len=16384; extra=() ;;
    *) echo "fuzz: unknown target $t" >&2; exit 2 ;;
  esac
  work="$build/fuzz-corpus/$t"
  mkdir -p "$work" "$build/fuzz-artifacts" "fuzz/regressions/$t"
  echo "fuzz: $t ($budget)"
  # A small ASan quarantine: recycling the default 256 MB one can take seconds on a busy machine
  # and shows up as a spurious 2 s timeout (seen once, in operator delete, on a 77 ms input).
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0:quarantine_size_mb=16 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/fuzz/fuzz_$t" "$budget" -timeout=2 -malloc_limit_mb=2048 -rss_limit_mb=2560 -max_len=$max_len \
      -dict="fuzz/dict/$dict.dict" -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$t-" \
      "$work" "fuzz/corpus/$t" "fuzz/regressions/$t" "${extra[@]}" 2>"$build/fuzz-$t.log"; then
    echo "fuzz: $t FOUND SOMETHING; see $build/fuzz-$t.log and $build/fuzz-artifacts/" >&2
    tail -40 "$build/fuzz-$t.log" >&2
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-$t.log" | sed "s/^/fuzz: $t /" || true
done
exit $status
