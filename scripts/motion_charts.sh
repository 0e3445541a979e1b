#!/usr/bin/env bash
# Regenerates docs/charts/motion/: `glint motion` on the lecture's failure scenes, 60 frames at
# 256x256, two tessellation levels each (the README's motion table and charts come from here;
# docs/motion.md defines the metrics). About a minute on the 2-core CI machine.
#   scripts/motion_charts.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
glint="${1:-build}/glint"
out=docs/charts/motion
common=(--frames 60 --size 256x256 --shadings flat,gouraud,phong)

run() { # NAME SCENE ARGS...
  local name=$1 scene=$2
  shift 2
  echo "== $name"
  "$glint" motion "scenes/lecture/$scene" --out "$out/$name" "${common[@]}" "$@" 2>/dev/null
}

# A point light 0.8 above the plane moves 2 units: Gouraud's highlight swims and pops.
run highlight gouraud_missed_highlight.json --move light:0 --from -1,0.8,0.4 --to 1,0.8,0.4 --levels 16,64
# A 20-degree spot moves 1.2 units: its edge crawls along Gouraud's triangles.
run spot gouraud_missed_spot.json --move light:0 --from -0.6,2,0 --to 0.6,2,0 --levels 8,64
# The 16-sided cylinder turns one facet period: the exact cylinder is still, flat facets flash.
run facets mach_bands.json --move object:0 --spin 22.5 --levels 8,32
# The light passes over the low-poly sphere: the highlight moves from vertex to vertex.
run sphere sphere_shading.json --move light:0 --from -3,3,5 --to 3,3,5 --levels 8,32
