#!/usr/bin/env bash
# The main job: set up, build, and render scenes/showcase.json to showcase.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
./build/glint render scenes/showcase.json -o showcase.png
