#!/usr/bin/env bash
# The README's first command: install what is missing, build, render the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
./build/fastrt --stats build/default-stats.json -o build/default.png
