#!/usr/bin/env python3
"""fastrt_ray_speed on the bundled default scene at 64x48: one camera ray a pixel, at most one
shadow ray per camera hit and light, one mirror ray per camera hit, every speed positive; and a
missing scene is a one-line error with exit 2."""
import json
import os
import subprocess
import sys

build, source = sys.argv[1], sys.argv[2]
tool = os.path.join(build, "fastrt_ray_speed")
r = subprocess.run([tool, os.path.join(source, "scenes", "default.json"), "--width", "64",
                    "--height", "48", "--threads", "2", "--repeats", "2"],
                   capture_output=True, text=True, timeout=120)
assert r.returncode == 0, r.stderr
j = json.loads(r.stdout)
scene = json.load(open(os.path.join(source, "scenes", "default.json")))
lights = len(scene.get("lights", []))
assert j["camera"]["rays"] == 64 * 48, j
hits = j["reflection"]["rays"]
assert 0 < hits <= 64 * 48, j
assert 0 < j["shadow"]["rays"] <= hits * lights, (j, lights)
for kind in ("camera", "shadow", "reflection"):
    assert j[kind]["mrays_per_thread"] > 0, j
r = subprocess.run([tool, os.path.join(source, "no-such-scene.json")], capture_output=True,
                   text=True, timeout=60)
assert r.returncode == 2 and r.stderr.count("\n") == 1 and "no-such-scene.json" in r.stderr, r
print("ok")
