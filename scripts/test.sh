#!/usr/bin/env bash
# The README's second command: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir "${FASTRT_BUILD_DIR:-build}" --output-on-failure --parallel "$(nproc)" --timeout 300
