#!/usr/bin/env bash
# Configures (once) and builds fastrt in ./build (Release, tuned for this machine).
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FASTRT_BUILD_DIR:-build}
# CI (FASTRT_CI=1): warnings are errors.
werror=OFF
if [ "${FASTRT_CI:-0}" = 1 ]; then werror=ON; fi
if [ ! -f "$build_dir/CMakeCache.txt" ] || [ "$werror" = ON ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DFASTRT_WERROR=$werror
fi
cmake --build "$build_dir" --parallel
