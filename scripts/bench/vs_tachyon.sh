#!/usr/bin/env bash
# fastrt against tachyon-nox on Tachyon's own scenes; see vs_tachyon.py for what it measures.
#   scripts/bench/vs_tachyon.sh [--scenes balls,teapot] [--size 1024] [--repeats 3] ...
set -euo pipefail
cd "$(dirname "$0")/../.."
exec python3 scripts/bench/vs_tachyon.py "$@"
