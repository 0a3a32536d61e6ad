#!/usr/bin/env bash
# Prints the scheduling simulator's sweep (a Markdown table: parallel efficiency by ranks and
# tile rows, plus Tachyon's static scheme) to stdout. Builds nothing: run scripts/build.sh
# first. Extra arguments go to fastrt_schedule_sim (e.g. --slow-worker-factor 4; --movie-frames 40
# prints the movie mode's table instead: sequential against pipelined frames).
# The build folder is $FASTRT_BUILD_DIR (default: build). See docs/scheduling.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
sim=${FASTRT_BUILD_DIR:-build}/fastrt_schedule_sim
if [ ! -x "$sim" ]; then
  echo "schedule_sim.sh: $sim not found; build it first (scripts/build.sh)" >&2
  exit 1
fi
exec "$sim" --sweep "$@"
