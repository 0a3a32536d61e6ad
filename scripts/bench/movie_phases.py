#!/usr/bin/env python3
"""A fastrt-mpi movie's per-frame phases from its --stats (issue 21), medians over frames.

    scripts/bench/movie_phases.py MOVIE_STATS.json

From job.timeline: rank 0's load (frame_started to scene_loaded; a frame loaded ahead, while
the workers render the frame before, starts then), encode (to scene_encoded), broadcast (from
frame_opened, or scene_encoded where the frame was not loaded ahead, to scene_broadcast); each
worker's BVH build (scene_decoded to bvh_built); rank 0's wait between frames (frame k's last
tile in to frame k+1's first tile out); how many frames were loaded and encoded before the
frame before them ended; and the job's worker idle seconds and fraction.
"""
import json
import statistics
import sys


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        job = json.load(f)["job"]
    timeline = job["timeline"]
    master = timeline["rank 0"]
    load = [f["scene_loaded"] - f["frame_started"] for f in master]
    encode = [f["scene_encoded"] - f["scene_loaded"] for f in master]
    broadcast = [f["scene_broadcast"] - f.get("frame_opened", f["scene_encoded"]) for f in master]
    between = [master[k]["first_tile_sent"] - master[k - 1]["last_tile_received"]
               for k in range(1, len(master))]
    ahead = sum(master[k]["scene_encoded"] <= master[k - 1]["last_tile_received"]
                for k in range(1, len(master)))
    builds = [f["bvh_built"] - f["scene_decoded"]
              for rank, frames in timeline.items() if rank != "rank 0" for f in frames]
    print(f"{len(master)} frames, medians in seconds: load {median(load):.3f}, encode "
          f"{median(encode):.3f}, broadcast {median(broadcast):.3f}, worker BVH build "
          f"{median(builds):.3f}, rank 0 between frames {median(between):.3f}")
    print(f"loaded and encoded before the frame before ended: {ahead} of {len(master) - 1}")
    print(f"job wall {job['wall_seconds']:.2f} s, workers idle {job['worker_idle_seconds']:.2f} s, "
          f"fraction {job['worker_idle_fraction']:.3f}")


if __name__ == "__main__":
    main()
