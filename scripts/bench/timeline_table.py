#!/usr/bin/env python3
"""Markdown tables of the job timelines in --stats files (docs/cluster.md, "The timeline").

    timeline_table.py LABEL=STATS.json ...

For each file: one table, a column per rank (fastrt's file has one), a row per event: the
time from the rank's start and, in brackets, the phase that the event ends. Workers on rank
0's host are also shown on rank 0's clock (the "on rank 0's clock" column), so that the ranks'
phases can be read side by side.
"""
import json
import sys


def table(label, stats):
    if "timeline" not in stats:
        print(f"{label}: no timeline (a build older than the timeline)")
        print()
        return
    ranks = [("rank 0" if "workers" in stats else "fastrt", stats["timeline"], 0.0)]
    for w in stats.get("workers", []):
        ranks.append((f"rank {w['rank']}", w["timeline"], w.get("start_after_master_seconds")))
    print(f"{label}: wall {stats['wall_seconds']:.3f} s, render {stats['render_seconds']:.3f} s"
          + (f", rank 0 CPU in the frame {stats['master_cpu_seconds_during_frame']:.3f} s"
             if "master_cpu_seconds_during_frame" in stats else ""))
    print()
    print("| rank | event | s from its start | phase s | s on rank 0's clock |")
    print("|---|---|---:|---:|---:|")
    for name, timeline, offset in ranks:
        previous = 0.0
        for event, t in timeline.items():
            on_master = "" if offset is None else f"{t + offset:.3f}"
            print(f"| {name} | {event} | {t:.3f} | {t - previous:.3f} | {on_master} |")
            previous = t
    print()


def main():
    for arg in sys.argv[1:]:
        label, _, path = arg.rpartition("=")
        with open(path) as f:
            table(label or path, json.load(f))


if __name__ == "__main__":
    main()
