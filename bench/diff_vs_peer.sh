#!/usr/bin/env bash
# Times `glint diff` against ImageMagick's `compare -metric AE` (the count of differing pixels,
# the closest peer to glint's default pass/fail pass) on the same image pairs, interleaved run by
# run so machine load hits both alike. Reports the median wall time of each and the ratio.
#   bench/diff_vs_peer.sh [BUILD_DIR] [RUNS]        (needs imagemagick: apt-get install imagemagick)
# Inputs: 8-bit RGBA PNGs (opaque), a textured gradient and the same with a white rectangle, at
# 4096^2 and 8192^2, written once under BUILD_DIR/bench-diff/ by glint_diff_bench --write-pair. Both tools decode both PNGs in every run; glint's
# time includes its metrics (no SSIM) and the verdict; `glint diff --metric` (adds SSIM) is
# reported as a third column.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
runs="${2:-5}"
glint="$build/glint"
compare_bin=$(command -v compare) || { echo "diff_vs_peer: ImageMagick's compare is missing (apt-get install imagemagick)" >&2; exit 1; }
work="$build/bench-diff"
mkdir -p "$work"
# Debian's ImageMagick policy caps the pixel cache at 256 MiB memory / 1 GiB disk, and compare
# fails on 8192^2 pairs ("cache resources exhausted"). Raise the caps for this run only.
mkdir -p "$work/im-policy"
cat > "$work/im-policy/policy.xml" <<'XML'
<policymap>
  <policy domain="resource" name="memory" value="8GiB"/>
  <policy domain="resource" name="map" value="8GiB"/>
  <policy domain="resource" name="area" value="1GP"/>
  <policy domain="resource" name="disk" value="16GiB"/>
</policymap>
XML
export MAGICK_CONFIGURE_PATH="$PWD/$work/im-policy"

now() { date +%s.%N; }
sub() { awk -v a="$1" -v b="$2" 'BEGIN {print a - b}'; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
echo "glint: $("$glint" --version); peer: $("$compare_bin" -version | head -1)"
printf '%-6s %12s %12s %14s %8s\n' size "glint (s)" "compare (s)" "glint+SSIM (s)" ratio
for side in 4096 8192; do
  a="$work/a$side.png"
  b="$work/b$side.png"
  if [ ! -f "$b" ]; then
    "$build/bench/glint_diff_bench" --write-pair "$work" "$side"
  fi
  tg=() tc=() ts=()
  for ((i = 0; i < runs; i++)); do
    t0=$(now); "$glint" diff "$a" "$b" >/dev/null || true; t1=$(now)
    rc=0; "$compare_bin" -metric AE "$a" "$b" null: 2>"$work/compare.err" || rc=$?; t2=$(now)
    # compare exits 1 when the images differ, 2 on error: an error would time a failure.
    if [ "$rc" -gt 1 ]; then echo "diff_vs_peer: compare failed: $(cat "$work/compare.err")" >&2; exit 1; fi
    "$glint" diff "$a" "$b" --metric >/dev/null || true; t3=$(now)
    tg+=("$(sub "$t1" "$t0")") tc+=("$(sub "$t2" "$t1")") ts+=("$(sub "$t3" "$t2")")
  done
  mg=$(printf '%s\n' "${tg[@]}" | median)
  mc=$(printf '%s\n' "${tc[@]}" | median)
  ms=$(printf '%s\n' "${ts[@]}" | median)
  printf '%-6s %12.3f %12.3f %14.3f %7.2fx\n' "$side" "$mg" "$mc" "$ms" "$(awk -v a="$mc" -v b="$mg" 'BEGIN {print a / b}')"
done
echo "ratio = compare / glint (median of $runs interleaved runs; > 1 means glint is faster)"
