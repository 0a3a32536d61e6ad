#!/usr/bin/env python3
"""Turns the per-tile render seconds of a --stats report into per-row seconds for
fastrt_schedule_sim --row-costs: each tile's seconds are spread evenly over its rows (and
summed over the tiles of a row).

    scripts/bench/row_costs_from_stats.py run.json > rows.csv
"""
import json
import sys


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        report = json.load(f)
    rows = [0.0] * report["height"]
    for x0, y0, w, h, seconds in report["tile_seconds"]:
        for y in range(y0, y0 + h):
            rows[y] += seconds / h
    for y, s in enumerate(rows):
        print(f"{y},{s:.9g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
