#!/usr/bin/env bash
# The README's second command: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir "${FASTRT_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" --timeout 300
# CI (FASTRT_CI=1) also runs the unit tests under ASan+UBSan and the threaded ones under TSan.
if [ "${FASTRT_CI:-0}" = 1 ]; then
  scripts/sanitizers.sh
fi
