#!/usr/bin/env bash
# Configures (once) and builds fastrt in ./build (Release, tuned for this machine).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FASTRT_BUILD_DIR:-build}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build_dir" --parallel
